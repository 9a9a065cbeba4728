// Link (port 15), platform (13) and console (0): what cflib asks first when it connects.
#include <string>

#include "crtp_test_fixture.hpp"
#include "firmware/version.hpp"

namespace ns::fw {
namespace {

using test::RouterFixture;

TEST(CrtpLink, EchoReturnsThePacketUnchanged) {
    RouterFixture f;
    const std::uint8_t payload[] = {1, 2, 3, 250, 0, 7};
    const auto req = crtp::encodeEcho(payload);
    ASSERT_TRUE(req);
    const auto reply = f.exchange(*req);
    ASSERT_TRUE(reply);
    const auto echoed = crtp::decodeEcho(*reply);
    ASSERT_TRUE(echoed);
    ASSERT_EQ(echoed->size, sizeof payload);
    for (std::size_t i = 0; i < sizeof payload; ++i) {
        EXPECT_EQ(echoed->bytes[i], payload[i]);
    }
}

TEST(CrtpLink, SourceAnswersTheBitcrazeString) {
    RouterFixture f;
    const auto reply = f.exchange(crtp::encodeSourceRequest());
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->size, 30u);
    const auto text = crtp::decodeSourceReply(*reply);
    ASSERT_TRUE(text);
    EXPECT_EQ(text->view(), "Bitcraze Crazyflie");
}

TEST(CrtpLink, NullPacketsAndSinkGetNoAnswer) {
    RouterFixture f;
    f.out.clear();
    f.send(crtp::makePollPacket());
    f.send(crtp::makeNullPacket(crtp::kLinkBitsHost));
    const std::uint8_t junk[] = {9, 9, 9};
    f.send(crtp::encodeSink(junk));
    EXPECT_TRUE(f.out.empty());
}

TEST(CrtpPlatform, VersionsAsTheStockFirmware) {
    RouterFixture f;
    const auto proto =
        f.exchange(crtp::encodeVersionRequest(crtp::VersionCommand::GetProtocolVersion));
    ASSERT_TRUE(proto);
    EXPECT_EQ(proto->size, 5u);  // int32, like the firmware's code (the docs say one byte)
    const auto v = crtp::decodeProtocolVersionReply(*proto);
    ASSERT_TRUE(v);
    EXPECT_EQ(*v, 12);

    const auto fwv =
        f.exchange(crtp::encodeVersionRequest(crtp::VersionCommand::GetFirmwareVersion));
    ASSERT_TRUE(fwv);
    const auto tag = crtp::decodeFirmwareVersionReply(*fwv);
    ASSERT_TRUE(tag);
    EXPECT_EQ(tag->view(), firmwareVersion());

    const auto dev =
        f.exchange(crtp::encodeVersionRequest(crtp::VersionCommand::GetDeviceTypeName));
    ASSERT_TRUE(dev);
    const auto name = crtp::decodeDeviceTypeNameReply(*dev);
    ASSERT_TRUE(name);
    EXPECT_EQ(name->view(), "Crazyflie 2.1");
}

TEST(CrtpPlatform, LegacyArmingAndRecovery) {
    RouterFixture f;
    auto r = f.exchange(crtp::encodePlatformArmRequest(false));
    ASSERT_TRUE(r);
    auto a = crtp::decodePlatformArmReply(*r);
    ASSERT_TRUE(a);
    EXPECT_TRUE(a->success);
    EXPECT_FALSE(a->state);
    EXPECT_FALSE(f.router.supervisor().armed());
    r = f.exchange(crtp::encodePlatformArmRequest(true));
    a = crtp::decodePlatformArmReply(*r);
    ASSERT_TRUE(a);
    EXPECT_TRUE(a->state);
    r = f.exchange(crtp::encodePlatformRecoverRequest());
    ASSERT_TRUE(r);
    const auto rec = crtp::decodePlatformRecoverReply(*r);
    ASSERT_TRUE(rec);
    EXPECT_TRUE(rec->state);  // not crashed
}

TEST(CrtpConsole, BootBannerAndEventsArriveAsConsoleText) {
    RouterFixture f;
    f.tick(2);
    std::string text;
    for (const crtp::Packet& p : f.take(crtp::Port::Console, 0)) {
        EXPECT_LE(p.size, 30u);
        const auto t = crtp::decodeConsole(p);
        ASSERT_TRUE(t);
        text += std::string(t->view());
    }
    EXPECT_NE(text.find("CRTP protocol 12"), std::string::npos) << text;
    EXPECT_NE(text.find("E7E7E7E705"), std::string::npos) << text;

    f.router.onVehicleEvent(VehicleEvent::LandingDetected);
    f.tick();
    text.clear();
    for (const crtp::Packet& p : f.take(crtp::Port::Console, 0)) {
        text += std::string(crtp::decodeConsole(p)->view());
    }
    EXPECT_NE(text.find("landing detected"), std::string::npos) << text;
}

TEST(CrtpConsole, LongTextIsSplitIntoPacketsOfAtMost30Bytes) {
    RouterFixture f;
    f.tick();
    f.take(crtp::Port::Console);
    std::string line(100, 'x');
    line += "\n";
    f.router.console().print(line);
    f.tick();
    const auto packets = f.take(crtp::Port::Console);
    std::string joined;
    for (const auto& p : packets) {
        EXPECT_LE(p.size, 30u);
        joined += std::string(crtp::decodeConsole(p)->view());
    }
    EXPECT_EQ(joined, line);
    EXPECT_GE(packets.size(), 4u);
}

}  // namespace
}  // namespace ns::fw
