// The tuning side of the engine against a simulated vehicle in lockstep: the parameter
// catalogue (TOC + the description in core/catalog), read-all, checked writes confirmed by the
// vehicle, and the refusal of out-of-limits writes before anything goes on air.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/station/param_catalog.hpp"
#include "firmware/params.hpp"
#include "firmware/services/param_table.hpp"
#include "serve_rig.hpp"

using namespace std::chrono_literals;

namespace {

bool connectOne(rig::ServeRig& r) {
    return r.station->connect().ok &&
           r.runUntil([&] { return r.all([](auto& s) { return s.connect.ready(); }); }, 30s);
}

}  // namespace

TEST(ParamCatalog, FirmwareTableDescribesEveryEntryWithItsLimitsAndDefault) {
    const auto c = ns::station::ParamCatalog::fromFirmwareTable();
    ASSERT_EQ(c.size(), ns::fw::paramCount());
    const auto* kp = c.find("posCtl.kpX");
    ASSERT_NE(kp, nullptr);
    EXPECT_EQ(kp->unit, "1/s2");
    EXPECT_EQ(kp->type_name, "float");
    EXPECT_DOUBLE_EQ(kp->min, 0.5);  // no zero stiffness (docs/protocol.md, parameters in flight)
    EXPECT_DOUBLE_EQ(kp->max, 100.0);
    ASSERT_TRUE(kp->default_value.has_value());
    EXPECT_FLOAT_EQ(static_cast<float>(*kp->default_value),
                    ns::fw::defaultFlightParams().position.kp.x());
    const auto* hz = c.find("sys.tickHz");
    ASSERT_NE(hz, nullptr);
    EXPECT_TRUE(hz->read_only);
    EXPECT_TRUE(c.find("ctrl.type")->integer);
    EXPECT_EQ(c.find("nope.nothing"), nullptr);

    EXPECT_FALSE(c.checkWrite("posCtl.kpX", 7.0).has_value());
    EXPECT_TRUE(c.checkWrite("posCtl.kpX", 100.5).has_value());
    EXPECT_TRUE(c.checkWrite("posCtl.kpX", -1.0).has_value());
    EXPECT_TRUE(c.checkWrite("posCtl.kpX", std::nan("")).has_value());
    EXPECT_TRUE(c.checkWrite("sys.tickHz", 1000.0).has_value());
    EXPECT_TRUE(c.checkWrite("ctrl.type", 1.5).has_value());
    EXPECT_FALSE(c.checkWrite("ctrl.type", 1.0).has_value());
    EXPECT_TRUE(c.checkWrite("nope.nothing", 1.0).has_value());
}

TEST(ParamCatalog, DescriptionSeenByTheStationIsTheFirmwaresTable) {
    // The station reads core/catalog, the firmware binds the same description to its fields:
    // name, TOC id and type byte, unit, limits and default agree for every parameter.
    const auto c = ns::station::ParamCatalog::fromFirmwareTable();
    ASSERT_EQ(c.size(), ns::fw::paramCount());
    for (std::size_t i = 0; i < ns::fw::paramCount(); ++i) {
        const ns::fw::ParamDescriptor& d = ns::fw::paramAt(i);
        const ns::station::CatalogParam& e = c.entries()[i];
        const std::string name = std::string(d.group) + "." + d.name;
        EXPECT_EQ(e.fullName(), name);
        EXPECT_EQ(e.id, i) << name;
        EXPECT_EQ(e.toc_type, ns::fw::crtpTypeOf(d)) << name;
        EXPECT_EQ(e.unit, d.unit) << name;
        EXPECT_EQ(e.min, static_cast<double>(d.min)) << name;
        EXPECT_EQ(e.max, static_cast<double>(d.max)) << name;
        EXPECT_EQ(e.read_only, d.read_only) << name;
        ASSERT_TRUE(e.default_value.has_value()) << name;
        EXPECT_EQ(*e.default_value, static_cast<double>(ns::fw::defaultParam(d))) << name;
    }
}

TEST(ParamCatalog, VehicleTocMergedWithTheTableReadAllAndConfirmedWrite) {
    rig::Options o;
    o.vehicles = 1;
    rig::ServeRig r(o);
    EXPECT_FALSE(r.station->paramCatalog("cf1").has_value());  // no TOC before connecting
    ASSERT_TRUE(connectOne(r)) << r.describe();

    std::vector<std::tuple<std::string, std::string, double>> updates;
    r.station->setParamUpdateHandler([&](const std::string& v, const std::string& p, double x) {
        updates.emplace_back(v, p, x);
    });

    auto cat = r.station->paramCatalog("cf1");
    ASSERT_TRUE(cat.has_value());
    EXPECT_GE(cat->size(), ns::fw::paramCount());  // the table plus the services' parameters
    const auto* kp = cat->find("posCtl.kpX");
    ASSERT_NE(kp, nullptr);
    EXPECT_TRUE(kp->in_firmware_table);
    EXPECT_EQ(kp->unit, "1/s2");
    EXPECT_TRUE(cat->find("sys.tickHz")->read_only);  // from the TOC's flag and the table
    // A service parameter the table does not describe still has its wire type and range.
    std::size_t outside_table = 0;
    for (const auto& e : cat->entries()) {
        if (!e.in_firmware_table) {
            ++outside_table;
            EXPECT_FALSE(e.default_value.has_value()) << e.fullName();
            EXPECT_LE(e.min, e.max) << e.fullName();
        }
    }
    EXPECT_GT(outside_table, 0u);

    std::size_t failed = 999, lastTotal = 0;
    bool finished = false;
    ASSERT_TRUE(r.station
                    ->readAllParams(
                        "cf1", [&](std::size_t, std::size_t total) { lastTotal = total; },
                        [&](std::size_t f) {
                            failed = f;
                            finished = true;
                        })
                    .ok);
    ASSERT_TRUE(r.runUntil([&] { return finished; }, 30s));
    EXPECT_EQ(failed, 0u);
    EXPECT_EQ(lastTotal, cat->size());
    cat = r.station->paramCatalog("cf1");
    EXPECT_EQ(cat->valuesKnown(), cat->size());
    // The vehicle flies the firmware defaults, so what it reports is the table's default.
    EXPECT_NEAR(*cat->find("posCtl.kpX")->value, *cat->find("posCtl.kpX")->default_value, 1e-6);
    EXPECT_FALSE(updates.empty());

    // A write within the limits: the vehicle's echo confirms it, the catalogue shows it.
    updates.clear();
    std::optional<ns::radio::ParamResult> reply;
    ASSERT_TRUE(r.station
                    ->writeParam("cf1", "posCtl.kpX", 7.25,
                                 [&](const ns::radio::ParamResult& p) { reply = p; })
                    .ok);
    ASSERT_TRUE(r.runUntil([&] { return reply.has_value(); }, 5s));
    ASSERT_TRUE(reply->ok()) << ns::radio::toString(reply->status);
    ASSERT_TRUE(reply->value.has_value());
    EXPECT_DOUBLE_EQ(reply->value->toDouble(), 7.25);
    EXPECT_DOUBLE_EQ(*r.station->paramCatalog("cf1")->find("posCtl.kpX")->value, 7.25);
    r.run(40ms);
    bool pushed = false;
    for (const auto& [v, p, x] : updates) {
        pushed = pushed || (v == "cf1" && p == "posCtl.kpX" && x == 7.25);
    }
    EXPECT_TRUE(pushed);

    // Beyond the limits, read-only, unknown: refused at once, nothing sent, the value stays.
    bool called = false;
    const auto beyond = r.station->writeParam(
        "cf1", "posCtl.kpX", 1000.0, [&](const ns::radio::ParamResult&) { called = true; });
    EXPECT_FALSE(beyond.ok);
    EXPECT_NE(beyond.message.find("posCtl.kpX"), std::string::npos) << beyond.message;
    EXPECT_NE(beyond.message.find("outside"), std::string::npos) << beyond.message;
    EXPECT_FALSE(r.station->writeParam("cf1", "sys.tickHz", 1000.0).ok);
    EXPECT_FALSE(r.station->writeParam("cf1", "no.such", 1.0).ok);
    EXPECT_FALSE(r.station->writeParam("cf9", "posCtl.kpX", 1.0).ok);
    r.run(200ms);
    EXPECT_FALSE(called);
    std::optional<ns::radio::ParamResult> readBack;
    ASSERT_TRUE(
        r.station
            ->readParam("cf1", "posCtl.kpX", [&](const ns::radio::ParamResult& p) { readBack = p; })
            .ok);
    ASSERT_TRUE(r.runUntil([&] { return readBack.has_value(); }, 5s));
    ASSERT_TRUE(readBack->ok());
    EXPECT_DOUBLE_EQ(readBack->value->toDouble(), 7.25);
}
