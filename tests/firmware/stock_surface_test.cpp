// The stock names bitcraze's clients use (docs/stock-surface.md), through the CRTP router as
// cfclient and cflib reach them: the TOCs carry each name with the stock type byte, cfclient's
// Motors block delivers uint16 PWM, cflib's reset_estimator wait converges with poses and not
// without, system.taskDump prints, health.startPropTest refuses in flight and runs on the ground.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <string>

#include "core/math/quaternion.hpp"
#include "crtp_test_fixture.hpp"

namespace ns::fw {
namespace {

using crtp::LogType;
using test::RouterFixture;
using test::groundPose;
namespace pt = crtp::param_type;

std::map<std::string, std::pair<std::uint16_t, std::uint8_t>> paramToc(RouterFixture& f) {
    std::map<std::string, std::pair<std::uint16_t, std::uint8_t>> toc;
    const auto info = crtp::decodeParamTocInfo(*f.exchange(crtp::encodeParamTocInfoRequest()));
    EXPECT_TRUE(info);
    for (std::uint16_t id = 0; info && id < info->count; ++id) {
        const auto item =
            crtp::decodeParamTocItem(*f.exchange(crtp::encodeParamTocItemRequest(id)));
        EXPECT_TRUE(item && item->found) << id;
        toc[std::string(item->item.group.view()) + "." + std::string(item->item.name.view())] = {
            id, item->item.type};
    }
    return toc;
}

std::map<std::string, std::pair<std::uint16_t, std::uint8_t>> logToc(RouterFixture& f) {
    std::map<std::string, std::pair<std::uint16_t, std::uint8_t>> toc;
    const auto info = crtp::decodeLogTocInfo(*f.exchange(crtp::encodeLogTocInfoRequest()));
    EXPECT_TRUE(info);
    for (std::uint16_t id = 0; info && id < info->count; ++id) {
        const auto item = crtp::decodeLogTocItem(*f.exchange(crtp::encodeLogTocItemRequest(id)));
        EXPECT_TRUE(item && item->found) << id;
        toc[std::string(item->item.group.view()) + "." + std::string(item->item.name.view())] = {
            id, item->item.type};
    }
    return toc;
}

void writeUint8(RouterFixture& f, const char* group, const char* name, std::uint8_t value) {
    const int id = f.router.paramTable().find(group, name);
    ASSERT_GE(id, 0) << group << "." << name;
    crtp::ParamValue v;
    v.size = 1;
    v.bytes[0] = value;
    ASSERT_TRUE(f.exchange(*crtp::encodeParamWrite(static_cast<std::uint16_t>(id), v)));
}

std::string consoleText(RouterFixture& f) {
    std::string text;
    for (const crtp::Packet& p : f.take(crtp::Port::Console, 0)) {
        text += std::string(crtp::decodeConsole(p)->view());
    }
    return text;
}

void takeOff(RouterFixture& f) {
    f.tickWithPose(200, groundPose());
    crtp::HlTakeoffLand2 t;
    t.height_m = 0.5f;
    t.duration_s = 2.0f;
    const auto reply = f.exchange(crtp::encodeHlTakeoff2(t));
    ASSERT_TRUE(reply);
    f.tickWithPose(500, groundPose());
    ASSERT_NE(f.vehicle.state(), FlightState::Idle);
    ASSERT_GT(f.vehicle.motorCommands()[0], 0.0f);
}

TEST(StockSurface, ParamTocHasTheStockNamesWithTheStockTypes) {
    RouterFixture f;
    const auto toc = paramToc(f);
    const std::uint8_t ro_u8 = pt::kUint8 | pt::kReadOnly;
    for (const char* n : {"deck.bcZRanger", "deck.bcZRanger2", "deck.bcFlow", "deck.bcFlow2",
                          "deck.bcLighthouse4", "deck.bcLoco", "deck.bcDWM1000", "deck.bcLedRing",
                          "deck.bcColorLedBot", "deck.bcColorLedTop"}) {
        ASSERT_TRUE(toc.count(n)) << n;
        EXPECT_EQ(toc.at(n).second, ro_u8) << n;
        // No deck attached: 0, and a client cannot change that.
        const auto r =
            crtp::decodeParamReadReply(*f.exchange(crtp::encodeParamReadRequest(toc.at(n).first)));
        ASSERT_TRUE(r);
        EXPECT_EQ(r->value.size, 1u);
        EXPECT_EQ(r->value.bytes[0], 0);
    }
    for (const char* n : {"kalman.resetEstimation", "system.taskDump", "health.startPropTest",
                          "health.startBatTest", "system.storageStats", "system.assertInfo",
                          "stabilizer.controller", "stabilizer.estimator"}) {
        ASSERT_TRUE(toc.count(n)) << n;
        EXPECT_EQ(toc.at(n).second, pt::kUint8) << n;
    }
}

TEST(StockSurface, DeckFlagsAreReadOnly) {
    RouterFixture f;
    const int id = f.router.paramTable().find("deck", "bcFlow2");
    ASSERT_GE(id, 0);
    crtp::ParamValue v;
    v.size = 1;
    v.bytes[0] = 1;
    f.send(*crtp::encodeParamWrite(static_cast<std::uint16_t>(id), v));
    EXPECT_TRUE(f.take(crtp::Port::Param).empty());  // read-only: silent, as the other RO params
    EXPECT_EQ(f.router.serviceParams().deck_none, 0);
}

TEST(StockSurface, LogTocHasTheStockNamesWithTheStockTypes) {
    RouterFixture f;
    const auto toc = logToc(f);
    auto type = [&](const char* n) {
        EXPECT_TRUE(toc.count(n)) << n;
        return toc.count(n) ? static_cast<LogType>(toc.at(n).second) : LogType::Fp16;
    };
    for (const char* n : {"motor.m1", "motor.m2", "motor.m3", "motor.m4"}) {
        EXPECT_EQ(type(n), LogType::Uint16) << n;
    }
    for (const char* n : {"motor.f1", "motor.f2", "motor.f3", "motor.f4"}) {
        EXPECT_EQ(type(n), LogType::Float) << n;  // the newtons under their own names
    }
    for (const char* n : {"sys.canfly", "sys.isFlying", "sys.isTumbled", "health.motorPass"}) {
        EXPECT_EQ(type(n), LogType::Uint8) << n;
    }
    for (const char* n : {"kalman.varPX", "kalman.varPY", "kalman.varPZ", "stabilizer.thrust",
                          "kalman.varX", "kalman.varY", "kalman.varZ"}) {
        EXPECT_EQ(type(n), LogType::Float) << n;
    }
    EXPECT_EQ(type("health.motorTestCount"), LogType::Uint16);
}

// cfclient's Flight tab: stabilizer.thrust fetched as uint16, motor.m1..m4 and sys.canfly with
// the TOC's own type (what cflib does for a variable added without a type), supervisor.info.
TEST(StockSurface, CfclientMotorsBlockDeliversUint16Pwm) {
    RouterFixture f;
    const auto toc = logToc(f);
    std::vector<crtp::LogBlockVar> vars;
    auto add = [&](const char* n, std::optional<LogType> fetch) {
        const auto [id, stored] = toc.at(n);
        crtp::LogBlockVar v;
        v.var_id = id;
        const auto st = static_cast<LogType>(stored);
        v.format = crtp::LogBlockVar::makeFormat(fetch.value_or(st), st);
        vars.push_back(v);
    };
    add("stabilizer.thrust", LogType::Uint16);
    for (const char* n : {"motor.m1", "motor.m2", "motor.m3", "motor.m4", "sys.canfly"}) {
        add(n, std::nullopt);
    }
    add("supervisor.info", std::nullopt);
    const auto created =
        crtp::decodeLogControlReply(*f.exchange(*crtp::encodeLogCreateBlock(7, vars)));
    ASSERT_TRUE(created);
    EXPECT_EQ(created->result, 0);  // accepted: every name is in the TOC
    takeOff(f);
    f.take(crtp::Port::Log, 2);
    ASSERT_EQ(crtp::decodeLogControlReply(*f.exchange(*crtp::encodeLogStartBlock(7, 100)))->result,
              0);
    std::vector<crtp::Packet> data;
    for (int i = 0; i < 150 && data.empty(); ++i) {
        f.tickWithPose(1, groundPose());
        data = f.take(crtp::Port::Log, 2);
    }
    ASSERT_EQ(data.size(), 1u);
    const auto d = crtp::decodeLogData(data.back());
    ASSERT_TRUE(d);
    ASSERT_EQ(d->values.size, 2u + 4u * 2u + 1u + 2u);  // uint16 ×5, uint8, uint16
    const std::uint8_t* b = d->values.bytes.data();
    auto u16 = [&](int at) { return static_cast<int>(b[at] | (b[at + 1] << 8)); };
    const ServiceLogFrame& s = f.router.serviceLog();  // what that tick sampled
    const int expected[4] = {s.motor_m1, s.motor_m2, s.motor_m3, s.motor_m4};
    for (int i = 0; i < 4; ++i) {
        EXPECT_GT(u16(2 + 2 * i), 1000) << i;
        EXPECT_EQ(u16(2 + 2 * i), expected[i]) << i;
    }
    EXPECT_NEAR(u16(0), s.stab_thrust, 1.0f);
    EXPECT_EQ(b[10], 1);  // sys.canfly: armed, a fresh pose
    EXPECT_TRUE(u16(11) & crtp::supervisor_bits::kCanFly);
    EXPECT_EQ(f.router.serviceLog().sys_is_flying, 1);
    EXPECT_EQ(f.router.serviceLog().sys_is_tumbled, 0);
}

TEST(StockSurface, MotorPwmIsTheThrustFractionAndCanflyFollowsTheSupervisor) {
    RouterFixture f;
    f.tick(20);
    EXPECT_EQ(f.router.serviceLog().sys_canfly, 0);  // no pose
    EXPECT_EQ(f.router.serviceLog().motor_m1, 0);
    f.tickWithPose(200, groundPose());
    EXPECT_EQ(f.router.serviceLog().sys_canfly, 1);
    EXPECT_EQ(f.router.serviceLog().sys_is_flying, 0);
    // In the air: each motor's thrust as a fraction of allocation.motor_max_N, 0..65535.
    takeOff(f);
    f.router.tick();  // fills the log from the motor commands of the last vehicle tick
    const float max_N = f.vehicle.params().allocation.motor_max_N;
    const std::array<float, 4>& m = f.vehicle.motorCommands();
    const ServiceLogFrame& s = f.router.serviceLog();
    const int pwm[4] = {s.motor_m1, s.motor_m2, s.motor_m3, s.motor_m4};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_GT(m[i], 0.0f);
        EXPECT_NEAR(pwm[i], m[i] / max_N * 65535.0f, 0.5f) << i;
    }
}

// cflib's reset_estimator: write 1, 0.1 s, write 0, then a 500 ms block of varPX/PY/PZ until
// max - min < 0.001 over the last 10 samples (window pre-filled with 1000).
struct VarianceWait {
    std::array<std::vector<float>, 3> hist;
    bool converged() const {
        for (const auto& h : hist) {
            if (h.size() < 10) {
                return false;
            }
            const auto [lo, hi] = std::minmax_element(h.end() - 10, h.end());
            if (!(*hi - *lo < 0.001f)) {
                return false;
            }
        }
        return true;
    }
    void sample(const ServiceLogFrame& s) {
        hist[0].push_back(s.kalman_var_px);
        hist[1].push_back(s.kalman_var_py);
        hist[2].push_back(s.kalman_var_pz);
    }
};

// Returns the samples (500 ms apart) it took to converge, or -1 within max_samples.
int waitForEstimator(RouterFixture& f, bool poses, int max_samples) {
    writeUint8(f, "kalman", "resetEstimation", 1);
    for (int i = 0; i < 100; ++i) {
        poses ? f.tickWithPose(1, groundPose()) : f.tick();
    }
    writeUint8(f, "kalman", "resetEstimation", 0);
    VarianceWait w;
    for (int s = 1; s <= max_samples; ++s) {
        poses ? f.tickWithPose(500, groundPose()) : f.tick(500);
        w.sample(f.router.serviceLog());
        if (w.converged()) {
            return s;
        }
    }
    return -1;
}

TEST(StockSurface, ResetEstimationResetsAndTheVarianceConvergesWithPoses) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    const float before = f.router.serviceLog().kalman_var_px;
    EXPECT_LT(before, 0.1f);  // settled on the poses
    writeUint8(f, "kalman", "resetEstimation", 1);
    EXPECT_EQ(f.router.serviceParams().kalman_reset, 1);
    f.tick();
    EXPECT_EQ(f.router.serviceParams().kalman_reset, 0);  // cleared itself, as stock
    EXPECT_EQ(f.router.stockCompat().estimatorResets(), 1u);
    EXPECT_GT(f.router.serviceLog().kalman_var_x, 1000.0f);  // 100 m prior, as stock
    EXPECT_GT(f.router.serviceLog().kalman_var_px, 0.9f);
    // The estimate restarts at the next pose instead of filtering its way there: 5 cm away,
    // it is there at the first position step (without a reset it would lag behind).
    PoseMeasurement moved = groundPose();
    moved.position_m.x() = 0.05f;
    f.tickWithPose(25, moved);
    EXPECT_NEAR(f.vehicle.positionEstimate().x(), 0.05f, 1e-5f);
    EXPECT_LT(f.router.serviceLog().kalman_var_x, 1e-3f);

    const int samples = waitForEstimator(f, true, 40);
    EXPECT_GE(samples, 10);  // cflib needs 10 real samples
    EXPECT_LE(samples, 12);
}

// gyro.* in stock's unit: deg/s (the PID-tuning rate plots compare it with controller.*Rate).
TEST(StockSurface, GyroIsLoggedInDegreesPerSecond) {
    RouterFixture f;
    ImuSample s = test::restingImu();
    s.gyro_rad_s = Vec3(1.0f, 0.0f, -0.5f);
    for (int i = 0; i < 200; ++i) {
        f.router.tick();
        f.vehicle.tick(s);
    }
    EXPECT_NEAR(f.vehicle.telemetry().gyro_x, 57.29578f, 0.01f);
    EXPECT_NEAR(f.vehicle.telemetry().gyro_z, -28.64789f, 0.01f);
    EXPECT_STREQ(findLogVar("gyro.x")->unit, "deg/s");
}

// The control for the test above: without the reset the same pose step is filtered.
// Stock logs pitch with the legacy sign (kalman_core.c negates it): nose up is positive, in
// stateEstimate.pitch and stabilizer.pitch alike; att.pitch stays right-handed.
TEST(StockSurface, PitchHasTheStockLegacySign) {
    RouterFixture f;
    PoseMeasurement nose_up = groundPose();
    nose_up.attitude_mv = eulerToQuat(0.0f, -0.2f, 0.0f);  // +x tilted towards +z
    nose_up.has_attitude = true;
    f.tickWithPose(300, nose_up);
    const TelemetryFrame& t = f.vehicle.telemetry();
    EXPECT_LT(t.att_pitch, -0.1f);
    EXPECT_GT(t.est_pitch_deg, 5.0f);
    EXPECT_NEAR(t.est_pitch_deg, -t.att_pitch * 57.29578f, 1e-3f);
    EXPECT_GT(f.router.serviceLog().stab_pitch, 5.0f);
}

TEST(StockSurface, WithoutAResetAPoseStepIsFiltered) {
    RouterFixture f;
    f.tickWithPose(300, groundPose());
    PoseMeasurement moved = groundPose();
    moved.position_m.x() = 0.05f;
    f.tickWithPose(25, moved);
    EXPECT_GT(std::fabs(f.vehicle.positionEstimate().x() - 0.05f), 1e-3f);
}

TEST(StockSurface, WithoutPosesTheVarianceNeverConverges) {
    RouterFixture f;
    f.tick(100);
    EXPECT_EQ(waitForEstimator(f, false, 60), -1);
    EXPECT_GT(f.router.serviceLog().kalman_var_px, 5.0f);  // grew for 30 s
}

TEST(StockSurface, PosesThatStopMakeTheVarianceGrowAgain) {
    RouterFixture f;
    EXPECT_GE(waitForEstimator(f, true, 40), 10);
    const float settled = f.router.serviceLog().kalman_var_px;
    f.tick(2000);
    EXPECT_GT(f.router.serviceLog().kalman_var_px, settled + 0.4f);
}

TEST(StockSurface, ResetEstimationIsRefusedInFlight) {
    RouterFixture f;
    takeOff(f);
    consoleText(f);
    writeUint8(f, "kalman", "resetEstimation", 1);
    f.tickWithPose(200, groundPose());
    EXPECT_EQ(f.router.serviceParams().kalman_reset, 0);
    EXPECT_EQ(f.router.stockCompat().estimatorResets(), 0u);
    EXPECT_FALSE(f.vehicle.failsafeActive());  // the estimate kept flying the vehicle
    EXPECT_NE(f.vehicle.state(), FlightState::Idle);
    EXPECT_NE(consoleText(f).find("KALMAN: estimator reset refused in flight"), std::string::npos);
}

TEST(StockSurface, TaskDumpPrintsTheLoopRates) {
    RouterFixture f;
    f.tick(1000);
    consoleText(f);
    writeUint8(f, "system", "taskDump", 1);
    f.tick(20);
    EXPECT_EQ(f.router.serviceParams().task_dump, 0);
    const std::string text = consoleText(f);
    EXPECT_NE(text.find("SYSLOAD: Task dump\n"), std::string::npos) << text;
    EXPECT_NE(text.find("SYSLOAD: Rate[Hz]\tRuns\tName\n"), std::string::npos) << text;
    // Since boot (1000 vehicle ticks): the 1 kHz, 500 Hz and 100 Hz loops, the motor writes
    // (one more: the stop at start-up), no log block running.
    EXPECT_NE(text.find("SYSLOAD: 1000.00 \t1000 \timu+filters\n"), std::string::npos) << text;
    EXPECT_NE(text.find("SYSLOAD: 500.00 \t500 \tattitude\n"), std::string::npos) << text;
    EXPECT_NE(text.find("SYSLOAD: 100.00 \t100 \tposition\n"), std::string::npos) << text;
    EXPECT_NE(text.find("SYSLOAD: 501.00 \t501 \tmotors\n"), std::string::npos) << text;
    EXPECT_NE(text.find("SYSLOAD: 0.00 \t0 \tlogTx\n"), std::string::npos) << text;

    // A second dump measures since the first: 2 s later, still the same rates.
    f.tick(2000);
    consoleText(f);
    writeUint8(f, "system", "taskDump", 1);
    f.tick(20);
    const std::string again = consoleText(f);
    EXPECT_NE(again.find("SYSLOAD: 1000.00 \t3020 \timu+filters\n"), std::string::npos) << again;
    EXPECT_NE(again.find("SYSLOAD: 100.00 \t302 \tposition\n"), std::string::npos) << again;
}

// cfclient's shipped log configurations (src/cfclient/configs/log/PID_tuning/*.json and the
// stabilizer one): each block is accepted as a whole, fetched as float at its 10 ms period.
TEST(StockSurface, CfclientPidTuningLogConfigurationsAreAccepted) {
    RouterFixture f;
    const auto toc = logToc(f);
    const std::vector<std::vector<const char*>> configs = {
        {"controller.pitch", "controller.roll", "controller.yaw", "stateEstimate.pitch",
         "stateEstimate.roll", "stateEstimate.yaw"},
        {"controller.pitchRate", "controller.rollRate", "controller.yawRate", "gyro.x", "gyro.y",
         "gyro.z"},
        {"posCtl.targetX", "posCtl.targetY", "posCtl.targetZ", "stateEstimate.x", "stateEstimate.y",
         "stateEstimate.z"},
        {"posCtl.targetVX", "posCtl.targetVY", "posCtl.targetVZ", "stateEstimate.vx",
         "stateEstimate.vy", "stateEstimate.vz"},
        {"stabilizer.roll", "stabilizer.pitch", "stabilizer.yaw"},
        {"controller.cmd_thrust", "controller.cmd_roll", "controller.cmd_pitch",
         "controller.cmd_yaw"},
    };
    std::uint8_t block = 20;
    for (const auto& names : configs) {
        std::vector<crtp::LogBlockVar> vars;
        for (const char* n : names) {
            ASSERT_TRUE(toc.count(n)) << n;
            EXPECT_EQ(static_cast<LogType>(toc.at(n).second), LogType::Float) << n;
            crtp::LogBlockVar v;
            v.var_id = toc.at(n).first;
            v.format = crtp::LogBlockVar::makeFormat(LogType::Float, LogType::Float);
            vars.push_back(v);
        }
        const auto r =
            crtp::decodeLogControlReply(*f.exchange(*crtp::encodeLogCreateBlock(block, vars)));
        ASSERT_TRUE(r);
        EXPECT_EQ(r->result, 0) << names.front();
        EXPECT_EQ(
            crtp::decodeLogControlReply(*f.exchange(*crtp::encodeLogStartBlock(block, 10)))->result,
            0);
        ++block;
    }
    takeOff(f);
    // In the air the targets are the position loop's: posCtl.targetZ is ctrltarget.z.
    f.router.tick();
    const ServiceLogFrame& s = f.router.serviceLog();
    EXPECT_EQ(s.pos_target_z, f.vehicle.telemetry().des_z);
    EXPECT_GT(s.pos_target_z, 0.0f);
    EXPECT_NEAR(s.ctl_cmd_thrust, s.stab_thrust, 1.0f);
    EXPECT_EQ(s.kalman_state_z, f.vehicle.telemetry().est_z);
    for (const char* n : {"kalman.stateX", "kalman.stateY", "kalman.stateZ"}) {
        EXPECT_EQ(static_cast<LogType>(toc.at(n).second), LogType::Float) << n;
    }
}

// cfclient's Tuning tab: the rate loop's P gains are a second name of pidRate.*Kp; the terms
// this stack's PID does not have read 0 and keep 0.
TEST(StockSurface, TuningTabNamesAliasOrStayZero) {
    RouterFixture f;
    const auto toc = paramToc(f);
    auto writeFloat = [&](const char* n, float value) {
        crtp::ParamValue v;
        v.size = 4;
        std::memcpy(v.bytes.data(), &value, 4);
        const auto reply = f.exchange(*crtp::encodeParamWrite(toc.at(n).first, v));
        EXPECT_TRUE(reply) << n;
        const auto echo = crtp::decodeParamWriteReply(*reply);
        float kept = -1.0f;
        std::memcpy(&kept, echo->value.bytes.data(), 4);
        return kept;
    };
    EXPECT_EQ(writeFloat("pid_rate.roll_kp", 123.0f), 123.0f);
    EXPECT_EQ(f.vehicle.params().euler_pid.rate_kp[0], 123.0f);
    for (const char* n : {"pid_rate.roll_ki", "pid_rate.pitch_kd", "pid_attitude.yaw_kd",
                          "posCtlPid.zKd", "velCtlPid.vxKd", "velCtlPid.vyKFF"}) {
        ASSERT_TRUE(toc.count(n)) << n;
        EXPECT_EQ(toc.at(n).second, pt::kFloat) << n;
        EXPECT_EQ(writeFloat(n, 2.5f), 0.0f) << n;  // refused; the reply tells the kept 0
    }
    EXPECT_EQ(toc.at("posCtlPid.thrustBase").second, pt::kUint16);
    for (const char* n : {"pid_attitude.roll_kp", "posCtlPid.xKp", "velCtlPid.vzKi"}) {
        EXPECT_EQ(toc.at(n).second, pt::kFloat) << n;  // this stack's Euler-PID gains
    }
}

// cflib's PositionHlCommander(controller=...) and the examples write stabilizer.controller
// ("1" PID, "2" Mellinger) and stabilizer.estimator ("2" EKF).
TEST(StockSurface, StabilizerControllerSelectsTheNearestControllerHere) {
    RouterFixture f;
    f.tickWithPose(100, groundPose());
    consoleText(f);
    writeUint8(f, "stabilizer", "controller", 1);
    f.tickWithPose(2, groundPose());
    EXPECT_EQ(f.vehicle.controller(), ControllerKind::EulerPid);
    EXPECT_NE(consoleText(f).find("STAB: stabilizer.controller 1 -> ctrl.type euler-pid"),
              std::string::npos);
    writeUint8(f, "stabilizer", "controller", 2);
    f.tickWithPose(2, groundPose());
    EXPECT_EQ(f.vehicle.controller(), ControllerKind::Nanoswarm);
    writeUint8(f, "stabilizer", "controller", 3);  // INDI
    f.take(crtp::Port::Param);
    f.tickWithPose(20, groundPose());
    EXPECT_EQ(f.router.serviceParams().stock_controller, 2);  // kept, and pushed back:
    const int id = f.router.paramTable().find("stabilizer", "controller");
    bool pushed = false;
    for (const crtp::Packet& p : f.take(crtp::Port::Param)) {
        const auto u = crtp::decodeParamValueUpdated(p);
        pushed = pushed || (u && u->id == id && u->value.bytes[0] == 2);
    }
    EXPECT_TRUE(pushed);
    EXPECT_NE(consoleText(f).find("controller 3 refused: INDI is not available"),
              std::string::npos);
    // ctrl.type written directly shows up here.
    f.vehicle.selectController(ControllerKind::EulerPid);
    f.tickWithPose(2, groundPose());
    EXPECT_EQ(f.router.serviceParams().stock_controller, 1);
    // In flight the controller stays.
    f.vehicle.selectController(ControllerKind::Nanoswarm);
    takeOff(f);
    consoleText(f);
    writeUint8(f, "stabilizer", "controller", 1);
    f.tickWithPose(2, groundPose());
    EXPECT_EQ(f.vehicle.controller(), ControllerKind::Nanoswarm);
    EXPECT_EQ(f.router.serviceParams().stock_controller, 0);
    EXPECT_NE(consoleText(f).find("controller 1 refused: in flight"), std::string::npos);
    // One estimator: 1 (complementary) stays, a write of 2 (EKF) is refused.
    writeUint8(f, "stabilizer", "estimator", 2);
    EXPECT_EQ(f.router.serviceParams().stock_estimator, 1);
}

// cfclient's other Console-tab buttons: each write gets its console answer and clears itself.
TEST(StockSurface, ConsoleButtonsAnswerOnTheConsole) {
    RouterFixture f;
    f.tick(10);
    consoleText(f);
    writeUint8(f, "health", "startBatTest", 1);
    writeUint8(f, "system", "storageStats", 1);
    writeUint8(f, "system", "assertInfo", 1);
    writeUint8(f, "led", "bitmask", 255);  // cflib's sbs_swarm.py light check
    f.tick(5);
    const std::string text = consoleText(f);
    EXPECT_NE(text.find("HEALTH: battery test not available"), std::string::npos) << text;
    EXPECT_NE(text.find("STORAGE: no persistent storage"), std::string::npos) << text;
    EXPECT_NE(text.find("SYS: No assert information"), std::string::npos) << text;
    EXPECT_NE(text.find("LED: bitmask 0xFF (this vehicle drives no LEDs)"), std::string::npos);
    EXPECT_EQ(f.router.serviceParams().bat_test, 0);
    EXPECT_EQ(f.hal.last, (std::array<float, 4>{}));  // no motor moved
}

// An airframe whose accelerometer answers the motors: each motor tilts it on its legs, so the
// horizontal specific force follows that motor's thrust. `dead` motors move nothing.
// With `current`, the accelerometer stays still (the simulator: no vibration) and the current
// measurement sees the motors draw instead (0.1 A idle, 1 A per motor at full thrust).
void tickAirframe(RouterFixture& f, int n, std::array<bool, 4> dead = {}, bool current = false) {
    const float max_N = f.vehicle.params().allocation.motor_max_N;
    for (int i = 0; i < n; ++i) {
        f.router.tick();
        ImuSample s = test::restingImu();
        PowerSample power;
        power.vbat_V = 4.0f;
        power.current_A = 0.1f;
        const auto& m = f.hal.last;
        const float sx[4] = {1.0f, -1.0f, -1.0f, 1.0f}, sy[4] = {-1.0f, -1.0f, 1.0f, 1.0f};
        for (std::size_t k = 0; k < 4; ++k) {
            if (dead[k]) {
                continue;
            }
            if (current) {
                power.current_A += m[k] / max_N;
            } else {
                s.accel_m_s2.x() += 2.0f * sx[k] * m[k] / max_N;
                s.accel_m_s2.y() += 2.0f * sy[k] * m[k] / max_N;
            }
        }
        f.router.setPower(power);
        f.vehicle.tick(s);
        f.drain();
    }
}

TEST(StockSurface, PropTestSpinsEachMotorInTurnAndReportsPass) {
    RouterFixture f;
    tickAirframe(f, 200);
    consoleText(f);
    writeUint8(f, "health", "startPropTest", 1);
    std::array<int, 4> on_ms{};
    float peak = 0.0f;
    for (std::uint32_t t = 0; t < PropTest::kDuration_ms + 50; ++t) {
        tickAirframe(f, 1);
        for (std::size_t k = 0; k < 4; ++k) {
            on_ms[k] += f.hal.last[k] > 0.0f ? 1 : 0;
            peak = std::max(peak, f.hal.last[k]);
            if (f.hal.last[k] > 0.0f) {
                for (std::size_t j = 0; j < 4; ++j) {
                    EXPECT_TRUE(j == k || f.hal.last[j] == 0.0f) << "one motor at a time";
                }
            }
        }
    }
    for (int ms : on_ms) {
        EXPECT_NEAR(ms, 50, 2);
    }
    EXPECT_FLOAT_EQ(peak, f.vehicle.params().allocation.motor_max_N);  // stock: PWM 0xFFFF
    EXPECT_EQ(f.hal.last, (std::array<float, 4>{}));                   // off again
    const std::string text = consoleText(f);
    EXPECT_NE(text.find("HEALTH: Acc noise floor variance X+Y:"), std::string::npos) << text;
    for (int m = 1; m <= 4; ++m) {
        const std::string mm = std::to_string(m);
        EXPECT_NE(text.find("HEALTH: Motor M" + mm + " variance X+Y: "), std::string::npos);
        EXPECT_NE(text.find("HEALTH: Propeller test on M" + mm + " [PASS]"), std::string::npos)
            << text;
    }
    EXPECT_EQ(f.router.serviceLog().health_motor_pass, 0x8F);
    EXPECT_EQ(f.router.serviceLog().health_motor_test_count, 1);
    EXPECT_EQ(f.router.serviceParams().prop_test, 0);
}

TEST(StockSurface, PropTestFailsAMotorThatMovesNothing) {
    RouterFixture f;
    tickAirframe(f, 200);
    writeUint8(f, "health", "startPropTest", 1);
    tickAirframe(f, static_cast<int>(PropTest::kDuration_ms) + 50, {false, false, true, false});
    const std::string text = consoleText(f);
    EXPECT_NE(text.find("HEALTH: Propeller test on M3 [FAIL]"), std::string::npos) << text;
    EXPECT_EQ(f.router.serviceLog().health_motor_pass, 0x8B);
}

TEST(StockSurface, PropTestPassesOnTheMeasuredCurrentWhenNothingVibrates) {
    RouterFixture f;
    tickAirframe(f, 200, {}, true);
    writeUint8(f, "health", "startPropTest", 1);
    tickAirframe(f, static_cast<int>(PropTest::kDuration_ms) + 50, {false, true, false, false},
                 true);
    const std::string text = consoleText(f);
    EXPECT_NE(text.find("HEALTH: Propeller test on M1 [PASS]"), std::string::npos) << text;
    EXPECT_NE(text.find("HEALTH: Propeller test on M2 [FAIL]"), std::string::npos) << text;
    EXPECT_NE(text.find(", current rise:1.00"), std::string::npos) << text;
    EXPECT_EQ(f.router.serviceLog().health_motor_pass, 0x8D);
}

TEST(StockSurface, PropTestIsRefusedWhileFlying) {
    RouterFixture f;
    takeOff(f);
    consoleText(f);
    writeUint8(f, "health", "startPropTest", 1);
    f.tickWithPose(5, groundPose());
    EXPECT_FALSE(f.router.stockCompat().propTest().running());
    EXPECT_NE(consoleText(f).find("HEALTH: propeller test refused: flying"), std::string::npos);
    EXPECT_EQ(f.router.serviceLog().health_motor_pass, 0);
}

TEST(StockSurface, PropTestIsRefusedAfterAnEmergencyStop) {
    RouterFixture f;
    f.tick(10);
    f.send(crtp::encodeSupervisorEmergencyStop());
    f.tick(5);
    consoleText(f);
    writeUint8(f, "health", "startPropTest", 1);
    tickAirframe(f, 300);
    EXPECT_FALSE(f.router.stockCompat().propTest().running());
    EXPECT_EQ(f.hal.last, (std::array<float, 4>{}));
    EXPECT_NE(consoleText(f).find("refused: emergency stop latched"), std::string::npos);
}

TEST(StockSurface, ATakeoffEndsThePropTest) {
    RouterFixture f;
    f.tickWithPose(200, groundPose());
    writeUint8(f, "health", "startPropTest", 1);
    f.tickWithPose(120, groundPose());
    ASSERT_TRUE(f.router.stockCompat().propTest().running());
    crtp::HlTakeoffLand2 t;
    t.height_m = 0.5f;
    t.duration_s = 2.0f;
    f.exchange(crtp::encodeHlTakeoff2(t));
    f.tickWithPose(20, groundPose());
    EXPECT_FALSE(f.router.stockCompat().propTest().running());
    EXPECT_NE(consoleText(f).find("HEALTH: propeller test aborted: flying"), std::string::npos);
    EXPECT_EQ(f.router.serviceLog().health_motor_pass, 0);
}

}  // namespace
}  // namespace ns::fw
