#pragma once
// serve's vehicles as VRPN trackers (docs/mocap-vrpn.md), so a station's VRPN client runs its
// real code path against the simulator as it would against Motive or Vicon Tracker: one
// vrpn_Tracker per vehicle, named like its NatNet rigid body ("cf1"), sensor 0, on a TCP port
// (VRPN's 3883 by default) of the bind address.
//
// The wire format, written from VRPN's vrpn_Connection.C / vrpn_Tracker.C (no code copied) and
// independently of the station's decoder (app/station/vrpn_protocol.*), which the tests run it
// against: each side sends a 24-byte cookie "vrpn: ver. 07.35  0"; once the client's has come
// (same major version), the server describes its senders (the trackers) and its type
// ("vrpn_Tracker Pos_Quat"), then sends every frame as one Pos_Quat message per vehicle:
// header u32 length, u32 seconds, u32 microseconds, i32 sender, i32 type, u32 sequence, then
// i32 sensor, i32 padding, f64 x y z, f64 qx qy qz qw, all big-endian. Only TCP: a client's
// UDP port offer is read past like everything else it sends.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/sim/natnet.hpp"

namespace ns::sim {

struct VrpnServeConfig {
    bool enabled = false;  // `serve` turns it on; in-process engines opt in
    std::uint16_t port = 3883;
    bool ephemeral = false;  // a free port instead of `port` (tests)
};

class VrpnTrackerServer {
public:
    // One tracker per body: {name, NatNet rigid-body id}. Throws std::runtime_error when the
    // port cannot be bound (the message names the address).
    VrpnTrackerServer(const std::string& bind_address, std::uint16_t port,
                      std::vector<natnet::BodyDescription> trackers);
    ~VrpnTrackerServer();
    VrpnTrackerServer(const VrpnTrackerServer&) = delete;
    VrpnTrackerServer& operator=(const VrpnTrackerServer&) = delete;

    // The frame's bodies as Pos_Quat reports to every client past the handshake.
    void send(const natnet::Frame& frame);
    std::uint16_t port() const { return port_; }
    int listenFd() const { return listen_fd_; }
    std::size_t clientCount() const;
    std::uint64_t reportsSent() const { return reports_.load(); }

private:
    struct Client {
        int fd = -1;
        bool greeted = false;  // the client's cookie came and was right
        std::vector<std::uint8_t> in;
        std::vector<std::uint8_t> out;
    };
    void loop();
    void accept();
    void readFrom(Client& c);
    void writeTo(Client& c);
    void welcome(Client& c);

    std::vector<natnet::BodyDescription> trackers_;
    int listen_fd_ = -1;
    std::uint16_t port_ = 0;
    mutable std::mutex mutex_;
    std::vector<Client> clients_;
    std::atomic<bool> running_{false};
    std::thread thread_;
    std::atomic<std::uint64_t> reports_{0};
};

}  // namespace ns::sim
