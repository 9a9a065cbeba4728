#include "radio/uri.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace ns::radio;

TEST(Uri, ParsesCflibRadioUri) {
    const Uri u = parseUri("radio://0/80/2M/E7E7E7E701");
    EXPECT_EQ(u.scheme, UriScheme::Radio);
    EXPECT_EQ(u.dongle.kind, DongleSelector::Kind::Index);
    EXPECT_EQ(u.dongle.index, 0u);
    EXPECT_EQ(u.channel, 80);
    EXPECT_EQ(u.data_rate, DataRate::k2M);
    EXPECT_EQ(u.address, 0xE7E7E7E701ull);
    EXPECT_TRUE(u.safelink());
    EXPECT_TRUE(u.autoping());
    EXPECT_TRUE(u.ackfilter());
    EXPECT_FALSE(u.broadcast());
    const RadioSettings s = u.radioSettings();
    EXPECT_EQ(s.channel, 80);
    EXPECT_EQ(s.address, 0xE7E7E7E701ull);
    EXPECT_TRUE(s.ack_enable);
}

TEST(Uri, CanonicalStringsRoundTrip) {
    const std::vector<std::string> canonical = {
        "radio://0/80/2M/E7E7E7E701",
        "radio://3/2/250K/E7E7E7E7E7",
        "radio://*/80/1M/00000000AB",
        "radio://E3EA63F0D6/100/2M/E7E7E7E70A",
        "radio://0/80/2M/*",
        "radio://0/80/2M/E7E7E7E701?safelink=0&autoping=0&ackfilter=0",
        "radio://0/80/2M/E7E7E7E701?broadcast=1",
        "radio://0/80/2M/E7E7E7E701?rate_limit=100",
        "radiobroadcast://0/80/2M",
        "radiobroadcast://*/90/2M",
        "udp://127.0.0.1:19850",
        "udp://localhost:19851",
        "udp://[::1]:19852",
        "usb://0",
        "usb://12",
    };
    for (const std::string& s : canonical) {
        SCOPED_TRACE(s);
        const Uri u = parseUri(s);
        EXPECT_EQ(formatUri(u), s);
        EXPECT_EQ(parseUri(formatUri(u)), u);
    }
}

TEST(Uri, CflibDefaultsAndPadding) {
    const Uri a = parseUri("radio://0");
    EXPECT_EQ(a.channel, 2);
    EXPECT_EQ(a.data_rate, DataRate::k2M);
    EXPECT_EQ(a.address, kDefaultAddress);
    EXPECT_EQ(formatUri(a), "radio://0/2/2M/E7E7E7E7E7");

    const Uri b = parseUri("radio://1/80/250K/1");  // cflib left-pads to 10 digits
    EXPECT_EQ(b.address, 0x1ull);
    EXPECT_EQ(formatUri(b), "radio://1/80/250K/0000000001");

    const Uri c = parseUri("radio://0/80/2M/e7e7e7e7e7/");
    EXPECT_EQ(c.address, kDefaultAddress);

    // Flag order in the input does not matter; the canonical order is fixed.
    const Uri d = parseUri("radio://0/80/2M/E7E7E7E701?ackfilter=1&safelink=0");
    EXPECT_FALSE(d.safelink());
    EXPECT_TRUE(d.ackfilter());
    EXPECT_EQ(formatUri(d), "radio://0/80/2M/E7E7E7E701?safelink=0&ackfilter=1");
}

TEST(Uri, SerialAndWildcardDongles) {
    const Uri s = parseUri("radio://e3ea63f0d6/80/2M/E7E7E7E7E7");
    EXPECT_EQ(s.dongle.kind, DongleSelector::Kind::Serial);
    EXPECT_EQ(s.dongle.serial, "E3EA63F0D6");
    EXPECT_EQ(parseUri("radio://*/80/2M/E7E7E7E7E7").dongle.kind, DongleSelector::Kind::Any);
    // Ten or more digits are a serial (cflib: index only below 10 characters).
    EXPECT_EQ(parseUri("radio://1234567890/80/2M").dongle.kind, DongleSelector::Kind::Serial);
}

TEST(Uri, BroadcastSchemeUsesPipeOneAddressWithoutAck) {
    const Uri b = parseUri("radiobroadcast://0/80/2M");
    EXPECT_EQ(b.address, kBroadcastAddress);
    EXPECT_TRUE(b.broadcast());
    EXPECT_FALSE(b.safelink());
    EXPECT_FALSE(b.autoping());
    EXPECT_FALSE(b.radioSettings().ack_enable);
    EXPECT_EQ(broadcastUriFor(parseUri("radio://0/80/2M/E7E7E7E705")), b);

    const Uri f = parseUri("radio://0/80/2M/FFE7E7E7E7?broadcast=1");
    EXPECT_TRUE(f.broadcast());
    EXPECT_FALSE(f.radioSettings().ack_enable);
}

TEST(Uri, UdpHostAndPort) {
    const Uri u = parseUri("udp://127.0.0.1:19850");
    EXPECT_EQ(u.scheme, UriScheme::Udp);
    EXPECT_EQ(u.host, "127.0.0.1");
    EXPECT_EQ(u.port, 19850);
    EXPECT_FALSE(u.isRadio());
    EXPECT_EQ(parseUri("udp://[::1]:2000").host, "::1");
    EXPECT_EQ(parseUri("udp://sim.local").port, kDefaultUdpPort);
}

TEST(Uri, RejectsBadUrisWithAReason) {
    struct Case {
        const char* uri;
        const char* mentions;
    };
    const std::vector<Case> bad = {
        {"radio://0/126/2M/E7E7E7E7E7", "channel 126"},
        {"radio://0/80/3M/E7E7E7E7E7", "data rate '3M'"},
        {"radio://0/80/2m/E7E7E7E7E7", "data rate"},
        {"radio://0/80/2M/E7E7E7E7E7E7", "longer than 5 bytes"},
        {"radio://0/80/2M/XYZ", "not hexadecimal"},
        {"radio://0/80/2M/E7E7E7E7E7/9", "expected radio://"},
        {"radio://0/x/2M/E7E7E7E7E7", "channel 'x'"},
        {"radio:///80/2M", "missing dongle"},
        {"radio://0/80/2M/E7?foo=1", "unknown flag 'foo'"},
        {"radio://0/80/2M/E7?safelink=2", "must be 0 or 1"},
        {"radio://0/80/2M/E7?safelink=0&safelink=1", "given twice"},
        {"radio://0/80/2M/E7?", "empty flag list"},
        {"radio://0/80/2M/E7?rate_limit=0", "rate_limit"},
        {"radio://0-1/80/2M", "neither an index"},
        {"radiobroadcast://0/80", "data rate"},
        {"radiobroadcast://0/80/2M/E7E7E7E7E7", "expected radiobroadcast://"},
        {"radiobroadcast://0/80/2M?safelink=0", "takes no flags"},
        {"udp://127.0.0.1:70000", "port '70000'"},
        {"udp://127.0.0.1:", "empty port"},
        {"udp://", "missing host"},
        {"udp://::1:19850", "brackets"},
        {"usb://a", "usb://<index>"},
        {"tcp://127.0.0.1:2000", "unknown scheme"},
        {"", "unknown scheme"},
    };
    for (const Case& c : bad) {
        SCOPED_TRACE(c.uri);
        EXPECT_THROW(parseUri(c.uri), UriError);
        const UriParseResult r = tryParseUri(c.uri);
        EXPECT_FALSE(r.uri.has_value());
        EXPECT_NE(r.error.find(c.mentions), std::string::npos) << r.error;
        EXPECT_NE(r.error.find(c.uri), std::string::npos) << "error should quote the URI";
    }
}
