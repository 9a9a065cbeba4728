#pragma once
// Motion-capture frames in OptiTrack NatNet form (Motive's streaming protocol), so the ground
// station's NatNet client runs its real code path against the simulator. Bitstream 4.1 by
// default (what Motive 3 streams), 3.1 when a client asks for it; docs/mocap-natnet.md.
//
// Every NatNet packet: uint16 message id, uint16 payload bytes, payload (little endian).
// Frame of data (id 7), what we emit per mocap frame (4.1 adds the [bytes] fields):
//   int32 frame number; int32 marker sets (0) [int32 bytes]; int32 unlabelled markers (0)
//   [bytes]; int32 rigid bodies [bytes], each: int32 id, float x y z (m), float qx qy qz qw,
//   float mean error (m), int16 params (bit 0: tracked in this frame); int32 skeletons (0)
//   [bytes]; 4.1: int32 assets (0), int32 bytes; int32 labelled markers (0) [bytes]; int32 force
//   plates (0) [bytes]; int32 devices (0) [bytes];
//   uint32 timecode, uint32 timecode sub-frame; double timestamp (s);
//   uint64 mid-exposure, camera-data-received and transmit timestamps (µs, server clock);
//   4.1: uint32 precision timestamp seconds, uint32 fraction; int16 frame params (bit 0
//   recording, bit 1 tracked models changed); int32 end of data (0).
// Coordinates as Motive streams them with "Up axis: Z": z up, metres, the quaternion of the
// rigid body (marker frame M) in the mocap frame I_V — q_mv, before any q_bm.
//
// The command port answers as Motive does (natnet_commands.cpp): connect and discovery with
// server info, model definitions, a frame request, echo (clock sync), the FrameRate and
// Bitstream commands; anything else gets "unrecognized request" (100). In unicast mode a client
// that connects or sends a keep-alive is sent every frame at its address until it disconnects
// or is silent for `client_timeout`; in multicast mode nobody is registered (frames go to the
// group only, so a client that reads both sockets does not get each frame twice).
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <vector>

namespace ns::sim {

namespace natnet {

inline constexpr std::uint16_t kConnect = 0;
inline constexpr std::uint16_t kServerInfo = 1;
inline constexpr std::uint16_t kRequest = 2;
inline constexpr std::uint16_t kResponse = 3;
inline constexpr std::uint16_t kRequestModelDef = 4;
inline constexpr std::uint16_t kModelDef = 5;
inline constexpr std::uint16_t kRequestFrame = 6;
inline constexpr std::uint16_t kFrameOfData = 7;
inline constexpr std::uint16_t kMessageString = 8;
inline constexpr std::uint16_t kDisconnect = 9;
inline constexpr std::uint16_t kKeepAlive = 10;
inline constexpr std::uint16_t kDisconnectByTimeout = 11;
inline constexpr std::uint16_t kEchoRequest = 12;
inline constexpr std::uint16_t kEchoResponse = 13;
inline constexpr std::uint16_t kDiscovery = 14;
inline constexpr std::uint16_t kUnrecognized = 100;

// A NatNet bitstream version. The frame layouts this server writes: 3.0 .. 4.0 (one layout) and
// 4.1 (section byte counts, assets, precision timestamp).
struct StreamVersion {
    std::uint8_t major = 4;
    std::uint8_t minor = 1;
    bool sectionSizes() const { return major > 4 || (major == 4 && minor >= 1); }
    bool operator==(const StreamVersion&) const = default;
};
inline constexpr StreamVersion kDefaultVersion{4, 1};
inline constexpr std::uint64_t kClockHz = 1000000;  // timestamps in µs
// The payload of a full-size connect request as NaturalPoint's clients send it: "Ping" in a
// 256-byte name field, then two 4-byte version fields; the version the client asks for is at
// kConnectVersionOffset (the SDK's own server layout, docs/mocap-natnet.md).
inline constexpr std::size_t kConnectPayloadBytes = 271;
inline constexpr std::size_t kConnectVersionOffset = 265;

struct RigidBody {
    std::int32_t id = 0;
    float x = 0.0f, y = 0.0f, z = 0.0f;
    float qx = 0.0f, qy = 0.0f, qz = 0.0f, qw = 1.0f;
    float mean_error_m = 0.0f;
    bool tracked = true;
};

struct Frame {
    std::int32_t number = 0;
    double timestamp_s = 0.0;
    std::uint64_t exposure_us = 0;
    std::uint64_t received_us = 0;
    std::uint64_t transmit_us = 0;
    std::vector<RigidBody> bodies;
};

struct ServerInfo {
    std::string name = "nanoswarm-sim";
    std::array<std::uint8_t, 4> app_version{0, 1, 0, 0};
    std::array<std::uint8_t, 4> natnet_version{kDefaultVersion.major, kDefaultVersion.minor, 0, 0};
    std::uint64_t clock_hz = kClockHz;
    std::uint16_t data_port = 1511;
    bool multicast = true;
    std::array<std::uint8_t, 4> multicast_group{239, 255, 42, 99};
};

struct BodyDescription {
    std::string name;
    std::int32_t id = 0;
};

std::vector<std::uint8_t> encodeFrame(const Frame& f, StreamVersion v = kDefaultVersion);
// Frames with empty sections other than rigid bodies (what encodeFrame writes).
std::optional<Frame> decodeFrame(std::span<const std::uint8_t> packet,
                                 StreamVersion v = kDefaultVersion);
std::vector<std::uint8_t> encodeServerInfo(const ServerInfo& s);
std::optional<ServerInfo> decodeServerInfo(std::span<const std::uint8_t> packet);
std::vector<std::uint8_t> encodeModelDef(const std::vector<BodyDescription>& bodies,
                                         StreamVersion v = kDefaultVersion);
std::vector<std::uint8_t> encodeMessage(std::uint16_t id, std::span<const std::uint8_t> payload);
// Message id of a packet whose length field matches; nullopt otherwise.
std::optional<std::uint16_t> messageId(std::span<const std::uint8_t> packet);

}  // namespace natnet

struct NatNetConfig {
    bool enabled = true;
    bool multicast = true;
    std::string group = "239.255.42.99";
    std::uint16_t data_port = 1511;
    // 0: an ephemeral port (tests). The command socket is optional: enabled by command = true.
    bool command = true;
    std::uint16_t command_port = 1510;
    // Interface the multicast leaves on and both sockets bind to (the data socket on an
    // ephemeral port: never 0.0.0.0, so serve listens on nothing beyond its bind address).
    std::string interface_address = "127.0.0.1";
    std::vector<std::string> unicast;  // extra destinations "host:port"
    std::string server_name = "nanoswarm-sim";
    // The stream's version until a client's Bitstream command changes it; a unicast client
    // gets the version its connect request asks for.
    natnet::StreamVersion version = natnet::kDefaultVersion;
    // A unicast client silent this long (no connect, keep-alive or request) is sent no more.
    std::chrono::milliseconds client_timeout{5000};
    float frame_rate_hz = 100.0f;  // the answer to the FrameRate command
};

namespace natnet {
struct NatNetServerState;
}

class NatNetEmitter {
public:
    // Throws std::runtime_error when a socket cannot be set up (message names the address).
    NatNetEmitter(const NatNetConfig& config, std::vector<natnet::BodyDescription> bodies);
    ~NatNetEmitter();
    NatNetEmitter(const NatNetEmitter&) = delete;
    NatNetEmitter& operator=(const NatNetEmitter&) = delete;

    void send(const natnet::Frame& frame);
    std::uint16_t commandPort() const { return command_port_; }
    std::uint64_t framesSent() const { return sent_.load(); }
    std::uint64_t sendErrors() const { return errors_.load(); }
    std::size_t clientCount() const;  // registered unicast clients
    natnet::StreamVersion streamVersion() const;
    // The sockets (getsockname in tests; never read or write them). commandFd() < 0: none.
    int dataFd() const { return data_fd_; }
    int commandFd() const { return command_fd_; }

private:
    struct Dest {
        std::uint32_t addr_be = 0;
        std::uint16_t port_be = 0;
        bool operator==(const Dest&) const = default;
    };
    void commandLoop();
    void sendTo(const Dest& d, std::span<const std::uint8_t> bytes);
    // The server clock now: the last frame's transmit time plus the time since it was sent.
    std::uint64_t clockNowUsLocked() const;

    NatNetConfig config_;
    int data_fd_ = -1;
    int command_fd_ = -1;
    std::uint16_t command_port_ = 0;
    std::vector<Dest> fixed_;
    mutable std::mutex mutex_;
    std::unique_ptr<natnet::NatNetServerState> state_;   // under mutex_
    std::uint64_t last_transmit_us_ = 0;                 // under mutex_
    std::chrono::steady_clock::time_point last_send_{};  // under mutex_
    std::atomic<bool> running_{false};
    std::thread thread_;
    std::atomic<std::uint64_t> sent_{0};
    std::atomic<std::uint64_t> errors_{0};
};

}  // namespace ns::sim
