#pragma once
// The only way the flight stack touches hardware. The simulator implements it in app/sim;
// the Crazyflie board will implement it with its PWM timers (thrust → PWM through the motor
// map lives on that side, so the stack speaks newtons only).
#include <array>
#include <cstdint>

namespace ns::fw {

// Events the vehicle reports to the outside (the simulator logs them; the board raises a CRTP
// console/log event). Plain values, no strings on the hot path.
enum class VehicleEvent : std::uint8_t {
    TakeoffStarted,
    LandingStarted,
    LandingDetected,
    CollisionDetected,
    EmergencyStop,
    PoseLost,       // no pose for longer than the timeout: levelled out, descending blind
    PoseRecovered,  // poses came back while the failsafe descent was running
    FailsafeMotorsOff,
    CalibrationDone,
};

class Hal {
public:
    virtual ~Hal() = default;
    // Per-motor thrust command in N, M1..M4 as in eq. 14. Called at the attitude rate (500 Hz).
    virtual void setMotorThrusts(const std::array<float, 4>& thrust_N) = 0;
    // Optional event sink.
    virtual void onEvent(VehicleEvent /*event*/) {}
};

// A HAL that forgets everything, for unit tests and benchmarks of the stack alone.
class NullHal final : public Hal {
public:
    void setMotorThrusts(const std::array<float, 4>& thrust_N) override { last = thrust_N; }
    std::array<float, 4> last{};
};

}  // namespace ns::fw
