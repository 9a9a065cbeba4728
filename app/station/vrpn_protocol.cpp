#include "app/station/vrpn_protocol.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace ns::station {
namespace {

constexpr std::string_view kMagicPrefix = "vrpn: ver. ";
// Positions past this (in the server's unit, which may be mm) are no lab's.
constexpr double kMaxCoordinate = 1e6;

uint32_t readU32(std::span<const uint8_t> b, std::size_t at) {
    return (uint32_t{b[at]} << 24) | (uint32_t{b[at + 1]} << 16) | (uint32_t{b[at + 2]} << 8) |
           uint32_t{b[at + 3]};
}

double readF64(std::span<const uint8_t> b, std::size_t at) {
    uint64_t bits = 0;
    for (std::size_t i = 0; i < 8; ++i) {
        bits = (bits << 8) | b[at + i];
    }
    return std::bit_cast<double>(bits);
}

// Written by index into a resized vector: GCC 12 warns (-Wstringop-overflow) about the
// push_back of a byte into a fresh vector, wrongly.
void putU32(std::vector<uint8_t>& out, uint32_t v) {
    const std::size_t at = out.size();
    out.resize(at + 4);
    for (std::size_t i = 0; i < 4; ++i) {
        out[at + i] = static_cast<uint8_t>(v >> (24 - 8 * i));
    }
}

void putF64(std::vector<uint8_t>& out, double v) {
    const auto bits = std::bit_cast<uint64_t>(v);
    putU32(out, static_cast<uint32_t>(bits >> 32));
    putU32(out, static_cast<uint32_t>(bits));
}

std::size_t padded(std::size_t n) {
    return (n + kVrpnAlign - 1) / kVrpnAlign * kVrpnAlign;
}

// The cookie's text for messages: printable ASCII only, up to the first NUL.
std::string shown(std::span<const uint8_t> bytes) {
    std::string s;
    for (uint8_t c : bytes) {
        if (c == 0) {
            break;
        }
        s += (c >= 0x20 && c < 0x7F) ? static_cast<char>(c) : '?';
    }
    return s;
}

bool twoDigits(std::span<const uint8_t> b, std::size_t at, int& out) {
    if (!std::isdigit(b[at]) || !std::isdigit(b[at + 1])) {
        return false;
    }
    out = (b[at] - '0') * 10 + (b[at + 1] - '0');
    return true;
}

}  // namespace

VrpnCookieCheck checkVrpnCookie(std::span<const uint8_t> cookie) {
    VrpnCookieCheck out;
    if (cookie.size() < kVrpnCookieBytes) {
        out.error = "VRPN cookie cut short (" + std::to_string(cookie.size()) + " of 24 bytes)";
        return out;
    }
    const std::string text = shown(cookie.first(kVrpnCookieBytes));
    if (std::memcmp(cookie.data(), kMagicPrefix.data(), kMagicPrefix.size()) != 0) {
        out.error = "not a VRPN server (it greets with '" + text + "')";
        return out;
    }
    VrpnVersion v;
    const std::size_t at = kMagicPrefix.size();  // "MM.mm  L"
    if (!twoDigits(cookie, at, v.major) || cookie[at + 2] != '.' ||
        !twoDigits(cookie, at + 3, v.minor) || cookie[at + 5] != ' ' || cookie[at + 6] != ' ' ||
        cookie[at + 7] < '0' || cookie[at + 7] > '3') {
        out.error = "VRPN cookie '" + text + "' is not of the form 'vrpn: ver. MM.mm  L'";
        return out;
    }
    v.log_mode = cookie[at + 7] - '0';
    if (v.major != kVrpnMajorVersion) {
        out.error = "the server speaks VRPN " + text.substr(at, 5) + ", this client 07.xx";
        return out;
    }
    out.version = v;
    return out;
}

std::vector<uint8_t> encodeVrpnCookie(int major, int minor) {
    char text[32];
    std::snprintf(text, sizeof text, "vrpn: ver. %02d.%02d  0", major % 100, minor % 100);
    std::vector<uint8_t> out(kVrpnCookieBytes, 0);
    std::memcpy(out.data(), text, std::min(std::strlen(text), kVrpnCookieBytes));
    return out;
}

VrpnFraming frameVrpnMessage(std::span<const uint8_t> bytes) {
    VrpnFraming out;
    if (bytes.size() < kVrpnHeaderBytes) {
        return out;
    }
    VrpnHeader h;
    h.length = readU32(bytes, 0);
    h.time_sec = readU32(bytes, 4);
    h.time_usec = readU32(bytes, 8);
    h.sender = static_cast<int32_t>(readU32(bytes, 12));
    h.type = static_cast<int32_t>(readU32(bytes, 16));
    if (h.length < kVrpnHeaderBytes || h.length - kVrpnHeaderBytes > kVrpnMaxPayloadBytes) {
        out.error = "message length " + std::to_string(h.length) + " is not 24.." +
                    std::to_string(kVrpnHeaderBytes + kVrpnMaxPayloadBytes);
        return out;
    }
    out.header = h;
    out.wire_bytes = kVrpnHeaderBytes + padded(h.length - kVrpnHeaderBytes);
    return out;
}

void VrpnStreamDecoder::reset() {
    buffer_.clear();
    read_ = 0;
    cookie_seen_ = false;
    failed_ = false;
    senders_.clear();
    types_.clear();
}

void VrpnStreamDecoder::feed(std::span<const uint8_t> bytes) {
    if (failed_) {
        return;
    }
    if (read_ > 0 && read_ == buffer_.size()) {
        buffer_.clear();
        read_ = 0;
    } else if (read_ > 65536) {
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(read_));
        read_ = 0;
    }
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

VrpnEvent VrpnStreamDecoder::fail(std::string why) {
    failed_ = true;
    VrpnEvent e;
    e.kind = VrpnEvent::Kind::Fatal;
    e.error = std::move(why);
    return e;
}

std::optional<VrpnEvent> VrpnStreamDecoder::next() {
    if (failed_) {
        return std::nullopt;
    }
    const std::span<const uint8_t> rest(buffer_.data() + read_, buffer_.size() - read_);
    if (!cookie_seen_) {
        if (rest.size() < kVrpnCookieBytes) {
            return std::nullopt;
        }
        VrpnCookieCheck c = checkVrpnCookie(rest.first(kVrpnCookieBytes));
        if (!c.version) {
            return fail(c.error);
        }
        read_ += kVrpnCookieBytes;
        cookie_seen_ = true;
        VrpnEvent e;
        e.kind = VrpnEvent::Kind::Cookie;
        e.version = *c.version;
        return e;
    }
    const VrpnFraming f = frameVrpnMessage(rest);
    if (!f.header) {
        return f.error.empty() ? std::nullopt : std::optional<VrpnEvent>(fail(f.error));
    }
    if (rest.size() < f.wire_bytes) {
        return std::nullopt;
    }
    read_ += f.wire_bytes;
    return interpret(*f.header,
                     rest.subspan(kVrpnHeaderBytes, f.header->length - kVrpnHeaderBytes));
}

VrpnEvent VrpnStreamDecoder::interpret(const VrpnHeader& header, std::span<const uint8_t> payload) {
    VrpnEvent e;
    switch (header.type) {
        case static_cast<int32_t>(VrpnSystemType::SenderDescription):
            return describe(header, payload, senders_, VrpnEvent::Kind::Sender);
        case static_cast<int32_t>(VrpnSystemType::TypeDescription):
            return describe(header, payload, types_, VrpnEvent::Kind::Type);
        default:
            break;
    }
    if (header.type >= 0) {
        const auto type = types_.find(header.type);
        if (type != types_.end() && type->second == kVrpnPosQuatType) {
            return report(header, payload);
        }
    }
    e.kind = VrpnEvent::Kind::Other;
    e.id = header.type;
    return e;
}

VrpnEvent VrpnStreamDecoder::describe(const VrpnHeader& header, std::span<const uint8_t> payload,
                                      std::map<int32_t, std::string>& names, VrpnEvent::Kind kind) {
    VrpnEvent e;
    e.kind = VrpnEvent::Kind::Malformed;
    const char* what = kind == VrpnEvent::Kind::Sender ? "sender" : "type";
    if (header.sender < 0 || header.sender >= kVrpnMaxIds) {
        e.error = std::string(what) + " description for id " + std::to_string(header.sender) +
                  " (ids are 0.." + std::to_string(kVrpnMaxIds - 1) + ")";
        return e;
    }
    if (payload.size() < 4) {
        e.error = std::string(what) + " description without a name length";
        return e;
    }
    const uint32_t n = readU32(payload, 0);
    if (n < 1 || n > kVrpnMaxNameBytes || payload.size() != 4 + std::size_t{n}) {
        e.error = std::string(what) + " name of " + std::to_string(n) + " bytes in a payload of " +
                  std::to_string(payload.size()) + " (at most 100 with the NUL, 4 + name)";
        return e;
    }
    const auto name = payload.subspan(4, n);
    if (name[n - 1] != 0 || std::memchr(name.data(), 0, n - 1) != nullptr) {
        e.error = std::string(what) + " name is not one NUL-terminated string";
        return e;
    }
    e.kind = kind;
    e.id = header.sender;
    e.name.assign(reinterpret_cast<const char*>(name.data()), n - 1);
    names[e.id] = e.name;
    return e;
}

VrpnEvent VrpnStreamDecoder::report(const VrpnHeader& header,
                                    std::span<const uint8_t> payload) const {
    VrpnEvent e;
    e.kind = VrpnEvent::Kind::Malformed;
    if (payload.size() != kVrpnPosQuatBytes) {
        e.error = "Pos_Quat payload of " + std::to_string(payload.size()) + " bytes (64 expected)";
        return e;
    }
    VrpnTrackerReport r;
    r.sensor = static_cast<int32_t>(readU32(payload, 0));
    if (r.sensor < 0) {
        e.error = "Pos_Quat for sensor " + std::to_string(r.sensor);
        return e;
    }
    double norm2 = 0.0;
    bool finite = true;
    for (std::size_t i = 0; i < 3; ++i) {
        r.position[i] = readF64(payload, 8 + 8 * i);
        finite = finite && std::isfinite(r.position[i]) && std::abs(r.position[i]) < kMaxCoordinate;
    }
    for (std::size_t i = 0; i < 4; ++i) {
        r.quat_xyzw[i] = readF64(payload, 32 + 8 * i);
        finite = finite && std::isfinite(r.quat_xyzw[i]);
        norm2 += finite ? r.quat_xyzw[i] * r.quat_xyzw[i] : 0.0;
    }
    if (!finite) {
        e.error = "Pos_Quat with a non-finite or implausible value";
        return e;
    }
    // A tracker sends unit quaternions; one far from it is a broken report, not an attitude.
    if (std::abs(std::sqrt(norm2) - 1.0) > 0.01) {
        e.error = "Pos_Quat quaternion of norm " + std::to_string(std::sqrt(norm2));
        return e;
    }
    const auto sender = senders_.find(header.sender);
    if (sender == senders_.end()) {
        e.kind = VrpnEvent::Kind::Other;  // no name yet: it cannot be matched to a vehicle
        e.id = header.type;
        return e;
    }
    r.tracker = sender->second;
    r.time_s = header.time_s();
    e.kind = VrpnEvent::Kind::Report;
    e.report = std::move(r);
    return e;
}

std::optional<std::string> VrpnStreamDecoder::senderName(int32_t id) const {
    const auto it = senders_.find(id);
    return it == senders_.end() ? std::nullopt : std::optional<std::string>(it->second);
}

std::optional<std::string> VrpnStreamDecoder::typeName(int32_t id) const {
    const auto it = types_.find(id);
    return it == types_.end() ? std::nullopt : std::optional<std::string>(it->second);
}

std::vector<uint8_t> encodeVrpnMessage(const VrpnHeader& header, std::span<const uint8_t> payload) {
    std::vector<uint8_t> out;
    out.reserve(kVrpnHeaderBytes + padded(payload.size()));
    putU32(out, static_cast<uint32_t>(kVrpnHeaderBytes + payload.size()));
    putU32(out, header.time_sec);
    putU32(out, header.time_usec);
    putU32(out, static_cast<uint32_t>(header.sender));
    putU32(out, static_cast<uint32_t>(header.type));
    putU32(out, 0);  // sequence number: for sniffers only
    out.insert(out.end(), payload.begin(), payload.end());
    out.resize(kVrpnHeaderBytes + padded(payload.size()), 0);
    return out;
}

std::vector<uint8_t> encodeVrpnDescription(VrpnSystemType kind, int32_t id, std::string_view name) {
    std::vector<uint8_t> payload;
    putU32(payload, static_cast<uint32_t>(name.size() + 1));
    payload.insert(payload.end(), name.begin(), name.end());
    payload.push_back(0);
    VrpnHeader h;
    h.sender = id;
    h.type = static_cast<int32_t>(kind);
    return encodeVrpnMessage(h, payload);
}

std::vector<uint8_t> encodeVrpnPosQuat(int32_t sensor, const std::array<double, 3>& position,
                                       const std::array<double, 4>& quat_xyzw) {
    std::vector<uint8_t> out;
    putU32(out, static_cast<uint32_t>(sensor));
    putU32(out, static_cast<uint32_t>(sensor));  // padding, so the doubles are 8-aligned
    for (double v : position) {
        putF64(out, v);
    }
    for (double v : quat_xyzw) {
        putF64(out, v);
    }
    return out;
}

}  // namespace ns::station
