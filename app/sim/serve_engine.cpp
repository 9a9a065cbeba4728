#include "app/sim/serve_engine.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "app/sim/scenario.hpp"
#include "radio/air/nrf_radio_peer.hpp"

namespace ns::sim {

// The vehicle's nRF: Safelink and ack payloads from ns::radio::NrfRadioPeer, uplink into the
// vehicle's inbox, and every unicast frame (polls too) counted as link activity.
class VehicleRadioPeer final : public ns::radio::NrfRadioPeer {
public:
    explicit VehicleRadioPeer(std::shared_ptr<VehicleInbox> inbox)
        : NrfRadioPeer(
              [inbox](const crtp::Packet& p, const ns::radio::AirInfo& info) {
                  inbox->post(p, Transport::Radio, info.broadcast_pipe);
              },
              16),
          inbox_(std::move(inbox)) {
        // The nRF's RESET restarts the whole platform: the flight stack boots on the next tick.
        setResetHandler([inbox = inbox_] { inbox->requestReboot(); });
    }

    std::optional<ns::radio::AirPacket> onAirPacket(const ns::radio::AirPacket& packet,
                                                    const ns::radio::AirInfo& info) override {
        if (!info.broadcast_pipe) {
            inbox_->noteRadioActivity();
        }
        return NrfRadioPeer::onAirPacket(packet, info);
    }

private:
    std::shared_ptr<VehicleInbox> inbox_;
};

Vec3d serveStartPosition(int i, int n, double spacing_m) {
    const int cols = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
    return Vec3d((i % cols) * spacing_m, (i / cols) * spacing_m, 0.0);
}

ServeEngine::ServeEngine(ServeConfig config) : config_(std::move(config)) {
    if (!(config_.udp_owner_timeout_s > 0.0 && config_.udp_owner_timeout_s <= 3600.0)) {
        throw std::invalid_argument("serve: the UDP owner timeout must be in (0, 3600] s");
    }
    if (config_.vehicles < 1 || config_.vehicles > 250) {
        throw std::invalid_argument("serve: --vehicles must be 1..250");
    }
    if (config_.channels.empty()) {
        throw std::invalid_argument("serve: at least one radio channel");
    }
    for (std::uint8_t c : config_.channels) {
        if (c > ns::radio::kMaxChannel) {
            throw std::invalid_argument("serve: radio channel " + std::to_string(c) +
                                        " beyond 125");
        }
    }
    if (((config_.base_address & 0xFFu) + static_cast<unsigned>(config_.vehicles) - 1u) > 0xFFu) {
        throw std::invalid_argument(
            "serve: the addresses of all vehicles must share the upper "
            "four bytes (low byte + vehicles - 1 <= 0xFF)");
    }
    air_ = config_.air ? config_.air : std::make_shared<ns::radio::EmulatedAir>();
    const int n = config_.vehicles;
    for (int i = 0; i < n; ++i) {
        ServeVehicleConfig vc;
        vc.index = i;
        vc.radio_address = config_.base_address + static_cast<std::uint64_t>(i);
        vc.world = config_.world;
        if (config_.vehicle_world) {
            config_.vehicle_world(i, vc.world);
        }
        vc.flight = config_.flight;
        vc.seed = deriveSeed(config_.seed, 1000 + static_cast<std::uint64_t>(i));
        const Vec3d p = serveStartPosition(i, n, config_.spacing_m);
        vc.x_m = p.x();
        vc.y_m = p.y();
        vc.onboard_pose = config_.onboard_pose;
        vc.battery = config_.battery;
        vc.direct_is_radio = config_.direct_is_radio;
        vehicles_.push_back(std::make_unique<SimVehicle>(vc));
        direct_.emplace_back();
        if (config_.radio) {
            auto peer = std::make_shared<VehicleRadioPeer>(vehicles_.back()->inbox());
            ns::radio::PeerTuning t;
            t.channel = channel(static_cast<std::size_t>(i));
            t.data_rate = config_.data_rate;
            t.address = vc.radio_address;
            t.listen_broadcast = true;
            peer_ids_.push_back(air_->addPeer(peer, t));
            peers_.push_back(std::move(peer));
        }
    }
    try {
        if (config_.udp_base_port != 0 || config_.udp_ephemeral) {
            udp_ = std::make_unique<UdpServer>(
                config_.bind_address, config_.udp_ephemeral ? 0 : config_.udp_base_port,
                vehicles_.size(),
                [this](std::size_t i, const crtp::Packet& p) {
                    vehicles_[i]->post(p, Transport::Udp, false);
                },
                std::chrono::milliseconds(
                    static_cast<std::int64_t>(config_.udp_owner_timeout_s * 1000.0 + 0.5)));
            udp_owner_changes_.assign(vehicles_.size(), 0);
        }
        openMocapOutputs(n);
    } catch (...) {
        natnet_.reset();
        udp_.reset();
        for (auto id : peer_ids_) {
            air_->removePeer(id);
        }
        throw;
    }
}

// NatNet and VRPN out: one rigid body / tracker "cf<id>" per vehicle, id its low address byte.
void ServeEngine::openMocapOutputs(int n) {
    if (config_.natnet.enabled) {
        std::vector<natnet::BodyDescription> bodies;
        for (int i = 0; i < n; ++i) {
            bodies.push_back({"cf" + std::to_string(radioAddress(i) & 0xFFu),
                              static_cast<std::int32_t>(radioAddress(i) & 0xFFu)});
        }
        NatNetConfig natnet = config_.natnet;
        natnet.frame_rate_hz = static_cast<float>(config_.world.mocap.rate_hz);
        natnet_ = std::make_unique<NatNetEmitter>(natnet, std::move(bodies));
    }
    if (config_.vrpn.enabled) {
        std::vector<natnet::BodyDescription> trackers;
        for (int i = 0; i < n; ++i) {
            const auto id = static_cast<std::int32_t>(radioAddress(i) & 0xFFu);
            trackers.push_back({"cf" + std::to_string(id), id});
        }
        vrpn_ = std::make_unique<VrpnTrackerServer>(config_.bind_address,
                                                    config_.vrpn.ephemeral ? 0 : config_.vrpn.port,
                                                    std::move(trackers));
    }
}

ServeEngine::~ServeEngine() {
    stop();
    for (auto id : peer_ids_) {
        air_->removePeer(id);
    }
    vrpn_.reset();
    natnet_.reset();
    udp_.reset();
}

std::uint64_t ServeEngine::radioAddress(std::size_t i) const {
    return config_.base_address + i;
}

std::uint8_t ServeEngine::channel(std::size_t i) const {
    return config_.channels[i % config_.channels.size()];
}

std::uint16_t ServeEngine::udpPort(std::size_t i) const {
    return udp_ ? udp_->port(i) : 0;
}

std::string ServeEngine::radioUri(std::size_t i) const {
    char addr[16];
    std::snprintf(addr, sizeof addr, "%010llX", static_cast<unsigned long long>(radioAddress(i)));
    return "radio://0/" + std::to_string(channel(i)) + "/" +
           std::string(ns::radio::toString(config_.data_rate)) + "/" + addr;
}

std::string ServeEngine::udpUri(std::size_t i) const {
    return "udp://" + config_.bind_address + ":" + std::to_string(udpPort(i));
}

std::uint16_t ServeEngine::vrpnPort() const {
    return vrpn_ ? vrpn_->port() : 0;
}

std::uint16_t ServeEngine::natnetCommandPort() const {
    return natnet_ ? natnet_->commandPort() : 0;
}

std::optional<UdpLinkStatus> ServeEngine::udpLink(std::size_t i) const {
    if (!udp_) {
        return std::nullopt;
    }
    return udp_->linkStatus(i);
}

namespace {

ServeSocket describeSocket(std::string role, int fd) {
    ServeSocket s;
    s.role = std::move(role);
    sockaddr_in sa{};
    socklen_t len = sizeof sa;
    if (fd >= 0 && ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len) == 0) {
        char text[INET_ADDRSTRLEN] = {};
        ::inet_ntop(AF_INET, &sa.sin_addr, text, sizeof text);
        s.address = text;
        s.port = ntohs(sa.sin_port);
    }
    return s;
}

}  // namespace

std::vector<ServeSocket> ServeEngine::sockets() const {
    std::vector<ServeSocket> out;
    for (std::size_t i = 0; udp_ && i < vehicles_.size(); ++i) {
        out.push_back(describeSocket("udp vehicle " + std::to_string(i), udp_->socketFd(i)));
    }
    if (natnet_) {
        out.push_back(describeSocket("natnet data", natnet_->dataFd()));
        if (natnet_->commandFd() >= 0) {
            out.push_back(describeSocket("natnet command", natnet_->commandFd()));
        }
    }
    if (vrpn_) {
        out.push_back(describeSocket("vrpn", vrpn_->listenFd()));
    }
    return out;
}

double ServeEngine::time_s() const {
    std::lock_guard lock(mutex_);
    return vehicles_.front()->world().time_s();
}

void ServeEngine::drainLocked(std::size_t i) {
    SimVehicle& v = *vehicles_[i];
    crtp::Packet p;
    switch (v.replyTransport()) {
        case Transport::Radio:
            if (i >= peers_.size()) {
                break;
            }
            while (const crtp::Packet* front = v.peekOutbound()) {
                if (!peers_[i]->pushDownlink(*front)) {
                    ++stats_.radio_downlink_full;
                    break;
                }
                v.popOutbound(p);
            }
            break;
        case Transport::Udp:
            while (v.popOutbound(p)) {
                if (udp_) {
                    udp_->send(i, p);
                }
            }
            break;
        case Transport::Direct:
            while (v.popOutbound(p)) {
                if (direct_[i].size() < 100000) {
                    direct_[i].push_back(p);
                }
            }
            break;
        case Transport::None:
            break;  // nobody to talk to yet: the firmware keeps it queued
    }
}

void ServeEngine::noteUdpOwnerLocked(std::size_t i) {
    if (!udp_) {
        return;
    }
    const std::uint64_t changes = udp_->ownerChanges(i);
    if (changes == udp_owner_changes_[i]) {
        return;
    }
    // A new client took the link: the last one's session is over, as when a radio link is lost
    // (its log blocks must not stream to the newcomer). Before step(), which handles the new
    // owner's first packets and marks the UDP link connected again.
    if (udp_owner_changes_[i] != 0) {
        vehicles_[i]->router().setLinkConnected(false);
    }
    udp_owner_changes_[i] = changes;
}

namespace {

std::uint64_t roundedMicroseconds(double t_s) {
    return static_cast<std::uint64_t>(std::llround(std::max(0.0, t_s) * 1e6));
}

}  // namespace

// Where Motive stamps a frame: mid-exposure when the cameras saw it, camera data received when
// the PC had the images, transmit when the frame left. The simulator's mocap latency is the whole
// exposure-to-transmit time (`due`); Motive's own solve (received to transmit) is a few
// milliseconds of it, modelled as 2 ms or half the latency if that is less.
void stampNatNetFrame(natnet::Frame& frame, double capture_s, double due_s) {
    constexpr double kSolve_s = 0.002;
    frame.timestamp_s = capture_s;
    frame.exposure_us = roundedMicroseconds(capture_s);
    frame.received_us = roundedMicroseconds(due_s - std::min(kSolve_s, 0.5 * (due_s - capture_s)));
    frame.transmit_us = roundedMicroseconds(due_s);
}

void ServeEngine::tickLocked() {
    natnet::Frame frame;
    bool have_frame = false;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
        SimVehicle& v = *vehicles_[i];
        noteUdpOwnerLocked(i);
        v.step();
        for (const StampedPose& f : v.mocapFrames()) {
            natnet::RigidBody rb;
            rb.id = static_cast<std::int32_t>(radioAddress(i) & 0xFFu);
            rb.x = static_cast<float>(f.pose.position_m.x());
            rb.y = static_cast<float>(f.pose.position_m.y());
            rb.z = static_cast<float>(f.pose.position_m.z());
            rb.qx = f.pose.attitude_mv.x();
            rb.qy = f.pose.attitude_mv.y();
            rb.qz = f.pose.attitude_mv.z();
            rb.qw = f.pose.attitude_mv.w();
            rb.mean_error_m = 0.0002f;
            rb.tracked = f.tracked;
            if (!f.tracked) {
                rb = natnet::RigidBody{.id = rb.id,
                                       .qw = 0.0f,
                                       .mean_error_m = 0.0f,
                                       .tracked = false};  // Motive's zeros for a lost body
            }
            if (!have_frame) {
                stampNatNetFrame(frame, f.capture_s, f.due_s);
            }
            // One body per vehicle and frame (the newest if two arrived in one tick).
            std::erase_if(frame.bodies, [&](const natnet::RigidBody& b) { return b.id == rb.id; });
            frame.bodies.push_back(rb);
            have_frame = true;
        }
        drainLocked(i);
    }
    ++stats_.ticks;
    if (have_frame) {
        frame.number = ++natnet_frame_;
        if (natnet_) {
            natnet_->send(frame);
            ++stats_.natnet_frames;
        }
        if (vrpn_) {
            vrpn_->send(frame);
        }
        if (mocap_hook_) {
            mocap_hook_(frame);
        }
    }
}

void ServeEngine::step(int ticks) {
    if (running_) {
        throw std::logic_error("ServeEngine::step while running in real time");
    }
    for (int k = 0; k < ticks; ++k) {
        std::lock_guard lock(mutex_);
        tickLocked();
    }
}

void ServeEngine::start() {
    if (running_.exchange(true)) {
        return;
    }
    thread_ = std::thread([this] { loop(); });
}

void ServeEngine::stop() {
    running_ = false;
    if (thread_.joinable()) {
        thread_.join();
    }
}

void ServeEngine::loop() {
    using Clock = std::chrono::steady_clock;
    constexpr std::int64_t kMaxLag_ms = 100;
    wall_start_ = Clock::now();
    std::int64_t done = 0;
    while (running_) {
        const std::int64_t elapsed =
            std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - wall_start_)
                .count();
        if (elapsed - done > kMaxLag_ms) {
            // Too slow for real time: let the wall clock go rather than run in a burst.
            std::lock_guard lock(mutex_);
            stats_.overruns += static_cast<std::uint64_t>(elapsed - done - kMaxLag_ms);
            done = elapsed - kMaxLag_ms;
        }
        for (int budget = 0; done < elapsed && budget < 20 && running_; ++budget) {
            std::lock_guard lock(mutex_);
            tickLocked();
            ++done;
        }
        if (done >= elapsed) {
            std::this_thread::sleep_until(wall_start_ + std::chrono::milliseconds(done + 1));
        }
    }
}

SimVehicleSnapshot ServeEngine::snapshot(std::size_t i) const {
    std::lock_guard lock(mutex_);
    const SimVehicle& v = *vehicles_.at(i);
    const TruthState t = v.world().truth();
    SimVehicleSnapshot s;
    s.time_s = t.time_s;
    s.position_m = t.position_v_m;
    s.q_bv = t.q_bv;
    s.state = v.vehicle().state();
    const auto& m = v.vehicle().motorCommands();
    s.motors_on = m[0] > 0.0f || m[1] > 0.0f || m[2] > 0.0f || m[3] > 0.0f;
    s.in_contact = t.in_contact;
    auto& router = const_cast<SimVehicle&>(v).router();
    s.supervisor_bits = router.serviceLog().supervisor_info;
    s.vbat_V = router.power().vbat_V();
    s.current_A = router.power().current_A();
    return s;
}

std::vector<SimVehicleSnapshot> ServeEngine::snapshots() const {
    std::vector<SimVehicleSnapshot> out;
    for (std::size_t i = 0; i < vehicles_.size(); ++i) {
        out.push_back(snapshot(i));
    }
    return out;
}

ServeStats ServeEngine::stats() const {
    std::lock_guard lock(mutex_);
    ServeStats s = stats_;
    if (udp_) {
        s.udp_in = udp_->datagramsIn();
        s.udp_out = udp_->datagramsOut();
        s.udp_foreign = udp_->foreignDatagrams();
    }
    return s;
}

void ServeEngine::withVehicle(std::size_t i, const std::function<void(SimVehicle&)>& f) {
    std::lock_guard lock(mutex_);
    f(*vehicles_.at(i));
}

void ServeEngine::post(std::size_t i, const crtp::Packet& p, bool broadcast) {
    vehicles_.at(i)->post(p, Transport::Direct, broadcast);
}

std::vector<crtp::Packet> ServeEngine::takeDirect(std::size_t i) {
    std::lock_guard lock(mutex_);
    std::vector<crtp::Packet> out;
    out.swap(direct_.at(i));
    return out;
}

void ServeEngine::reboot(std::size_t i) {
    std::lock_guard lock(mutex_);
    vehicles_.at(i)->reboot();
}

void ServeEngine::occlude(std::size_t i, double duration_s) {
    std::lock_guard lock(mutex_);
    if (i < vehicles_.size()) {
        vehicles_[i]->occlude(duration_s);
    }
}

void ServeEngine::setRadioCut(std::size_t i, bool cut) {
    if (i >= peer_ids_.size()) {
        return;
    }
    auto t = air_->tuning(peer_ids_[i]);
    if (!t) {
        return;
    }
    t->uplink_loss = cut ? 1.0 : 0.0;
    t->downlink_loss = cut ? 1.0 : 0.0;
    air_->retune(peer_ids_[i], *t);
}

void ServeEngine::onMocapFrame(std::function<void(const natnet::Frame&)> f) {
    std::lock_guard lock(mutex_);
    mocap_hook_ = std::move(f);
}

// --- CLI --------------------------------------------------------------------------------------

const char* kServeUsage =
    "usage: nanoswarm-sim serve [--vehicles N] [--udp-base-port P] [--bind ADDR]\n"
    "                           [--channel C[,C...]] [--seed S] [--mocap-pose | --onboard-pose]\n"
    "                           [--natnet multicast|unicast|off] [--natnet-dest HOST:PORT]...\n"
    "                           [--natnet-command-port P] [--natnet-interface ADDR]\n"
    "                           [--natnet-version 3.1|4.1]\n"
    "                           [--vrpn-port P] [--udp-owner-timeout S] [--set key=value]...\n"
    "  N vehicles (default 1) in real time until SIGINT/SIGTERM; vehicle i at\n"
    "  udp://ADDR:(P+i) (default 127.0.0.1:19850; P = 0 disables UDP) and as radio peer\n"
    "  E7E7E7E7(01+i) on the in-process emulated air; NatNet frames to 239.255.42.99:1511\n"
    "  via ADDR (command port 1510); VRPN trackers cf1..cfN at ADDR:3883 (--vrpn-port P,\n"
    "  0 = off). Every socket is bound to ADDR.\n"
    "  Pose: by default each vehicle flies on the simulator's own mocap (--onboard-pose, so a\n"
    "  cflib script flies as is); --mocap-pose: only on poses a ground station relays.\n"
    "  A UDP link belongs to its first client until that client is quiet for S seconds\n"
    "  (default 3) or gone; datagrams from anybody else are dropped and counted.\n";

namespace {

volatile std::sig_atomic_t g_stop = 0;

extern "C" void onSignal(int) {
    g_stop = 1;
}

std::uint64_t parseNumber(const std::string& opt, const std::string& text, std::uint64_t max) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
    if (text.empty() || text[0] == '-' || end != text.c_str() + text.size() || errno != 0 ||
        v > max) {
        throw std::invalid_argument("bad value '" + text + "' for " + opt);
    }
    return v;
}

double parseSeconds(const std::string& opt, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !(v > 0.0 && v <= 3600.0)) {
        throw std::invalid_argument("bad value '" + text + "' for " + opt +
                                    " (seconds in (0, 3600])");
    }
    return v;
}

std::string natnetLine(const ServeConfig& c, const ServeEngine& engine) {
    if (!c.natnet.enabled) {
        return "natnet: off";
    }
    std::string line = "natnet: frames from " + c.natnet.interface_address + " to ";
    std::string to;
    if (c.natnet.multicast) {
        to = "multicast " + c.natnet.group + ":" + std::to_string(c.natnet.data_port);
    }
    for (const std::string& d : c.natnet.unicast) {
        to += (to.empty() ? "" : ", ") + d;
    }
    if (c.natnet.command && !c.natnet.multicast) {
        to += std::string(to.empty() ? "" : ", ") + "clients that connect";
    }
    line += to.empty() ? "nobody" : to;
    line += ", NatNet " + std::to_string(c.natnet.version.major) + "." +
            std::to_string(c.natnet.version.minor);
    if (c.natnet.command) {
        line += "; command port " + c.natnet.interface_address + ":" +
                std::to_string(engine.natnetCommandPort());
    }
    return line;
}

// One --natnet* option and its value into `n` (`mode`: multicast, unicast or off).
void parseNatNetOption(const std::string& a, const std::string& value, NatNetConfig& n,
                       std::string& mode) {
    if (a == "--natnet") {
        if (value != "multicast" && value != "unicast" && value != "off") {
            throw std::invalid_argument("--natnet takes multicast, unicast or off");
        }
        mode = value;
    } else if (a == "--natnet-dest") {
        n.unicast.push_back(value);
    } else if (a == "--natnet-command-port") {
        n.command_port = static_cast<std::uint16_t>(parseNumber(a, value, 65535));
        n.command = n.command_port != 0;
    } else if (a == "--natnet-version") {
        if (value != "3.1" && value != "4.1") {
            throw std::invalid_argument("--natnet-version takes 3.1 or 4.1");
        }
        n.version = value == "3.1" ? natnet::StreamVersion{3, 1} : natnet::kDefaultVersion;
    } else if (a == "--natnet-interface") {
        n.interface_address = value;
    } else {
        throw std::invalid_argument("unknown option '" + a + "'");
    }
}

}  // namespace

std::optional<ServeConfig> parseServeArgs(const std::vector<std::string>& args) {
    ServeConfig c;
    c.world = serveWorldParams();
    c.onboard_pose = true;  // a cflib script has no station to relay poses
    c.vrpn.enabled = true;
    std::vector<std::string> assignments;
    std::string natnet_mode = "multicast";
    bool interface_given = false;
    bool pose_given = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= args.size()) {
                throw std::invalid_argument("option " + a + " needs a value");
            }
            return args[++i];
        };
        if (a == "--help" || a == "-h") {
            return std::nullopt;
        } else if (a == "--vehicles") {
            c.vehicles = static_cast<int>(parseNumber(a, value(), 250));
            if (c.vehicles < 1) {
                throw std::invalid_argument("--vehicles must be at least 1");
            }
        } else if (a == "--udp-base-port") {
            c.udp_base_port = static_cast<std::uint16_t>(parseNumber(a, value(), 65535));
        } else if (a == "--bind") {
            c.bind_address = value();
        } else if (a == "--channel") {
            c.channels.clear();
            std::stringstream ss(value());
            for (std::string part; std::getline(ss, part, ',');) {
                c.channels.push_back(static_cast<std::uint8_t>(parseNumber(a, part, 125)));
            }
        } else if (a == "--seed") {
            c.seed = parseNumber(a, value(), UINT64_MAX);
        } else if (a == "--onboard-pose" || a == "--mocap-pose") {
            const bool onboard = a == "--onboard-pose";
            if (pose_given && c.onboard_pose != onboard) {
                throw std::invalid_argument("--onboard-pose and --mocap-pose exclude each other");
            }
            pose_given = true;
            c.onboard_pose = onboard;
        } else if (a == "--udp-owner-timeout") {
            c.udp_owner_timeout_s = parseSeconds(a, value());
        } else if (a.starts_with("--natnet")) {
            parseNatNetOption(a, value(), c.natnet, natnet_mode);
            interface_given = interface_given || a == "--natnet-interface";
        } else if (a == "--vrpn-port") {
            c.vrpn.port = static_cast<std::uint16_t>(parseNumber(a, value(), 65535));
            c.vrpn.enabled = c.vrpn.port != 0;
        } else if (a == "--set") {
            assignments.push_back(value());
        } else {
            throw std::invalid_argument("unknown option '" + a + "'");
        }
    }
    for (const std::string& s : assignments) {
        applyAssignment(c.world, c.flight, s);
    }
    validateWorldParams(c.world);
    if (!interface_given) {
        // NatNet needs one interface to send multicast on: with --bind 0.0.0.0, loopback.
        c.natnet.interface_address = c.bind_address == "0.0.0.0" ? "127.0.0.1" : c.bind_address;
    }
    c.natnet.enabled = natnet_mode != "off";
    c.natnet.multicast = natnet_mode == "multicast";
    return c;
}

std::vector<std::string> serveStartupLines(const ServeConfig& c, const ServeEngine& engine) {
    std::vector<std::string> lines;
    char buf[256];
    for (std::size_t i = 0; i < engine.vehicleCount(); ++i) {
        const Vec3d p = serveStartPosition(static_cast<int>(i), c.vehicles, c.spacing_m);
        std::snprintf(buf, sizeof buf, "vehicle %zu: %s  %s  at (%.2f, %.2f)", i,
                      engine.udpUri(i).c_str(), engine.radioUri(i).c_str(), p.x(), p.y());
        lines.emplace_back(buf);
    }
    lines.emplace_back(
        c.onboard_pose
            ? "pose: onboard - each vehicle flies on the simulator's own mocap (a cflib script "
              "can take off as is; --mocap-pose to fly on poses relayed by a station)"
            : "pose: mocap - vehicles fly only on poses a ground station relays over the link "
              "(external position); without them take-off is refused");
    lines.push_back(natnetLine(c, engine));
    lines.push_back(engine.vrpnPort() == 0
                        ? std::string("vrpn: off")
                        : "vrpn: trackers cf1.. (one per vehicle, sensor 0) at " + c.bind_address +
                              ":" + std::to_string(engine.vrpnPort()));
    const std::vector<ServeSocket> sockets = engine.sockets();
    std::vector<std::string> addresses;
    std::string where;
    for (const ServeSocket& s : sockets) {
        if (std::find(addresses.begin(), addresses.end(), s.address) == addresses.end()) {
            addresses.push_back(s.address);
            where += (where.empty() ? "" : ", ") + s.address;
        }
    }
    if (!sockets.empty()) {
        lines.push_back("sockets: " + std::to_string(sockets.size()) + ", bound to " + where);
    }
    if (engine.udpPort(0) != 0) {
        std::snprintf(buf, sizeof buf,
                      "udp: a link belongs to its first client until it is %.1f s quiet or gone; "
                      "datagrams from others are dropped and counted",
                      c.udp_owner_timeout_s);
        lines.emplace_back(buf);
    }
    return lines;
}

std::vector<std::string> ServeStatusReporter::poll(const ServeEngine& engine) {
    std::vector<std::string> lines;
    seen_.resize(engine.vehicleCount());
    for (std::size_t i = 0; i < engine.vehicleCount(); ++i) {
        const std::optional<UdpLinkStatus> now = engine.udpLink(i);
        if (!now) {
            continue;
        }
        UdpLinkStatus& was = seen_[i];
        const std::string name = "vehicle " + std::to_string(i) + ": udp ";
        if (now->owner != was.owner || now->owner_changes != was.owner_changes) {
            if (now->owner) {
                lines.push_back(name + "link owned by " + now->owner->toString());
            } else if (was.owner) {
                lines.push_back(name + "link free (" + was.owner->toString() + " went away)");
            }
        }
        if (now->foreign > was.foreign) {
            lines.push_back(name + "dropped " + std::to_string(now->foreign - was.foreign) +
                            " datagram(s) from others than the owner, the last from " +
                            (now->last_foreign ? now->last_foreign->toString() : "?") + " (" +
                            std::to_string(now->foreign) + " in all)");
        }
        was = *now;
    }
    return lines;
}

int serveMain(const std::vector<std::string>& args) {
    const std::optional<ServeConfig> parsed = parseServeArgs(args);
    if (!parsed) {
        std::fputs(kServeUsage, stdout);
        return 0;
    }
    const ServeConfig& c = *parsed;
    ServeEngine engine(c);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    for (const std::string& line : serveStartupLines(c, engine)) {
        std::printf("%s\n", line.c_str());
    }
    std::printf("serving in real time; Ctrl-C to stop\n");
    std::fflush(stdout);
    engine.start();
    ServeStatusReporter status;
    auto next_status = std::chrono::steady_clock::now();
    while (!g_stop) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (std::chrono::steady_clock::now() >= next_status) {
            next_status += std::chrono::seconds(1);
            for (const std::string& line : status.poll(engine)) {
                std::printf("%s\n", line.c_str());
            }
            std::fflush(stdout);
        }
    }
    engine.stop();
    const ServeStats s = engine.stats();
    std::printf(
        "stopped after %.3f s simulated (%llu ms behind real time), %llu NatNet frames, %llu UDP "
        "datagrams from non-owners dropped\n",
        static_cast<double>(s.ticks) / 1000.0, static_cast<unsigned long long>(s.overruns),
        static_cast<unsigned long long>(s.natnet_frames),
        static_cast<unsigned long long>(s.udp_foreign));
    return 0;
}

}  // namespace ns::sim
