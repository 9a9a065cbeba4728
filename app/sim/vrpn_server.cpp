#include "app/sim/vrpn_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ns::sim {
namespace {

constexpr std::size_t kCookieBytes = 24;
constexpr char kCookie[] = "vrpn: ver. 07.35  0";
constexpr char kMajor[] = "vrpn: ver. 07.";
constexpr std::int32_t kSenderDescription = -1;
constexpr std::int32_t kTypeDescription = -2;
constexpr std::int32_t kPosQuatType = 0;  // our only type's id
constexpr char kPosQuatName[] = "vrpn_Tracker Pos_Quat";
// A client this far behind (about 4 s of 50 vehicles at 100 Hz) is dropped, not buffered for.
constexpr std::size_t kMaxPending = 1u << 20;
constexpr std::size_t kMaxClients = 16;

// Written by index into a resized vector: GCC 12 warns (-Wstringop-overflow) about the
// push_back of a byte into a fresh vector, wrongly.
void u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    const std::size_t at = out.size();
    out.resize(at + 4);
    for (std::size_t i = 0; i < 4; ++i) {
        out[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
    }
}

void f64(std::vector<std::uint8_t>& out, double v) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    u32(out, static_cast<std::uint32_t>(bits >> 32));
    u32(out, static_cast<std::uint32_t>(bits));
}

// One message: the 24-byte header (length counts it and the payload before padding), the
// payload padded to 8 bytes.
void message(std::vector<std::uint8_t>& out, double time_s, std::int32_t sender, std::int32_t type,
             const std::vector<std::uint8_t>& payload) {
    const double whole = std::floor(std::max(time_s, 0.0));
    u32(out, static_cast<std::uint32_t>(24 + payload.size()));
    u32(out, static_cast<std::uint32_t>(whole));
    u32(out, static_cast<std::uint32_t>(std::lround((time_s - whole) * 1e6)) % 1000000u);
    u32(out, static_cast<std::uint32_t>(sender));
    u32(out, static_cast<std::uint32_t>(type));
    u32(out, 0);
    out.insert(out.end(), payload.begin(), payload.end());
    out.resize(out.size() + (8 - payload.size() % 8) % 8, 0);
}

void describe(std::vector<std::uint8_t>& out, std::int32_t kind, std::int32_t id,
              const std::string& name) {
    std::vector<std::uint8_t> payload;
    u32(payload, static_cast<std::uint32_t>(name.size() + 1));
    payload.insert(payload.end(), name.begin(), name.end());
    payload.push_back(0);
    message(out, 0.0, id, kind, payload);
}

}  // namespace

VrpnTrackerServer::VrpnTrackerServer(const std::string& bind_address, std::uint16_t port,
                                     std::vector<natnet::BodyDescription> trackers)
    : trackers_(std::move(trackers)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    if (::inet_pton(AF_INET, bind_address.c_str(), &a.sin_addr) != 1) {
        throw std::runtime_error("VRPN: bind address '" + bind_address + "' is not IPv4");
    }
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const int one = 1;
    // A restarted serve must get its port back while the old connections are in TIME_WAIT.
    ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (listen_fd_ < 0 || ::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::listen(listen_fd_, 8) != 0) {
        const std::string why = std::strerror(errno);
        if (listen_fd_ >= 0) {
            ::close(listen_fd_);
        }
        throw std::runtime_error("VRPN: cannot listen on " + bind_address + ":" +
                                 std::to_string(port) + ": " + why);
    }
    socklen_t len = sizeof a;
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    running_ = true;
    thread_ = std::thread([this] { loop(); });
}

VrpnTrackerServer::~VrpnTrackerServer() {
    running_ = false;
    if (thread_.joinable()) {
        thread_.join();
    }
    for (Client& c : clients_) {
        ::close(c.fd);
    }
    ::close(listen_fd_);
}

std::size_t VrpnTrackerServer::clientCount() const {
    std::lock_guard lock(mutex_);
    return clients_.size();
}

void VrpnTrackerServer::send(const natnet::Frame& frame) {
    std::vector<std::uint8_t> bytes;
    std::uint64_t reports = 0;
    for (const natnet::RigidBody& b : frame.bodies) {
        for (std::size_t k = 0; k < trackers_.size(); ++k) {
            if (trackers_[k].id != b.id || !b.tracked) {
                continue;
            }
            std::vector<std::uint8_t> payload;
            u32(payload, 0);  // sensor 0 of the vehicle's own tracker
            u32(payload, 0);  // padding to the doubles' alignment
            for (float v : {b.x, b.y, b.z, b.qx, b.qy, b.qz, b.qw}) {
                f64(payload, v);
            }
            message(bytes, frame.timestamp_s, static_cast<std::int32_t>(k), kPosQuatType, payload);
            ++reports;
        }
    }
    std::lock_guard lock(mutex_);
    for (Client& c : clients_) {
        if (c.greeted && c.fd >= 0) {
            c.out.insert(c.out.end(), bytes.begin(), bytes.end());
            writeTo(c);
            reports_ += reports;
        }
    }
}

void VrpnTrackerServer::loop() {
    std::vector<pollfd> fds;
    while (running_) {
        {
            std::lock_guard lock(mutex_);
            fds.assign(1, pollfd{listen_fd_, POLLIN, 0});
            for (const Client& c : clients_) {
                fds.push_back(
                    {c.fd, static_cast<short>(POLLIN | (c.out.empty() ? 0 : POLLOUT)), 0});
            }
        }
        ::poll(fds.data(), fds.size(), 10);
        std::lock_guard lock(mutex_);
        if ((fds[0].revents & POLLIN) != 0) {
            accept();
        }
        for (std::size_t i = 1; i < fds.size() && i - 1 < clients_.size(); ++i) {
            Client& c = clients_[i - 1];
            if ((fds[i].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
                readFrom(c);
            }
            if (c.fd >= 0 && (fds[i].revents & POLLOUT) != 0) {
                writeTo(c);
            }
        }
        std::erase_if(clients_, [](const Client& c) { return c.fd < 0; });
    }
}

void VrpnTrackerServer::accept() {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) {
        return;
    }
    if (clients_.size() >= kMaxClients) {
        ::close(fd);
        return;
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    Client c;
    c.fd = fd;
    c.out.assign(kCookie, kCookie + sizeof kCookie - 1);
    c.out.resize(kCookieBytes, 0);
    clients_.push_back(std::move(c));
    writeTo(clients_.back());
}

void VrpnTrackerServer::readFrom(Client& c) {
    std::uint8_t buf[4096];
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
        ::close(c.fd);
        c.fd = -1;
        return;
    }
    if (n < 0 || c.greeted) {
        return;  // after the cookie the client's messages (its descriptions) are not needed
    }
    c.in.insert(c.in.end(), buf, buf + n);
    if (c.in.size() < kCookieBytes) {
        return;
    }
    if (std::memcmp(c.in.data(), kMajor, sizeof kMajor - 1) != 0) {
        ::close(c.fd);  // not a VRPN 07 client: VRPN drops those too
        c.fd = -1;
        return;
    }
    c.greeted = true;
    c.in.clear();
    welcome(c);
}

void VrpnTrackerServer::welcome(Client& c) {
    std::vector<std::uint8_t> out;
    for (std::size_t k = 0; k < trackers_.size(); ++k) {
        describe(out, kSenderDescription, static_cast<std::int32_t>(k), trackers_[k].name);
    }
    describe(out, kTypeDescription, kPosQuatType, kPosQuatName);
    c.out.insert(c.out.end(), out.begin(), out.end());
    writeTo(c);
}

void VrpnTrackerServer::writeTo(Client& c) {
    while (!c.out.empty()) {
        const ssize_t n = ::send(c.fd, c.out.data(), c.out.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
        if (n > 0) {
            c.out.erase(c.out.begin(), c.out.begin() + n);
        } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            break;
        } else {
            ::close(c.fd);
            c.fd = -1;
            return;
        }
    }
    if (c.out.size() > kMaxPending) {
        ::close(c.fd);
        c.fd = -1;
    }
}

}  // namespace ns::sim
