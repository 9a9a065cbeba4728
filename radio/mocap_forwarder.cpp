#include "radio/mocap_forwarder.hpp"

#include "core/calib/marker_calibration.hpp"

namespace ns::radio {

MocapForwarder::MocapForwarder(Sink sink) : sink_(std::move(sink)) {}

MocapForwarder::Sink MocapForwarder::sinkFor(SwarmScheduler& scheduler) {
    return [&scheduler](std::span<const MocapPose> f) { scheduler.submitPoses(f); };
}

MocapForwarder::Sink MocapForwarder::sinkFor(SwarmRadio& radio) {
    return [&radio](std::span<const MocapPose> f) { radio.submitPoses(f); };
}

void MocapForwarder::assign(const Assignment& a) {
    std::lock_guard lock(mutex_);
    Assignment copy = a;
    copy.q_bm.normalize();
    assignments_[a.body_id] = copy;
}

void MocapForwarder::unassign(int32_t body_id) {
    std::lock_guard lock(mutex_);
    assignments_.erase(body_id);
}

bool MocapForwarder::setMarkerCalibration(int32_t body_id, const ns::Quat& q_bm) {
    std::lock_guard lock(mutex_);
    const auto it = assignments_.find(body_id);
    if (it == assignments_.end()) {
        return false;
    }
    it->second.q_bm = q_bm.normalized();
    return true;
}

std::size_t MocapForwarder::forward(std::span<const MocapBody> bodies) {
    std::vector<MocapPose> frame;
    {
        std::lock_guard lock(mutex_);
        ++stats_.frames;
        for (const MocapBody& b : bodies) {
            const auto it = assignments_.find(b.body_id);
            if (it == assignments_.end()) {
                ++stats_.unassigned;
                continue;
            }
            if (!b.tracked || !b.position_m.allFinite() || !b.q_mv.coeffs().allFinite()) {
                ++stats_.untracked;
                continue;
            }
            const Assignment& a = it->second;
            MocapPose p;
            p.id = a.packed_id;
            p.x_m = b.position_m.x();
            p.y_m = b.position_m.y();
            p.z_m = b.position_m.z();
            // Section 3.3: the body attitude from the marker attitude.
            p.q = ns::crtp::fromQuat(ns::applyMarkerCalibration(b.q_mv, a.q_bm));
            p.has_orientation = a.send_orientation;
            frame.push_back(p);
        }
        stats_.poses += frame.size();
    }
    if (sink_) {
        sink_(frame);
    }
    return frame.size();
}

MocapForwarder::Stats MocapForwarder::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

}  // namespace ns::radio
