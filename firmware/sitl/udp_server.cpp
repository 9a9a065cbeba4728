#include "firmware/sitl/udp_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ns::sitl {

UdpServer::UdpServer(const std::string& bind_address, std::uint16_t base_port, std::size_t count,
                     Handler handler)
    : handler_(std::move(handler)), clients_(count) {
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
        const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
        if (fd < 0) {
            cleanup();
            throw std::runtime_error(std::string("UDP: socket: ") + std::strerror(errno));
        }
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
    return vehicle < clients_.size() && clients_[vehicle].valid;
}

bool UdpServer::send(std::size_t vehicle, const crtp::Packet& packet) {
    Client c;
    {
        std::lock_guard lock(mutex_);
        if (vehicle >= clients_.size() || !clients_[vehicle].valid) {
            return false;
        }
        c = clients_[vehicle];
    }
    std::array<std::uint8_t, crtp::kMaxWireBytes> wire{};
    const std::size_t n = crtp::packetToBytes(packet, wire);
    if (n == 0) {
        return false;
    }
    sockaddr_in sa{};
    sa.sin_family = AF_INET;
    sa.sin_addr.s_addr = c.addr_be;
    sa.sin_port = c.port_be;
    const ssize_t sent = ::sendto(fds_[vehicle], wire.data(), n, MSG_DONTWAIT,
                                  reinterpret_cast<sockaddr*>(&sa), sizeof sa);
    if (sent == static_cast<ssize_t>(n)) {
        ++out_;
        return true;
    }
    return false;
}

void UdpServer::loop() {
    std::vector<pollfd> polls(fds_.size() + 1);
    for (std::size_t i = 0; i < fds_.size(); ++i) {
        polls[i] = {fds_[i], POLLIN, 0};
    }
    polls.back() = {wake_[0], POLLIN, 0};
    std::array<std::uint8_t, 64> buf{};
    while (running_) {
        if (::poll(polls.data(), polls.size(), 100) <= 0) {
            continue;
        }
        for (std::size_t i = 0; i < fds_.size(); ++i) {
            if ((polls[i].revents & POLLIN) == 0) {
                continue;
            }
            for (;;) {
                sockaddr_in from{};
                socklen_t len = sizeof from;
                const ssize_t n = ::recvfrom(fds_[i], buf.data(), buf.size(), MSG_DONTWAIT,
                                             reinterpret_cast<sockaddr*>(&from), &len);
                if (n < 0) {
                    break;
                }
                ++in_;
                if (n == 1 && buf[0] == 0xFF) {
                    // cflib's scan probe: any answer means "a vehicle is here".
                    ++probes_;
                    const std::uint8_t null_packet = 0xF3;
                    ::sendto(fds_[i], &null_packet, 1, MSG_DONTWAIT,
                             reinterpret_cast<sockaddr*>(&from), len);
                    continue;
                }
                const auto packet = crtp::packetFromBytes(
                    std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)));
                if (!packet) {
                    ++bad_;
                    continue;
                }
                {
                    std::lock_guard lock(mutex_);
                    clients_[i] = {true, from.sin_addr.s_addr, from.sin_port};
                }
                handler_(i, *packet);
            }
        }
    }
}

}  // namespace ns::sitl
