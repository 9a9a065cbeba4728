#include "app/sim/udp_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <linux/errqueue.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ns::sim {

std::string UdpEndpoint::toString() const {
    char text[INET_ADDRSTRLEN] = {};
    in_addr a{};
    a.s_addr = addr_be;
    ::inet_ntop(AF_INET, &a, text, sizeof text);
    return std::string(text) + ":" + std::to_string(ntohs(port_be));
}

UdpServer::UdpServer(const std::string& bind_address, std::uint16_t base_port, std::size_t count,
                     Handler handler, std::chrono::milliseconds owner_timeout)
    : handler_(std::move(handler)),
      owner_timeout_(owner_timeout),
      links_(count),
      owner_changes_(std::make_unique<std::atomic<std::uint64_t>[]>(count)) {
    in_addr addr{};
    if (inet_pton(AF_INET, bind_address.c_str(), &addr) != 1) {
        throw std::runtime_error("UDP: '" + bind_address + "' is not an IPv4 address");
    }
    auto cleanup = [this] {
        for (int fd : fds_) {
            ::close(fd);
        }
        fds_.clear();
    };
    for (std::size_t i = 0; i < count; ++i) {
        const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        if (fd < 0) {
            cleanup();
            throw std::runtime_error(std::string("UDP: socket: ") + std::strerror(errno));
        }
        // ICMP errors for our replies land in the error queue: how a closed client is noticed.
        const int one = 1;
        ::setsockopt(fd, IPPROTO_IP, IP_RECVERR, &one, sizeof one);
        sockaddr_in sa{};
        sa.sin_family = AF_INET;
        sa.sin_addr = addr;
        const unsigned port = base_port == 0 ? 0u : base_port + i;
        if (port > 65535) {
            ::close(fd);
            cleanup();
            throw std::runtime_error("UDP: port range beyond 65535");
        }
        sa.sin_port = htons(static_cast<std::uint16_t>(port));
        if (::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) != 0) {
            const std::string why = std::strerror(errno);
            ::close(fd);
            cleanup();
            throw std::runtime_error("UDP: cannot bind " + bind_address + ":" +
                                     std::to_string(port) + ": " + why);
        }
        socklen_t len = sizeof sa;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
        fds_.push_back(fd);
        ports_.push_back(ntohs(sa.sin_port));
    }
    if (::pipe(wake_) != 0) {
        cleanup();
        throw std::runtime_error("UDP: pipe failed");
    }
    thread_ = std::thread([this] { loop(); });
}

UdpServer::~UdpServer() {
    running_ = false;
    const char b = 1;
    [[maybe_unused]] ssize_t r = ::write(wake_[1], &b, 1);
    if (thread_.joinable()) {
        thread_.join();
    }
    for (int fd : fds_) {
        ::close(fd);
    }
    ::close(wake_[0]);
    ::close(wake_[1]);
}

bool UdpServer::hasClient(std::size_t vehicle) const {
    std::lock_guard lock(mutex_);
    return vehicle < links_.size() && links_[vehicle].owned;
}

UdpLinkStatus UdpServer::linkStatus(std::size_t vehicle) const {
    std::lock_guard lock(mutex_);
    const Link& link = links_.at(vehicle);
    UdpLinkStatus s = link.status;
    s.owner = link.owned ? std::optional<UdpEndpoint>(link.owner) : std::nullopt;
    return s;
}

bool UdpServer::send(std::size_t vehicle, const crtp::Packet& packet) {
    UdpEndpoint to;
    {
        std::lock_guard lock(mutex_);
        if (vehicle >= links_.size() || !links_[vehicle].owned) {
            return false;
        }
        to = links_[vehicle].owner;
    }
    std::array<std::uint8_t, crtp::kMaxWireBytes> wire{};
    const std::size_t n = crtp::packetToBytes(packet, wire);
    if (n == 0) {
        return false;
    }
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = to.addr_be;
    sa.sin_port = to.port_be;
    ssize_t sent = ::sendto(fds_[vehicle], wire.data(), n, MSG_DONTWAIT,
                            reinterpret_cast<sockaddr*>(&sa), sizeof sa);
    if (sent < 0 && errno == ECONNREFUSED) {
        // An ICMP error of an earlier reply is reported once, by whichever call comes next:
        // this datagram was not sent. The error itself is read from the error queue.
        sent = ::sendto(fds_[vehicle], wire.data(), n, MSG_DONTWAIT,
                        reinterpret_cast<sockaddr*>(&sa), sizeof sa);
    }
    if (sent == static_cast<ssize_t>(n)) {
        ++out_;
        return true;
    }
    return false;
}

bool UdpServer::admit(std::size_t vehicle, const UdpEndpoint& from, bool takes_over) {
    const auto now = SteadyClock::now();
    std::lock_guard lock(mutex_);
    Link& link = links_[vehicle];
    const bool free = !link.owned || now - link.last_heard > owner_timeout_;
    if (link.owned && link.owner == from) {
        link.last_heard = now;
        return true;
    }
    if (!free) {
        ++link.status.foreign;
        link.status.last_foreign = from;
        ++foreign_;
        return false;
    }
    if (takes_over) {
        // A scan probe asks "is anybody there?" and must not take the link (cfclient scans
        // from a throw-away socket before it connects from another one).
        link.owned = true;
        link.owner = from;
        link.last_heard = now;
        ++link.status.owner_changes;
        owner_changes_[vehicle].store(link.status.owner_changes, std::memory_order_release);
    }
    return true;
}

void UdpServer::readErrors(std::size_t vehicle) {
    for (;;) {
        sockaddr_in dest{};
        std::array<std::uint8_t, 256> control{};
        std::array<std::uint8_t, 64> payload{};
        iovec iov{payload.data(), payload.size()};
        msghdr msg{};
        msg.msg_name = &dest;
        msg.msg_namelen = sizeof dest;
        msg.msg_iov = &iov;
        msg.msg_iovlen = 1;
        msg.msg_control = control.data();
        msg.msg_controllen = control.size();
        if (::recvmsg(fds_[vehicle], &msg, MSG_ERRQUEUE | MSG_DONTWAIT) < 0) {
            return;
        }
        bool unreachable = false;
        for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
            if (c->cmsg_level != IPPROTO_IP || c->cmsg_type != IP_RECVERR) {
                continue;
            }
            sock_extended_err e{};
            std::memcpy(&e, CMSG_DATA(c), sizeof e);
            unreachable = unreachable || (e.ee_origin == SO_EE_ORIGIN_ICMP && e.ee_type == 3);
        }
        // msg_name is where the failed datagram went: only the owner's own port counts.
        const UdpEndpoint gone{dest.sin_addr.s_addr, dest.sin_port};
        std::lock_guard lock(mutex_);
        Link& link = links_[vehicle];
        if (unreachable && link.owned && link.owner == gone) {
            link.owned = false;
            ++link.status.owner_gone;
        }
    }
}

void UdpServer::receive(std::size_t vehicle) {
    // A bounded batch per socket and poll round: a flood on one vehicle's port must not keep the
    // thread from the others.
    constexpr int kBatch = 256;
    std::array<std::uint8_t, 64> buf{};
    for (int k = 0; k < kBatch; ++k) {
        sockaddr_in sa{};
        socklen_t len = sizeof sa;
        const ssize_t n = ::recvfrom(fds_[vehicle], buf.data(), buf.size(), MSG_DONTWAIT,
                                     reinterpret_cast<sockaddr*>(&sa), &len);
        if (n < 0) {
            if (errno == ECONNREFUSED) {
                continue;  // a pending ICMP error reported once; its details are in readErrors
            }
            return;
        }
        ++in_;
        const UdpEndpoint from{sa.sin_addr.s_addr, sa.sin_port};
        if (n == 1 && buf[0] == 0xFF) {
            // cflib's scan probe: any answer means "a vehicle is here" (not while it is owned
            // by somebody else: then the prober gets nothing, like every other stranger).
            ++probes_;
            if (admit(vehicle, from, false)) {
                const std::uint8_t null_packet = 0xF3;
                ::sendto(fds_[vehicle], &null_packet, 1, MSG_DONTWAIT,
                         reinterpret_cast<sockaddr*>(&sa), len);
            }
            continue;
        }
        const auto packet = crtp::packetFromBytes(
            std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)));
        if (!packet) {
            ++bad_;
            continue;
        }
        if (admit(vehicle, from, true)) {
            handler_(vehicle, *packet);
        }
    }
}

void UdpServer::loop() {
    std::vector<pollfd> polls(fds_.size() + 1);
    for (std::size_t i = 0; i < fds_.size(); ++i) {
        polls[i] = {fds_[i], POLLIN, 0};
    }
    polls.back() = {wake_[0], POLLIN, 0};
    while (running_) {
        if (::poll(polls.data(), polls.size(), 100) <= 0) {
            continue;
        }
        for (std::size_t i = 0; i < fds_.size(); ++i) {
            if ((polls[i].revents & POLLERR) != 0) {
                readErrors(i);
            }
            if ((polls[i].revents & POLLIN) != 0) {
                receive(i);
            }
        }
    }
}

}  // namespace ns::sim
