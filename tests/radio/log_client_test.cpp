#include "radio/log_client.hpp"

#include <gtest/gtest.h>

#include <map>

#include "fake_vehicle.hpp"
#include "log_client_rig.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;
using ns::crtp::LogType;

namespace {

using Rig = ns::radio::testing::LogClientRig;

fake::FakeServices manyFloats(int n) {
    fake::FakeServices s;
    for (int i = 0; i < n; ++i) {
        std::string name = "f";
        name += std::to_string(i);
        s.log_vars.push_back({"g", name, LogType::Float, static_cast<float>(i)});
    }
    return s;
}

}  // namespace

TEST(LogBlockPlan, SplitsByTheTwentySixByteBudgetInOrder) {
    const std::vector<std::size_t> floats(20, 4);
    const auto plan = planLogBlocks(floats);
    ASSERT_EQ(plan.size(), 4u);  // 6 floats (24 B) fit a block, a 7th would not
    std::size_t next = 0;
    for (const auto& b : plan) {
        std::size_t bytes = 0;
        for (std::size_t i : b) {
            EXPECT_EQ(i, next++);  // order kept
            bytes += floats[i];
        }
        EXPECT_LE(bytes, 26u);
    }
    EXPECT_EQ(next, 20u);
    // Mixed sizes pack up to exactly 26.
    const std::vector<std::size_t> mixed{4, 4, 4, 4, 4, 4, 2, 1, 4};
    const auto p2 = planLogBlocks(mixed);
    ASSERT_EQ(p2.size(), 2u);
    EXPECT_EQ(p2[0].size(), 7u);  // 24 + 2 = 26
    EXPECT_EQ(p2[1].size(), 2u);
    EXPECT_TRUE(planLogBlocks(std::vector<std::size_t>{30}).empty());
    EXPECT_TRUE(planLogBlocks(std::vector<std::size_t>{}).empty());
}

TEST(TimestampUnwrapper, UnwrapsThe24BitClock) {
    TimestampUnwrapper u;
    const uint32_t near_wrap = (1u << 24) - 30;
    EXPECT_EQ(u.unwrap(near_wrap), near_wrap);
    EXPECT_EQ(u.unwrap(near_wrap + 20), near_wrap + 20);
    EXPECT_EQ(u.unwrap(5), (1ull << 24) + 5);  // wrapped
    // A slightly late packet from before the wrap stays before it.
    EXPECT_EQ(u.unwrap(near_wrap + 25), near_wrap + 25);
    EXPECT_EQ(u.unwrap(15), (1ull << 24) + 15);
    // Many wraps in steps of 1/4 ring stay monotonic.
    uint64_t last = (1ull << 24) + 15;
    uint64_t t = last;
    for (int i = 0; i < 40; ++i) {
        t += (1u << 22);
        const uint64_t v = u.unwrap(static_cast<uint32_t>(t & 0xFFFFFF));
        EXPECT_EQ(v, t);
        EXPECT_GT(v, last);
        last = v;
    }
}

TEST(LogClient, TwentyFloatsBecomeFourBlocksOnTheVehicleAndDecodeBack) {
    Rig rig(manyFloats(20));
    ASSERT_TRUE(rig.fetch());
    std::vector<LogVariable> vars;
    for (int i = 0; i < 20; ++i) {
        vars.push_back({"g.f" + std::to_string(i), std::nullopt});
    }
    LogConfigId id = 0;
    std::optional<LogResult> created;
    ASSERT_EQ(rig.client->add(vars, 100, id, [&](const LogResult& r) { created = r; }),
              LogStatus::Ok);
    ASSERT_TRUE(rig.wait(created).ok());
    const auto blocks = rig.client->blocksOf(id);
    ASSERT_EQ(blocks.size(), 4u);
    ASSERT_EQ(rig.services.blocks.size(), 4u);
    std::size_t total_vars = 0;
    for (uint8_t b : blocks) {
        ASSERT_EQ(rig.services.blocks.count(b), 1u);
        EXPECT_LE(rig.services.blocks[b].bytes, 26u);
        total_vars += rig.services.blocks[b].vars.size();
        EXPECT_EQ(rig.client->variablesOf(b).size(), rig.services.blocks[b].vars.size());
    }
    EXPECT_EQ(total_vars, 20u);

    std::map<std::string, double> seen;
    rig.client->setSampleHandler([&](const LogPacket& p) {
        for (const auto& s : p.samples) {
            seen[s.name] = s.value;
        }
    });
    std::optional<LogResult> started;
    ASSERT_EQ(rig.client->start(id, [&](const LogResult& r) { started = r; }), LogStatus::Ok);
    ASSERT_TRUE(rig.wait(started).ok());
    for (uint8_t b : blocks) {
        EXPECT_TRUE(rig.services.blocks[b].running);
        EXPECT_EQ(rig.services.blocks[b].period_ms, 100);  // 10 units of 10 ms on the wire
    }
    rig.pump(250ms);
    ASSERT_EQ(seen.size(), 20u);
    for (int i = 0; i < 20; ++i) {
        EXPECT_DOUBLE_EQ(seen["g.f" + std::to_string(i)], i);
    }
}

TEST(LogClient, PeriodGoesOutInTenMillisecondUnits) {
    Rig rig;
    ASSERT_TRUE(rig.fetch());
    LogConfigId id = 0;
    std::optional<LogResult> c, s;
    ASSERT_EQ(rig.client->add({{"pm.vbat", {}}}, 50, id, [&](const LogResult& r) { c = r; }),
              LogStatus::Ok);
    ASSERT_TRUE(rig.wait(c).ok());
    ASSERT_EQ(rig.client->start(id, [&](const LogResult& r) { s = r; }), LogStatus::Ok);
    ASSERT_TRUE(rig.wait(s).ok());
    // The last start packet: [3, block, 5].
    const ns::crtp::Packet* start = nullptr;
    for (const auto& p : rig.services.uplink) {
        if (p.is(ns::crtp::Port::Log, 1) && p.data[0] == 3) {
            start = &p;
        }
    }
    ASSERT_NE(start, nullptr);
    EXPECT_EQ(start->size, 3);
    EXPECT_EQ(start->data[2], 5);
    EXPECT_EQ(rig.client->add({{"pm.vbat", {}}}, 3, id, {}), LogStatus::InvalidPeriod);
}

TEST(LogClient, SamplesCarryNamesTypesAndUnwrappedTimestamps) {
    auto s = fake::standardVehicle();
    s.boot_offset_ms = (1u << 24) - 150;  // the vehicle clock wraps 150 ms into the test
    Rig rig(std::move(s));
    ASSERT_TRUE(rig.fetch());
    LogConfigId id = 0;
    std::optional<LogResult> c, st;
    ASSERT_EQ(rig.client->add({{"stateEstimate.x", {}},
                               {"supervisor.info", {}},
                               {"radio.rssi", {}},
                               {"motor.m1", {}},
                               {"stateEstimate.y", LogType::Fp16}},
                              20, id, [&](const LogResult& r) { c = r; }),
              LogStatus::Ok);
    ASSERT_TRUE(rig.wait(c).ok());
    std::vector<LogPacket> packets;
    rig.client->setSampleHandler([&](const LogPacket& p) { packets.push_back(p); });
    ASSERT_EQ(rig.client->start(id, [&](const LogResult& r) { st = r; }), LogStatus::Ok);
    ASSERT_TRUE(rig.wait(st).ok());
    rig.pump(400ms);
    ASSERT_GE(packets.size(), 15u);
    uint64_t last = 0;
    bool crossed = false;
    for (const auto& p : packets) {
        ASSERT_EQ(p.samples.size(), 5u);
        EXPECT_EQ(p.samples[0].name, "stateEstimate.x");
        EXPECT_DOUBLE_EQ(p.samples[0].value, 1.5);
        EXPECT_DOUBLE_EQ(p.samples[1].value, 27.0);
        EXPECT_DOUBLE_EQ(p.samples[2].value, 42.0);
        EXPECT_DOUBLE_EQ(p.samples[3].value, -1234.0);
        EXPECT_DOUBLE_EQ(p.samples[4].value, -2.25);  // exact in FP16
        EXPECT_GT(p.timestamp_ms, last);
        EXPECT_EQ(p.samples[0].timestamp_ms, p.timestamp_ms);
        crossed = crossed || p.timestamp_ms >= (1ull << 24);
        last = p.timestamp_ms;
    }
    EXPECT_TRUE(crossed);
    EXPECT_GE(last, (1ull << 24) + 200);
}

TEST(LogClient, StopHaltsAndRemoveDeletesBlocksOnTheVehicle) {
    Rig rig;
    ASSERT_TRUE(rig.fetch());
    LogConfigId id = 0;
    std::optional<LogResult> c, st, sp, rm;
    ASSERT_EQ(rig.client->add({{"pm.vbat", {}}}, 10, id, [&](const LogResult& r) { c = r; }),
              LogStatus::Ok);
    ASSERT_TRUE(rig.wait(c).ok());
    ASSERT_EQ(rig.client->start(id, [&](const LogResult& r) { st = r; }), LogStatus::Ok);
    ASSERT_TRUE(rig.wait(st).ok());
    rig.pump(100ms);
    const auto before = rig.client->stats().data_packets;
    EXPECT_GT(before, 5u);
    ASSERT_EQ(rig.client->stop(id, [&](const LogResult& r) { sp = r; }), LogStatus::Ok);
    ASSERT_TRUE(rig.wait(sp).ok());
    rig.pump(10ms);  // in flight
    const auto after_stop = rig.client->stats().data_packets;
    rig.pump(200ms);
    EXPECT_EQ(rig.client->stats().data_packets, after_stop);
    ASSERT_EQ(rig.client->remove(id, [&](const LogResult& r) { rm = r; }), LogStatus::Ok);
    ASSERT_TRUE(rig.wait(rm).ok());
    EXPECT_TRUE(rig.services.blocks.empty());
    EXPECT_EQ(rig.client->start(id, {}), LogStatus::NoSuchConfig);
}

TEST(LogClient, ResetClearsTheVehicleAndALeftoverBlockIsReplaced) {
    Rig rig;
    ASSERT_TRUE(rig.fetch());
    // A block from an earlier session occupies id 0 on the vehicle.
    rig.services.blocks[0] = fake::FakeServices::Block{};
    LogConfigId id = 0;
    std::optional<LogResult> c;
    ASSERT_EQ(rig.client->add({{"pm.vbat", {}}, {"stateEstimate.z", {}}}, 10, id,
                              [&](const LogResult& r) { c = r; }),
              LogStatus::Ok);
    ASSERT_TRUE(rig.wait(c).ok());  // EEXIST handled by delete + create
    ASSERT_EQ(rig.services.blocks.size(), 1u);
    EXPECT_EQ(rig.services.blocks.begin()->second.vars.size(), 2u);
    std::optional<LogResult> rs;
    rig.client->reset([&](const LogResult& r) { rs = r; });
    ASSERT_TRUE(rig.wait(rs).ok());
    EXPECT_TRUE(rig.services.blocks.empty());
    EXPECT_TRUE(rig.client->blocksOf(id).empty());
}

TEST(LogClient, RefusesUnknownVariablesAndTooManyBlocks) {
    Rig rig(manyFloats(120));
    EXPECT_EQ(rig.client->add({{"g.f0", {}}}, 10, *std::make_unique<LogConfigId>(), {}),
              LogStatus::NoToc);
    ASSERT_TRUE(rig.fetch());
    LogConfigId id = 0;
    EXPECT_EQ(rig.client->add({{"g.nope", {}}}, 10, id, {}), LogStatus::UnknownVariable);
    EXPECT_EQ(rig.client->add({{"g.f0", static_cast<LogType>(9)}}, 10, id, {}),
              LogStatus::InvalidType);
    std::vector<LogVariable> all;
    for (int i = 0; i < 120; ++i) {
        all.push_back({"g.f" + std::to_string(i), {}});
    }
    // 120 floats need 20 blocks, the vehicle has 16.
    EXPECT_EQ(rig.client->add(all, 10, id, {}), LogStatus::TooManyBlocks);
    all.resize(96);  // exactly 16 blocks
    std::optional<LogResult> c;
    EXPECT_EQ(rig.client->add(all, 10, id, [&](const LogResult& r) { c = r; }), LogStatus::Ok);
    ASSERT_TRUE(rig.wait(c).ok());
    EXPECT_EQ(rig.services.blocks.size(), 16u);
    EXPECT_EQ(rig.client->add({{"g.f100", {}}}, 10, id, {}), LogStatus::TooManyBlocks);
}

TEST(LogClient, LogTocIsCachedByCrc) {
    fake::TempDir dir;
    {
        Rig a(fake::standardVehicle(), dir.path());
        ASSERT_TRUE(a.fetch());
        EXPECT_EQ(a.services.log_toc_item_requests, 7);
    }
    Rig b(fake::standardVehicle(), dir.path());
    ASSERT_TRUE(b.fetch());
    EXPECT_EQ(b.services.log_toc_item_requests, 0);
    EXPECT_NE(b.client->toc()->find("pm.vbat"), nullptr);
    EXPECT_EQ(b.client->toc()->kind(), TocKind::Log);
}
