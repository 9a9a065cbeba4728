#pragma once
// One Crazyradio serving every vehicle on its channel, the way Crazyswarm drives a swarm
// (docs/crtp.md, docs/protocol.md), with standard CRTP messages unless pack_setpoints is set:
//   * motion-capture poses go out once per mocap frame as packed-pose broadcasts (port 6 ch 1
//     type 9, two vehicles per packet; vehicles without orientation as packed positions, four per
//     packet), paired into one USB transfer where the dongle can;
//   * setpoints (latest wins) and requests (param/log/...) go unicast over each vehicle's Link;
//   * telemetry comes back in the ack payloads of that traffic, plus polls where a vehicle had
//     nothing else to receive;
//   * high-level / safety broadcasts (takeoff, land, stop, e-stop) are repeated for reliability.
// Order of service: e-stop broadcasts, unicast e-stops, this frame's poses, broadcast commands
// (spaced copies), packed setpoint broadcasts (pack_setpoints), setpoints (round-robin), requests
// (round-robin, with a guaranteed share), drain polls after an ack brought data, then periodic
// polls (oldest first).
//
// Broadcasts use the vehicles' ARC/ARD/power so that switching between broadcast and unicast
// changes only address and ack mode (a Crazyradio 2.0 in inline mode then needs no control
// transfer at all). A vehicle whose transfers fail is tried less and less often (exponential
// backoff up to backoff_max), so a dead vehicle cannot stall the others; when the dongle itself
// reports Disconnected every vehicle is Lost at once and the dongle is re-probed periodically.
//
// No thread of its own: call step() / runUntil() from one thread (SwarmRadio does that, one
// thread per dongle). Inputs (poses, setpoints, commands) and queries are thread-safe.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string_view>
#include <thread>
#include <vector>

#include "core/crtp/hl_commander.hpp"
#include "core/crtp/localization.hpp"
#include "core/crtp/packed_setpoint.hpp"
#include "radio/dongle.hpp"
#include "radio/link.hpp"

namespace ns::radio {

struct MocapPose {
    uint8_t id = 0;  // low byte of the vehicle's radio address (the firmware's packed id)
    float x_m = 0.0f, y_m = 0.0f, z_m = 0.0f;
    ns::crtp::WireQuat q;
    bool has_orientation = true;  // false: goes out as a packed position
};

struct SwarmSchedulerConfig {
    unsigned command_repeats = 5;    // takeoff/land/stop/go-to broadcasts
    unsigned emergency_repeats = 5;  // per e-stop packet kind (supervisor and legacy)
    std::chrono::nanoseconds repeat_spacing{std::chrono::milliseconds(1)};
    bool legacy_emergency_stop = true;  // also port 6 type 3 (crazyflie_cpp, firmware < proto 12)
    // A vehicle without other traffic is polled this often, so its telemetry drains.
    std::chrono::nanoseconds poll_interval{std::chrono::milliseconds(10)};
    // Under setpoint load every n-th unicast goes to a waiting request (0 = strict priority).
    unsigned request_share_every = 8;
    unsigned failures_before_backoff = 2;
    std::chrono::nanoseconds backoff_min{std::chrono::milliseconds(10)};
    std::chrono::nanoseconds backoff_max{std::chrono::milliseconds(100)};
    // Link-lost rules applied to every vehicle's Link.
    unsigned lost_after_failures = 10;
    std::chrono::nanoseconds lost_after_silence{std::chrono::milliseconds(500)};
    std::chrono::nanoseconds dongle_retry_interval{std::chrono::milliseconds(100)};
    // Also broadcast poses of bodies that are not this scheduler's vehicles (peer positions).
    bool forward_all_poses = false;
    // Nanoswarm packed setpoints (port 7 ch 2, core/crtp/packed_setpoint.hpp): a submitted
    // position or full-state setpoint with yaw 0 (±0.5°), no yaw rate and |v| <= 2.54 m/s per axis
    // goes out in a broadcast with up to two other vehicles' (its acceleration feed-forward is not
    // carried); anything else stays unicast. Only for vehicles running the nanoswarm firmware.
    bool pack_setpoints = false;
    // Poll again right after an ack that carried data only while it looks like a burst (the one
    // before carried data too, or a request went out within this time): a lone periodic log
    // packet then costs one poll, not two.
    std::chrono::nanoseconds drain_after_request{std::chrono::milliseconds(50)};
    // A submitted setpoint not sent within this time (vehicle in backoff, dongle gone) is
    // dropped, never sent late: the station streams a newer one if it still means it.
    std::chrono::nanoseconds setpoint_max_age{std::chrono::milliseconds(100)};
};

struct SwarmVehicleStats {
    LinkState state = LinkState::Disconnected;
    LinkStats link;
    uint64_t setpoints_submitted = 0;
    uint64_t setpoints_sent = 0;        // transfers in the setpoint slot that got through
    uint64_t setpoints_packed = 0;      // ... of which went out in packed broadcasts
    uint64_t setpoints_superseded = 0;  // replaced by a newer one before going out
    uint64_t setpoints_stale = 0;       // dropped unsent after setpoint_max_age
    uint64_t request_transfers = 0;
    uint64_t polls = 0;
    uint64_t failed_transfers = 0;
    uint64_t backoffs = 0;
    uint64_t poses_broadcast = 0;  // pose packets that carried this vehicle
};

struct SwarmSchedulerStats {
    uint64_t steps = 0;
    uint64_t idle_steps = 0;
    uint64_t unicast_transfers = 0;
    uint64_t broadcast_usb_transfers = 0;
    uint64_t broadcast_packets = 0;  // air packets
    uint64_t pose_frames = 0;
    uint64_t pose_packets_sent = 0;
    uint64_t pose_packets_superseded = 0;  // a new frame arrived before they went out
    uint64_t packed_setpoint_packets = 0;
    uint64_t command_copies = 0;
    uint64_t emergency_copies = 0;
    uint64_t dongle_errors = 0;
    uint64_t dongle_losses = 0;
};

class SwarmScheduler {
public:
    using VehicleId = std::size_t;
    using Nanos = std::chrono::nanoseconds;
    using StateHandler = std::function<void(VehicleId, LinkState, const std::string& reason)>;

    explicit SwarmScheduler(Dongle& dongle, SwarmSchedulerConfig config = {});
    ~SwarmScheduler();
    SwarmScheduler(const SwarmScheduler&) = delete;
    SwarmScheduler& operator=(const SwarmScheduler&) = delete;

    // Every vehicle must be on the first one's channel and data rate (what one broadcast
    // reaches); throws std::invalid_argument otherwise, or for a broadcast/ack-less config.
    // The mocap id defaults to the low address byte.
    VehicleId addVehicle(LinkConfig config, std::optional<uint8_t> mocap_id = std::nullopt);
    VehicleId addVehicle(std::string_view uri, std::optional<uint8_t> mocap_id = std::nullopt);
    std::size_t vehicleCount() const;
    std::optional<RadioSettings> radioSettings() const;  // of the first vehicle
    std::optional<VehicleId> findByMocapId(uint8_t id) const;
    uint8_t mocapId(VehicleId v) const;
    // The vehicle's connection for param/log/console clients (stable for the scheduler's life).
    Link& link(VehicleId v);
    Dongle& dongle() { return dongle_; }

    // One mocap frame; unsent packets of the previous frame are dropped.
    void submitPoses(std::span<const MocapPose> frame);
    // The newest setpoint for a vehicle (a generic/legacy commander packet).
    bool submitSetpoint(VehicleId v, const ns::crtp::Packet& setpoint);
    bool sendRequest(VehicleId v, const ns::crtp::Packet& packet,
                     Priority priority = Priority::Normal);
    // A broadcast to every vehicle on the channel, repeated (0 = command_repeats).
    bool broadcast(const ns::crtp::Packet& packet, unsigned repeats = 0);
    // High-level commander for a group (mask 0 = everyone), TAKEOFF_2 / LAND_2 / STOP / GO_TO_2.
    bool takeoffAll(float height_m, float duration_s, uint8_t group_mask = 0);
    bool landAll(float height_m, float duration_s, uint8_t group_mask = 0);
    bool stopAll(uint8_t group_mask = 0);
    bool goToAll(const ns::crtp::HlGoTo& go_to);
    // START_TRAJECTORY_2 for a group, sent once: unlike the commands above a repeat is not
    // harmless, every copy a vehicle hears restarts its trajectory from where it then is.
    bool startTrajectoryAll(const ns::crtp::HlStartTrajectory& start);
    // E-stop every vehicle: repeated broadcasts (supervisor + legacy) and a unicast e-stop to
    // each, ahead of any other traffic.
    void emergencyStopAll();
    void emergencyStop(VehicleId v);
    // Try the vehicle again now, from the Safelink handshake on (Link::restartSession), past any
    // backoff: the operator's reconnect, or the vehicle rebooted.
    void reconnect(VehicleId v);

    struct StepResult {
        bool worked = false;                                    // a transfer was made
        Nanos next_due{std::numeric_limits<Nanos::rep>::max()};  // when idle: next timed work
    };
    // At most one scheduling decision (one USB transfer, or a pair of broadcasts).
    StepResult step();
    // Steps until the dongle clock reaches `t`. Idle time passes by advancing an emulated
    // dongle's virtual clock, or by waiting on the wall clock (woken by new input).
    void runUntil(Nanos t);
    // Idle helper: advance/wait until `t` or new input.
    void idleUntil(Nanos t);
    Nanos now() const { return dongle_.now(); }

    LinkState state(VehicleId v) const;  // Lost for every vehicle while the dongle is gone
    bool dongleLost() const;
    SwarmVehicleStats vehicleStats(VehicleId v) const;
    SwarmSchedulerStats stats() const;
    void setStateHandler(StateHandler handler);

private:
    enum class Slot : uint8_t { Urgent, Setpoint, Request, Drain, Poll };
    struct ScheduledVehicle {
        std::unique_ptr<Link> link;
        uint8_t mocap_id = 0;
        std::optional<ns::crtp::Packet> setpoint;        // newest, not yet handed to the link
        std::optional<ns::crtp::PackedSetpoint> packed;  // newest, for a packed broadcast
        Nanos setpoint_at{0};                            // when it was submitted
        bool urgent = false;
        bool drain = false;
        bool last_ack_had_data = false;
        Nanos last_request{std::numeric_limits<Nanos::rep>::min() / 2};
        unsigned failures = 0;
        Nanos backoff{0};
        Nanos next_attempt{0};
        Nanos last_transfer{std::numeric_limits<Nanos::rep>::min() / 2};
        SwarmVehicleStats stats;
    };
    struct BroadcastCopy {
        AirPacket air;
        unsigned remaining = 1;
    };
    struct PosePacket {
        AirPacket air;
        std::vector<VehicleId> vehicles;
    };
    struct Action {
        enum class Kind : uint8_t {
            None,
            Emergency,
            Poses,
            Command,
            PackedSetpoints,
            Unicast
        } kind = Kind::None;
        VehicleId vehicle = 0;
        Slot slot = Slot::Poll;
        AirPacket first;
        std::optional<AirPacket> second;
        std::vector<VehicleId> pose_vehicles;
    };

    // The next thing to do; when nothing is due, Kind::None and next_due says when to look again.
    Action decideLocked(Nanos now, Nanos& next_due);
    // The steps of decideLocked in order of service; each returns an action when it has one.
    static Action unicastAction(VehicleId vehicle, Slot slot);
    static AirPacket takeRepeatedCopyLocked(std::deque<BroadcastCopy>& queue);
    std::optional<Action> emergencyActionLocked();
    std::optional<Action> urgentActionLocked(Nanos now);
    std::optional<Action> posesActionLocked();
    std::optional<Action> commandActionLocked(Nanos now, Nanos& next_due);
    void dropStaleSetpointsLocked(Nanos now);
    std::optional<Action> packedSetpointsActionLocked();
    std::optional<Action> streamedUnicastActionLocked(Nanos now);
    std::optional<Action> pollActionLocked(Nanos now, Nanos& next_due);
    void noteBackoffDueLocked(Nanos now, Nanos& next_due) const;
    bool eligibleLocked(const ScheduledVehicle& v, Nanos now) const;
    std::optional<VehicleId> roundRobinLocked(
        std::size_t& cursor, Nanos now, const std::function<bool(const ScheduledVehicle&)>& want);
    void performUnicast(const Action& a, Nanos now);
    void performBroadcast(const Action& a);
    void dongleGone();
    std::optional<AirPacket> packSetpointsLocked(std::vector<VehicleId>& who,
                                                 bool full_only = false);
    bool queueBroadcastLocked(std::deque<BroadcastCopy>& q, const ns::crtp::Packet& p,
                              unsigned repeats);
    void wake();

    Dongle& dongle_;
    const SwarmSchedulerConfig config_;

    mutable std::mutex mutex_;
    std::vector<std::unique_ptr<ScheduledVehicle>> vehicles_;
    std::optional<RadioSettings> broadcast_settings_;
    std::deque<BroadcastCopy> emergency_;
    std::deque<BroadcastCopy> commands_;
    Nanos next_command_at_{0};
    std::deque<PosePacket> poses_;
    uint64_t frame_counter_ = 0;
    std::size_t setpoint_cursor_ = 0;
    std::size_t packed_cursor_ = 0;
    std::size_t request_cursor_ = 0;
    std::size_t drain_cursor_ = 0;
    unsigned setpoint_run_ = 0;
    bool dongle_gone_ = false;
    Nanos next_dongle_probe_{0};
    SwarmSchedulerStats stats_;
    StateHandler on_state_;

    std::mutex wake_mutex_;
    std::condition_variable wake_cv_;
    bool woken_ = false;
};

// Several dongles splitting a swarm by channel: each dongle serves one channel, a vehicle goes to
// the scheduler of its URI's channel (a free dongle takes a new channel). start() runs one worker
// thread per dongle; without start(), runUntil() pumps them from the caller (virtual time).
class SwarmRadio {
public:
    struct VehicleRef {
        std::size_t scheduler = 0;
        SwarmScheduler::VehicleId id = 0;
    };

    explicit SwarmRadio(std::vector<std::shared_ptr<Dongle>> dongles,
                        SwarmSchedulerConfig config = {});
    ~SwarmRadio();
    SwarmRadio(const SwarmRadio&) = delete;
    SwarmRadio& operator=(const SwarmRadio&) = delete;

    // Throws std::runtime_error when the channel needs a dongle and none is free.
    VehicleRef addVehicle(LinkConfig config, std::optional<uint8_t> mocap_id = std::nullopt);
    VehicleRef addVehicle(std::string_view uri, std::optional<uint8_t> mocap_id = std::nullopt);
    std::size_t schedulerCount() const;
    SwarmScheduler& scheduler(std::size_t i);
    Link& link(const VehicleRef& v);

    void submitPoses(std::span<const MocapPose> frame);
    bool submitSetpoint(const VehicleRef& v, const ns::crtp::Packet& setpoint);
    void takeoffAll(float height_m, float duration_s, uint8_t group_mask = 0);
    void landAll(float height_m, float duration_s, uint8_t group_mask = 0);
    void emergencyStopAll();
    LinkState state(const VehicleRef& v) const;

    void start();
    void stop();
    bool running() const;
    void runUntil(std::chrono::nanoseconds t);

private:
    struct Lane {
        std::shared_ptr<Dongle> dongle;
        std::unique_ptr<SwarmScheduler> scheduler;  // null until a channel is assigned
        std::thread worker;
    };
    SwarmScheduler& laneFor(const RadioSettings& s, std::size_t& index);

    SwarmSchedulerConfig config_;
    mutable std::mutex mutex_;
    std::vector<Lane> lanes_;
    std::atomic<bool> running_{false};
};

}  // namespace ns::radio
