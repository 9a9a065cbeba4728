// Seeds, random streams and the delayed lossy link.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/sim/delayed_lossy_queue.hpp"
#include "app/sim/sim_random.hpp"
#include "app/sim/world.hpp"

namespace ns::sim {
namespace {

struct Trace {
    std::vector<double> truth;
    std::vector<float> imu;
    std::vector<float> mocap;
    std::vector<float> setpoints;
};

// A busy 3 s flight-like run: varying motors, a bump, a landing, IMU, mocap and the uplink.
Trace record(std::uint64_t seed) {
    const WorldParams p;
    World w(p, seed);
    w.addBump(1.0, 0.05, Vec3d(0.1, -0.2, 0.05));
    Trace tr;
    for (int i = 0; i < 3000; ++i) {
        const double t = i * 0.001;
        const float base = static_cast<float>(i < 1500 ? 0.09 : 0.07);
        const float wobble = static_cast<float>(0.002 * std::sin(7.0 * t));
        w.setMotorThrusts({base + wobble, base - wobble, base + 0.5f * wobble, base});
        Setpoint sp;
        sp.position_m = Vec3(static_cast<float>(t), 0.0f, 0.6f);
        w.sendSetpoint(sp);
        w.advance(0.001);
        const ImuSample imu = w.sampleImu();
        tr.imu.push_back(imu.gyro_rad_s.x());
        tr.imu.push_back(imu.accel_m_s2.z());
        if (auto m = w.pollMocap()) {
            tr.mocap.push_back(m->position_m.x());
            tr.mocap.push_back(m->attitude_mv.w());
        }
        if (auto s = w.pollSetpoint()) {
            tr.setpoints.push_back(s->position_m.x());
        }
        const TruthState s = w.truth();
        tr.truth.push_back(s.position_m.z());
        tr.truth.push_back(s.q_bg.x());
    }
    return tr;
}

TEST(WorldDeterminism, SameSeedGivesAnIdenticalRun) {
    const Trace a = record(42);
    const Trace b = record(42);
    EXPECT_EQ(a.truth, b.truth);
    EXPECT_EQ(a.imu, b.imu);
    EXPECT_EQ(a.mocap, b.mocap);
    EXPECT_EQ(a.setpoints, b.setpoints);
    EXPECT_GT(a.mocap.size(), 400u);
}

TEST(WorldDeterminism, DifferentSeedChangesTheNoiseButNotThePhysics) {
    const Trace a = record(42);
    const Trace b = record(43);
    // Open loop, the plant does not see the sensors: identical truth, different measurements.
    EXPECT_EQ(a.truth, b.truth);
    EXPECT_NE(a.imu, b.imu);
    EXPECT_NE(a.mocap, b.mocap);
    EXPECT_NE(a.setpoints, b.setpoints);  // different packets lost
}

TEST(SimRandom, NormalHasUnitVarianceAndIsReproducible) {
    SimRandom a(7);
    SimRandom b(7);
    double sum = 0.0;
    double sum2 = 0.0;
    double sum4 = 0.0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        const double x = a.normal();
        ASSERT_EQ(x, b.normal());
        sum += x;
        sum2 += x * x;
        sum4 += x * x * x * x;
    }
    EXPECT_NEAR(sum / n, 0.0, 0.01);
    EXPECT_NEAR(sum2 / n, 1.0, 0.01);
    EXPECT_NEAR(sum4 / n, 3.0, 0.06);  // Gaussian kurtosis, not just any unit-variance noise
}

TEST(SimRandom, UniformStaysInsideTheOpenInterval) {
    SimRandom r(1);
    double lo = 1.0;
    double hi = 0.0;
    for (int i = 0; i < 100000; ++i) {
        const double u = r.uniform01();
        ASSERT_GT(u, 0.0);
        ASSERT_LT(u, 1.0);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
    }
    EXPECT_LT(lo, 1e-3);
    EXPECT_GT(hi, 1.0 - 1e-3);
}

TEST(SimRandom, DerivedSeedsAreDistinct) {
    EXPECT_NE(deriveSeed(1, 1), deriveSeed(1, 2));
    EXPECT_NE(deriveSeed(1, 1), deriveSeed(2, 1));
    EXPECT_EQ(deriveSeed(5, 3), deriveSeed(5, 3));
}

TEST(DelayedLossyQueue, DeliversInOrderAfterTheLatency) {
    DelayedLossyQueue<int> q(0.0105, 0.0, 1, 2);  // tiny capacity: must grow, keep order
    std::vector<std::pair<double, int>> got;
    for (int i = 0; i < 100; ++i) {
        const double now = i * 0.001;
        q.push(now, i);
        while (auto v = q.pop(now)) {
            got.emplace_back(now, *v);
        }
    }
    ASSERT_EQ(got.size(), 89u);  // sent up to t = 0.099, due up to 0.1095
    for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].second, static_cast<int>(k));
        const double age = got[k].first - k * 0.001;
        EXPECT_GE(age, 0.0105 - 1e-9);
        EXPECT_LT(age, 0.0115);
    }
    EXPECT_EQ(q.pending(), 11u);
}

TEST(DelayedLossyQueue, LosesTheConfiguredFraction) {
    DelayedLossyQueue<int> q(0.0, 0.1, 99);
    int delivered = 0;
    const int n = 50000;
    for (int i = 0; i < n; ++i) {
        q.push(i, i);
        if (q.pop(i)) {
            ++delivered;
        }
    }
    const double loss = 1.0 - static_cast<double>(delivered) / n;
    EXPECT_NEAR(loss, 0.1, 5.0 * std::sqrt(0.1 * 0.9 / n));
    EXPECT_EQ(q.lost() + q.delivered(), q.sent());
}

}  // namespace
}  // namespace ns::sim
