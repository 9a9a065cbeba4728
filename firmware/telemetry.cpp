#include "firmware/telemetry.hpp"

#include <array>
#include <cstddef>
#include <iterator>
#include <type_traits>
#include <utility>

#include "core/catalog/catalog.hpp"

namespace ns::fw {
namespace {

static_assert(std::is_standard_layout_v<TelemetryFrame>, "offsetof needs a standard layout");

// Where each described log variable lives in the frame. Name, type and unit are in the one
// description, core/catalog/log_vars.tsv; the checks below make sure this list names the same
// variables in the same order.
struct LogBinding {
    const char* full_name;  // "group.name"
    std::size_t offset;     // into TelemetryFrame
};

#define NS_LOG(full_name, field)                   \
    LogBinding {                                   \
        full_name, offsetof(TelemetryFrame, field) \
    }

constexpr LogBinding kBindings[] = {
    NS_LOG("sys.time", time_s),
    NS_LOG("stateEstimate.x", est_x),
    NS_LOG("stateEstimate.y", est_y),
    NS_LOG("stateEstimate.z", est_z),
    NS_LOG("stateEstimate.vx", est_vx),
    NS_LOG("stateEstimate.vy", est_vy),
    NS_LOG("stateEstimate.vz", est_vz),
    NS_LOG("stateEstimate.roll", est_roll_deg),
    NS_LOG("stateEstimate.pitch", est_pitch_deg),
    NS_LOG("stateEstimate.yaw", est_yaw_deg),
    NS_LOG("stateEstimate.qw", est_qw),
    NS_LOG("stateEstimate.qx", est_qx),
    NS_LOG("stateEstimate.qy", est_qy),
    NS_LOG("stateEstimate.qz", est_qz),
    NS_LOG("att.roll", att_roll),
    NS_LOG("att.pitch", att_pitch),
    NS_LOG("att.yaw", att_yaw),
    NS_LOG("gyro.x", gyro_x),
    NS_LOG("gyro.y", gyro_y),
    NS_LOG("gyro.z", gyro_z),
    NS_LOG("acc.x", acc_x),
    NS_LOG("acc.y", acc_y),
    NS_LOG("acc.z", acc_z),
    NS_LOG("pose.x", pose_x),
    NS_LOG("pose.y", pose_y),
    NS_LOG("pose.z", pose_z),
    NS_LOG("pose.age", pose_age_s),
    NS_LOG("setpoint.x", sp_x),
    NS_LOG("setpoint.y", sp_y),
    NS_LOG("setpoint.z", sp_z),
    NS_LOG("setpoint.yaw", sp_yaw),
    NS_LOG("setpoint.yawRate", sp_yaw_rate),
    NS_LOG("ctrltarget.x", des_x),
    NS_LOG("ctrltarget.y", des_y),
    NS_LOG("ctrltarget.z", des_z),
    NS_LOG("ctrltarget.vx", des_vx),
    NS_LOG("ctrltarget.vy", des_vy),
    NS_LOG("ctrltarget.vz", des_vz),
    NS_LOG("ctrltarget.ax", des_ax),
    NS_LOG("ctrltarget.ay", des_ay),
    NS_LOG("ctrltarget.az", des_az),
    NS_LOG("attDes.roll", attd_roll),
    NS_LOG("attDes.pitch", attd_pitch),
    NS_LOG("attDes.yaw", attd_yaw),
    NS_LOG("attDes.qw", attd_qw),
    NS_LOG("attDes.qx", attd_qx),
    NS_LOG("attDes.qy", attd_qy),
    NS_LOG("attDes.qz", attd_qz),
    NS_LOG("attFilt.qw", attf_qw),
    NS_LOG("attFilt.qx", attf_qx),
    NS_LOG("attFilt.qy", attf_qy),
    NS_LOG("attFilt.qz", attf_qz),
    NS_LOG("attFilt.wx", attf_wx),
    NS_LOG("attFilt.wy", attf_wy),
    NS_LOG("attFilt.wz", attf_wz),
    NS_LOG("tau.x", tau_x),
    NS_LOG("tau.y", tau_y),
    NS_LOG("tau.z", tau_z),
    NS_LOG("tauAch.x", taua_x),
    NS_LOG("tauAch.y", taua_y),
    NS_LOG("tauAch.z", taua_z),
    NS_LOG("torqueObs.x", dhat_x),
    NS_LOG("torqueObs.y", dhat_y),
    NS_LOG("torqueObs.z", dhat_z),
    NS_LOG("ctrl.thrust", thrust_N),
    NS_LOG("forceCtl.fiX", fi_x),
    NS_LOG("forceCtl.fiY", fi_y),
    NS_LOG("forceCtl.fiZ", fi_z),
    NS_LOG("forceCtl.fX", f_x),
    NS_LOG("forceCtl.fY", f_y),
    NS_LOG("forceCtl.fZ", f_z),
    NS_LOG("forceCtl.intX", int_x),
    NS_LOG("forceCtl.intY", int_y),
    NS_LOG("forceCtl.intZ", int_z),
    NS_LOG("forceObs.x", fe_x),
    NS_LOG("forceObs.y", fe_y),
    NS_LOG("forceObs.z", fe_z),
    NS_LOG("forceObs.rawX", fer_x),
    NS_LOG("forceObs.rawY", fer_y),
    NS_LOG("forceObs.rawZ", fer_z),
    NS_LOG("collision.lpX", clp_x),
    NS_LOG("collision.lpY", clp_y),
    NS_LOG("collision.lpZ", clp_z),
    NS_LOG("collision.hpX", chp_x),
    NS_LOG("collision.hpY", chp_y),
    NS_LOG("collision.hpZ", chp_z),
    NS_LOG("collision.hpNorm", chp_norm),
    NS_LOG("motor.f1", m1),
    NS_LOG("motor.f2", m2),
    NS_LOG("motor.f3", m3),
    NS_LOG("motor.f4", m4),
    NS_LOG("fsm.state", state),
    NS_LOG("fsm.controller", controller),
    NS_LOG("fsm.failsafe", failsafe),
    NS_LOG("event.landing", ev_land),
    NS_LOG("event.collision", ev_coll),
    NS_LOG("event.estop", ev_estop),
    NS_LOG("event.poseLost", ev_pose_lost),
    NS_LOG("event.collDirX", coll_dir_x),
    NS_LOG("event.collDirY", coll_dir_y),
    NS_LOG("event.collDirZ", coll_dir_z),
    NS_LOG("calib.roll", calib_roll),
    NS_LOG("calib.pitch", calib_pitch),
};

#undef NS_LOG

constexpr std::size_t kCount = catalog::kLogVarSpecCount;
static_assert(std::size(kBindings) == kCount,
              "one frame field per log variable of core/catalog/log_vars.tsv");
static_assert(kCount * sizeof(float) == sizeof(TelemetryFrame),
              "every TelemetryFrame field has exactly one log variable");

// The index of the first binding that names another variable than the description at its
// position (or a description entry the float frame cannot hold); kCount if there is none.
consteval std::size_t firstMismatchedBinding() {
    for (std::size_t i = 0; i < kCount; ++i) {
        const catalog::LogVarSpec& s = catalog::kLogVarSpecs[i];
        if (!catalog::isFullName(s.group, s.name, kBindings[i].full_name) ||
            s.type != catalog::ValueType::Float) {
            return i;
        }
    }
    return kCount;
}
static_assert(firstMismatchedBinding() == kCount,
              "kBindings and core/catalog/log_vars.tsv disagree (name, order or type) at the "
              "index the compiler shows");

constexpr LogVarDescriptor describe(const catalog::LogVarSpec& s, const LogBinding& b) {
    return {s.group, s.name, s.unit, b.offset};
}

template <std::size_t... I>
constexpr std::array<LogVarDescriptor, kCount> describeAll(std::index_sequence<I...>) {
    return {{describe(catalog::kLogVarSpecs[I], kBindings[I])...}};
}

constexpr std::array<LogVarDescriptor, kCount> kLogVars =
    describeAll(std::make_index_sequence<kCount>{});

}  // namespace

std::size_t logVarCount() {
    return kCount;
}

const LogVarDescriptor& logVar(std::size_t index) {
    return kLogVars[index];
}

const LogVarDescriptor* findLogVar(const char* full_name) {
    for (const LogVarDescriptor& d : kLogVars) {
        if (catalog::isFullName(d.group, d.name, full_name)) {
            return &d;
        }
    }
    return nullptr;
}

}  // namespace ns::fw
