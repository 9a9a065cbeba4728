#pragma once
// Motion-capture bodies to the vehicles' packed-pose broadcasts: maps each rigid body the mocap
// system reports to the vehicle flying it (the packed id = low radio address byte), applies that
// vehicle's marker calibration q_bm (paper section 3.3: q_bv = q_mv * q_bm, see
// core/calib/marker_calibration.hpp) and hands one frame of poses to the swarm scheduler(s).
// Untracked bodies are left out, so a vehicle's pose-loss failsafe sees the gap instead of a
// stale pose. Thread-safe.
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <span>
#include <vector>

#include "core/math/types.hpp"
#include "radio/swarm_scheduler.hpp"

namespace ns::radio {

struct MocapBody {
    int32_t body_id = 0;  // the mocap system's rigid-body id
    ns::Vec3 position_m = ns::Vec3::Zero();
    ns::Quat q_mv = ns::Quat::Identity();  // marker frame in the mocap frame
    bool tracked = true;
};

class MocapForwarder {
public:
    using Sink = std::function<void(std::span<const MocapPose>)>;

    struct Assignment {
        int32_t body_id = 0;
        uint8_t packed_id = 0;
        ns::Quat q_bm = ns::Quat::Identity();
        bool send_orientation = true;  // false: packed position only (e.g. a poor rigid body)
    };

    explicit MocapForwarder(Sink sink);
    static Sink sinkFor(SwarmScheduler& scheduler);
    static Sink sinkFor(SwarmRadio& radio);

    void assign(const Assignment& a);
    void unassign(int32_t body_id);
    bool setMarkerCalibration(int32_t body_id, const ns::Quat& q_bm);

    // One mocap frame. Returns the number of poses handed on.
    std::size_t forward(std::span<const MocapBody> bodies);

    struct Stats {
        uint64_t frames = 0;
        uint64_t poses = 0;
        uint64_t untracked = 0;   // assigned bodies the mocap lost in a frame
        uint64_t unassigned = 0;  // bodies nobody flies
    };
    Stats stats() const;

private:
    Sink sink_;
    mutable std::mutex mutex_;
    std::map<int32_t, Assignment> assignments_;
    Stats stats_;
};

}  // namespace ns::radio
