#include "app/station/natnet_protocol.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <optional>

namespace ns::station {
namespace {

// Bounded little-endian reader. The first failure sticks and names the field; later reads return
// zeros, so the decoder can be written straight through and checked once at the end of a section.
class NatNetReader {
public:
    explicit NatNetReader(std::span<const uint8_t> data) : data_(data) {}

    bool ok() const { return error_.empty(); }
    const std::string& error() const { return error_; }
    std::size_t left() const { return ok() ? data_.size() - pos_ : 0; }
    std::size_t pos() const { return pos_; }

    void fail(const std::string& why) {
        if (ok()) {
            error_ = why + " (at byte " + std::to_string(pos_ + kNatNetHeaderBytes) + ")";
        }
    }

    template <typename T>
    T read(const char* field) {
        T v{};
        if (!need(sizeof(T), field)) {
            return v;
        }
        std::memcpy(&v, data_.data() + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }

    bool skip(std::size_t n, const char* field) {
        if (!need(n, field)) {
            return false;
        }
        pos_ += n;
        return true;
    }

    // A NUL-terminated string of at most `max` bytes including the NUL.
    std::string cstring(std::size_t max, const char* field) {
        if (!ok()) {
            return {};
        }
        const std::size_t limit = std::min(max, data_.size() - pos_);
        for (std::size_t i = 0; i < limit; ++i) {
            if (data_[pos_ + i] == 0) {
                std::string s(reinterpret_cast<const char*>(data_.data() + pos_), i);
                pos_ += i + 1;
                return s;
            }
        }
        fail(std::string(field) + ": no terminating NUL within " + std::to_string(limit) +
             " bytes");
        return {};
    }

    // A section count: non-negative and, given the smallest item, small enough to fit.
    uint32_t count(const char* field, std::size_t min_item_bytes) {
        const int32_t n = read<int32_t>(field);
        if (!ok()) {
            return 0;
        }
        if (n < 0) {
            fail(std::string(field) + " is negative (" + std::to_string(n) + ")");
            return 0;
        }
        if (min_item_bytes > 0 && static_cast<uint64_t>(n) * min_item_bytes > left()) {
            fail(std::string(field) + " = " + std::to_string(n) + " does not fit in the " +
                 std::to_string(left()) + " bytes left");
            return 0;
        }
        return static_cast<uint32_t>(n);
    }

private:
    bool need(std::size_t n, const char* field) {
        if (!ok()) {
            return false;
        }
        if (data_.size() - pos_ < n) {
            fail(std::string(field) + ": needs " + std::to_string(n) + " bytes, " +
                 std::to_string(data_.size() - pos_) + " left");
            return false;
        }
        return true;
    }

    std::span<const uint8_t> data_;
    std::size_t pos_ = 0;
    std::string error_;
};

// NatNet 4.1+: the byte count that follows a section count. The section is then skipped or
// checked against it.
std::optional<std::size_t> sectionBytes(NatNetReader& r, const NatNetVersion& v,
                                        const char* field) {
    if (!v.hasSectionSizes()) {
        return std::nullopt;
    }
    const int32_t n = r.read<int32_t>(field);
    if (!r.ok()) {
        return std::nullopt;
    }
    if (n < 0 || static_cast<std::size_t>(n) > r.left()) {
        r.fail(std::string(field) + " = " + std::to_string(n) + " exceeds the " +
               std::to_string(r.left()) + " bytes left");
        return std::nullopt;
    }
    return static_cast<std::size_t>(n);
}

void checkSectionEnd(NatNetReader& r, std::size_t start, std::optional<std::size_t> declared,
                     const char* section) {
    if (r.ok() && declared && r.pos() - start != *declared) {
        r.fail(std::string(section) + ": declared " + std::to_string(*declared) +
               " bytes, contents take " + std::to_string(r.pos() - start));
    }
}

bool finite(float f) {
    return std::isfinite(f);
}

RigidBodyPose readRigidBody(NatNetReader& r) {
    RigidBodyPose b;
    b.id = r.read<int32_t>("rigid body id");
    const float x = r.read<float>("rigid body x");
    const float y = r.read<float>("rigid body y");
    const float z = r.read<float>("rigid body z");
    const float qx = r.read<float>("rigid body qx");
    const float qy = r.read<float>("rigid body qy");
    const float qz = r.read<float>("rigid body qz");
    const float qw = r.read<float>("rigid body qw");
    b.mean_error_m = r.read<float>("rigid body mean error");
    const int16_t params = r.read<int16_t>("rigid body params");
    if (!r.ok()) {
        return b;
    }
    b.tracked = (params & 0x01) != 0;
    b.position_m = ns::Vec3(x, y, z);
    const bool numbers =
        finite(x) && finite(y) && finite(z) && finite(qx) && finite(qy) && finite(qz) && finite(qw);
    const float norm = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
    if (!numbers || norm < 0.5f || norm > 1.5f) {
        // Motive sends zeros (or garbage) for a body it cannot see; keep the id, mark it lost.
        b.tracked = false;
        b.position_m = ns::Vec3::Zero();
        b.q_mv = ns::Quat::Identity();
        return b;
    }
    b.q_mv = ns::Quat(qw / norm, qx / norm, qy / norm, qz / norm);
    if (!finite(b.mean_error_m)) {
        b.mean_error_m = 0.0f;
    }
    return b;
}

// Force plates and devices share a layout.
uint32_t skipAnalog(NatNetReader& r, const char* what) {
    const uint32_t n = r.count(what, 8);
    for (uint32_t i = 0; i < n && r.ok(); ++i) {
        r.read<int32_t>(what);
        const uint32_t channels = r.count(what, 4);
        for (uint32_t c = 0; c < channels && r.ok(); ++c) {
            const uint32_t frames = r.count(what, 4);
            r.skip(static_cast<std::size_t>(frames) * 4, what);
        }
    }
    return n;
}

// Marker sets: skipped (the byte count where there is one, else set by set).
void skipMarkerSets(NatNetReader& r, const NatNetVersion& v, NatNetFrameInfo& info) {
    info.marker_sets = r.count("marker set count", 5);
    if (auto bytes = sectionBytes(r, v, "marker set bytes")) {
        r.skip(*bytes, "marker sets");
        return;
    }
    for (uint32_t i = 0; i < info.marker_sets && r.ok(); ++i) {
        r.cstring(kNatNetMaxNameBytes, "marker set name");
        const uint32_t n = r.count("marker count", 12);
        r.skip(static_cast<std::size_t>(n) * 12, "marker positions");
    }
}

// A section of `count` items of `item_bytes` each, skipped, and checked against its declared
// byte count where the version has one.
void skipFixedItems(NatNetReader& r, const NatNetVersion& v, uint32_t count, std::size_t item_bytes,
                    const char* bytes_field, const char* section) {
    auto bytes = sectionBytes(r, v, bytes_field);
    const std::size_t start = r.pos();
    r.skip(static_cast<std::size_t>(count) * item_bytes, section);
    checkSectionEnd(r, start, bytes, section);
}

// Rigid bodies: what we are here for.
void readRigidBodies(NatNetReader& r, const NatNetVersion& v, MocapFrame& frame) {
    const uint32_t bodies = r.count("rigid body count", kNatNetRigidBodyBytes);
    auto bytes = sectionBytes(r, v, "rigid body bytes");
    const std::size_t start = r.pos();
    frame.bodies.reserve(bodies);
    for (uint32_t i = 0; i < bodies && r.ok(); ++i) {
        RigidBodyPose b = readRigidBody(r);
        if (r.ok()) {
            frame.bodies.push_back(b);
        }
    }
    checkSectionEnd(r, start, bytes, "rigid bodies");
}

// Skeletons: rigid bodies of their own; skipped.
void skipSkeletons(NatNetReader& r, const NatNetVersion& v, NatNetFrameInfo& info) {
    info.skeletons = r.count("skeleton count", 8);
    if (auto bytes = sectionBytes(r, v, "skeleton bytes")) {
        r.skip(*bytes, "skeletons");
        return;
    }
    for (uint32_t i = 0; i < info.skeletons && r.ok(); ++i) {
        r.read<int32_t>("skeleton id");
        const uint32_t n = r.count("skeleton rigid body count", kNatNetRigidBodyBytes);
        r.skip(static_cast<std::size_t>(n) * kNatNetRigidBodyBytes, "skeleton rigid bodies");
    }
}

// Force plates and devices, in that order: a byte count to skip (4.1+), else walked.
void skipAnalogSections(NatNetReader& r, const NatNetVersion& v, NatNetFrameInfo& info) {
    struct Analog {
        const char* count;
        const char* bytes;
        uint32_t* n;
    };
    for (const Analog& a : {Analog{"force plate count", "force plate bytes", &info.force_plates},
                            Analog{"device count", "device bytes", &info.devices}}) {
        if (v.hasSectionSizes()) {
            *a.n = r.count(a.count, 0);
            if (auto bytes = sectionBytes(r, v, a.bytes)) {
                r.skip(*bytes, a.bytes);
            }
        } else {
            *a.n = skipAnalog(r, a.count);
        }
    }
}

// Timecode, timestamps and the frame parameters; then nothing but an optional end marker.
void readSuffix(NatNetReader& r, const NatNetVersion& v, NatNetDecoded& out) {
    out.info.timecode = r.read<uint32_t>("timecode");
    out.info.timecode_subframe = r.read<uint32_t>("timecode subframe");
    const double timestamp = r.read<double>("timestamp");
    out.info.camera_mid_exposure = r.read<uint64_t>("mid-exposure timestamp");
    out.info.data_received = r.read<uint64_t>("data-received timestamp");
    out.info.transmit = r.read<uint64_t>("transmit timestamp");
    if (v.hasSectionSizes()) {
        r.read<uint32_t>("precision timestamp");
        r.read<uint32_t>("precision timestamp fraction");
    }
    out.info.params = r.read<int16_t>("frame params");
    if (!r.ok()) {
        return;
    }
    if (!std::isfinite(timestamp)) {
        r.fail("timestamp is not finite");
        return;
    }
    out.frame.timestamp_s = timestamp;
    // The SDK's server ends a frame with a 4-byte end-of-data marker; accept it or nothing.
    if (r.left() == 4) {
        r.read<int32_t>("end of data");
    } else if (r.left() != 0) {
        r.fail(std::to_string(r.left()) + " unexpected bytes after the frame suffix");
    }
}

// A frame's sections in the order the SDK sends them; a failure sticks in the reader, so the
// later steps read nothing.
void decodeFrame(NatNetReader& r, const NatNetVersion& v, NatNetDecoded& out) {
    const int32_t number = r.read<int32_t>("frame number");
    out.frame.frame_number = static_cast<uint64_t>(static_cast<uint32_t>(number));
    skipMarkerSets(r, v, out.info);
    // Other (legacy unlabeled) markers.
    out.info.other_markers = r.count("other marker count", 12);
    skipFixedItems(r, v, out.info.other_markers, 12, "other marker bytes", "other markers");
    readRigidBodies(r, v, out.frame);
    skipSkeletons(r, v, out.info);
    // Assets (trained markersets, NatNet 4.1+), always with a byte count.
    if (v.hasSectionSizes()) {
        out.info.assets = r.count("asset count", 0);
        if (auto bytes = sectionBytes(r, v, "asset bytes")) {
            r.skip(*bytes, "assets");
        }
    }
    out.info.labeled_markers = r.count("labeled marker count", kNatNetLabeledMarkerBytes);
    skipFixedItems(r, v, out.info.labeled_markers, kNatNetLabeledMarkerBytes,
                   "labeled marker bytes", "labeled markers");
    skipAnalogSections(r, v, out.info);
    readSuffix(r, v, out);
}

// A rigid body description after its type (NatNet SDK layout): name, id, parent, offset, then
// 3.0+ the markers' positions and labels, 4.0+ also their names.
void rigidBodyDescription(NatNetReader& r, const NatNetVersion& v,
                          std::vector<NatNetBodyName>& out) {
    NatNetBodyName b;
    b.name = r.cstring(kNatNetMaxNameBytes, "rigid body description name");
    b.id = r.read<int32_t>("rigid body description id");
    r.skip(4 + 12, "rigid body description parent and offset");
    const uint32_t markers = r.count("rigid body description markers", 16);
    r.skip(static_cast<std::size_t>(markers) * 16, "rigid body description marker positions");
    if (v.major >= 4) {
        for (uint32_t i = 0; i < markers && r.ok(); ++i) {
            r.cstring(kNatNetMaxNameBytes, "rigid body description marker name");
        }
    }
    if (r.ok()) {
        out.push_back(std::move(b));
    }
}

// False at a description kind that cannot be skipped in a stream without byte counts.
bool oldDescription(NatNetReader& r, const NatNetVersion& v, int32_t type,
                    std::vector<NatNetBodyName>& out) {
    if (type == 0) {  // marker set: name, count, marker names
        r.cstring(kNatNetMaxNameBytes, "marker set description name");
        const uint32_t n = r.count("marker set description markers", 1);
        for (uint32_t i = 0; i < n && r.ok(); ++i) {
            r.cstring(kNatNetMaxNameBytes, "marker set description marker name");
        }
        return true;
    }
    if (type == 1) {
        rigidBodyDescription(r, v, out);
        return true;
    }
    return false;
}

void decodeModelDef(NatNetReader& r, const NatNetVersion& v, NatNetDecoded& out) {
    const uint32_t n = r.count("description count", 4);
    for (uint32_t i = 0; i < n && r.ok(); ++i) {
        const int32_t type = r.read<int32_t>("description type");
        if (!v.hasSectionSizes()) {
            if (!oldDescription(r, v, type, out.body_names)) {
                return;
            }
            continue;
        }
        const uint32_t bytes = r.count("description bytes", 0);
        if (bytes > r.left()) {
            r.fail("description of " + std::to_string(bytes) + " bytes does not fit");
            return;
        }
        const std::size_t end = r.pos() + bytes;
        if (type == 1) {
            // Only the name and the id, which come first: the rest is skipped by the count,
            // so a field a later version adds cannot shift the next description.
            NatNetBodyName b;
            b.name = r.cstring(std::min<std::size_t>(kNatNetMaxNameBytes, bytes),
                               "rigid body description name");
            b.id = r.read<int32_t>("rigid body description id");
            if (r.ok() && r.pos() <= end) {
                out.body_names.push_back(std::move(b));
            }
        }
        if (r.ok() && r.pos() <= end) {
            r.skip(end - r.pos(), "description");
        } else if (r.ok()) {
            r.fail("rigid body description longer than its byte count");
        }
    }
}

// The fields after the sender description: clock frequency, data port, multicast flag, group.
NatNetServerConnection serverConnection(std::span<const uint8_t> b) {
    NatNetServerConnection c;
    std::memcpy(&c.clock_hz, b.data(), 8);
    std::memcpy(&c.data_port, b.data() + 8, 2);
    c.multicast = b[10] != 0;
    std::memcpy(c.multicast_group.data(), b.data() + 11, 4);
    return c;
}

}  // namespace

std::string toString(const NatNetVersion& v) {
    return std::to_string(v.major) + "." + std::to_string(v.minor);
}

NatNetDecoded decodeNatNet(std::span<const uint8_t> datagram, const NatNetVersion& version) {
    NatNetDecoded out;
    if (datagram.size() < kNatNetHeaderBytes) {
        out.error = "datagram of " + std::to_string(datagram.size()) +
                    " bytes is shorter than the 4-byte NatNet header";
        return out;
    }
    uint16_t id = 0, size = 0;
    std::memcpy(&id, datagram.data(), 2);
    std::memcpy(&size, datagram.data() + 2, 2);
    out.message_id = id;
    const std::size_t payload = datagram.size() - kNatNetHeaderBytes;
    if (size != payload) {
        out.error = "length field says " + std::to_string(size) + " payload bytes, datagram has " +
                    std::to_string(payload);
        return out;
    }
    NatNetReader r(datagram.subspan(kNatNetHeaderBytes));
    switch (static_cast<NatNetMessage>(id)) {
        case NatNetMessage::FrameOfData:
            if (!version.supported()) {
                out.error = "NatNet " + toString(version) + " frames are not supported (need 3.0+)";
                return out;
            }
            decodeFrame(r, version, out);
            if (!r.ok()) {
                out.error = "frame of data: " + r.error();
                out.frame = MocapFrame{};
                return out;
            }
            out.kind = NatNetDecoded::Kind::Frame;
            return out;
        case NatNetMessage::ServerInfo: {
            if (payload < kNatNetServerInfoBytes) {
                out.error = "server info: " + std::to_string(payload) + " bytes, needs " +
                            std::to_string(kNatNetServerInfoBytes);
                return out;
            }
            const auto* name = reinterpret_cast<const char*>(datagram.data() + kNatNetHeaderBytes);
            out.server.application.assign(name, strnlen(name, kNatNetMaxNameBytes));
            std::memcpy(out.server.application_version.data(),
                        datagram.data() + kNatNetHeaderBytes + 256, 4);
            std::memcpy(out.server.nat_net_version.data(),
                        datagram.data() + kNatNetHeaderBytes + 260, 4);
            if (payload >= kNatNetServerInfoBytes + kNatNetServerConnectionBytes) {
                out.server.connection =
                    serverConnection(datagram.subspan(kNatNetHeaderBytes + kNatNetServerInfoBytes));
            }
            out.kind = NatNetDecoded::Kind::ServerInfo;
            return out;
        }
        case NatNetMessage::ModelDef:
            decodeModelDef(r, version, out);
            if (!r.ok()) {
                out.error = "model definitions: " + r.error();
                out.body_names.clear();
                return out;
            }
            out.kind = NatNetDecoded::Kind::ModelDef;
            return out;
        default:
            out.kind = NatNetDecoded::Kind::Other;
            return out;
    }
}

std::vector<uint8_t> encodeNatNetRequest(NatNetMessage id, std::span<const uint8_t> payload) {
    std::vector<uint8_t> out(kNatNetHeaderBytes + payload.size());
    const auto m = static_cast<uint16_t>(id);
    const auto n = static_cast<uint16_t>(payload.size());
    std::memcpy(out.data(), &m, 2);
    std::memcpy(out.data() + 2, &n, 2);
    if (!payload.empty()) {
        std::memcpy(out.data() + kNatNetHeaderBytes, payload.data(), payload.size());
    }
    return out;
}

std::vector<uint8_t> encodeNatNetConnect(NatNetVersion requested) {
    std::array<uint8_t, kNatNetConnectPayloadBytes> payload{};
    static constexpr char kPing[] = "Ping";
    std::memcpy(payload.data(), kPing, 4);
    payload[kNatNetConnectVersionOffset] = requested.major;
    payload[kNatNetConnectVersionOffset + 1] = requested.minor;
    return encodeNatNetRequest(NatNetMessage::Connect, payload);
}

}  // namespace ns::station
