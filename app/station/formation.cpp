#include "app/station/formation.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ns::station {

const char* toString(FormationShape s) {
    switch (s) {
        case FormationShape::Grid:
            return "grid";
        case FormationShape::Circle:
            return "circle";
        case FormationShape::Line:
            return "line";
    }
    return "?";
}

std::vector<ns::Vec3> formationTargets(const FormationSpec& spec, std::size_t n) {
    std::vector<ns::Vec3> local;
    local.reserve(n);
    if (n == 0) {
        return local;
    }
    switch (spec.shape) {
        case FormationShape::Grid: {
            const auto cols =
                static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
            const std::size_t rows = (n + cols - 1) / cols;
            for (std::size_t i = 0; i < n; ++i) {
                const float cx = static_cast<float>(i % cols) - 0.5f * static_cast<float>(cols - 1);
                const float cy = static_cast<float>(i / cols) - 0.5f * static_cast<float>(rows - 1);
                local.emplace_back(cx * spec.spacing_m, cy * spec.spacing_m, 0.0f);
            }
            break;
        }
        case FormationShape::Line:
            for (std::size_t i = 0; i < n; ++i) {
                const float c = static_cast<float>(i) - 0.5f * static_cast<float>(n - 1);
                local.emplace_back(c * spec.spacing_m, 0.0f, 0.0f);
            }
            break;
        case FormationShape::Circle: {
            float r = spec.radius_m;
            if (n > 1) {
                // Neighbours on the circle are 2 r sin(π/n) apart.
                const float min_r =
                    spec.spacing_m / (2.0f * std::sin(ns::kPi / static_cast<float>(n)));
                r = std::max(r, min_r);
            }
            for (std::size_t i = 0; i < n; ++i) {
                const float a = 2.0f * ns::kPi * static_cast<float>(i) / static_cast<float>(n);
                local.emplace_back(r * std::cos(a), r * std::sin(a), 0.0f);
            }
            break;
        }
    }
    const Eigen::AngleAxisf rot(spec.rotation_rad, ns::Vec3::UnitZ());
    for (ns::Vec3& p : local) {
        p = spec.center_m + rot * p;
    }
    return local;
}

std::vector<std::size_t> assignTargets(std::span<const ns::Vec3> starts,
                                       std::span<const ns::Vec3> targets) {
    const std::size_t n = starts.size();
    if (targets.size() != n) {
        throw std::invalid_argument("assignTargets: as many targets as vehicles are needed");
    }
    if (n == 0) {
        return {};
    }
    // Hungarian method with potentials, 1-based rows/columns, O(n³).
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
    std::vector<std::size_t> p(n + 1, 0), way(n + 1, 0);
    const auto cost = [&](std::size_t i, std::size_t j) {
        return static_cast<double>((starts[i - 1] - targets[j - 1]).squaredNorm());
    };
    for (std::size_t i = 1; i <= n; ++i) {
        p[0] = i;
        std::size_t j0 = 0;
        std::vector<double> minv(n + 1, inf);
        std::vector<bool> used(n + 1, false);
        do {
            used[j0] = true;
            const std::size_t i0 = p[j0];
            double delta = inf;
            std::size_t j1 = 0;
            for (std::size_t j = 1; j <= n; ++j) {
                if (used[j]) {
                    continue;
                }
                const double cur = cost(i0, j) - u[i0] - v[j];
                if (cur < minv[j]) {
                    minv[j] = cur;
                    way[j] = j0;
                }
                if (minv[j] < delta) {
                    delta = minv[j];
                    j1 = j;
                }
            }
            for (std::size_t j = 0; j <= n; ++j) {
                if (used[j]) {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
        } while (p[j0] != 0);
        do {
            const std::size_t j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
        } while (j0 != 0);
    }
    std::vector<std::size_t> out(n, 0);
    for (std::size_t j = 1; j <= n; ++j) {
        out[p[j] - 1] = j - 1;
    }
    return out;
}

}  // namespace ns::station
