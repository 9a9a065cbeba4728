// Log service (port 5, TOC v2): TOC and CRC, blocks in fixed pools, data at the requested period
// with ms timestamps, type conversion, the stock firmware's error codes.
#include <cmath>
#include <set>
#include <string>

#include "crtp_test_fixture.hpp"

namespace ns::fw {
namespace {

using crtp::LogType;
using test::RouterFixture;

int logId(RouterFixture& f, const char* group, const char* name) {
    return f.router.logTable().find(group, name);
}

crtp::LogBlockVar var(int id, LogType send, LogType stored = LogType::Float) {
    crtp::LogBlockVar v;
    v.var_id = static_cast<std::uint16_t>(id);
    v.format = crtp::LogBlockVar::makeFormat(send, stored);
    return v;
}

std::uint8_t control(RouterFixture& f, const crtp::Packet& req) {
    const auto reply = f.exchange(req);
    EXPECT_TRUE(reply);
    if (!reply) {
        return 255;
    }
    const auto d = crtp::decodeLogControlReply(*reply);
    EXPECT_TRUE(d);
    EXPECT_EQ(d->block_id, req.data[1]);
    return d->result;
}

std::uint8_t create(RouterFixture& f, std::uint8_t block, std::vector<crtp::LogBlockVar> vars) {
    return control(f, *crtp::encodeLogCreateBlock(block, vars));
}

TEST(CrtpLog, TocInfoItemsAndCrc) {
    RouterFixture f;
    const auto info = crtp::decodeLogTocInfo(*f.exchange(crtp::encodeLogTocInfoRequest()));
    ASSERT_TRUE(info);
    EXPECT_EQ(info->count, logVarCount() + serviceLogCount());
    EXPECT_EQ(info->max_blocks, 16);
    EXPECT_EQ(info->max_ops, 128);
    std::set<std::string> names;
    std::vector<crtp::TocItem> items;
    for (std::uint16_t id = 0; id < info->count; ++id) {
        const auto item = crtp::decodeLogTocItem(*f.exchange(crtp::encodeLogTocItemRequest(id)));
        ASSERT_TRUE(item) << id;
        ASSERT_TRUE(item->found);
        EXPECT_TRUE(crtp::logTypeValid(item->item.type));
        EXPECT_LE(item->item.group.length + item->item.name.length, 24u);
        names.insert(std::string(item->item.group.view()) + "." +
                     std::string(item->item.name.view()));
        items.push_back(item->item);
    }
    EXPECT_EQ(names.size(), info->count);
    for (const char* n : {"stateEstimate.x", "stateEstimate.z", "pm.vbat", "supervisor.info",
                          "currMeas.current", "radio.rssi", "locSrv.qw", "stabilizer.thrust"}) {
        EXPECT_TRUE(names.count(n)) << n;
    }
    // Independent recomputation of the firmware's chain (log.c).
    std::uint32_t crc = 0;
    auto step = [&](std::uint8_t type, const std::string& name) {
        std::vector<std::uint8_t> buf;
        for (int i = 0; i < 4; ++i) {
            buf.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
        }
        buf.push_back(type);
        buf.insert(buf.end(), name.begin(), name.end());
        crc = crtp::crc32(buf);
    };
    std::string group;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string g(items[i].group.view());
        if (i == 0 || g != group) {
            if (i != 0) {
                step(0x80, "stop_" + group);
            }
            step(0x81, g);
            group = g;
        }
        step(items[i].type, std::string(items[i].name.view()));
    }
    step(0x80, "stop_" + group);
    EXPECT_EQ(crc, info->crc);
    // pm.vbatMV is a uint16 in the TOC, like bitcraze's.
    EXPECT_EQ(items[static_cast<std::size_t>(logId(f, "pm", "vbatMV"))].type,
              static_cast<std::uint8_t>(LogType::Uint16));
}

TEST(CrtpLog, BlockProducesDataAtThePeriodWithMsTimestamps) {
    RouterFixture f;
    f.router.setPower({3.9f, 0.1f});
    const int x = logId(f, "sys", "time");
    const int mv = logId(f, "pm", "vbatMV");
    const int vb = logId(f, "pm", "vbat");
    ASSERT_GE(x, 0);
    ASSERT_EQ(create(f, 7,
                     {var(x, LogType::Float), var(mv, LogType::Uint16, LogType::Uint16),
                      var(vb, LogType::Fp16)}),
              0);
    f.tick(5);
    const std::uint32_t started = f.router.nowMs();
    ASSERT_EQ(control(f, *crtp::encodeLogStartBlock(7, 50)), 0);  // 5 × 10 ms
    f.tick(1000);
    const auto data = f.take(crtp::Port::Log, 2);
    ASSERT_EQ(data.size(), 20u);
    std::uint32_t prev = 0;
    for (std::size_t i = 0; i < data.size(); ++i) {
        const auto d = crtp::decodeLogData(data[i]);
        ASSERT_TRUE(d);
        EXPECT_EQ(d->block_id, 7);
        EXPECT_EQ(d->timestamp_ms, started + 50u * (i + 1));
        if (i > 0) {
            EXPECT_EQ(d->timestamp_ms - prev, 50u);
        }
        prev = d->timestamp_ms;
        const LogType types[] = {LogType::Float, LogType::Uint16, LogType::Fp16};
        float values[3];
        ASSERT_TRUE(crtp::unpackLogValues(d->values.view(), types, values));
        // sys.time was sampled one tick before the data packet (the log runs before the loop).
        EXPECT_NEAR(values[0], static_cast<float>(d->timestamp_ms - 1) * 0.001f, 1e-4f);
        EXPECT_NEAR(values[1], 3900.0f, 2.0f);
        EXPECT_NEAR(values[2], 3.9f, 0.01f);
    }
    // Stop: no more data.
    ASSERT_EQ(control(f, crtp::encodeLogStopBlock(7)), 0);
    f.tick(200);
    EXPECT_TRUE(f.take(crtp::Port::Log, 2).empty());
    // Restart with the v2 command in ms.
    ASSERT_EQ(control(f, crtp::encodeLogStartBlockV2(7, 25)), 0);
    f.tick(100);
    EXPECT_EQ(f.take(crtp::Port::Log, 2).size(), 4u);
}

TEST(CrtpLog, TypeConversionAsTheFirmware) {
    RouterFixture f;
    f.router.setPower({3.75f, 0.0f});
    const int vb = logId(f, "pm", "vbat");
    ASSERT_EQ(create(f, 1,
                     {var(vb, LogType::Int16), var(vb, LogType::Uint8),
                      var(logId(f, "pm", "vbatMV"), LogType::Float, LogType::Uint16)}),
              0);
    f.tick(2);
    ASSERT_EQ(control(f, *crtp::encodeLogStartBlock(1, 0)), 0);  // period 0: one sample
    f.tick(30);
    const auto data = f.take(crtp::Port::Log, 2);
    ASSERT_EQ(data.size(), 1u);
    const auto d = crtp::decodeLogData(data.front());
    const LogType types[] = {LogType::Int16, LogType::Uint8, LogType::Float};
    float v[3];
    ASSERT_TRUE(crtp::unpackLogValues(d->values.view(), types, v));
    EXPECT_EQ(v[0], 3.0f);  // 3.75 V truncated toward zero, like the C cast
    EXPECT_EQ(v[1], 3.0f);
    EXPECT_NEAR(v[2], 3750.0f, 1.0f);
}

TEST(CrtpLog, ErrorsAndPools) {
    RouterFixture f;
    const int x = logId(f, "stateEstimate", "x");
    // 26 bytes fit (6 floats + 1 uint16), one more does not.
    std::vector<crtp::LogBlockVar> vars(6, var(x, LogType::Float));
    vars.push_back(var(x, LogType::Int16));
    EXPECT_EQ(create(f, 1, vars), 0);
    EXPECT_EQ(control(f, *crtp::encodeLogAppendBlock(1, std::vector{var(x, LogType::Uint8)})),
              crtp::kLogErrTooBig);
    EXPECT_EQ(create(f, 1, {var(x, LogType::Float)}), crtp::kLogErrExist);
    EXPECT_EQ(create(f, 2, {var(0xFFF0, LogType::Float)}), crtp::kLogErrNoEnt);
    EXPECT_EQ(control(f, *crtp::encodeLogAppendBlock(99, std::vector{var(x, LogType::Float)})),
              crtp::kLogErrNoEnt);
    EXPECT_EQ(control(f, *crtp::encodeLogStartBlock(99, 100)), crtp::kLogErrNoEnt);
    EXPECT_EQ(control(f, crtp::encodeLogDeleteBlock(99)), crtp::kLogErrNoEnt);
    // 16 blocks at most (block 2 exists from the failed create, as on the firmware).
    EXPECT_EQ(f.router.logService().blocksInUse(), 2u);
    for (std::uint8_t b = 10; b < 24; ++b) {
        EXPECT_EQ(create(f, b, {var(x, LogType::Uint8)}), 0) << int(b);
    }
    EXPECT_EQ(create(f, 40, {var(x, LogType::Uint8)}), crtp::kLogErrNoMem);
    EXPECT_EQ(control(f, crtp::encodeLogDeleteBlock(10)), 0);
    EXPECT_EQ(create(f, 40, {var(x, LogType::Uint8)}), 0);
    // Reset frees everything.
    const auto r = f.exchange(crtp::encodeLogReset());
    ASSERT_TRUE(r);
    EXPECT_EQ(r->data[2], 0);
    EXPECT_EQ(f.router.logService().blocksInUse(), 0u);
    EXPECT_EQ(f.router.logService().opsInUse(), 0u);
}

TEST(CrtpLog, OpsPoolIsLimitedTo128Variables) {
    RouterFixture f;
    const int x = logId(f, "stateEstimate", "x");
    std::size_t added = 0;
    std::uint8_t last = 0;
    for (std::uint8_t b = 0; b < 16; ++b) {
        // 9 uint8 per create + 9 per append = up to 18 per block.
        last = create(f, b, std::vector<crtp::LogBlockVar>(9, var(x, LogType::Uint8)));
        if (last != 0) {
            break;
        }
        added += 9;
        last = control(f, *crtp::encodeLogAppendBlock(
                              b, std::vector<crtp::LogBlockVar>(9, var(x, LogType::Uint8))));
        if (last != 0) {
            break;
        }
        added += 9;
    }
    EXPECT_EQ(last, crtp::kLogErrNoMem);
    EXPECT_EQ(f.router.logService().opsInUse(), 128u);
    EXPECT_LE(added, 128u);
}

TEST(CrtpLog, V1CommandsAreRefusedWithEnoexec) {
    RouterFixture f;
    crtp::Packet p;
    crtp::Writer(p, crtp::Port::Log, 1, crtp::kLinkBitsHost).u8(0x00).u8(3).u8(7).u8(0);
    const auto reply = f.exchange(p);
    ASSERT_TRUE(reply);
    ASSERT_EQ(reply->size, 3u);  // [cmd, block id, result]
    EXPECT_EQ(reply->data[0], 0x00);
    EXPECT_EQ(reply->data[1], 3);
    EXPECT_EQ(reply->data[2], crtp::kLogErrNoExec);
}

TEST(CrtpLog, LinkLossResetsLogging) {
    RouterFixture f;
    ASSERT_EQ(create(f, 3, {var(0, LogType::Float)}), 0);
    ASSERT_EQ(control(f, *crtp::encodeLogStartBlock(3, 10)), 0);
    f.tick(50);
    EXPECT_FALSE(f.take(crtp::Port::Log, 2).empty());
    f.router.setLinkConnected(false);
    f.tick(50);
    EXPECT_TRUE(f.take(crtp::Port::Log, 2).empty());
    EXPECT_EQ(f.router.logService().blocksInUse(), 0u);
}

TEST(CrtpLog, FullOutboxDropsDataInsteadOfBlocking) {
    RouterFixture f;
    ASSERT_EQ(create(f, 4, {var(0, LogType::Float)}), 0);
    ASSERT_EQ(control(f, crtp::encodeLogStartBlockV2(4, 1)), 0);
    // Nobody drains: the outbox fills, the log task drops, nothing grows.
    for (int i = 0; i < 500; ++i) {
        f.router.tick();
    }
    EXPECT_EQ(f.router.outboundCount(), Outbox::kCapacity);
    EXPECT_GT(f.router.logService().packetsDropped(), 300u);
}

}  // namespace
}  // namespace ns::fw
