#include "core/trajectory/poly4d.hpp"

#include <cmath>

namespace ns::trajectory {
namespace {

// Value, first and second derivative of Σ c_k t^k (Horner).
void polyval(const std::array<float, crtp::kPolyCoefficients>& c, float t, float& p, float& dp,
             float& ddp) {
    p = 0.0f;
    dp = 0.0f;
    ddp = 0.0f;
    for (std::size_t k = c.size(); k-- > 0;) {
        ddp = ddp * t + 2.0f * dp;
        dp = dp * t + p;
        p = p * t + c[k];
    }
}

}  // namespace

Poly4dState evalPoly4dPiece(const crtp::Poly4dPiece& piece, float tau_s) {
    float p[4], dp[4], ddp[4];
    for (std::size_t a = 0; a < 4; ++a) {
        polyval(piece.axes[a], tau_s, p[a], dp[a], ddp[a]);
    }
    Poly4dState out;
    out.p = Vec3(p[0], p[1], p[2]);
    out.v = Vec3(dp[0], dp[1], dp[2]);
    out.a = Vec3(ddp[0], ddp[1], ddp[2]);
    out.yaw_rad = p[3];
    out.yaw_rate_rad_s = dp[3];
    return out;
}

Poly4dState evalPoly4d(std::span<const crtp::Poly4dPiece> pieces, float t_s) {
    float t = t_s;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const float d = pieces[i].duration_s;
        if (t <= d || i + 1 == pieces.size()) {
            return evalPoly4dPiece(pieces[i], std::fmin(std::fmax(t, 0.0f), d));
        }
        t -= d;
    }
    return {};
}

Poly4dState evalPoly4dPlayback(std::span<const crtp::Poly4dPiece> pieces, float raw_duration_s,
                               const Poly4dPlayback& how, float t_s) {
    const float s = how.time_scale;
    const float t = std::fmin(std::fmax(t_s, 0.0f), raw_duration_s * s) / s;  // piece time
    Poly4dState out = evalPoly4d(pieces, how.reversed ? raw_duration_s - t : t);
    const float k1 = (how.reversed ? -1.0f : 1.0f) / s;
    const float k2 = 1.0f / (s * s);
    out.v = out.v * k1;
    out.a = out.a * k2;
    out.yaw_rate_rad_s = out.yaw_rate_rad_s * k1;
    return out;
}

float poly4dDuration(std::span<const crtp::Poly4dPiece> pieces) {
    float total = 0.0f;
    for (const crtp::Poly4dPiece& p : pieces) {
        total += p.duration_s;
    }
    return total;
}

}  // namespace ns::trajectory
