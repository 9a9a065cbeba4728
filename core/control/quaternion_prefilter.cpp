#include "core/control/quaternion_prefilter.hpp"

#include "core/control/attitude_controller.hpp"
#include "core/math/quaternion.hpp"

namespace ns {

void QuaternionPrefilter::reset(const Quat& q, const Vec3& omega) {
    q_df = q.normalized();
    omega_df = omega;
    omega_dot_df.setZero();
}

void QuaternionPrefilter::step(float dt_s, const Quat& q_di) {
    if (!(dt_s > 0.0f)) {
        return;
    }
    // eq. 7: the error of the filter state relative to its input.
    const Vec3 err = attitudeErrorVector(q_di, q_df, config.full_range_error);
    // eq. 8
    omega_dot_df = -config.stiffness * err - config.damping * omega_df;
    // The damping term is integrated implicitly so that large damping·dt stays stable.
    omega_df = (omega_df - dt_s * config.stiffness * err) / (1.0f + dt_s * config.damping);
    // eq. 9
    q_df = integrateBodyRate(q_df, omega_df, dt_s);
}

}  // namespace ns
