#include "radio/udp_connection.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <thread>
#include <vector>

namespace ns::radio {
namespace {

// Socket connected to host:port (so only that peer's datagrams are received).
int connectedSocket(const std::string& host, uint16_t port) {
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* res = nullptr;
    const std::string service = std::to_string(port);
    const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &res);
    if (rc != 0) {
        throw TransportError("udp://" + host + ":" + service +
                             ": cannot resolve host: " + ::gai_strerror(rc));
    }
    int fd = -1;
    std::string last_error = "no address";
    for (addrinfo* a = res; a != nullptr; a = a->ai_next) {
        fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
        if (fd < 0) {
            last_error = std::strerror(errno);
            continue;
        }
        if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
            break;
        }
        last_error = std::strerror(errno);
        ::close(fd);
        fd = -1;
    }
    ::freeaddrinfo(res);
    if (fd < 0) {
        throw TransportError("udp://" + host + ":" + service + ": " + last_error);
    }
    return fd;
}

}  // namespace

// The one receive thread of every UdpConnection: poll() over all their sockets (and a pipe that
// wakes it when the set changes), at least every 50 ms for the silence checks. Started with the
// first connection and kept for the life of the process.
class UdpReceiver {
public:
    static UdpReceiver& instance() {
        static UdpReceiver* r = new UdpReceiver();  // never destroyed: no exit-order races
        return *r;
    }

    void add(UdpConnection* c, int fd) {
        std::lock_guard lock(mutex_);
        links_.push_back({c, fd});
        startLocked();
        wake();
    }

    // Once this returns the thread no longer calls `c` (unless called from a callback of c).
    void remove(UdpConnection* c) {
        std::unique_lock lock(mutex_);
        std::erase_if(links_, [c](const Entry& e) { return e.link == c; });
        if (std::this_thread::get_id() != thread_id_) {
            idle_.wait(lock, [&] { return busy_ != c; });
        }
        wake();
    }

    int threads() const {
        std::lock_guard lock(mutex_);
        return started_ ? 1 : 0;
    }

private:
    struct Entry {
        UdpConnection* link;
        int fd;
    };
    static constexpr auto kTick = std::chrono::milliseconds(50);

    UdpReceiver() {
        if (::pipe2(wake_, O_CLOEXEC | O_NONBLOCK) != 0) {
            throw TransportError(std::string("udp receiver: pipe: ") + std::strerror(errno));
        }
    }

    void startLocked() {
        if (!started_) {
            started_ = true;
            std::thread t([this] { loop(); });
            thread_id_ = t.get_id();
            t.detach();
        }
    }

    void wake() const {
        const char b = 1;
        [[maybe_unused]] const ssize_t n = ::write(wake_[1], &b, 1);  // full pipe: already woken
    }

    // Calls f on c unless c was removed meanwhile; remove() waits while it runs.
    template <typename F>
    void call(UdpConnection* c, F&& f) {
        {
            std::lock_guard lock(mutex_);
            if (std::none_of(links_.begin(), links_.end(),
                             [c](const Entry& e) { return e.link == c; })) {
                return;
            }
            busy_ = c;
        }
        f(*c);
        std::lock_guard lock(mutex_);
        busy_ = nullptr;
        idle_.notify_all();
    }

    void loop() {
        std::vector<pollfd> fds;
        std::vector<UdpConnection*> owners;
        auto next_check = std::chrono::steady_clock::now() + kTick;
        for (;;) {
            fds.assign(1, pollfd{wake_[0], POLLIN, 0});
            owners.assign(1, nullptr);
            {
                std::lock_guard lock(mutex_);
                for (const Entry& e : links_) {
                    fds.push_back(pollfd{e.fd, POLLIN, 0});
                    owners.push_back(e.link);
                }
            }
            const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(
                next_check - std::chrono::steady_clock::now());
            const int ready =
                ::poll(fds.data(), fds.size(), std::max(0, static_cast<int>(wait.count())));
            if (ready > 0) {
                if (fds[0].revents != 0) {
                    char drain[64];
                    while (::read(wake_[0], drain, sizeof drain) > 0) {
                    }
                }
                for (std::size_t i = 1; i < fds.size(); ++i) {
                    if ((fds[i].revents & (POLLIN | POLLERR)) != 0) {
                        call(owners[i], [](UdpConnection& c) { c.onReadable(); });
                    }
                }
            }
            if (std::chrono::steady_clock::now() >= next_check) {
                next_check = std::chrono::steady_clock::now() + kTick;
                for (std::size_t i = 1; i < owners.size(); ++i) {
                    call(owners[i], [](UdpConnection& c) { c.checkSilence(); });
                }
            }
        }
    }

    mutable std::mutex mutex_;
    std::condition_variable idle_;
    std::vector<Entry> links_;
    UdpConnection* busy_ = nullptr;  // whose callback runs now
    bool started_ = false;
    std::thread::id thread_id_;
    int wake_[2] = {-1, -1};
};

UdpConnection::UdpConnection(UdpConfig config) : config_(std::move(config)) {
    fd_ = connectedSocket(config_.host, config_.port);
    running_ = true;
    UdpReceiver::instance().add(this, fd_.load());
}

int UdpConnection::receiveThreads() {
    return UdpReceiver::instance().threads();
}

std::unique_ptr<UdpConnection> UdpConnection::open(const Uri& uri) {
    if (uri.scheme != UriScheme::Udp) {
        throw TransportError("not a udp:// URI: " + formatUri(uri));
    }
    UdpConfig c;
    c.host = uri.host;
    c.port = uri.port;
    return std::make_unique<UdpConnection>(c);
}

UdpConnection::~UdpConnection() {
    close();
}

void UdpConnection::close() {
    if (running_.exchange(false)) {
        UdpReceiver::instance().remove(this);
    }
    if (const int fd = fd_.exchange(-1); fd >= 0) {
        ::close(fd);
    }
    setState(LinkState::Disconnected, "closed");
}

bool UdpConnection::send(const ns::crtp::Packet& packet, Priority) {
    std::array<uint8_t, ns::crtp::kMaxWireBytes> wire{};
    const std::size_t n = ns::crtp::packetToBytes(packet, wire);
    const int fd = fd_.load();
    if (n == 0 || fd < 0) {
        return false;
    }
    const ssize_t sent = ::send(fd, wire.data(), n, MSG_NOSIGNAL);
    std::lock_guard lock(mutex_);
    ++stats_.transfers;
    if (sent != static_cast<ssize_t>(n)) {
        ++stats_.failed;
        ++stats_.consecutive_failures;
        return false;
    }
    ++stats_.packets_sent;
    return true;
}

void UdpConnection::checkSilence() {
    std::unique_lock lock(mutex_);
    const bool silent = config_.silence_timeout.count() > 0 && state_ == LinkState::Connected &&
                        std::chrono::steady_clock::now() - last_rx_ > config_.silence_timeout;
    lock.unlock();
    if (silent) {
        setState(LinkState::Lost,
                 "no datagram for " + std::to_string(config_.silence_timeout.count()) + " ms");
    }
}

void UdpConnection::onReadable() {
    // A few datagrams per wake-up, never blocking: the thread serves every link.
    std::array<uint8_t, 64> buf{};
    const int fd = fd_.load();
    for (int k = 0; k < 16; ++k) {
        const ssize_t n = ::recv(fd, buf.data(), buf.size(), MSG_DONTWAIT);
        if (n < 0) {
            if (errno == ECONNREFUSED) {
                // ICMP port unreachable from a previous send: nothing listens there.
                setState(LinkState::Lost, "udp://" + config_.host + ":" +
                                              std::to_string(config_.port) +
                                              ": connection refused (is the simulator running?)");
                continue;
            }
            return;  // EAGAIN: read all there was
        }
        const auto packet = ns::crtp::packetFromBytes(
            std::span<const uint8_t>(buf.data(), static_cast<std::size_t>(n)));
        if (packet) {
            deliver(*packet);
        }  // else: empty or oversize datagram, not CRTP
    }
}

void UdpConnection::deliver(const ns::crtp::Packet& packet) {
    std::function<void(const ns::crtp::Packet&)> handler;
    {
        std::lock_guard lock(mutex_);
        last_rx_ = std::chrono::steady_clock::now();
        ++stats_.packets_received;
        stats_.consecutive_failures = 0;
        handler = handler_;
        if (!handler) {
            if (rx_.size() >= config_.receive_capacity) {
                rx_.pop_front();
            }
            rx_.push_back(packet);
        }
    }
    setState(LinkState::Connected, "datagram received");
    if (handler) {
        handler(packet);
    } else {
        cv_.notify_one();
    }
}

void UdpConnection::setReceiveHandler(std::function<void(const ns::crtp::Packet&)> handler) {
    std::lock_guard lock(mutex_);
    handler_ = std::move(handler);
}

std::optional<ns::crtp::Packet> UdpConnection::receive(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [&] { return !rx_.empty(); })) {
        return std::nullopt;
    }
    ns::crtp::Packet p = rx_.front();
    rx_.pop_front();
    return p;
}

void UdpConnection::setState(LinkState s, const std::string& reason) {
    std::lock_guard lock(mutex_);
    if (state_ != s) {
        state_ = s;
        reason_ = reason;
    }
}

LinkState UdpConnection::state() const {
    std::lock_guard lock(mutex_);
    return state_;
}

std::string UdpConnection::lastReason() const {
    std::lock_guard lock(mutex_);
    return reason_;
}

LinkStats UdpConnection::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

std::string UdpConnection::uri() const {
    Uri u;
    u.scheme = UriScheme::Udp;
    u.host = config_.host;
    u.port = config_.port;
    return formatUri(u);
}

std::vector<Uri> scanUdp(const std::string& host, uint16_t first_port, unsigned count,
                         std::chrono::milliseconds timeout) {
    std::vector<Uri> found;
    for (unsigned i = 0; i < count && first_port + i <= 65535u; ++i) {
        const auto port = static_cast<uint16_t>(first_port + i);
        int fd = -1;
        try {
            fd = connectedSocket(host, port);
        } catch (const TransportError&) {
            continue;
        }
        const uint8_t probe = 0xFF;
        if (::send(fd, &probe, 1, MSG_NOSIGNAL) == 1) {
            pollfd p{fd, POLLIN, 0};
            std::array<uint8_t, 64> buf{};
            if (::poll(&p, 1, static_cast<int>(timeout.count())) > 0 &&
                ::recv(fd, buf.data(), buf.size(), 0) > 0) {
                Uri u;
                u.scheme = UriScheme::Udp;
                u.host = host;
                u.port = port;
                found.push_back(u);
            }
        }
        ::close(fd);
    }
    return found;
}

}  // namespace ns::radio
