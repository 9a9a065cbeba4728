// The engine's messages as ids (app/station/station_messages.hpp): every id has a name and an
// English template, the English is built from the arguments and sub-messages, and what the engine
// refuses or hears on a vehicle's console becomes an event of its own kind, with the id the
// console translates.
#include "app/station/station_messages.hpp"

#include <gtest/gtest.h>

#include <set>

#include "serve_rig.hpp"

using namespace std::chrono_literals;
using ns::station::MessageId;
using ns::station::StationEventKind;
using ns::station::stationMessage;

namespace {

std::vector<ns::station::StationEvent> eventsOf(const ns::station::StationEngine& e,
                                                StationEventKind kind) {
    std::vector<ns::station::StationEvent> out;
    for (const auto& ev : e.events()) {
        if (ev.kind == kind) {
            out.push_back(ev);
        }
    }
    return out;
}

}  // namespace

TEST(StationMessages, EveryIdHasAUniqueNameAndAnEnglishTemplate) {
    std::set<std::string> names;
    for (std::size_t i = 0; i < ns::station::kMessageIdCount; ++i) {
        const auto id = static_cast<MessageId>(i);
        EXPECT_TRUE(names.insert(ns::station::messageIdName(id)).second) << i;
        EXPECT_FALSE(std::string(ns::station::englishTemplate(id)).empty()) << i;
    }
    EXPECT_EQ(std::string(ns::station::messageIdName(MessageId::TakeoffRefused)), "TakeoffRefused");
}

TEST(StationMessages, EnglishFillsArgumentsAndJoinsTheReasons) {
    const auto m = stationMessage(
        MessageId::TakeoffRefused, {},
        {stationMessage(MessageId::NoLink, {"cf1"}),
         stationMessage(MessageId::NotOnTheGround, {"cf2"},
                        {ns::station::modeMessage(ns::station::PilotMode::Hovering)})});
    EXPECT_EQ(ns::station::englishText(m),
              "take-off refused: cf1: no link, cf2: hovering, not on the ground");
    // An argument is inserted as it is, never expanded again.
    EXPECT_EQ(ns::station::englishText(stationMessage(MessageId::ConsoleLine, {"50 %1 %P"})),
              "console: 50 %1 %P");
    EXPECT_EQ(ns::station::englishText(stationMessage(MessageId::Verbatim, {"as it is"})),
              "as it is");
}

TEST(StationMessages, ModesAndShapesReadAsTheirNames) {
    for (int m = 0; m <= static_cast<int>(ns::station::PilotMode::LinkLost); ++m) {
        const auto mode = static_cast<ns::station::PilotMode>(m);
        const auto msg = ns::station::modeMessage(mode);
        EXPECT_NE(msg.id, MessageId::Verbatim) << m;
        EXPECT_EQ(ns::station::englishText(msg), ns::station::toString(mode));
    }
    for (auto s : {ns::station::FormationShape::Grid, ns::station::FormationShape::Circle,
                   ns::station::FormationShape::Line}) {
        EXPECT_EQ(ns::station::englishText(ns::station::shapeMessage(s)), ns::station::toString(s));
    }
}

TEST(StationMessages, RefusalsAndConsoleLinesAreEventsOfTheirKindWithTheirIds) {
    rig::Options o;
    o.vehicles = 2;
    rig::ServeRig r(o);
    ASSERT_TRUE(r.station->connect().ok);
    ASSERT_TRUE(r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 60s))
        << r.describe();
    // A go-to of a vehicle on the ground: refused, on that vehicle, with the reason as an id.
    const auto g = r.station->goTo({{"cf2", ns::Vec3(0, 0, 1), std::nullopt}});
    ASSERT_FALSE(g.ok);
    EXPECT_EQ(g.what.id, MessageId::GoToRefused);
    ASSERT_EQ(g.what.parts.size(), 1u);
    EXPECT_EQ(g.what.parts[0].id, MessageId::NotHovering);
    EXPECT_EQ(g.message, ns::station::englishText(g.what));
    const auto refusals = eventsOf(*r.station, StationEventKind::Refusal);
    ASSERT_EQ(refusals.size(), 1u);
    EXPECT_EQ(refusals[0].vehicle, "cf2");
    EXPECT_EQ(refusals[0].text, g.message);
    EXPECT_EQ(refusals[0].what.id, MessageId::GoToRefused);
    // An unknown vehicle among several: a station-wide refusal.
    EXPECT_FALSE(r.station->takeoff({"cf1", "cf9"}, 1.0f).ok);
    EXPECT_EQ(eventsOf(*r.station, StationEventKind::Refusal).back().vehicle, "");
    EXPECT_EQ(eventsOf(*r.station, StationEventKind::Refusal).back().what.id,
              MessageId::NoSuchVehicle);
    // The e-stop makes the vehicle's firmware say so on its console
    // (firmware/services/commander.cpp): a console line of cf1.
    ASSERT_TRUE(r.station->emergencyStop({"cf1"}).ok);
    ASSERT_TRUE(
        r.runUntil([&] { return !eventsOf(*r.station, StationEventKind::Console).empty(); }, 3s));
    const auto line = eventsOf(*r.station, StationEventKind::Console).front();
    EXPECT_EQ(line.vehicle, "cf1");
    EXPECT_EQ(line.what.id, MessageId::ConsoleLine);
    ASSERT_EQ(line.what.args.size(), 1u);
    EXPECT_EQ(line.text, "console: " + line.what.args[0]);
    // Sequence numbers order them even within one tick.
    uint64_t last = 0;
    for (const auto& e : r.station->events()) {
        EXPECT_GT(e.sequence, last);
        last = e.sequence;
    }
}
