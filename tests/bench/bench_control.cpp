// Cost of one controller step on the host (the firmware budget is set by the Cortex-M4F; see
// docs/results.md). Inputs vary per iteration so nothing is constant-folded.
#include <benchmark/benchmark.h>

#include "core/control/allocation.hpp"
#include "core/control/attitude_controller.hpp"
#include "core/control/force_observer.hpp"
#include "core/control/position_controller.hpp"
#include "core/control/quaternion_prefilter.hpp"
#include "core/control/third_order_filter.hpp"
#include "core/control/thrust_to_attitude.hpp"
#include "core/control/torque_observer.hpp"
#include "core/math/quaternion.hpp"

namespace {

using namespace ns;

const Vec3 kJ(16.57e-6f, 16.66e-6f, 29.26e-6f);

void BM_AttitudeStep(benchmark::State& state) {
    QuaternionPrefilter prefilter;
    TorqueObserver observer;
    const AttitudeGains gains;
    const AllocationConfig alloc;
    Vec3 tau_applied = Vec3::Zero();
    float t = 0.0f;
    for (auto _ : state) {
        t += 0.002f;
        const Quat q_di = eulerToQuat(0.1f * std::sin(t), 0.05f, 0.3f * t);
        const Quat q_bi = eulerToQuat(0.09f * std::sin(t), 0.04f, 0.3f * t - 0.01f);
        const Vec3 omega(0.1f * std::cos(t), 0.02f, 0.3f);
        prefilter.step(0.002f, q_di);
        const Vec3 d_hat = observer.step(0.002f, kJ, omega, tau_applied);
        const Vec3 tau =
            attitudeTorque_Nm(gains, kJ, prefilter.q_df, prefilter.omega_df, q_bi, omega, d_hat);
        const AllocationResult r = allocate(alloc, tau, 0.33f);
        tau_applied = r.tau_achieved_Nm;
        benchmark::DoNotOptimize(r);
    }
}
BENCHMARK(BM_AttitudeStep);

void BM_PositionStep(benchmark::State& state) {
    ThirdOrderFilter3 setpoint_filter, measurement_filter;
    setpoint_filter.setLambda(5.0f);
    measurement_filter.setLambda(30.0f);
    measurement_filter.setLinearHold(true);
    ForceObserver force_observer;
    PositionController position;
    float t = 0.0f;
    for (auto _ : state) {
        t += 0.01f;
        const Vec3 p_raw(std::sin(t), std::cos(t), 0.6f);
        const Vec3 p_meas(0.98f * std::sin(t), std::cos(t), 0.59f);
        const Quat q_bi = eulerToQuat(0.05f, -0.03f, t);
        setpoint_filter.step(0.01f, p_raw);
        measurement_filter.step(0.01f, p_meas);
        const Vec3 f_e = force_observer.step(0.01f, 0.033f, q_bi, Vec3(0.1f, -0.2f, 9.9f), 0.33f);
        const Vec3 f = position.step(0.01f, 0.033f, setpoint_filter.p(), setpoint_filter.v(),
                                     setpoint_filter.a(), measurement_filter.p(),
                                     measurement_filter.v(), f_e, true);
        const ThrustAttitude ta = thrustToAttitude(f, t);
        benchmark::DoNotOptimize(ta);
    }
}
BENCHMARK(BM_PositionStep);

}  // namespace

BENCHMARK_MAIN();
