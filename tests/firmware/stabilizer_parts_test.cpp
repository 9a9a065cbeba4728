// Unit tests of the stabilizer loop's parts (firmware/stabilizer/), each on its own, without the
// Vehicle around it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/math/quaternion.hpp"
#include "firmware/stabilizer/attitude_estimate.hpp"
#include "firmware/stabilizer/controller_table.hpp"
#include "firmware/stabilizer/flight_detectors.hpp"
#include "firmware/stabilizer/ground_calibration.hpp"
#include "firmware/stabilizer/landing_probe.hpp"
#include "firmware/stabilizer/mass_model.hpp"
#include "firmware/stabilizer/measurement_filter.hpp"
#include "firmware/stabilizer/pose_input.hpp"
#include "firmware/stabilizer/pose_loss_failsafe.hpp"
#include "firmware/stabilizer/setpoint_input.hpp"

using namespace ns;
using namespace ns::fw;

namespace {

constexpr float kDt = 0.01f;
const Vec3 kAtRest(0.0f, 0.0f, kGravity_m_s2);  // what the accelerometer reads hovering level

// --- pose-loss failsafe --------------------------------------------------------------------

TEST(PoseLossFailsafe, DescendsLevelWithTheYawHeldAndStopsOnTheFloor) {
    const FlightParams params = defaultFlightParams();
    PoseLossFailsafe fs;
    fs.enter(0.0f, 0.7f, Vec3::Zero(), 1.0f, params.vehicle);
    ASSERT_TRUE(fs.active());
    const float mass = 0.033f;
    const FailsafeCommand first =
        fs.step(kDt, Quat::Identity(), kAtRest, Vec3::Zero(), mass, params);
    EXPECT_FALSE(first.motors_off);
    EXPECT_FLOAT_EQ(first.yaw_rad, 0.7f);
    // Told to descend at 0.4 m/s from rest: less than the hover thrust.
    EXPECT_LT(first.thrust_N, mass * kGravity_m_s2);
    EXPECT_GT(first.thrust_N, 0.0f);
    // The floor's support in the fast f_e, after the minimum time: motors off.
    const Vec3 support(0.0f, 0.0f, 0.2f);
    FailsafeCommand c;
    for (int i = 0; i < 100 && !c.motors_off; ++i) {
        c = fs.step(kDt, Quat::Identity(), kAtRest, support, mass, params);
    }
    EXPECT_TRUE(c.motors_off);
    fs.cancel();
    EXPECT_FALSE(fs.active());
}

TEST(PoseLossFailsafe, NonFiniteEstimateDoesNotReachTheCommand) {
    const FlightParams params = defaultFlightParams();
    PoseLossFailsafe fs;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    fs.enter(nan, 0.0f, Vec3(nan, 0.0f, 0.0f), nan, params.vehicle);
    const FailsafeCommand c = fs.step(kDt, Quat::Identity(), kAtRest, Vec3::Zero(), 0.033f, params);
    EXPECT_TRUE(std::isfinite(c.thrust_N));
}

TEST(PoseLossFailsafe, GivesUpAfterTheMaximumTime) {
    const FlightParams params = defaultFlightParams();
    PoseLossFailsafe fs;
    fs.enter(0.0f, 0.0f, Vec3::Zero(), 1.0f, params.vehicle);
    int steps = 0;
    while (!fs.step(kDt, Quat::Identity(), kAtRest, Vec3::Zero(), 0.033f, params).motors_off) {
        ASSERT_LT(++steps, 10000);
    }
    EXPECT_NEAR(steps * kDt, params.vehicle.failsafe_max_s, 2 * kDt);
}

// --- mass and thrust model -----------------------------------------------------------------

TEST(ThrustModel, MotorsFollowTheCommandWithTheirLag) {
    VehicleConfig v;
    v.thrust_model_lpf = 0;
    ThrustModel m;
    m.configureLowPass(1000.0f, 30.0f);
    const std::array<float, 4> cmd{0.1f, 0.1f, 0.1f, 0.1f};
    // One time constant up: 1 − 1/e of the step.
    const int n = static_cast<int>(std::lround(v.motor_tau_up_s / 0.001f));
    for (int i = 0; i < n; ++i) {
        m.step(0.001f, cmd, v, AllocationConfig{});
    }
    EXPECT_NEAR(m.thrust_N(), 0.4f * (1.0f - std::exp(-1.0f)), 1e-3f);
    EXPECT_NEAR(m.torque_Nm().norm(), 0.0f, 1e-7f);  // equal thrusts: no torque
}

TEST(MassEstimate, LearnsTheThrustRatioInFreeFlightOnly) {
    VehicleConfig v;
    v.thrust_ratio_time_s = 0.5f;
    MassEstimate m;
    m.onNominalMass(v.mass_kg);
    // The vehicle is 10 % heavier than nominal: the hover thrust gives 1/1.1 of g.
    const float thrust = v.mass_kg * kGravity_m_s2;
    const float accel_z = kGravity_m_s2 / 1.1f;
    MassEstimate::FlightCondition on_ground;
    for (int i = 0; i < 500; ++i) {
        m.step(kDt, true, on_ground, accel_z, thrust, v);
    }
    EXPECT_FLOAT_EQ(m.mass_kg(), v.mass_kg);  // on the ground: nothing learnt
    MassEstimate::FlightCondition flying;
    flying.flying = true;
    for (int i = 0; i < 500; ++i) {
        m.step(kDt, true, flying, accel_z, thrust, v);
    }
    EXPECT_NEAR(m.mass_kg(), 1.1f * v.mass_kg, 1e-4f);
    m.step(kDt, false, flying, accel_z, thrust, v);  // a controller that does not adapt
    EXPECT_FLOAT_EQ(m.mass_kg(), v.mass_kg);
}

// --- ground calibration --------------------------------------------------------------------

TEST(GroundCalibration, TooFewSamplesKeepTheConfiguredMarker) {
    GroundCalibration cal;
    cal.collect(Vec3::Zero(), kAtRest, Quat::Identity());
    EXPECT_FALSE(cal.finish().has_value());
    EXPECT_EQ(cal.roll_rad(), 0.0f);
}

TEST(GroundCalibration, FindsTheMarkersTilt) {
    GroundCalibration cal;
    // The body sits level; the marker reports a 3° roll.
    const Quat q_mv = eulerToQuat(degToRad(3.0f), 0.0f, 0.0f);
    for (int i = 0; i < cal.config().samples_required + 10; ++i) {
        cal.collect(Vec3::Zero(), kAtRest, q_mv);
    }
    const std::optional<Vec3> rpy = cal.finish();
    ASSERT_TRUE(rpy.has_value());
    EXPECT_NEAR(std::fabs(rpy->x()), degToRad(3.0f), degToRad(0.2f));
    EXPECT_FLOAT_EQ(cal.roll_rad(), rpy->x());
    EXPECT_FALSE(cal.finish().has_value());  // a new collection started
}

// --- landing probe -------------------------------------------------------------------------

TEST(LandingProbe, CapsTheThrustOnASpikeForAtMostItsTimeThenCoolsDown) {
    VehicleConfig v;
    v.landing_probe_thrust = 0.5f;
    LandingProbe probe;
    const float mass = 0.033f;
    EXPECT_FALSE(probe.step(kDt, true, 0.0f, mass, v).has_value());  // no spike
    const std::optional<float> cap = probe.step(kDt, true, 1.0f, mass, v);
    ASSERT_TRUE(cap.has_value());
    EXPECT_FLOAT_EQ(*cap, 0.5f * mass * kGravity_m_s2);
    int probing = 1;
    while (probe.step(kDt, true, 1.0f, mass, v).has_value()) {
        ++probing;
        ASSERT_LT(probing, 100);
    }
    EXPECT_NEAR(probing * kDt, v.landing_probe_max_s, 1.5f * kDt);
    // Cooling down: the spike that is still there starts no new probe at once.
    EXPECT_FALSE(probe.step(kDt, true, 1.0f, mass, v).has_value());
}

TEST(LandingProbe, OnlyWhileLanding) {
    VehicleConfig v;
    v.landing_probe_thrust = 0.5f;
    LandingProbe probe;
    EXPECT_FALSE(probe.step(kDt, false, 1.0f, 0.033f, v).has_value());
    EXPECT_FALSE(probe.probing());
    v.landing_probe_thrust = 0.0f;  // off
    EXPECT_FALSE(probe.step(kDt, true, 1.0f, 0.033f, v).has_value());
}

// --- measurement filter --------------------------------------------------------------------

TEST(MeasurementFilter, StartsAtTheFirstPoseAndRestartsWhenNotFinite) {
    MeasurementFilter f;
    f.configure(30.0f, true);
    EXPECT_FALSE(f.ready());
    f.step(kDt, Vec3(1.0f, 2.0f, 3.0f));
    EXPECT_TRUE(f.ready());
    EXPECT_EQ(f.p(), Vec3(1.0f, 2.0f, 3.0f));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    f.step(kDt, Vec3(nan, 0.0f, 0.0f));
    EXPECT_FALSE(f.finite());
    f.step(kDt, Vec3(0.5f, 0.5f, 0.5f));
    EXPECT_TRUE(f.finite());
    EXPECT_EQ(f.p(), Vec3(0.5f, 0.5f, 0.5f));
}

TEST(MeasurementFilter, LagCompensationAddsBackTheFiltersLag) {
    VehicleConfig v;
    v.measurement_lag_compensation = 1;
    MeasurementFilter f;
    f.configure(v.measurement_lambda_rad_s, true);
    // A body moving at 1 m/s along x: the filter's output lags by 3/Λ, the compensation
    // removes most of it.
    for (int i = 0; i <= 200; ++i) {
        f.step(kDt, Vec3(i * kDt, 0.0f, 0.0f));
    }
    const float truth = 200 * kDt;
    EXPECT_LT(std::fabs(f.position_m(true, v).x() - truth),
              0.2f * std::fabs(f.position_m(false, v).x() - truth));
    EXPECT_EQ(f.position_m(false, v), f.p());
}

// --- setpoint input ------------------------------------------------------------------------

TEST(SetpointInput, ExtrapolatesAnOldSetpointAlongItsVelocity) {
    SetpointInput in;
    Setpoint sp;
    sp.position_m = Vec3(1.0f, 0.0f, 1.0f);
    sp.velocity_m_s = Vec3(1.0f, 0.0f, 0.0f);
    in.receive(sp, false, 100);
    SetpointInput::Timing t;
    t.tick = 150;  // 50 ms later
    t.extrapolate_max_s = 0.1f;
    const Setpoint out = in.step(kDt, sp, true, false, t);
    EXPECT_NEAR(out.position_m.x(), 1.05f, 1e-6f);
    EXPECT_NEAR(in.extrapolated_m().x(), 1.05f, 1e-6f);
    t.tick = 1100;  // 1 s later: no further than the limit
    EXPECT_NEAR(in.step(kDt, sp, true, false, t).position_m.x(), 1.1f, 1e-6f);
    EXPECT_NEAR(in.step(kDt, sp, false, false, t).position_m.x(), 1.0f, 1e-6f);  // not flying
}

TEST(SetpointInput, ASmoothSetpointIsTrackedAsItIs) {
    SetpointInput in;
    in.setLambda(5.0f);
    Setpoint sp;
    sp.position_m = Vec3(0.3f, 0.0f, 1.0f);
    in.receive(sp, true, 10);
    SetpointInput::Timing t;
    t.tick = 10;
    in.step(kDt, sp, true, false, t);
    EXPECT_EQ(in.filter().p(), sp.position_m);
    in.receive(sp, false, 10);  // the same point, not smooth: through the filter
    in.holdAt(Vec3::Zero());
    in.step(kDt, sp, true, false, t);
    EXPECT_LT(in.filter().p().x(), 0.3f);
}

// The feed-forward lead of a setpoint tracked as it is follows the setpoint's own jerk. It once
// took the filter's (its state against its last input), which after the filter is set from
// outside reads −3Λ²v − 3Λa: with a 20 ms lead a brake of 1.05 m/s² at 0.7 m/s, the figure-8's
// 0.1 m lag (docs/results.md).
TEST(SetpointInput, TheLeadOfATrackedSetpointFollowsItsOwnJerk) {
    SetpointInput in;
    in.setLambda(5.0f);
    SetpointInput::Timing t;
    constexpr float kLead_s = 0.02f;
    constexpr float kJerk_m_s3 = 2.0f;
    Setpoint sp;
    for (int i = 0; i < 10; ++i) {  // constant speed: no acceleration, no jerk
        t.tick = static_cast<std::uint64_t>(i);
        sp.position_m = Vec3(0.7f * kDt * static_cast<float>(i), 0.0f, 1.0f);
        sp.velocity_m_s = Vec3(0.7f, 0.0f, 0.0f);
        in.receive(sp, true, t.tick);
        in.step(kDt, sp, true, false, t);
    }
    EXPECT_NEAR(in.accelerationWithLead(0.0f, kLead_s).x(), 0.0f, 1e-4f);
    for (int i = 10; i < 20; ++i) {  // a = j·t: the lead adds j·lead
        t.tick = static_cast<std::uint64_t>(i);
        sp.accel_m_s2 = Vec3(kJerk_m_s3 * kDt * static_cast<float>(i - 9), 0.0f, 0.0f);
        in.receive(sp, true, t.tick);
        in.step(kDt, sp, true, false, t);
    }
    EXPECT_NEAR(in.accelerationWithLead(0.0f, kLead_s).x(),
                sp.accel_m_s2.x() + kLead_s * kJerk_m_s3, 1e-3f);
    EXPECT_NEAR(in.accelerationWithLead(kLead_s, 0.0f).x(), sp.accel_m_s2.x(), 1e-6f);
}

// Through the filter, the lead is the filtered one: a reference that jumps makes the filter
// accelerate, and only filtered_lead_s adds the filter's jerk to it.
TEST(SetpointInput, AFilteredSetpointTakesTheFilteredLead) {
    SetpointInput in;
    in.setLambda(5.0f);
    SetpointInput::Timing t;
    Setpoint sp;
    sp.position_m = Vec3(0.0f, 0.0f, 1.0f);
    in.restartAt(sp.position_m, 0.0f);
    sp.position_m = Vec3(1.0f, 0.0f, 1.0f);
    for (int i = 0; i < 5; ++i) {
        t.tick = static_cast<std::uint64_t>(i);
        in.receive(sp, false, t.tick);
        in.step(kDt, sp, true, false, t);
    }
    const float a_x = in.filter().a().x();
    EXPECT_GT(a_x, 0.0f);
    EXPECT_FLOAT_EQ(in.accelerationWithLead(0.0f, 0.05f).x(), a_x);
    EXPECT_GT(std::fabs(in.accelerationWithLead(0.05f, 0.0f).x() - a_x), 1e-3f);
}

// --- detectors -----------------------------------------------------------------------------

TEST(FlightDetectors, ThrustRateCompensationIgnoresBodyZDuringFastThrustChanges) {
    FlightParams params = defaultFlightParams();
    params.vehicle.collision_thrust_rate_N_s = 1.0f;
    FlightDetectors with, without;
    with.configure(params.landing, params.collision);
    without.configure(params.landing, params.collision);
    DetectorInput in;
    in.f_e_raw_N = Vec3(0.0f, 0.0f, 0.3f);  // along body z (level vehicle)
    in.thrust_model_N = 0.0f;
    DetectorResult a = with.step(kDt, in, {false, true}, params.vehicle);
    in.thrust_model_N = 0.5f;  // 50 N/s: far above the rate of full compensation
    a = with.step(kDt, in, {false, true}, params.vehicle);
    EXPECT_NEAR(a.f_collision_N.norm(), 0.0f, 1e-6f);
    const DetectorResult b = without.step(kDt, in, {false, false}, params.vehicle);
    EXPECT_EQ(b.f_collision_N, in.f_e_raw_N);
}

TEST(FlightDetectors, FastForceFollowsTheRawForce) {
    VehicleConfig v;
    v.landing_fast_gain = 20.0f;
    FlightDetectors d;
    for (int i = 0; i < 100; ++i) {
        d.updateFastForce(kDt, Vec3(0.0f, 0.0f, 0.1f), v);
    }
    EXPECT_NEAR(d.fastForce_N().z(), 0.1f, 1e-4f);
}

// --- the controller table ------------------------------------------------------------------

TEST(ControllerTable, EveryKindHasItsEntryAndUnknownFliesThePaper) {
    for (ControllerKind k :
         {ControllerKind::Nanoswarm, ControllerKind::Paper, ControllerKind::EulerPid}) {
        EXPECT_EQ(controllerEntry(k).kind, k);
        EXPECT_NE(controllerEntry(k).position_law, nullptr);
        EXPECT_NE(controllerEntry(k).attitude_law, nullptr);
    }
    EXPECT_EQ(controllerEntry(static_cast<ControllerKind>(200)).kind, ControllerKind::Paper);
    EXPECT_TRUE(controllerEntry(ControllerKind::Nanoswarm).traits.landing_probe);
    EXPECT_FALSE(controllerEntry(ControllerKind::Paper).traits.landing_probe);
}

TEST(ControllerTable, EachEntryHoversAtRest) {
    // At the setpoint, at rest, level: every law asks for the weight and (almost) no torque.
    for (ControllerKind k :
         {ControllerKind::Nanoswarm, ControllerKind::Paper, ControllerKind::EulerPid}) {
        FlightParams params = defaultFlightParams();
        applyControllerPreset(params, k);
        ControllerLaws laws;
        laws.configure(params);
        laws.reset(Quat::Identity());
        ControllerInput in;
        in.dt_s = kDt;
        in.params = &params;
        in.mass_kg = params.vehicle.mass_kg;
        in.p_d_m = in.p_hat_m = Vec3(0.0f, 0.0f, 1.0f);
        ControllerOutput out;
        const ControllerEntry& e = controllerEntry(k);
        e.position_law(laws, in, out);
        EXPECT_NEAR(out.thrust_N, params.vehicle.mass_kg * kGravity_m_s2, 0.02f) << int(k);
        in.dt_s = 0.002f;
        in.q_di = out.q_di;
        in.thrust_N = out.thrust_N;
        e.attitude_law(laws, in, out);
        EXPECT_NEAR(out.tau_cmd_Nm.norm(), 0.0f, 1e-6f) << int(k);
        const float sum = out.motor_thrust_N[0] + out.motor_thrust_N[1] + out.motor_thrust_N[2] +
                          out.motor_thrust_N[3];
        EXPECT_NEAR(sum, out.thrust_N, 0.01f) << int(k);
    }
}

}  // namespace

namespace {

// --- pose input ----------------------------------------------------------------------------

PoseMeasurement poseAt(const Vec3& p) {
    PoseMeasurement pose;
    pose.position_m = p;
    return pose;
}

TEST(PoseInput, RefusesJumpsAndNonFinitePosesButReacquiresAfterTheTimeout) {
    const FlightParams params = defaultFlightParams();
    PoseInput in;
    EXPECT_FALSE(in.have());
    ASSERT_TRUE(in.offer(poseAt(Vec3(0.0f, 0.0f, 0.0f)), 0, 0.001f, params));
    EXPECT_TRUE(in.have());
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(in.offer(poseAt(Vec3(nan, 0.0f, 0.0f)), 10, 0.001f, params));
    EXPECT_FALSE(in.offer(poseAt(Vec3(1.0f, 0.0f, 0.0f)), 10, 0.001f, params));  // 1 m in 10 ms
    EXPECT_EQ(in.rejected(), 2u);
    EXPECT_TRUE(in.refusing(20, 0.001f));
    // Long after the last accepted pose: the vehicle may have been carried there.
    const auto later = static_cast<std::uint64_t>(1000.0f * (params.vehicle.pose_timeout_s + 0.5f));
    EXPECT_TRUE(in.offer(poseAt(Vec3(1.0f, 0.0f, 0.0f)), later, 0.001f, params));
    EXPECT_FALSE(in.refusing(later + 2000, 0.001f));
}

TEST(PoseInput, AnAttitudeIsPendingUntilTaken) {
    const FlightParams params = defaultFlightParams();
    PoseInput in;
    PoseMeasurement pose = poseAt(Vec3::Zero());
    pose.has_attitude = true;
    pose.attitude_mv = Quat(2.0f, 0.0f, 0.0f, 0.0f);  // no rotation: refused
    EXPECT_FALSE(in.offer(pose, 0, 0.001f, params));
    pose.attitude_mv = Quat::Identity();
    ASSERT_TRUE(in.offer(pose, 0, 0.001f, params));
    EXPECT_TRUE(in.attitudePending());
    in.takeAttitude();
    EXPECT_FALSE(in.attitudePending());
    in.forget();
    EXPECT_FALSE(in.have());
}

TEST(PoseInput, FlightVolumeWithMarginAndNanOutside) {
    const SafetyConfig c = defaultFlightParams().safety;
    EXPECT_TRUE(insideFlightVolume(c, Vec3(0.0f, 0.0f, 1.0f), 0.0f));
    EXPECT_FALSE(insideFlightVolume(c, Vec3(c.x_max_m + 0.1f, 0.0f, 1.0f), 0.0f));
    EXPECT_TRUE(insideFlightVolume(c, Vec3(c.x_max_m + 0.1f, 0.0f, 1.0f), 0.2f));
    EXPECT_FALSE(insideFlightVolume(c, Vec3(std::nanf(""), 0.0f, 1.0f), 1.0f));
}

}  // namespace

namespace {

// --- attitude estimate ---------------------------------------------------------------------

TEST(AttitudeEstimate, TheFirstMocapAttitudeIsTakenAtOnce) {
    const FlightParams params = defaultFlightParams();
    AttitudeEstimate est;
    est.configure(params);
    est.resetFilters();
    EXPECT_FALSE(est.ready());
    ImuSample rest;
    rest.accel_m_s2 = kAtRest;
    est.filterImu(rest);
    const Quat q_bv = quatFromYaw(1.0f);
    est.update(0.002f, 2, 0.001f, &q_bv);
    EXPECT_TRUE(est.ready());
    EXPECT_LT(est.q_bi().angularDistance(q_bv), degToRad(0.5f));
    est.update(0.002f, 4, 0.001f, nullptr);  // no new pose: the AHRS carries on
    EXPECT_LT(est.q_bi().angularDistance(q_bv), degToRad(0.5f));
}

TEST(AttitudeEstimate, ReconfiguresOnlyWhenACutoffChanges) {
    FlightParams params = defaultFlightParams();
    AttitudeEstimate est;
    EXPECT_TRUE(est.configure(params));   // first time: set up
    EXPECT_FALSE(est.configure(params));  // unchanged: the filters keep their state
    params.vehicle.accel_lpf_hz += 5.0f;
    EXPECT_TRUE(est.configure(params));
}

}  // namespace
