#include "app/station/natnet_client.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ns::station {
namespace {

std::runtime_error socketError(const std::string& step) {
    return std::runtime_error("NatNet: " + step + ": " + std::strerror(errno));
}

in_addr parseAddress(const std::string& text, const char* what) {
    in_addr a{};
    if (::inet_pton(AF_INET, text.c_str(), &a) != 1) {
        throw std::runtime_error(std::string("NatNet: ") + what + " '" + text +
                                 "' is not an IPv4 address");
    }
    return a;
}

// +90° about x: the Y-up frame's y axis becomes z, its z axis becomes −y.
const ns::Quat& yUpToZUp() {
    static const ns::Quat q(Eigen::AngleAxisf(ns::kPi / 2.0f, ns::Vec3::UnitX()));
    return q;
}

}  // namespace

NatNetClientConfig natNetConfig(const MocapSettings& settings) {
    NatNetClientConfig c;
    c.multicast = settings.multicast;
    c.multicast_group = settings.multicast_group;
    c.server_address = settings.server_address;
    c.local_address = settings.local_address;
    c.command_port = settings.command_port;
    c.data_port = settings.data_port;
    c.up_axis = settings.y_up ? UpAxis::Y : UpAxis::Z;
    c.scale = settings.scale;
    return c;
}

std::string natNetNoAnswerText(const NatNetClientConfig& config) {
    return "NatNet: no answer from " + config.server_address + ":" +
           std::to_string(config.command_port) +
           " \u2014 is Motive streaming, is the address right?";
}

NatNetClient::NatNetClient(NatNetClientConfig config)
    : config_(std::move(config)), version_(config_.version) {}

NatNetClient::~NatNetClient() {
    stop();
}

std::string NatNetClient::name() const {
    if (config_.multicast) {
        return "NatNet " + config_.multicast_group + ":" + std::to_string(config_.data_port);
    }
    return "NatNet unicast " + config_.server_address + ":" + std::to_string(config_.data_port);
}

std::optional<NatNetVersion> NatNetClient::streamVersion() const {
    std::lock_guard lock(version_mutex_);
    return version_;
}

std::optional<NatNetServerInfo> NatNetClient::serverInfo() const {
    std::lock_guard lock(version_mutex_);
    return server_;
}

void NatNetClient::start() {
    if (running_) {
        return;
    }
    const in_addr local = parseAddress(config_.local_address, "local address");
    server_addr_be_ = parseAddress(config_.server_address, "server address").s_addr;
    const in_addr group =
        config_.multicast ? parseAddress(config_.multicast_group, "multicast group") : in_addr{};
    data_fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    if (data_fd_ < 0) {
        throw socketError("data socket");
    }
    const int one = 1;
    // Several clients on one machine (Motive's own tools, a second station) share the port.
    ::setsockopt(data_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    const int buffer = 1 << 20;
    ::setsockopt(data_fd_, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
    sockaddr_in bind_addr{};
    bind_addr.sin_family = AF_INET;
    bind_addr.sin_port = htons(config_.data_port);
    // Multicast: bound to the group, not 0.0.0.0, so the port takes the group's datagrams only.
    bind_addr.sin_addr.s_addr = config_.multicast ? group.s_addr : local.s_addr;
    if (::bind(data_fd_, reinterpret_cast<sockaddr*>(&bind_addr), sizeof bind_addr) != 0) {
        const auto e = socketError("bind data port " + std::to_string(config_.data_port));
        ::close(data_fd_);
        data_fd_ = -1;
        throw e;
    }
    sockaddr_in bound{};
    socklen_t len = sizeof bound;
    ::getsockname(data_fd_, reinterpret_cast<sockaddr*>(&bound), &len);
    bound_data_port_ = ntohs(bound.sin_port);
    if (config_.multicast) {
        ip_mreq mreq{};
        mreq.imr_multiaddr = group;
        mreq.imr_interface = local;
        if (::setsockopt(data_fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mreq, sizeof mreq) != 0) {
            const auto e = socketError("join multicast group " + config_.multicast_group);
            ::close(data_fd_);
            data_fd_ = -1;
            throw e;
        }
    }
    if (config_.send_connect) {
        command_fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        if (command_fd_ >= 0) {
            sockaddr_in c{};
            c.sin_family = AF_INET;
            c.sin_port = 0;
            c.sin_addr = local;
            if (::bind(command_fd_, reinterpret_cast<sockaddr*>(&c), sizeof c) != 0) {
                ::close(command_fd_);
                command_fd_ = -1;
            }
        }
        if (command_fd_ < 0) {
            setError(std::string("command socket: ") + std::strerror(errno));
        }
    }
    running_ = true;
    thread_ = std::thread([this] { loop(); });
}

void NatNetClient::stop() {
    if (!running_.exchange(false)) {
        return;
    }
    if (thread_.joinable()) {
        thread_.join();
    }
    if (command_fd_ >= 0) {
        sendRequest(NatNetMessage::Disconnect);  // a unicast server stops streaming to us now
    }
    connected_ = false;
    if (data_fd_ >= 0) {
        ::close(data_fd_);
        data_fd_ = -1;
    }
    if (command_fd_ >= 0) {
        ::close(command_fd_);
        command_fd_ = -1;
    }
}

std::vector<NatNetBodyName> NatNetClient::modelDefinitions() const {
    std::lock_guard lock(version_mutex_);
    return models_.value_or(std::vector<NatNetBodyName>{});
}

void NatNetClient::sendRequest(NatNetMessage id) {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(config_.command_port);
    to.sin_addr.s_addr = server_addr_be_;
    const auto msg = encodeNatNetRequest(id);
    ::sendto(command_fd_, msg.data(), msg.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
}

void NatNetClient::renumber(MocapFrame& frame) const {
    std::lock_guard lock(version_mutex_);
    std::erase_if(frame.bodies, [&](RigidBodyPose& b) {
        if (models_) {
            for (const NatNetBodyName& m : *models_) {
                if (m.id != b.id) {
                    continue;
                }
                for (const NatNetBodyName& want : config_.rigid_bodies) {
                    if (want.name == m.name) {
                        b.id = want.id;
                        return false;
                    }
                }
            }
        }
        // Not one of the named bodies: dropped when it would pass for one of their vehicles.
        return std::any_of(config_.rigid_bodies.begin(), config_.rigid_bodies.end(),
                           [&](const NatNetBodyName& want) { return want.id == b.id; });
    });
}

void NatNetClient::sendConnect() {
    if (command_fd_ < 0) {
        return;
    }
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(config_.command_port);
    if (::inet_pton(AF_INET, config_.server_address.c_str(), &to.sin_addr) != 1) {
        setError("server address '" + config_.server_address + "' is not an IPv4 address");
        return;
    }
    const auto msg = encodeNatNetConnect(config_.version.value_or(NatNetVersion{4, 1}));
    if (::sendto(command_fd_, msg.data(), msg.size(), 0, reinterpret_cast<sockaddr*>(&to),
                 sizeof to) < 0) {
        setError(std::string("send NAT_CONNECT: ") + std::strerror(errno));
    }
}

void NatNetClient::sendPeriodic() {
    if (command_fd_ < 0) {
        return;
    }
    if (!connected_) {
        sendConnect();
    } else if (!config_.multicast) {
        sendRequest(NatNetMessage::KeepAlive);
    }
    if (!config_.rigid_bodies.empty() && connected_ && modelDefinitions().empty()) {
        sendRequest(NatNetMessage::RequestModelDef);  // names to streaming ids
    }
}

void NatNetClient::loop() {
    // NatNet frames are far below the 64 KiB a UDP datagram can hold.
    std::array<uint8_t, 65536> buffer{};
    const auto first_connect = std::chrono::steady_clock::now();
    auto next_connect = first_connect;
    last_heard_ = {};
    silence_reported_ = false;
    last_frame_ = {};
    no_frames_reported_ = false;
    while (running_) {
        if (config_.send_connect && std::chrono::steady_clock::now() >= next_connect) {
            sendPeriodic();
            next_connect = std::chrono::steady_clock::now() + config_.keep_alive;
        }
        if (config_.send_connect && command_fd_ >= 0) {
            checkAnswer(first_connect);
        }
        std::array<pollfd, 2> fds{};
        nfds_t n = 0;
        fds[n++] = pollfd{data_fd_, POLLIN, 0};
        if (command_fd_ >= 0) {
            fds[n++] = pollfd{command_fd_, POLLIN, 0};
        }
        const int rc = ::poll(fds.data(), n, 50);
        if (rc < 0) {
            if (errno == EINTR) {
                continue;
            }
            setError(std::string("poll: ") + std::strerror(errno));
            break;
        }
        for (nfds_t i = 0; i < n; ++i) {
            if ((fds[i].revents & POLLIN) != 0) {
                receive(fds[i].fd, fds[i].fd == command_fd_, buffer);
            }
        }
    }
}

void NatNetClient::checkAnswer(std::chrono::steady_clock::time_point first_connect) {
    const auto since = std::max(first_connect, last_heard_);
    if (!silence_reported_ && std::chrono::steady_clock::now() - since >= config_.answer_timeout) {
        // Said once per silence; the connect goes on being repeated every keep_alive (the
        // server may have restarted, with another stream version).
        silence_reported_ = true;
        connected_ = false;
        setError(natNetNoAnswerText(config_));
        return;
    }
    const bool answered = last_heard_ != std::chrono::steady_clock::time_point{};
    if (answered && !silence_reported_ && !no_frames_reported_ &&
        std::chrono::steady_clock::now() - std::max(answered_since_, last_frame_) >=
            config_.answer_timeout) {
        // Server info but no frames: usually multicast vs. unicast, or the wrong interface.
        no_frames_reported_ = true;
        setError("NatNet: " + config_.server_address +
                 " answers, but no frames reach this machine \u2014 check Motive's Transmission "
                 "Type (multicast/unicast), its Local Interface and interface_ip");
    }
}

void NatNetClient::receive(int fd, bool command, std::span<uint8_t> buffer) {
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t got =
        ::recvfrom(fd, buffer.data(), buffer.size(), 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (got <= 0) {
        return;
    }
    const std::span<const uint8_t> bytes(buffer.data(), static_cast<std::size_t>(got));
    if (fromServer(from, command, bytes)) {
        if (last_heard_ == std::chrono::steady_clock::time_point{} || silence_reported_) {
            answered_since_ = std::chrono::steady_clock::now();  // frames are due from here
        }
        last_heard_ = std::chrono::steady_clock::now();
        if (silence_reported_) {
            silence_reported_ = false;
            setError("NatNet: " + config_.server_address + " answers again");
        }
        if (bytes.size() >= 2 &&
            (bytes[0] | bytes[1] << 8) == static_cast<int>(NatNetMessage::FrameOfData)) {
            last_frame_ = last_heard_;
            if (no_frames_reported_) {
                no_frames_reported_ = false;
                setError("NatNet: frames from " + config_.server_address + " again");
            }
        }
        handleDatagram(bytes);
        return;
    }
    ++foreign_;
    if (from.sin_addr.s_addr != last_stranger_be_ || from.sin_port != last_stranger_port_be_) {
        last_stranger_be_ = from.sin_addr.s_addr;
        last_stranger_port_be_ = from.sin_port;
        char text[INET_ADDRSTRLEN] = {};
        ::inet_ntop(AF_INET, &from.sin_addr, text, sizeof text);
        setError("dropped datagrams from " + std::string(text) + ":" +
                 std::to_string(ntohs(from.sin_port)) + ": not the NatNet server " +
                 config_.server_address);
    }
}

bool NatNetClient::fromServer(const sockaddr_in& from, bool command,
                              std::span<const uint8_t> bytes) {
    if (from.sin_addr.s_addr != server_addr_be_) {
        return false;
    }
    // Motive sends frames from a port of its choosing; its answers come from the command port.
    // Server info decides the stream version, so only the port the connect went to may send it.
    const bool serverInfo = bytes.size() >= 2 && (bytes[0] | bytes[1] << 8) ==
                                                     static_cast<int>(NatNetMessage::ServerInfo);
    return !serverInfo || (command && ntohs(from.sin_port) == config_.command_port);
}

void NatNetClient::handleDatagram(std::span<const uint8_t> bytes, Nanos received) {
    std::optional<NatNetVersion> version = streamVersion();
    NatNetDecoded d;
    if (version) {
        d = decodeNatNet(bytes, *version);
    } else {
        // Not known yet: the two frame layouts differ in the 4.1 section byte counts, so at
        // most one of them parses exactly.
        for (const NatNetVersion candidate : {NatNetVersion{4, 1}, NatNetVersion{3, 0}}) {
            d = decodeNatNet(bytes, candidate);
            if (d.kind != NatNetDecoded::Kind::Malformed) {
                if (d.kind == NatNetDecoded::Kind::Frame) {
                    std::lock_guard lock(version_mutex_);
                    version_ = candidate;
                }
                break;
            }
        }
    }
    switch (d.kind) {
        case NatNetDecoded::Kind::Malformed:
            countMalformed(d.error);
            return;
        case NatNetDecoded::Kind::ServerInfo: {
            std::lock_guard lock(version_mutex_);
            if (!connected_) {
                order_.reset();  // a new session: the server may count from 1 again
            }
            connected_ = true;
            server_ = d.server;
            if (!config_.version && d.server.nat_net_version[0] != 0) {
                version_ = NatNetVersion{d.server.nat_net_version[0], d.server.nat_net_version[1]};
            }
            break;
        }
        case NatNetDecoded::Kind::ModelDef: {
            std::lock_guard lock(version_mutex_);
            models_ = std::move(d.body_names);
            break;
        }
        case NatNetDecoded::Kind::Other:
            break;
        case NatNetDecoded::Kind::Frame: {
            MocapFrame f = std::move(d.frame);
            f.received = received == Nanos{0} ? now() : received;
            if (!inOrder(f)) {
                return;
            }
            f.latency_s = serverLatency(d.info);
            for (RigidBodyPose& b : f.bodies) {
                b = toZUp(b, config_.up_axis, config_.scale);
            }
            if (!config_.rigid_bodies.empty()) {
                renumber(f);
            }
            deliver(f);
            return;
        }
    }
    countIgnored();
}

std::optional<double> NatNetClient::serverLatency(const NatNetFrameInfo& info) const {
    std::lock_guard lock(version_mutex_);
    if (!server_ || !server_->connection || server_->connection->clock_hz == 0 ||
        info.camera_mid_exposure == 0 || info.transmit < info.camera_mid_exposure) {
        return std::nullopt;
    }
    return static_cast<double>(info.transmit - info.camera_mid_exposure) /
           static_cast<double>(server_->connection->clock_hz);
}

bool NatNetClient::inOrder(const MocapFrame& frame) {
    FrameOrder::Verdict verdict;
    {
        std::lock_guard lock(version_mutex_);
        verdict = order_.check(frame.frame_number, frame.received);
    }
    switch (verdict) {
        case FrameOrder::Verdict::New:
            return true;
        case FrameOrder::Verdict::Repeat:
            countRepeated();
            return false;
        case FrameOrder::Verdict::Backwards:
            countBackwards();
            return false;
    }
    return false;
}

RigidBodyPose NatNetClient::toZUp(const RigidBodyPose& pose, UpAxis axis, double scale) {
    RigidBodyPose out = pose;
    out.position_m = pose.position_m * static_cast<float>(scale);
    out.mean_error_m = pose.mean_error_m * static_cast<float>(scale);
    if (axis == UpAxis::Y) {
        const ns::Quat& r = yUpToZUp();
        out.position_m = r * out.position_m;
        // Both the world and the body axes are Motive's Y-up ones: change basis on both sides.
        out.q_mv = (r * pose.q_mv * r.conjugate()).normalized();
    }
    return out;
}

}  // namespace ns::station
