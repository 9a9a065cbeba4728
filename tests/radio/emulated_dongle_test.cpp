#include "radio/emulated_dongle.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

using namespace ns::radio;
using namespace std::chrono_literals;
using airtime::Nanos;

namespace {

// Records what it hears and answers with a fixed ack payload.
class RecordingPeer : public EmulatedRadioPeer {
public:
    explicit RecordingPeer(std::optional<AirPacket> ack = AirPacket{}) : ack_(ack) {}
    std::optional<AirPacket> onAirPacket(const AirPacket& p, const AirInfo& info) override {
        std::lock_guard lock(m);
        heard.push_back(p);
        infos.push_back(info);
        return ack_;
    }
    std::size_t count() const {
        std::lock_guard lock(m);
        return heard.size();
    }
    mutable std::mutex m;
    std::vector<AirPacket> heard;
    std::vector<AirInfo> infos;

private:
    std::optional<AirPacket> ack_;
};

AirPacket bytes(std::initializer_list<uint8_t> b) {
    return *AirPacket::fromBytes(std::vector<uint8_t>(b));
}

AirPacket filled(std::size_t n, uint8_t value) {
    return *AirPacket::fromBytes(std::vector<uint8_t>(n, value));
}

RadioSettings on(uint8_t channel, uint64_t address, DataRate rate = DataRate::k2M) {
    RadioSettings s;
    s.channel = channel;
    s.address = address;
    s.data_rate = rate;
    return s;
}

PeerTuning tuned(uint8_t channel, uint64_t address, DataRate rate = DataRate::k2M) {
    PeerTuning t;
    t.channel = channel;
    t.address = address;
    t.data_rate = rate;
    return t;
}

EmulatedDongleConfig instantUsb() {
    EmulatedDongleConfig c;
    c.usb = UsbTiming::instant();
    return c;
}

}  // namespace

TEST(EmulatedDongle, PacketReachesOnlyThePeerOnItsChannelRateAndAddress) {
    auto air = std::make_shared<EmulatedAir>();
    auto target = std::make_shared<RecordingPeer>(bytes({0x55, 0x01, 0x02}));
    auto other_address = std::make_shared<RecordingPeer>();
    auto other_channel = std::make_shared<RecordingPeer>();
    auto other_rate = std::make_shared<RecordingPeer>();
    air->addPeer(target, tuned(80, 0xE7E7E7E701));
    air->addPeer(other_address, tuned(80, 0xE7E7E7E702));
    air->addPeer(other_channel, tuned(81, 0xE7E7E7E701));
    air->addPeer(other_rate, tuned(80, 0xE7E7E7E701, DataRate::k1M));
    EmulatedDongle dongle(air, instantUsb());

    const SendResult r = dongle.transfer(on(80, 0xE7E7E7E701), bytes({0x30, 0xAA}));
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r.acked);
    EXPECT_EQ(r.retries, 0);
    EXPECT_EQ(r.status & 0x01, 1);
    EXPECT_EQ(r.ack, bytes({0x55, 0x01, 0x02}));
    ASSERT_EQ(target->count(), 1u);
    EXPECT_EQ(target->heard[0], bytes({0x30, 0xAA}));
    EXPECT_FALSE(target->infos[0].broadcast_pipe);
    EXPECT_EQ(other_address->count(), 0u);
    EXPECT_EQ(other_channel->count(), 0u);
    EXPECT_EQ(other_rate->count(), 0u);

    // Nobody at this address: no ack, ARC retransmissions spent.
    const SendResult none = dongle.transfer(on(80, 0xE7E7E7E7AA), bytes({0x30}));
    ASSERT_TRUE(none.ok());
    EXPECT_FALSE(none.acked);
    EXPECT_EQ(none.retries, 3);
    EXPECT_EQ(none.status, 0);
}

TEST(EmulatedDongle, LostUplinkIsRetriedUpToArcThenReportedFailed) {
    auto air = std::make_shared<EmulatedAir>();
    auto peer = std::make_shared<RecordingPeer>();
    PeerTuning t = tuned(80, kDefaultAddress);
    t.uplink_loss = 1.0;
    const auto id = air->addPeer(peer, t);
    EmulatedDongle dongle(air, instantUsb());
    RadioSettings s = on(80, kDefaultAddress);
    s.arc = 5;
    const SendResult r = dongle.transfer(s, bytes({0xFF}));
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r.acked);
    EXPECT_EQ(r.retries, 5);
    EXPECT_EQ(peer->count(), 0u);
    EXPECT_EQ(dongle.stats().uplink_frames, 6u);  // first try + ARC retransmissions
    EXPECT_EQ(dongle.stats().failed_sends, 1u);

    // Lost acks: the peer hears every retransmission (no ESB duplicate filter on the nRF51).
    t.uplink_loss = 0.0;
    t.downlink_loss = 1.0;
    air->retune(id, t);
    const SendResult r2 = dongle.transfer(s, bytes({0xFF}));
    EXPECT_FALSE(r2.acked);
    ASSERT_EQ(peer->count(), 6u);
    for (unsigned i = 0; i < 6; ++i) {
        EXPECT_EQ(peer->infos[i].attempt, i);
    }
}

TEST(EmulatedDongle, RetryCountsFollowTheLossProbability) {
    auto air = std::make_shared<EmulatedAir>();
    air->addPeer(std::make_shared<RecordingPeer>(), tuned(80, kDefaultAddress));
    EmulatedDongleConfig c = instantUsb();
    c.downlink_loss = 0.5;
    c.seed = 42;
    EmulatedDongle dongle(air, c);
    const int n = 4000;
    int acked = 0;
    double retries = 0;
    for (int i = 0; i < n; ++i) {
        const SendResult r = dongle.transfer(on(80, kDefaultAddress), bytes({0xFF}));
        if (r.acked) {
            ++acked;
            retries += r.retries;
        }
    }
    // Per-attempt success 1/2, four attempts: P(fail) = 1/16, E[retries | acked] = 0.6875/0.9375.
    EXPECT_NEAR(1.0 - static_cast<double>(acked) / n, 1.0 / 16.0, 0.015);
    EXPECT_NEAR(retries / acked, 0.6875 / 0.9375, 0.05);
}

TEST(EmulatedDongle, BroadcastReachesEveryListenerOnTheChannelWithoutAck) {
    auto air = std::make_shared<EmulatedAir>();
    auto a = std::make_shared<RecordingPeer>();
    auto b = std::make_shared<RecordingPeer>();
    auto deaf = std::make_shared<RecordingPeer>();
    auto elsewhere = std::make_shared<RecordingPeer>();
    air->addPeer(a, tuned(80, 0xE7E7E7E701));
    air->addPeer(b, tuned(80, 0xE7E7E7E702));
    PeerTuning no_bc = tuned(80, 0xE7E7E7E703);
    no_bc.listen_broadcast = false;
    air->addPeer(deaf, no_bc);
    air->addPeer(elsewhere, tuned(90, 0xE7E7E7E704));
    EmulatedDongle dongle(air, instantUsb());

    ASSERT_EQ(dongle.broadcast(on(80, kBroadcastAddress), bytes({0x61, 1, 2, 3})),
              DongleError::None);
    ASSERT_EQ(a->count(), 1u);
    ASSERT_EQ(b->count(), 1u);
    EXPECT_TRUE(a->infos[0].broadcast_pipe);
    EXPECT_FALSE(a->infos[0].ack_requested);
    EXPECT_EQ(deaf->count(), 0u);
    EXPECT_EQ(elsewhere->count(), 0u);
    EXPECT_EQ(dongle.stats().ack_frames, 0u);
    EXPECT_FALSE(dongle.settings().ack_enable);

    // Double broadcast: two equal 20-byte packets in one USB transfer, both on air.
    const auto before = dongle.stats().bulk_transfers;
    ASSERT_EQ(dongle.broadcastPair(on(80, kBroadcastAddress), filled(20, 0x61), filled(20, 0x62)),
              DongleError::None);
    EXPECT_EQ(dongle.stats().bulk_transfers, before + 1);
    ASSERT_EQ(a->count(), 3u);
    EXPECT_EQ(a->heard[1], filled(20, 0x61));
    EXPECT_EQ(a->heard[2], filled(20, 0x62));
    // Short packets would merge into one air packet on the dongle, so they go separately.
    ASSERT_EQ(dongle.broadcastPair(on(80, kBroadcastAddress), filled(10, 1), filled(10, 2)),
              DongleError::None);
    EXPECT_EQ(dongle.stats().bulk_transfers, before + 3);
    EXPECT_EQ(b->heard.back(), filled(10, 2));
}

TEST(EmulatedDongle, ClockAdvancesByHandComputedAirTimeAt2M) {
    auto air = std::make_shared<EmulatedAir>();
    auto peer = std::make_shared<RecordingPeer>(filled(32, 0x11));
    const auto id = air->addPeer(peer, tuned(80, kDefaultAddress));
    EmulatedDongle dongle(air, instantUsb());
    dongle.apply(on(80, kDefaultAddress));

    // 32-byte packet, 32-byte ack, first try: 130 + 164.5 + 130 + 164.5 us.
    Nanos t0 = dongle.now();
    ASSERT_TRUE(dongle.send(filled(32, 0x22)).acked);
    EXPECT_EQ(dongle.now() - t0, Nanos(589'000));

    // Unanswered with ARC 3 and ARD 500 us: 130 + 4 * (164.5 + 500) us.
    PeerTuning t = tuned(80, kDefaultAddress);
    t.uplink_loss = 1.0;
    air->retune(id, t);
    t0 = dongle.now();
    EXPECT_FALSE(dongle.send(filled(32, 0x22)).acked);
    EXPECT_EQ(dongle.now() - t0, Nanos(2'788'000));

    // Broadcast of 32 bytes: settle + one frame, no ack window.
    t0 = dongle.now();
    dongle.broadcast(on(80, kBroadcastAddress), filled(32, 0x33));
    EXPECT_EQ(dongle.now() - t0, Nanos(294'500));
    EXPECT_EQ(dongle.stats().air_time, Nanos(589'000 + 2'788'000 + 294'500));

    // Host idle time only passes when told.
    dongle.advance(1ms);
    EXPECT_EQ(dongle.now() - t0, Nanos(1'294'500));
}

TEST(EmulatedDongle, UsbCostAndSettingsCache) {
    auto air = std::make_shared<EmulatedAir>();
    air->addPeer(std::make_shared<RecordingPeer>(), tuned(80, kDefaultAddress));
    EmulatedDongleConfig c;
    c.usb = UsbTiming{1ms, 100us, 100us};
    EmulatedDongle dongle(air, c);
    const auto base = dongle.stats().control_transfers;
    EXPECT_GE(base, 7u);  // the open sequence

    Nanos t0 = dongle.now();
    dongle.setChannel(80);
    EXPECT_EQ(dongle.now() - t0, 1ms);
    dongle.setChannel(80);  // cached: free
    EXPECT_EQ(dongle.stats().control_transfers, base + 1);
    EXPECT_EQ(dongle.now() - t0, 1ms);

    t0 = dongle.now();
    ASSERT_TRUE(dongle.send(bytes({0xFF})).acked);
    // OUT + IN + (poll, empty ack) at 2M.
    EXPECT_EQ(dongle.now() - t0, 200us + Nanos(130'000 + 40'500 + 130'000 + 36'500));
}

TEST(EmulatedDongle, AckThatDoesNotFitTheArdWindowIsMissed) {
    auto air = std::make_shared<EmulatedAir>();
    auto peer = std::make_shared<RecordingPeer>(filled(32, 0x11));
    air->addPeer(peer, tuned(80, kDefaultAddress));
    EmulatedDongle dongle(air, instantUsb());
    RadioSettings s = on(80, kDefaultAddress);
    s.ard = ardForMicroseconds(250);
    EXPECT_FALSE(dongle.transfer(s, bytes({0xFF})).acked);
    EXPECT_EQ(peer->count(), 4u);
    s.ard = ardForAckBytes(32);
    EXPECT_TRUE(dongle.transfer(s, bytes({0xFF})).acked);
}

TEST(EmulatedDongle, TwoPeersOnOneAddressCollide) {
    auto air = std::make_shared<EmulatedAir>();
    air->addPeer(std::make_shared<RecordingPeer>(), tuned(80, kDefaultAddress));
    air->addPeer(std::make_shared<RecordingPeer>(), tuned(80, kDefaultAddress));
    EmulatedDongle dongle(air, instantUsb());
    EXPECT_FALSE(dongle.transfer(on(80, kDefaultAddress), bytes({0xFF})).acked);
}

TEST(EmulatedDongle, Crazyradio2LimitsAndInlineMode) {
    auto air = std::make_shared<EmulatedAir>();
    auto a = std::make_shared<RecordingPeer>();
    auto b = std::make_shared<RecordingPeer>();
    air->addPeer(a, tuned(80, 0xE7E7E7E701));
    air->addPeer(b, tuned(80, 0xE7E7E7E702));
    EmulatedDongleConfig c;
    c.model = DongleModel::Crazyradio2;
    EmulatedDongle dongle(air, c);
    EXPECT_TRUE(dongle.info().inline_settings);
    EXPECT_EQ(dongle.setDataRate(DataRate::k250K), DongleError::Unsupported);
    EXPECT_EQ(dongle.setChannel(101), DongleError::Unsupported);
    EXPECT_EQ(dongle.transfer(on(101, 0xE7E7E7E701), bytes({0xFF})).error,
              DongleError::Unsupported);

    // Inline mode: switching vehicles costs no control transfer.
    const auto controls = dongle.stats().control_transfers;
    for (int i = 0; i < 10; ++i) {
        EXPECT_TRUE(dongle.transfer(on(80, 0xE7E7E7E701), bytes({0xFF})).acked);
        EXPECT_TRUE(dongle.transfer(on(80, 0xE7E7E7E702), bytes({0xFF})).acked);
    }
    EXPECT_EQ(dongle.stats().control_transfers, controls);
    EXPECT_EQ(a->count(), 10u);
    EXPECT_EQ(b->count(), 10u);

    // The PA needs a SET_RADIO_ADDRESS for every switch.
    EmulatedDongle pa(air, EmulatedDongleConfig{});
    const auto pa_controls = pa.stats().control_transfers;
    for (int i = 0; i < 10; ++i) {
        pa.transfer(on(80, 0xE7E7E7E701), bytes({0xFF}));
        pa.transfer(on(80, 0xE7E7E7E702), bytes({0xFF}));
    }
    EXPECT_EQ(pa.stats().control_transfers, pa_controls + 1 + 20);  // channel once, 20 addresses
}

TEST(EmulatedDongle, UnpluggedGivesErrorsNotCrashes) {
    auto air = std::make_shared<EmulatedAir>();
    auto peer = std::make_shared<RecordingPeer>();
    air->addPeer(peer, tuned(80, kDefaultAddress));
    EmulatedDongle dongle(air, instantUsb());
    ASSERT_TRUE(dongle.transfer(on(80, kDefaultAddress), bytes({0xFF})).acked);
    dongle.setUnplugged(true);
    EXPECT_FALSE(dongle.present());
    EXPECT_EQ(dongle.transfer(on(80, kDefaultAddress), bytes({0xFF})).error,
              DongleError::Disconnected);
    EXPECT_EQ(dongle.setChannel(10), DongleError::Disconnected);
    EXPECT_EQ(dongle.broadcast(on(80, kBroadcastAddress), bytes({1})), DongleError::Disconnected);
    dongle.setUnplugged(false);
    // Replugged: comes up in power-on defaults, the cache re-sends the settings.
    EXPECT_TRUE(dongle.transfer(on(80, kDefaultAddress), bytes({0xFF})).acked);
    EXPECT_EQ(peer->count(), 2u);
}

TEST(EmulatedDongle, ScanFindsTheChannelsWithAVehicle) {
    auto air = std::make_shared<EmulatedAir>();
    air->addPeer(std::make_shared<RecordingPeer>(), tuned(20, kDefaultAddress));
    air->addPeer(std::make_shared<RecordingPeer>(), tuned(80, kDefaultAddress, DataRate::k250K));
    EmulatedDongle dongle(air, instantUsb());
    const DataRate rates[] = {DataRate::k250K, DataRate::k1M, DataRate::k2M};
    const auto hits = dongle.scan(kDefaultAddress, rates);
    ASSERT_EQ(hits.size(), 2u);
    EXPECT_EQ(hits[0], (ScanHit{80, DataRate::k250K}));
    EXPECT_EQ(hits[1], (ScanHit{20, DataRate::k2M}));
}

TEST(EmulatedDongle, ConcurrentLinksShareOneDongleSafely) {
    auto air = std::make_shared<EmulatedAir>();
    auto a = std::make_shared<RecordingPeer>();
    auto b = std::make_shared<RecordingPeer>();
    air->addPeer(a, tuned(80, 0xE7E7E7E701));
    air->addPeer(b, tuned(80, 0xE7E7E7E702));
    EmulatedDongle dongle(air, instantUsb());
    std::atomic<int> acked{0};
    auto worker = [&](uint64_t address) {
        for (int i = 0; i < 500; ++i) {
            acked += dongle.transfer(on(80, address), bytes({0xFF})).acked ? 1 : 0;
        }
    };
    std::thread t1(worker, 0xE7E7E7E701);
    std::thread t2(worker, 0xE7E7E7E702);
    t1.join();
    t2.join();
    EXPECT_EQ(acked.load(), 1000);
    EXPECT_EQ(a->count(), 500u);
    EXPECT_EQ(b->count(), 500u);
}

TEST(EmulatedDongle, RealTimeModeTakesAtLeastTheModelledTime) {
    auto air = std::make_shared<EmulatedAir>();
    air->addPeer(std::make_shared<RecordingPeer>(), tuned(80, kDefaultAddress));
    EmulatedDongleConfig c;
    c.real_time = true;
    c.usb = UsbTiming{0ms, 1ms, 1ms};
    EmulatedDongle dongle(air, c);
    dongle.apply(on(80, kDefaultAddress));
    const auto wall0 = std::chrono::steady_clock::now();
    const Nanos v0 = dongle.now();
    for (int i = 0; i < 20; ++i) {
        ASSERT_TRUE(dongle.send(bytes({0xFF})).acked);
    }
    const auto wall = std::chrono::steady_clock::now() - wall0;
    const Nanos modelled = 20 * (2ms + Nanos(130'000 + 40'500 + 130'000 + 36'500));
    EXPECT_GE(wall, modelled);
    EXPECT_GE(dongle.now() - v0, modelled);
}
