#pragma once
// Motion capture over VRPN as a MocapSource (docs/mocap-vrpn.md): OptiTrack Motive, Vicon
// Tracker and Qualisys QTM serve their bodies as vrpn_Tracker devices on TCP port 3883. Plain
// POSIX sockets on a thread of its own, one TCP connection per server (vrpn_protocol.hpp is the
// wire format); the client never sends a UDP port, so the server sends everything over TCP.
//
// Each vehicle is one binding: tracker name, server, sensor, and the id the station knows the
// vehicle by (its mocap_id). Motive and Vicon Tracker serve one tracker per body (named by the
// body, sensor 0); QTM one tracker whose sensors are the bodies by index. Reports of trackers
// or sensors no binding names are counted as ignored.
//
// Reports that share the server's timestamp become one MocapFrame (a server sends all bodies of
// a camera frame at once), converted once here to the station's frame (z up, metres) like the
// NatNet client does. A server that is down, closes the connection, or is restarted is called
// again after a back-off (retry_min doubling up to retry_max); stats().last_error says what
// happened ("no answer", "connection refused", "speaks VRPN 06.xx", ...).
#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "app/station/mocap_source.hpp"
#include "app/station/natnet_client.hpp"
#include "app/station/roster.hpp"
#include "app/station/vrpn_protocol.hpp"

namespace ns::station {

// `Tracker0@host[:port]`; the host may be empty only when `default_host` is given.
struct VrpnAddress {
    std::string tracker;
    std::string host;
    uint16_t port = 3883;
    friend bool operator==(const VrpnAddress&, const VrpnAddress&) = default;
};
// Nothing when `text` is not of that form (empty tracker, bad port, spaces).
std::optional<VrpnAddress> parseVrpnAddress(std::string_view text,
                                            std::string_view default_host = {},
                                            uint16_t default_port = 3883);
std::string toString(const VrpnAddress& address);

struct VrpnBinding {
    VrpnAddress address;
    int32_t sensor = 0;
    int32_t id = 0;  // the vehicle's mocap_id: RigidBodyPose::id of its poses
};

struct VrpnClientConfig {
    std::vector<VrpnBinding> trackers;
    UpAxis up_axis = UpAxis::Z;
    double scale = 1.0;  // server units to metres
    std::chrono::milliseconds connect_timeout{1000};
    // After the TCP connect, the server's cookie must come within this.
    std::chrono::milliseconds answer_timeout{3000};
    std::chrono::milliseconds retry_min{250};
    std::chrono::milliseconds retry_max{4000};
};

// The roster's VRPN settings as a client configuration: one binding per enabled vehicle, its
// `vrpn` tracker (default: its rigid_body, else its name) on the section's server.
VrpnClientConfig vrpnConfig(const Roster& roster);

class VrpnClient final : public MocapSource {
public:
    explicit VrpnClient(VrpnClientConfig config);
    ~VrpnClient() override;
    VrpnClient(const VrpnClient&) = delete;
    VrpnClient& operator=(const VrpnClient&) = delete;

    void start() override;  // throws std::runtime_error when no tracker is configured
    void stop() override;
    bool running() const override { return running_; }
    std::string name() const override;

    // Handshakes completed (a reconnect after a server restart counts again).
    uint64_t connections() const { return connections_.load(); }
    // Servers whose handshake is done and whose connection is up now.
    std::size_t connectedServers() const { return connected_.load(); }

    // The pose as it leaves the client: scaled, turned to z-up, numbered as the vehicle.
    static RigidBodyPose toPose(const VrpnTrackerReport& report, int32_t id, UpAxis axis,
                                double scale);

private:
    struct Link;
    void loop();
    void service(Link& link, short revents);
    void beginConnect(Link& link);
    void finishConnect(Link& link);
    void readFrom(Link& link);
    void handle(Link& link, const VrpnEvent& event);
    void flush(Link& link);
    void drop(Link& link, const std::string& why);
    void checkDeadline(Link& link);
    void sendGreeting(Link& link);

    VrpnClientConfig config_;
    std::vector<Link> links_;
    std::atomic<bool> running_{false};
    std::atomic<uint64_t> connections_{0};
    std::atomic<std::size_t> connected_{0};
    std::thread thread_;
};

}  // namespace ns::station
