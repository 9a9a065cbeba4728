#include <gtest/gtest.h>

#include <array>
#include <string>

#include "core/crtp/console.hpp"
#include "core/crtp/link.hpp"
#include "core/crtp/platform.hpp"
#include "core/crtp/supervisor.hpp"
#include "crtp_test_util.hpp"

namespace ns::crtp {
namespace {

using test::wire;
using V = std::vector<uint8_t>;

TEST(CrtpLink, SourceStringAndEcho) {
    const Packet req = encodeSourceRequest();
    EXPECT_EQ(wire(req), (V{0xFD, 0x00}));
    EXPECT_TRUE(decodeSourceRequest(req));
    const Packet rep = encodeSourceReply();
    EXPECT_EQ(rep.header, 0xF1);
    EXPECT_EQ(rep.size, 30);  // the firmware fills all 30 bytes
    const std::string text(reinterpret_cast<const char*>(rep.data.data()), 18);
    EXPECT_EQ(text, "Bitcraze Crazyflie");
    for (std::size_t i = 18; i < 30; ++i) {
        EXPECT_EQ(rep.data[i], 0);
    }
    const auto d = decodeSourceReply(rep);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->view(), kLinkSourceText);
    EXPECT_EQ(decodeSourceReply(test::fromWire({0xF1, 'B', 0x01})).error, DecodeError::BadString);

    const std::array<uint8_t, 3> payload{1, 2, 3};
    const auto e = encodeEcho(payload);
    ASSERT_TRUE(e);
    EXPECT_EQ(wire(*e), (V{0xFC, 1, 2, 3}));
    EXPECT_EQ(wire(echoReply(*e)), wire(*e));
    EXPECT_EQ(decodeEcho(*e)->size, 3);
    std::array<uint8_t, 31> big{};
    EXPECT_FALSE(encodeEcho(big));
}

TEST(CrtpLink, NullAndPollPackets) {
    EXPECT_EQ(wire(makePollPacket()), (V{0xFF}));
    EXPECT_EQ(wire(makeNullPacket()), (V{0xF3}));
    EXPECT_TRUE(isNullPacket(makePollPacket()));
    EXPECT_TRUE(isNullPacket(makeNullPacket(0x04)));  // empty ack with the downlink bit
    EXPECT_TRUE(isNullPacket(test::fromWire({0xFF, 0x05, 0x01})));  // Safelink enable
    EXPECT_FALSE(isNullPacket(encodeSourceRequest()));
    EXPECT_EQ(wire(encodeSink(std::array<uint8_t, 1>{9})), (V{0xFE, 9}));
}

TEST(CrtpConsole, TextAndChunking) {
    const auto p = encodeConsole("hello\n");
    ASSERT_TRUE(p);
    EXPECT_EQ(wire(*p), (V{0x00, 'h', 'e', 'l', 'l', 'o', '\n'}));
    EXPECT_EQ(decodeConsole(*p)->view(), "hello\n");
    EXPECT_FALSE(encodeConsole(std::string(31, 'x')));
    EXPECT_TRUE(decodeConsole(test::fromWire({0x00}))) << "an empty flush is valid";

    // Splitting: at most 30 bytes, and a newline ends a chunk.
    const std::string text = "line one\n" + std::string(40, 'a');
    std::size_t pos = 0, used = 0;
    std::string joined;
    int chunks = 0;
    while (pos < text.size()) {
        const Packet c = consoleChunk(std::string_view(text).substr(pos), used);
        ASSERT_GT(used, 0u);
        ASSERT_LE(c.size, 30);
        joined += std::string(decodeConsole(c)->view());
        pos += used;
        ++chunks;
    }
    EXPECT_EQ(joined, text);
    EXPECT_EQ(chunks, 3);  // "line one\n", 30 × a, 10 × a
}

TEST(CrtpPlatform, VersionQueries) {
    EXPECT_EQ(wire(encodeVersionRequest(VersionCommand::GetProtocolVersion)), (V{0xDD, 0x00}));
    EXPECT_TRUE(decodeVersionRequest(encodeVersionRequest(VersionCommand::GetDeviceTypeName),
                                     VersionCommand::GetDeviceTypeName));
    const Packet pv = encodeProtocolVersionReply();
    EXPECT_EQ(wire(pv), (V{0xD1, 0x00, 0x0C, 0x00, 0x00, 0x00}));  // int32 12
    EXPECT_EQ(*decodeProtocolVersionReply(pv), 12);
    EXPECT_EQ(*decodeProtocolVersionReply(test::fromWire({0xD1, 0x00, 0x0B})), 11);  // doc form
    // Found by fuzz_platform: the 1-byte form is unsigned like the 4-byte one is non-negative.
    EXPECT_EQ(*decodeProtocolVersionReply(test::fromWire({0xD1, 0x00, 0xEE})), 0xEE);
    EXPECT_EQ(
        decodeProtocolVersionReply(test::fromWire({0xD1, 0x00, 0xFF, 0xFF, 0xFF, 0xFF})).error,
        DecodeError::OutOfRange);

    const Packet fw = encodeFirmwareVersionReply("2025.02 +42");
    EXPECT_EQ(wire(fw), (V{0xD1, 0x01, '2', '0', '2', '5', '.', '0', '2', ' ', '+', '4', '2'}));
    EXPECT_EQ(decodeFirmwareVersionReply(fw)->view(), "2025.02 +42");
    const Packet name = encodeDeviceTypeNameReply("Crazyflie 2.1");
    EXPECT_EQ(name.data[0], 2);
    EXPECT_EQ(decodeDeviceTypeNameReply(name)->view(), "Crazyflie 2.1");
    EXPECT_EQ(decodeFirmwareVersionReply(name).error, DecodeError::WrongCommand);
    // Longer than 29 characters is cut like the firmware's strncpy.
    EXPECT_EQ(encodeFirmwareVersionReply(std::string(40, 'v')).size, 30);
}

TEST(CrtpPlatform, LegacyArmingAndRecovery) {
    EXPECT_EQ(wire(encodePlatformArmRequest(true)), (V{0xDC, 0x01, 0x01}));
    EXPECT_TRUE(*decodePlatformArmRequest(encodePlatformArmRequest(true)));
    EXPECT_FALSE(*decodePlatformArmRequest(encodePlatformArmRequest(false)));
    const Packet r = encodePlatformArmReply(PlatformStatusReply{true, true});
    EXPECT_EQ(wire(r), (V{0xD0, 0x01, 0x01, 0x01}));
    EXPECT_TRUE(decodePlatformArmReply(r)->state);
    EXPECT_EQ(wire(encodePlatformRecoverRequest()), (V{0xDC, 0x02}));
    EXPECT_TRUE(decodePlatformRecoverRequest(encodePlatformRecoverRequest()));
    EXPECT_TRUE(
        decodePlatformRecoverReply(encodePlatformRecoverReply(PlatformStatusReply{true, false}))
            ->success);
    EXPECT_EQ(wire(encodeContinuousWave(false)), (V{0xDC, 0x00, 0x00}));
    const std::array<uint8_t, 2> app{7, 8};
    EXPECT_EQ(wire(*encodeAppChannel(app, false)), (V{0xDE, 7, 8}));
    EXPECT_EQ(decodeAppChannel(*encodeAppChannel(app, true))->size, 2);
}

TEST(CrtpSupervisor, CommandsAndReplies) {
    EXPECT_EQ(wire(encodeSupervisorEmergencyStop()), (V{0x9D, 0x03}));
    EXPECT_EQ(wire(encodeSupervisorWatchdog()), (V{0x9D, 0x04}));
    EXPECT_EQ(wire(encodeSupervisorArm(true)), (V{0x9D, 0x01, 0x01}));
    EXPECT_EQ(wire(encodeSupervisorRecover()), (V{0x9D, 0x02}));
    EXPECT_TRUE(decodeSupervisorEmergencyStop(encodeSupervisorEmergencyStop()));
    EXPECT_TRUE(decodeSupervisorWatchdog(encodeSupervisorWatchdog()));
    EXPECT_TRUE(*decodeSupervisorArm(encodeSupervisorArm(true)));
    EXPECT_TRUE(decodeSupervisorRecover(encodeSupervisorRecover()));
    EXPECT_EQ(decodeSupervisorEmergencyStop(encodeSupervisorWatchdog()).error,
              DecodeError::WrongCommand);

    const auto r =
        encodeSupervisorCommandReply(SupervisorCommandReply{SupervisorCommand::Arm, true, true});
    ASSERT_TRUE(r);
    EXPECT_EQ(wire(*r), (V{0x91, 0x81, 0x01, 0x01}));
    const auto d = decodeSupervisorCommandReply(*r);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->command, SupervisorCommand::Arm);
    EXPECT_TRUE(d->state);
    EXPECT_FALSE(encodeSupervisorCommandReply(
        SupervisorCommandReply{SupervisorCommand::EmergencyStop, true, true}));
}

TEST(CrtpSupervisor, StateQueries) {
    using namespace supervisor_bits;
    const uint16_t bits = kCanBeArmed | kIsArmed | kIsFlying | kHlControlActive;
    EXPECT_EQ(wire(encodeSupervisorQuery(SupervisorQuery::StateBitfield)), (V{0x9C, 0x0C}));
    EXPECT_EQ(*decodeSupervisorQuery(encodeSupervisorQuery(SupervisorQuery::IsFlying)),
              SupervisorQuery::IsFlying);
    const Packet all = encodeSupervisorQueryReply(SupervisorQuery::StateBitfield, bits);
    EXPECT_EQ(wire(all), (V{0x90, 0x8C, 0x13, 0x01}));
    EXPECT_EQ(decodeSupervisorQueryReply(all)->value, bits);
    // Query n reports bit n − 1 of the same bitfield.
    for (uint8_t q = 1; q <= 0x0B; ++q) {
        const Packet p = encodeSupervisorQueryReply(static_cast<SupervisorQuery>(q), bits);
        ASSERT_EQ(p.size, 2);
        EXPECT_EQ(p.data[0], 0x80 | q);
        const auto d = decodeSupervisorQueryReply(p);
        ASSERT_TRUE(d);
        EXPECT_EQ(d->value, (bits >> (q - 1)) & 1u) << int(q);
    }
    EXPECT_EQ(decodeSupervisorQuery(test::fromWire({0x9C, 0x0D})).error, DecodeError::WrongCommand);
    EXPECT_EQ(decodeSupervisorQueryReply(test::fromWire({0x90, 0x85, 0x02})).error,
              DecodeError::OutOfRange);
}

}  // namespace
}  // namespace ns::crtp
