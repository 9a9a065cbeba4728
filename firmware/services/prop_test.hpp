#pragma once
// health.startPropTest: the stock firmware's propeller test (modules/health.c) on this stack.
// The noise floor is measured for 100 ms with the motors off, then each motor in turn runs 50 ms
// at full thrust (allocation.motor_max_N, the stock PWM ratio 0xFFFF) and rests 950 ms; the first
// 100 ms of each period are measured. A motor passes when either
//   - the horizontal accelerometer variance exceeds kMinVariance and kFloorFactor times the
//     floor (the stock criterion: a spinning propeller shakes the airframe), or
//   - the measured current rises by more than kMinCurrentRise_A over the floor's (the current-
//     measurement module sees the motor draw; the simulator has no vibration, but its battery
//     and current model do see each motor: ~0.5 A at the end of a pulse, 0.01 A noise).
// A dead motor or a broken wire does neither. Console lines follow the stock's ("HEALTH: ..."),
// and passBits() is the stock health.motorPass (bits 0..3 passed, bit 7 done).
//
// Unlike the stock test this one runs only on the ground with the motors off and no emergency
// stop latched, and a take-off or e-stop during the test ends it at once (Vehicle::setMotorTest):
// the test never fights the flight loop for the motors.
#include <array>
#include <cstdint>

#include "firmware/services/console.hpp"
#include "firmware/services/supervisor.hpp"
#include "firmware/vehicle.hpp"

namespace ns::fw {

class PropTest {
public:
    static constexpr std::uint32_t kFloor_ms = 100;
    static constexpr std::uint32_t kOn_ms = 50;
    static constexpr std::uint32_t kWindow_ms = 100;
    static constexpr std::uint32_t kPeriod_ms = 1000;
    static constexpr std::uint32_t kDuration_ms = kFloor_ms + 4 * kPeriod_ms;
    // (m/s²)², on the 30 Hz low-passed accelerometer: a hundred times the simulator's resting
    // floor (2e-4).
    static constexpr float kMinVariance = 0.02f;
    static constexpr float kFloorFactor = 10.0f;
    static constexpr float kMinCurrentRise_A = 0.1f;  // ten times the current sensor's noise
    static constexpr std::uint8_t kFinishedBit = 0x80;

    struct Window {
        float var_xy = 0.0f;  // (m/s²)², variance of x plus that of y
        float var_z = 0.0f;
        float sag_V = 0.0f;  // battery voltage drop during the window
        float current_mean_A = 0.0f;
        float current_peak_A = 0.0f;
    };

    PropTest(Vehicle& vehicle, Console& console, const Supervisor& supervisor);

    // False, with a console line saying why, unless the vehicle is on the ground, its motors
    // off, no e-stop latched and no test running.
    bool start(std::uint32_t now_ms);
    // Once per firmware tick while a test may run (1 kHz): samples, switches motors, prints.
    // current_A: the current measurement (0 where there is none).
    void tick(std::uint32_t now_ms, float vbat_V, float current_A);
    bool running() const { return phase_ != Phase::Idle; }
    std::uint8_t passBits() const { return pass_bits_; }
    std::uint16_t testCount() const { return count_; }
    const Window& floor() const { return floor_; }
    const Window& motor(int i) const { return motors_[static_cast<std::size_t>(i)]; }

private:
    enum class Phase : std::uint8_t { Idle, Running, Verdicts };

    // Shifted-data variance (the first sample as the shift: no cancellation around 9.81 m/s²).
    struct Accumulator {
        int n = 0;
        std::array<float, 3> shift{}, sum{}, sum_sq{};
        float vbat_start = 0.0f, vbat_min = 0.0f;
        float current_sum = 0.0f, current_max = 0.0f;
        void add(const std::array<float, 3>& a, float vbat_V, float current_A);
        Window result() const;
    };

    const char* refusal() const;
    void abort(const char* why);
    void runStep(std::uint32_t t_ms, float vbat_V, float current_A);
    void driveMotor(int active);
    void finishWindow(int index);
    void printVerdict(int motor);
    float varianceLow() const;
    bool passed(const Window& w) const;

    Vehicle& vehicle_;
    Console& console_;
    const Supervisor& supervisor_;
    Phase phase_ = Phase::Idle;
    std::uint32_t start_ms_ = 0;
    Accumulator acc_{};
    Window floor_{};
    std::array<Window, 4> motors_{};
    int verdict_ = 0;  // next verdict line to print
    std::uint8_t pass_bits_ = 0;
    std::uint16_t count_ = 0;
};

}  // namespace ns::fw
