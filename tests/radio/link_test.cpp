#include "radio/link.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "radio/air/nrf_radio_peer.hpp"
#include "radio/emulated_dongle.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;

namespace {

constexpr uint64_t kAddr = 0xE7E7E7E701;

ns::crtp::Packet numbered(uint16_t n, ns::crtp::Port port = ns::crtp::Port::Param) {
    ns::crtp::Packet p;
    p.setHeader(port, 1, ns::crtp::kLinkBitsHost);
    p.size = 2;
    p.data[0] = static_cast<uint8_t>(n & 0xFF);
    p.data[1] = static_cast<uint8_t>(n >> 8);
    return p;
}

uint16_t numberOf(const ns::crtp::Packet& p) {
    return static_cast<uint16_t>(p.data[0] | p.data[1] << 8);
}

struct Rig {
    explicit Rig(double up_loss = 0.0, double down_loss = 0.0, bool safelink = true,
                 uint8_t arc = 3, uint64_t seed = 7) {
        peer = std::make_shared<NrfRadioPeer>(
            [this](const ns::crtp::Packet& p, const AirInfo&) { at_vehicle.push_back(p); });
        PeerTuning t;
        t.channel = 80;
        t.address = kAddr;
        peer_id = air->addPeer(peer, t);
        EmulatedDongleConfig c;
        c.seed = seed;
        c.uplink_loss = up_loss;
        c.downlink_loss = down_loss;
        dongle = std::make_unique<EmulatedDongle>(air, c);
        LinkConfig lc = LinkConfig::fromUri(parseUri("radio://0/80/2M/E7E7E7E701"));
        lc.safelink = safelink;
        lc.radio.arc = arc;
        link = std::make_unique<Link>(*dongle, lc);
    }
    // Pump until the vehicle has n packets and the link has nothing left, or the budget is spent.
    void pump(int max_transfers) {
        for (int i = 0; i < max_transfers; ++i) {
            link->transferOnce();
        }
    }
    std::shared_ptr<EmulatedAir> air = std::make_shared<EmulatedAir>();
    std::shared_ptr<NrfRadioPeer> peer;
    EmulatedAir::PeerId peer_id = 0;
    std::unique_ptr<EmulatedDongle> dongle;
    std::unique_ptr<Link> link;
    std::vector<ns::crtp::Packet> at_vehicle;
};

std::vector<uint16_t> drain(Link& link) {
    std::vector<uint16_t> out;
    while (auto p = link.tryReceive()) {
        out.push_back(numberOf(*p));
    }
    return out;
}

}  // namespace

TEST(Link, SafelinkHandshakeEnablesBothEnds) {
    Rig rig;
    EXPECT_EQ(rig.link->state(), LinkState::Disconnected);
    ASSERT_TRUE(rig.link->connect());
    EXPECT_EQ(rig.link->state(), LinkState::Connected);
    EXPECT_TRUE(rig.link->safelinkActive());
    EXPECT_TRUE(rig.peer->safelinkActive());
}

TEST(Link, SafelinkRemovesDuplicatesOfRetransmittedPackets) {
    // ARC 0 and heavy ack loss: the link itself must resend, and the vehicle sees copies.
    Rig rig(0.0, 0.4, true, 0);
    ASSERT_TRUE(rig.link->connect());
    const int n = 200;
    for (int i = 0; i < n; ++i) {
        ASSERT_TRUE(rig.link->send(numbered(static_cast<uint16_t>(i))));
        while (rig.link->hasPending()) {
            rig.link->transferOnce();
        }
    }
    EXPECT_GT(rig.peer->uplinkDuplicates(), 20u);                  // copies did arrive on air...
    ASSERT_EQ(rig.at_vehicle.size(), static_cast<std::size_t>(n));  // ...but were delivered once
    for (int i = 0; i < n; ++i) {
        EXPECT_EQ(numberOf(rig.at_vehicle[static_cast<std::size_t>(i)]), i);
    }
}

TEST(Link, WithoutSafelinkLostAcksDuplicateUplinkPackets) {
    Rig rig(0.0, 0.4, false, 0);
    ASSERT_TRUE(rig.link->connect());
    for (int i = 0; i < 200; ++i) {
        rig.link->send(numbered(static_cast<uint16_t>(i)));
        while (rig.link->hasPending()) {
            rig.link->transferOnce();
        }
    }
    EXPECT_GT(rig.at_vehicle.size(), 220u);  // this is why Safelink exists
}

TEST(Link, SurvivesTenPercentLossBothDirectionsWithEveryPacketOnceAndInOrder) {
    Rig rig(0.1, 0.1, true, 3, 11);
    std::vector<LinkState> states;
    rig.link->setStateHandler([&](LinkState s, const std::string&) { states.push_back(s); });
    ASSERT_TRUE(rig.link->connect());
    const int n = 300;
    int next_down = 0;
    std::vector<uint16_t> down;
    for (int i = 0; i < n; ++i) {
        rig.link->send(numbered(static_cast<uint16_t>(i)));
        if (rig.peer->pushDownlink(
                numbered(static_cast<uint16_t>(next_down), ns::crtp::Port::Log))) {
            ++next_down;
        }
        rig.link->transferOnce();
        for (uint16_t d : drain(*rig.link)) {
            down.push_back(d);
        }
    }
    rig.pump(2000);  // flush both directions with polls
    for (uint16_t d : drain(*rig.link)) {
        down.push_back(d);
    }
    ASSERT_EQ(rig.at_vehicle.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        EXPECT_EQ(numberOf(rig.at_vehicle[static_cast<std::size_t>(i)]), i);
    }
    ASSERT_EQ(down.size(), static_cast<std::size_t>(next_down));
    EXPECT_GT(next_down, 250);
    for (std::size_t i = 0; i < down.size(); ++i) {
        EXPECT_EQ(down[i], i);
    }
    EXPECT_EQ(rig.link->state(), LinkState::Connected);
    ASSERT_EQ(states.size(), 2u);  // connecting, connected; never lost
    EXPECT_EQ(states[1], LinkState::Connected);
    const LinkStats s = rig.link->stats();
    EXPECT_GT(s.radio_retries, 0u);
    EXPECT_GT(s.packet_loss, 0.05);
    EXPECT_LT(s.packet_loss, 0.35);
}

TEST(Link, DownlinkPacketsArriveThroughPollsAndNullsAreFiltered) {
    Rig rig;
    ASSERT_TRUE(rig.link->connect());
    for (int i = 0; i < 5; ++i) {
        rig.peer->pushDownlink(numbered(static_cast<uint16_t>(100 + i), ns::crtp::Port::Console));
    }
    for (int i = 0; i < 20; ++i) {
        const auto r = rig.link->transferOnce();
        EXPECT_TRUE(r.poll);
        EXPECT_TRUE(r.acked);
    }
    const auto got = drain(*rig.link);
    ASSERT_EQ(got, (std::vector<uint16_t>{100, 101, 102, 103, 104}));
    const LinkStats s = rig.link->stats();
    EXPECT_EQ(s.polls, 20u);
    EXPECT_GE(s.empty_acks, 15u);
    EXPECT_EQ(s.packets_received, 5u);

    // Link bits are stripped before delivery: clients never see Safelink state.
    rig.peer->pushDownlink(numbered(7, ns::crtp::Port::Console));
    rig.pump(3);
    auto p = rig.link->receive(10ms);
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->linkBits(), 0);
}

TEST(Link, ReceiveHandlerGetsPackets) {
    Rig rig;
    std::vector<uint16_t> got;
    rig.link->setReceiveHandler([&](const ns::crtp::Packet& p) { got.push_back(numberOf(p)); });
    rig.link->connect();
    rig.peer->pushDownlink(numbered(9, ns::crtp::Port::Log));
    rig.pump(3);
    EXPECT_EQ(got, std::vector<uint16_t>{9});
    EXPECT_FALSE(rig.link->tryReceive().has_value());
}

TEST(Link, EmergencyPacketsGoFirst) {
    Rig rig;
    ASSERT_TRUE(rig.link->connect());
    rig.link->send(numbered(1), Priority::Low);
    rig.link->send(numbered(2), Priority::Normal);
    rig.link->send(numbered(3), Priority::Emergency);
    rig.link->send(numbered(4), Priority::High);
    rig.link->send(numbered(5), Priority::Normal);
    rig.pump(5);
    ASSERT_EQ(rig.at_vehicle.size(), 5u);
    EXPECT_EQ(numberOf(rig.at_vehicle[0]), 3);
    EXPECT_EQ(numberOf(rig.at_vehicle[1]), 4);
    EXPECT_EQ(numberOf(rig.at_vehicle[2]), 2);
    EXPECT_EQ(numberOf(rig.at_vehicle[3]), 5);
    EXPECT_EQ(numberOf(rig.at_vehicle[4]), 1);
}

TEST(Link, SendLatestReplacesAStaleQueuedPacket) {
    Rig rig;
    ASSERT_TRUE(rig.link->connect());
    rig.link->sendLatest(numbered(1), 42);
    rig.link->send(numbered(2));
    rig.link->sendLatest(numbered(3), 42);  // supersedes 1 in its place
    EXPECT_EQ(rig.link->queued(), 2u);
    rig.pump(2);
    ASSERT_EQ(rig.at_vehicle.size(), 2u);
    EXPECT_EQ(numberOf(rig.at_vehicle[0]), 3);
    EXPECT_EQ(numberOf(rig.at_vehicle[1]), 2);
}

TEST(Link, QueueIsBounded) {
    Rig rig;
    LinkConfig c = rig.link->config();
    c.queue_capacity = 4;
    Link small(*rig.dongle, c);
    for (int i = 0; i < 4; ++i) {
        EXPECT_TRUE(small.send(numbered(static_cast<uint16_t>(i))));
    }
    EXPECT_FALSE(small.send(numbered(9)));
    EXPECT_TRUE(small.send(numbered(9), Priority::Emergency));
    EXPECT_EQ(small.stats().queue_rejected, 1u);
}

TEST(Link, QualityFallsAsLossGrows) {
    std::vector<double> quality;
    std::vector<double> loss;
    for (double p : {0.0, 0.1, 0.25, 0.4, 0.6}) {
        Rig rig(p, p, true, 3, 5);
        rig.link->connect();
        rig.pump(400);
        const LinkStats s = rig.link->stats();
        quality.push_back(s.link_quality_pct);
        loss.push_back(s.packet_loss);
    }
    EXPECT_DOUBLE_EQ(quality[0], 100.0);
    EXPECT_DOUBLE_EQ(loss[0], 0.0);
    for (std::size_t i = 1; i < quality.size(); ++i) {
        EXPECT_LT(quality[i], quality[i - 1]) << "at step " << i;
        EXPECT_GT(loss[i], loss[i - 1]) << "at step " << i;
    }
    // Per-attempt success is (1-p)^2; the estimate should be close at p = 0.25.
    EXPECT_NEAR(loss[2], 1.0 - 0.75 * 0.75, 0.08);
}

TEST(Link, LatencyIsQueueToAckOnTheDongleClock) {
    Rig rig;
    ASSERT_TRUE(rig.link->connect());
    rig.link->send(numbered(1));
    rig.link->transferOnce();
    const double lat = rig.link->stats().latency_s;
    // One PA transfer: bulk OUT + IN (300 us) + 2M exchange of a 3-byte packet and empty ack.
    EXPECT_GT(lat, 0.0005);
    EXPECT_LT(lat, 0.0010);
}

TEST(Link, LinkLostAfterConsecutiveFailuresAndRecovers) {
    Rig rig;
    std::vector<std::pair<LinkState, std::string>> changes;
    rig.link->setStateHandler(
        [&](LinkState s, const std::string& why) { changes.emplace_back(s, why); });
    ASSERT_TRUE(rig.link->connect());
    PeerTuning gone;
    gone.channel = 80;
    gone.address = kAddr;
    gone.uplink_loss = 1.0;
    rig.air->retune(rig.peer_id, gone);
    const unsigned limit = rig.link->config().lost_after_failures;
    for (unsigned i = 0; i + 1 < limit; ++i) {
        rig.link->transferOnce();
    }
    EXPECT_EQ(rig.link->state(), LinkState::Connected);
    rig.link->transferOnce();
    EXPECT_EQ(rig.link->state(), LinkState::Lost);
    ASSERT_EQ(changes.back().first, LinkState::Lost);
    EXPECT_NE(changes.back().second.find("consecutive"), std::string::npos);
    EXPECT_EQ(rig.link->stats().consecutive_failures, limit);

    // Queued packets wait; when the vehicle is back Safelink is renegotiated and they go out.
    rig.link->send(numbered(77));
    gone.uplink_loss = 0.0;
    rig.air->retune(rig.peer_id, gone);
    rig.pump(5);
    EXPECT_EQ(rig.link->state(), LinkState::Connected);
    EXPECT_TRUE(rig.link->safelinkActive());
    ASSERT_FALSE(rig.at_vehicle.empty());
    EXPECT_EQ(numberOf(rig.at_vehicle.back()), 77);
}

TEST(Link, SilenceTimeoutDetectsLossOnASlowlyPolledLink) {
    Rig rig;
    LinkConfig c = rig.link->config();
    c.lost_after_silence = 500ms;
    Link link(*rig.dongle, c);
    ASSERT_TRUE(link.connect());
    PeerTuning gone;
    gone.channel = 80;
    gone.address = kAddr;
    gone.uplink_loss = 1.0;
    rig.air->retune(rig.peer_id, gone);
    link.transferOnce();
    EXPECT_EQ(link.state(), LinkState::Connected);
    rig.dongle->advance(600ms);  // a scheduler that polls this vehicle rarely
    link.transferOnce();
    EXPECT_EQ(link.state(), LinkState::Lost);
    EXPECT_NE(link.lastReason().find("no ack"), std::string::npos);
}

TEST(Link, UnpluggedDongleReportsLostImmediately) {
    Rig rig;
    ASSERT_TRUE(rig.link->connect());
    rig.link->send(numbered(5));
    rig.dongle->setUnplugged(true);
    const auto r = rig.link->transferOnce();
    EXPECT_EQ(r.error, DongleError::Disconnected);
    EXPECT_EQ(rig.link->state(), LinkState::Lost);
    EXPECT_EQ(rig.link->lastReason(), "dongle disconnected");
    EXPECT_TRUE(rig.link->hasPending());
    rig.dongle->setUnplugged(false);
    rig.pump(4);
    EXPECT_EQ(rig.link->state(), LinkState::Connected);
    ASSERT_EQ(rig.at_vehicle.size(), 1u);
    EXPECT_EQ(numberOf(rig.at_vehicle[0]), 5);
}

TEST(Link, ConnectFailsWithoutVehicle) {
    auto air = std::make_shared<EmulatedAir>();
    EmulatedDongle dongle(air);
    Link link(dongle, LinkConfig::fromUri(parseUri("radio://0/80/2M/E7E7E7E7E7")));
    EXPECT_FALSE(link.connect());
    EXPECT_EQ(link.state(), LinkState::Connecting);
    EXPECT_EQ(link.stats().failed, link.config().safelink_attempts);
}

TEST(Link, WithoutAutopingAnIdleLinkSendsNothing) {
    Rig rig;
    LinkConfig c = rig.link->config();
    c.autoping = false;
    c.safelink = false;
    Link quiet(*rig.dongle, c);
    EXPECT_FALSE(quiet.transferOnce().sent);
    quiet.send(numbered(1));
    EXPECT_TRUE(quiet.transferOnce().delivered);
    EXPECT_FALSE(quiet.transferOnce().sent);
}

TEST(Link, FallsBackWithoutSafelinkWhenTheVehicleDoesNotEcho) {
    // An old radio firmware: acks everything, never echoes FF 05 01.
    struct PlainPeer : EmulatedRadioPeer {
        std::optional<AirPacket> onAirPacket(const AirPacket& p, const AirInfo&) override {
            heard.push_back(p);
            return AirPacket{};
        }
        std::vector<AirPacket> heard;
    };
    auto air = std::make_shared<EmulatedAir>();
    auto peer = std::make_shared<PlainPeer>();
    PeerTuning t;
    t.address = kAddr;
    air->addPeer(peer, t);
    EmulatedDongle dongle(air);
    Link link(dongle, LinkConfig::fromUri(parseUri("radio://0/80/2M/E7E7E7E701")));
    ASSERT_TRUE(link.connect());
    EXPECT_FALSE(link.safelinkActive());
    link.send(numbered(3));
    link.transferOnce();
    ASSERT_EQ(peer->heard.size(), 2u);
    EXPECT_EQ(peer->heard[0].size, 3);  // the handshake
    // Without Safelink the header goes out as encoded (cflib's 0x0C link bits).
    EXPECT_EQ(peer->heard[1].bytes[0], numbered(3).header);
}
