#pragma once
// The stock parameter and log names that bitcraze's clients (cfclient, cflib) use and that have
// an honest equivalent in this stack; docs/stock-surface.md has the table row by row.
//
//   kalman.resetEstimation  restarts the position estimate from the next accepted pose
//                           (Vehicle::resetEstimator, on the ground only) and the covariance
//   kalman.varP* / var*     the covariance a constant-velocity Kalman filter fed by the same
//                           accepted poses carries: high after a reset, converging only while
//                           poses arrive (what cflib's reset_estimator waits for)
//   system.taskDump         the loops' measured rates and run counts on the console
//   health.startPropTest    PropTest (firmware/services/prop_test.hpp)
//   motor.m1..m4, sys.*     the motor commands as the stock PWM ratio, supervisor.info bits
//   stabilizer.controller   stock's controller numbers onto ctrl.type (on the ground)
//   controller.*, posCtl.*  what this stack's loops track, for cfclient's PID-tuning configs
//   health.startBatTest, system.storageStats / assertInfo   console answers, as stock's
//
// Triggers behave as the stock firmware's: a nonzero write acts at the next tick and the flag
// clears itself (the client's cache keeps the written value, as with stock).
#include <array>
#include <cstdint>

#include "firmware/services/console.hpp"
#include "firmware/services/log_service.hpp"
#include "firmware/services/prop_test.hpp"
#include "firmware/services/service_log.hpp"
#include "firmware/services/service_params.hpp"
#include "firmware/services/supervisor.hpp"
#include "firmware/vehicle.hpp"

namespace ns::fw {

// One axis of a constant-velocity Kalman filter's covariance, position measured. Only the
// covariance is kept (the estimate itself is the vehicle's filter): it depends on when poses
// arrive and on their noise, not on their values. Between updates the prediction is evaluated
// in closed form from the time since the last update, so hours without a pose still grow it
// (a per-tick float sum would stall once the increments fall below its resolution).
class PoseCovariance {
public:
    // White-acceleration spectral density of the model, m²/s³ (σ ≈ 0.5 m/s² per √s): what an
    // unknown manoeuvre adds to the velocity variance per second without a pose.
    static constexpr float kAccelNoise = 0.25f;

    void reset(float position_var_m2, float velocity_var_m2_s2);
    // A position measurement with variance meas_var_m2, elapsed_s after the last update.
    void update(float elapsed_s, float meas_var_m2);
    float positionVar(float elapsed_s) const;  // m²
    float velocityVar(float elapsed_s) const;  // (m/s)²

private:
    float pp_ = 0.0f, pv_ = 0.0f, vv_ = 0.0f;  // at the last update
};

class StockCompat {
public:
    // Stock's initial standard deviations after a reset (estimator_kalman: 100 m in x and y,
    // 1 m in z); velocity 1 m/s, as nothing is known about it before two poses.
    static constexpr float kInitialStdXY_m = 100.0f;
    static constexpr float kInitialStdZ_m = 1.0f;
    static constexpr float kInitialStdV_m_s = 1.0f;

    StockCompat(Vehicle& vehicle, Console& console, ServiceParams& params,
                const Supervisor& supervisor, const LogService& log);

    // Once per firmware tick, before Vehicle::tick. `frame` supplies the battery voltage.
    void tick(std::uint32_t now_ms, const ServiceLogFrame& frame);
    // The stock names' values into the log frame (supervisor_info must be filled already).
    void fill(ServiceLogFrame& f) const;

    const PropTest& propTest() const { return prop_test_; }
    std::uint32_t estimatorResets() const { return resets_; }

private:
    struct LoopCounters {
        std::uint64_t imu = 0, attitude = 0, position = 0, motor_writes = 0;
        std::uint32_t log_packets = 0;
    };

    void fillController(ServiceLogFrame& f) const;
    void trackPoses();
    void resetCovariance();
    void pollReset();
    void pollTaskDump();
    void pollConsoleButtons();
    void pollController();
    void printDumpLine();
    float sinceUpdate_s() const;

    Vehicle& vehicle_;
    Console& console_;
    ServiceParams& params_;
    const LogService& log_;
    PropTest prop_test_;
    std::uint32_t now_ms_ = 0;

    std::array<PoseCovariance, 3> cov_{};
    std::uint32_t update_ms_ = 0;  // last covariance update (reset or pose)
    float last_pose_age_s_ = 0.0f;
    std::uint32_t resets_ = 0;
    std::uint8_t controller_seen_ = 0;  // stabilizer.controller as last applied
    std::uint8_t led_seen_ = 0;         // led.bitmask as last answered

    LoopCounters dump_prev_{};
    LoopCounters dump_now_{};
    int dump_line_ = -1;  // < 0: no dump being printed
};

}  // namespace ns::fw
