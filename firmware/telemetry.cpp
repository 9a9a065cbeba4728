#include "firmware/telemetry.hpp"

#include <cstring>
#include <type_traits>

namespace ns::fw {
namespace {

static_assert(std::is_standard_layout_v<TelemetryFrame>, "offsetof needs a standard layout");

#define NS_LOG(group, name, unit, field) \
    { group, name, unit, offsetof(TelemetryFrame, field) }

constexpr LogVarDescriptor kLogVars[] = {
    NS_LOG("sys", "time", "s", time_s),
    NS_LOG("stateEstimate", "x", "m", est_x),
    NS_LOG("stateEstimate", "y", "m", est_y),
    NS_LOG("stateEstimate", "z", "m", est_z),
    NS_LOG("stateEstimate", "vx", "m/s", est_vx),
    NS_LOG("stateEstimate", "vy", "m/s", est_vy),
    NS_LOG("stateEstimate", "vz", "m/s", est_vz),
    NS_LOG("stateEstimate", "roll", "deg", est_roll_deg),
    NS_LOG("stateEstimate", "pitch", "deg", est_pitch_deg),
    NS_LOG("stateEstimate", "yaw", "deg", est_yaw_deg),
    NS_LOG("stateEstimate", "qw", "1", est_qw),
    NS_LOG("stateEstimate", "qx", "1", est_qx),
    NS_LOG("stateEstimate", "qy", "1", est_qy),
    NS_LOG("stateEstimate", "qz", "1", est_qz),
    NS_LOG("att", "roll", "rad", att_roll),
    NS_LOG("att", "pitch", "rad", att_pitch),
    NS_LOG("att", "yaw", "rad", att_yaw),
    NS_LOG("gyro", "x", "deg/s", gyro_x),
    NS_LOG("gyro", "y", "deg/s", gyro_y),
    NS_LOG("gyro", "z", "deg/s", gyro_z),
    NS_LOG("acc", "x", "m/s2", acc_x),
    NS_LOG("acc", "y", "m/s2", acc_y),
    NS_LOG("acc", "z", "m/s2", acc_z),
    NS_LOG("pose", "x", "m", pose_x),
    NS_LOG("pose", "y", "m", pose_y),
    NS_LOG("pose", "z", "m", pose_z),
    NS_LOG("pose", "age", "s", pose_age_s),
    NS_LOG("setpoint", "x", "m", sp_x),
    NS_LOG("setpoint", "y", "m", sp_y),
    NS_LOG("setpoint", "z", "m", sp_z),
    NS_LOG("setpoint", "yaw", "rad", sp_yaw),
    NS_LOG("setpoint", "yawRate", "rad/s", sp_yaw_rate),
    NS_LOG("ctrltarget", "x", "m", des_x),
    NS_LOG("ctrltarget", "y", "m", des_y),
    NS_LOG("ctrltarget", "z", "m", des_z),
    NS_LOG("ctrltarget", "vx", "m/s", des_vx),
    NS_LOG("ctrltarget", "vy", "m/s", des_vy),
    NS_LOG("ctrltarget", "vz", "m/s", des_vz),
    NS_LOG("ctrltarget", "ax", "m/s2", des_ax),
    NS_LOG("ctrltarget", "ay", "m/s2", des_ay),
    NS_LOG("ctrltarget", "az", "m/s2", des_az),
    NS_LOG("attDes", "roll", "rad", attd_roll),
    NS_LOG("attDes", "pitch", "rad", attd_pitch),
    NS_LOG("attDes", "yaw", "rad", attd_yaw),
    NS_LOG("attDes", "qw", "1", attd_qw),
    NS_LOG("attDes", "qx", "1", attd_qx),
    NS_LOG("attDes", "qy", "1", attd_qy),
    NS_LOG("attDes", "qz", "1", attd_qz),
    NS_LOG("attFilt", "qw", "1", attf_qw),
    NS_LOG("attFilt", "qx", "1", attf_qx),
    NS_LOG("attFilt", "qy", "1", attf_qy),
    NS_LOG("attFilt", "qz", "1", attf_qz),
    NS_LOG("attFilt", "wx", "rad/s", attf_wx),
    NS_LOG("attFilt", "wy", "rad/s", attf_wy),
    NS_LOG("attFilt", "wz", "rad/s", attf_wz),
    NS_LOG("tau", "x", "Nm", tau_x),
    NS_LOG("tau", "y", "Nm", tau_y),
    NS_LOG("tau", "z", "Nm", tau_z),
    NS_LOG("tauAch", "x", "Nm", taua_x),
    NS_LOG("tauAch", "y", "Nm", taua_y),
    NS_LOG("tauAch", "z", "Nm", taua_z),
    NS_LOG("torqueObs", "x", "Nm", dhat_x),
    NS_LOG("torqueObs", "y", "Nm", dhat_y),
    NS_LOG("torqueObs", "z", "Nm", dhat_z),
    NS_LOG("ctrl", "thrust", "N", thrust_N),
    NS_LOG("forceCtl", "fiX", "N", fi_x),
    NS_LOG("forceCtl", "fiY", "N", fi_y),
    NS_LOG("forceCtl", "fiZ", "N", fi_z),
    NS_LOG("forceCtl", "fX", "N", f_x),
    NS_LOG("forceCtl", "fY", "N", f_y),
    NS_LOG("forceCtl", "fZ", "N", f_z),
    NS_LOG("forceCtl", "intX", "m/s2", int_x),
    NS_LOG("forceCtl", "intY", "m/s2", int_y),
    NS_LOG("forceCtl", "intZ", "m/s2", int_z),
    NS_LOG("forceObs", "x", "N", fe_x),
    NS_LOG("forceObs", "y", "N", fe_y),
    NS_LOG("forceObs", "z", "N", fe_z),
    NS_LOG("forceObs", "rawX", "N", fer_x),
    NS_LOG("forceObs", "rawY", "N", fer_y),
    NS_LOG("forceObs", "rawZ", "N", fer_z),
    NS_LOG("collision", "lpX", "N", clp_x),
    NS_LOG("collision", "lpY", "N", clp_y),
    NS_LOG("collision", "lpZ", "N", clp_z),
    NS_LOG("collision", "hpX", "N", chp_x),
    NS_LOG("collision", "hpY", "N", chp_y),
    NS_LOG("collision", "hpZ", "N", chp_z),
    NS_LOG("collision", "hpNorm", "N", chp_norm),
    NS_LOG("motor", "f1", "N", m1),
    NS_LOG("motor", "f2", "N", m2),
    NS_LOG("motor", "f3", "N", m3),
    NS_LOG("motor", "f4", "N", m4),
    NS_LOG("fsm", "state", "enum", state),
    NS_LOG("fsm", "controller", "enum", controller),
    NS_LOG("fsm", "failsafe", "bool", failsafe),
    NS_LOG("event", "landing", "count", ev_land),
    NS_LOG("event", "collision", "count", ev_coll),
    NS_LOG("event", "estop", "count", ev_estop),
    NS_LOG("event", "poseLost", "count", ev_pose_lost),
    NS_LOG("event", "collDirX", "1", coll_dir_x),
    NS_LOG("event", "collDirY", "1", coll_dir_y),
    NS_LOG("event", "collDirZ", "1", coll_dir_z),
    NS_LOG("calib", "roll", "rad", calib_roll),
    NS_LOG("calib", "pitch", "rad", calib_pitch),
};

#undef NS_LOG

constexpr std::size_t kCount = sizeof(kLogVars) / sizeof(kLogVars[0]);
static_assert(kCount * sizeof(float) == sizeof(TelemetryFrame),
              "every TelemetryFrame field has exactly one log variable");

}  // namespace

std::size_t logVarCount() {
    return kCount;
}

const LogVarDescriptor& logVar(std::size_t index) {
    return kLogVars[index];
}

const LogVarDescriptor* findLogVar(const char* full_name) {
    for (const LogVarDescriptor& d : kLogVars) {
        const std::size_t gl = std::strlen(d.group);
        if (std::strncmp(full_name, d.group, gl) == 0 && full_name[gl] == '.' &&
            std::strcmp(full_name + gl + 1, d.name) == 0) {
            return &d;
        }
    }
    return nullptr;
}

}  // namespace ns::fw
