#include "firmware/services/service_params.hpp"

#include <cstring>
#include <type_traits>

#include "core/crtp/param.hpp"

namespace ns::fw {
namespace {

static_assert(std::is_standard_layout_v<ServiceParams>, "offsetof needs a standard layout");

using namespace crtp::param_type;

#define NS_SP(group, name, type, lo, hi, field) \
    { group, name, type, lo, hi, offsetof(ServiceParams, field) }

constexpr ServiceParamDescriptor kServiceParams[] = {
    NS_SP("hlCommander", "groupmask", kUint8, 0.0f, 255.0f, hl_groupmask),
    NS_SP("hlCommander", "vtoff", kFloat, 0.01f, 5.0f, hl_vtoff_m_s),
    NS_SP("hlCommander", "vland", kFloat, 0.01f, 5.0f, hl_vland_m_s),
    NS_SP("cmdrWdt", "holdTmo", kFloat, 0.05f, 10.0f, wdt_hold_s),
    NS_SP("cmdrWdt", "landTmo", kFloat, 0.1f, 60.0f, wdt_land_s),
    NS_SP("cmdrWdt", "hlLink", kUint8, 0.0f, 1.0f, wdt_hl_link),
    NS_SP("cmdrWdt", "attDrag", kFloat, 0.0f, 20.0f, att_ref_drag_1_s),
    NS_SP("stabilizer", "stop", kUint8, 0.0f, 255.0f, stab_stop),
    NS_SP("locSrv", "extPosStdDev", kFloat, 0.0f, 10.0f, ext_pos_std_m),
    NS_SP("locSrv", "extQuatStdDev", kFloat, 0.0f, 10.0f, ext_quat_std),
    NS_SP("commander", "enHighLevel", kUint8, 0.0f, 1.0f, en_high_level),
    NS_SP("pm", "lowVoltage", kFloat, 2.5f, 4.5f, pm_low_v),
    NS_SP("pm", "criticalLowVoltage", kFloat, 2.5f, 4.5f, pm_critical_v),
    // stock names for bitcraze's clients (docs/stock-surface.md)
    NS_SP("deck", "bcZRanger", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("deck", "bcZRanger2", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("deck", "bcFlow", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("deck", "bcFlow2", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("deck", "bcLighthouse4", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("deck", "bcLoco", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("deck", "bcDWM1000", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("deck", "bcLedRing", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("deck", "bcColorLedBot", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("deck", "bcColorLedTop", kUint8 | kReadOnly, 0.0f, 0.0f, deck_none),
    NS_SP("kalman", "resetEstimation", kUint8, 0.0f, 255.0f, kalman_reset),
    NS_SP("system", "taskDump", kUint8, 0.0f, 255.0f, task_dump),
    NS_SP("health", "startPropTest", kUint8, 0.0f, 255.0f, prop_test),
    NS_SP("health", "startBatTest", kUint8, 0.0f, 255.0f, bat_test),
    NS_SP("system", "storageStats", kUint8, 0.0f, 255.0f, storage_stats),
    NS_SP("system", "assertInfo", kUint8, 0.0f, 255.0f, assert_info),
    NS_SP("stabilizer", "controller", kUint8, 0.0f, 5.0f, stock_controller),
    NS_SP("stabilizer", "estimator", kUint8, 1.0f, 1.0f, stock_estimator),
    NS_SP("led", "bitmask", kUint8, 0.0f, 255.0f, led_bitmask),
    // cfclient's Tuning tab: terms this stack's PID (ctrl.type 2) does not have.
    NS_SP("pid_rate", "roll_ki", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("pid_rate", "roll_kd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("pid_rate", "pitch_ki", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("pid_rate", "pitch_kd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("pid_rate", "yaw_ki", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("pid_rate", "yaw_kd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("pid_attitude", "roll_kd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("pid_attitude", "pitch_kd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("pid_attitude", "yaw_kd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("posCtlPid", "xKd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("posCtlPid", "yKd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("posCtlPid", "zKd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("posCtlPid", "thrustBase", kUint16, 0.0f, 0.0f, absent_thrust_base),
    NS_SP("velCtlPid", "vxKd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("velCtlPid", "vyKd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("velCtlPid", "vzKd", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("velCtlPid", "vxKFF", kFloat, 0.0f, 0.0f, absent_gain),
    NS_SP("velCtlPid", "vyKFF", kFloat, 0.0f, 0.0f, absent_gain),
};

#undef NS_SP

constexpr std::size_t kCount = sizeof(kServiceParams) / sizeof(kServiceParams[0]);

}  // namespace

std::size_t serviceParamCount() {
    return kCount;
}

const ServiceParamDescriptor& serviceParamAt(std::size_t index) {
    return kServiceParams[index];
}

bool serviceParamGroundOnly(const ServiceParamDescriptor& d) {
    return std::strcmp(d.group, "cmdrWdt") == 0;
}

}  // namespace ns::fw
