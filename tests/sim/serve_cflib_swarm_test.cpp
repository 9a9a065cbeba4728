// What cflib's Swarm helpers and examples send, replayed byte by byte
// (tests/firmware/cflib_wire.hpp) into `serve` vehicles configured as `nanoswarm-sim serve` is by
// default (parseServeArgs: the vehicles fly on the simulator's own pose), stepped in lockstep so
// the seconds of flight cost milliseconds. Packets go in and out through the engine's direct
// transport, the same vehicle and router a UDP or radio link reaches;
// tests/sim/serve_cflib_connect_test.cpp runs the connect over real UDP.
//
// - Swarm.parallel_safe(take_off): high_level_commander.takeoff(0.5, 2.0) to every vehicle at
//   once (cflib's examples: hl_commander_swarm, sbs_swarm), then land(0.0, 2.0) and stop().
// - Swarm.reset_estimators (cflib/crazyflie/swarm.py, cflib/utils/reset_estimator.py): write
//   kalman.resetEstimation 1, 0.1 s, 0; then a "Kalman Variance" block of kalman.varPX/PY/PZ
//   (float) at 500 ms until max − min < 0.001 over the last 10 samples of every axis (the window
//   starts full of 1000). cflib has no timeout: a variance that never settles hangs the script.
// - TrajectoryMemory.write_data (24-byte chunks), define_trajectory, start_trajectory.
// - Crazyflie.close_link: commander.send_setpoint(0, 0, 0, 0), then the link closes.
#include <cmath>
#include <cstdio>
#include <string>

#include "../firmware/cflib_wire.hpp"
#include "serve_test_util.hpp"

namespace ns::sim {
namespace {

using namespace ns::cflib;

ServeConfig defaultServe(int vehicles) {
    const auto parsed = parseServeArgs({"--vehicles", std::to_string(vehicles)});
    EXPECT_TRUE(parsed.has_value());
    ServeConfig c = parsed.value_or(ServeConfig{});
    // Transport only: lockstep on the direct path instead of sockets and the real-time thread.
    c.udp_base_port = 0;
    c.radio = false;
    c.natnet.enabled = false;
    c.vrpn.enabled = false;
    return c;
}

// The swarm in lockstep, with each vehicle's answers kept until a request claims them.
struct SwarmRig {
    explicit SwarmRig(int vehicles)
        : rig(defaultServe(vehicles)), inbox(static_cast<std::size_t>(vehicles)) {}

    std::size_t size() const { return inbox.size(); }
    double now() { return rig.engine.time_s(); }
    void run(double seconds, const std::function<void()>& each_ms = nullptr) {
        for (int k = 0; k < static_cast<int>(seconds * 1000.0 + 0.5); ++k) {
            rig.engine.step(1);
            for (std::size_t i = 0; i < size(); ++i) {
                for (const crtp::Packet& p : rig.engine.takeDirect(i)) {
                    inbox[i].push_back(p);
                }
            }
            if (each_ms) {
                each_ms();
            }
        }
    }
    // The first kept answer of vehicle i on (port, channel) starting with `prefix`, removed.
    std::optional<Bytes> claim(std::size_t i, std::uint8_t port, std::uint8_t channel,
                               const Bytes& prefix) {
        auto& box = inbox[i];
        for (auto it = box.begin(); it != box.end(); ++it) {
            const Bytes b = payloadOf(*it);
            if (static_cast<std::uint8_t>(it->port()) == port && it->channel() == channel &&
                b.size() >= prefix.size() && std::equal(prefix.begin(), prefix.end(), b.begin())) {
                box.erase(it);
                return b;
            }
        }
        return std::nullopt;
    }
    // cflib's send_packet(pk, expected_reply): one request, waits up to cflib's 0.2 s resend
    // timer (no resend: an answer that needs one is a failure here).
    Bytes ask(std::size_t i, const crtp::Packet& request, const Bytes& expected) {
        rig.engine.post(i, request);
        for (int ms = 0; ms < 200; ++ms) {
            run(0.001);
            if (auto b = claim(i, static_cast<std::uint8_t>(request.port()), request.channel(),
                               expected)) {
                return *b;
            }
        }
        ADD_FAILURE() << "vehicle " << i << ": no answer on port " << int(request.port()) << " ch "
                      << int(request.channel());
        return {};
    }
    SimVehicleSnapshot snap(std::size_t i) { return rig.engine.snapshot(i); }

    test::Rig rig;
    std::vector<std::vector<crtp::Packet>> inbox;
};

// The replay interface of cflib_wire.hpp's stages, for one vehicle of the swarm.
struct Link {
    Bytes ask(const crtp::Packet& request, const Bytes& expected) {
        return swarm.ask(i, request, expected);
    }
    SwarmRig& swarm;
    std::size_t i;
};

bool down(const SimVehicleSnapshot& s) {
    return !s.motors_on && s.position_m.z() < 0.05;
}

// The answer nanoswarm gives a high-level command, [command, byte 1, byte 2, result]; stock
// crtp_commander_high_level.c answers nothing, cflib sends without expecting a reply.
std::uint8_t hlResult(SwarmRig& s, std::size_t i, const crtp::Packet& command) {
    const Bytes b = s.ask(i, command, {command.data[0]});
    EXPECT_EQ(b.size(), 4u);
    return b.size() == 4 ? b[3] : 0xFF;
}

TEST(ServeCflibSwarm, ParallelTakeoffReachesHalfAMetreInTwoSecondsThenLands) {
    SwarmRig s(4);
    s.run(0.5);  // cflib's connect takes about as long
    for (std::size_t i = 0; i < s.size(); ++i) {
        s.rig.engine.post(i, hlTakeoff(0.5f, 2.0f));  // parallel_safe: every link at once
    }
    std::vector<double> peak(s.size(), 0.0);
    s.run(2.0, [&] {
        for (std::size_t i = 0; i < s.size(); ++i) {
            peak[i] = std::max(peak[i], s.snap(i).position_m.z());
        }
    });
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double z = s.snap(i).position_m.z();
        std::printf("vehicle %zu: z %.3f m at 2.0 s, peak %.3f m\n", i, z, peak[i]);
        EXPECT_NEAR(z, 0.5, 0.05) << "vehicle " << i;
        EXPECT_LE(peak[i], 0.55) << "vehicle " << i;
        EXPECT_EQ(s.claim(i, kPortHl, 0, {7}).value_or(Bytes{}), (Bytes{7, 0, 0, 0}))
            << "vehicle " << i << ": the take-off was refused";
    }
    // sbs_swarm sleeps 3 s after the take-off: no detour above the height meanwhile either (old
    // firmware climbed to fsm.tkoffH 0.6 m first).
    s.run(1.0, [&] {
        for (std::size_t i = 0; i < s.size(); ++i) {
            peak[i] = std::max(peak[i], s.snap(i).position_m.z());
        }
    });
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_LE(peak[i], 0.55) << "vehicle " << i << " peak over the hover";
        EXPECT_NEAR(s.snap(i).position_m.z(), 0.5, 0.03) << "vehicle " << i << " hover";
    }
    for (std::size_t i = 0; i < s.size(); ++i) {
        s.rig.engine.post(i, hlLand(0.0f, 2.0f));
    }
    s.run(3.0);  // land(0, 2), then the motors stop on touchdown
    for (std::size_t i = 0; i < s.size(); ++i) {
        s.rig.engine.post(i, hlStop());
        EXPECT_TRUE(down(s.snap(i))) << "vehicle " << i << " z " << s.snap(i).position_m.z()
                                     << " motors " << s.snap(i).motors_on;
    }
}

// The last data packet of a block kept in vehicle i's inbox (older ones dropped).
std::optional<Bytes> lastData(SwarmRig& s, std::size_t i, std::uint8_t block) {
    std::optional<Bytes> last;
    while (auto d = s.claim(i, kPortLog, 2, {block})) {
        last = d;
    }
    return last;
}

// cfclient's Flight-tab "Motors" and main window's "Battery" blocks in a hover: the values the
// bars and labels show are in the stock units (PWM ratio 0..65535, volts, pm.c's state enum).
TEST(ServeCflibSwarm, CfclientMotorsAndBatteryBlocksCarryStockUnitsInAHover) {
    SwarmRig s(1);
    Link l{s, 0};
    const std::vector<TocEntry> log = logStage(l);
    auto id = [&](const char* name) {
        const TocEntry* e = findEntry(log, name);
        EXPECT_NE(e, nullptr) << name;
        return e ? e->id : std::uint16_t{0};
    };
    const std::vector<LogVar> motors = {
        {id("stabilizer.thrust"), kLogUint16}, {id("motor.m1"), kLogUint16},
        {id("motor.m2"), kLogUint16},          {id("motor.m3"), kLogUint16},
        {id("motor.m4"), kLogUint16},          {id("sys.canfly"), kLogUint8}};
    EXPECT_EQ(s.ask(0, logCreateV2(1, motors), {6, 1}), (Bytes{6, 1, 0}));
    EXPECT_EQ(s.ask(0, logStart(1, 100), {3, 1}), (Bytes{3, 1, 0}));
    const std::vector<LogVar> battery = {{id("pm.vbat"), kLogFloat}, {id("pm.state"), kLogInt8}};
    EXPECT_EQ(s.ask(0, logCreateV2(2, battery), {6, 2}), (Bytes{6, 2, 0}));
    EXPECT_EQ(s.ask(0, logStart(2, 1000), {3, 2}), (Bytes{3, 2, 0}));
    s.rig.engine.post(0, hlTakeoff(0.5f, 2.0f));
    s.run(3.0);
    const auto m = lastData(s, 0, 1);
    ASSERT_TRUE(m && m->size() == 15u);  // [block, u24 time, thrust, m1..m4 u16, canfly u8]
    double mean = 0.0;
    for (std::size_t at = 6; at < 14; at += 2) {
        const std::uint16_t pwm = le16(*m, at);
        EXPECT_GT(pwm, 10000) << "byte " << at << ": a hovering motor";
        EXPECT_LT(pwm, 60000) << "byte " << at;
        mean += pwm / 4.0;
    }
    // stabilizer.thrust is the collective command on the same PWM scale (stabilizer.c).
    EXPECT_NEAR(le16(*m, 4), mean, 0.15 * mean);
    EXPECT_EQ((*m)[14], 1) << "sys.canfly while flying";
    const auto b = lastData(s, 0, 2);
    ASSERT_TRUE(b && b->size() == 9u);  // [block, u24 time, vbat float, state int8]
    EXPECT_GT(leFloat(*b, 4), 3.0f);
    EXPECT_LT(leFloat(*b, 4), 4.3f);
    EXPECT_EQ((*b)[8], 0) << "pm.state: on battery";
    std::printf("hover: thrust %u, motors mean %.0f, vbat %.2f V\n", le16(*m, 4), mean,
                leFloat(*b, 4));
}

// The TOC ids of the names a helper uses: vehicle 0's TOCs fetched in full; the others asked
// only for the TOC info, whose CRC must match (cflib's TOC cache does the same).
struct Names {
    std::vector<TocEntry> log, param;
};
Names fetchNames(SwarmRig& s) {
    Link l0{s, 0};
    Names n{logStage(l0), paramStage(l0, false)};
    const Bytes log_info = l0.ask(cflibPacket(kPortLog, 0, {3}), {3});
    const Bytes param_info = l0.ask(cflibPacket(kPortParam, 0, {3}), {3});
    for (std::size_t i = 1; i < s.size(); ++i) {
        EXPECT_EQ(s.ask(i, cflibPacket(kPortLog, 0, {3}), {3}), log_info) << i;
        EXPECT_EQ(s.ask(i, cflibPacket(kPortParam, 0, {3}), {3}), param_info) << i;
    }
    return n;
}

// cflib's wait: the window of the last 10 samples per axis, pre-filled with 1000.
struct VarianceWait {
    std::array<std::vector<float>, 3> history{std::vector<float>(10, 1000.0f),
                                              std::vector<float>(10, 1000.0f),
                                              std::vector<float>(10, 1000.0f)};
    bool add(const std::array<float, 3>& v) {
        bool settled = true;
        for (int a = 0; a < 3; ++a) {
            history[a].erase(history[a].begin());
            history[a].push_back(v[a]);
            const auto [lo, hi] = std::minmax_element(history[a].begin(), history[a].end());
            settled = settled && (*hi - *lo) < 0.001f;
        }
        return settled;
    }
};

TEST(ServeCflibSwarm, ResetEstimatorsSettlesWithinTenSeconds) {
    SwarmRig s(2);
    const Names names = fetchNames(s);
    const TocEntry* reset = findEntry(names.param, "kalman.resetEstimation");
    ASSERT_NE(reset, nullptr);
    EXPECT_EQ(reset->type & 0x0F, kParamUint8);  // stock PARAM_UINT8
    std::vector<LogVar> vars;
    for (const char* v : {"kalman.varPX", "kalman.varPY", "kalman.varPZ"}) {
        const TocEntry* e = findEntry(names.log, v);
        ASSERT_NE(e, nullptr) << v;
        EXPECT_EQ(e->type, kLogFloat) << v;
        vars.push_back({e->id, kLogFloat});
    }
    auto resets = [&](std::size_t i) {
        return s.rig.with(i,
                          [](SimVehicle& v) { return v.router().stockCompat().estimatorResets(); });
    };
    std::vector<std::uint32_t> resets_before;
    for (std::size_t i = 0; i < s.size(); ++i) {
        resets_before.push_back(resets(i));
    }
    for (std::size_t i = 0; i < s.size(); ++i) {  // parallel_safe: every vehicle, then the wait
        EXPECT_EQ(s.ask(i, paramWrite(reset->id, {1}), lohi(reset->id)),
                  (cat(lohi(reset->id), {1})));
    }
    s.run(0.1);
    const double t0 = s.now();
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(s.ask(i, paramWrite(reset->id, {0}), lohi(reset->id)),
                  (cat(lohi(reset->id), {0})));
        EXPECT_EQ(s.ask(i, logCreateV2(1, vars), {6, 1}), (Bytes{6, 1, 0}));  // SyncLogger
        EXPECT_EQ(s.ask(i, logStart(1, 500), {3, 1}), (Bytes{3, 1, 0}));
    }
    std::vector<VarianceWait> wait(s.size());
    std::vector<double> settled_s(s.size(), -1.0);
    std::vector<float> first(s.size(), -1.0f), last(s.size(), -1.0f);
    while (s.now() - t0 < 10.0 && std::count(settled_s.begin(), settled_s.end(), -1.0) > 0) {
        s.run(0.01);
        for (std::size_t i = 0; i < s.size(); ++i) {
            while (const auto d = s.claim(i, kPortLog, 2, {1})) {
                ASSERT_EQ(d->size(), 16u);  // [block, u24 time, 3 floats]
                const std::array<float, 3> v = {leFloat(*d, 4), leFloat(*d, 8), leFloat(*d, 12)};
                first[i] = first[i] < 0.0f ? v[0] : first[i];
                last[i] = v[0];
                if (wait[i].add(v) && settled_s[i] < 0.0) {
                    settled_s[i] = s.now() - t0;
                }
            }
        }
    }
    for (std::size_t i = 0; i < s.size(); ++i) {
        std::printf("vehicle %zu: settled after %.2f s (varPX %.3g -> %.3g)\n", i, settled_s[i],
                    first[i], last[i]);
        EXPECT_GT(settled_s[i], 0.0) << "vehicle " << i << ": cflib would wait for ever";
        EXPECT_LT(settled_s[i], 10.0) << "vehicle " << i;
        EXPECT_GT(last[i], 0.0f) << "a variance";
        EXPECT_EQ(resets(i), resets_before[i] + 1)
            << "the write of 1 resets the estimator, 0 does not";
        // SyncLogger's exit: stop and delete the block.
        EXPECT_EQ(s.ask(i, logStop(1), {4, 1}), (Bytes{4, 1, 0}));
        EXPECT_EQ(s.ask(i, logDelete(1), {2, 1}), (Bytes{2, 1, 0}));
    }
}

// One run of a cflib script: takeoff(0.5, 2), hover, land(0, 2) until touchdown. Returns false
// (with a failure) when the take-off is refused or the vehicle never lands.
bool flyAndLand(SwarmRig& s) {
    EXPECT_EQ(hlResult(s, 0, hlTakeoff(0.5f, 2.0f)), 0) << "take-off refused";
    s.run(3.0);
    EXPECT_GT(s.snap(0).position_m.z(), 0.4);
    s.rig.engine.post(0, hlLand(0.0f, 2.0f));
    s.run(2.0);
    for (int ms = 0; ms < 3000; ++ms) {
        if (down(s.snap(0))) {
            return true;
        }
        s.run(0.001);
    }
    ADD_FAILURE() << "never landed";
    return false;
}

// Crazyflie.close_link after a high-level landing, at several delays after touchdown. The script
// runs twice, as a user re-runs it; the second run first hands the priority back to the
// high-level commander (send_notify_setpoint_stop, see the disabled test below for why). Old
// firmware kept the attitude reference of the first session, and the second close_link's zero
// RPYT lifted the landed vehicle (docs/protocol.md: when the motors may start).
TEST(ServeCflibSwarm, CloseLinkAfterAHighLevelLandingKeepsTheVehicleDown) {
    for (double delay_s : {0.1, 5.0}) {
        SwarmRig s(1);
        s.run(0.5);
        ASSERT_TRUE(flyAndLand(s));
        s.rig.engine.post(0, closeLinkSetpoint());
        s.run(3.0);  // the next run of the script: a new link
        s.rig.engine.post(0, notifySetpointStop());
        ASSERT_TRUE(flyAndLand(s));
        s.run(delay_s);
        s.rig.engine.post(0, closeLinkSetpoint());  // then the link is gone: nothing more
        double max_z = 0.0;
        bool motors = false;
        s.run(3.0, [&] {
            const SimVehicleSnapshot v = s.snap(0);
            max_z = std::max(max_z, v.position_m.z());
            motors = motors || v.motors_on;
        });
        EXPECT_LT(max_z, 0.05) << "delay " << delay_s << " s: a landed vehicle took off";
        EXPECT_FALSE(motors) << "delay " << delay_s << " s: motors started";
    }
}

// A second run of a script after the first run's close_link: its zero RPYT took the low-level
// priority, and current stock firmware (commander.c since 2023) keeps it until a
// notify-setpoint-stop, so a high-level take-off is accepted but not flown. nanoswarm does the
// same, and says why on the console; after notify-setpoint-stop the script flies.
TEST(ServeCflibSwarm, AfterCloseLinkATakeoffWaitsForNotifySetpointStopAndSaysWhy) {
    SwarmRig s(1);
    s.run(0.5);
    ASSERT_TRUE(flyAndLand(s));
    s.rig.engine.post(0, closeLinkSetpoint());
    s.run(3.0);
    EXPECT_EQ(hlResult(s, 0, hlTakeoff(0.5f, 2.0f)), 0);
    s.run(2.5);
    EXPECT_TRUE(down(s.snap(0))) << "flew under the low-level priority";
    std::string console;
    for (const crtp::Packet& p : s.inbox[0]) {
        if (static_cast<std::uint8_t>(p.port()) == 0) {
            const Bytes b = payloadOf(p);
            console.append(b.begin(), b.end());
        }
    }
    EXPECT_NE(console.find("notify-setpoint-stop"), std::string::npos) << console;
    s.rig.engine.post(0, notifySetpointStop());  // the waiting take-off goes ahead now
    s.run(3.0);
    EXPECT_GT(s.snap(0).position_m.z(), 0.4);
    s.rig.engine.post(0, hlLand(0.0f, 2.0f));
    s.run(3.0);
    EXPECT_TRUE(down(s.snap(0)));
}

// x(t) = 0.075 t² − 0.025 t³ over 2 s: 0.1 m forward, at rest at both ends.
Bytes forwardPiece() {
    std::array<std::array<float, 8>, 4> axes{};
    axes[0][2] = 0.075f;
    axes[0][3] = -0.025f;
    return packPiece(axes, 2.0f);
}

TEST(ServeCflibSwarm, TrajectoryUploadDefineAndStartAsCflibExamplesDo) {
    SwarmRig s(1);
    Link l{s, 0};
    std::optional<std::uint8_t> mem;
    for (const MemoryEntry& m : memoryStage(l)) {
        mem = m.type == 0x12 ? std::optional(m.id) : mem;  // MEM_TYPE_TRAJ
    }
    ASSERT_TRUE(mem);
    const Bytes data = forwardPiece();
    for (std::uint32_t at = 0; at < data.size(); at += 24) {  // TrajectoryMemory.write_data
        Bytes head = {*mem};
        put32(head, at);
        Bytes pk = head;
        pk.insert(pk.end(), data.begin() + at,
                  data.begin() + std::min<std::size_t>(data.size(), at + 24));
        EXPECT_EQ(s.ask(0, cflibPacket(kPortMem, 2, pk), head), cat(head, {0})) << at;
    }
    // The radio link polls every 10 ms as cflib's does, so the high-level link watchdog
    // (cmdrWdt.hlLink) sees a live link throughout.
    int ms = 0;
    const auto polls = [&] {
        if (++ms % 10 == 0) {
            s.rig.engine.post(0, crtp::makePollPacket());
        }
    };
    s.run(0.5, polls);  // the estimator settles while cflib connects
    ASSERT_EQ(hlResult(s, 0, hlTakeoff(0.5f, 2.0f)), 0) << "take-off refused";
    s.run(6.0, polls);  // the hover settles: the relative start is the setpoint, not the drift
    const Vec3d before = s.snap(0).position_m;
    ASSERT_EQ(hlResult(s, 0, hlDefineTrajectory(1, 0, 1)), 0) << "define_trajectory refused";
    EXPECT_EQ(hlResult(s, 0, hlStartTrajectory2(1, 1.0f, true)), 0);
    s.run(1.0, polls);  // half-way along the piece: x(1 s) = 0.05 m
    const double mid = s.snap(0).position_m.x() - before.x();
    std::printf("trajectory: x %.4f m at 1 s (piece 0.0500)\n", mid);
    EXPECT_NEAR(mid, 0.05, 0.03);
    s.run(2.0, polls);  // the piece ended at 2 s; the vehicle hovers at its end
    const Vec3d after = s.snap(0).position_m;
    std::printf("trajectory: x %.4f m at 3 s (end 0.1000)\n", after.x() - before.x());
    EXPECT_NEAR(after.x() - before.x(), 0.1, 0.01);
    EXPECT_NEAR(after.z(), before.z(), 0.05);
}

}  // namespace
}  // namespace ns::sim
