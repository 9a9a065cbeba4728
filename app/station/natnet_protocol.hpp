#pragma once
// The NatNet wire format of OptiTrack Motive (written from the public NatNet SDK's PacketClient
// and its Python client; no code copied). Every message is [u16 message id][u16 payload bytes]
// [payload], little-endian. Frames of mocap data (NAT_FRAMEOFDATA = 7), NatNet 3.0 .. 4.x:
//
//   i32 frame number
//   marker sets      i32 count [4.1+: i32 bytes] {name\0, i32 n, n × 3 f32}
//   other markers    i32 count [4.1+: i32 bytes] {3 f32}
//   rigid bodies     i32 count [4.1+: i32 bytes] {i32 id, 3 f32 position, 4 f32 qx qy qz qw,
//                                                 f32 mean marker error, i16 params (bit 0 =
//                                                 tracking valid)}            (38 bytes each)
//   skeletons        i32 count [4.1+: i32 bytes] {i32 id, i32 n, n rigid bodies}
//   assets (4.1+)    i32 count, i32 bytes, ...
//   labeled markers  i32 count [4.1+: i32 bytes] {i32 id, 3 f32, f32 size, i16 params,
//                                                 f32 residual}               (26 bytes each)
//   force plates     i32 count [4.1+: i32 bytes] {i32 id, i32 channels, {i32 n, n f32}}
//   devices          as force plates
//   suffix           u32 timecode, u32 subframe, f64 timestamp (s), u64 mid-exposure, u64 data
//                    received, u64 transmit (high-resolution ticks), [4.1+: u32 precision s,
//                    u32 precision fraction], i16 params (bit 0 recording, bit 1 models changed)
//   [i32 end-of-data marker, 0]
//
// The layout depends on the stream version, which the packet does not carry: the client is told
// (configuration) or learns it from the server's NAT_SERVERINFO reply. The decoder never reads
// past the datagram: every count is checked against the bytes left before anything is read, and
// the message's length field must match the datagram exactly. A bad packet is rejected with a
// reason naming the field; it never crashes.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/station/mocap_source.hpp"

namespace ns::station {

enum class NatNetMessage : uint16_t {
    Connect = 0,
    ServerInfo = 1,
    Request = 2,
    Response = 3,
    RequestModelDef = 4,
    ModelDef = 5,
    RequestFrameOfData = 6,
    FrameOfData = 7,
    MessageString = 8,
    Disconnect = 9,
    KeepAlive = 10,
    DisconnectByTimeout = 11,
    EchoRequest = 12,
    EchoResponse = 13,
    Discovery = 14,
    UnrecognizedRequest = 100,
};

struct NatNetVersion {
    uint8_t major = 4;
    uint8_t minor = 1;

    // NatNet 4.1 added a byte count after every section count (and the asset section and the
    // precision timestamp).
    bool hasSectionSizes() const { return major > 4 || (major == 4 && minor >= 1); }
    bool supported() const { return major >= 3; }
    friend bool operator==(const NatNetVersion&, const NatNetVersion&) = default;
};
std::string toString(const NatNetVersion& v);

inline constexpr std::size_t kNatNetHeaderBytes = 4;
inline constexpr std::size_t kNatNetRigidBodyBytes = 38;      // NatNet ≥ 3.0
inline constexpr std::size_t kNatNetLabeledMarkerBytes = 26;  // NatNet ≥ 3.0
inline constexpr std::size_t kNatNetServerInfoBytes =
    264;  // name[256], app version, NatNet version
inline constexpr std::size_t kNatNetMaxNameBytes = 256;

// What NatNet 3+ servers add after the sender description (279 bytes in all): how they stream.
struct NatNetServerConnection {
    uint64_t clock_hz = 0;  // the high-resolution timestamps' ticks per second
    uint16_t data_port = 0;
    bool multicast = false;
    std::array<uint8_t, 4> multicast_group{};
};
inline constexpr std::size_t kNatNetServerConnectionBytes = 8 + 2 + 1 + 4;

struct NatNetServerInfo {
    std::string application;
    std::array<uint8_t, 4> application_version{};
    std::array<uint8_t, 4> nat_net_version{};
    std::optional<NatNetServerConnection> connection;  // absent from older servers' answers
};

struct NatNetFrameInfo {
    uint32_t timecode = 0;
    uint32_t timecode_subframe = 0;
    uint64_t camera_mid_exposure = 0;  // high-resolution ticks
    uint64_t data_received = 0;
    uint64_t transmit = 0;
    int16_t params = 0;
    uint32_t marker_sets = 0, other_markers = 0, skeletons = 0, assets = 0, labeled_markers = 0,
             force_plates = 0, devices = 0;
};

// A rigid body's description in NAT_MODELDEF: Motive's name and its streaming id.
struct NatNetBodyName {
    std::string name;
    int32_t id = 0;
    friend bool operator==(const NatNetBodyName&, const NatNetBodyName&) = default;
};

struct NatNetDecoded {
    enum class Kind : uint8_t { Frame, ServerInfo, ModelDef, Other, Malformed };
    Kind kind = Kind::Malformed;
    uint16_t message_id = 0;
    MocapFrame frame;  // Kind::Frame (frame.received is left empty)
    NatNetFrameInfo info;
    NatNetServerInfo server;  // Kind::ServerInfo
    // Kind::ModelDef: the rigid bodies described (NatNet 3.x / 4.0: marker sets and rigid
    // bodies are read, and the list ends at the first other kind; 4.1+: every description has
    // its byte count, so the others are skipped).
    std::vector<NatNetBodyName> body_names;
    std::string error;  // Kind::Malformed: what was wrong, naming the field
};

NatNetDecoded decodeNatNet(std::span<const uint8_t> datagram, const NatNetVersion& version);

// Client requests (to the server's command port): [id][size][payload].
std::vector<uint8_t> encodeNatNetRequest(NatNetMessage id, std::span<const uint8_t> payload = {});
// NAT_CONNECT as NaturalPoint's clients send it: 271 payload bytes, "Ping" in a 256-byte name
// field and the bitstream version the client asks for at byte 265 (servers answer
// NAT_SERVERINFO; a server that cannot stream that version answers with its own).
inline constexpr std::size_t kNatNetConnectPayloadBytes = 271;
inline constexpr std::size_t kNatNetConnectVersionOffset = 265;
std::vector<uint8_t> encodeNatNetConnect(NatNetVersion requested = NatNetVersion{4, 1});

}  // namespace ns::station
