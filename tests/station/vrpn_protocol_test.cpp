// The station's VRPN decoder (app/station/vrpn_protocol.*) on byte sequences built here by hand
// from the protocol (VRPN's vrpn_Connection.C: cookie, 24-byte header, 8-byte padding; its
// vrpn_Tracker.C: the Pos_Quat payload), and the client's pose conversion.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "app/station/roster.hpp"
#include "app/station/vrpn_client.hpp"
#include "app/station/vrpn_protocol.hpp"

namespace ns::station {
namespace {

using Bytes = std::vector<uint8_t>;

void be32(Bytes& b, uint32_t v) {
    b.push_back(static_cast<uint8_t>(v >> 24));
    b.push_back(static_cast<uint8_t>(v >> 16));
    b.push_back(static_cast<uint8_t>(v >> 8));
    b.push_back(static_cast<uint8_t>(v));
}

void be64(Bytes& b, double d) {
    const auto v = std::bit_cast<uint64_t>(d);
    be32(b, static_cast<uint32_t>(v >> 32));
    be32(b, static_cast<uint32_t>(v));
}

Bytes cookie(const char* text) {
    Bytes b(24, 0);
    std::memcpy(b.data(), text, std::min<std::size_t>(std::strlen(text), 24));
    return b;
}

// A message as a VRPN endpoint marshals it: length = 24 + payload, seconds, microseconds,
// sender, type, sequence number, then the payload and zeros up to a multiple of 8.
Bytes message(int32_t sender, int32_t type, const Bytes& payload, uint32_t sec = 0,
              uint32_t usec = 0, std::optional<uint32_t> length = std::nullopt) {
    Bytes b;
    be32(b, length.value_or(24 + static_cast<uint32_t>(payload.size())));
    be32(b, sec);
    be32(b, usec);
    be32(b, static_cast<uint32_t>(sender));
    be32(b, static_cast<uint32_t>(type));
    be32(b, 7);  // a sequence number: never read
    b.insert(b.end(), payload.begin(), payload.end());
    while (b.size() % 8 != 0) {
        b.push_back(0);
    }
    return b;
}

Bytes nameBody(const std::string& name) {
    Bytes p;
    be32(p, static_cast<uint32_t>(name.size() + 1));
    p.insert(p.end(), name.begin(), name.end());
    p.push_back(0);
    return p;
}

Bytes posQuat(int32_t sensor, double x, double y, double z, double qx, double qy, double qz,
              double qw) {
    Bytes p;
    be32(p, static_cast<uint32_t>(sensor));
    be32(p, 0);
    for (double v : {x, y, z, qx, qy, qz, qw}) {
        be64(p, v);
    }
    return p;
}

// The server's greeting: cookie, tracker "Tracker0" as sender 3, Pos_Quat as type 5.
Bytes greeting() {
    Bytes b = cookie("vrpn: ver. 07.35  0");
    const Bytes s = message(3, -1, nameBody("Tracker0"));
    const Bytes t = message(5, -2, nameBody("vrpn_Tracker Pos_Quat"));
    b.insert(b.end(), s.begin(), s.end());
    b.insert(b.end(), t.begin(), t.end());
    return b;
}

std::vector<VrpnEvent> drain(VrpnStreamDecoder& d) {
    std::vector<VrpnEvent> out;
    while (auto e = d.next()) {
        out.push_back(*e);
    }
    return out;
}

TEST(VrpnProtocol, TheCookieIsCheckedByMajorVersion) {
    const auto same = checkVrpnCookie(cookie("vrpn: ver. 07.35  0"));
    ASSERT_TRUE(same.version) << same.error;
    EXPECT_EQ(same.version->major, 7);
    EXPECT_EQ(same.version->minor, 35);
    // Another minor version interoperates (vrpn_Connection.C, check_vrpn_cookie).
    EXPECT_TRUE(checkVrpnCookie(cookie("vrpn: ver. 07.38  1")).version);
    const auto old = checkVrpnCookie(cookie("vrpn: ver. 06.04  0"));
    EXPECT_FALSE(old.version);
    EXPECT_NE(old.error.find("06.04"), std::string::npos) << old.error;
    const auto http = checkVrpnCookie(cookie("HTTP/1.1 400 Bad Request"));
    EXPECT_FALSE(http.version);
    EXPECT_NE(http.error.find("not a VRPN server"), std::string::npos) << http.error;
    EXPECT_FALSE(checkVrpnCookie(cookie("vrpn: ver. 07.35  9")).version);  // log mode 0..3
    EXPECT_FALSE(checkVrpnCookie(Bytes(10, 'v')).version);
    // What we send is what a VRPN 07.35 endpoint sends: the text, then NULs to 24 bytes.
    EXPECT_EQ(encodeVrpnCookie(), cookie("vrpn: ver. 07.35  0"));
}

TEST(VrpnProtocol, DescriptionsThenAPosQuatGiveAReport) {
    VrpnStreamDecoder d;
    Bytes b = greeting();
    const Bytes r =
        message(3, 5, posQuat(0, 1.5, -2.25, 0.75, 0.0, 0.0, std::sin(0.25), std::cos(0.25)),
                1700000000u, 250000u);
    b.insert(b.end(), r.begin(), r.end());
    d.feed(b);
    const auto events = drain(d);
    ASSERT_EQ(events.size(), 4u);
    EXPECT_EQ(events[0].kind, VrpnEvent::Kind::Cookie);
    EXPECT_EQ(events[1].kind, VrpnEvent::Kind::Sender);
    EXPECT_EQ(events[1].id, 3);
    EXPECT_EQ(events[1].name, "Tracker0");
    EXPECT_EQ(events[2].kind, VrpnEvent::Kind::Type);
    EXPECT_EQ(events[2].name, "vrpn_Tracker Pos_Quat");
    ASSERT_EQ(events[3].kind, VrpnEvent::Kind::Report) << events[3].error;
    const VrpnTrackerReport& rep = events[3].report;
    EXPECT_EQ(rep.tracker, "Tracker0");
    EXPECT_EQ(rep.sensor, 0);
    EXPECT_DOUBLE_EQ(rep.position[0], 1.5);
    EXPECT_DOUBLE_EQ(rep.position[1], -2.25);
    EXPECT_DOUBLE_EQ(rep.position[2], 0.75);
    EXPECT_DOUBLE_EQ(rep.quat_xyzw[2], std::sin(0.25));
    EXPECT_DOUBLE_EQ(rep.quat_xyzw[3], std::cos(0.25));
    EXPECT_NEAR(rep.time_s, 1700000000.25, 1e-6);
    EXPECT_EQ(d.buffered(), 0u);
}

TEST(VrpnProtocol, AStreamCutAnywhereDecodesTheSame) {
    Bytes b = greeting();
    const Bytes r = message(3, 5, posQuat(2, 0.1, 0.2, 0.3, 0, 0, 0, 1));
    b.insert(b.end(), r.begin(), r.end());
    for (std::size_t cut = 1; cut < b.size(); cut += 5) {
        VrpnStreamDecoder d;
        std::vector<VrpnEvent> events;
        for (std::size_t at = 0; at < b.size(); at += cut) {
            d.feed(std::span(b).subspan(at, std::min(cut, b.size() - at)));
            for (auto& e : drain(d)) {
                events.push_back(e);
            }
        }
        ASSERT_EQ(events.size(), 4u) << "pieces of " << cut;
        EXPECT_EQ(events[3].kind, VrpnEvent::Kind::Report);
        EXPECT_EQ(events[3].report.sensor, 2);
    }
}

TEST(VrpnProtocol, OtherMessagesAreToleratedAndSkipped) {
    VrpnStreamDecoder d;
    Bytes b = greeting();
    // A type we do not use (velocity, 8 + 7 doubles), a UDP offer (-3) with an odd-length host,
    // a clock message of an undescribed type, and a report of an undescribed sender.
    for (const Bytes& m :
         {message(3, 6, Bytes(64, 0)), message(4000, -3, {'h', 'o', 's', 't', 0}),
          message(1, 17, Bytes(13, 1)), message(9, 5, posQuat(0, 0, 0, 0, 0, 0, 0, 1))}) {
        b.insert(b.end(), m.begin(), m.end());
    }
    const Bytes r = message(3, 5, posQuat(1, 4, 5, 6, 0, 0, 0, 1));
    b.insert(b.end(), r.begin(), r.end());
    d.feed(b);
    const auto events = drain(d);
    ASSERT_EQ(events.size(), 3u + 4u + 1u);
    for (std::size_t i = 3; i < 7; ++i) {
        EXPECT_EQ(events[i].kind, VrpnEvent::Kind::Other) << i;
    }
    EXPECT_EQ(events[7].kind, VrpnEvent::Kind::Report);
    EXPECT_DOUBLE_EQ(events[7].report.position[2], 6.0);
}

TEST(VrpnProtocol, BadMessagesAreCountedErrorsAndTheStreamGoesOn) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Bytes long_name = nameBody(std::string(120, 'x'));
    Bytes lying = nameBody("cf1");
    lying[3] = 50;  // claims 50 bytes in a payload of 8
    Bytes unterminated = nameBody("cf1");
    unterminated.back() = 'x';
    const std::vector<Bytes> bad = {
        message(3, 5, Bytes(63, 0)),                       // wrong Pos_Quat size
        message(3, 5, posQuat(0, nan, 0, 0, 0, 0, 0, 1)),  // NaN position
        message(3, 5, posQuat(0, 0, 0, 0, 0, 0, 0, std::numeric_limits<double>::infinity())),
        message(3, 5, posQuat(0, 0, 0, 0, 0, 0, 0, 0)),      // not a rotation
        message(3, 5, posQuat(0, 1e300, 0, 0, 0, 0, 0, 1)),  // implausible
        message(3, 5, posQuat(-1, 0, 0, 0, 0, 0, 0, 1)),     // negative sensor
        message(3, -1, long_name),                           // name > vrpn_CNAME
        message(3, -1, lying),
        message(3, -1, unterminated),
        message(3, -2, Bytes(2, 0)),          // no length
        message(-4, -1, nameBody("neg")),     // negative id
        message(5000, -2, nameBody("huge")),  // id past 2000
    };
    VrpnStreamDecoder d;
    Bytes b = greeting();
    for (const Bytes& m : bad) {
        b.insert(b.end(), m.begin(), m.end());
    }
    const Bytes r = message(3, 5, posQuat(0, 1, 2, 3, 0, 0, 0, 1));
    b.insert(b.end(), r.begin(), r.end());
    d.feed(b);
    const auto events = drain(d);
    ASSERT_EQ(events.size(), 3u + bad.size() + 1u);
    for (std::size_t i = 0; i < bad.size(); ++i) {
        EXPECT_EQ(events[3 + i].kind, VrpnEvent::Kind::Malformed) << "case " << i;
        EXPECT_FALSE(events[3 + i].error.empty()) << "case " << i;
    }
    EXPECT_EQ(events.back().kind, VrpnEvent::Kind::Report);
    EXPECT_EQ(d.senderName(3), "Tracker0");  // the bad descriptions changed nothing
    EXPECT_FALSE(d.senderName(5000));
}

TEST(VrpnProtocol, AnImpossibleLengthOrCookieLosesTheStream) {
    for (uint32_t length : {0u, 23u, 24u + 64001u, 0xFFFFFFFFu}) {
        VrpnStreamDecoder d;
        Bytes b = greeting();
        const Bytes m = message(3, 5, posQuat(0, 0, 0, 0, 0, 0, 0, 1), 0, 0, length);
        b.insert(b.end(), m.begin(), m.end());
        d.feed(b);
        const auto events = drain(d);
        ASSERT_EQ(events.size(), 4u) << length;
        EXPECT_EQ(events.back().kind, VrpnEvent::Kind::Fatal) << length;
        EXPECT_TRUE(d.failed());
        d.feed(message(3, 5, posQuat(0, 0, 0, 0, 0, 0, 0, 1)));
        EXPECT_FALSE(d.next()) << "nothing after a fatal error until reset()";
        d.reset();
        d.feed(greeting());
        EXPECT_EQ(drain(d).size(), 3u);
    }
    VrpnStreamDecoder d;
    d.feed(cookie("vrpn: ver. 08.00  0"));
    const auto e = d.next();
    ASSERT_TRUE(e);
    EXPECT_EQ(e->kind, VrpnEvent::Kind::Fatal);
    EXPECT_NE(e->error.find("08.00"), std::string::npos) << e->error;
}

TEST(VrpnProtocol, TheEncodersWriteWhatTheHandBuiltBytesSay) {
    Bytes expected = message(3, -1, nameBody("Tracker0"));
    expected[23] = 0;  // our sequence number is 0
    EXPECT_EQ(encodeVrpnDescription(VrpnSystemType::SenderDescription, 3, "Tracker0"), expected);
    EXPECT_EQ(encodeVrpnPosQuat(2, {1, 2, 3}, {0, 0, 0, 1}), [] {
        Bytes p = posQuat(2, 1, 2, 3, 0, 0, 0, 1);
        p[7] = 2;  // VRPN repeats the sensor as padding
        return p;
    }());
}

TEST(VrpnProtocol, PosesAreTurnedToZUpOnce) {
    VrpnTrackerReport r;
    r.position = {1.0, 2.0, 3.0};  // Y-up: 2 m above the floor, 3 m along +z
    r.quat_xyzw = {0.0, std::sin(0.5), 0.0, std::cos(0.5)};  // 1 rad about the up axis (y)
    const RigidBodyPose z = VrpnClient::toPose(r, 7, UpAxis::Z, 1.0);
    EXPECT_EQ(z.id, 7);
    EXPECT_FLOAT_EQ(z.position_m.z(), 3.0f);
    const RigidBodyPose y = VrpnClient::toPose(r, 7, UpAxis::Y, 0.001);
    EXPECT_NEAR(y.position_m.x(), 0.001, 1e-6);
    EXPECT_NEAR(y.position_m.y(), -0.003, 1e-6);  // Y-up's +z is z-up's -y
    EXPECT_NEAR(y.position_m.z(), 0.002, 1e-6);   // up stays up
    // A turn about Y-up's up axis is a turn about our z.
    const ns::Vec3 forward = y.q_mv * ns::Vec3::UnitX();
    EXPECT_NEAR(forward.z(), 0.0, 1e-5);
    EXPECT_NEAR(std::atan2(forward.y(), forward.x()), 1.0, 1e-4);
}

TEST(VrpnProtocol, AddressesAndTheRosterLines) {
    EXPECT_EQ(parseVrpnAddress("Tracker0@10.0.0.5"), (VrpnAddress{"Tracker0", "10.0.0.5", 3883}));
    EXPECT_EQ(parseVrpnAddress("cf1@mocap-pc:3884"), (VrpnAddress{"cf1", "mocap-pc", 3884}));
    EXPECT_EQ(parseVrpnAddress("cf1", "127.0.0.1", 4000), (VrpnAddress{"cf1", "127.0.0.1", 4000}));
    EXPECT_FALSE(parseVrpnAddress("cf1"));  // no host at all
    EXPECT_FALSE(parseVrpnAddress("@host"));
    EXPECT_FALSE(parseVrpnAddress("cf1@host:0"));
    EXPECT_FALSE(parseVrpnAddress("cf1@host:99999"));
    EXPECT_FALSE(parseVrpnAddress("c f1@host"));

    const Roster roster = parseRoster(R"(robots:
  cf1:
    uri: radio://0/80/2M/E7E7E7E701
    initial_position: [0, 0, 0]
    vrpn: Body1
  cf2:
    uri: radio://0/80/2M/E7E7E7E702
    initial_position: [0, 0, 0]
    vrpn: QTM@192.168.1.7:3890
    vrpn_sensor: 2
  cf3:
    uri: radio://0/80/2M/E7E7E7E703
    initial_position: [0, 0, 0]
    rigid_body: Wand
    firmware_params: {}
motion_capture:
  type: vrpn
  hostname: 192.168.1.5
  up_axis: y
)");
    ASSERT_TRUE(roster.mocap);
    EXPECT_EQ(roster.mocap->type, "vrpn");
    EXPECT_EQ(roster.mocap->vrpn_port, 3883);
    const VrpnClientConfig c = vrpnConfig(roster);
    ASSERT_EQ(c.trackers.size(), 3u);
    EXPECT_EQ(c.trackers[0].address, (VrpnAddress{"Body1", "192.168.1.5", 3883}));
    EXPECT_EQ(c.trackers[0].id, 1);
    EXPECT_EQ(c.trackers[1].address, (VrpnAddress{"QTM", "192.168.1.7", 3890}));
    EXPECT_EQ(c.trackers[1].sensor, 2);
    EXPECT_EQ(c.trackers[2].address.tracker, "Wand");  // no vrpn: the rigid body's name
    EXPECT_EQ(c.up_axis, UpAxis::Y);
    // Written out and read back the same.
    const Roster again = parseRoster(rosterToYaml(roster));
    EXPECT_EQ(again.vehicles[1].vrpn, "QTM@192.168.1.7:3890");
    EXPECT_EQ(again.vehicles[1].vrpn_sensor, 2);
    EXPECT_EQ(again.mocap, roster.mocap);
    EXPECT_THROW(parseRoster("robots:\n  cf1:\n    uri: radio://0/80/2M/E7E7E7E701\n    "
                             "initial_position: [0, 0, 0]\n"
                             "    vrpn: 'a b@c'\n"),
                 RosterError);
    EXPECT_THROW(parseRoster("robots:\n  cf1:\n    uri: radio://0/80/2M/E7E7E7E701\n    "
                             "initial_position: [0, 0, 0]\n"
                             "    vrpn_sensor: -1\n"),
                 RosterError);
}

}  // namespace
}  // namespace ns::station
