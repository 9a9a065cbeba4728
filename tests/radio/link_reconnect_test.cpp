// After a reconnect a Link must not fly stale setpoints: the setpoint that was in flight (or
// queued) when the vehicle went away is dropped, while requests (param, log) still go out.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/crtp/param.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "radio/air/nrf_radio_peer.hpp"
#include "radio/emulated_dongle.hpp"
#include "radio/link.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;

namespace {

constexpr uint64_t kAddr = 0xE7E7E7E701;

struct Rig {
    explicit Rig(bool safelink) {
        peer = std::make_shared<NrfRadioPeer>(
            [this](const ns::crtp::Packet& p, const AirInfo&) { at_vehicle.push_back(p); });
        tuning.channel = 80;
        tuning.address = kAddr;
        peer_id = air->addPeer(peer, tuning);
        dongle = std::make_unique<EmulatedDongle>(air, EmulatedDongleConfig{});
        LinkConfig lc = LinkConfig::fromUri(parseUri("radio://0/80/2M/E7E7E7E701"));
        lc.safelink = safelink;
        lc.lost_after_failures = 5;
        link = std::make_unique<Link>(*dongle, lc);
    }
    void vehicleGone(bool gone) {
        tuning.uplink_loss = gone ? 1.0 : 0.0;
        air->retune(peer_id, tuning);
    }
    int count(ns::crtp::Port port) const {
        return static_cast<int>(std::count_if(at_vehicle.begin(), at_vehicle.end(),
                                              [&](const auto& p) { return p.port() == port; }));
    }
    std::shared_ptr<EmulatedAir> air = std::make_shared<EmulatedAir>();
    std::shared_ptr<NrfRadioPeer> peer;
    PeerTuning tuning;
    EmulatedAir::PeerId peer_id = 0;
    std::unique_ptr<EmulatedDongle> dongle;
    std::unique_ptr<Link> link;
    std::vector<ns::crtp::Packet> at_vehicle;
};

void loseAndReturn(Rig& rig) {
    ASSERT_TRUE(rig.link->connect());
    rig.vehicleGone(true);
    // The setpoint goes first (higher priority) and fails: it is the one in flight.
    rig.link->send(ns::crtp::encodePositionSetpoint({0.0f, 0.0f, 1.0f, 0.0f}), Priority::High);
    rig.link->send(ns::crtp::encodeParamReadRequest(3));
    for (int i = 0; i < 10 && rig.link->state() != LinkState::Lost; ++i) {
        rig.link->transferOnce();
    }
    ASSERT_EQ(rig.link->state(), LinkState::Lost);
    rig.dongle->advance(300ms);  // the vehicle stays away longer than a setpoint period
    rig.at_vehicle.clear();
    rig.vehicleGone(false);
    for (int i = 0; i < 6; ++i) {
        rig.link->transferOnce();
    }
    ASSERT_EQ(rig.link->state(), LinkState::Connected);
}

}  // namespace

TEST(LinkReconnect, StaleSetpointInFlightIsDroppedRequestsSurviveWithSafelink) {
    Rig rig(true);
    loseAndReturn(rig);
    EXPECT_TRUE(rig.link->safelinkActive());
    EXPECT_EQ(rig.count(ns::crtp::Port::SetpointGeneric), 0);
    EXPECT_EQ(rig.count(ns::crtp::Port::Param), 1);
    EXPECT_EQ(rig.link->stats().stale_setpoints_dropped, 1u);
    // A fresh setpoint after the reconnect goes out as usual.
    rig.link->send(ns::crtp::encodePositionSetpoint({0.0f, 0.0f, 0.5f, 0.0f}), Priority::High);
    rig.link->transferOnce();
    EXPECT_EQ(rig.count(ns::crtp::Port::SetpointGeneric), 1);
}

TEST(LinkReconnect, StaleQueuedSetpointIsDroppedWithoutSafelink) {
    Rig rig(false);
    loseAndReturn(rig);
    EXPECT_EQ(rig.count(ns::crtp::Port::SetpointGeneric), 0);
    EXPECT_EQ(rig.count(ns::crtp::Port::Param), 1);
    EXPECT_EQ(rig.link->stats().stale_setpoints_dropped, 1u);
}

TEST(LinkReconnect, NotifySetpointStopIsARequestAndSurvives) {
    Rig rig(true);
    ASSERT_TRUE(rig.link->connect());
    rig.vehicleGone(true);
    rig.link->send(ns::crtp::encodeNotifySetpointStop(), Priority::High);
    for (int i = 0; i < 10 && rig.link->state() != LinkState::Lost; ++i) {
        rig.link->transferOnce();
    }
    ASSERT_EQ(rig.link->state(), LinkState::Lost);
    rig.dongle->advance(300ms);
    rig.at_vehicle.clear();
    rig.vehicleGone(false);
    for (int i = 0; i < 4; ++i) {
        rig.link->transferOnce();
    }
    ASSERT_EQ(rig.count(ns::crtp::Port::SetpointGeneric), 1);
    const auto it = std::find_if(rig.at_vehicle.begin(), rig.at_vehicle.end(), [](const auto& p) {
        return p.port() == ns::crtp::Port::SetpointGeneric;
    });
    EXPECT_TRUE(ns::crtp::decodeNotifySetpointStop(*it));
    EXPECT_EQ(rig.link->stats().stale_setpoints_dropped, 0u);
}
