#pragma once
// OptiTrack Motive as a MocapSource: NatNet frames over UDP, multicast (Motive's default,
// 239.255.42.99:1511) or unicast, rigid bodies by streaming id. Plain POSIX sockets on a thread
// of its own (Qt Network is not needed for two UDP sockets).
//
// The client sends a full-size NAT_CONNECT to the server's command port (1510) at start and
// every `keep_alive` until the server answers with NAT_SERVERINFO (which tells the stream
// version), then, in unicast mode, NAT_KEEPALIVE every `keep_alive` (a unicast server streams
// to clients that keep talking); after a silence of `answer_timeout` it connects again, and
// stop() says NAT_DISCONNECT. Frames are accepted on the data socket and, for servers that
// answer on the command socket, there too: a frame number seen already (the same frame on both
// sockets) or one from the past is counted and dropped (frame_order.hpp), so every frame is
// delivered once and poses never step back.
//
// Only the configured server is heard (docs/security.md): frames are taken from datagrams whose
// source address is `server_address`, server info only from server_address:command_port (the port
// the connect went to). Anything else is dropped and counted (foreignDatagrams()); the first
// stranger, and each new one, is named in stats().lastError. In multicast mode the data socket
// is bound to the group address, so unicast datagrams to the data port are not even delivered.
//
// Stream version: fixed by the configuration, or learnt from NAT_SERVERINFO; until then each
// frame is tried as 4.1+ (section byte counts) and then as 3.x/4.0, and the first layout that
// parses exactly is kept. Rejected packets are counted (stats().malformed), never fatal.
#include <atomic>
#include <chrono>
#include <optional>
#include <span>
#include <string>
#include <thread>

#include <netinet/in.h>

#include "app/station/frame_order.hpp"
#include "app/station/mocap_source.hpp"
#include "app/station/natnet_protocol.hpp"
#include "app/station/roster.hpp"

namespace ns::station {

enum class UpAxis : uint8_t { Z, Y };

struct NatNetClientConfig {
    bool multicast = true;
    std::string multicast_group = "239.255.42.99";
    std::string server_address = "127.0.0.1";  // Motive's machine: the only source heard
    std::string local_address = "0.0.0.0";     // interface to bind / join the group on
    uint16_t data_port = 1511;
    uint16_t command_port = 1510;
    std::optional<NatNetVersion> version;  // nullopt: from the server, else detected per frame
    bool send_connect = true;              // NAT_CONNECT, keep-alive and disconnect
    std::chrono::milliseconds keep_alive{1000};
    // Motive's "Up Axis" streaming setting. Y-up streams are turned into our z-up frame by a
    // +90° rotation about x (positions and attitudes).
    UpAxis up_axis = UpAxis::Z;
    double scale = 1.0;  // position units to metres (1 for Motive's default, 0.001 for mm)
    // With send_connect: when neither server info nor a frame came from the server this long
    // after the first connect (and after each silence as long), last_error says "no answer from
    // <server>:<command port>"; the connect is repeated every keep_alive regardless. When the
    // server answers but sends no frame this long, it says "no frames reach this machine".
    std::chrono::milliseconds answer_timeout{3000};
    // Rigid bodies by Motive's name: {name, the id the station knows the vehicle by (its
    // mocap_id)}. When not empty the client asks for the model definitions after server info
    // and renumbers those bodies; until they came, and for bodies of other names whose streaming
    // id is one of these ids, such bodies are dropped (never delivered as the wrong vehicle).
    std::vector<NatNetBodyName> rigid_bodies;
};

// The roster's motion_capture section as a client configuration (docs/mocap-natnet.md).
NatNetClientConfig natNetConfig(const MocapSettings& settings);
// "NatNet: no answer from 192.168.1.10:1510 — is Motive streaming, is the address right?"
std::string natNetNoAnswerText(const NatNetClientConfig& config);

class NatNetClient final : public MocapSource {
public:
    explicit NatNetClient(NatNetClientConfig config = {});
    ~NatNetClient() override;
    NatNetClient(const NatNetClient&) = delete;
    NatNetClient& operator=(const NatNetClient&) = delete;

    void start() override;  // throws std::runtime_error naming the socket step that failed
    void stop() override;
    bool running() const override { return running_; }
    std::string name() const override;

    // The stream version in use (configured, learnt or detected), if known yet.
    std::optional<NatNetVersion> streamVersion() const;
    std::optional<NatNetServerInfo> serverInfo() const;
    uint16_t boundDataPort() const { return bound_data_port_; }
    // Motive's streaming id of each named rigid body, once the model definitions came.
    std::vector<NatNetBodyName> modelDefinitions() const;
    // Datagrams dropped because they did not come from the configured server.
    uint64_t foreignDatagrams() const { return foreign_.load(); }
    // Whether the server answered the connect (and has not gone silent since).
    bool connected() const { return connected_.load(); }

    // One datagram through the decoder and into the handler, as if it had arrived (also what
    // the receive thread does): stamped with `received`, or now() when 0. The simulator's
    // in-process stream comes in this way, through the real decoder.
    void handleDatagram(std::span<const uint8_t> bytes, Nanos received = Nanos{0});

    // The frame as it leaves the client: scaled, turned to z-up.
    static RigidBodyPose toZUp(const RigidBodyPose& pose, UpAxis axis, double scale);

private:
    void loop();
    void sendConnect();
    void sendRequest(NatNetMessage id);
    // Connect until the server answers, then keep-alive (unicast); due every keep_alive.
    void sendPeriodic();
    // Exposure to transmit by the server's clock, once its server info gave the clock's rate.
    std::optional<double> serverLatency(const NatNetFrameInfo& info) const;
    // False for a frame seen already or from the past (counted).
    bool inOrder(const MocapFrame& frame);
    // Named rigid bodies renumbered to the vehicles' ids (rigid_bodies); others kept.
    void renumber(MocapFrame& frame) const;
    // The "no answer" line when the server has been silent for answer_timeout, and the "no
    // frames" line when it answers but no frame of its own arrived for as long.
    void checkAnswer(std::chrono::steady_clock::time_point first_connect);
    void receive(int fd, bool command, std::span<uint8_t> buffer);
    // Whether a datagram from `from` on the data (or command) socket is the server's.
    bool fromServer(const sockaddr_in& from, bool command, std::span<const uint8_t> bytes);

    NatNetClientConfig config_;
    int data_fd_ = -1;
    int command_fd_ = -1;
    uint16_t bound_data_port_ = 0;
    uint32_t server_addr_be_ = 0;
    std::atomic<uint64_t> foreign_{0};
    uint32_t last_stranger_be_ = 0;  // receive thread only: whom the last error line named
    uint16_t last_stranger_port_be_ = 0;
    std::atomic<bool> running_{false};
    std::atomic<bool> connected_{false};
    std::thread thread_;
    // Receive thread: when the server was last heard from (any datagram of its own); the
    // steady clock's epoch until then.
    std::chrono::steady_clock::time_point last_heard_{};
    bool silence_reported_ = false;
    // Receive thread: when the server's last frame came; whether its absence was reported.
    std::chrono::steady_clock::time_point answered_since_{};
    std::chrono::steady_clock::time_point last_frame_{};
    bool no_frames_reported_ = false;

    mutable std::mutex version_mutex_;
    std::optional<NatNetVersion> version_;
    std::optional<NatNetServerInfo> server_;
    std::optional<std::vector<NatNetBodyName>> models_;  // from NAT_MODELDEF
    FrameOrder order_;                                   // under version_mutex_
};

}  // namespace ns::station
