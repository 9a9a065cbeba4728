#pragma once
// Named log variables: every trace of the paper's figures 13–26 plus bitcraze's stateEstimate
// names. The vehicle fills one TelemetryFrame (plain floats, standard layout) at the end of each
// tick; the descriptor table maps "group.name" to a field of that frame, so a log service (CRTP
// log TOC, docs/crtp.md) or the simulator's CSV writer can read any variable by name without the
// vehicle knowing who listens. Names and units come from the one description,
// core/catalog/log_vars.tsv (docs/parameters.md); telemetry.cpp only binds each to its field.
#include <cstddef>
#include <cstdint>

namespace ns::fw {

struct TelemetryFrame {
    float time_s;
    // Estimate (body in the mocap frame I_V). Euler angles in degrees as bitcraze logs them
    // (pitch with the stock's legacy sign, nose up positive; att.pitch is the right-handed one).
    float est_x, est_y, est_z, est_vx, est_vy, est_vz;
    float est_roll_deg, est_pitch_deg, est_yaw_deg;
    float est_qw, est_qx, est_qy, est_qz;
    float att_roll, att_pitch, att_yaw;  // rad
    float gyro_x, gyro_y, gyro_z;        // deg/s (stock's unit), after the 80 Hz low-pass
    float acc_x, acc_y, acc_z;           // m/s², after the 30 Hz low-pass
    // Last external pose (position of the marker frame), age since it arrived.
    float pose_x, pose_y, pose_z, pose_age_s;
    // Raw setpoint p_d,0 as received (after extrapolation and any collision offset).
    float sp_x, sp_y, sp_z, sp_yaw, sp_yaw_rate;
    // Filtered desired position / velocity / acceleration (eq. 18, Λ = 5).
    float des_x, des_y, des_z, des_vx, des_vy, des_vz, des_ax, des_ay, des_az;
    // Desired attitude q_di (eq. 26–27) and Euler angles (rad), prefiltered q_df and ω_df.
    float attd_roll, attd_pitch, attd_yaw;
    float attd_qw, attd_qx, attd_qy, attd_qz;
    float attf_qw, attf_qx, attf_qy, attf_qz, attf_wx, attf_wy, attf_wz;
    // Torques (commanded, achieved after allocation) and the torque observer d̂ (eq. 12).
    float tau_x, tau_y, tau_z, taua_x, taua_y, taua_z, dhat_x, dhat_y, dhat_z;
    float thrust_N;
    // Position loop: f_i (eq. 19), f (eq. 25), integral, force observer raw/filtered (eq. 23–24).
    float fi_x, fi_y, fi_z, f_x, f_y, f_z, int_x, int_y, int_z;
    float fe_x, fe_y, fe_z, fer_x, fer_y, fer_z;
    // Collision band-pass (eq. 28–29).
    float clp_x, clp_y, clp_z, chp_x, chp_y, chp_z, chp_norm;
    float m1, m2, m3, m4;  // motor thrust commands, N (log motor.f1..f4; motor.m* is PWM)
    // State machine and events. Counters only grow, so a 100 Hz log can never miss an event.
    float state, controller, failsafe;
    float ev_land, ev_coll, ev_estop, ev_pose_lost, coll_dir_x, coll_dir_y, coll_dir_z;
    float calib_roll, calib_pitch;  // q_bm roll/pitch from the ground calibration, rad
};

struct LogVarDescriptor {
    const char* group;
    const char* name;
    const char* unit;
    std::size_t offset;  // into TelemetryFrame
};

std::size_t logVarCount();
const LogVarDescriptor& logVar(std::size_t index);
// nullptr if unknown. Name is "group.name".
const LogVarDescriptor* findLogVar(const char* full_name);
inline const float* logVarPointer(const TelemetryFrame& frame, const LogVarDescriptor& d) {
    return reinterpret_cast<const float*>(reinterpret_cast<const unsigned char*>(&frame) +
                                          d.offset);
}

}  // namespace ns::fw
