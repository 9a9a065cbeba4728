#include "radio/air/air_time.hpp"

#include <gtest/gtest.h>

using namespace ns::radio;
using namespace std::chrono_literals;
using airtime::Nanos;

// Hand-computed nRF24 frames: 8 preamble + 40 address + 9 PCF + 8n payload + 16 CRC bits.
TEST(AirTime, FrameTimesMatchHandComputedBitCounts) {
    // 2 Mbit/s = 0.5 us per bit.
    EXPECT_EQ(airtime::frameTime(DataRate::k2M, 0), Nanos(36'500));    // 73 bits
    EXPECT_EQ(airtime::frameTime(DataRate::k2M, 1), Nanos(40'500));    // 81 bits
    EXPECT_EQ(airtime::frameTime(DataRate::k2M, 32), Nanos(164'500));  // 329 bits
    EXPECT_EQ(airtime::frameTime(DataRate::k1M, 32), Nanos(329'000));
    EXPECT_EQ(airtime::frameTime(DataRate::k250K, 32), Nanos(1'316'000));
}

TEST(AirTime, ArdFollowsDongleFirmwareTable) {
    EXPECT_EQ(airtime::ardWait(0x00, DataRate::k2M), 250us);
    EXPECT_EQ(airtime::ardWait(0x0F, DataRate::k2M), 4000us);
    EXPECT_EQ(airtime::ardWait(ardForAckBytes(32), DataRate::k2M), 500us);
    EXPECT_EQ(airtime::ardWait(ardForAckBytes(5), DataRate::k2M), 250us);
    EXPECT_EQ(airtime::ardWait(ardForAckBytes(32), DataRate::k1M), 500us);
    EXPECT_EQ(airtime::ardWait(ardForAckBytes(32), DataRate::k250K), 1500us);
    EXPECT_EQ(airtime::ardWait(ardForAckBytes(9), DataRate::k250K), 1000us);
    EXPECT_EQ(ardForMicroseconds(1000), 3);
    EXPECT_EQ(ardForMicroseconds(100), 0);
    EXPECT_EQ(ardForMicroseconds(10000), 15);
}

TEST(AirTime, ExchangesAddSettlingFramesAndArd) {
    // Poll (1 byte) answered by an empty ack (1 byte) at 2M, first try:
    // settle 130 + frame 40.5 + turnaround 130 + ack 40.5 = 341 us.
    EXPECT_EQ(airtime::ackedExchange(DataRate::k2M, 1, 1, 0, 500us), Nanos(341'000));
    // One retransmission adds one frame plus the ARD wait.
    EXPECT_EQ(airtime::ackedExchange(DataRate::k2M, 1, 1, 1, 500us),
              Nanos(341'000) + Nanos(40'500) + 500us);
    // ARC 3 failure: 130 + 4 * (164.5 + 500) us.
    EXPECT_EQ(airtime::failedExchange(DataRate::k2M, 32, 3, 500us), Nanos(2'788'000));
    EXPECT_EQ(airtime::noAckTransmission(DataRate::k2M, 32), Nanos(294'500));
    // A 32-byte ack needs 130 + 164.5 us: fits 500 us, not 250 us.
    EXPECT_TRUE(airtime::ackFitsArd(DataRate::k2M, 32, 500us));
    EXPECT_FALSE(airtime::ackFitsArd(DataRate::k2M, 32, 250us));
}
