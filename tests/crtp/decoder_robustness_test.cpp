// Every decoder against malformed input: truncated, oversize, corrupt size field, wrong port,
// bytes beyond `size`, and random garbage. The per-port tests check values; this one checks that
// nothing is accepted that should not be, and nothing crashes.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "core/crtp/crtp.hpp"
#include "crtp_test_util.hpp"

namespace ns::crtp {
namespace {

using DecodeFn = DecodeError (*)(const Packet&);

struct Case {
    const char* name;
    Packet valid;
    DecodeFn decode;
    bool trunc_fails;   // every shorter payload is rejected
    bool extend_fails;  // one extra byte is rejected
    bool empty_ok;      // an empty payload is a valid message
};

#define DEC(fn) [](const Packet& p) { return fn(p).error; }

Name nm(std::string_view s) {
    Name n;
    n.assign(s);
    return n;
}

MemReadReply memReadReply(uint8_t status, std::size_t n) {
    MemReadReply r;
    r.status = status;
    r.data.size = static_cast<uint8_t>(n);
    return r;
}

ParamValue val(std::size_t n) {
    ParamValue v;
    v.size = static_cast<uint8_t>(n);
    return v;
}

std::vector<Case> allCases() {
    const float h = 0.70710678f;
    const std::array<LogBlockVar, 2> vars{LogBlockVar{7, 1}, LogBlockVar{8, 2}};
    const std::array<uint8_t, 5> values{1, 2, 3, 4, 5};
    const std::array<PackedPosition, 2> pp{PackedPosition{1, 1, 2, 3}, PackedPosition{2, 0, 0, 0}};
    const std::array<PackedPose, 2> ppose{PackedPose{1, 1, 2, 3, WireQuat{0, 0, h, h}},
                                          PackedPose{2, 0, 0, 0, WireQuat{}}};
    const std::array<uint8_t, 3> raw{1, 2, 3};
    CppmEmu cppm;
    cppm.num_aux = 3;
    FullState fs;
    fs.attitude = WireQuat{0.5f, 0.5f, 0.5f, 0.5f};

    return {
        // link / console
        {"echo", *encodeEcho(raw), DEC(decodeEcho), false, false, true},
        {"source request", encodeSourceRequest(), DEC(decodeSourceRequest), false, false, true},
        {"source reply", encodeSourceReply(), DEC(decodeSourceReply), false, false, false},
        {"console", *encodeConsole("abc"), DEC(decodeConsole), false, false, true},
        // param
        {"param toc info req", encodeParamTocInfoRequest(), DEC(decodeParamTocInfoRequest), true,
         true, false},
        {"param toc info", encodeParamTocInfo(3, 9), DEC(decodeParamTocInfo), true, true, false},
        {"param toc item req", encodeParamTocItemRequest(4), DEC(decodeParamTocItemRequest), true,
         true, false},
        {"param toc item", *encodeParamTocItem(TocItem{4, 6, nm("grp"), nm("name")}),
         DEC(decodeParamTocItem), false, true, false},
        {"param read req", encodeParamReadRequest(4), DEC(decodeParamReadRequest), true, true,
         false},
        {"param read reply 1B", *encodeParamReadReply(4, val(1)), DEC(decodeParamReadReply), true,
         false, false},
        {"param read reply 8B", *encodeParamReadReply(4, val(8)), DEC(decodeParamReadReply), false,
         true, false},
        {"param read error", encodeParamReadError(4), DEC(decodeParamReadReply), true, true, false},
        {"param write 1B", *encodeParamWrite(4, val(1)), DEC(decodeParamWrite), true, false, false},
        {"param write 8B", *encodeParamWrite(4, val(8)), DEC(decodeParamWrite), false, true, false},
        {"param write reply", paramWriteReply(*encodeParamWrite(4, val(8))),
         DEC(decodeParamWriteReply), false, true, false},
        {"param set by name", *encodeParamSetByName(ParamSetByName{nm("pid"), nm("kp"), 6, val(4)}),
         DEC(decodeParamSetByName), true, true, false},
        {"param set by name reply",
         *encodeParamSetByNameReply(ParamSetByNameReply{nm("pid"), nm("kp"), 0}),
         DEC(decodeParamSetByNameReply), true, true, false},
        {"param value updated 1B", *encodeParamValueUpdated(4, val(1)),
         DEC(decodeParamValueUpdated), true, false, false},
        {"param value updated 8B", *encodeParamValueUpdated(4, val(8)),
         DEC(decodeParamValueUpdated), false, true, false},
        {"param misc req", encodeParamMiscRequest(ParamMisc::GetExtendedTypeV2, 4),
         [](const Packet& p) {
             return decodeParamMiscRequest(p, ParamMisc::GetExtendedTypeV2).error;
         },
         true, true, false},
        {"param ext type reply",
         *encodeParamMiscReply(ParamMisc::GetExtendedTypeV2, ParamMiscReply{4, 0, val(1)}),
         [](const Packet& p) {
             return decodeParamMiscReply(p, ParamMisc::GetExtendedTypeV2).error;
         },
         true, true, false},
        {"param default reply",
         *encodeParamMiscReply(ParamMisc::GetDefaultValueV2, ParamMiscReply{4, 0, val(8)}),
         [](const Packet& p) {
             return decodeParamMiscReply(p, ParamMisc::GetDefaultValueV2).error;
         },
         false, true, false},
        // log
        {"log toc info req", encodeLogTocInfoRequest(), DEC(decodeLogTocInfoRequest), true, true,
         false},
        {"log toc info", encodeLogTocInfo(TocInfo{3, 9, 16, 128}), DEC(decodeLogTocInfo), true,
         true, false},
        {"log toc item req", encodeLogTocItemRequest(4), DEC(decodeLogTocItemRequest), true, true,
         false},
        {"log toc item", *encodeLogTocItem(TocItem{4, 7, nm("pm"), nm("vbat")}),
         DEC(decodeLogTocItem), false, true, false},
        {"log create", *encodeLogCreateBlock(1, vars), DEC(decodeLogCreateBlock), false, true,
         false},
        {"log append", *encodeLogAppendBlock(1, vars), DEC(decodeLogAppendBlock), false, true,
         false},
        {"log delete", encodeLogDeleteBlock(1), DEC(decodeLogDeleteBlock), true, true, false},
        {"log stop", encodeLogStopBlock(1), DEC(decodeLogStopBlock), true, true, false},
        {"log reset", encodeLogReset(), DEC(decodeLogReset), true, true, false},
        {"log start", *encodeLogStartBlock(1, 100), DEC(decodeLogStartBlock), true, true, false},
        {"log start v2", encodeLogStartBlockV2(1, 100), DEC(decodeLogStartBlockV2), true, true,
         false},
        {"log control reply", encodeLogControlReply(LogControlReply{LogControl::StartBlock, 1, 0}),
         DEC(decodeLogControlReply), true, true, false},
        {"log data", *encodeLogData(1, 1234, values), DEC(decodeLogData), false, false, false},
        // commander
        {"rpyt", encodeRpyt(Rpyt{}), DEC(decodeRpyt), true, true, false},
        {"stop", encodeStopSetpoint(), DEC(decodeStopSetpoint), true, true, false},
        {"velocity world", encodeVelocityWorld(VelocityWorld{}), DEC(decodeVelocityWorld), true,
         true, false},
        {"velocity world legacy", encodeVelocityWorld(VelocityWorld{}, true),
         DEC(decodeVelocityWorld), true, true, false},
        {"z distance", encodeZDistance(ZDistance{}), DEC(decodeZDistance), true, true, false},
        {"cppm", *encodeCppmEmu(cppm), DEC(decodeCppmEmu), true, true, false},
        {"alt hold", encodeAltHold(AltHold{}), DEC(decodeAltHold), true, true, false},
        {"hover", encodeHover(Hover{}), DEC(decodeHover), true, true, false},
        {"hover legacy", encodeHover(Hover{}, true), DEC(decodeHover), true, true, false},
        {"full state", *encodeFullState(fs), DEC(decodeFullState), true, true, false},
        {"position", encodePositionSetpoint(PositionSetpoint{}), DEC(decodePositionSetpoint), true,
         true, false},
        {"manual", encodeManualSetpoint(ManualSetpoint{}), DEC(decodeManualSetpoint), true, true,
         false},
        {"notify setpoint stop", encodeNotifySetpointStop(), DEC(decodeNotifySetpointStop), true,
         true, false},
        // high-level commander
        {"hl group mask", encodeHlSetGroupMask(HlGroupMask{1}), DEC(decodeHlSetGroupMask), true,
         true, false},
        {"hl stop", encodeHlStop(HlGroupMask{1}), DEC(decodeHlStop), true, true, false},
        {"hl takeoff", encodeHlTakeoff(HlTakeoffLand{0, 1, 2}), DEC(decodeHlTakeoff), true, true,
         false},
        {"hl land", encodeHlLand(HlTakeoffLand{0, 0, 2}), DEC(decodeHlLand), true, true, false},
        {"hl takeoff 2", encodeHlTakeoff2(HlTakeoffLand2{}), DEC(decodeHlTakeoff2), true, true,
         false},
        {"hl land 2", encodeHlLand2(HlTakeoffLand2{}), DEC(decodeHlLand2), true, true, false},
        {"hl takeoff vel", encodeHlTakeoffWithVelocity(HlTakeoffLandVelocity{}),
         DEC(decodeHlTakeoffWithVelocity), true, true, false},
        {"hl land vel", encodeHlLandWithVelocity(HlTakeoffLandVelocity{}),
         DEC(decodeHlLandWithVelocity), true, true, false},
        {"hl go to", encodeHlGoTo(HlGoTo{}), DEC(decodeHlGoTo), true, true, false},
        {"hl go to 2", encodeHlGoTo2(HlGoTo{}), DEC(decodeHlGoTo2), true, true, false},
        {"hl spiral", encodeHlSpiral(HlSpiral{}), DEC(decodeHlSpiral), true, true, false},
        {"hl start traj", encodeHlStartTrajectory(HlStartTrajectory{}),
         DEC(decodeHlStartTrajectory), true, true, false},
        {"hl start traj 2", encodeHlStartTrajectory2(HlStartTrajectory{}),
         DEC(decodeHlStartTrajectory2), true, true, false},
        {"hl define traj", encodeHlDefineTrajectory(HlDefineTrajectory{}),
         DEC(decodeHlDefineTrajectory), true, true, false},
        {"hl reply", encodeHlReply(encodeHlStop(HlGroupMask{}), 0), DEC(decodeHlReply), true, true,
         false},
        // localization
        {"ext position", encodeExtPosition(ExtPosition{}), DEC(decodeExtPosition), true, true,
         false},
        {"ext pose", encodeExtPose(ExtPose{}), DEC(decodeExtPose), true, true, false},
        {"packed positions", *encodePackedPositions(pp), DEC(decodePackedPositions), false, true,
         false},
        {"packed poses", *encodePackedPoses(ppose), DEC(decodePackedPoses), false, true, false},
        {"loc e-stop", encodeLocEmergencyStop(), DEC(decodeLocEmergencyStop), true, true, false},
        {"loc watchdog", encodeLocEmergencyStopWatchdog(), DEC(decodeLocEmergencyStopWatchdog),
         true, true, false},
        // platform
        {"version req", encodeVersionRequest(VersionCommand::GetFirmwareVersion),
         [](const Packet& p) {
             return decodeVersionRequest(p, VersionCommand::GetFirmwareVersion).error;
         },
         true, true, false},
        {"protocol version", encodeProtocolVersionReply(), DEC(decodeProtocolVersionReply), false,
         true, false},
        {"firmware version", encodeFirmwareVersionReply("1.0"), DEC(decodeFirmwareVersionReply),
         false, false, false},
        {"device name", encodeDeviceTypeNameReply("CF"), DEC(decodeDeviceTypeNameReply), false,
         false, false},
        {"platform arm", encodePlatformArmRequest(true), DEC(decodePlatformArmRequest), true, true,
         false},
        {"platform arm reply", encodePlatformArmReply(PlatformStatusReply{}),
         DEC(decodePlatformArmReply), true, true, false},
        {"platform recover", encodePlatformRecoverRequest(), DEC(decodePlatformRecoverRequest),
         true, true, false},
        {"platform recover reply", encodePlatformRecoverReply(PlatformStatusReply{}),
         DEC(decodePlatformRecoverReply), true, true, false},
        {"continuous wave", encodeContinuousWave(false), DEC(decodeContinuousWave), true, true,
         false},
        {"app channel", *encodeAppChannel(raw, true), DEC(decodeAppChannel), false, false, true},
        // supervisor
        {"sup query", encodeSupervisorQuery(SupervisorQuery::IsArmed), DEC(decodeSupervisorQuery),
         true, true, false},
        {"sup query reply flag", encodeSupervisorQueryReply(SupervisorQuery::IsArmed, 2),
         DEC(decodeSupervisorQueryReply), true, true, false},
        {"sup query reply bits", encodeSupervisorQueryReply(SupervisorQuery::StateBitfield, 2),
         DEC(decodeSupervisorQueryReply), true, true, false},
        {"sup arm", encodeSupervisorArm(true), DEC(decodeSupervisorArm), true, true, false},
        {"sup recover", encodeSupervisorRecover(), DEC(decodeSupervisorRecover), true, true, false},
        {"sup e-stop", encodeSupervisorEmergencyStop(), DEC(decodeSupervisorEmergencyStop), true,
         true, false},
        {"sup watchdog", encodeSupervisorWatchdog(), DEC(decodeSupervisorWatchdog), true, true,
         false},
        {"sup command reply",
         *encodeSupervisorCommandReply(SupervisorCommandReply{SupervisorCommand::Recover, 1, 1}),
         DEC(decodeSupervisorCommandReply), true, true, false},
        // memory
        {"mem count", encodeMemCountRequest(), DEC(decodeMemCountRequest), true, true, false},
        {"mem count reply", encodeMemCountReply({1}), DEC(decodeMemCountReply), true, true, false},
        {"mem info", encodeMemInfoRequest({0}), DEC(decodeMemInfoRequest), true, true, false},
        {"mem info reply", encodeMemInfoReply(MemInfo{}), DEC(decodeMemInfoReply), true, false,
         false},
        {"mem read", encodeMemReadRequest({0, 24, 24}), DEC(decodeMemReadRequest), true, true,
         false},
        {"mem read reply", *encodeMemReadReply(memReadReply(kMemStatusOk, 3)),
         DEC(decodeMemReadReply), false, false, false},
        {"mem read refused", *encodeMemReadReply(memReadReply(kMemStatusIoError, 0)),
         DEC(decodeMemReadReply), true, true, false},
        {"mem write", *encodeMemWriteRequest(MemWriteRequest{0, 24, {}}),
         DEC(decodeMemWriteRequest), true, false, false},
        {"mem write reply", encodeMemWriteReply({0, 24, kMemStatusIoError}),
         DEC(decodeMemWriteReply), true, true, false},
    };
}

TEST(CrtpDecoders, ValidSamplesDecode) {
    for (const Case& c : allCases()) {
        EXPECT_EQ(c.decode(c.valid), DecodeError::Ok) << c.name;
    }
}

TEST(CrtpDecoders, TruncatedPayloadsAreRejected) {
    for (const Case& c : allCases()) {
        if (!c.empty_ok) {
            EXPECT_NE(c.decode(test::truncated(c.valid, 0)), DecodeError::Ok) << c.name;
        }
        if (!c.trunc_fails) {
            continue;
        }
        for (uint8_t n = 0; n < c.valid.size; ++n) {
            EXPECT_NE(c.decode(test::truncated(c.valid, n)), DecodeError::Ok)
                << c.name << " truncated to " << int(n);
        }
    }
}

TEST(CrtpDecoders, OversizePayloadsAreRejected) {
    int checked = 0;
    for (const Case& c : allCases()) {
        if (c.extend_fails && c.valid.size < kMaxPayload) {
            EXPECT_NE(c.decode(test::extended(c.valid)), DecodeError::Ok) << c.name;
            EXPECT_NE(c.decode(test::extended(c.valid, 0xFF)), DecodeError::Ok) << c.name;
            ++checked;
        }
        // A size field beyond 30 is never trusted.
        for (int s : {31, 32, 100, 255}) {
            EXPECT_EQ(c.decode(test::truncated(c.valid, static_cast<uint8_t>(s))),
                      DecodeError::BadSize)
                << c.name;
        }
    }
    EXPECT_GT(checked, 70);
}

TEST(CrtpDecoders, WrongPortOrChannelIsRejected) {
    for (const Case& c : allCases()) {
        for (uint8_t port = 0; port < 16; ++port) {
            if (port == static_cast<uint8_t>(c.valid.port())) {
                continue;
            }
            const Packet p = test::withHeader(
                c.valid, static_cast<uint8_t>((port << 4) | (c.valid.header & 0x0F)));
            EXPECT_EQ(c.decode(p), DecodeError::WrongPort) << c.name << " port " << int(port);
        }
        const Packet other = test::withHeader(
            c.valid, static_cast<uint8_t>((c.valid.header & 0xFC) | ((c.valid.channel() + 1) & 3)));
        EXPECT_NE(c.decode(other), DecodeError::Ok) << c.name;
        // Link bits never matter.
        for (uint8_t link : {0x00, 0x04, 0x08, 0x0C}) {
            Packet p = c.valid;
            p.setLinkBits(link);
            EXPECT_EQ(c.decode(p), DecodeError::Ok) << c.name;
        }
    }
}

TEST(CrtpDecoders, BytesBeyondSizeAreNeverRead) {
    std::mt19937 rng(11);
    for (const Case& c : allCases()) {
        for (uint8_t n = 0; n <= c.valid.size; ++n) {
            Packet clean = test::truncated(c.valid, n);
            Packet dirty = clean;
            for (std::size_t i = n; i < kMaxPayload; ++i) {
                clean.data[i] = 0;
                dirty.data[i] = static_cast<uint8_t>(rng());
            }
            EXPECT_EQ(c.decode(clean), c.decode(dirty)) << c.name << " size " << int(n);
        }
    }
}

TEST(CrtpDecoders, RandomGarbageNeverCrashes) {
    std::mt19937 rng(1234);
    const auto cases = allCases();
    int accepted = 0;
    for (int i = 0; i < 3000; ++i) {
        Packet p;
        p.header = static_cast<uint8_t>(rng());
        p.size = static_cast<uint8_t>(rng() % 34);
        for (auto& b : p.data) {
            b = static_cast<uint8_t>(rng());
        }
        for (const Case& c : cases) {
            // Aim the garbage at this decoder's port and channel half the time.
            Packet q = p;
            if (i % 2 == 0) {
                q.header = static_cast<uint8_t>((c.valid.header & 0xF3) | (p.header & 0x0C));
                if (q.size > 0 && rng() % 2 == 0) {
                    q.data[0] = c.valid.data[0];
                }
            }
            const DecodeError e = c.decode(q);
            if (e == DecodeError::Ok) {
                ++accepted;
                EXPECT_LE(q.size, kMaxPayload);
            }
        }
    }
    EXPECT_GT(accepted, 0);  // the aimed garbage does reach the value checks
}

}  // namespace
}  // namespace ns::crtp
