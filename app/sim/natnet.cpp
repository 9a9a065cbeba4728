#include "app/sim/natnet.hpp"

#include "app/sim/natnet_commands.hpp"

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

namespace {

void writeRigidBody(NatNetWriter& o, const RigidBody& r) {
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

constexpr std::int32_t kRigidBodyBytes = 38;

// An empty section: its count, and in 4.1 its byte count.
void emptySection(NatNetWriter& o, StreamVersion v) {
    o.i32(0);
    if (v.sectionSizes()) {
        o.i32(0);
    }
}

RigidBody readRigidBody(In& in) {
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
    return r;
}

// An empty section as emptySection() writes it; false when it is not.
bool readEmptySection(In& in, StreamVersion v) {
    const bool empty = in.i32() == 0;
    return (!v.sectionSizes() || in.i32() == 0) && empty && in.ok();
}

}  // namespace

std::vector<std::uint8_t> encodeFrame(const Frame& f, StreamVersion v) {
    NatNetWriter o;
    o.i32(f.number);
    emptySection(o, v);  // marker sets
    emptySection(o, v);  // unlabelled ("other") markers
    o.i32(static_cast<std::int32_t>(f.bodies.size()));
    if (v.sectionSizes()) {
        o.i32(static_cast<std::int32_t>(f.bodies.size()) * kRigidBodyBytes);
    }
    for (const RigidBody& r : f.bodies) {
        writeRigidBody(o, r);
    }
    emptySection(o, v);  // skeletons
    if (v.sectionSizes()) {
        emptySection(o, v);  // assets
    }
    emptySection(o, v);  // labelled markers
    emptySection(o, v);  // force plates
    emptySection(o, v);  // devices
    o.u32(0);            // timecode
    o.u32(0);            // timecode sub-frame
    o.f64(f.timestamp_s);
    o.u64(f.exposure_us);
    o.u64(f.received_us);
    o.u64(f.transmit_us);
    if (v.sectionSizes()) {
        // Precision (PTP) timestamp: 0 s, 0 fraction, as Motive sends it for cameras without PTP.
        o.u32(0);
        o.u32(0);
    }
    o.u16(0);  // frame params
    o.i32(0);  // end of data
    return wrap(kFrameOfData, o.b);
}

std::optional<Frame> decodeFrame(std::span<const std::uint8_t> packet, StreamVersion v) {
    const auto id = messageId(packet);
    if (!id || *id != kFrameOfData) {
        return std::nullopt;
    }
    In in(packet.subspan(4));
    Frame f;
    f.number = in.i32();
    if (!readEmptySection(in, v) || !readEmptySection(in, v)) {
        return std::nullopt;
    }
    const std::int32_t n = in.i32();
    if (v.sectionSizes() && in.i32() != n * kRigidBodyBytes) {
        return std::nullopt;
    }
    if (!in.ok() || n < 0 || static_cast<std::size_t>(n) > in.remaining() / kRigidBodyBytes) {
        return std::nullopt;
    }
    for (std::int32_t i = 0; i < n; ++i) {
        f.bodies.push_back(readRigidBody(in));
    }
    const int empty_sections = v.sectionSizes() ? 5 : 4;  // skeletons, [assets,] markers, ...
    for (int section = 0; section < empty_sections; ++section) {
        if (!readEmptySection(in, v)) {
            return std::nullopt;
        }
    }
    in.u32();
    in.u32();
    f.timestamp_s = in.f64();
    f.exposure_us = in.u64();
    f.received_us = in.u64();
    f.transmit_us = in.u64();
    if (v.sectionSizes()) {
        in.u32();
        in.u32();
    }
    in.u16();
    in.i32();
    if (!in.ok() || in.remaining() != 0) {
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

std::vector<std::uint8_t> encodeModelDef(const std::vector<BodyDescription>& bodies,
                                         StreamVersion v) {
    NatNetWriter o;
    o.i32(static_cast<std::int32_t>(bodies.size()));
    for (const BodyDescription& b : bodies) {
        NatNetWriter d;
        d.cstr(b.name);
        d.i32(b.id);
        d.i32(-1);  // no parent
        d.f32(0.0f);
        d.f32(0.0f);
        d.f32(0.0f);
        d.i32(0);  // markers (3.0+: positions and labels follow, 4.0+: names; none here)
        o.i32(1);  // rigid body
        if (v.sectionSizes()) {
            o.i32(static_cast<std::int32_t>(d.b.size()));  // 4.1: each description's bytes
        }
        o.b.insert(o.b.end(), d.b.begin(), d.b.end());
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
    : config_(config), state_(std::make_unique<natnet::NatNetServerState>()) {
    state_->info.name = config.server_name;
    state_->info.data_port = config.data_port;
    state_->unicast = !config.multicast;
    state_->stream = config.version;
    state_->newest = config.version;
    state_->frame_rate_hz = config.frame_rate_hz;
    state_->bodies = std::move(bodies);
    {
        in_addr g{};
        if (inet_pton(AF_INET, config.group.c_str(), &g) == 1) {
            std::memcpy(state_->info.multicast_group.data(), &g, 4);
        }
    }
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
    return state_->clients.size();
}

natnet::StreamVersion NatNetEmitter::streamVersion() const {
    std::lock_guard lock(mutex_);
    return state_->stream;
}

std::uint64_t NatNetEmitter::clockNowUsLocked() const {
    if (last_send_ == std::chrono::steady_clock::time_point{}) {
        return 0;
    }
    const auto since = std::chrono::steady_clock::now() - last_send_;
    return last_transmit_us_ +
           static_cast<std::uint64_t>(
               std::chrono::duration_cast<std::chrono::microseconds>(since).count());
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
    std::vector<std::pair<Dest, natnet::StreamVersion>> clients;
    natnet::StreamVersion stream;
    {
        std::lock_guard lock(mutex_);
        const auto now = std::chrono::steady_clock::now();
        natnet::expireNatNetClients(*state_, now, config_.client_timeout);
        state_->last_frame = frame;
        last_transmit_us_ = frame.transmit_us;
        last_send_ = now;
        stream = state_->stream;
        for (const natnet::UnicastClient& c : state_->clients) {
            clients.push_back({Dest{c.at.addr_be, c.at.port_be}, c.version});
        }
    }
    // Encoded once per version in use (a 3.1 client beside 4.1 ones gets its own layout).
    std::vector<std::pair<natnet::StreamVersion, std::vector<std::uint8_t>>> encoded;
    const auto bytesFor = [&](natnet::StreamVersion v) -> const std::vector<std::uint8_t>& {
        for (const auto& [version, bytes] : encoded) {
            if (version == v) {
                return bytes;
            }
        }
        return encoded.emplace_back(v, natnet::encodeFrame(frame, v)).second;
    };
    for (const Dest& d : fixed_) {
        sendTo(d, bytesFor(stream));
    }
    for (const auto& [d, version] : clients) {
        sendTo(d, bytesFor(version));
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
        std::vector<std::uint8_t> answer;
        {
            std::lock_guard lock(mutex_);
            answer = natnet::answerNatNetCommand(
                *state_, msg, natnet::ClientEndpoint{from.sin_addr.s_addr, from.sin_port},
                std::chrono::steady_clock::now(), clockNowUsLocked());
        }
        if (!answer.empty()) {
            ::sendto(command_fd_, answer.data(), answer.size(), MSG_DONTWAIT,
                     reinterpret_cast<sockaddr*>(&from), len);
        }
    }
}

}  // namespace ns::sim
