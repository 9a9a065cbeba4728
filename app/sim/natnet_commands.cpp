#include "app/sim/natnet_commands.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>

namespace ns::sim::natnet {
namespace {

bool canWrite(StreamVersion v) {
    return (v.major == 3 && v.minor <= 1) || (v.major == 4 && v.minor <= 1);
}

bool newer(StreamVersion a, StreamVersion b) {
    return a.major != b.major ? a.major > b.major : a.minor > b.minor;
}

std::vector<std::uint8_t> serverInfoFor(const NatNetServerState& state, StreamVersion v) {
    ServerInfo info = state.info;
    info.multicast = !state.unicast;
    info.natnet_version = {v.major, v.minor, 0, 0};
    return encodeServerInfo(info);
}

UnicastClient* findClient(NatNetServerState& state, ClientEndpoint from) {
    for (UnicastClient& c : state.clients) {
        if (c.at == from) {
            return &c;
        }
    }
    return nullptr;
}

// Registers `from` (unicast mode only) or refreshes it; a new version replaces the old one.
// Returns the client, or nullptr in multicast mode or when the list is full.
UnicastClient* registerClient(NatNetServerState& state, ClientEndpoint from, SteadyTime now,
                              std::optional<StreamVersion> version) {
    if (!state.unicast) {
        return nullptr;
    }
    UnicastClient* c = findClient(state, from);
    if (c == nullptr) {
        if (state.clients.size() >= state.max_clients) {
            return nullptr;
        }
        state.clients.push_back(UnicastClient{from, now, state.stream});
        c = &state.clients.back();
    }
    c->heard = now;
    if (version) {
        c->version = *version;
    }
    return c;
}

std::vector<std::uint8_t> response(std::span<const std::uint8_t> payload) {
    return encodeMessage(kResponse, payload);
}

std::vector<std::uint8_t> intResponse(std::int32_t value) {
    std::uint8_t b[4];
    std::memcpy(b, &value, 4);
    return response(b);
}

// "Bitstream,3.1" (the SDK's spelling; a space is accepted too): the stream version for all.
std::vector<std::uint8_t> bitstreamCommand(NatNetServerState& state, std::string_view arg) {
    unsigned major = 0, minor = 0;
    char dot = 0;
    const std::string text(arg);
    if (std::sscanf(text.c_str(), "%u%c%u", &major, &dot, &minor) != 3 || dot != '.' ||
        major > 255 || minor > 255) {
        return intResponse(1);
    }
    const StreamVersion v{static_cast<std::uint8_t>(major), static_cast<std::uint8_t>(minor)};
    if (!canWrite(v) || newer(v, state.newest)) {
        return intResponse(1);
    }
    state.stream = v;
    for (UnicastClient& c : state.clients) {
        c.version = v;
    }
    return intResponse(0);
}

std::vector<std::uint8_t> requestCommand(NatNetServerState& state,
                                         std::span<const std::uint8_t> payload) {
    const auto nul = std::find(payload.begin(), payload.end(), std::uint8_t{0});
    const std::string_view command(reinterpret_cast<const char*>(payload.data()),
                                   static_cast<std::size_t>(nul - payload.begin()));
    if (command == "FrameRate") {
        std::uint8_t b[4];
        std::memcpy(b, &state.frame_rate_hz, 4);
        return response(b);
    }
    for (std::string_view prefix : {"Bitstream,", "Bitstream "}) {
        if (command.starts_with(prefix)) {
            return bitstreamCommand(state, command.substr(prefix.size()));
        }
    }
    return encodeMessage(kUnrecognized, {});
}

std::vector<std::uint8_t> echoAnswer(std::span<const std::uint8_t> payload,
                                     std::uint64_t clock_us) {
    if (payload.size() < 8) {
        return encodeMessage(kUnrecognized, {});
    }
    std::uint8_t b[16];
    std::memcpy(b, payload.data(), 8);  // the client's token, as it sent it
    for (int i = 0; i < 8; ++i) {
        b[8 + i] = static_cast<std::uint8_t>(clock_us >> (8 * i));
    }
    return encodeMessage(kEchoResponse, b);
}

}  // namespace

std::optional<StreamVersion> requestedVersion(std::span<const std::uint8_t> connect_payload) {
    if (connect_payload.size() < kConnectVersionOffset + 2) {
        return std::nullopt;
    }
    const StreamVersion v{connect_payload[kConnectVersionOffset],
                          connect_payload[kConnectVersionOffset + 1]};
    if (!canWrite(v)) {
        return std::nullopt;
    }
    return v;
}

std::vector<std::uint8_t> answerNatNetCommand(NatNetServerState& state,
                                              std::span<const std::uint8_t> datagram,
                                              ClientEndpoint from, SteadyTime now,
                                              std::uint64_t clock_us) {
    if (datagram.size() < 4) {
        return {};
    }
    const auto id = static_cast<std::uint16_t>(datagram[0] | datagram[1] << 8);
    const std::span<const std::uint8_t> payload = datagram.subspan(4);
    UnicastClient* known = findClient(state, from);
    if (known != nullptr) {
        known->heard = now;
    }
    switch (id) {
        case kConnect: {
            auto asked = requestedVersion(payload);
            if (asked && newer(*asked, state.newest)) {
                asked = state.newest;
            }
            const UnicastClient* c = registerClient(state, from, now, asked);
            return serverInfoFor(state, c != nullptr ? c->version : state.stream);
        }
        case kDiscovery:
            return serverInfoFor(state, state.stream);
        case kKeepAlive:
            registerClient(state, from, now, std::nullopt);
            return {};
        case kDisconnect:
            std::erase_if(state.clients, [&](const UnicastClient& c) { return c.at == from; });
            return {};
        case kRequestModelDef:
            return encodeModelDef(state.bodies, known != nullptr ? known->version : state.stream);
        case kRequestFrame:
            if (!state.last_frame) {
                return {};
            }
            return encodeFrame(*state.last_frame, known != nullptr ? known->version : state.stream);
        case kEchoRequest:
            return echoAnswer(payload, clock_us);
        case kRequest:
            return requestCommand(state, payload);
        default:
            return encodeMessage(kUnrecognized, {});
    }
}

std::size_t expireNatNetClients(NatNetServerState& state, SteadyTime now,
                                std::chrono::milliseconds timeout) {
    return std::erase_if(state.clients,
                         [&](const UnicastClient& c) { return now - c.heard >= timeout; });
}

}  // namespace ns::sim::natnet
