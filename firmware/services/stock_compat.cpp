#include "firmware/services/stock_compat.hpp"

#include "core/crtp/supervisor.hpp"
#include "firmware/services/text.hpp"

namespace ns::fw {

// --- PoseCovariance ---------------------------------------------------------------------------

void PoseCovariance::reset(float position_var_m2, float velocity_var_m2_s2) {
    pp_ = position_var_m2;
    pv_ = 0.0f;
    vv_ = velocity_var_m2_s2;
}

float PoseCovariance::positionVar(float t) const {
    return pp_ + 2.0f * pv_ * t + vv_ * t * t + kAccelNoise * t * t * t / 3.0f;
}

float PoseCovariance::velocityVar(float t) const {
    return vv_ + kAccelNoise * t;
}

void PoseCovariance::update(float elapsed_s, float meas_var_m2) {
    const float t = elapsed_s;
    const float pp = positionVar(t);
    const float pv = pv_ + vv_ * t + 0.5f * kAccelNoise * t * t;
    const float vv = velocityVar(t);
    // Measurement of the position: H = [1 0]. Written with R / S so a huge prior (1e4 m²) and a
    // tiny R (1e-4 m²) keep their ratio in float.
    const float s = pp + meas_var_m2;
    pp_ = pp * (meas_var_m2 / s);
    pv_ = pv * (meas_var_m2 / s);
    const float vv_new = vv - pv * pv / s;
    vv_ = vv_new > 0.0f ? vv_new : 0.0f;
}

// --- StockCompat ------------------------------------------------------------------------------

StockCompat::StockCompat(Vehicle& vehicle, Console& console, ServiceParams& params,
                         const Supervisor& supervisor, const LogService& log)
    : vehicle_(vehicle),
      console_(console),
      params_(params),
      log_(log),
      prop_test_(vehicle, console, supervisor) {
    resetCovariance();  // the boot state is a reset one
}

void StockCompat::tick(std::uint32_t now_ms, const ServiceLogFrame& frame) {
    now_ms_ = now_ms;
    trackPoses();
    pollReset();
    pollTaskDump();
    if (params_.prop_test != 0) {
        params_.prop_test = 0;
        prop_test_.start(now_ms);
    }
    pollConsoleButtons();
    pollController();
    prop_test_.tick(now_ms, frame.pm_vbat_V, frame.curr_raw_A);
}

float StockCompat::sinceUpdate_s() const {
    return static_cast<float>(now_ms_ - update_ms_) * 0.001f;
}

void StockCompat::resetCovariance() {
    cov_[0].reset(kInitialStdXY_m * kInitialStdXY_m, kInitialStdV_m_s * kInitialStdV_m_s);
    cov_[1].reset(kInitialStdXY_m * kInitialStdXY_m, kInitialStdV_m_s * kInitialStdV_m_s);
    cov_[2].reset(kInitialStdZ_m * kInitialStdZ_m, kInitialStdV_m_s * kInitialStdV_m_s);
    update_ms_ = now_ms_;
}

// An accepted pose restarts the vehicle's pose age (rejected ones do not), so a falling age is
// a pose the estimator took.
void StockCompat::trackPoses() {
    const float age_s = vehicle_.telemetry().pose_age_s;
    const bool fresh = age_s < last_pose_age_s_;
    last_pose_age_s_ = age_s;
    if (!fresh) {
        return;
    }
    const float std_m = params_.ext_pos_std_m > 1e-4f ? params_.ext_pos_std_m : 1e-4f;
    const float elapsed_s = sinceUpdate_s();
    for (PoseCovariance& c : cov_) {
        c.update(elapsed_s, std_m * std_m);
    }
    update_ms_ = now_ms_;
}

// The other buttons of cfclient's Console tab: each answers on the console, as stock does.
void StockCompat::pollConsoleButtons() {
    if (params_.bat_test != 0) {
        params_.bat_test = 0;
        // Stock runs all four motors at PWM 40000 (61 %): more than this airframe weighs.
        console_.print("HEALTH: battery test not available: it would lift the vehicle\n");
    }
    if (params_.storage_stats != 0) {
        params_.storage_stats = 0;
        console_.print("STORAGE: no persistent storage, parameters start from defaults\n");
    }
    if (params_.assert_info != 0) {
        params_.assert_info = 0;
        console_.print("SYS: No assert information\n");  // this stack has no asserts to keep
    }
    if (params_.led_bitmask != led_seen_) {
        led_seen_ = params_.led_bitmask;
        Line l;
        l.add("LED: bitmask 0x").hex(led_seen_, 2).add(" (this vehicle drives no LEDs)\n");
        console_.print(l.view());
    }
}

// stabilizer.controller (cflib's PositionHlCommander(controller=...), the examples' "1" / "2"):
// stock's PID is this stack's Euler-PID cascade; Mellinger, Brescianini and Lee are geometric
// tracking laws, whose nearest here is the quaternion law of ctrl.type nanoswarm (or paper, if
// that flies already); INDI has no counterpart. A write of ctrl.type shows here too.
void StockCompat::pollController() {
    const std::uint8_t want = params_.stock_controller;
    const bool pid_now = vehicle_.controller() == ControllerKind::EulerPid;
    if (want == controller_seen_) {
        if (pid_now != (want == 1)) {  // ctrl.type changed underneath
            params_.stock_controller = pid_now ? 1 : 0;
            controller_seen_ = params_.stock_controller;
        }
        return;
    }
    const FlightState s = vehicle_.state();
    const char* refusal = want == 3 ? "INDI is not available"
                          : (s != FlightState::Idle && s != FlightState::Landed) ? "in flight"
                                                                                 : nullptr;
    if (refusal != nullptr) {
        params_.stock_controller = controller_seen_;  // pushed back to the client's cache
        Line l;
        l.add("STAB: stabilizer.controller ").add(static_cast<std::int32_t>(want));
        console_.print(l.add(" refused: ").add(refusal).add("\n").view());
        return;
    }
    controller_seen_ = want;
    if (want == 1 && !pid_now) {
        vehicle_.selectController(ControllerKind::EulerPid);
    } else if (want != 1 && pid_now) {
        vehicle_.selectController(ControllerKind::Nanoswarm);
    }
    Line l;
    l.add("STAB: stabilizer.controller ")
        .add(static_cast<std::int32_t>(want))
        .add(" -> ctrl.type ");
    console_.print(l.add(controllerName(vehicle_.controller())).add("\n").view());
}

void StockCompat::pollReset() {
    if (params_.kalman_reset == 0) {
        return;
    }
    params_.kalman_reset = 0;
    if (!vehicle_.resetEstimator()) {
        // In the air a reset would leave the vehicle without an estimate until the next pose:
        // the pose failsafe would take over. Stock resets anyway; here it is refused.
        console_.print("KALMAN: estimator reset refused in flight\n");
        return;
    }
    resetCovariance();
    ++resets_;
}

void StockCompat::pollTaskDump() {
    if (dump_line_ >= 0) {
        printDumpLine();  // one line a tick: the console buffer stays small
        return;
    }
    if (params_.task_dump == 0) {
        return;
    }
    params_.task_dump = 0;
    dump_prev_ = dump_now_;
    dump_now_.imu = vehicle_.ticks();
    dump_now_.attitude = vehicle_.attitudeUpdates();
    dump_now_.position = vehicle_.positionUpdates();
    dump_now_.motor_writes = vehicle_.motorWrites();
    dump_now_.log_packets = log_.packetsSent();
    dump_line_ = 0;
    printDumpLine();
}

// Stock prints "Load\tStack left\tName" per FreeRTOS task. This stack has no tasks and no clock
// (time is the vehicle's 1 kHz tick count), so each loop gets its measured rate over the ticks
// since the last dump (or boot) and its run count since boot.
void StockCompat::printDumpLine() {
    struct Row {
        const char* name;
        std::uint64_t now, prev;
    };
    const LoopCounters& a = dump_now_;
    const LoopCounters& b = dump_prev_;
    const Row rows[] = {
        {"imu+filters", a.imu, b.imu},           {"attitude", a.attitude, b.attitude},
        {"position", a.position, b.position},    {"motors", a.motor_writes, b.motor_writes},
        {"logTx", a.log_packets, b.log_packets},
    };
    constexpr int kRows = static_cast<int>(sizeof(rows) / sizeof(rows[0]));
    Line l;
    if (dump_line_ == 0) {
        console_.print("SYSLOAD: Task dump\n");
        console_.print("SYSLOAD: Rate[Hz]\tRuns\tName\n");
    } else if (dump_line_ <= kRows) {
        const Row& r = rows[dump_line_ - 1];
        const float span_s = static_cast<float>(a.imu - b.imu) * Vehicle::kTick_s;
        const float rate = span_s > 0.0f ? static_cast<float>(r.now - r.prev) / span_s : 0.0f;
        const auto runs = static_cast<std::int32_t>(r.now > 0x7FFFFFFFu ? 0x7FFFFFFFu : r.now);
        l.add("SYSLOAD: ").fixed(rate, 2).add(" \t").add(runs).add(" \t").add(r.name).add("\n");
        console_.print(l.view());
    }
    dump_line_ = dump_line_ < kRows ? dump_line_ + 1 : -1;
}

void StockCompat::fill(ServiceLogFrame& f) const {
    const std::array<float, 4>& m = vehicle_.motorCommands();
    const float max_N = vehicle_.params().allocation.motor_max_N;
    std::uint16_t pwm[4] = {};
    for (std::size_t i = 0; i < 4; ++i) {
        float r = max_N > 0.0f ? m[i] / max_N : 0.0f;
        r = r > 0.0f ? (r < 1.0f ? r : 1.0f) : 0.0f;  // NaN reads as 0
        pwm[i] = static_cast<std::uint16_t>(r * 65535.0f + 0.5f);
    }
    f.motor_m1 = pwm[0];
    f.motor_m2 = pwm[1];
    f.motor_m3 = pwm[2];
    f.motor_m4 = pwm[3];
    using namespace crtp::supervisor_bits;
    f.sys_canfly = (f.supervisor_info & kCanFly) != 0 ? 1 : 0;
    f.sys_is_flying = (f.supervisor_info & kIsFlying) != 0 ? 1 : 0;
    f.sys_is_tumbled = (f.supervisor_info & kIsTumbled) != 0 ? 1 : 0;
    const float t = sinceUpdate_s();
    f.kalman_var_px = cov_[0].velocityVar(t);
    f.kalman_var_py = cov_[1].velocityVar(t);
    f.kalman_var_pz = cov_[2].velocityVar(t);
    f.kalman_var_x = cov_[0].positionVar(t);
    f.kalman_var_y = cov_[1].positionVar(t);
    f.kalman_var_z = cov_[2].positionVar(t);
    f.health_motor_pass = prop_test_.passBits();
    f.health_motor_test_count = prop_test_.testCount();
    fillController(f);
}

// The names of cfclient's PID-tuning configurations, from what this stack's loops track: the
// desired attitude q_di, the prefiltered body rate ω_df, the commanded torque and thrust, the
// position loop's filtered reference. Angles in the convention of stateEstimate.* (pitch and
// pitch rate with the stock's legacy sign), so the configurations' plots compare like with like.
void StockCompat::fillController(ServiceLogFrame& f) const {
    constexpr float kDeg = 57.2957795f;
    const TelemetryFrame& t = vehicle_.telemetry();
    f.ctl_roll_deg = t.attd_roll * kDeg;
    f.ctl_pitch_deg = -t.attd_pitch * kDeg;  // legacy sign, as stateEstimate.pitch
    f.ctl_yaw_deg = t.attd_yaw * kDeg;
    f.ctl_roll_rate = t.attf_wx * kDeg;
    f.ctl_pitch_rate = -t.attf_wy * kDeg;  // stock's rate loop runs on -gyro.y as well
    f.ctl_yaw_rate = t.attf_wz * kDeg;
    const float max_N = 4.0f * vehicle_.params().allocation.motor_max_N;
    f.ctl_cmd_thrust = max_N > 0.0f ? t.thrust_N / max_N * 65535.0f : 0.0f;
    f.ctl_cmd_roll = t.tau_x;
    f.ctl_cmd_pitch = t.tau_y;
    f.ctl_cmd_yaw = t.tau_z;
    f.pos_target_x = t.des_x;
    f.pos_target_y = t.des_y;
    f.pos_target_z = t.des_z;
    f.pos_target_vx = t.des_vx;
    f.pos_target_vy = t.des_vy;
    f.pos_target_vz = t.des_vz;
    f.kalman_state_x = t.est_x;
    f.kalman_state_y = t.est_y;
    f.kalman_state_z = t.est_z;
}

}  // namespace ns::fw
