#include "radio/broadcast_link.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "radio/air/nrf_radio_peer.hpp"
#include "radio/emulated_dongle.hpp"

using namespace ns::radio;

namespace {

ns::crtp::Packet tagged(uint8_t tag, std::size_t size) {
    ns::crtp::Packet p;
    p.setHeader(ns::crtp::Port::Localization, 2, ns::crtp::kLinkBitsHost);
    p.size = static_cast<uint8_t>(size);
    p.data.fill(tag);
    return p;
}

struct Swarm {
    explicit Swarm(int n, DongleModel model = DongleModel::CrazyradioPA) {
        for (int i = 0; i < n; ++i) {
            heard.emplace_back();
            auto peer = std::make_shared<NrfRadioPeer>(
                [this, i](const ns::crtp::Packet& p, const AirInfo& info) {
                    EXPECT_TRUE(info.broadcast_pipe);
                    heard[static_cast<std::size_t>(i)].push_back(p.data[0]);
                });
            PeerTuning t;
            t.channel = 80;
            t.address = 0xE7E7E7E700ull + static_cast<uint64_t>(i);
            air->addPeer(peer, t);
            peers.push_back(peer);
        }
        EmulatedDongleConfig c;
        c.model = model;
        dongle = std::make_unique<EmulatedDongle>(air, c);
    }
    std::shared_ptr<EmulatedAir> air = std::make_shared<EmulatedAir>();
    std::vector<std::shared_ptr<NrfRadioPeer>> peers;
    std::vector<std::vector<uint8_t>> heard;
    std::unique_ptr<EmulatedDongle> dongle;
};

}  // namespace

TEST(BroadcastLink, EveryVehicleOnTheChannelGetsEveryRepeatInterleaved) {
    Swarm swarm(3);
    BroadcastLink bc(*swarm.dongle,
                     BroadcastLink::settingsFor(parseUri("radiobroadcast://0/80/2M")));
    ASSERT_TRUE(bc.send(tagged(1, 4), 3));
    ASSERT_TRUE(bc.send(tagged(2, 8), 2));
    EXPECT_EQ(bc.queued(), 5u);
    while (bc.transferOnce()) {
    }
    for (const auto& h : swarm.heard) {
        EXPECT_EQ(h, (std::vector<uint8_t>{1, 2, 1, 2, 1}));
    }
    EXPECT_EQ(bc.stats().packets, 5u);
    EXPECT_EQ(swarm.dongle->stats().ack_frames, 0u);
    EXPECT_EQ(swarm.peers[0]->uplinkDelivered(), 0u);  // nothing came in on the unicast pipe
    EXPECT_EQ(swarm.peers[0]->broadcastsDelivered(), 5u);
}

TEST(BroadcastLink, EqualSizePacketsShareOneUsbTransfer) {
    Swarm swarm(2);
    BroadcastLink bc(*swarm.dongle,
                     BroadcastLink::settingsFor(parseUri("radiobroadcast://0/80/2M")));
    // Packed poses are 1 + 2 x 11 bytes of payload: 24 bytes on air.
    for (uint8_t i = 0; i < 4; ++i) {
        bc.send(tagged(i, 23));
    }
    const auto before = swarm.dongle->stats().bulk_transfers;
    int calls = 0;
    while (bc.transferOnce()) {
        ++calls;
    }
    EXPECT_EQ(calls, 2);
    EXPECT_EQ(swarm.dongle->stats().bulk_transfers - before, 2u);
    EXPECT_EQ(swarm.heard[1], (std::vector<uint8_t>{0, 1, 2, 3}));

    // On a Crazyradio 2.0 in inline mode each packet is its own transfer.
    Swarm cr2(1, DongleModel::Crazyradio2);
    BroadcastLink bc2(*cr2.dongle,
                      BroadcastLink::settingsFor(parseUri("radiobroadcast://0/80/2M")));
    bc2.send(tagged(7, 23));
    bc2.send(tagged(8, 23));
    const auto b2 = cr2.dongle->stats().bulk_transfers;
    while (bc2.transferOnce()) {
    }
    EXPECT_EQ(cr2.dongle->stats().bulk_transfers - b2, 2u);
    EXPECT_EQ(cr2.heard[0], (std::vector<uint8_t>{7, 8}));
}

TEST(BroadcastLink, SendLatestReplacesUnsentCopies) {
    Swarm swarm(1);
    BroadcastLink bc(*swarm.dongle,
                     BroadcastLink::settingsFor(parseUri("radiobroadcast://0/80/2M")));
    bc.sendLatest(tagged(1, 5), 99, 2);
    bc.sendLatest(tagged(2, 5), 99, 2);  // this frame's poses supersede the last frame's
    while (bc.transferOnce()) {
    }
    EXPECT_EQ(swarm.heard[0], (std::vector<uint8_t>{2, 2}));
}

TEST(BroadcastLink, UnpluggedDongleCountsErrors) {
    Swarm swarm(1);
    BroadcastLink bc(*swarm.dongle,
                     BroadcastLink::settingsFor(parseUri("radiobroadcast://0/80/2M")));
    swarm.dongle->setUnplugged(true);
    EXPECT_EQ(bc.sendNow(tagged(1, 3)), DongleError::Disconnected);
    bc.send(tagged(2, 3));
    EXPECT_TRUE(bc.transferOnce());
    EXPECT_EQ(bc.stats().errors, 2u);
    EXPECT_TRUE(swarm.heard[0].empty());
}
