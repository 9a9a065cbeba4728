#include "radio/radio_connection.hpp"

#include <gtest/gtest.h>

#include "radio/air/nrf_radio_peer.hpp"
#include "radio/crazyradio_usb.hpp"
#include "radio/emulated_dongle.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;

namespace {

// A vehicle radio that echoes port 15 channel 0 like the firmware's link service.
struct EchoVehicle {
    EchoVehicle(EmulatedAir& air, uint64_t address) {
        peer = std::make_shared<NrfRadioPeer>([this](const ns::crtp::Packet& p, const AirInfo&) {
            if (p.is(ns::crtp::Port::Link, 0)) {
                ns::crtp::Packet echo = p;
                echo.setLinkBits(ns::crtp::kLinkBitsVehicle);
                peer->pushDownlink(echo);
            }
        });
        PeerTuning t;
        t.channel = 80;
        t.address = address;
        air.addPeer(peer, t);
    }
    std::shared_ptr<NrfRadioPeer> peer;
};

ns::crtp::Packet echoRequest(uint8_t value) {
    ns::crtp::Packet p;
    p.setHeader(ns::crtp::Port::Link, 0, ns::crtp::kLinkBitsHost);
    p.size = 1;
    p.data[0] = value;
    return p;
}

}  // namespace

TEST(RadioConnection, EchoRoundTripThroughTheEmulatedDongle) {
    auto air = std::make_shared<EmulatedAir>();
    EchoVehicle vehicle(*air, 0xE7E7E7E701);
    FixedDongleProvider radios(std::make_shared<EmulatedDongle>(air));
    auto conn = openConnection("radio://0/80/2M/E7E7E7E701", &radios);
    auto* rc = dynamic_cast<RadioConnection*>(conn.get());
    ASSERT_NE(rc, nullptr);
    ASSERT_TRUE(rc->waitConnected(1000ms));
    EXPECT_TRUE(rc->link().safelinkActive());
    for (uint8_t i = 0; i < 20; ++i) {
        ASSERT_TRUE(conn->send(echoRequest(i)));
        const auto back = conn->receive(1000ms);
        ASSERT_TRUE(back.has_value());
        EXPECT_TRUE(back->is(ns::crtp::Port::Link, 0));
        EXPECT_EQ(back->data[0], i);
    }
    EXPECT_EQ(conn->uri(), "radio://0/80/2M/E7E7E7E701");
}

TEST(RadioConnection, IdleLinkBacksOffInsteadOfSpinning) {
    auto air = std::make_shared<EmulatedAir>();
    EchoVehicle vehicle(*air, 0xE7E7E7E7E7);
    FixedDongleProvider radios(std::make_shared<EmulatedDongle>(air));
    RadioConnectionOptions o;
    o.idle_poll_interval = 20ms;
    auto conn = openConnection("radio://0/80/2M/E7E7E7E7E7", &radios, o);
    auto* rc = dynamic_cast<RadioConnection*>(conn.get());
    ASSERT_TRUE(rc->waitConnected(1000ms));
    std::this_thread::sleep_for(50ms);
    const auto t0 = conn->stats().transfers;
    std::this_thread::sleep_for(200ms);
    const auto n = conn->stats().transfers - t0;
    EXPECT_GE(n, 3u);   // still polling
    EXPECT_LE(n, 25u);  // ~10 at 20 ms, not thousands
    // Traffic wakes it at once.
    conn->send(echoRequest(5));
    EXPECT_TRUE(conn->receive(200ms).has_value());
}

TEST(RadioConnection, BroadcastUriSendsWithoutAck) {
    auto air = std::make_shared<EmulatedAir>();
    EchoVehicle a(*air, 0xE7E7E7E701);
    EchoVehicle b(*air, 0xE7E7E7E702);
    auto dongle = std::make_shared<EmulatedDongle>(air);
    FixedDongleProvider radios(dongle);
    auto conn = openConnection("radiobroadcast://0/80/2M", &radios);
    auto* rc = dynamic_cast<RadioConnection*>(conn.get());
    ASSERT_TRUE(rc->waitConnected(500ms));
    ns::crtp::Packet p;
    p.setHeader(ns::crtp::Port::Localization, 2, ns::crtp::kLinkBitsHost);
    p.size = 1;
    ASSERT_TRUE(conn->send(p));
    for (int i = 0; i < 100 && a.peer->broadcastsDelivered() == 0; ++i) {
        std::this_thread::sleep_for(2ms);
    }
    EXPECT_EQ(a.peer->broadcastsDelivered(), 1u);
    EXPECT_EQ(b.peer->broadcastsDelivered(), 1u);
    EXPECT_EQ(dongle->stats().ack_frames, 0u);
}

TEST(RadioConnection, OpenConnectionRejectsWithReadableErrors) {
    EXPECT_THROW(openConnection("radio://0/200/2M"), UriError);
    EXPECT_THROW(openConnection("usb://0"), TransportError);
    EXPECT_THROW(openConnection("radio://0/80/2M/*"), TransportError);
    if (CrazyradioUsb::enumerate().empty()) {
        EXPECT_THROW(openConnection("radio://0/80/2M/E7E7E7E7E7"), CrazyradioError);
    }
    auto udp = openConnection("udp://127.0.0.1:19999");
    EXPECT_NE(dynamic_cast<UdpConnection*>(udp.get()), nullptr);
}
