#include "app/sim/natnet.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ns::sim {
namespace natnet {
namespace {

class NatNetWriter {
public:
    void u8(std::uint8_t v) { b.push_back(v); }
    void u16(std::uint16_t v) {
        for (int i = 0; i < 2; ++i) {
            b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
        }
    }
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) {
            b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
        }
    }
    void u64(std::uint64_t v) {
        for (int i = 0; i < 8; ++i) {
            b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
        }
    }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
    void cstr(const std::string& s) {
        b.insert(b.end(), s.begin(), s.end());
        b.push_back(0);
    }
    void fixedStr(const std::string& s, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            b.push_back(i < s.size() && i + 1 < n ? static_cast<std::uint8_t>(s[i]) : 0);
        }
    }
    std::vector<std::uint8_t> b;
};

class In {
public:
    explicit In(std::span<const std::uint8_t> s) : s_(s) {}
    bool ok() const { return ok_; }
    std::size_t remaining() const { return ok_ ? s_.size() - pos_ : 0; }
    std::uint64_t le(std::size_t n) {
        if (!ok_ || s_.size() - pos_ < n) {
            ok_ = false;
            return 0;
        }
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < n; ++i) {
            v |= static_cast<std::uint64_t>(s_[pos_ + i]) << (8 * i);
        }
        pos_ += n;
        return v;
    }
    std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
    std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
    std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
    std::uint64_t u64() { return le(8); }
    float f32() { return std::bit_cast<float>(u32()); }
    double f64() { return std::bit_cast<double>(u64()); }
    void skip(std::size_t n) {
        if (!ok_ || s_.size() - pos_ < n) {
            ok_ = false;
            return;
        }
        pos_ += n;
    }
    std::string fixedStr(std::size_t n) {
        if (!ok_ || s_.size() - pos_ < n) {
            ok_ = false;
            return {};
        }
        std::string out;
        for (std::size_t i = 0; i < n && s_[pos_ + i] != 0; ++i) {
            out.push_back(static_cast<char>(s_[pos_ + i]));
        }
        pos_ += n;
        return out;
    }

private:
    std::span<const std::uint8_t> s_;
    std::size_t pos_ = 0;
    bool ok_ = true;
};

std::vector<std::uint8_t> wrap(std::uint16_t id, const std::vector<std::uint8_t>& payload) {
    NatNetWriter o;
    o.u16(id);
    o.u16(static_cast<std::uint16_t>(payload.size()));
    o.b.insert(o.b.end(), payload.begin(), payload.end());
    return o.b;
}

}  // namespace

std::vector<std::uint8_t> encodeMessage(std::uint16_t id, std::span<const std::uint8_t> payload) {
    return wrap(id, std::vector<std::uint8_t>(payload.begin(), payload.end()));
}

std::optional<std::uint16_t> messageId(std::span<const std::uint8_t> packet) {
    if (packet.size() < 4) {
        return std::nullopt;
    }
    const std::uint16_t id = static_cast<std::uint16_t>(packet[0] | packet[1] << 8);
    const std::size_t n = static_cast<std::size_t>(packet[2] | packet[3] << 8);
    if (n != packet.size() - 4) {
        return std::nullopt;
    }
    return id;
}

std::vector<std::uint8_t> encodeFrame(const Frame& f) {
    NatNetWriter o;
    o.i32(f.number);
    o.i32(0);  // marker sets
    o.i32(0);  // unlabelled ("other") markers
    o.i32(static_cast<std::int32_t>(f.bodies.size()));
    for (const RigidBody& r : f.bodies) {
        o.i32(r.id);
        o.f32(r.x);
        o.f32(r.y);
        o.f32(r.z);
        o.f32(r.qx);
        o.f32(r.qy);
        o.f32(r.qz);
        o.f32(r.qw);
        o.f32(r.mean_error_m);
        o.u16(r.tracked ? 0x01 : 0x00);
    }
    o.i32(0);  // skeletons
    o.i32(0);  // labelled markers
    o.i32(0);  // force plates
    o.i32(0);  // devices
    o.u32(0);  // timecode
    o.u32(0);  // timecode sub-frame
    o.f64(f.timestamp_s);
    o.u64(f.exposure_us);
    o.u64(f.received_us);
    o.u64(f.transmit_us);
    o.u16(0);  // frame params
    o.i32(0);  // end of data
    return wrap(kFrameOfData, o.b);
}

std::optional<Frame> decodeFrame(std::span<const std::uint8_t> packet) {
    const auto id = messageId(packet);
    if (!id || *id != kFrameOfData) {
        return std::nullopt;
    }
    In in(packet.subspan(4));
    Frame f;
    f.number = in.i32();
    const std::int32_t marker_sets = in.i32();
    for (std::int32_t i = 0; i < marker_sets && in.ok(); ++i) {
        while (in.ok() && in.le(1) != 0) {
        }
        const std::int32_t n = in.i32();
        if (n < 0 || static_cast<std::size_t>(n) > in.remaining() / 12) {
            return std::nullopt;
        }
        in.skip(static_cast<std::size_t>(n) * 12);
    }
    const std::int32_t other = in.i32();
    if (other < 0 || static_cast<std::size_t>(other) > in.remaining() / 12) {
        return std::nullopt;
    }
    in.skip(static_cast<std::size_t>(other) * 12);
    const std::int32_t n = in.i32();
    if (!in.ok() || n < 0 || static_cast<std::size_t>(n) > in.remaining() / 38) {
        return std::nullopt;
    }
    for (std::int32_t i = 0; i < n; ++i) {
        RigidBody r;
        r.id = in.i32();
        r.x = in.f32();
        r.y = in.f32();
        r.z = in.f32();
        r.qx = in.f32();
        r.qy = in.f32();
        r.qz = in.f32();
        r.qw = in.f32();
        r.mean_error_m = in.f32();
        r.tracked = (in.u16() & 0x01) != 0;
        f.bodies.push_back(r);
    }
    // Only empty skeleton / marker / force-plate / device sections are understood here.
    for (int section = 0; section < 4; ++section) {
        if (in.i32() != 0) {
            return std::nullopt;
        }
    }
    in.u32();
    in.u32();
    f.timestamp_s = in.f64();
    f.exposure_us = in.u64();
    f.received_us = in.u64();
    f.transmit_us = in.u64();
    in.u16();
    in.i32();
    if (!in.ok()) {
        return std::nullopt;
    }
    return f;
}

std::vector<std::uint8_t> encodeServerInfo(const ServerInfo& s) {
    NatNetWriter o;
    o.fixedStr(s.name, 256);
    for (std::uint8_t v : s.app_version) {
        o.u8(v);
    }
    for (std::uint8_t v : s.natnet_version) {
        o.u8(v);
    }
    o.u64(s.clock_hz);
    o.u16(s.data_port);
    o.u8(s.multicast ? 1 : 0);
    for (std::uint8_t v : s.multicast_group) {
        o.u8(v);
    }
    return wrap(kServerInfo, o.b);
}

std::optional<ServerInfo> decodeServerInfo(std::span<const std::uint8_t> packet) {
    const auto id = messageId(packet);
    if (!id || *id != kServerInfo) {
        return std::nullopt;
    }
    In in(packet.subspan(4));
    ServerInfo s;
    s.name = in.fixedStr(256);
    for (auto& v : s.app_version) {
        v = static_cast<std::uint8_t>(in.le(1));
    }
    for (auto& v : s.natnet_version) {
        v = static_cast<std::uint8_t>(in.le(1));
    }
    s.clock_hz = in.u64();
    s.data_port = in.u16();
    s.multicast = in.le(1) != 0;
    for (auto& v : s.multicast_group) {
        v = static_cast<std::uint8_t>(in.le(1));
    }
    if (!in.ok()) {
        return std::nullopt;
    }
    return s;
}

std::vector<std::uint8_t> encodeModelDef(const std::vector<BodyDescription>& bodies) {
    NatNetWriter o;
    o.i32(static_cast<std::int32_t>(bodies.size()));
    for (const BodyDescription& b : bodies) {
        o.i32(1);  // rigid body
        o.cstr(b.name);
        o.i32(b.id);
        o.i32(-1);  // no parent
        o.f32(0.0f);
        o.f32(0.0f);
        o.f32(0.0f);
        o.i32(0);  // markers (NatNet 3: positions and active labels follow; none)
    }
    return wrap(kModelDef, o.b);
}

}  // namespace natnet

// --- emitter ----------------------------------------------------------------------------------

namespace {

std::uint32_t parseIpv4(const std::string& text) {
    in_addr a{};
    if (inet_pton(AF_INET, text.c_str(), &a) != 1) {
        throw std::runtime_error("NatNet: '" + text + "' is not an IPv4 address");
    }
    return a.s_addr;
}

}  // namespace

NatNetEmitter::NatNetEmitter(const NatNetConfig& config,
                             std::vector<natnet::BodyDescription> bodies)
    : config_(config), bodies_(std::move(bodies)) {
    const std::uint32_t iface = parseIpv4(config.interface_address);
    data_fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (data_fd_ < 0) {
        throw std::runtime_error(std::string("NatNet: socket: ") + std::strerror(errno));
    }
    // Bound before the first send: otherwise that send binds it to 0.0.0.0 on a random port,
    // and the simulator would take datagrams on every interface there.
    sockaddr_in local{};
    local.sin_family = AF_INET;
    local.sin_addr.s_addr = iface;
    local.sin_port = 0;
    if (::bind(data_fd_, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
        const std::string why = std::strerror(errno);
        ::close(data_fd_);
        throw std::runtime_error("NatNet: cannot bind the data socket to " +
                                 config.interface_address + ": " + why);
    }
    if (config.multicast) {
        in_addr a{};
        a.s_addr = iface;
        ::setsockopt(data_fd_, IPPROTO_IP, IP_MULTICAST_IF, &a, sizeof a);
        unsigned char ttl = 1, loop = 1;
        ::setsockopt(data_fd_, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
        ::setsockopt(data_fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
        fixed_.push_back({parseIpv4(config.group), htons(config.data_port)});
    }
    for (const std::string& u : config.unicast) {
        const auto colon = u.rfind(':');
        if (colon == std::string::npos) {
            throw std::runtime_error("NatNet: unicast destination '" + u + "' needs host:port");
        }
        const long port = std::strtol(u.c_str() + colon + 1, nullptr, 10);
        if (port <= 0 || port > 65535) {
            throw std::runtime_error("NatNet: bad port in '" + u + "'");
        }
        fixed_.push_back({parseIpv4(u.substr(0, colon)), htons(static_cast<std::uint16_t>(port))});
    }
    if (config.command) {
        // No SO_REUSEADDR: on UDP it would let a second server share the port silently.
        command_fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in sa{};
        sa.sin_family = AF_INET;
        sa.sin_addr.s_addr = iface;
        sa.sin_port = htons(config.command_port);
        if (::bind(command_fd_, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
            const std::string why = std::strerror(errno);
            ::close(command_fd_);
            ::close(data_fd_);
            throw std::runtime_error("NatNet: cannot bind the command port " +
                                     config.interface_address + ":" +
                                     std::to_string(config.command_port) + ": " + why);
        }
        socklen_t len = sizeof sa;
        ::getsockname(command_fd_, reinterpret_cast<sockaddr*>(&sa), &len);
        command_port_ = ntohs(sa.sin_port);
        running_ = true;
        thread_ = std::thread([this] { commandLoop(); });
    }
}

NatNetEmitter::~NatNetEmitter() {
    running_ = false;
    if (thread_.joinable()) {
        thread_.join();
    }
    if (command_fd_ >= 0) {
        ::close(command_fd_);
    }
    if (data_fd_ >= 0) {
        ::close(data_fd_);
    }
}

std::size_t NatNetEmitter::clientCount() const {
    std::lock_guard lock(mutex_);
    return clients_.size();
}

void NatNetEmitter::sendTo(const Dest& d, std::span<const std::uint8_t> bytes) {
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = d.addr_be;
    sa.sin_port = d.port_be;
    const ssize_t n = ::sendto(data_fd_, bytes.data(), bytes.size(), MSG_DONTWAIT,
                               reinterpret_cast<sockaddr*>(&sa), sizeof sa);
    if (n != static_cast<ssize_t>(bytes.size())) {
        ++errors_;
    }
}

void NatNetEmitter::send(const natnet::Frame& frame) {
    const std::vector<std::uint8_t> bytes = natnet::encodeFrame(frame);
    for (const Dest& d : fixed_) {
        sendTo(d, bytes);
    }
    std::vector<Dest> clients;
    {
        std::lock_guard lock(mutex_);
        last_frame_ = bytes;
        clients = clients_;
    }
    for (const Dest& d : clients) {
        sendTo(d, bytes);
    }
    ++sent_;
}

void NatNetEmitter::commandLoop() {
    std::vector<std::uint8_t> buf(4096);
    while (running_) {
        pollfd p{command_fd_, POLLIN, 0};
        if (::poll(&p, 1, 50) <= 0) {
            continue;
        }
        sockaddr_in from{};
        socklen_t len = sizeof from;
        const ssize_t n = ::recvfrom(command_fd_, buf.data(), buf.size(), 0,
                                     reinterpret_cast<sockaddr*>(&from), &len);
        if (n < 4) {
            continue;
        }
        const std::span<const std::uint8_t> msg(buf.data(), static_cast<std::size_t>(n));
        const std::uint16_t id = static_cast<std::uint16_t>(msg[0] | msg[1] << 8);
        const Dest client{from.sin_addr.s_addr, from.sin_port};
        std::vector<std::uint8_t> answer;
        switch (id) {
            case natnet::kConnect: {
                natnet::ServerInfo info;
                info.name = config_.server_name;
                info.data_port = config_.data_port;
                info.multicast = config_.multicast;
                in_addr g{};
                if (inet_pton(AF_INET, config_.group.c_str(), &g) == 1) {
                    std::memcpy(info.multicast_group.data(), &g, 4);
                }
                answer = natnet::encodeServerInfo(info);
                std::lock_guard lock(mutex_);
                bool known = false;
                for (const Dest& d : clients_) {
                    known = known || d == client;
                }
                if (!known && clients_.size() < 16) {
                    clients_.push_back(client);
                }
                break;
            }
            case natnet::kRequestModelDef:
                answer = natnet::encodeModelDef(bodies_);
                break;
            case natnet::kRequestFrame: {
                std::lock_guard lock(mutex_);
                answer = last_frame_;
                break;
            }
            case natnet::kDisconnect: {
                std::lock_guard lock(mutex_);
                std::erase(clients_, client);
                break;
            }
            case natnet::kKeepAlive:
                break;
            default:
                answer = natnet::encodeMessage(natnet::kUnrecognized, {});
                break;
        }
        if (!answer.empty()) {
            ::sendto(command_fd_, answer.data(), answer.size(), MSG_DONTWAIT,
                     reinterpret_cast<sockaddr*>(&from), len);
        }
    }
}

}  // namespace ns::sim
