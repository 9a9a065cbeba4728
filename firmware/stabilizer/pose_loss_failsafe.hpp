#pragma once
// The pose-loss failsafe: when the vehicle is in the air and the position estimate is no longer
// usable (no pose, a stale one, a non-finite or out-of-volume estimate), it flies blind. It
// levels out with the yaw held and descends at a set speed, the vertical speed dead-reckoned from
// the accelerometer, until the raw external force shows the floor's support (or a time limit).
// The motors then stop, as an emergency stop. Everything else in the loop pauses meanwhile.
#include "core/math/types.hpp"
#include "firmware/params.hpp"

namespace ns::fw {

// What the loop flies while the failsafe is active.
struct FailsafeCommand {
    // Touch-down (or the time limit): stop the motors now, then cancel() the failsafe (it is
    // done once, not again at every step).
    bool motors_off = false;
    float thrust_N = 0.0f;  // collective, within [0, f_z_max]
    float yaw_rad = 0.0f;   // held from the moment the pose was lost; roll and pitch level
};

class PoseLossFailsafe {
public:
    bool active() const { return active_; }
    void cancel() { active_ = false; }  // the motors are off: the failsafe is over
    void reset() {
        active_ = false;
        elapsed_s_ = 0.0f;
    }

    // The pose was lost. The estimate may be what failed, so nothing non-finite goes into the
    // blind descent: vz_m_s and f_e_hat_N are replaced by 0 when not finite. height_m is the last
    // estimated height above the take-off point (non-finite: unknown).
    void enter(float vz_m_s, float yaw_rad, const Vec3& f_e_hat_N, float height_m,
               const VehicleConfig& v);

    // One position step of the blind descent. landing_fast_N is the fast-filtered raw f_e
    // (FlightDetectors::fastForce_N), mass_kg what the loops fly with.
    FailsafeCommand step(float dt_s, const Quat& q_bi, const Vec3& accel_body_m_s2,
                         const Vec3& landing_fast_N, float mass_kg, const FlightParams& params);

private:
    bool active_ = false;
    float elapsed_s_ = 0.0f;
    float vz_m_s_ = 0.0f;  // dead-reckoned vertical speed
    float stopped_s_ = 0.0f;
    float yaw_rad_ = 0.0f;
    Vec3 f_e_N_ = Vec3::Zero();  // the external force at entry (a payload, a draught)
    float ground_s_ = 0.0f;      // when the descent should have reached the floor
};

}  // namespace ns::fw
