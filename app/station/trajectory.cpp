#include "app/station/trajectory.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ns::station {
namespace {

constexpr double kPeakSpeed = 1.875;   // max of ds/dτ for s = 10τ³ − 15τ⁴ + 6τ⁵
constexpr double kPeakAccel = 5.7735;  // max of |d²s/dτ²| (= 10/√3)

double wrapPi(double a) {
    const double two_pi = 2.0 * 3.14159265358979323846;
    a = std::fmod(a + 3.14159265358979323846, two_pi);
    if (a < 0.0) {
        a += two_pi;
    }
    return a - 3.14159265358979323846;
}

// The general quintic: value, first and second derivative given at both ends.
std::array<double, 6> hermite(double x0, double v0, double a0, double x1, double v1, double a1,
                              double T) {
    const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    const double d = x1 - x0;
    std::array<double, 6> c{};
    c[0] = x0;
    c[1] = v0;
    c[2] = 0.5 * a0;
    c[3] = (20.0 * d - (8.0 * v1 + 12.0 * v0) * T - (3.0 * a0 - a1) * T2) / (2.0 * T3);
    c[4] = (-30.0 * d + (14.0 * v1 + 16.0 * v0) * T + (3.0 * a0 - 2.0 * a1) * T2) / (2.0 * T4);
    c[5] = (12.0 * d - (6.0 * v1 + 6.0 * v0) * T - (a0 - a1) * T2) / (2.0 * T5);
    return c;
}

// Quintic coefficients for one axis, coming to rest: x(0) = x0, x'(0) = v0, x''(0) = a0,
// x(T) = x1, x'(T) = x''(T) = 0.
std::array<double, 6> quintic(double x0, double v0, double a0, double x1, double T) {
    return hermite(x0, v0, a0, x1, 0.0, 0.0, T);
}

void eval(const std::array<double, 6>& c, double t, double& x, double& v, double& a) {
    x = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
    v = c[1] + t * (2.0 * c[2] + t * (3.0 * c[3] + t * (4.0 * c[4] + t * 5.0 * c[5])));
    a = 2.0 * c[2] + t * (6.0 * c[3] + t * (12.0 * c[4] + t * 20.0 * c[5]));
}

// Closest distance between two points moving linearly from (a0, b0) to (a1, b1) over one step.
double closestApproach(const ns::Vec3& a0, const ns::Vec3& a1, const ns::Vec3& b0,
                       const ns::Vec3& b1, double& frac) {
    const Eigen::Vector3d d0 = (a0 - b0).cast<double>();
    const Eigen::Vector3d dd = ((a1 - b1) - (a0 - b0)).cast<double>();
    const double den = dd.squaredNorm();
    double s = 0.0;
    if (den > 1e-12) {
        s = std::clamp(-d0.dot(dd) / den, 0.0, 1.0);
    }
    frac = s;
    return (d0 + s * dd).norm();
}

}  // namespace

double minimumJerkDuration(double distance_m, double yaw_change_rad, const MotionLimits& l) {
    double t = l.min_duration_s;
    const double d = std::fabs(distance_m);
    if (l.max_speed_m_s > 0.0) {
        t = std::max(t, kPeakSpeed * d / l.max_speed_m_s);
    }
    if (l.max_accel_m_s2 > 0.0) {
        t = std::max(t, std::sqrt(kPeakAccel * d / l.max_accel_m_s2));
    }
    if (l.max_yaw_rate_rad_s > 0.0) {
        t = std::max(t, kPeakSpeed * std::fabs(yaw_change_rad) / l.max_yaw_rate_rad_s);
    }
    return t;
}

QuinticSegment::QuinticSegment() {
    for (auto& c : c_) {
        c.setZero();
    }
}

QuinticSegment QuinticSegment::plan(const PlannedPoint& from, const ns::Vec3& to, float yaw_to,
                                    double duration_s) {
    if (!(duration_s > 0.0)) {
        return hold(to, yaw_to);
    }
    QuinticSegment s;
    s.duration_ = duration_s;
    for (int axis = 0; axis < 3; ++axis) {
        const auto c = quintic(from.p[axis], from.v[axis], from.a[axis], to[axis], duration_s);
        for (int k = 0; k < 6; ++k) {
            s.c_[static_cast<std::size_t>(k)][axis] = c[static_cast<std::size_t>(k)];
        }
    }
    // Yaw the shorter way round, continuous from the start yaw.
    const double y0 = from.yaw_rad;
    const double y1 = y0 + wrapPi(static_cast<double>(yaw_to) - y0);
    s.yaw_ = quintic(y0, from.yaw_rate_rad_s, 0.0, y1, duration_s);
    return s;
}

QuinticSegment QuinticSegment::between(const PlannedPoint& from, const PlannedPoint& to,
                                       double duration_s) {
    if (!(duration_s > 0.0)) {
        return hold(to.p, to.yaw_rad);
    }
    QuinticSegment s;
    s.duration_ = duration_s;
    for (int axis = 0; axis < 3; ++axis) {
        const auto c = hermite(from.p[axis], from.v[axis], from.a[axis], to.p[axis], to.v[axis],
                               to.a[axis], duration_s);
        for (int k = 0; k < 6; ++k) {
            s.c_[static_cast<std::size_t>(k)][axis] = c[static_cast<std::size_t>(k)];
        }
    }
    s.yaw_ = hermite(from.yaw_rad, from.yaw_rate_rad_s, 0.0, to.yaw_rad, to.yaw_rate_rad_s, 0.0,
                     duration_s);
    return s;
}

QuinticSegment QuinticSegment::hold(const ns::Vec3& at, float yaw_rad) {
    QuinticSegment s;
    s.c_[0] = at.cast<double>();
    s.yaw_[0] = yaw_rad;
    s.duration_ = 0.0;
    return s;
}

PlannedPoint QuinticSegment::sample(double t_s) const {
    const double t = std::clamp(t_s, 0.0, duration_);
    PlannedPoint out;
    for (int axis = 0; axis < 3; ++axis) {
        std::array<double, 6> c{};
        for (std::size_t k = 0; k < 6; ++k) {
            c[k] = c_[k][axis];
        }
        double x, v, a;
        eval(c, t, x, v, a);
        out.p[axis] = static_cast<float>(x);
        out.v[axis] = static_cast<float>(v);
        out.a[axis] = static_cast<float>(a);
    }
    double y, yr, ya;
    eval(yaw_, t, y, yr, ya);
    out.yaw_rad = static_cast<float>(wrapPi(y));
    out.yaw_rate_rad_s = static_cast<float>(yr);
    if (t_s >= duration_) {
        // Exactly at rest at the end (the float coefficients leave a few µm/s otherwise).
        out.v.setZero();
        out.a.setZero();
        out.yaw_rate_rad_s = 0.0f;
    }
    return out;
}

double Trajectory::end() const {
    double t = start_;
    for (const QuinticSegment& s : segments_) {
        t += s.duration();
    }
    return t;
}

PlannedPoint Trajectory::sample(double t_s) const {
    if (segments_.empty()) {
        return {};
    }
    double t = t_s - start_;
    if (t <= 0.0) {
        return segments_.front().sample(0.0);
    }
    for (const QuinticSegment& s : segments_) {
        if (t <= s.duration()) {
            return s.sample(t);
        }
        t -= s.duration();
    }
    return segments_.back().sample(segments_.back().duration() + 1.0);
}

std::string SeparationConflict::message() const {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s and %s would come within %.2f m of each other", a.c_str(),
                  b.c_str(), distance_m);
    return buf;
}

namespace {

template <typename F>
void scanPairs(std::span<const PlannedPath> paths, double dt_s, F&& visit) {
    if (paths.size() < 2) {
        return;
    }
    double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
    for (const PlannedPath& p : paths) {
        t0 = std::min(t0, p.trajectory.start());
        t1 = std::max(t1, p.trajectory.end());
    }
    const int steps = std::max(1, static_cast<int>(std::ceil((t1 - t0) / dt_s)));
    std::vector<ns::Vec3> prev(paths.size()), cur(paths.size());
    for (std::size_t i = 0; i < paths.size(); ++i) {
        prev[i] = paths[i].trajectory.sample(t0).p;
    }
    for (int k = 1; k <= steps; ++k) {
        const double ta = t0 + (k - 1) * (t1 - t0) / steps;
        const double tb = t0 + k * (t1 - t0) / steps;
        for (std::size_t i = 0; i < paths.size(); ++i) {
            cur[i] = paths[i].trajectory.sample(tb).p;
        }
        for (std::size_t i = 0; i < paths.size(); ++i) {
            for (std::size_t j = i + 1; j < paths.size(); ++j) {
                double frac = 0.0;
                const double d = closestApproach(prev[i], cur[i], prev[j], cur[j], frac);
                visit(i, j, d, ta + frac * (tb - ta));
            }
        }
        std::swap(prev, cur);
    }
}

}  // namespace

std::optional<SeparationConflict> checkSeparation(std::span<const PlannedPath> paths, double min_m,
                                                  double dt_s) {
    std::optional<SeparationConflict> worst;
    scanPairs(paths, dt_s, [&](std::size_t i, std::size_t j, double d, double t) {
        if (d < min_m && (!worst || d < worst->distance_m)) {
            worst = SeparationConflict{paths[i].vehicle, paths[j].vehicle, t, d};
        }
    });
    return worst;
}

double minimumSeparation(std::span<const PlannedPath> paths, double dt_s) {
    double best = std::numeric_limits<double>::infinity();
    scanPairs(paths, dt_s,
              [&](std::size_t, std::size_t, double d, double) { best = std::min(best, d); });
    return best;
}

}  // namespace ns::station
