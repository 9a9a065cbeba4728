#pragma once
// The measurement filter: the accepted motion-capture positions through a third-order filter
// (eq. 18, Λ of posFilt.lamMeas, linear hold between samples) give p̂, v̂ and â. It is stepped at
// the position rate with the newest pose, so a lost or late pose costs a held input, not a jump.
#include "core/control/third_order_filter.hpp"
#include "core/math/types.hpp"
#include "firmware/params.hpp"

namespace ns::fw {

class MeasurementFilter {
public:
    void configure(float lambda_rad_s, bool linear_hold);
    // One position step with the newest accepted pose. The first pose, or a filter state that is
    // no number any more, restarts the filter at the pose.
    void step(float dt_s, const Vec3& pose_m);
    // Forget the estimate: the next step starts from its pose.
    void forget() { ready_ = false; }

    bool ready() const { return ready_; }
    bool finite() const;
    Vec3 p() const { return filter_.p(); }
    Vec3 v() const { return filter_.v(); }
    Vec3 a() const { return filter_.a(); }

    // p̂ and v̂ with the filter's lag added back (compensate: ControllerTraits and
    // veh.measLagComp), otherwise the filter's output as it is.
    Vec3 position_m(bool compensate, const VehicleConfig& v) const;
    Vec3 velocity_m_s(bool compensate, const VehicleConfig& v) const;

private:
    ThirdOrderFilter3 filter_;
    bool ready_ = false;
};

}  // namespace ns::fw
