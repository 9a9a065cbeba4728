#pragma once
// Parameters that belong to the CRTP services rather than to the flight stack (FlightParams):
// the high-level commander, the setpoint watchdog, the e-stop flag, localization noise, battery
// thresholds. Bitcraze's names where the quantity is the same (hlCommander.*, stabilizer.stop,
// locSrv.*, commander.enHighLevel, pm.*), so existing scripts keep working.
#include <cstddef>
#include <cstdint>

namespace ns::fw {

struct ServiceParams {
    // hlCommander: group mask (commands with mask 0 or a shared bit apply) and the default
    // take-off / landing speeds of the *_WITH_VELOCITY commands.
    std::uint8_t hl_groupmask = 0;
    float hl_vtoff_m_s = 0.5f;
    float hl_vland_m_s = 0.5f;
    // Setpoint watchdog (docs/protocol.md): hold position after hold_s without setpoints (or,
    // under the high-level commander, without any uplink packet), land after land_s.
    float wdt_hold_s = 0.5f;
    float wdt_land_s = 2.0f;
    std::uint8_t wdt_hl_link = 1;  // 1: the high-level commander is covered by the link watchdog
    // stabilizer.stop ≠ 0: emergency stop (latching, as in the stock firmware).
    std::uint8_t stab_stop = 0;
    // Measurement noise of external position / attitude (kept for client compatibility; the
    // onboard filters are tuned by posFilt.* and ahrs.*).
    float ext_pos_std_m = 0.01f;
    float ext_quat_std = 4.5e-3f;
    std::uint8_t en_high_level = 1;  // deprecated no-op, as in the stock firmware
    // Battery: pm.state becomes lowPower below low_v.
    float pm_low_v = 3.2f;
    float pm_critical_v = 3.0f;
    // Attitude-type setpoints (RPYT, z-distance, alt-hold, manual, CPPM) drive a kinematic
    // reference for the position-controlled vehicle; its horizontal velocity decays with this
    // drag (1/s) so a levelled stick stops the vehicle.
    float att_ref_drag_1_s = 1.0f;

    // --- stock names for bitcraze's clients (docs/stock-surface.md) --------------------------
    // Every deck.bc* flag reads this one read-only byte: no deck is attached.
    std::uint8_t deck_none = 0;
    // Triggers, as in the stock firmware: a nonzero write starts the action at the next tick
    // and the flag clears itself (firmware/services/stock_compat.hpp).
    std::uint8_t kalman_reset = 0;  // kalman.resetEstimation
    std::uint8_t task_dump = 0;     // system.taskDump
    std::uint8_t prop_test = 0;     // health.startPropTest
    std::uint8_t bat_test = 0;      // health.startBatTest
    std::uint8_t storage_stats = 0;  // system.storageStats
    std::uint8_t assert_info = 0;    // system.assertInfo
    // stabilizer.controller: stock's controller number, mapped onto ctrl.type by StockCompat
    // (0 auto, 1 PID → euler-pid; 2 Mellinger, 4 Brescianini, 5 Lee → this stack's geometric
    // law; 3 INDI refused). stabilizer.estimator: 1 (complementary) is all this stack has.
    std::uint8_t stock_controller = 0;
    std::uint8_t stock_estimator = 1;
    // led.bitmask: stock overrides the onboard LEDs with it; this vehicle drives no LEDs, so a
    // change is answered on the console (cflib's sbs_swarm.py light check writes 255, then 0).
    std::uint8_t led_bitmask = 0;
    // Terms of the stock PID controller that this stack's loops do not have (the rate loop's I
    // and D, the D terms, velocity feed-forward, the PWM hover base): cfclient's Tuning tab
    // writes them, so they exist, read 0, and refuse any other value.
    float absent_gain = 0.0f;
    std::uint16_t absent_thrust_base = 0;
};

struct ServiceParamDescriptor {
    const char* group;
    const char* name;
    std::uint8_t type;  // CRTP param type byte (crtp::param_type), read-only flag included
    float min;
    float max;
    std::size_t offset;  // into ServiceParams
};

std::size_t serviceParamCount();
const ServiceParamDescriptor& serviceParamAt(std::size_t index);
// Whether a link may change it only on the ground (docs/protocol.md, "Parameters in flight"):
// the setpoint watchdog's timings. Everything else here (the e-stop flag, group mask, ...)
// stays writable in flight.
bool serviceParamGroundOnly(const ServiceParamDescriptor& d);

}  // namespace ns::fw
