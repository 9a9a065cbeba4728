// Conformance with bitcraze's desktop client (cfclient 2026.4): what it reads and starts on
// connect, packet by packet against the vehicle's CRTP router, each answer checked against the
// stock firmware's layouts (log.c, param_logic.c) and TOC types (PARAM_ADD / LOG_ADD in its
// sources).
//
// - The Flight tab reads deck.bcZRanger, bcZRanger2, bcFlow, bcFlow2 with int(values["deck"][n])
//   when all params are read, then bcFlow, bcFlow2, bcLighthouse4, bcLoco, bcDWM1000; the
//   Lighthouse tab reads bcLighthouse4, the Loco tab bcLoco / bcDWM1000, the LED tabs bcLedRing,
//   bcColorLedBot, bcColorLedTop. A missing one is a KeyError on cflib's receive thread that stalls
//   its parameter updater for the rest of the session.
// - On `connected` it starts three log blocks: "Battery" (ui/main.py, 1000 ms: pm.vbat float,
//   pm.state int8), "Pose" (ui/pose_logger.py, 40 ms: stateEstimate.x..yaw float) and the Flight
//   tab's "Motors" (ui_update_period 100 ms: stabilizer.thrust fetched as uint16, motor.m1..m4,
//   sys.canfly, supervisor.info as the TOC stores them — the bars take ints, stock logs uint16).
// - LogConfigReader offers every configs/log/*.json to the Plotter and Log Blocks tabs, which
//   create and start one when it is selected.
#include <cmath>
#include <map>
#include <string>

#include "cflib_replay.hpp"

namespace ns::fw {
namespace {

using namespace ns::cflib;

const char* const kDeckNames[] = {"bcZRanger",     "bcZRanger2",   "bcFlow",    "bcFlow2",
                                  "bcLighthouse4", "bcLoco",       "bcDWM1000", "bcLedRing",
                                  "bcColorLedBot", "bcColorLedTop"};

// The platform, log and memory stages of open_link, then the param TOC with every value read.
struct Connected {
    CflibReplay c;
    std::vector<TocEntry> log_toc, param_toc;
    Connected() {
        platformStage(c);
        log_toc = logStage(c);
        memoryStage(c);
        param_toc = paramStage(c);
    }
};

TEST(CrtpConformanceCfclient, EveryDeckNameIsAReadOnlyUint8ThatReadsZero) {
    Connected k;
    for (const char* name : kDeckNames) {
        const TocEntry* e = findEntry(k.param_toc, std::string("deck.") + name);
        ASSERT_NE(e, nullptr) << "deck." << name << " not in the param TOC";
        // Stock: PARAM_ADD_CORE(PARAM_UINT8 | PARAM_RONLY, ...) in each deck driver.
        EXPECT_EQ(e->type & 0x0F, kParamUint8) << name;
        EXPECT_NE(e->type & kParamReadOnly, 0) << name;
        EXPECT_EQ(e->value, Bytes{0}) << name << ": no deck attached";
    }
    EXPECT_EQ(k.c.f.router.rejected(), 0u);
}

struct BlockVar {
    const char* name;
    std::uint8_t stock_type;            // the LOG_ADD type of the stock firmware
    std::optional<std::uint8_t> fetch;  // what the client names; nullopt: the TOC type
};
struct Block {
    const char* name;
    int period_ms;
    std::vector<BlockVar> vars;
};

const std::vector<Block>& connectBlocks() {
    static const std::vector<Block> blocks = {
        {"Battery", 1000, {{"pm.vbat", kLogFloat, kLogFloat}, {"pm.state", kLogInt8, kLogInt8}}},
        {"Pose",
         40,
         {{"stateEstimate.x", kLogFloat, kLogFloat},
          {"stateEstimate.y", kLogFloat, kLogFloat},
          {"stateEstimate.z", kLogFloat, kLogFloat},
          {"stateEstimate.roll", kLogFloat, kLogFloat},
          {"stateEstimate.pitch", kLogFloat, kLogFloat},
          {"stateEstimate.yaw", kLogFloat, kLogFloat}}},
        {"Motors",
         100,
         {{"stabilizer.thrust", kLogFloat, kLogUint16},
          {"motor.m1", kLogUint16, std::nullopt},
          {"motor.m2", kLogUint16, std::nullopt},
          {"motor.m3", kLogUint16, std::nullopt},
          {"motor.m4", kLogUint16, std::nullopt},
          {"sys.canfly", kLogUint8, std::nullopt},
          {"supervisor.info", kLogUint16, std::nullopt}}},
    };
    return blocks;
}

// cfclient's configs/log/*.json: every variable "fetch_as": "float", "stored_as" empty.
Block floatConfig(const char* name, int period_ms, std::initializer_list<const char*> vars) {
    Block b{name, period_ms, {}};
    for (const char* v : vars) {
        b.vars.push_back({v, kLogFloat, kLogFloat});
    }
    return b;
}

std::vector<Block> shippedConfigs() {
    return {
        floatConfig("Attitude", 10,
                    {"controller.pitch", "controller.roll", "controller.yaw", "stateEstimate.pitch",
                     "stateEstimate.roll", "stateEstimate.yaw"}),
        floatConfig("Attitude_rate", 10,
                    {"controller.pitchRate", "controller.rollRate", "controller.yawRate", "gyro.x",
                     "gyro.y", "gyro.z"}),
        floatConfig("Position", 10,
                    {"posCtl.targetX", "posCtl.targetY", "posCtl.targetZ", "stateEstimate.x",
                     "stateEstimate.y", "stateEstimate.z"}),
        floatConfig("Velocity", 10,
                    {"posCtl.targetVX", "posCtl.targetVY", "posCtl.targetVZ", "stateEstimate.vx",
                     "stateEstimate.vy", "stateEstimate.vz"}),
        floatConfig("Pitch", 10, {"controller.pitch", "stateEstimate.pitch"}),
        floatConfig("Pitch_rate", 10, {"controller.pitchRate", "gyro.y"}),
        floatConfig("Position_x", 10, {"posCtl.targetX", "stateEstimate.x"}),
        floatConfig("Position_y", 10, {"posCtl.targetY", "stateEstimate.y"}),
        floatConfig("Position_z", 10, {"posCtl.targetZ", "stateEstimate.z"}),
        floatConfig("Roll", 10, {"controller.roll", "stateEstimate.roll"}),
        floatConfig("Roll_rate", 10, {"controller.rollRate", "gyro.x"}),
        floatConfig("Velocity_x", 10, {"posCtl.targetVX", "stateEstimate.vx"}),
        floatConfig("Velocity_y", 10, {"posCtl.targetVY", "stateEstimate.vy"}),
        floatConfig("Velocity_z", 10, {"posCtl.targetVZ", "stateEstimate.vz"}),
        floatConfig("Yaw", 10, {"controller.yaw", "stateEstimate.yaw"}),
        floatConfig("Yaw_rate", 10, {"controller.yawRate", "gyro.z"}),
        floatConfig("stabilizer", 20, {"stabilizer.roll", "stabilizer.pitch", "stabilizer.yaw"}),
    };
}

// Log.add_config + LogConfig.start: the variables resolved against the TOC (KeyError if one is
// missing), CREATE_BLOCK_V2 answered [6, id, 0], START_LOGGING answered [3, id, 0]. Returns the
// fetch types in block order (empty when the block could not be created).
std::vector<std::uint8_t> startBlock(Connected& k, std::uint8_t id, const Block& block) {
    std::vector<LogVar> vars;
    std::vector<std::uint8_t> fetch;
    for (const BlockVar& v : block.vars) {
        const TocEntry* e = findEntry(k.log_toc, v.name);
        EXPECT_NE(e, nullptr) << block.name << ": " << v.name << " not in the log TOC";
        if (!e) {
            return {};
        }
        EXPECT_EQ(e->type, v.stock_type) << block.name << ": " << v.name << " stock type";
        vars.push_back({e->id, v.fetch.value_or(e->type)});
        fetch.push_back(vars.back().fetch);
    }
    const Bytes created = k.c.ask(logCreateV2(id, vars), {6, id});
    EXPECT_EQ(created, (Bytes{6, id, 0})) << block.name;
    const Bytes started = k.c.ask(logStart(id, block.period_ms), {3, id});
    EXPECT_EQ(started, (Bytes{3, id, 0})) << block.name;
    return created == Bytes{6, id, 0} ? fetch : std::vector<std::uint8_t>{};
}

// The data packets of one block since the last call: [id, timestamp u24 ms, values].
std::vector<Bytes> takeData(Connected& k, std::uint8_t id, std::size_t value_bytes) {
    std::vector<Bytes> got, rest;
    for (const crtp::Packet& p : k.c.f.take(crtp::Port::Log, 2)) {
        const Bytes b = payloadOf(p);
        if (!b.empty() && b[0] == id) {
            EXPECT_EQ(b.size(), 4 + value_bytes) << "block " << int(id);
            got.push_back(b);
        } else {
            k.c.f.out.push_back(p);  // another block's
        }
    }
    return got;
}

std::size_t valueBytes(const std::vector<std::uint8_t>& fetch) {
    std::size_t n = 0;
    for (std::uint8_t t : fetch) {
        n += logTypeBytes(t);
    }
    return n;
}

TEST(CrtpConformanceCfclient, ConnectBlocksAreCreatedAndDeliverTheStockTypes) {
    Connected k;
    const auto& blocks = connectBlocks();
    std::vector<std::vector<std::uint8_t>> fetch;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        fetch.push_back(startBlock(k, static_cast<std::uint8_t>(i + 1), blocks[i]));
        ASSERT_FALSE(fetch.back().empty()) << blocks[i].name;
    }
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        takeData(k, static_cast<std::uint8_t>(i + 1), valueBytes(fetch[i]));  // before the window
    }
    k.c.f.tick(1000);
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        const auto id = static_cast<std::uint8_t>(i + 1);
        const auto data = takeData(k, id, valueBytes(fetch[i]));
        const auto expected = static_cast<std::size_t>(1000 / blocks[i].period_ms);
        EXPECT_GE(data.size(), expected - (expected > 1 ? 1 : 0)) << blocks[i].name;
        EXPECT_LE(data.size(), expected + 1) << blocks[i].name;
        for (std::size_t n = 1; n < data.size(); ++n) {  // the u24 timestamp steps by the period
            const auto t0 =
                static_cast<int>(le32(Bytes{data[n - 1][1], data[n - 1][2], data[n - 1][3], 0}, 0));
            const auto t1 = static_cast<int>(le32(Bytes{data[n][1], data[n][2], data[n][3], 0}, 0));
            EXPECT_EQ(t1 - t0, blocks[i].period_ms) << blocks[i].name;
        }
        if (data.empty()) {
            continue;
        }
        const Bytes& last = data.back();
        if (std::string(blocks[i].name) == "Battery") {
            EXPECT_TRUE(std::isfinite(leFloat(last, 4)));     // the null HAL has no cell
            EXPECT_LE(static_cast<std::int8_t>(last[8]), 4);  // pm.c states 0..4
            EXPECT_GE(static_cast<std::int8_t>(last[8]), 0);
        } else if (std::string(blocks[i].name) == "Motors") {
            // On the ground, motors off: thrust and every PWM ratio 0, canfly a 0/1 flag.
            for (std::size_t at = 4; at < 14; at += 2) {
                EXPECT_EQ(le16(last, at), 0) << "byte " << at;
            }
            EXPECT_LE(last[14], 1);
        } else {
            for (std::size_t at = 4; at < last.size(); at += 4) {
                EXPECT_TRUE(std::isfinite(leFloat(last, at)));
            }
        }
    }
    EXPECT_EQ(k.c.f.router.rejected(), 0u);
}

TEST(CrtpConformanceCfclient, EveryShippedLogConfigurationIsAcceptedAndDeliversFloats) {
    Connected k;
    const auto& blocks = connectBlocks();
    for (std::size_t i = 0; i < blocks.size(); ++i) {  // cfclient's own blocks keep running
        ASSERT_FALSE(startBlock(k, static_cast<std::uint8_t>(i + 1), blocks[i]).empty());
    }
    std::uint8_t id = 4;
    for (const Block& config : shippedConfigs()) {
        const auto fetch = startBlock(k, id, config);
        ASSERT_FALSE(fetch.empty()) << config.name;
        takeData(k, id, valueBytes(fetch));
        k.c.f.tick(3 * config.period_ms);
        const auto data = takeData(k, id, valueBytes(fetch));
        EXPECT_GE(data.size(), 2u) << config.name;
        for (const Bytes& d : data) {
            for (std::size_t at = 4; at + 4 <= d.size(); at += 4) {
                EXPECT_TRUE(std::isfinite(leFloat(d, at))) << config.name << " byte " << at;
            }
        }
        // The Plotter switches to another configuration: stop, then delete (log.c answers 0).
        EXPECT_EQ(k.c.ask(logStop(id), {4, id}), (Bytes{4, id, 0})) << config.name;
        EXPECT_EQ(k.c.ask(logDelete(id), {2, id}), (Bytes{2, id, 0})) << config.name;
        ++id;
    }
    EXPECT_EQ(k.c.f.router.rejected(), 0u);
}

}  // namespace
}  // namespace ns::fw
