#pragma once
// The attitude estimate: the IMU through its low-passes (gyro veh.gyroLpf, accelerometer
// veh.accLpf, each a second-order Butterworth at the tick rate) and the Mahony AHRS, corrected
// with the motion-capture attitude when one arrives. The first correction snaps the AHRS onto the
// mocap attitude, so the loops see no start-up transient.
#include <cstdint>

#include "core/estimate/mahony_ahrs.hpp"
#include "core/filter/lowpass2.hpp"
#include "core/flight/messages.hpp"
#include "core/math/types.hpp"
#include "firmware/params.hpp"

namespace ns::fw {

class AttitudeEstimate {
public:
    // Re-initialising a low-pass resets its state, so the filters are re-initialised only when a
    // cutoff or the tick rate changes. Returns true when the accelerometer's did (the thrust model
    // uses the same low-pass and must follow).
    bool configure(const FlightParams& params);
    // At boot: the filters start at rest, level.
    void resetFilters();

    // Every tick.
    void filterImu(const ImuSample& imu);
    // Every attitude tick. q_bv: the mocap attitude of the body (marker calibration applied)
    // when a new one arrived since the last update, else nullptr.
    void update(float dt_s, std::uint64_t tick, float tick_s, const Quat* q_bv);
    // Start again from q_bv (a new marker calibration), keeping the gyro bias learnt so far.
    void restartAt(const Quat& q_bv);

    bool ready() const { return ready_; }  // corrected with a mocap attitude at least once
    const Quat& q_bi() const { return q_bi_; }
    const Vec3& omega_rad_s() const { return omega_rad_s_; }  // bias-corrected body rate
    const Vec3& gyro_rad_s() const { return gyro_rad_s_; }    // low-passed
    const Vec3& accel_m_s2() const { return accel_m_s2_; }    // low-passed

private:
    LowPass2Vec3 gyro_lpf_;
    LowPass2Vec3 accel_lpf_;
    Vec3 gyro_rad_s_ = Vec3::Zero();
    Vec3 accel_m_s2_ = Vec3::Zero();
    MahonyAhrs ahrs_;
    bool ready_ = false;
    Quat q_bi_ = Quat::Identity();
    Vec3 omega_rad_s_ = Vec3::Zero();
    std::uint64_t last_correction_tick_ = 0;
};

}  // namespace ns::fw
