#include "firmware/services/hl_planner.hpp"

#include <cmath>

namespace ns::fw {
namespace {

// Inverse of the end-condition matrix of p(τ) = Σ d_k τ^k at τ = 1 for k = 4..7 (value, first,
// second and third derivative), so d_4..7 = M⁻¹ [P, V·T, A·T², J·T³] with the residuals left
// after the start terms d_0..3.
constexpr float kEndInverse[4][4] = {
    {35.0f, -15.0f, 2.5f, -1.0f / 6.0f},
    {-84.0f, 39.0f, -7.0f, 0.5f},
    {70.0f, -34.0f, 6.5f, -0.5f},
    {-20.0f, 10.0f, -2.0f, 1.0f / 6.0f},
};

void solveAxis(std::array<float, 8>& d, float p0, float v0, float a0, float p1, float T) {
    d[0] = p0;
    d[1] = v0 * T;
    d[2] = 0.5f * a0 * T * T;
    d[3] = 0.0f;
    // Residuals of value and derivatives at τ = 1 (in τ units) once the start terms are in.
    const float r[4] = {p1 - (d[0] + d[1] + d[2]), -(d[1] + 2.0f * d[2]), -(2.0f * d[2]), 0.0f};
    for (int i = 0; i < 4; ++i) {
        float s = 0.0f;
        for (int j = 0; j < 4; ++j) {
            s += kEndInverse[i][j] * r[j];
        }
        d[4 + i] = s;
    }
}

// Value, first and second derivative of Σ d_k τ^k.
void evalAxis(const std::array<float, 8>& d, float tau, float& p, float& dp, float& ddp) {
    p = 0.0f;
    dp = 0.0f;
    ddp = 0.0f;
    for (int k = 7; k >= 0; --k) {
        ddp = ddp * tau + dp * 2.0f;
        dp = dp * tau + p;
        p = p * tau + d[static_cast<std::size_t>(k)];
    }
}

}  // namespace

float angleDiff(float a, float b) {
    float d = std::fmod(b - a, 2.0f * kPi);
    if (d > kPi) {
        d -= 2.0f * kPi;
    } else if (d <= -kPi) {
        d += 2.0f * kPi;
    }
    return d;
}

void Segment::plan(const TrajectoryPoint& from, const Vec3& p1, float yaw1, float duration_s,
                   bool linear) {
    duration_s_ = std::fmax(duration_s, kMinDuration_s);
    linear_ = linear;
    p0_ = from.p;
    p1_ = p1;
    yaw0_ = from.yaw;
    yaw1_ = from.yaw + angleDiff(from.yaw, yaw1);
    const float T = duration_s_;
    for (int i = 0; i < 3; ++i) {
        solveAxis(d_[static_cast<std::size_t>(i)], from.p[i], linear ? 0.0f : from.v[i],
                  linear ? 0.0f : from.a[i], p1[i], T);
    }
    solveAxis(d_[3], yaw0_, linear ? 0.0f : from.yaw_rate, 0.0f, yaw1_, T);
}

void Segment::hold(const TrajectoryPoint& at) {
    TrajectoryPoint still = at;
    still.v.setZero();
    still.a.setZero();
    still.yaw_rate = 0.0f;
    plan(still, at.p, at.yaw, kMinDuration_s, true);
}

TrajectoryPoint Segment::eval(float t_s) const {
    TrajectoryPoint out;
    const float T = duration_s_;
    if (!(t_s < T)) {
        out.p = p1_;
        out.yaw = yaw1_;
        return out;
    }
    const float tau = t_s > 0.0f ? t_s / T : 0.0f;
    if (linear_) {
        out.p = p0_ + tau * (p1_ - p0_);
        out.v = (p1_ - p0_) / T;
        out.yaw = yaw0_ + tau * (yaw1_ - yaw0_);
        out.yaw_rate = (yaw1_ - yaw0_) / T;
        return out;
    }
    for (int i = 0; i < 4; ++i) {
        float p, dp, ddp;
        evalAxis(d_[static_cast<std::size_t>(i)], tau, p, dp, ddp);
        if (i < 3) {
            out.p[i] = p;
            out.v[i] = dp / T;
            out.a[i] = ddp / (T * T);
        } else {
            out.yaw = p;
            out.yaw_rate = dp / T;
        }
    }
    return out;
}

}  // namespace ns::fw
