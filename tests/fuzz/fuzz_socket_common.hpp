#pragma once
// Shared by the fuzz targets over the simulator's UDP sockets (docs/fuzzing.md): plain loopback
// client sockets that send datagrams to a server on an ephemeral port and collect what comes
// back. The servers run their own receive threads, exactly as `nanoswarm-sim serve` does.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

namespace ns::fuzz {

class LoopbackClient {
public:
    LoopbackClient() {
        fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    }
    ~LoopbackClient() { ::close(fd_); }
    LoopbackClient(const LoopbackClient&) = delete;
    LoopbackClient& operator=(const LoopbackClient&) = delete;

    void send(std::uint16_t port, const std::uint8_t* data, std::size_t size) const {
        sockaddr_in to{};
        to.sin_family = AF_INET;
        to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        to.sin_port = htons(port);
        ::sendto(fd_, data, size, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    }
    // The next datagram within timeout_ms; empty (and false) if none came.
    bool receive(std::vector<std::uint8_t>& out, int timeout_ms) const {
        pollfd p{fd_, POLLIN, 0};
        if (::poll(&p, 1, timeout_ms) <= 0) {
            return false;
        }
        out.resize(65536);
        const ssize_t n = ::recv(fd_, out.data(), out.size(), MSG_DONTWAIT);
        out.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
        return n >= 0;
    }
    void drain() const {
        std::vector<std::uint8_t> b;
        while (receive(b, 0)) {
        }
    }

private:
    int fd_ = -1;
};

// Waits (at most timeout) until done() holds.
template <class F>
bool waitFor(F done, std::chrono::milliseconds timeout = std::chrono::milliseconds(2000)) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (!done()) {
        if (std::chrono::steady_clock::now() > until) {
            return false;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    return true;
}

}  // namespace ns::fuzz
