#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "app/station/formation.hpp"
#include "app/station/trajectory.hpp"

using namespace ns::station;

TEST(Trajectory, RestToRestMoveRespectsItsLimitsAndEndsAtRest) {
    MotionLimits lim;
    lim.max_speed_m_s = 0.8;
    lim.max_accel_m_s2 = 1.2;
    const PlannedPoint from{ns::Vec3(0, 0, 1), ns::Vec3::Zero(), ns::Vec3::Zero(), 0.0f, 0.0f};
    const ns::Vec3 to(2.0f, -1.0f, 1.5f);
    const double T = minimumJerkDuration((to - from.p).norm(), 0.0, lim);
    const QuinticSegment s = QuinticSegment::plan(from, to, 0.0f, T);
    double vmax = 0, amax = 0;
    PlannedPoint prev = s.sample(0.0);
    for (double t = 0.0; t <= T; t += 0.001) {
        const PlannedPoint q = s.sample(t);
        vmax = std::max(vmax, static_cast<double>(q.v.norm()));
        amax = std::max(amax, static_cast<double>(q.a.norm()));
        if (t > 0.0) {
            // v and a are the derivatives of p (finite difference).
            const ns::Vec3 fd = (q.p - prev.p) / 0.001f;
            EXPECT_LT((fd - 0.5f * (q.v + prev.v)).norm(), 2e-3f) << t;
        }
        prev = q;
    }
    EXPECT_LE(vmax, lim.max_speed_m_s * 1.001);
    EXPECT_LE(amax, lim.max_accel_m_s2 * 1.001);
    // One of the limits is active: the move is not slower than it must be.
    EXPECT_TRUE(vmax > 0.99 * lim.max_speed_m_s || amax > 0.99 * lim.max_accel_m_s2);
    const PlannedPoint end = s.sample(T);
    EXPECT_LT((end.p - to).norm(), 1e-5f);
    EXPECT_EQ(end.v.norm(), 0.0f);
    EXPECT_LT((s.sample(T * 0.999).v).norm(), 1e-3f);
}

TEST(Trajectory, TakesOverAMovingVehicleWithoutAJump) {
    PlannedPoint from;
    from.p = ns::Vec3(1, 1, 1);
    from.v = ns::Vec3(0.5f, 0, -0.2f);
    from.a = ns::Vec3(0, 0.3f, 0);
    from.yaw_rad = 3.0f;
    const QuinticSegment s = QuinticSegment::plan(from, ns::Vec3(0, 0, 1), -3.0f, 3.0);
    const PlannedPoint q = s.sample(0.0);
    EXPECT_LT((q.p - from.p).norm(), 1e-6f);
    EXPECT_LT((q.v - from.v).norm(), 1e-6f);
    EXPECT_LT((q.a - from.a).norm(), 1e-6f);
    // Yaw from 3 to −3 rad goes the short way through ±π (0.28 rad), not 6 rad back.
    float max_step = 0;
    float prev = s.sample(0.0).yaw_rad;
    for (double t = 0.01; t <= 3.0; t += 0.01) {
        const float y = s.sample(t).yaw_rad;
        float d = std::fabs(y - prev);
        d = std::min(d, 2.0f * ns::kPi - d);
        max_step = std::max(max_step, d);
        prev = y;
    }
    EXPECT_LT(max_step, 0.01f);
    EXPECT_NEAR(std::fabs(s.sample(3.0).yaw_rad), 3.0f, 1e-4f);
}

TEST(Trajectory, SegmentsChainAndClampOutsideTheirTime) {
    Trajectory tr(10.0);
    const QuinticSegment a = QuinticSegment::plan({}, ns::Vec3(0, 0, 1), 0.0f, 2.0);
    PlannedPoint mid;
    mid.p = ns::Vec3(0, 0, 1);
    tr.append(a);
    tr.append(QuinticSegment::plan(mid, ns::Vec3(1, 0, 1), 0.0f, 3.0));
    EXPECT_DOUBLE_EQ(tr.end(), 15.0);
    EXPECT_LT(tr.sample(0.0).p.norm(), 1e-6f);
    EXPECT_LT((tr.sample(12.0).p - ns::Vec3(0, 0, 1)).norm(), 1e-5f);
    EXPECT_LT((tr.sample(99.0).p - ns::Vec3(1, 0, 1)).norm(), 1e-5f);
    EXPECT_FALSE(tr.finished(14.9));
    EXPECT_TRUE(tr.finished(15.0));
}

namespace {

PlannedPath straight(const std::string& name, ns::Vec3 a, ns::Vec3 b, double T) {
    PlannedPoint from;
    from.p = a;
    Trajectory tr(0.0);
    tr.append(QuinticSegment::plan(from, b, 0.0f, T));
    return {name, tr};
}

}  // namespace

TEST(Separation, CrossingPathsAreFoundAndNamed) {
    // Two vehicles swapping places head-on meet in the middle.
    const std::vector<PlannedPath> swap = {
        straight("cf1", ns::Vec3(-1, 0, 1), ns::Vec3(1, 0, 1), 4.0),
        straight("cf2", ns::Vec3(1, 0, 1), ns::Vec3(-1, 0, 1), 4.0),
        straight("cf3", ns::Vec3(0, 3, 1), ns::Vec3(0, 3, 1), 4.0),
    };
    const auto c = checkSeparation(swap, 0.3);
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->a, "cf1");
    EXPECT_EQ(c->b, "cf2");
    EXPECT_LT(c->distance_m, 0.01);
    EXPECT_NEAR(c->time_s, 2.0, 0.02);
    EXPECT_NE(c->message().find("cf1 and cf2"), std::string::npos);
    // Parallel lanes 0.5 m apart are fine; 0.25 m apart are not.
    const std::vector<PlannedPath> lanes = {
        straight("a", ns::Vec3(0, 0, 1), ns::Vec3(2, 0, 1), 3.0),
        straight("b", ns::Vec3(0, 0.5f, 1), ns::Vec3(2, 0.5f, 1), 3.0)};
    EXPECT_FALSE(checkSeparation(lanes, 0.3).has_value());
    EXPECT_NEAR(minimumSeparation(lanes), 0.5, 1e-4);
    const std::vector<PlannedPath> close = {
        straight("a", ns::Vec3(0, 0, 1), ns::Vec3(2, 0, 1), 3.0),
        straight("b", ns::Vec3(0, 0.25f, 1), ns::Vec3(2, 0.25f, 1), 3.0)};
    EXPECT_TRUE(checkSeparation(close, 0.3).has_value());
}

TEST(Separation, ABriefFlyByBetweenSamplesIsNotMissed) {
    // Fast crossing: with 0.1 s samples the two are never close at a sample instant.
    const std::vector<PlannedPath> p = {straight("a", ns::Vec3(-2, 0, 1), ns::Vec3(2, 0, 1), 1.0),
                                        straight("b", ns::Vec3(0, -2, 1), ns::Vec3(0, 2, 1), 1.0)};
    const auto c = checkSeparation(p, 0.3, 0.1);
    ASSERT_TRUE(c.has_value());
    EXPECT_LT(c->distance_m, 0.3);
}

TEST(Formation, ShapesKeepTheirSpacing) {
    for (FormationShape shape :
         {FormationShape::Grid, FormationShape::Circle, FormationShape::Line}) {
        for (std::size_t n : {1u, 2u, 4u, 5u, 9u}) {
            FormationSpec f;
            f.shape = shape;
            f.center_m = ns::Vec3(1, 2, 0.8f);
            f.spacing_m = 0.6f;
            f.rotation_rad = 0.3f;
            const auto pts = formationTargets(f, n);
            ASSERT_EQ(pts.size(), n);
            ns::Vec3 mean = ns::Vec3::Zero();
            for (const auto& p : pts) {
                EXPECT_FLOAT_EQ(p.z(), 0.8f);
                mean += p / static_cast<float>(n);
            }
            if (shape != FormationShape::Grid || n == 4 || n == 9 || n == 1) {
                EXPECT_LT((mean - f.center_m).norm(), 1e-4f) << toString(shape) << n;
            }
            for (std::size_t i = 0; i < n; ++i) {
                for (std::size_t j = i + 1; j < n; ++j) {
                    EXPECT_GE((pts[i] - pts[j]).norm(), 0.6f - 1e-4f) << toString(shape) << n;
                }
            }
        }
    }
}

TEST(Formation, AssignmentMinimisesSquaredTravelAndAvoidsCrossings) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    for (int trial = 0; trial < 20; ++trial) {
        const std::size_t n = 6;
        std::vector<ns::Vec3> starts, targets;
        // Start and goal points at least 0.8 m apart among themselves.
        auto spread = [&](std::vector<ns::Vec3>& v, float z) {
            while (v.size() < n) {
                const ns::Vec3 p(u(rng), u(rng), z);
                bool ok = true;
                for (const auto& q : v) {
                    ok = ok && (p - q).norm() >= 0.8f;
                }
                if (ok) {
                    v.push_back(p);
                }
            }
        };
        spread(starts, 1.0f);
        spread(targets, 1.0f);
        const auto a = assignTargets(starts, targets);
        // A permutation ...
        std::vector<std::size_t> sorted = a;
        std::sort(sorted.begin(), sorted.end());
        for (std::size_t i = 0; i < n; ++i) {
            ASSERT_EQ(sorted[i], i);
        }
        // ... no worse than any other one (brute force over all 720).
        auto cost = [&](const std::vector<std::size_t>& perm) {
            double c = 0;
            for (std::size_t i = 0; i < n; ++i) {
                c += (starts[i] - targets[perm[i]]).squaredNorm();
            }
            return c;
        };
        std::vector<std::size_t> perm(n);
        std::iota(perm.begin(), perm.end(), 0);
        double best = 1e30;
        do {
            best = std::min(best, cost(perm));
        } while (std::next_permutation(perm.begin(), perm.end()));
        EXPECT_NEAR(cost(a), best, 1e-6);
        // Synchronised straight moves along that assignment keep at least the start/goal
        // spacing over √2 apart (CAPT); the common quintic timing keeps the moves synchronised.
        std::vector<PlannedPath> paths;
        for (std::size_t i = 0; i < n; ++i) {
            std::string name = "v";
            name += std::to_string(i);  // (GCC 12 -Wrestrict misfires on "v" + to_string)
            paths.push_back(straight(name, starts[i], targets[a[i]], 4.0));
        }
        EXPECT_GE(minimumSeparation(paths), 0.8 / std::sqrt(2.0) - 1e-3) << trial;
    }
}
