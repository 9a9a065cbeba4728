#include "core/crtp/param.hpp"

#include <gtest/gtest.h>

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

ParamValue value(std::initializer_list<uint8_t> b) {
    ParamValue v;
    v.assign(std::span<const uint8_t>(b.begin(), b.size()));
    return v;
}

TEST(CrtpParam, TypeCodesAndFlags) {
    using namespace param_type;
    // §5.2: size bits, float bit, unsigned bit.
    EXPECT_EQ(kUint8, 0x08);
    EXPECT_EQ(kFloat, 0x06);
    EXPECT_EQ(kUint16, 0x09);
    EXPECT_EQ(paramValueSize(kInt8), 1u);
    EXPECT_EQ(paramValueSize(kUint16), 2u);
    EXPECT_EQ(paramValueSize(kFloat | kReadOnly | kCore), 4u);
    EXPECT_EQ(paramValueSize(kUint64), 8u);
    EXPECT_TRUE(paramReadOnly(kFloat | kReadOnly));
    EXPECT_FALSE(paramReadOnly(kFloat | kCore));
    EXPECT_TRUE(paramTypeValid(kFloat | kReadOnly | kExtended));
    EXPECT_FALSE(paramTypeValid(0x04));           // no 1-byte float
    EXPECT_FALSE(paramTypeValid(0x0E));           // no unsigned float
    EXPECT_FALSE(paramTypeValid(kGroup | 0x01));  // a group marker is not a variable
}

TEST(CrtpParam, TocInfoLayout) {
    const Packet req = encodeParamTocInfoRequest();
    EXPECT_EQ(wire(req), (V{0x2C, 0x03}));
    EXPECT_TRUE(decodeParamTocInfoRequest(req));

    const Packet rep = encodeParamTocInfo(0x0123, 0xA1B2C3D4u);
    EXPECT_EQ(wire(rep), (V{0x20, 0x03, 0x23, 0x01, 0xD4, 0xC3, 0xB2, 0xA1}));
    const auto d = decodeParamTocInfo(rep);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->count, 0x0123);
    EXPECT_EQ(d->crc, 0xA1B2C3D4u);
}

TEST(CrtpParam, TocItemLayoutAndRoundTrip) {
    EXPECT_EQ(wire(encodeParamTocItemRequest(0x0105)), (V{0x2C, 0x02, 0x05, 0x01}));
    EXPECT_EQ(*decodeParamTocItemRequest(encodeParamTocItemRequest(0x0105)), 0x0105);

    TocItem item{7, param_type::kFloat | param_type::kReadOnly, name("pid"), name("kp")};
    const auto p = encodeParamTocItem(item);
    ASSERT_TRUE(p);
    EXPECT_EQ(wire(*p), (V{0x20, 0x02, 0x07, 0x00, 0x46, 'p', 'i', 'd', 0, 'k', 'p', 0}));
    const auto d = decodeParamTocItem(*p);
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->found);
    EXPECT_EQ(d->item.id, 7);
    EXPECT_EQ(d->item.type, 0x46);
    EXPECT_EQ(d->item.group.view(), "pid");
    EXPECT_EQ(d->item.name.view(), "kp");

    const Packet nf = encodeParamTocItemNotFound();
    EXPECT_EQ(wire(nf), (V{0x20, 0x02}));
    const auto dn = decodeParamTocItem(nf);
    ASSERT_TRUE(dn);
    EXPECT_FALSE(dn->found);
}

TEST(CrtpParam, TocItemNameLimits) {
    // group + name ≤ 24 characters (4 + 24 + 2 NULs = 30 bytes).
    TocItem ok{1, param_type::kUint8, name("abcdefghijkl"), name("mnopqrstuvwx")};
    const auto p = encodeParamTocItem(ok);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->size, 30);
    TocItem too_long{1, param_type::kUint8, name("abcdefghijkl"), name("mnopqrstuvwxy")};
    EXPECT_FALSE(encodeParamTocItem(too_long));
    TocItem empty_name{1, param_type::kUint8, name("g"), name("")};
    EXPECT_FALSE(encodeParamTocItem(empty_name));
    TocItem bad_type{1, 0x04, name("g"), name("n")};
    EXPECT_FALSE(encodeParamTocItem(bad_type));

    // Missing terminator, trailing junk, control characters: rejected.
    EXPECT_EQ(decodeParamTocItem(test::fromWire({0x20, 2, 1, 0, 8, 'g', 0, 'n'})).error,
              DecodeError::BadString);
    EXPECT_EQ(decodeParamTocItem(test::fromWire({0x20, 2, 1, 0, 8, 'g', 0, 'n', 0, 'x'})).error,
              DecodeError::TooLong);
    EXPECT_EQ(decodeParamTocItem(test::fromWire({0x20, 2, 1, 0, 8, 'g', 0, 0x07, 0})).error,
              DecodeError::BadString);
    EXPECT_EQ(decodeParamTocItem(test::fromWire({0x20, 2, 1, 0, 8, 'g', 0, 0})).error,
              DecodeError::BadString);
    EXPECT_EQ(decodeParamTocItem(test::fromWire({0x20, 2, 1, 0, 0x81, 'g', 0, 'n', 0})).error,
              DecodeError::OutOfRange);
}

TEST(CrtpParam, ReadLayout) {
    EXPECT_EQ(wire(encodeParamReadRequest(0x0203)), (V{0x2D, 0x03, 0x02}));
    EXPECT_EQ(*decodeParamReadRequest(encodeParamReadRequest(0x0203)), 0x0203);

    const auto rep = encodeParamReadReply(0x0203, value({0x00, 0x00, 0x80, 0x3F}));
    ASSERT_TRUE(rep);
    EXPECT_EQ(wire(*rep), (V{0x21, 0x03, 0x02, 0x00, 0x00, 0x00, 0x80, 0x3F}));
    const auto d = decodeParamReadReply(*rep);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->id, 0x0203);
    EXPECT_EQ(d->status, 0);
    EXPECT_EQ(*paramValueToFloat(param_type::kFloat, d->value), 1.0f);

    const Packet err = encodeParamReadError(9);
    EXPECT_EQ(wire(err), (V{0x21, 0x09, 0x00, 0x02}));
    const auto de = decodeParamReadReply(err);
    ASSERT_TRUE(de);
    EXPECT_EQ(de->status, kErrNoEnt);
    EXPECT_EQ(de->value.size, 0);

    // A 3-byte value is no declared size.
    EXPECT_EQ(decodeParamReadReply(test::fromWire({0x21, 1, 0, 0, 1, 2, 3})).error,
              DecodeError::BadLength);
    EXPECT_FALSE(encodeParamReadReply(1, value({1, 2, 3})));
}

TEST(CrtpParam, WriteLayoutAndReplies) {
    const auto w = encodeParamWrite(0x0010, value({0x34, 0x12}));
    ASSERT_TRUE(w);
    EXPECT_EQ(wire(*w), (V{0x2E, 0x10, 0x00, 0x34, 0x12}));
    const auto d = decodeParamWrite(*w);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->id, 0x10);
    EXPECT_EQ(*paramValueToFloat(param_type::kUint16, d->value), 4660.0f);

    // The firmware echoes the request as the reply.
    const Packet echo = paramWriteReply(*w);
    EXPECT_EQ(wire(echo), (V{0x22, 0x10, 0x00, 0x34, 0x12}));
    EXPECT_EQ(decodeParamWriteReply(echo)->value, d->value);
    EXPECT_EQ(wire(encodeParamWriteNotFound(0x10)), (V{0x22, 0x10, 0x00, 0x02}));
    EXPECT_EQ(decodeParamWrite(test::fromWire({0x2E, 0x10, 0x00})).error, DecodeError::TooShort);
}

TEST(CrtpParam, SetByNameLayoutAndChecks) {
    ParamSetByName m{name("pid"), name("kp"), param_type::kFloat,
                     value({0x00, 0x00, 0x20, 0x41})};  // 10.0f
    const auto p = encodeParamSetByName(m);
    ASSERT_TRUE(p);
    EXPECT_EQ(wire(*p),
              (V{0x2F, 0x00, 'p', 'i', 'd', 0, 'k', 'p', 0, 0x06, 0x00, 0x00, 0x20, 0x41}));
    const auto d = decodeParamSetByName(*p);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->group.view(), "pid");
    EXPECT_EQ(d->name.view(), "kp");
    EXPECT_EQ(d->type, param_type::kFloat);
    EXPECT_EQ(*paramValueToFloat(d->type, d->value), 10.0f);

    // Value size must match the type.
    EXPECT_EQ(decodeParamSetByName(test::fromWire({0x2F, 0, 'g', 0, 'n', 0, 0x06, 1, 2})).error,
              DecodeError::TooShort);
    EXPECT_EQ(decodeParamSetByName(test::fromWire({0x2F, 0, 'g', 0, 'n', 0, 0x08, 1, 2})).error,
              DecodeError::TooLong);
    m.value = value({1});
    EXPECT_FALSE(encodeParamSetByName(m));

    ParamSetByNameReply r{name("pid"), name("kp"), kErrAccess};
    const auto rp = encodeParamSetByNameReply(r);
    ASSERT_TRUE(rp);
    EXPECT_EQ(wire(*rp), (V{0x23, 0x00, 'p', 'i', 'd', 0, 'k', 'p', 0, 13}));
    const auto dr = decodeParamSetByNameReply(*rp);
    ASSERT_TRUE(dr);
    EXPECT_EQ(dr->result, kErrAccess);
    EXPECT_EQ(dr->name.view(), "kp");
}

TEST(CrtpParam, ValueUpdatedAndMiscV2) {
    const auto p = encodeParamValueUpdated(0x0102, value({5}));
    ASSERT_TRUE(p);
    EXPECT_EQ(wire(*p), (V{0x23, 0x01, 0x02, 0x01, 0x05}));
    const auto d = decodeParamValueUpdated(*p);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->id, 0x0102);
    EXPECT_EQ(d->value.size, 1);

    EXPECT_EQ(wire(encodeParamMiscRequest(ParamMisc::GetDefaultValueV2, 3)),
              (V{0x2F, 0x08, 0x03, 0x00}));
    const auto rp = encodeParamMiscReply(ParamMisc::GetDefaultValueV2,
                                         ParamMiscReply{3, 0, value({0, 0, 0x80, 0x3F})});
    ASSERT_TRUE(rp);
    EXPECT_EQ(wire(*rp), (V{0x23, 0x08, 0x03, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3F}));
    const auto dr = decodeParamMiscReply(*rp, ParamMisc::GetDefaultValueV2);
    ASSERT_TRUE(dr);
    EXPECT_EQ(*paramValueToFloat(param_type::kFloat, dr->value), 1.0f);
    const auto ext = encodeParamMiscReply(ParamMisc::GetExtendedTypeV2,
                                          ParamMiscReply{3, 0, value({kParamExtPersistent})});
    ASSERT_TRUE(ext);
    EXPECT_EQ(wire(*ext), (V{0x23, 0x07, 0x03, 0x00, 0x00, 0x01}));
    EXPECT_EQ(decodeParamMiscReply(*ext, ParamMisc::GetDefaultValueV2).error,
              DecodeError::WrongCommand);
}

TEST(CrtpParam, ValueConversionRoundsAndSaturates) {
    using namespace param_type;
    EXPECT_EQ(*paramValueToFloat(kUint8, *paramValueFromFloat(kUint8, 300.0f)), 255.0f);
    EXPECT_EQ(*paramValueToFloat(kUint8, *paramValueFromFloat(kUint8, -3.0f)), 0.0f);
    EXPECT_EQ(*paramValueToFloat(kInt8, *paramValueFromFloat(kInt8, -200.0f)), -128.0f);
    EXPECT_EQ(*paramValueToFloat(kInt16, *paramValueFromFloat(kInt16, -2.6f)), -3.0f);
    EXPECT_EQ(*paramValueToFloat(kInt32, *paramValueFromFloat(kInt32, 1e10f)), 2147483648.0f);
    EXPECT_EQ(*paramValueToFloat(kUint32, *paramValueFromFloat(kUint32, 123456.0f)), 123456.0f);
    EXPECT_EQ(*paramValueToFloat(kInt64, *paramValueFromFloat(kInt64, -5.0f)), -5.0f);
    EXPECT_EQ(*paramValueToFloat(kUint64, *paramValueFromFloat(kUint64, 7.0f)), 7.0f);
    EXPECT_EQ(*paramValueToFloat(kFp16, *paramValueFromFloat(kFp16, 0.5f)), 0.5f);
    EXPECT_EQ(*paramValueToFloat(kFloat, *paramValueFromFloat(kFloat, 3.25f)), 3.25f);
    EXPECT_EQ(*paramValueToFloat(kUint8, *paramValueFromFloat(kUint8, NAN)), 0.0f);
    EXPECT_EQ(paramValueFromFloat(kInt16, -2.0f)->view().size(), 2u);
    EXPECT_EQ(paramValueFromFloat(kInt16, -2.0f)->bytes[1], 0xFF);  // two's complement, LE
    EXPECT_FALSE(paramValueFromFloat(kDouble, 1.0f));
    EXPECT_FALSE(paramValueToFloat(kFloat, value({1, 2})));  // size mismatch
}

}  // namespace
}  // namespace ns::crtp
