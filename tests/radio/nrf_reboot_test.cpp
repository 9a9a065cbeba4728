// The nRF's bootloader commands as cflib's PowerSwitch.reboot_to_fw() sends them (RESET_INIT, then
// RESET to the firmware), over a Safelink link: the reset reaches the platform once, never the
// STM32's CRTP stack, and the link works again after a new handshake.
#include <gtest/gtest.h>

#include "core/crtp/param.hpp"
#include "radio/air/nrf_radio_peer.hpp"
#include "radio/emulated_dongle.hpp"
#include "radio/link.hpp"

using namespace ns::radio;

namespace {

ns::crtp::Packet bootloader(std::initializer_list<uint8_t> bytes) {
    ns::crtp::Packet p;
    p.header = 0xFF;
    for (uint8_t b : bytes) {
        p.data[p.size++] = b;
    }
    return p;
}

struct Rig {
    Rig() {
        peer = std::make_shared<NrfRadioPeer>(
            [this](const ns::crtp::Packet& p, const AirInfo&) { at_vehicle.push_back(p); });
        peer->setResetHandler([this] { ++resets; });
        PeerTuning t;
        t.channel = 80;
        t.address = 0xE7E7E7E701;
        air->addPeer(peer, t);
        dongle = std::make_unique<EmulatedDongle>(air, EmulatedDongleConfig{});
        link = std::make_unique<Link>(*dongle,
                                      LinkConfig::fromUri(parseUri("radio://0/80/2M/E7E7E7E701")));
    }
    void drain() {
        for (int i = 0; i < 20; ++i) {
            link->transferOnce();
        }
    }
    std::shared_ptr<EmulatedAir> air = std::make_shared<EmulatedAir>();
    std::shared_ptr<NrfRadioPeer> peer;
    std::unique_ptr<EmulatedDongle> dongle;
    std::unique_ptr<Link> link;
    std::vector<ns::crtp::Packet> at_vehicle;
    int resets = 0;
};

TEST(NrfReboot, ResetInitThenResetRestartsThePlatformOnce) {
    Rig rig;
    ASSERT_TRUE(rig.link->connect());
    ASSERT_TRUE(rig.peer->safelinkActive());
    rig.link->send(bootloader({0xFE, 0xFF}));
    rig.link->send(bootloader({0xFE, 0xF0, 0x01}));
    rig.drain();
    EXPECT_EQ(rig.resets, 1);
    EXPECT_EQ(rig.peer->resets(), 1u);
    EXPECT_FALSE(rig.peer->safelinkActive());  // the nRF started over
    EXPECT_TRUE(rig.at_vehicle.empty());       // nRF business, not the STM32's
    // The host starts its session over and the link carries CRTP again.
    rig.link->restartSession();
    rig.link->send(ns::crtp::encodeParamReadRequest(3));
    rig.drain();
    EXPECT_TRUE(rig.peer->safelinkActive());
    ASSERT_EQ(rig.at_vehicle.size(), 1u);
    EXPECT_EQ(rig.at_vehicle[0].port(), ns::crtp::Port::Param);
    EXPECT_EQ(rig.resets, 1);
}

TEST(NrfReboot, ResetWithoutResetInitOrOfTheWrongLengthDoesNothing) {
    Rig rig;
    ASSERT_TRUE(rig.link->connect());
    rig.link->send(bootloader({0xFE, 0xF0, 0x01}));  // not armed
    rig.drain();
    EXPECT_EQ(rig.resets, 0);
    rig.link->send(bootloader({0xFE, 0xFF}));
    rig.link->send(bootloader({0xFE, 0xF0}));  // stock wants exactly FF FE F0 <mode>
    rig.drain();
    EXPECT_EQ(rig.resets, 0);
    EXPECT_TRUE(rig.peer->safelinkActive());
    EXPECT_TRUE(rig.at_vehicle.empty());
}

TEST(NrfReboot, ResetInitAnswersWithTheCommandAndTheAddress) {
    Rig rig;
    LinkConfig lc = LinkConfig::fromUri(parseUri("radio://0/80/2M/E7E7E7E701"));
    lc.ackfilter = false;  // the answer is a port-15 channel-3 packet, as cflib's power switch
    lc.safelink = false;
    Link raw(*rig.dongle, lc);
    ASSERT_TRUE(raw.connect());
    raw.send(bootloader({0xFE, 0xFF}));
    std::optional<ns::crtp::Packet> answer;
    for (int i = 0; i < 20 && !answer; ++i) {
        raw.transferOnce();
        while (auto p = raw.tryReceive()) {
            if (p->size >= 2 && p->data[0] == 0xFE) {
                answer = p;
            }
        }
    }
    ASSERT_TRUE(answer);
    EXPECT_EQ(answer->data[1], 0xFF);
    EXPECT_EQ(answer->size, 8);
    EXPECT_EQ(answer->data[2], 0xE7);
    EXPECT_EQ(answer->data[6], 0x01);
}

}  // namespace
