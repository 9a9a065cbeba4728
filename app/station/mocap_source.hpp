#pragma once
// Motion capture into the station: a MocapSource delivers rigid-body frames (id, position,
// quaternion, timestamp) from wherever they come from — the simulator's stream in-process, or
// OptiTrack Motive over NatNet (natnet_client.hpp). Frames arrive on the source's own thread;
// the handler must be quick and thread-safe (the station copies what it needs and forwards the
// poses to the radio from there, so a pose never waits for the station's 50 Hz tick).
//
// Poses are in the motion-capture frame I_V (z up, metres) and give the attitude of the MARKER
// frame, q_mv. The marker calibration q_bm is not applied here (docs/station.md, "Where q_bm is
// applied").
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/math/types.hpp"

namespace ns::station {

// Station time: nanoseconds on the station's clock (steady_clock in real time, the emulated
// dongle's virtual clock in lockstep tests). Every timestamp the engine compares is on it.
using Nanos = std::chrono::nanoseconds;
using Clock = std::function<Nanos()>;
Clock steadyClock();

struct RigidBodyPose {
    int32_t id = 0;  // the mocap system's rigid-body (streaming) id
    ns::Vec3 position_m = ns::Vec3::Zero();
    ns::Quat q_mv = ns::Quat::Identity();  // marker frame M in I_V
    bool tracked = true;                   // false: the system lost the body in this frame
    float mean_error_m = 0.0f;             // mean marker residual, when the source reports one
};

struct MocapFrame {
    uint64_t frame_number = 0;
    double timestamp_s = 0.0;  // the source's own clock (Motive: seconds since start)
    Nanos received{0};         // station clock when the frame arrived
    // Exposure to leaving the mocap system, when the source tells (NatNet: transmit minus
    // mid-exposure on the server's clock); the network's share is not in it.
    std::optional<double> latency_s;
    std::vector<RigidBodyPose> bodies;

    const RigidBodyPose* find(int32_t id) const;
};

struct MocapStats {
    uint64_t frames = 0;     // frames delivered
    uint64_t malformed = 0;  // packets rejected by the decoder
    uint64_t ignored = 0;    // well-formed messages that are not frames (server info, ...)
    uint64_t dropped = 0;    // gaps in the frame numbers
    uint64_t repeated = 0;   // a frame number again (both sockets, or a repeat): not delivered
    uint64_t backwards = 0;  // a frame number from the past: counted and not delivered
    double rate_hz = 0.0;    // measured frame rate (running mean)
    std::optional<Nanos> last_frame_age;  // nullopt before the first frame
    std::string last_error;               // why the last packet was rejected / the socket failed
};

class MocapSource {
public:
    using FrameHandler = std::function<void(const MocapFrame&)>;

    virtual ~MocapSource() = default;
    // Throws std::runtime_error with a readable reason when the source cannot start (socket).
    virtual void start() = 0;
    virtual void stop() = 0;
    virtual bool running() const = 0;
    virtual std::string name() const = 0;
    // Set before start(); called on the source's thread for every frame.
    void setFrameHandler(FrameHandler handler);
    // The clock frames are stamped with on arrival (default steadyClock()).
    void setClock(Clock clock);
    Nanos now() const;
    MocapStats stats() const;

protected:
    // For implementations: counts, rate and age bookkeeping, then the handler.
    void deliver(const MocapFrame& frame);
    void countMalformed(const std::string& why);
    void countIgnored();
    void countRepeated();
    void countBackwards();
    void setError(const std::string& why);

private:
    mutable std::mutex mutex_;
    FrameHandler handler_;
    Clock clock_ = steadyClock();
    MocapStats stats_;
    std::optional<Nanos> last_;
    double mean_interval_s_ = 0.0;
    std::optional<uint64_t> last_number_;
};

// Per-body tracking state across frames: age of the last tracked pose and whether the body
// counts as lost (not tracked, or not seen for longer than `lostAfter`). Thread-safe.
class MocapTracker {
public:
    explicit MocapTracker(Nanos lost_after = std::chrono::milliseconds(100));

    void update(const MocapFrame& frame);
    struct Body {
        RigidBodyPose pose;  // last tracked pose
        Nanos seen{0};       // when that pose arrived
        bool ever_tracked = false;
        uint64_t lost_events = 0;  // tracked -> lost transitions
        bool lost = true;
        double rate_hz = 0.0;     // tracked poses per second (over the last ~20 of them)
        double interval_s = 0.0;  // their mean interval
        // Tracked poses further from the one before than a vehicle flies (kJump_m plus
        // kJumpSpeed_m_s over the time between them): a marker swap, a reflection.
        uint64_t jumps = 0;
        std::optional<double> latency_s;  // the last tracked pose's MocapFrame::latency_s
    };
    static constexpr float kJump_m = 0.05f;
    static constexpr float kJumpSpeed_m_s = 5.0f;
    std::optional<Body> body(int32_t id, Nanos now) const;
    // Age of the body's last tracked pose; nullopt if never tracked.
    std::optional<Nanos> age(int32_t id, Nanos now) const;
    bool lost(int32_t id, Nanos now) const;

private:
    static void noteTrackedInterval(Body& b, const RigidBodyPose& p, Nanos received);

    Nanos lost_after_;
    mutable std::mutex mutex_;
    std::map<int32_t, Body> bodies_;
};

// A source fed by a producer in the same process (the simulator's mocap stream, a replay, a
// test): publish() delivers the frame to the handler on the caller's thread.
class PushMocapSource : public MocapSource {
public:
    explicit PushMocapSource(std::string name = "in-process");
    void start() override;
    void stop() override;
    bool running() const override;
    std::string name() const override { return name_; }
    // Ignored unless running. Sets `received` to now() if the producer left it 0.
    void publish(MocapFrame frame);

private:
    std::string name_;
    mutable std::mutex run_mutex_;
    bool running_ = false;
};

}  // namespace ns::station
