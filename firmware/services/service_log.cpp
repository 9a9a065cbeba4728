#include "firmware/services/service_log.hpp"

#include <climits>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace ns::fw {
namespace {

static_assert(std::is_standard_layout_v<ServiceLogFrame>, "offsetof needs a standard layout");

using crtp::LogType;

#define NS_SL(group, name, type, field) \
    { group, name, LogType::type, offsetof(ServiceLogFrame, field) }

constexpr ServiceLogDescriptor kServiceLog[] = {
    NS_SL("pm", "vbat", Float, pm_vbat_V),
    NS_SL("pm", "vbatMV", Uint16, pm_vbat_mV),
    NS_SL("pm", "state", Int8, pm_state),
    NS_SL("pm", "batteryLevel", Uint8, pm_level_pct),
    NS_SL("currMeas", "current", Float, curr_A),
    NS_SL("currMeas", "raw", Float, curr_raw_A),
    NS_SL("currMeas", "power", Float, curr_power_W),
    NS_SL("currMeas", "charge", Float, curr_charge_mAh),
    NS_SL("supervisor", "info", Uint16, supervisor_info),
    NS_SL("radio", "rssi", Uint8, radio_rssi),
    NS_SL("radio", "isConnected", Uint8, radio_connected),
    NS_SL("radio", "numRxBc", Uint16, radio_rx_bc),
    NS_SL("radio", "numRxUc", Uint16, radio_rx_uc),
    NS_SL("crtp", "txDropped", Uint16, crtp_tx_dropped),
    NS_SL("crtp", "rxRejected", Uint16, crtp_rx_rejected),
    NS_SL("locSrv", "x", Float, loc_x),
    NS_SL("locSrv", "y", Float, loc_y),
    NS_SL("locSrv", "z", Float, loc_z),
    NS_SL("locSrv", "qx", Float, loc_qx),
    NS_SL("locSrv", "qy", Float, loc_qy),
    NS_SL("locSrv", "qz", Float, loc_qz),
    NS_SL("locSrv", "qw", Float, loc_qw),
    NS_SL("ext_pos", "X", Float, ext_x),
    NS_SL("ext_pos", "Y", Float, ext_y),
    NS_SL("ext_pos", "Z", Float, ext_z),
    NS_SL("stabilizer", "roll", Float, stab_roll),
    NS_SL("stabilizer", "pitch", Float, stab_pitch),
    NS_SL("stabilizer", "yaw", Float, stab_yaw),
    NS_SL("stabilizer", "thrust", Float, stab_thrust),
    NS_SL("cmdrWdt", "source", Uint8, cmdr_source),
    NS_SL("cmdrWdt", "state", Uint8, wdt_state),
    NS_SL("cmdrWdt", "age", Float, wdt_age_s),
    NS_SL("hlCommander", "state", Uint8, hl_state),
    // stock names for bitcraze's clients (docs/stock-surface.md)
    NS_SL("motor", "m1", Uint16, motor_m1),
    NS_SL("motor", "m2", Uint16, motor_m2),
    NS_SL("motor", "m3", Uint16, motor_m3),
    NS_SL("motor", "m4", Uint16, motor_m4),
    NS_SL("sys", "canfly", Uint8, sys_canfly),
    NS_SL("sys", "isFlying", Uint8, sys_is_flying),
    NS_SL("sys", "isTumbled", Uint8, sys_is_tumbled),
    NS_SL("kalman", "varPX", Float, kalman_var_px),
    NS_SL("kalman", "varPY", Float, kalman_var_py),
    NS_SL("kalman", "varPZ", Float, kalman_var_pz),
    NS_SL("kalman", "varX", Float, kalman_var_x),
    NS_SL("kalman", "varY", Float, kalman_var_y),
    NS_SL("kalman", "varZ", Float, kalman_var_z),
    NS_SL("health", "motorPass", Uint8, health_motor_pass),
    NS_SL("health", "motorTestCount", Uint16, health_motor_test_count),
    NS_SL("controller", "roll", Float, ctl_roll_deg),
    NS_SL("controller", "pitch", Float, ctl_pitch_deg),
    NS_SL("controller", "yaw", Float, ctl_yaw_deg),
    NS_SL("controller", "rollRate", Float, ctl_roll_rate),
    NS_SL("controller", "pitchRate", Float, ctl_pitch_rate),
    NS_SL("controller", "yawRate", Float, ctl_yaw_rate),
    NS_SL("controller", "cmd_thrust", Float, ctl_cmd_thrust),
    NS_SL("controller", "cmd_roll", Float, ctl_cmd_roll),
    NS_SL("controller", "cmd_pitch", Float, ctl_cmd_pitch),
    NS_SL("controller", "cmd_yaw", Float, ctl_cmd_yaw),
    NS_SL("posCtl", "targetX", Float, pos_target_x),
    NS_SL("posCtl", "targetY", Float, pos_target_y),
    NS_SL("posCtl", "targetZ", Float, pos_target_z),
    NS_SL("posCtl", "targetVX", Float, pos_target_vx),
    NS_SL("posCtl", "targetVY", Float, pos_target_vy),
    NS_SL("posCtl", "targetVZ", Float, pos_target_vz),
    NS_SL("kalman", "stateX", Float, kalman_state_x),
    NS_SL("kalman", "stateY", Float, kalman_state_y),
    NS_SL("kalman", "stateZ", Float, kalman_state_z),
};

#undef NS_SL

constexpr std::size_t kCount = sizeof(kServiceLog) / sizeof(kServiceLog[0]);

}  // namespace

std::size_t serviceLogCount() {
    return kCount;
}

const ServiceLogDescriptor& serviceLogAt(std::size_t index) {
    return kServiceLog[index];
}

bool serviceLogIsFloat(const ServiceLogDescriptor& d) {
    return d.type == LogType::Float;
}

float serviceLogFloat(const ServiceLogFrame& f, const ServiceLogDescriptor& d) {
    if (d.type == LogType::Float) {
        float v;
        std::memcpy(&v, reinterpret_cast<const unsigned char*>(&f) + d.offset, sizeof v);
        return v;
    }
    return static_cast<float>(serviceLogInt(f, d));
}

std::int32_t serviceLogInt(const ServiceLogFrame& f, const ServiceLogDescriptor& d) {
    const unsigned char* p = reinterpret_cast<const unsigned char*>(&f) + d.offset;
    switch (d.type) {
        case LogType::Uint8:
            return *p;
        case LogType::Int8:
            return static_cast<std::int8_t>(*p);
        case LogType::Uint16: {
            std::uint16_t v;
            std::memcpy(&v, p, sizeof v);
            return v;
        }
        case LogType::Int16: {
            std::int16_t v;
            std::memcpy(&v, p, sizeof v);
            return v;
        }
        case LogType::Uint32:
        case LogType::Int32: {
            std::int32_t v;
            std::memcpy(&v, p, sizeof v);
            return v;
        }
        case LogType::Float: {
            float v;
            std::memcpy(&v, p, sizeof v);
            // Saturating: a float outside int32 would be undefined behaviour to cast.
            if (!(v > -2147483520.0f)) {
                return v == v ? INT32_MIN : 0;
            }
            return v < 2147483520.0f ? static_cast<std::int32_t>(v) : INT32_MAX;
        }
        case LogType::Fp16:
            return 0;
    }
    return 0;
}

}  // namespace ns::fw
