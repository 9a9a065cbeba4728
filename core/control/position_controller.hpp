#pragma once
// PD position law with feed-forward and force-observer compensation (paper eq. 17, 19, 25).
#include "core/math/types.hpp"

namespace ns {

struct PositionGains {
    Vec3 kp{3.0f, 3.0f, 3.5f};  // 1/s² (paper section 4)
    Vec3 kd{4.5f, 4.5f, 6.0f};  // 1/s
    Vec3 ki{0.0f, 0.0f, 0.0f};  // 1/s³; 0 = the paper (no integral path)
    float f_xy_max_N = 0.4f;    // |f_x|, |f_y| limit
    float f_z_min_N = 0.0f;
    float f_z_max_N = 0.6f;
    float integral_max_m_s2 = 1.0f;  // anti-windup clamp of the integral acceleration, per axis
};

struct PositionController {
    PositionGains gains;
    Vec3 integral = Vec3::Zero();  // m/s², the integral path's acceleration
    Vec3 f_i = Vec3::Zero();       // eq. 19 (+ integral), world, N
    Vec3 f = Vec3::Zero();         // eq. 25 after limits, world, N
    bool limited[3] = {false, false, false};

    void reset();
    // f_i = m(a_d − K_d(v̂ − v_d) − K_p(p̂ − p_d) + ∫) + m g e3   (eq. 19; eq. 17 with a_d = v_d = 0)
    // f = limit(f_i − f̂_e)                                          (eq. 25)
    // integrate: advance the integral (false on the ground). Anti-windup: the integral is clamped
    // and frozen on an axis while that axis of f is limited in the direction it would push.
    Vec3 step(float dt_s, float mass_kg, const Vec3& p_d, const Vec3& v_d, const Vec3& a_d,
              const Vec3& p_hat, const Vec3& v_hat, const Vec3& f_e_hat, bool integrate);
};

}  // namespace ns
