// The figure-8 and circle generators (app/station/trajectory_generator.hpp), as properties:
// smooth at every joint, at rest at the start point at both ends, the requested size and peak
// speed, within the trajectory memory, and refused with a reason for impossible requests.
#include <gtest/gtest.h>

#include <cmath>

#include "app/station/trajectory_check.hpp"
#include "app/station/trajectory_generator.hpp"
#include "core/trajectory/poly4d.hpp"

using namespace ns::station;

namespace {

// Position, velocity and acceleration agree across every joint (float coefficients: 1e-4).
void expectSmoothJoints(const PolyTrajectory& t) {
    for (std::size_t i = 0; i + 1 < t.pieces.size(); ++i) {
        const auto end = ns::trajectory::evalPoly4dPiece(t.pieces[i], t.pieces[i].duration_s);
        const auto next = ns::trajectory::evalPoly4dPiece(t.pieces[i + 1], 0.0f);
        EXPECT_LT((end.p - next.p).norm(), 1e-4f) << "position at joint " << i;
        EXPECT_LT((end.v - next.v).norm(), 1e-4f) << "velocity at joint " << i;
        EXPECT_LT((end.a - next.a).norm(), 1e-3f) << "acceleration at joint " << i;
    }
}

void expectRestAtTheStartPoint(const PolyTrajectory& t) {
    const auto first = t.sample(0.0);
    const auto last = t.sample(t.duration_s());
    EXPECT_LT(first.p.norm(), 1e-6f);
    EXPECT_LT(first.v.norm(), 1e-6f);
    EXPECT_LT(first.a.norm(), 1e-6f);
    EXPECT_LT(last.p.norm(), 1e-4f) << "ends where it started";
    EXPECT_LT(last.v.norm(), 1e-4f);
    EXPECT_LT(last.a.norm(), 1e-3f);
    for (const auto& p : t.pieces) {
        for (float c : p.axes[2]) {
            EXPECT_EQ(c, 0.0f);  // stays at the start height
        }
        for (float c : p.axes[3]) {
            EXPECT_EQ(c, 0.0f);  // and at yaw 0
        }
    }
}

}  // namespace

TEST(TrajectoryGenerator, Figure8AsCrazyswarmFliesIt) {
    Figure8Spec spec;  // 2 m × 1 m, 0.76 m/s
    const GeneratedTrajectory g = generateFigure8(spec);
    ASSERT_TRUE(g.trajectory) << g.error;
    const PolyTrajectory& t = *g.trajectory;
    EXPECT_LE(t.pieces.size(), ns::crtp::kPoly4dMaxPieces);
    expectSmoothJoints(t);
    expectRestAtTheStartPoint(t);
    const TrajectorySummary s = summarizeTrajectory(t);
    EXPECT_NEAR(s.peak_speed_m_s, 0.76, 0.02 * 0.76);
    EXPECT_NEAR(s.max_m.x() - s.min_m.x(), 2.0, 0.01);
    EXPECT_NEAR(s.max_m.y() - s.min_m.y(), 1.0, 0.01);
    EXPECT_NEAR(s.max_m.x(), 1.0, 0.01);  // centred on the start point
    EXPECT_NEAR(s.min_m.y(), -0.5, 0.01);
    // It is an 8: x changes sign once per loop, y twice.
    const auto quarter = t.sample(t.duration_s() * 0.25);
    const auto three_quarters = t.sample(t.duration_s() * 0.75);
    EXPECT_GT(quarter.p.x(), 0.5f);
    EXPECT_LT(three_quarters.p.x(), -0.5f);
}

TEST(TrajectoryGenerator, Figure8PeakSpeedAcrossSizesAndSpeeds) {
    for (const double speed : {0.3, 0.76, 1.5}) {
        for (const auto& [w, h] : {std::pair{1.0, 0.5}, std::pair{3.0, 1.0}, std::pair{1.0, 1.0}}) {
            Figure8Spec spec;
            spec.width_m = w;
            spec.height_m = h;
            spec.peak_speed_m_s = speed;
            const GeneratedTrajectory g = generateFigure8(spec);
            ASSERT_TRUE(g.trajectory) << g.error;
            const TrajectorySummary s = summarizeTrajectory(*g.trajectory);
            EXPECT_NEAR(s.peak_speed_m_s, speed, 0.02 * speed) << w << " × " << h << " m";
            EXPECT_NEAR(s.max_m.x() - s.min_m.x(), w, 0.02 * w);
            EXPECT_NEAR(s.max_m.y() - s.min_m.y(), h, 0.02 * h);
            expectSmoothJoints(*g.trajectory);
            expectRestAtTheStartPoint(*g.trajectory);
        }
    }
}

TEST(TrajectoryGenerator, CircleOfRadiusAndSpeed) {
    for (const double radius : {0.3, 0.5, 1.0}) {
        for (const int loops : {1, 2}) {
            CircleSpec spec;
            spec.radius_m = radius;
            spec.speed_m_s = 0.6;
            spec.loops = loops;
            const GeneratedTrajectory g = generateCircle(spec);
            ASSERT_TRUE(g.trajectory) << g.error;
            const PolyTrajectory& t = *g.trajectory;
            EXPECT_LE(t.pieces.size(), ns::crtp::kPoly4dMaxPieces);
            expectSmoothJoints(t);
            expectRestAtTheStartPoint(t);
            const TrajectorySummary s = summarizeTrajectory(t);
            EXPECT_NEAR(s.peak_speed_m_s, 0.6, 0.02 * 0.6) << radius;
            EXPECT_NEAR(s.max_m.x() - s.min_m.x(), 2 * radius, 0.01 * radius);
            EXPECT_NEAR(s.max_m.y(), 2 * radius, 0.01 * radius);
            EXPECT_NEAR(s.min_m.y(), 0.0, 0.01 * radius);
            // On the circle around (0, r) all along.
            for (double time = 0.0; time < t.duration_s(); time += 0.05) {
                const auto p = t.sample(time).p;
                EXPECT_NEAR(std::hypot(p.x(), p.y() - radius), radius, 2e-3 * radius) << time;
            }
        }
    }
}

TEST(TrajectoryGenerator, PieceCountAndRampAreHonoured) {
    Figure8Spec spec;
    spec.ramp.pieces = 31;
    spec.ramp.ramp_s = 1.0;
    const GeneratedTrajectory g = generateFigure8(spec);
    ASSERT_TRUE(g.trajectory) << g.error;
    EXPECT_EQ(g.trajectory->pieces.size(), 31u);
    expectSmoothJoints(*g.trajectory);
    // A ramp longer than the loop allows is shortened, the speed still reached.
    CircleSpec fast;
    fast.radius_m = 0.2;
    fast.speed_m_s = 1.0;
    fast.ramp.ramp_s = 5.0;
    const GeneratedTrajectory c = generateCircle(fast);
    ASSERT_TRUE(c.trajectory) << c.error;
    EXPECT_NEAR(summarizeTrajectory(*c.trajectory).peak_speed_m_s, 1.0, 0.02);
    expectRestAtTheStartPoint(*c.trajectory);
}

TEST(TrajectoryGenerator, ImpossibleRequestsAreRefusedWithAReason) {
    Figure8Spec flat;
    flat.height_m = 0.0;
    EXPECT_FALSE(generateFigure8(flat).trajectory);
    EXPECT_NE(generateFigure8(flat).error.find("width and height"), std::string::npos);
    Figure8Spec still;
    still.peak_speed_m_s = std::nan("");
    EXPECT_FALSE(generateFigure8(still).trajectory);
    Figure8Spec no_ramp;
    no_ramp.ramp.ramp_s = 0.0;
    EXPECT_NE(generateFigure8(no_ramp).error.find("ramp"), std::string::npos);
    Figure8Spec many;
    many.ramp.pieces = 32;
    EXPECT_NE(generateFigure8(many).error.find("31"), std::string::npos);
    CircleSpec slow;
    slow.speed_m_s = 1e-4;
    EXPECT_NE(generateCircle(slow).error.find("more than"), std::string::npos);
    CircleSpec none;
    none.loops = 0;
    EXPECT_FALSE(generateCircle(none).trajectory);
}
