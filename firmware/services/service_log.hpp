#pragma once
// Log variables of the CRTP services, with the types and names of bitcraze's firmware where the
// quantity is the same (pm.*, supervisor.info, radio.*, locSrv.*, ext_pos.*, stabilizer.*), plus
// the onboard current measurement (paper: the current-measurement module) and the watchdog.
// The router refreshes one ServiceLogFrame every tick; the log service samples it by descriptor.
#include <cstddef>
#include <cstdint>

#include "core/crtp/log.hpp"

namespace ns::fw {

struct ServiceLogFrame {
    // Power management and the current-measurement module.
    float pm_vbat_V = 0.0f;
    std::uint16_t pm_vbat_mV = 0;
    std::int8_t pm_state = 0;  // 0 battery, 1 charging, 2 charged, 3 lowPower, 4 shutDown
    std::uint8_t pm_level_pct = 0;
    float curr_A = 0.0f;      // low-passed current measurement
    float curr_raw_A = 0.0f;  // last raw sample
    float curr_power_W = 0.0f;
    float curr_charge_mAh = 0.0f;  // used since boot
    // Supervisor.
    std::uint16_t supervisor_info = 0;
    // Radio / link statistics (the vehicle side of link quality).
    std::uint8_t radio_rssi = 0;
    std::uint8_t radio_connected = 0;
    std::uint16_t radio_rx_bc = 0;
    std::uint16_t radio_rx_uc = 0;
    std::uint16_t crtp_tx_dropped = 0;
    std::uint16_t crtp_rx_rejected = 0;
    // Last external measurement.
    float loc_x = 0.0f, loc_y = 0.0f, loc_z = 0.0f;
    float loc_qx = 0.0f, loc_qy = 0.0f, loc_qz = 0.0f, loc_qw = 1.0f;
    float ext_x = 0.0f, ext_y = 0.0f, ext_z = 0.0f;
    // stabilizer.* as cfclient's flight tab reads them (deg, thrust in 0..65535 units).
    float stab_roll = 0.0f, stab_pitch = 0.0f, stab_yaw = 0.0f, stab_thrust = 0.0f;
    // Commander: active source (0 none, 1 high-level, 2 CRTP), watchdog state (0 ok, 1 hold,
    // 2 landing), age of what the watchdog watches (s), high-level planner state.
    std::uint8_t cmdr_source = 0;
    std::uint8_t wdt_state = 0;
    float wdt_age_s = 0.0f;
    std::uint8_t hl_state = 0;

    // --- stock names for bitcraze's clients (docs/stock-surface.md), StockCompat::fill ------
    // Motor commands as the stock PWM ratio 0..65535 (thrust / allocation.motor_max_N); the
    // newtons stay in the telemetry as motor.f1..f4.
    std::uint16_t motor_m1 = 0, motor_m2 = 0, motor_m3 = 0, motor_m4 = 0;
    // supervisor.info bits 3, 4, 5 as the stock's deprecated sys.* bytes.
    std::uint8_t sys_canfly = 0, sys_is_flying = 0, sys_is_tumbled = 0;
    // Covariance of the pose fusion (StockCompat): velocity (varP*, (m/s)²) and position
    // (var*, m²) per axis.
    float kalman_var_px = 0.0f, kalman_var_py = 0.0f, kalman_var_pz = 0.0f;
    float kalman_var_x = 0.0f, kalman_var_y = 0.0f, kalman_var_z = 0.0f;
    // health.startPropTest: bits 0..3 motor passed, bit 7 test finished; tests run.
    std::uint8_t health_motor_pass = 0;
    std::uint16_t health_motor_test_count = 0;
    // cfclient's PID-tuning log configurations: the attitude reference (deg) and the body rates
    // the attitude law tracks (deg/s), the commanded thrust (0..65535 as stabilizer.thrust) and
    // torques (N m), the position loop's filtered target (m, m/s, world frame).
    float ctl_roll_deg = 0.0f, ctl_pitch_deg = 0.0f, ctl_yaw_deg = 0.0f;
    float ctl_roll_rate = 0.0f, ctl_pitch_rate = 0.0f, ctl_yaw_rate = 0.0f;
    float ctl_cmd_thrust = 0.0f, ctl_cmd_roll = 0.0f, ctl_cmd_pitch = 0.0f, ctl_cmd_yaw = 0.0f;
    float pos_target_x = 0.0f, pos_target_y = 0.0f, pos_target_z = 0.0f;
    float pos_target_vx = 0.0f, pos_target_vy = 0.0f, pos_target_vz = 0.0f;
    // kalman.stateX/Y/Z: the position estimate (m), what cflib's examples log under that name.
    float kalman_state_x = 0.0f, kalman_state_y = 0.0f, kalman_state_z = 0.0f;
};

struct ServiceLogDescriptor {
    const char* group;
    const char* name;
    crtp::LogType type;  // storage type
    std::size_t offset;  // into ServiceLogFrame
};

std::size_t serviceLogCount();
const ServiceLogDescriptor& serviceLogAt(std::size_t index);

// The value of a service variable: integer storage as int32, float as float.
bool serviceLogIsFloat(const ServiceLogDescriptor& d);
float serviceLogFloat(const ServiceLogFrame& f, const ServiceLogDescriptor& d);
std::int32_t serviceLogInt(const ServiceLogFrame& f, const ServiceLogDescriptor& d);

}  // namespace ns::fw
