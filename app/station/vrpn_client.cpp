#include "app/station/vrpn_client.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "app/station/vrpn_protocol.hpp"

namespace ns::station {

using SteadyClock = std::chrono::steady_clock;

struct VrpnClient::Link {
    enum class State : uint8_t { Idle, Connecting, Greeting, Connected };
    std::string host;
    uint16_t port = kVrpnDefaultPort;
    std::vector<VrpnBinding> bindings;
    int fd = -1;
    State state = State::Idle;
    VrpnStreamDecoder decoder;
    SteadyClock::time_point deadline{};
    SteadyClock::time_point next_attempt{};
    std::chrono::milliseconds backoff{0};
    // Reports of one server timestamp, delivered together as one frame.
    MocapFrame pending;
    std::optional<double> pending_time_s;
    uint64_t frames = 0;

    std::string where() const { return host + ":" + std::to_string(port); }
};

namespace {

std::string secondsText(std::chrono::milliseconds d) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f s", static_cast<double>(d.count()) / 1000.0);
    return buf;
}

// Small writes (a cookie, a few descriptions) on a non-blocking socket: waits briefly for
// room rather than failing on EAGAIN.
bool sendAll(int fd, std::span<const uint8_t> bytes) {
    std::size_t sent = 0;
    for (int tries = 0; sent < bytes.size() && tries < 50; ++tries) {
        const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
        if (n > 0) {
            sent += static_cast<std::size_t>(n);
        } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
            pollfd p{fd, POLLOUT, 0};
            ::poll(&p, 1, 10);
        } else {
            return false;
        }
    }
    return sent == bytes.size();
}

}  // namespace

std::optional<VrpnAddress> parseVrpnAddress(std::string_view text, std::string_view default_host,
                                            uint16_t default_port) {
    VrpnAddress a;
    a.port = default_port;
    const std::size_t at = text.find('@');
    a.tracker = std::string(text.substr(0, at));
    std::string_view host = at == std::string_view::npos ? default_host : text.substr(at + 1);
    if (const std::size_t colon = host.rfind(':'); colon != std::string_view::npos) {
        const std::string_view digits = host.substr(colon + 1);
        unsigned value = 0;
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (ec != std::errc{} || end != digits.data() + digits.size() || value < 1 ||
            value > 65535) {
            return std::nullopt;
        }
        a.port = static_cast<uint16_t>(value);
        host = host.substr(0, colon);
    }
    a.host = std::string(host);
    auto bad = [](char c) { return c == ' ' || c == '@' || c == ':' || c < 0x21 || c > 0x7E; };
    if (a.tracker.empty() || a.host.empty() || a.tracker.size() >= kVrpnMaxNameBytes ||
        std::any_of(a.tracker.begin(), a.tracker.end(), bad) ||
        std::any_of(a.host.begin(), a.host.end(), bad)) {
        return std::nullopt;
    }
    return a;
}

std::string toString(const VrpnAddress& address) {
    return address.tracker + "@" + address.host + ":" + std::to_string(address.port);
}

VrpnClientConfig vrpnConfig(const Roster& roster) {
    const MocapSettings settings = roster.mocap.value_or(MocapSettings{});
    VrpnClientConfig c;
    c.up_axis = settings.y_up ? UpAxis::Y : UpAxis::Z;
    c.scale = settings.scale;
    for (const VehicleSpec* v : roster.enabled()) {
        const std::string& tracker =
            !v->vrpn.empty() ? v->vrpn : (!v->rigid_body.empty() ? v->rigid_body : v->name);
        if (auto a = parseVrpnAddress(tracker, settings.server_address, settings.vrpn_port)) {
            c.trackers.push_back({*a, v->vrpn_sensor, v->mocap_id});
        }
    }
    return c;
}

VrpnClient::VrpnClient(VrpnClientConfig config) : config_(std::move(config)) {
    for (const VrpnBinding& b : config_.trackers) {
        auto same = [&](const Link& l) {
            return l.host == b.address.host && l.port == b.address.port;
        };
        auto it = std::find_if(links_.begin(), links_.end(), same);
        if (it == links_.end()) {
            links_.emplace_back();
            it = std::prev(links_.end());
            it->host = b.address.host;
            it->port = b.address.port;
            it->backoff = config_.retry_min;
        }
        it->bindings.push_back(b);
    }
}

VrpnClient::~VrpnClient() {
    stop();
}

std::string VrpnClient::name() const {
    if (links_.empty()) {
        return "VRPN (no trackers)";
    }
    std::string s = "VRPN " + links_.front().where();
    if (links_.size() > 1) {
        s += " and " + std::to_string(links_.size() - 1) + " more";
    }
    return s;
}

void VrpnClient::start() {
    if (running_) {
        return;
    }
    if (links_.empty()) {
        throw std::runtime_error("VRPN: no tracker configured (roster: vrpn / rigid_body)");
    }
    running_ = true;
    thread_ = std::thread([this] { loop(); });
}

void VrpnClient::stop() {
    running_ = false;
    if (thread_.joinable()) {
        thread_.join();
    }
    for (Link& l : links_) {
        if (l.fd >= 0) {
            ::close(l.fd);
            l.fd = -1;
        }
        l.state = Link::State::Idle;
    }
    connected_ = 0;
}

void VrpnClient::loop() {
    std::vector<pollfd> fds;
    std::vector<Link*> owners;
    while (running_) {
        const auto now = SteadyClock::now();
        fds.clear();
        owners.clear();
        for (Link& l : links_) {
            if (l.state == Link::State::Idle && now >= l.next_attempt) {
                beginConnect(l);
            }
            if (l.fd >= 0) {
                const short events = l.state == Link::State::Connecting ? POLLOUT : POLLIN;
                fds.push_back({l.fd, events, 0});
                owners.push_back(&l);
            }
        }
        ::poll(fds.data(), fds.size(), 20);
        for (std::size_t i = 0; i < fds.size(); ++i) {
            if (fds[i].revents != 0) {
                service(*owners[i], fds[i].revents);
            }
        }
        for (Link& l : links_) {
            checkDeadline(l);
        }
    }
}

void VrpnClient::beginConnect(Link& link) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    if (::getaddrinfo(link.host.c_str(), nullptr, &hints, &found) != 0 || found == nullptr) {
        drop(link, "cannot resolve the host name");
        return;
    }
    sockaddr_in to{};
    std::memcpy(&to, found->ai_addr, sizeof to);
    ::freeaddrinfo(found);
    to.sin_port = htons(link.port);
    link.fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (link.fd < 0) {
        drop(link, std::string("socket: ") + std::strerror(errno));
        return;
    }
    const int one = 1;
    ::setsockopt(link.fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    link.state = Link::State::Connecting;
    link.deadline = SteadyClock::now() + config_.connect_timeout;
    if (::connect(link.fd, reinterpret_cast<const sockaddr*>(&to), sizeof to) == 0) {
        finishConnect(link);
    } else if (errno != EINPROGRESS) {
        drop(link, std::string("connect: ") + std::strerror(errno));
    }
}

void VrpnClient::finishConnect(Link& link) {
    int error = 0;
    socklen_t len = sizeof error;
    ::getsockopt(link.fd, SOL_SOCKET, SO_ERROR, &error, &len);
    if (error == ECONNREFUSED) {
        drop(link,
             "connection refused: nothing serves VRPN there (is Motive / Vicon Tracker / QTM "
             "streaming VRPN, is the address right?)");
        return;
    }
    if (error != 0) {
        drop(link, std::string("connect: ") + std::strerror(error));
        return;
    }
    link.state = Link::State::Greeting;
    link.deadline = SteadyClock::now() + config_.answer_timeout;
    link.decoder.reset();
    if (!sendAll(link.fd, encodeVrpnCookie())) {
        drop(link, "cannot send the VRPN cookie");
    }
}

void VrpnClient::service(Link& link, short revents) {
    if (link.state == Link::State::Connecting) {
        finishConnect(link);
        return;
    }
    if ((revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
        readFrom(link);
    }
}

void VrpnClient::readFrom(Link& link) {
    std::array<uint8_t, 65536> buffer;
    for (int rounds = 0; rounds < 16 && link.fd >= 0; ++rounds) {
        const ssize_t n = ::recv(link.fd, buffer.data(), buffer.size(), MSG_DONTWAIT);
        if (n == 0) {
            drop(link, "the server closed the connection");
            return;
        }
        if (n < 0) {
            if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
                drop(link, std::string("receive: ") + std::strerror(errno));
            }
            break;
        }
        link.decoder.feed(std::span(buffer.data(), static_cast<std::size_t>(n)));
        while (link.fd >= 0) {
            const std::optional<VrpnEvent> e = link.decoder.next();
            if (!e) {
                break;
            }
            handle(link, *e);
        }
    }
    flush(link);
}

void VrpnClient::handle(Link& link, const VrpnEvent& event) {
    switch (event.kind) {
        case VrpnEvent::Kind::Cookie:
            link.state = Link::State::Connected;
            link.backoff = config_.retry_min;
            ++connections_;
            ++connected_;
            sendGreeting(link);
            return;
        case VrpnEvent::Kind::Report:
            break;
        case VrpnEvent::Kind::Malformed:
            countMalformed("VRPN " + link.where() + ": " + event.error);
            return;
        case VrpnEvent::Kind::Fatal:
            countMalformed("VRPN " + link.where() + ": " + event.error);
            drop(link, event.error);
            return;
        default:
            countIgnored();
            return;
    }
    const VrpnTrackerReport& r = event.report;
    const auto b = std::find_if(link.bindings.begin(), link.bindings.end(), [&](const auto& x) {
        return x.address.tracker == r.tracker && x.sensor == r.sensor;
    });
    if (b == link.bindings.end()) {
        countIgnored();
        return;
    }
    if (link.pending_time_s && (*link.pending_time_s != r.time_s || link.pending.find(b->id))) {
        flush(link);
    }
    link.pending_time_s = r.time_s;
    link.pending.timestamp_s = r.time_s;
    link.pending.bodies.push_back(toPose(r, b->id, config_.up_axis, config_.scale));
}

void VrpnClient::flush(Link& link) {
    if (link.pending.bodies.empty()) {
        return;
    }
    link.pending.frame_number = ++link.frames;
    link.pending.received = now();
    deliver(link.pending);
    link.pending = MocapFrame{};
    link.pending_time_s.reset();
}

void VrpnClient::sendGreeting(Link& link) {
    // What a vrpn_Tracker_Remote announces: its tracker names and the report type it handles.
    std::vector<uint8_t> out;
    std::vector<std::string> names;
    for (const VrpnBinding& b : link.bindings) {
        if (std::find(names.begin(), names.end(), b.address.tracker) == names.end()) {
            names.push_back(b.address.tracker);
        }
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
        const auto m = encodeVrpnDescription(VrpnSystemType::SenderDescription,
                                             static_cast<int32_t>(i), names[i]);
        out.insert(out.end(), m.begin(), m.end());
    }
    const auto t = encodeVrpnDescription(VrpnSystemType::TypeDescription, 0, kVrpnPosQuatType);
    out.insert(out.end(), t.begin(), t.end());
    if (!sendAll(link.fd, out)) {
        drop(link, "cannot send the tracker descriptions");
    }
}

void VrpnClient::checkDeadline(Link& link) {
    if (link.fd < 0 || SteadyClock::now() < link.deadline) {
        return;
    }
    if (link.state == Link::State::Connecting) {
        drop(link, "no answer within " + secondsText(config_.connect_timeout) +
                       " (is the server on, is the address right?)");
    } else if (link.state == Link::State::Greeting) {
        drop(link, "accepted the connection but sent no VRPN cookie within " +
                       secondsText(config_.answer_timeout) + " (is it a VRPN server?)");
    }
}

void VrpnClient::drop(Link& link, const std::string& why) {
    flush(link);
    if (link.state == Link::State::Connected) {
        --connected_;
    }
    if (link.fd >= 0) {
        ::close(link.fd);
        link.fd = -1;
    }
    link.state = Link::State::Idle;
    link.next_attempt = SteadyClock::now() + link.backoff;
    setError("VRPN " + link.where() + ": " + why + "; trying again in " +
             secondsText(link.backoff));
    link.backoff = std::min(link.backoff * 2, config_.retry_max);
}

RigidBodyPose VrpnClient::toPose(const VrpnTrackerReport& report, int32_t id, UpAxis axis,
                                 double scale) {
    RigidBodyPose p;
    p.id = id;
    p.position_m =
        ns::Vec3(static_cast<float>(report.position[0]), static_cast<float>(report.position[1]),
                 static_cast<float>(report.position[2]));
    p.q_mv =
        ns::Quat(static_cast<float>(report.quat_xyzw[3]), static_cast<float>(report.quat_xyzw[0]),
                 static_cast<float>(report.quat_xyzw[1]), static_cast<float>(report.quat_xyzw[2]))
            .normalized();
    return NatNetClient::toZUp(p, axis, scale);
}

}  // namespace ns::station
