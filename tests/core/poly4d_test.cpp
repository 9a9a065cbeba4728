// The poly4d evaluation shared by the vehicle's planner and the station's checks
// (core/trajectory/poly4d.hpp): derivatives of known polynomials, the walk across pieces and the
// clamping at both ends.
#include <gtest/gtest.h>

#include <array>

#include "core/trajectory/poly4d.hpp"

namespace ns::trajectory {
namespace {

// x = 1 + 2t + 3t², y = t³, z = −t, yaw = 0.5 t.
crtp::Poly4dPiece knownPiece(float duration_s) {
    crtp::Poly4dPiece p;
    p.axes[0] = {1.0f, 2.0f, 3.0f, 0, 0, 0, 0, 0};
    p.axes[1] = {0, 0, 0, 1.0f, 0, 0, 0, 0};
    p.axes[2] = {0, -1.0f, 0, 0, 0, 0, 0, 0};
    p.axes[3] = {0, 0.5f, 0, 0, 0, 0, 0, 0};
    p.duration_s = duration_s;
    return p;
}

crtp::Poly4dPiece constantPiece(float x, float duration_s) {
    crtp::Poly4dPiece p;
    p.axes[0][0] = x;
    p.duration_s = duration_s;
    return p;
}

TEST(Poly4d, PieceValueAndDerivatives) {
    const Poly4dState s = evalPoly4dPiece(knownPiece(2.0f), 2.0f);
    EXPECT_FLOAT_EQ(s.p.x(), 1.0f + 4.0f + 12.0f);
    EXPECT_FLOAT_EQ(s.v.x(), 2.0f + 12.0f);
    EXPECT_FLOAT_EQ(s.a.x(), 6.0f);
    EXPECT_FLOAT_EQ(s.p.y(), 8.0f);
    EXPECT_FLOAT_EQ(s.v.y(), 12.0f);
    EXPECT_FLOAT_EQ(s.a.y(), 12.0f);
    EXPECT_FLOAT_EQ(s.p.z(), -2.0f);
    EXPECT_FLOAT_EQ(s.v.z(), -1.0f);
    EXPECT_FLOAT_EQ(s.a.z(), 0.0f);
    EXPECT_FLOAT_EQ(s.yaw_rad, 1.0f);
    EXPECT_FLOAT_EQ(s.yaw_rate_rad_s, 0.5f);
}

TEST(Poly4d, WalksThePiecesAndClampsAtBothEnds) {
    const std::array<crtp::Poly4dPiece, 3> pieces = {constantPiece(1.0f, 1.0f),
                                                     constantPiece(2.0f, 0.5f), knownPiece(1.0f)};
    EXPECT_FLOAT_EQ(poly4dDuration(pieces), 2.5f);
    EXPECT_FLOAT_EQ(evalPoly4d(pieces, -3.0f).p.x(), 1.0f);
    EXPECT_FLOAT_EQ(evalPoly4d(pieces, 0.5f).p.x(), 1.0f);
    EXPECT_FLOAT_EQ(evalPoly4d(pieces, 1.25f).p.x(), 2.0f);
    EXPECT_FLOAT_EQ(evalPoly4d(pieces, 2.0f).p.x(), 1.0f + 1.0f + 0.75f);  // τ = 0.5 in the third
    // Past the end: the last piece at its end, velocity included.
    const Poly4dState end = evalPoly4d(pieces, 10.0f);
    EXPECT_FLOAT_EQ(end.p.x(), 6.0f);
    EXPECT_FLOAT_EQ(end.v.x(), 8.0f);
}

TEST(Poly4d, NoPiecesIsRestAtTheOrigin) {
    const Poly4dState s = evalPoly4d({}, 1.0f);
    EXPECT_EQ(s.p, Vec3::Zero());
    EXPECT_EQ(s.v, Vec3::Zero());
    EXPECT_FLOAT_EQ(poly4dDuration({}), 0.0f);
}

}  // namespace
}  // namespace ns::trajectory
