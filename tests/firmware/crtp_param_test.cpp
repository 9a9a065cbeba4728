// Param service (port 2, TOC v2): a client's view — fetch the whole TOC, check its CRC by
// recomputing it from the items, read / write / set-by-name, read-only refusal, value pushes.
#include <bit>
#include <cstring>
#include <map>
#include <set>
#include <string>

#include "crtp_test_fixture.hpp"

namespace ns::fw {
namespace {

using test::RouterFixture;
namespace pt = crtp::param_type;

struct FetchedToc {
    std::uint16_t count = 0;
    std::uint32_t crc = 0;
    std::vector<crtp::TocItem> items;
};

FetchedToc fetchParamToc(RouterFixture& f) {
    FetchedToc toc;
    const auto info = f.exchange(crtp::encodeParamTocInfoRequest());
    EXPECT_TRUE(info);
    const auto decoded = crtp::decodeParamTocInfo(*info);
    EXPECT_TRUE(decoded);
    toc.count = decoded->count;
    toc.crc = decoded->crc;
    for (std::uint16_t id = 0; id < toc.count; ++id) {
        const auto reply = f.exchange(crtp::encodeParamTocItemRequest(id));
        EXPECT_TRUE(reply) << id;
        const auto item = crtp::decodeParamTocItem(*reply);
        EXPECT_TRUE(item) << id;
        EXPECT_TRUE(item->found) << id;
        EXPECT_EQ(item->item.id, id);
        toc.items.push_back(item->item);
    }
    return toc;
}

// The firmware's chain (param_logic.c), written out from the reference independently of the
// services' code: over every table entry, group start / stop markers included,
// crc = CRC32(crc LE ‖ type ‖ name).
std::uint32_t recomputeCrc(const std::vector<crtp::TocItem>& items) {
    auto step = [](std::uint32_t crc, std::uint8_t type, const std::string& name) {
        std::vector<std::uint8_t> buf;
        for (int i = 0; i < 4; ++i) {
            buf.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
        }
        buf.push_back(type);
        buf.insert(buf.end(), name.begin(), name.end());
        return crtp::crc32(buf);
    };
    std::uint32_t crc = 0;
    std::string group;
    bool open = false;
    for (const auto& it : items) {
        const std::string g(it.group.view());
        if (!open || g != group) {
            if (open) {
                crc = step(crc, 0x80, "stop_" + group);
            }
            crc = step(crc, 0x81, g);
            group = g;
            open = true;
        }
        crc = step(crc, it.type, std::string(it.name.view()));
    }
    if (open) {
        crc = step(crc, 0x80, "stop_" + group);
    }
    return crc;
}

int idOf(const FetchedToc& toc, const std::string& group, const std::string& name) {
    for (const auto& it : toc.items) {
        if (it.group.view() == group && it.name.view() == name) {
            return it.id;
        }
    }
    return -1;
}

crtp::ParamValue floatValue(float v) {
    crtp::ParamValue out;
    out.size = 4;
    const auto bits = std::bit_cast<std::uint32_t>(v);
    for (int i = 0; i < 4; ++i) {
        out.bytes[i] = static_cast<std::uint8_t>(bits >> (8 * i));
    }
    return out;
}

float asFloat(const crtp::ParamValue& v) {
    std::uint32_t bits = 0;
    for (int i = 0; i < 4; ++i) {
        bits |= static_cast<std::uint32_t>(v.bytes[i]) << (8 * i);
    }
    return std::bit_cast<float>(bits);
}

std::optional<float> readFloat(RouterFixture& f, std::uint16_t id) {
    const auto r = f.exchange(crtp::encodeParamReadRequest(id));
    if (!r) {
        return std::nullopt;
    }
    const auto d = crtp::decodeParamReadReply(*r);
    if (!d || d->status != 0 || d->value.size != 4) {
        return std::nullopt;
    }
    return asFloat(d->value);
}

TEST(CrtpParam, TocCoversBothTablesWithValidUniqueNamesAndMatchingCrc) {
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    EXPECT_EQ(toc.count, paramCount() + serviceParamCount());
    std::set<std::string> names;
    for (const auto& it : toc.items) {
        EXPECT_LE(it.group.length + it.name.length, 24u);
        EXPECT_TRUE(crtp::paramTypeValid(it.type));
        EXPECT_TRUE(
            names.insert(std::string(it.group.view()) + "." + std::string(it.name.view())).second)
            << "duplicate " << it.group.view() << "." << it.name.view();
    }
    EXPECT_EQ(recomputeCrc(toc.items), toc.crc);
    // Bitcraze names that scripts rely on.
    for (const char* n : {"hlCommander.groupmask", "stabilizer.stop", "locSrv.extPosStdDev",
                          "ctrl.type", "posCtl.kpX", "calib.qbmRoll", "veh.mass"}) {
        EXPECT_TRUE(names.count(n)) << n;
    }
    // Out of range: the one-byte reply.
    const auto none = f.exchange(crtp::encodeParamTocItemRequest(toc.count));
    ASSERT_TRUE(none);
    const auto decoded = crtp::decodeParamTocItem(*none);
    ASSERT_TRUE(decoded);
    EXPECT_FALSE(decoded->found);
}

TEST(CrtpParam, CrcChangesWhenTheTableChanges) {
    // A client caches the TOC by CRC: a different table must give a different CRC.
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    std::vector<crtp::TocItem> changed = toc.items;
    changed.back().name.assign("renamed");
    EXPECT_NE(recomputeCrc(changed), toc.crc);
    changed = toc.items;
    changed.front().type = static_cast<std::uint8_t>(changed.front().type ^ pt::kReadOnly);
    EXPECT_NE(recomputeCrc(changed), toc.crc);
}

TEST(CrtpParam, ReadMatchesTheVehiclesTable) {
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    const int id = idOf(toc, "posCtl", "kpX");
    ASSERT_GE(id, 0);
    const auto v = readFloat(f, static_cast<std::uint16_t>(id));
    ASSERT_TRUE(v);
    EXPECT_EQ(*v, f.vehicle.params().position.kp.x());
    // Unknown id: [id, ENOENT].
    const auto err = f.exchange(crtp::encodeParamReadRequest(toc.count));
    ASSERT_TRUE(err);
    const auto d = crtp::decodeParamReadReply(*err);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->status, crtp::kErrNoEnt);
}

TEST(CrtpParam, WriteRoundTripChangesTheVehicle) {
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    const auto id = static_cast<std::uint16_t>(idOf(toc, "posCtl", "kpX"));
    const float before = f.vehicle.params().position.kp.x();
    const float wanted = before + 0.75f;
    const auto req = crtp::encodeParamWrite(id, floatValue(wanted));
    ASSERT_TRUE(req);
    const auto reply = f.exchange(*req);
    ASSERT_TRUE(reply);
    const auto echo = crtp::decodeParamWriteReply(*reply);
    ASSERT_TRUE(echo);
    EXPECT_EQ(echo->id, id);
    EXPECT_EQ(asFloat(echo->value), wanted);
    EXPECT_EQ(f.vehicle.params().position.kp.x(), wanted);
    EXPECT_EQ(*readFloat(f, id), wanted);
    // A host write is not pushed back as a value update.
    f.tick(30);
    EXPECT_TRUE(f.take(crtp::Port::Param, 3).empty());
}

TEST(CrtpParam, ReadOnlyWriteIsSilentAndChangesNothing) {
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    const int id = idOf(toc, "sys", "tickHz");
    ASSERT_GE(id, 0);
    EXPECT_TRUE(crtp::paramReadOnly(toc.items[static_cast<std::size_t>(id)].type));
    const auto req = crtp::encodeParamWrite(static_cast<std::uint16_t>(id), floatValue(10.0f));
    f.take(crtp::Port::Param);
    f.send(*req);
    EXPECT_TRUE(f.take(crtp::Port::Param).empty());  // the stock firmware does not answer
    EXPECT_EQ(f.vehicle.params().vehicle.tick_rate_hz, 1000.0f);
}

TEST(CrtpParam, OutOfRangeWriteIsRefusedAndTheReplyTellsTheKeptValue) {
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    const auto id = static_cast<std::uint16_t>(idOf(toc, "veh", "mass"));
    const float before = f.vehicle.params().vehicle.mass_kg;
    const auto reply = f.exchange(*crtp::encodeParamWrite(id, floatValue(5.0f)));
    ASSERT_TRUE(reply);
    const auto echo = crtp::decodeParamWriteReply(*reply);
    ASSERT_TRUE(echo);
    EXPECT_EQ(asFloat(echo->value), before);
    EXPECT_EQ(f.vehicle.params().vehicle.mass_kg, before);
}

TEST(CrtpParam, WriteWithTheWrongSizeOrUnknownIdIsHandled) {
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    const auto id = static_cast<std::uint16_t>(idOf(toc, "posCtl", "kpX"));
    crtp::ParamValue two;
    two.size = 2;
    f.take(crtp::Port::Param);
    f.send(*crtp::encodeParamWrite(id, two));
    EXPECT_TRUE(f.take(crtp::Port::Param).empty());
    const auto unknown = f.exchange(*crtp::encodeParamWrite(toc.count, floatValue(1.0f)));
    ASSERT_TRUE(unknown);
    EXPECT_EQ(unknown->size, 3u);
    EXPECT_EQ(unknown->data[2], crtp::kErrNoEnt);
}

TEST(CrtpParam, Uint8AndServiceParamsWrite) {
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    const auto id = static_cast<std::uint16_t>(idOf(toc, "hlCommander", "groupmask"));
    EXPECT_EQ(crtp::paramValueType(toc.items[id].type), pt::kUint8);
    crtp::ParamValue v;
    v.size = 1;
    v.bytes[0] = 6;
    ASSERT_TRUE(f.exchange(*crtp::encodeParamWrite(id, v)));
    EXPECT_EQ(f.router.serviceParams().hl_groupmask, 6);
    const auto r = crtp::decodeParamReadReply(*f.exchange(crtp::encodeParamReadRequest(id)));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->value.size, 1u);
    EXPECT_EQ(r->value.bytes[0], 6);
}

TEST(CrtpParam, SetByNameResults) {
    RouterFixture f;
    auto setByName = [&](const char* g, const char* n, std::uint8_t type,
                         const crtp::ParamValue& v) -> int {
        crtp::ParamSetByName m;
        m.group.assign(g);
        m.name.assign(n);
        m.type = type;
        m.value = v;
        const auto req = crtp::encodeParamSetByName(m);
        if (!req) {
            return -1;
        }
        const auto reply = f.exchange(*req);
        if (!reply) {
            return -2;
        }
        const auto d = crtp::decodeParamSetByNameReply(*reply);
        return d ? d->result : -3;
    };
    EXPECT_EQ(setByName("posCtl", "kdY", pt::kFloat, floatValue(3.25f)), 0);
    EXPECT_EQ(f.vehicle.params().position.kd.y(), 3.25f);
    EXPECT_EQ(setByName("posCtl", "kdY", pt::kUint8, floatValue(1.0f)), -1);  // size mismatch
    crtp::ParamValue b;
    b.size = 1;
    EXPECT_EQ(setByName("posCtl", "kdY", pt::kUint8, b), crtp::kErrInval);
    EXPECT_EQ(setByName("sys", "tickHz", pt::kFloat, floatValue(5.0f)), crtp::kErrAccess);
    EXPECT_EQ(setByName("nope", "nothing", pt::kFloat, floatValue(5.0f)), crtp::kErrNoEnt);
}

TEST(CrtpParam, FirmwareChangesArePushedAsValueUpdates) {
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    const auto ctrl = static_cast<std::uint16_t>(idOf(toc, "ctrl", "type"));
    f.tick(20);
    f.take(crtp::Port::Param);
    // The firmware itself switches the controller (and loads its preset).
    f.vehicle.selectController(ControllerKind::Paper, true);
    f.tick(50);
    const auto pushes = f.take(crtp::Port::Param, 3);
    ASSERT_FALSE(pushes.empty());
    bool saw_ctrl = false;
    for (const auto& p : pushes) {
        const auto u = crtp::decodeParamValueUpdated(p);
        ASSERT_TRUE(u);
        const auto current = f.router.paramTable().read(u->id);
        EXPECT_EQ(u->value, current);
        if (u->id == ctrl) {
            saw_ctrl = true;
            EXPECT_EQ(u->value.bytes[0], static_cast<std::uint8_t>(ControllerKind::Paper));
        }
    }
    EXPECT_TRUE(saw_ctrl);
    // Nothing more once the host knows.
    f.tick(50);
    EXPECT_TRUE(f.take(crtp::Port::Param, 3).empty());
}

TEST(CrtpParam, DefaultValueAndExtendedType) {
    RouterFixture f;
    const FetchedToc toc = fetchParamToc(f);
    const auto id = static_cast<std::uint16_t>(idOf(toc, "posCtl", "kpX"));
    const float def = f.vehicle.params().position.kp.x();
    f.exchange(*crtp::encodeParamWrite(id, floatValue(def + 1.0f)));
    const auto reply =
        f.exchange(crtp::encodeParamMiscRequest(crtp::ParamMisc::GetDefaultValueV2, id));
    ASSERT_TRUE(reply);
    const auto d = crtp::decodeParamMiscReply(*reply, crtp::ParamMisc::GetDefaultValueV2);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->result, 0);
    EXPECT_EQ(asFloat(d->value), def);
    const auto ext = crtp::decodeParamMiscReply(
        *f.exchange(crtp::encodeParamMiscRequest(crtp::ParamMisc::GetExtendedTypeV2, id)),
        crtp::ParamMisc::GetExtendedTypeV2);
    ASSERT_TRUE(ext);
    EXPECT_EQ(ext->result, 0);
    EXPECT_EQ(ext->value.bytes[0] & crtp::kParamExtPersistent, 0);
    const auto missing = crtp::decodeParamMiscReply(
        *f.exchange(crtp::encodeParamMiscRequest(crtp::ParamMisc::GetDefaultValueV2, toc.count)),
        crtp::ParamMisc::GetDefaultValueV2);
    ASSERT_TRUE(missing);
    EXPECT_EQ(missing->result, crtp::kErrNoEnt);
}

}  // namespace
}  // namespace ns::fw

namespace ns::fw {
namespace {

// The push scan compares a slice of the table per tick: a change anywhere in the table, first or
// last entry, is pushed within one pass (table size / 16 ticks), and each change exactly once.
TEST(CrtpParam, ChangesAnywhereInTheTableArePushedWithinOneSlicedPass) {
    test::RouterFixture f;
    f.tick(20);
    f.take(crtp::Port::Param);
    ParamTable& table = f.router.paramTable();
    const std::size_t pass_ticks = (table.count() + 15) / 16;
    // Service params are plain fields the firmware stores into: `hlCommander.groupmask`.
    const int mask_id = table.find("hlCommander", "groupmask");
    ASSERT_GE(mask_id, 0);
    for (std::uint8_t value : {std::uint8_t{3}, std::uint8_t{9}}) {
        f.router.serviceParams().hl_groupmask = value;
        f.tick(static_cast<int>(pass_ticks) + 1);
        const auto pushes = f.take(crtp::Port::Param, 3);
        ASSERT_EQ(pushes.size(), 1u) << "value " << int(value);
        const auto u = crtp::decodeParamValueUpdated(pushes.front());
        ASSERT_TRUE(u);
        EXPECT_EQ(u->id, mask_id);
        EXPECT_EQ(u->value.bytes[0], value);
    }
    f.tick(static_cast<int>(pass_ticks) * 3);
    EXPECT_TRUE(f.take(crtp::Port::Param, 3).empty());
}

}  // namespace
}  // namespace ns::fw
