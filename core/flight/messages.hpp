#pragma once
// Messages that cross the boundary between the vehicle and its inputs (sensors, ground station,
// motion capture). Plain structs so they can be copied into queues without heap use.
#include <cstdint>

#include "core/math/types.hpp"

namespace ns {

// One IMU reading in the body frame B (x forward, y left, z up).
// accel_m_s2 is specific force: a vehicle resting level reads about +9.81 on z.
struct ImuSample {
    Vec3 gyro_rad_s = Vec3::Zero();
    Vec3 accel_m_s2 = Vec3::Zero();
};

// A motion-capture measurement of the marker frame M in the mocap frame I_V.
struct PoseMeasurement {
    Vec3 position_m = Vec3::Zero();
    Quat attitude_mv = Quat::Identity();  // q_mv
    bool has_attitude = true;             // packed positions carry no attitude
};

// The setpoint the ground station streams (paper section 3.3): a raw desired position p_d,0,
// optional velocity and acceleration feed-forward, and yaw / yaw rate.
struct Setpoint {
    Vec3 position_m = Vec3::Zero();
    Vec3 velocity_m_s = Vec3::Zero();
    Vec3 accel_m_s2 = Vec3::Zero();
    float yaw_rad = 0.0f;
    float yaw_rate_rad_s = 0.0f;
};

}  // namespace ns
