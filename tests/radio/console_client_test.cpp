#include "radio/console_client.hpp"

#include <gtest/gtest.h>

#include "core/crtp/console.hpp"

using namespace ns::radio;

namespace {

void feed(ConsoleClient& c, std::string_view text) {
    while (!text.empty()) {
        std::size_t used = 0;
        const auto p = ns::crtp::consoleChunk(text, used);
        ASSERT_TRUE(c.handlePacket(p));
        text.remove_prefix(used);
    }
}

}  // namespace

TEST(ConsoleClient, AssemblesLinesSplitAcrossPackets) {
    ConsoleClient c;
    std::vector<std::string> got;
    c.setLineHandler([&](const std::string& l) { got.push_back(l); });
    feed(c,
         "SYS: Crazyflie 2.1 is up and running with a long banner line\nEEPROM: I2C connection ");
    EXPECT_EQ(got.size(), 1u);
    EXPECT_EQ(c.partial(), "EEPROM: I2C connection ");
    feed(c, "[OK].\r\nIMU: ok\n");
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(got[0], "SYS: Crazyflie 2.1 is up and running with a long banner line");
    EXPECT_EQ(got[1], "EEPROM: I2C connection [OK].");
    EXPECT_EQ(got[2], "IMU: ok");
    EXPECT_EQ(c.lines(), got);
    EXPECT_TRUE(c.partial().empty());
}

TEST(ConsoleClient, ArbitrarySplitsGiveTheSameLines) {
    const std::string text = "alpha\nbeta gamma\n\ndelta\n";
    for (std::size_t cut = 1; cut < text.size(); ++cut) {
        ConsoleClient c;
        ASSERT_TRUE(c.handlePacket(*ns::crtp::encodeConsole(text.substr(0, cut))));
        ASSERT_TRUE(c.handlePacket(*ns::crtp::encodeConsole(text.substr(cut))));
        EXPECT_EQ(c.lines(), (std::vector<std::string>{"alpha", "beta gamma", "", "delta"}));
    }
}

TEST(ConsoleClient, IgnoresOtherPortsKeepsHistoryBoundedAndFlushes) {
    ConsoleClient c(3, 8);
    ns::crtp::Packet other;
    other.setHeader(ns::crtp::Port::Param, 0, 0);
    EXPECT_FALSE(c.handlePacket(other));
    feed(c, "1\n2\n3\n4\n");
    EXPECT_EQ(c.lines(), (std::vector<std::string>{"2", "3", "4"}));
    feed(c, "0123456789");  // longer than max_line: cut at 8
    EXPECT_EQ(c.lines().back(), "01234567");
    EXPECT_EQ(c.partial(), "89");
    c.flush();
    EXPECT_EQ(c.lines().back(), "89");
    EXPECT_EQ(c.bytesReceived(), 18u);
}
