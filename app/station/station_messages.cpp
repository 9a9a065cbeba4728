#include "app/station/station_messages.hpp"

#include "app/station/trajectory.hpp"

#include <array>
#include <cstdio>

namespace ns::station {

namespace {

struct MessageRow {
    const char* name;
    const char* english;
};

constexpr std::array<MessageRow, kMessageIdCount> kMessageRows = {{
#define NS_STATION_MESSAGE_ROW(id, text) {#id, text},
    NS_STATION_MESSAGES(NS_STATION_MESSAGE_ROW)
#undef NS_STATION_MESSAGE_ROW
}};

const MessageRow& row(MessageId id) {
    const auto i = static_cast<std::size_t>(id);
    return kMessageRows[i < kMessageRows.size() ? i : 0];
}

std::string joinedParts(const std::vector<StationMessage>& parts) {
    std::string out;
    for (const StationMessage& p : parts) {
        out += (out.empty() ? "" : ", ") + englishText(p);
    }
    return out;
}

}  // namespace

StationMessage stationMessage(MessageId id, std::vector<std::string> args,
                              std::vector<StationMessage> parts) {
    return {id, std::move(args), std::move(parts)};
}

const char* englishTemplate(MessageId id) {
    return row(id).english;
}

const char* messageIdName(MessageId id) {
    return row(id).name;
}

std::string englishText(const StationMessage& m) {
    // One pass, so an argument that contains "%1" or "%P" stays as it is.
    const std::string_view tmpl = englishTemplate(m.id);
    std::string out;
    for (std::size_t i = 0; i < tmpl.size(); ++i) {
        const char next = i + 1 < tmpl.size() ? tmpl[i + 1] : '\0';
        if (tmpl[i] == '%' && next == 'P') {
            out += joinedParts(m.parts);
            ++i;
        } else if (tmpl[i] == '%' && next >= '1' && next <= '9') {
            const auto k = static_cast<std::size_t>(next - '1');
            out += k < m.args.size() ? m.args[k] : std::string();
            ++i;
        } else {
            out += tmpl[i];
        }
    }
    return out;
}

StationMessage modeMessage(PilotMode mode) {
    static constexpr std::array<MessageId, 10> kModes = {
        MessageId::ModeGrounded, MessageId::ModeTakingOff,  MessageId::ModeHovering,
        MessageId::ModeMoving,   MessageId::ModeLanding,    MessageId::ModeTouchdown,
        MessageId::ModeManual,   MessageId::ModeTrajectory, MessageId::ModeStopped,
        MessageId::ModeLinkLost};
    const auto i = static_cast<std::size_t>(mode);
    return i < kModes.size() ? stationMessage(kModes[i])
                             : stationMessage(MessageId::Verbatim, {toString(mode)});
}

StationMessage shapeMessage(FormationShape shape) {
    switch (shape) {
        case FormationShape::Grid:
            return stationMessage(MessageId::ShapeGrid);
        case FormationShape::Circle:
            return stationMessage(MessageId::ShapeCircle);
        case FormationShape::Line:
            return stationMessage(MessageId::ShapeLine);
    }
    return stationMessage(MessageId::Verbatim, {toString(shape)});
}

StationMessage conflictMessage(const SeparationConflict& c) {
    return stationMessage(MessageId::SeparationConflict, {c.a, c.b, fixedText(c.distance_m, 2)});
}

std::string fixedText(double value, int decimals) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    return buf;
}

}  // namespace ns::station
