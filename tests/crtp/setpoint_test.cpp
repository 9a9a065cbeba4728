#include <gtest/gtest.h>

#include <cmath>

#include "core/crtp/setpoint.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "crtp_test_util.hpp"

namespace ns::crtp {
namespace {

using test::wire;
using V = std::vector<uint8_t>;

TEST(CrtpRpyt, LayoutAndRoundTrip) {
    const Packet p = encodeRpyt(Rpyt{1.0f, -2.0f, 0.5f, 40000});
    // '<fffH' after header 0x3C (port 3, link bits set, ch 0): 14 bytes.
    EXPECT_EQ(wire(p), (V{0x3C, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xC0, 0x00, 0x00, 0x00,
                          0x3F, 0x40, 0x9C}));
    const auto d = decodeRpyt(p);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->roll, 1.0f);
    EXPECT_EQ(d->pitch, -2.0f);
    EXPECT_EQ(d->yaw, 0.5f);
    EXPECT_EQ(d->thrust, 40000);
    EXPECT_EQ(rpytEffectiveThrust(999), 0);
    EXPECT_EQ(rpytEffectiveThrust(1000), 1000);
    EXPECT_EQ(rpytEffectiveThrust(65535), 60000);
    EXPECT_EQ(decodeRpyt(test::withFloatAt(p, 4, NAN)).error, DecodeError::NotFinite);
}

TEST(CrtpGeneric, StopAndTypeDispatch) {
    const Packet stop = encodeStopSetpoint();
    EXPECT_EQ(wire(stop), (V{0x7C, 0x00}));
    EXPECT_TRUE(decodeStopSetpoint(stop));
    EXPECT_EQ(genericSetpointType(stop), GenericType::Stop);
    EXPECT_EQ(genericSetpointType(test::fromWire({0x7C, 11})), GenericType::Manual);
    EXPECT_FALSE(genericSetpointType(test::fromWire({0x7C, 12})));
    EXPECT_FALSE(genericSetpointType(test::fromWire({0x7C})));
    EXPECT_FALSE(genericSetpointType(test::fromWire({0x7D, 0})));  // meta channel
}

TEST(CrtpGeneric, VelocityWorldLegacyNegatesYawRateOnTheWire) {
    const VelocityWorld m{0.5f, -1.0f, 2.0f, 90.0f};
    const Packet cur = encodeVelocityWorld(m);
    EXPECT_EQ(wire(cur), (V{0x7C, 0x08, 0x00, 0x00, 0x00, 0x3F, 0x00, 0x00, 0x80, 0xBF, 0x00, 0x00,
                            0x00, 0x40, 0x00, 0x00, 0xB4, 0x42}));
    const Packet leg = encodeVelocityWorld(m, true);
    EXPECT_EQ(leg.data[0], 1);
    EXPECT_EQ(leg.data[16], 0xC2);  // −90.0f = 0xC2B40000
    for (const Packet& p : {cur, leg}) {
        const auto d = decodeVelocityWorld(p);
        ASSERT_TRUE(d);
        EXPECT_EQ(d->vx_m_s, 0.5f);
        EXPECT_EQ(d->vy_m_s, -1.0f);
        EXPECT_EQ(d->vz_m_s, 2.0f);
        EXPECT_EQ(d->yaw_rate_deg_s, 90.0f);  // the rate the commander uses, both types
    }
}

TEST(CrtpGeneric, ZDistanceHoverAltHoldPositionRoundTrip) {
    for (bool legacy : {false, true}) {
        const auto z = decodeZDistance(encodeZDistance(ZDistance{1, 2, -30, 0.7f}, legacy));
        ASSERT_TRUE(z);
        EXPECT_EQ(z->roll_deg, 1.0f);
        EXPECT_EQ(z->pitch_deg, 2.0f);
        EXPECT_EQ(z->yaw_rate_deg_s, -30.0f);
        EXPECT_EQ(z->z_m, 0.7f);
        const Packet hp = encodeHover(Hover{0.3f, -0.2f, 45, 1.2f}, legacy);
        EXPECT_EQ(hp.data[0], legacy ? 5 : 10);
        const auto h = decodeHover(hp);
        ASSERT_TRUE(h);
        EXPECT_EQ(h->vx_m_s, 0.3f);
        EXPECT_EQ(h->vy_m_s, -0.2f);
        EXPECT_EQ(h->yaw_rate_deg_s, 45.0f);
        EXPECT_EQ(h->z_m, 1.2f);
    }
    const auto a = decodeAltHold(encodeAltHold(AltHold{1, 2, 3, 4}));
    ASSERT_TRUE(a);
    EXPECT_EQ(a->vz_m_s, 4.0f);
    EXPECT_EQ(a->yaw_rate_deg_s, 3.0f);

    const Packet pos = encodePositionSetpoint(PositionSetpoint{1.0f, 2.0f, 0.5f, 90.0f});
    EXPECT_EQ(wire(pos), (V{0x7C, 0x07, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00,
                            0x00, 0x3F, 0x00, 0x00, 0xB4, 0x42}));
    const auto dp = decodePositionSetpoint(pos);
    ASSERT_TRUE(dp);
    EXPECT_EQ(dp->yaw_deg, 90.0f);
    // A decoder for another type refuses.
    EXPECT_EQ(decodeHover(pos).error, DecodeError::WrongCommand);
    for (std::size_t off : {1u, 5u, 9u, 13u}) {
        EXPECT_EQ(decodePositionSetpoint(test::withFloatAt(pos, off, INFINITY)).error,
                  DecodeError::NotFinite);
    }
}

TEST(CrtpGeneric, FullStateFixedPointLayout) {
    FullState m;
    m.position_m = {1.0f, -0.5f, 0.25f};
    m.velocity_m_s = {0.1f, 0.0f, 0.0f};
    m.accel_m_s2 = {0.0f, 0.0f, -9.81f};
    m.attitude = WireQuat{0, 0, 0, 1};
    m.rate_rad_s = {0.001f, 0.0f, -1.0f};
    const auto p = encodeFullState(m);
    ASSERT_TRUE(p);
    // type, 9 × int16 (mm, mm/s, mm/s²), quat u32, 3 × int16 mrad/s = 1 + 28 bytes.
    EXPECT_EQ(wire(*p), (V{0x7C, 0x06, 0xE8, 0x03, 0x0C, 0xFE, 0xFA, 0x00, 0x64, 0x00,
                           0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xAE, 0xD9,
                           0x00, 0x00, 0x00, 0xC0, 0x01, 0x00, 0x00, 0x00, 0x18, 0xFC}));
    const auto d = decodeFullState(*p);
    ASSERT_TRUE(d);
    EXPECT_FLOAT_EQ(d->position_m[1], -0.5f);
    EXPECT_FLOAT_EQ(d->accel_m_s2[2], -9.81f);  // −9810 mm/s²
    EXPECT_FLOAT_EQ(d->rate_rad_s[2], -1.0f);
    EXPECT_FLOAT_EQ(d->attitude.w, 1.0f);

    // Beyond int16 in its unit, NaN or a non-rotation: refused rather than clipped.
    FullState far = m;
    far.position_m[0] = 33.0f;
    EXPECT_FALSE(encodeFullState(far));
    FullState nan = m;
    nan.velocity_m_s[2] = NAN;
    EXPECT_FALSE(encodeFullState(nan));
    FullState zero_q = m;
    zero_q.attitude = WireQuat{0, 0, 0, 0};
    EXPECT_FALSE(encodeFullState(zero_q));
    // A quaternion code whose three components exceed unit norm is rejected by the decoder.
    Packet bad = *p;
    bad.data[19] = 0xFF;
    bad.data[20] = 0xFF;
    bad.data[21] = 0xFF;
    bad.data[22] = 0xFF;
    EXPECT_EQ(decodeFullState(bad).error, DecodeError::OutOfRange);
}

TEST(CrtpGeneric, CppmAndManual) {
    CppmEmu c;
    c.roll = 1400;
    c.thrust = 1800;
    c.num_aux = 2;
    c.aux[0] = 1000;
    c.aux[1] = 2000;
    const auto p = encodeCppmEmu(c);
    ASSERT_TRUE(p);
    EXPECT_EQ(wire(*p), (V{0x7C, 0x03, 0x02, 0x78, 0x05, 0xDC, 0x05, 0xDC, 0x05, 0x08, 0x07, 0xE8,
                           0x03, 0xD0, 0x07}));
    const auto d = decodeCppmEmu(*p);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->roll, 1400);
    EXPECT_EQ(d->num_aux, 2);
    EXPECT_EQ(d->aux[1], 2000);
    // The aux count in the header fixes the length.
    EXPECT_EQ(decodeCppmEmu(test::truncated(*p, 12)).error, DecodeError::TooShort);
    EXPECT_EQ(decodeCppmEmu(test::fromWire({0x7C, 3, 0x0B, 0, 0, 0, 0, 0, 0, 0, 0})).error,
              DecodeError::OutOfRange);
    c.num_aux = 11;
    EXPECT_FALSE(encodeCppmEmu(c));

    const Packet mp = encodeManualSetpoint(ManualSetpoint{5, -5, 20, 30000, true});
    EXPECT_EQ(mp.size, 16);
    EXPECT_EQ(mp.data[15], 1);
    const auto dm = decodeManualSetpoint(mp);
    ASSERT_TRUE(dm);
    EXPECT_EQ(dm->thrust, 30000);
    EXPECT_TRUE(dm->rate);
    EXPECT_EQ(dm->pitch, -5.0f);
}

TEST(CrtpGeneric, NotifySetpointStopLayout) {
    const Packet p = encodeNotifySetpointStop(1000);
    EXPECT_EQ(wire(p), (V{0x7D, 0x00, 0xE8, 0x03, 0x00, 0x00}));
    EXPECT_EQ(*decodeNotifySetpointStop(p), 1000u);
    EXPECT_EQ(decodeNotifySetpointStop(test::withHeader(p, 0x7C)).error, DecodeError::WrongChannel);
}

}  // namespace
}  // namespace ns::crtp
