#pragma once
// The mass and thrust model behind the force observer (eq. 22–24).
//
// ThrustModel: what the motors deliver, as opposed to what was commanded. Each motor follows its
// command with a first-order lag (faster up than down); the collective goes through the same
// low-pass as the accelerometer, so the observer compares like with like.
//
// MassEstimate: a mass or thrust-map error leaves a residual along body z in f_e (eq. 23). The
// observer takes it out of the position loop, but when the vehicle tilts the residual swings into
// x–y, the collision band-pass sees a push, and the feed-forward (scaled by the wrong mass) under-
// or overshoots. So the ratio of measured to modelled specific force along body z is learnt slowly
// in free flight, and the loops fly with nominal mass / ratio; f̂_e then only holds what really is
// external.
#include <array>

#include "core/control/allocation.hpp"
#include "core/filter/lowpass2.hpp"
#include "core/math/types.hpp"
#include "firmware/params.hpp"

namespace ns::fw {

class ThrustModel {
public:
    // Re-initialises the collective's low-pass (and so its state): call only when the cutoff or
    // the tick rate changes.
    void configureLowPass(float sample_rate_hz, float cutoff_hz);
    // One tick: motor_target_N are the thrusts the motors are told (zeros when they are off).
    void step(float dt_s, const std::array<float, 4>& motor_target_N, const VehicleConfig& v,
              const AllocationConfig& allocation);

    // Collective thrust the force observer takes (low-passed when veh.thrustLpf is set).
    float thrust_N() const { return thrust_N_; }
    // Torque of the modelled motor thrusts (what the motors deliver now).
    const Vec3& torque_Nm() const { return torque_Nm_; }
    const std::array<float, 4>& motorThrusts_N() const { return motor_N_; }

private:
    std::array<float, 4> motor_N_{};
    LowPass2 lpf_;
    float thrust_N_ = 0.0f;
    Vec3 torque_Nm_ = Vec3::Zero();
};

class MassEstimate {
public:
    // When the free-flight condition holds: flying, or taking off more than 10 cm above the
    // take-off point (the floor's support no longer disturbs the ratio).
    struct FlightCondition {
        bool flying = false;
        bool taking_off = false;
        float z_m = 0.0f;          // estimated height
        float takeoff_z_m = 0.0f;  // height of the take-off point
        bool failsafe = false;
    };

    // adapt: the controller learns the ratio (ControllerTraits::adapts_mass); otherwise the nominal
    // mass is flown. thrust_N is the collective the force observer takes.
    void step(float dt_s, bool adapt, const FlightCondition& flight, float accel_body_z_m_s2,
              float thrust_N, const VehicleConfig& v);
    // The nominal mass changed: keep the learnt ratio.
    void onNominalMass(float mass_kg) { mass_kg_ = mass_kg / thrust_ratio_; }

    float mass_kg() const { return mass_kg_; }
    float thrustRatio() const { return thrust_ratio_; }

private:
    float thrust_ratio_ = 1.0f;  // measured / modelled specific force along body z
    float mass_kg_ = 0.033f;     // the mass the loops fly with (nominal / thrust_ratio_)
};

}  // namespace ns::fw
