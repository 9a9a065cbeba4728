#include "core/crtp/log.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "crtp_test_util.hpp"

namespace ns::crtp {
namespace {

using test::wire;
using V = std::vector<uint8_t>;

Name name(std::string_view s) {
    Name n;
    EXPECT_TRUE(n.assign(s));
    return n;
}

TEST(CrtpLog, TypeCodesAndSizes) {
    // §6.2 — numbered differently from the param types.
    EXPECT_EQ(static_cast<int>(LogType::Uint8), 1);
    EXPECT_EQ(static_cast<int>(LogType::Float), 7);
    EXPECT_EQ(static_cast<int>(LogType::Fp16), 8);
    const std::array<std::size_t, 10> sizes{0, 1, 2, 4, 1, 2, 4, 4, 2, 0};
    for (uint8_t c = 0; c < sizes.size(); ++c) {
        EXPECT_EQ(logTypeSize(c), sizes[c]) << int(c);
        EXPECT_EQ(logTypeValid(c), sizes[c] != 0) << int(c);
    }
}

TEST(CrtpLog, TocInfoAndItemLayout) {
    EXPECT_EQ(wire(encodeLogTocInfoRequest()), (V{0x5C, 0x03}));
    const Packet info = encodeLogTocInfo(TocInfo{300, 0x01020304u, 16, 128});
    EXPECT_EQ(wire(info), (V{0x50, 0x03, 0x2C, 0x01, 0x04, 0x03, 0x02, 0x01, 16, 128}));
    const auto d = decodeLogTocInfo(info);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->count, 300);
    EXPECT_EQ(d->max_blocks, 16);
    EXPECT_EQ(d->max_ops, 128);
    // A param-style 7-byte info is not a log info.
    EXPECT_EQ(decodeLogTocInfo(test::truncated(info, 7)).error, DecodeError::TooShort);

    EXPECT_EQ(wire(encodeLogTocItemRequest(2)), (V{0x5C, 0x02, 0x02, 0x00}));
    const auto item = encodeLogTocItem(
        TocItem{2, static_cast<uint8_t>(LogType::Float), name("pm"), name("vbat")});
    ASSERT_TRUE(item);
    EXPECT_EQ(wire(*item), (V{0x50, 0x02, 0x02, 0x00, 0x07, 'p', 'm', 0, 'v', 'b', 'a', 't', 0}));
    const auto di = decodeLogTocItem(*item);
    ASSERT_TRUE(di);
    EXPECT_EQ(di->item.name.view(), "vbat");
    EXPECT_EQ(di->item.type, 7);
    // Type 0 or 9 is no log type.
    EXPECT_FALSE(encodeLogTocItem(TocItem{2, 9, name("pm"), name("vbat")}));
    EXPECT_EQ(decodeLogTocItem(test::fromWire({0x50, 2, 2, 0, 0, 'p', 0, 'v', 0})).error,
              DecodeError::OutOfRange);
}

TEST(CrtpLog, CreateAndAppendBlockLayout) {
    const std::array<LogBlockVar, 2> vars{
        LogBlockVar{LogBlockVar::makeFormat(LogType::Fp16, LogType::Float), 0x0102},
        LogBlockVar{LogBlockVar::makeFormat(LogType::Uint16, LogType::Uint16), 0x0003}};
    const auto p = encodeLogCreateBlock(5, vars);
    ASSERT_TRUE(p);
    EXPECT_EQ(wire(*p), (V{0x5D, 0x06, 0x05, 0x78, 0x02, 0x01, 0x22, 0x03, 0x00}));
    const auto d = decodeLogCreateBlock(*p);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->block_id, 5);
    ASSERT_EQ(d->count, 2);
    EXPECT_EQ(d->vars[0].var_id, 0x0102);
    EXPECT_EQ(d->vars[0].sendType(), LogType::Fp16);
    EXPECT_EQ(d->vars[1].format, 0x22);

    const auto a = encodeLogAppendBlock(5, std::span(vars).first(1));
    ASSERT_TRUE(a);
    EXPECT_EQ(wire(*a), (V{0x5D, 0x07, 0x05, 0x78, 0x02, 0x01}));
    EXPECT_EQ(decodeLogAppendBlock(*a)->count, 1);
    EXPECT_EQ(decodeLogCreateBlock(*a).error, DecodeError::WrongCommand);

    // 9 variables fit (29 bytes), 10 do not.
    std::array<LogBlockVar, 10> many{};
    for (auto& v : many) {
        v.format = 1;
    }
    ASSERT_TRUE(encodeLogCreateBlock(1, std::span(many).first(9)));
    EXPECT_EQ(encodeLogCreateBlock(1, std::span(many).first(9))->size, 29);
    EXPECT_FALSE(encodeLogCreateBlock(1, many));
    // A partial variable triple or an invalid send type is rejected.
    EXPECT_EQ(decodeLogCreateBlock(test::truncated(*p, 7)).error, DecodeError::BadLength);
    EXPECT_EQ(decodeLogCreateBlock(test::fromWire({0x5D, 6, 1, 0x79, 0, 0})).error,
              DecodeError::OutOfRange);
}

TEST(CrtpLog, StartStopDeleteResetLayout) {
    const auto s = encodeLogStartBlock(3, 100);
    ASSERT_TRUE(s);
    EXPECT_EQ(wire(*s), (V{0x5D, 0x03, 0x03, 10}));  // period in 10 ms units
    EXPECT_EQ(decodeLogStartBlock(*s)->period_ms, 100);
    EXPECT_EQ(decodeLogStartBlock(*encodeLogStartBlock(3, 2550))->period_ms, 2550);
    EXPECT_EQ(encodeLogStartBlock(3, 14)->data[2], 1);  // nearest unit
    EXPECT_EQ(encodeLogStartBlock(3, 0)->data[2], 0);   // sample once
    EXPECT_FALSE(encodeLogStartBlock(3, 3000));
    EXPECT_FALSE(encodeLogStartBlock(3, 4));

    EXPECT_EQ(wire(encodeLogStartBlockV2(3, 1000)), (V{0x5D, 0x08, 0x03, 0xE8, 0x03}));
    EXPECT_EQ(decodeLogStartBlockV2(encodeLogStartBlockV2(3, 1000))->period_ms, 1000);
    EXPECT_EQ(wire(encodeLogStopBlock(3)), (V{0x5D, 0x04, 0x03}));
    EXPECT_EQ(*decodeLogStopBlock(encodeLogStopBlock(3)), 3);
    EXPECT_EQ(wire(encodeLogDeleteBlock(4)), (V{0x5D, 0x02, 0x04}));
    EXPECT_EQ(*decodeLogDeleteBlock(encodeLogDeleteBlock(4)), 4);
    EXPECT_EQ(wire(encodeLogReset()), (V{0x5D, 0x05}));
    EXPECT_TRUE(decodeLogReset(encodeLogReset()));

    const Packet r =
        encodeLogControlReply(LogControlReply{LogControl::CreateBlockV2, 5, kLogErrExist});
    EXPECT_EQ(wire(r), (V{0x51, 0x06, 0x05, 17}));
    const auto dr = decodeLogControlReply(r);
    ASSERT_TRUE(dr);
    EXPECT_EQ(dr->command, LogControl::CreateBlockV2);
    EXPECT_EQ(dr->result, kLogErrExist);
    EXPECT_EQ(decodeLogControlReply(test::fromWire({0x51, 0x01, 5, 0})).error,
              DecodeError::WrongCommand);
}

TEST(CrtpLog, DataLayoutWithTimestamp) {
    std::array<uint8_t, 6> values{};
    ASSERT_EQ(putLogValue(LogType::Float, 3.7f, values), 4u);
    ASSERT_EQ(putLogValue(LogType::Int16, -2.0f, std::span(values).subspan(4)), 2u);
    const auto p = encodeLogData(9, 0x01ABCDEFu, values);  // timestamp wraps at 2^24
    ASSERT_TRUE(p);
    EXPECT_EQ(wire(*p), (V{0x52, 0x09, 0xEF, 0xCD, 0xAB, 0xCD, 0xCC, 0x6C, 0x40, 0xFE, 0xFF}));
    const auto d = decodeLogData(*p);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->block_id, 9);
    EXPECT_EQ(d->timestamp_ms, 0xABCDEFu);
    const std::array<LogType, 2> types{LogType::Float, LogType::Int16};
    std::array<float, 2> out{};
    ASSERT_TRUE(unpackLogValues(d->values.view(), types, out));
    EXPECT_FLOAT_EQ(out[0], 3.7f);
    EXPECT_FLOAT_EQ(out[1], -2.0f);
    // Sizes must add up exactly.
    const std::array<LogType, 1> one{LogType::Float};
    EXPECT_FALSE(unpackLogValues(d->values.view(), one, out));

    std::array<uint8_t, 27> big{};
    EXPECT_FALSE(encodeLogData(1, 0, big));
    EXPECT_TRUE(encodeLogData(1, 0, std::span(big).first(26)));
    EXPECT_EQ(decodeLogData(test::fromWire({0x52, 1, 2, 3})).error, DecodeError::TooShort);
}

TEST(CrtpLog, ValueConversionMatchesTheFirmware) {
    std::array<uint8_t, 4> b{};
    auto roundTrip = [&](LogType t, float v) {
        EXPECT_EQ(putLogValue(t, v, b), logTypeSize(t));
        return *getLogValue(t, b);
    };
    EXPECT_EQ(roundTrip(LogType::Uint8, 200.9f), 200.0f);  // truncation toward zero
    EXPECT_EQ(roundTrip(LogType::Int8, -5.9f), -5.0f);
    EXPECT_EQ(roundTrip(LogType::Uint8, 300.0f), 44.0f);  // low byte of int32 300, like the FW
    EXPECT_EQ(roundTrip(LogType::Uint16, 65535.0f), 65535.0f);
    EXPECT_EQ(roundTrip(LogType::Int16, -32768.0f), -32768.0f);
    EXPECT_EQ(roundTrip(LogType::Int32, -123456.0f), -123456.0f);
    EXPECT_EQ(roundTrip(LogType::Uint32, 3e9f), 2147483647.0f);  // int32 saturation first
    EXPECT_EQ(roundTrip(LogType::Int32, NAN), 0.0f);
    EXPECT_EQ(roundTrip(LogType::Float, 1.5f), 1.5f);
    EXPECT_NEAR(roundTrip(LogType::Fp16, 3.14159f), 3.14159f, 2e-3f);
    EXPECT_EQ(b[0] | (b[1] << 8), 0x4248);  // half(π) = 0x4248
    EXPECT_EQ(putLogValueInt(LogType::Uint32, -1, b), 4u);
    EXPECT_EQ(*getLogValue(LogType::Uint32, b), 4294967295.0f);
    EXPECT_EQ(putLogValueInt(LogType::Float, 7, b), 4u);
    EXPECT_EQ(*getLogValue(LogType::Float, b), 7.0f);
    EXPECT_EQ(putLogValue(static_cast<LogType>(9), 1.0f, b), 0u);
    EXPECT_FALSE(getLogValue(LogType::Float, std::span(b).first(3)));
}

}  // namespace
}  // namespace ns::crtp
