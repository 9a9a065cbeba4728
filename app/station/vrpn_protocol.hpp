#pragma once
// The VRPN wire format as the station's VRPN client reads it (written from the protocol as the
// VRPN project's vrpn_Connection.C and vrpn_Tracker.C define it; no code copied). OptiTrack
// Motive, Vicon Tracker and Qualisys QTM all serve their bodies as vrpn_Tracker devices.
//
// A connection is a TCP stream. Each side first sends a 24-byte cookie, "vrpn: ver. MM.mm  L"
// (the 16-character version, two spaces, the remote-logging mode as one digit) padded with NUL
// bytes; the major version ("vrpn: ver. 07.") must match, a different minor one interoperates.
// Then messages follow, every field big-endian:
//   u32 length (the header's 24 bytes + the payload's, without the payload's padding)
//   u32 time seconds, u32 time microseconds (the sender's clock)
//   i32 sender id, i32 type id, u32 sequence number (only for sniffers), padded to 24 bytes
//   payload, padded with zeros to a multiple of 8 bytes
// Ids are the sending side's own. Negative types are the connection's system messages: -1
// describes a sender (its id in the sender field, payload u32 name length with the NUL, the
// name, NUL), -2 a type the same way, -3 offers a UDP port (sender = port, payload a host name),
// -4 asks for remote logging, -5 announces a disconnect. A vrpn_Tracker's position report is
// type "vrpn_Tracker Pos_Quat": i32 sensor, i32 padding, f64 x y z, f64 qx qy qz qw (64 bytes).
//
// The decoder never trusts a field: a length that cannot be a message loses the stream
// (Fatal: the client closes and reconnects), every other fault is one Malformed message that
// the stream goes on after (a name too long, a payload of the wrong size, NaN, a quaternion that
// is not a rotation). Nothing in here touches a socket or Qt.
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ns::station {

inline constexpr std::size_t kVrpnCookieBytes = 24;
inline constexpr std::size_t kVrpnHeaderBytes = 24;
inline constexpr std::size_t kVrpnAlign = 8;
// vrpn_Connection.h: the TCP buffer of a VRPN endpoint; no message is longer.
inline constexpr std::size_t kVrpnMaxPayloadBytes = 64000;
// vrpn_CNAME: a sender's or type's name including its NUL.
inline constexpr std::size_t kVrpnMaxNameBytes = 100;
// vrpn_CONNECTION_MAX_SENDERS / _TYPES: ids at or above are refused.
inline constexpr int32_t kVrpnMaxIds = 2000;
inline constexpr std::size_t kVrpnPosQuatBytes = 64;
inline constexpr uint16_t kVrpnDefaultPort = 3883;
inline constexpr int kVrpnMajorVersion = 7;
// The minor version we announce; any 07.xx server talks to us.
inline constexpr int kVrpnMinorVersion = 35;
inline constexpr std::string_view kVrpnPosQuatType = "vrpn_Tracker Pos_Quat";

enum class VrpnSystemType : int32_t {
    SenderDescription = -1,
    TypeDescription = -2,
    UdpDescription = -3,
    LogDescription = -4,
    Disconnect = -5,
};

struct VrpnVersion {
    int major = kVrpnMajorVersion;
    int minor = kVrpnMinorVersion;
    int log_mode = 0;
};

// The other side's cookie, or why it is not one we can talk to (another protocol, another
// major version).
struct VrpnCookieCheck {
    std::optional<VrpnVersion> version;
    std::string error;
};
VrpnCookieCheck checkVrpnCookie(std::span<const uint8_t> cookie);
std::vector<uint8_t> encodeVrpnCookie(int major = kVrpnMajorVersion, int minor = kVrpnMinorVersion);

struct VrpnHeader {
    uint32_t length = 0;  // as on the wire: header + unpadded payload
    uint32_t time_sec = 0;
    uint32_t time_usec = 0;
    int32_t sender = 0;
    int32_t type = 0;
    double time_s() const { return time_sec + time_usec * 1e-6; }
};

// One report of a tracker's sensor, as the server sent it (its axes, its units).
struct VrpnTrackerReport {
    std::string tracker;  // the sender's name ("Tracker0", "cf1", Motive's body name)
    int32_t sensor = 0;
    std::array<double, 3> position{};
    std::array<double, 4> quat_xyzw{0.0, 0.0, 0.0, 1.0};
    double time_s = 0.0;  // the server's clock
};

struct VrpnEvent {
    enum class Kind : uint8_t {
        Cookie,     // the server's cookie was accepted (version)
        Sender,     // a sender was described (id, name)
        Type,       // a type was described (id, name)
        Report,     // a Pos_Quat report of a described sender
        Other,      // a well-formed message we do not use (velocity, clock, UDP offer, ...)
        Malformed,  // one bad message, skipped; the stream goes on (error)
        Fatal,      // the stream cannot be read on (bad cookie, impossible length) (error)
    };
    Kind kind = Kind::Other;
    VrpnVersion version;
    int32_t id = 0;
    std::string name;
    VrpnTrackerReport report;
    std::string error;
};

// Reads a VRPN TCP stream as it arrives: cookie first, then messages. Keeps the other side's
// sender and type names (a new connection: reset()). After a Fatal event it returns nothing
// more until reset().
class VrpnStreamDecoder {
public:
    void reset();
    void feed(std::span<const uint8_t> bytes);
    // The next complete event, nothing while a message is still incomplete.
    std::optional<VrpnEvent> next();
    bool failed() const { return failed_; }
    bool cookieSeen() const { return cookie_seen_; }
    std::size_t buffered() const { return buffer_.size() - read_; }
    // One message (header and payload without padding) as the stream would take it; also the
    // way into the decoder for UDP datagrams, which carry the same messages.
    VrpnEvent interpret(const VrpnHeader& header, std::span<const uint8_t> payload);
    std::optional<std::string> senderName(int32_t id) const;
    std::optional<std::string> typeName(int32_t id) const;

private:
    VrpnEvent describe(const VrpnHeader& header, std::span<const uint8_t> payload,
                       std::map<int32_t, std::string>& names, VrpnEvent::Kind kind);
    VrpnEvent report(const VrpnHeader& header, std::span<const uint8_t> payload) const;
    VrpnEvent fail(std::string why);

    std::vector<uint8_t> buffer_;
    std::size_t read_ = 0;
    bool cookie_seen_ = false;
    bool failed_ = false;
    std::map<int32_t, std::string> senders_;
    std::map<int32_t, std::string> types_;
};

// The header of the message at the start of `bytes`, if 24 bytes are there. Its length field
// is checked (at least a header, at most kVrpnMaxPayloadBytes more): nothing when it is
// impossible, `error` says why.
struct VrpnFraming {
    std::optional<VrpnHeader> header;
    std::size_t wire_bytes = 0;  // header + padded payload
    std::string error;
};
VrpnFraming frameVrpnMessage(std::span<const uint8_t> bytes);

// Encoders, for the client's own greeting and for tests: one message with its header and the
// payload padded to 8 bytes.
std::vector<uint8_t> encodeVrpnMessage(const VrpnHeader& header, std::span<const uint8_t> payload);
// A -1 (sender) or -2 (type) description of `id` named `name`.
std::vector<uint8_t> encodeVrpnDescription(VrpnSystemType kind, int32_t id, std::string_view name);
std::vector<uint8_t> encodeVrpnPosQuat(int32_t sensor, const std::array<double, 3>& position,
                                       const std::array<double, 4>& quat_xyzw);

}  // namespace ns::station
