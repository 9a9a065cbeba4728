#pragma once
// What the simulator's NatNet command port answers, as Motive does, without the sockets: one
// datagram in, the answer out, the server's client list and stream version updated. The
// emitter (natnet.hpp) calls it from its command thread under its lock; tests and the fuzz
// target call it directly.
//
//   NAT_CONNECT (0)          server info; unicast mode: the sender is registered, with the
//                            version its full-size request asks for (kConnectVersionOffset),
//                            at most the server's newest
//   NAT_DISCOVERY (14)       server info, nobody registered
//   NAT_KEEPALIVE (10)       unicast mode: registers or refreshes the sender (NaturalPoint's
//                            clients send it from their data socket, which never connected)
//   NAT_DISCONNECT (9)       the sender is forgotten
//   NAT_REQUEST_MODELDEF (4) the model definitions, one rigid body per vehicle
//   NAT_REQUEST_FRAMEOFDATA  the last frame, in the sender's version
//   NAT_ECHOREQUEST (12)     NAT_ECHORESPONSE: the request's 8-byte token, then the server clock
//   NAT_REQUEST (2)          "FrameRate" -> float Hz; "Bitstream,X.Y" -> int32 0 (the stream
//                            switches to X.Y for everyone, as Motive's does) or 1 (unsupported
//                            or newer than the server's newest)
//   anything else            NAT_UNRECOGNIZED_REQUEST (100)
// Lengths are taken from the datagram, not the header's size field: NaturalPoint's clients
// send a keep-alive declared 0 bytes long with a NUL after it, and a connect one byte shorter
// than declared.
#include <chrono>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "app/sim/natnet.hpp"

namespace ns::sim::natnet {

using SteadyTime = std::chrono::steady_clock::time_point;

struct ClientEndpoint {
    std::uint32_t addr_be = 0;
    std::uint16_t port_be = 0;
    bool operator==(const ClientEndpoint&) const = default;
};

struct UnicastClient {
    ClientEndpoint at;
    SteadyTime heard{};  // the last datagram from it
    StreamVersion version = kDefaultVersion;
};

struct NatNetServerState {
    ServerInfo info;  // name, data port, multicast flag and group (natnet_version per answer)
    bool unicast = false;
    StreamVersion stream = kDefaultVersion;  // multicast, fixed destinations, new clients
    // The newest version this server streams (Motive 2 stops at 3.1, Motive 3 does 4.1): a
    // client or a Bitstream command asking for more gets this.
    StreamVersion newest = kDefaultVersion;
    float frame_rate_hz = 100.0f;
    std::size_t max_clients = 64;  // a flood of connects cannot grow the list without bound
    std::vector<UnicastClient> clients;
    std::vector<BodyDescription> bodies;
    std::optional<Frame> last_frame;
};

// The answer to one datagram (empty: none), `state` updated. `clock_us`: the server clock the
// frames' timestamps are on (echo answers carry it).
std::vector<std::uint8_t> answerNatNetCommand(NatNetServerState& state,
                                              std::span<const std::uint8_t> datagram,
                                              ClientEndpoint from, SteadyTime now,
                                              std::uint64_t clock_us);

// Forgets clients silent for `timeout` or longer; returns how many.
std::size_t expireNatNetClients(NatNetServerState& state, SteadyTime now,
                                std::chrono::milliseconds timeout);

// The version a full-size connect request asks for; nullopt for the short "Ping" of older
// clients, a zero version or one this server cannot write (then the server's own is used).
std::optional<StreamVersion> requestedVersion(std::span<const std::uint8_t> connect_payload);

}  // namespace ns::sim::natnet
