// Uploaded poly4d trajectories (the memory subsystem, docs/protocol.md): the piecewise evaluation
// (continuity at the joins, derivatives, time scale, reversed, relative position and yaw) and, at
// packet level, DEFINE_TRAJECTORY / START_TRAJECTORY(_2) with group masks and the flight-volume
// check. Before this both commands answered ENOEXEC and nothing flew.
#include <cmath>
#include <string>
#include <vector>

#include "crtp_test_fixture.hpp"
#include "firmware/services/hl_trajectory.hpp"

namespace ns::fw {
namespace {

using test::RouterFixture;
using test::groundPose;
using test::hlResult;

// x(t) = t³ on [0, 1], then (1 + τ)³ on [0, 1]: one cubic cut in two, C∞ at the join. y a
// quadratic, z constant 0.5 + a small cubic, yaw linear.
std::vector<crtp::Poly4dPiece> cubicInTwo() {
    crtp::Poly4dPiece a, b;
    a.duration_s = 1.0f;
    a.axes[0][3] = 1.0f;
    a.axes[1][2] = 0.2f;
    a.axes[2][0] = 0.5f;
    a.axes[2][3] = 0.05f;
    a.axes[3][1] = 0.3f;
    b.duration_s = 1.0f;
    b.axes[0] = {1.0f, 3.0f, 3.0f, 1.0f, 0, 0, 0, 0};
    b.axes[1] = {0.2f, 0.4f, 0.2f, 0, 0, 0, 0, 0};
    b.axes[2] = {0.55f, 0.15f, 0.15f, 0.05f, 0, 0, 0, 0};
    b.axes[3] = {0.3f, 0.3f, 0, 0, 0, 0, 0, 0};
    return {a, b};
}

PiecewiseTrajectory load(const TrajectoryStart& how) {
    PiecewiseTrajectory t;
    const auto pieces = cubicInTwo();
    EXPECT_TRUE(t.load(pieces, how));
    return t;
}

TEST(ServicesTrajectory, PiecesJoinContinuouslyAndDerivativesAgree) {
    const PiecewiseTrajectory t = load({});
    EXPECT_FLOAT_EQ(t.duration_s(), 2.0f);
    const TrajectoryPoint before = t.eval(1.0f - 1e-4f), after = t.eval(1.0f + 1e-4f);
    EXPECT_TRUE(before.p.isApprox(after.p, 1e-3f));
    EXPECT_TRUE(before.v.isApprox(after.v, 2e-3f));
    EXPECT_NEAR(before.a.x(), after.a.x(), 2e-3f);
    EXPECT_NEAR(t.eval(1.5f).p.x(), 1.5f * 1.5f * 1.5f, 1e-4f);
    const float h = 1e-2f;
    for (float s : {0.3f, 0.95f, 1.02f, 1.7f}) {
        const Vec3 dp = (t.eval(s + h).p - t.eval(s - h).p) / (2.0f * h);
        const Vec3 dv = (t.eval(s + h).v - t.eval(s - h).v) / (2.0f * h);
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(dp[i], t.eval(s).v[i], 1e-3f) << s;
            EXPECT_NEAR(dv[i], t.eval(s).a[i], 1e-2f) << s;
        }
        EXPECT_NEAR((t.eval(s + h).yaw - t.eval(s - h).yaw) / (2.0f * h), t.eval(s).yaw_rate,
                    1e-3f);
    }
    // Past the end: the last point, at rest.
    const TrajectoryPoint end = t.eval(5.0f);
    EXPECT_NEAR(end.p.x(), 8.0f, 1e-4f);
    EXPECT_EQ(end.v.norm(), 0.0f);
    EXPECT_EQ(end.a.norm(), 0.0f);
    EXPECT_TRUE(t.finished(2.0f));
}

TEST(ServicesTrajectory, TimeScaleStretchesAndScalesTheDerivatives) {
    const PiecewiseTrajectory n = load({});
    TrajectoryStart slow;
    slow.time_scale = 2.0f;
    const PiecewiseTrajectory s = load(slow);
    EXPECT_FLOAT_EQ(s.duration_s(), 4.0f);
    for (float t : {0.4f, 1.3f, 1.9f}) {
        EXPECT_TRUE(s.eval(2.0f * t).p.isApprox(n.eval(t).p, 1e-5f)) << t;
        EXPECT_TRUE(s.eval(2.0f * t).v.isApprox(n.eval(t).v / 2.0f, 1e-5f)) << t;
        EXPECT_TRUE(s.eval(2.0f * t).a.isApprox(n.eval(t).a / 4.0f, 1e-5f)) << t;
        EXPECT_NEAR(s.eval(2.0f * t).yaw_rate, n.eval(t).yaw_rate / 2.0f, 1e-6f);
    }
}

TEST(ServicesTrajectory, ReversedRunsBackwardsWithNegatedVelocity) {
    const PiecewiseTrajectory n = load({});
    TrajectoryStart back;
    back.reversed = true;
    const PiecewiseTrajectory r = load(back);
    for (float t : {0.0f, 0.4f, 1.3f, 2.0f}) {
        EXPECT_TRUE(r.eval(t).p.isApprox(n.eval(2.0f - t).p, 1e-5f)) << t;
        if (t > 0.0f && t < 2.0f) {
            EXPECT_TRUE(r.eval(t).v.isApprox(-n.eval(2.0f - t).v, 1e-5f)) << t;
            EXPECT_TRUE(r.eval(t).a.isApprox(n.eval(2.0f - t).a, 1e-5f)) << t;
        }
    }
    EXPECT_NEAR(r.eval(9.0f).p.x(), 0.0f, 1e-6f);  // ends at the first point
}

TEST(ServicesTrajectory, RelativeStartsWhereTheVehicleIsAndRotatesWithRelativeYaw) {
    TrajectoryStart rel;
    rel.relative_position = true;
    rel.start_p = Vec3(1.0f, 2.0f, 1.0f);
    const PiecewiseTrajectory t = load(rel);
    const PiecewiseTrajectory n = load({});
    EXPECT_TRUE(t.eval(0.0f).p.isApprox(rel.start_p, 1e-6f));
    EXPECT_TRUE((t.eval(1.5f).p - t.eval(0.0f).p).isApprox(n.eval(1.5f).p - n.eval(0.0f).p, 1e-5f));
    EXPECT_NEAR(t.eval(1.5f).yaw, n.eval(1.5f).yaw, 1e-6f);  // yaw absolute without relative_yaw
    rel.relative_yaw = true;
    rel.start_yaw = kPi / 2.0f;
    const PiecewiseTrajectory y = load(rel);
    EXPECT_TRUE(y.eval(0.0f).p.isApprox(rel.start_p, 1e-5f));
    EXPECT_NEAR(y.eval(0.0f).yaw, kPi / 2.0f, 1e-6f);
    // +x of the upload becomes +y: rotated by the start yaw about z.
    const Vec3 d = y.eval(1.0f).p - y.eval(0.0f).p;
    EXPECT_NEAR(d.x(), -0.2f, 1e-5f);
    EXPECT_NEAR(d.y(), 1.0f, 1e-5f);
    EXPECT_NEAR(y.eval(0.5f).v.y(), n.eval(0.5f).v.x(), 1e-5f);
}

TEST(ServicesTrajectory, BadPiecesAndTableEntriesAreRefused) {
    PiecewiseTrajectory t;
    auto pieces = cubicInTwo();
    EXPECT_FALSE(t.load({}, {}));
    TrajectoryStart zero;
    zero.time_scale = 0.0f;
    EXPECT_FALSE(t.load(pieces, zero));
    pieces[1].duration_s = -1.0f;
    EXPECT_FALSE(t.load(pieces, {}));
    TrajectoryTable table;
    TrajectoryDescription d;
    d.location = 1;
    d.n_pieces = 31;
    EXPECT_TRUE(table.define(30, d, 4096));   // 31 × 132 = 4092 bytes
    EXPECT_FALSE(table.define(31, d, 4096));  // stock has ids 0..30
    d.offset = 5;
    EXPECT_FALSE(table.define(0, d, 4096));  // one byte past the end
    EXPECT_FALSE(table.find(0));
    ASSERT_TRUE(table.find(30));
    EXPECT_EQ(table.find(30)->n_pieces, 31);
}

// --- packet level -----------------------------------------------------------------------------

void upload(RouterFixture& f, const std::vector<crtp::Poly4dPiece>& pieces, std::uint32_t at) {
    std::vector<std::uint8_t> bytes(pieces.size() * crtp::kPoly4dBytes);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        crtp::packPoly4d(pieces[i], std::span<std::uint8_t, crtp::kPoly4dBytes>(
                                        bytes.data() + i * crtp::kPoly4dBytes, crtp::kPoly4dBytes));
    }
    for (std::size_t o = 0; o < bytes.size(); o += 24) {
        crtp::MemWriteRequest w;
        w.id = 0;  // the trajectory memory is the only one
        w.address = at + static_cast<std::uint32_t>(o);
        w.data.assign(std::span(bytes).subspan(o, std::min<std::size_t>(24, bytes.size() - o)));
        f.send(*crtp::encodeMemWriteRequest(w));
    }
}

crtp::Packet define(std::uint8_t id, std::uint32_t offset, std::uint8_t n) {
    crtp::HlDefineTrajectory d;
    d.trajectory_id = id;
    d.offset = offset;
    d.n_pieces = n;
    return crtp::encodeHlDefineTrajectory(d);
}

crtp::Packet start(std::uint8_t id, std::uint8_t mask = 0, bool relative = false) {
    crtp::HlStartTrajectory s;
    s.trajectory_id = id;
    s.group_mask = mask;
    s.relative_position = relative;
    return crtp::encodeHlStartTrajectory(s);  // what cflib's start_trajectory sends
}

// Hovering at 0.5 m over the origin under the high-level commander.
void takeOff(RouterFixture& f) {
    f.tickWithPose(300, groundPose());
    crtp::HlTakeoffLand2 t;
    t.height_m = 0.5f;
    t.duration_s = 1.0f;
    t.use_current_yaw = true;
    ASSERT_EQ(hlResult(f, crtp::encodeHlTakeoff2(t)), 0);
    f.tickWithPose(3000, groundPose());
    ASSERT_EQ(f.router.commander().hlState(), HlState::Hovering);
}

// 0.1 m along x in 2 s (smoothstep), at the take-off height.
std::vector<crtp::Poly4dPiece> forward() {
    crtp::Poly4dPiece p;
    p.duration_s = 2.0f;
    p.axes[0][2] = 3.0f * 0.1f / 4.0f;
    p.axes[0][3] = -2.0f * 0.1f / 8.0f;
    p.axes[2][0] = 0.5f;
    return {p};
}

TEST(ServicesTrajectory, StartFliesThePiecesThenHoversAtTheEnd) {
    RouterFixture f;
    takeOff(f);
    upload(f, forward(), 132);
    EXPECT_EQ(hlResult(f, define(3, 132, 1)), 0);
    EXPECT_EQ(hlResult(f, start(3)), 0);
    EXPECT_EQ(f.router.commander().hlState(), HlState::Trajectory);
    f.tickWithPose(1000, groundPose());
    const Setpoint mid = f.router.commander().lastSetpoint();
    EXPECT_NEAR(mid.position_m.x(), 0.05f, 1e-3f);
    EXPECT_NEAR(mid.velocity_m_s.x(), 0.075f, 1e-3f);
    EXPECT_NEAR(mid.position_m.z(), 0.5f, 1e-4f);
    f.tickWithPose(1500, groundPose());
    EXPECT_EQ(f.router.commander().hlState(), HlState::Hovering);
    EXPECT_NEAR(f.router.commander().lastSetpoint().position_m.x(), 0.1f, 1e-4f);
    EXPECT_EQ(f.router.commander().lastSetpoint().velocity_m_s.norm(), 0.0f);
}

TEST(ServicesTrajectory, GroupMaskSelectsWhoFlies) {
    RouterFixture f;
    takeOff(f);
    upload(f, forward(), 0);
    EXPECT_EQ(hlResult(f, define(0, 0, 1)), 0);
    crtp::HlGroupMask g;
    g.group_mask = 0b0010;
    EXPECT_EQ(hlResult(f, crtp::encodeHlSetGroupMask(g)), 0);
    EXPECT_EQ(hlResult(f, start(0, 0b0100, true)), 0);  // another group: ignored
    EXPECT_EQ(f.router.commander().hlState(), HlState::Hovering);
    EXPECT_EQ(hlResult(f, start(0, 0b0110, true)), 0);  // shares a bit
    EXPECT_EQ(f.router.commander().hlState(), HlState::Trajectory);
}

TEST(ServicesTrajectory, OutOfVolumeTrajectoryIsRefusedBeforeItStarts) {
    RouterFixture f;
    takeOff(f);
    auto pieces = forward();
    pieces[0].axes[2][2] = 0.7f;  // z climbs 2.8 m in 2 s: above safety.zMax (3 m) at the end
    upload(f, pieces, 0);
    EXPECT_EQ(hlResult(f, define(0, 0, 1)), 0);
    f.take(crtp::Port::Console);
    EXPECT_EQ(hlResult(f, start(0)), Commander::kErrInval);
    EXPECT_EQ(f.router.commander().hlState(), HlState::Hovering);
    f.tick(5);
    std::string text;
    for (const crtp::Packet& p : f.take(crtp::Port::Console)) {
        text.append(reinterpret_cast<const char*>(p.data.data()), p.size);
    }
    EXPECT_NE(text.find("trajectory refused: outside the flight volume"), std::string::npos)
        << text;
}

TEST(ServicesTrajectory, DefineAndStartErrorsAreStock) {
    RouterFixture f;
    EXPECT_EQ(hlResult(f, define(31, 0, 1)), 8);    // id out of range: ENOEXEC as stock
    EXPECT_EQ(hlResult(f, define(0, 4000, 1)), 8);  // piece beyond the 4096 bytes
    EXPECT_EQ(hlResult(f, define(0, 0, 1)), 0);
    EXPECT_EQ(hlResult(f, start(5)), 8);  // never defined
    f.tickWithPose(300, groundPose());
    EXPECT_EQ(hlResult(f, start(0)), Commander::kErrNotIdle);  // on the ground: no take-off
    crtp::HlDefineTrajectory c;
    c.trajectory_id = 1;
    c.type = 1;  // compressed
    c.n_pieces = 1;
    EXPECT_EQ(hlResult(f, crtp::encodeHlDefineTrajectory(c)), 0);
    EXPECT_EQ(hlResult(f, start(1)), 8);
}

}  // namespace
}  // namespace ns::fw
