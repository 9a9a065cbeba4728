#include "radio/air/radio_types.hpp"

#include <algorithm>

namespace ns::radio {

std::string_view toString(DataRate rate) {
    switch (rate) {
        case DataRate::k250K:
            return "250K";
        case DataRate::k1M:
            return "1M";
        case DataRate::k2M:
            return "2M";
    }
    return "?";
}

std::optional<DataRate> dataRateFromString(std::string_view s) {
    if (s == "250K") {
        return DataRate::k250K;
    }
    if (s == "1M") {
        return DataRate::k1M;
    }
    if (s == "2M") {
        return DataRate::k2M;
    }
    return std::nullopt;
}

uint8_t ardForMicroseconds(unsigned us) {
    const int steps = static_cast<int>(us / 250u) - 1;
    return static_cast<uint8_t>(std::clamp(steps, 0, 15));
}

std::array<uint8_t, 5> addressBytes(uint64_t address) {
    std::array<uint8_t, 5> out{};
    for (int i = 0; i < 5; ++i) {
        out[static_cast<std::size_t>(i)] = static_cast<uint8_t>(address >> (8 * (4 - i)));
    }
    return out;
}

std::optional<AirPacket> AirPacket::fromBytes(std::span<const uint8_t> data) {
    if (data.size() > kMaxAirPayload) {
        return std::nullopt;
    }
    AirPacket p;
    std::copy(data.begin(), data.end(), p.bytes.begin());
    p.size = static_cast<uint8_t>(data.size());
    return p;
}

AirPacket AirPacket::fromCrtp(const ns::crtp::Packet& c) {
    AirPacket p;
    p.bytes[0] = c.header;
    const auto payload = c.payload();
    std::copy(payload.begin(), payload.end(), p.bytes.begin() + 1);
    p.size = static_cast<uint8_t>(payload.size() + 1);
    return p;
}

std::optional<ns::crtp::Packet> AirPacket::toCrtp() const {
    return ns::crtp::packetFromBytes(view());
}

bool operator==(const AirPacket& a, const AirPacket& b) {
    return a.size == b.size &&
           std::equal(a.bytes.begin(), a.bytes.begin() + a.size, b.bytes.begin());
}

}  // namespace ns::radio
