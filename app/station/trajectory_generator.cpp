#include "app/station/trajectory_generator.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace ns::station {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kPieceTarget_s = 0.5;
constexpr double kMaxDuration_s = 300.0;

// A quantity and its first three derivatives (by time, or by θ for a curve).
using Jet = std::array<double, 4>;

// The smootherstep S(u) = 6u⁵ − 15u⁴ + 10u³, its integral and first two derivatives (by u).
struct Smootherstep {
    double integral, value, d1, d2;
};
Smootherstep smootherstep(double u) {
    const double u2 = u * u, u3 = u2 * u, u4 = u3 * u;
    return {u4 * u2 - 3.0 * u4 * u + 2.5 * u4, 6.0 * u4 * u - 15.0 * u4 + 10.0 * u3,
            30.0 * u4 - 60.0 * u3 + 30.0 * u2, 120.0 * u3 - 180.0 * u2 + 60.0 * u};
}

// θ(t) from 0 to `angle_rad`: the rate ramps from 0 to ω in ramp_s, stays, ramps back to 0.
class PhaseClock {
public:
    PhaseClock(double angle_rad, double omega_rad_s, double ramp_s)
        : omega_(omega_rad_s), ramp_(std::min(ramp_s, angle_rad / omega_rad_s)) {
        // The two ramps together cover ω·ramp (half of it each).
        cruise_ = std::max(0.0, (angle_rad - omega_ * ramp_) / omega_);
    }
    double total_s() const { return 2.0 * ramp_ + cruise_; }

    Jet theta(double t) const {
        const double T = ramp_;
        if (t < T) {
            const Smootherstep s = smootherstep(t / T);
            return scaled({T * s.integral, s.value, s.d1 / T, s.d2 / (T * T)});
        }
        if (t < T + cruise_) {
            return scaled({0.5 * T + (t - T), 1.0, 0.0, 0.0});
        }
        const double u = std::clamp((t - T - cruise_) / T, 0.0, 1.0);
        const Smootherstep s = smootherstep(u);
        return scaled(
            {0.5 * T + cruise_ + T * (u - s.integral), 1.0 - s.value, -s.d1 / T, -s.d2 / (T * T)});
    }

private:
    Jet scaled(Jet j) const {
        for (double& x : j) {
            x *= omega_;
        }
        return j;
    }
    double omega_, ramp_, cruise_ = 0.0;
};

// f(θ(t)) and its time derivatives, from f's θ-derivatives and θ's time derivatives.
Jet chain(const Jet& f, const Jet& th) {
    const double w = th[1], dw = th[2], ddw = th[3];
    return {f[0], f[1] * w, f[2] * w * w + f[1] * dw,
            f[3] * w * w * w + 3.0 * f[2] * w * dw + f[1] * ddw};
}

// a·sin(kθ + phase) + b and its first three θ-derivatives.
Jet sinusoid(double a, double k, double phase, double b, double theta) {
    const double s = std::sin(k * theta + phase), c = std::cos(k * theta + phase);
    return {a * s + b, a * k * c, -a * k * k * s, -a * k * k * k * c};
}

// Coefficients (of τ^k, τ in s) of the degree-7 polynomial with the jets q0 at τ = 0 and q1 at
// τ = T. With d_k = c_k T^k the first four follow from q0; the last four solve the end
// conditions Σ k!/(k−j)! d_k = q1^(j) T^j, j = 0..3.
std::array<float, 8> hermite7(const Jet& q0, const Jet& q1, double T) {
    std::array<double, 8> d{q0[0], q0[1] * T, q0[2] * T * T / 2.0, q0[3] * T * T * T / 6.0};
    const auto falling = [](int k, int j) {
        double f = 1.0;
        for (int i = 0; i < j; ++i) {
            f *= k - i;
        }
        return f;
    };
    Eigen::Matrix4d m;
    Eigen::Vector4d rhs;
    for (int j = 0; j < 4; ++j) {
        rhs[j] = q1[static_cast<std::size_t>(j)] * std::pow(T, j);
        for (int k = 0; k < 4; ++k) {
            rhs[j] -= falling(k, j) * d[static_cast<std::size_t>(k)];
            m(j, k) = falling(k + 4, j);
        }
    }
    const Eigen::Vector4d high = m.fullPivLu().solve(rhs);
    std::array<float, 8> c{};
    for (int k = 0; k < 8; ++k) {
        const double dk = k < 4 ? d[static_cast<std::size_t>(k)] : high[k - 4];
        c[static_cast<std::size_t>(k)] = static_cast<float>(dk / std::pow(T, k));
    }
    return c;
}

// The curve's x and y (each with its θ-derivatives) at θ.
using Curve = std::function<std::array<Jet, 2>(double theta)>;

std::optional<std::string> rampProblem(const TrajectoryRamp& r) {
    if (!std::isfinite(r.ramp_s) || !(r.ramp_s > 0.0)) {
        return "the ramp time must be positive: without it the vehicle would not start at rest";
    }
    if (r.pieces < 0 || r.pieces > static_cast<int>(ns::crtp::kPoly4dMaxPieces)) {
        return "the piece count must be 0 (automatic) to " +
               std::to_string(ns::crtp::kPoly4dMaxPieces);
    }
    return std::nullopt;
}

GeneratedTrajectory generate(const Curve& curve, const PhaseClock& clock,
                             const TrajectoryRamp& ramp) {
    GeneratedTrajectory out;
    const double total = clock.total_s();
    if (!(total <= kMaxDuration_s)) {
        out.error = "the trajectory would last " + std::to_string(total) + " s, more than the " +
                    std::to_string(kMaxDuration_s) + " s allowed";
        return out;
    }
    const int automatic = static_cast<int>(std::ceil(total / kPieceTarget_s));
    const int n = ramp.pieces > 0
                      ? ramp.pieces
                      : std::clamp(automatic, 4, static_cast<int>(ns::crtp::kPoly4dMaxPieces));
    const double T = total / n;
    PolyTrajectory traj;
    traj.pieces.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const Jet th0 = clock.theta(i * T), th1 = clock.theta((i + 1) * T);
        const auto c0 = curve(th0[0]), c1 = curve(th1[0]);
        ns::crtp::Poly4dPiece& piece = traj.pieces[static_cast<std::size_t>(i)];
        piece.duration_s = static_cast<float>(T);
        for (std::size_t a = 0; a < 2; ++a) {
            piece.axes[a] = hermite7(chain(c0[a], th0), chain(c1[a], th1), T);
        }
    }
    out.trajectory = std::move(traj);
    return out;
}

bool positive(double x) {
    return std::isfinite(x) && x > 0.0;
}

}  // namespace

GeneratedTrajectory generateFigure8(const Figure8Spec& spec) {
    if (!positive(spec.width_m) || !positive(spec.height_m)) {
        return {std::nullopt, "the figure-8's width and height must be positive"};
    }
    if (!positive(spec.peak_speed_m_s)) {
        return {std::nullopt, "the figure-8's peak speed must be positive"};
    }
    if (auto why = rampProblem(spec.ramp)) {
        return {std::nullopt, *why};
    }
    const double a = spec.width_m / 2.0, b = spec.height_m / 2.0;
    // |dc/dθ| peaks at θ = 0 and π: √(a² + (2b)²).
    const double omega = spec.peak_speed_m_s / std::sqrt(a * a + 4.0 * b * b);
    const Curve eight = [a, b](double th) {
        return std::array<Jet, 2>{sinusoid(a, 1.0, 0.0, 0.0, th), sinusoid(b, 2.0, 0.0, 0.0, th)};
    };
    return generate(eight, PhaseClock(2.0 * kPi, omega, spec.ramp.ramp_s), spec.ramp);
}

GeneratedTrajectory generateCircle(const CircleSpec& spec) {
    if (!positive(spec.radius_m) || !positive(spec.speed_m_s)) {
        return {std::nullopt, "the circle's radius and speed must be positive"};
    }
    if (spec.loops < 1 || spec.loops > 100) {
        return {std::nullopt, "the circle needs 1 to 100 loops"};
    }
    if (auto why = rampProblem(spec.ramp)) {
        return {std::nullopt, *why};
    }
    const double r = spec.radius_m;
    // Around (0, r) from the origin: x = r sin θ, y = r − r cos θ = r sin(θ − π/2) + r.
    const Curve circle = [r](double th) {
        return std::array<Jet, 2>{sinusoid(r, 1.0, 0.0, 0.0, th),
                                  sinusoid(r, 1.0, -kPi / 2.0, r, th)};
    };
    const double angle = 2.0 * kPi * spec.loops;
    return generate(circle, PhaseClock(angle, spec.speed_m_s / r, spec.ramp.ramp_s), spec.ramp);
}

}  // namespace ns::station
