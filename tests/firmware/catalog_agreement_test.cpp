// The firmware's parameter and log tables against the one description they are built from
// (core/catalog/*.tsv): entry by entry, in TOC order. Names, order and storage types are
// checked at compile time (firmware/params.cpp, firmware/telemetry.cpp); this pins the rest,
// above all the defaults, which the description repeats from defaultFlightParams().
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "core/catalog/catalog.hpp"
#include "crtp_test_fixture.hpp"
#include "firmware/params.hpp"
#include "firmware/services/param_table.hpp"
#include "firmware/telemetry.hpp"

using namespace ns;
using namespace ns::fw;

namespace {

std::string fullName(const char* group, const char* name) {
    return std::string(group) + "." + name;
}

ParamType expectedType(catalog::ValueType type) {
    switch (type) {
        case catalog::ValueType::Float:
            return ParamType::Float;
        case catalog::ValueType::Uint8:
            return ParamType::Uint8;
        case catalog::ValueType::Bool:
            return ParamType::Bool;
        case catalog::ValueType::Int32:
            return ParamType::Int32;
    }
    return ParamType::Float;
}

FlightWrite expectedKind(catalog::InFlight in_flight) {
    switch (in_flight) {
        case catalog::InFlight::Free:
            return FlightWrite::Free;
        case catalog::InFlight::Banded:
            return FlightWrite::Banded;
        case catalog::InFlight::GroundOnly:
            return FlightWrite::GroundOnly;
    }
    return FlightWrite::GroundOnly;
}

}  // namespace

TEST(CatalogAgreement, ParamTableIsTheDescriptionEntryByEntry) {
    ASSERT_EQ(paramCount(), catalog::kParamSpecCount);
    for (std::size_t i = 0; i < paramCount(); ++i) {
        const ParamDescriptor& d = paramAt(i);
        const catalog::ParamSpec& s = catalog::kParamSpecs[i];
        const std::string name = fullName(s.group, s.name);
        EXPECT_STREQ(d.group, s.group) << i;
        EXPECT_STREQ(d.name, s.name) << name;
        EXPECT_EQ(d.type, expectedType(s.type)) << name;
        EXPECT_STREQ(d.unit, s.unit) << name;
        EXPECT_EQ(d.min, s.min) << name;
        EXPECT_EQ(d.max, s.max) << name;
        EXPECT_EQ(d.read_only, s.read_only) << name;
        EXPECT_EQ(findParam(name.c_str()), &d) << name;
    }
}

TEST(CatalogAgreement, DescribedDefaultsAreTheFlightStacksDefaults) {
    // defaultFlightParams() (the core units' defaults with the nanoswarm preset) is what flies;
    // a preset change that the description does not follow fails here, naming the parameter.
    for (std::size_t i = 0; i < paramCount(); ++i) {
        const catalog::ParamSpec& s = catalog::kParamSpecs[i];
        EXPECT_EQ(defaultParam(paramAt(i)), s.default_value) << fullName(s.group, s.name);
    }
}

TEST(CatalogAgreement, FlightWriteRulesAreTheDescribedOnes) {
    for (std::size_t i = 0; i < paramCount(); ++i) {
        const catalog::ParamSpec& s = catalog::kParamSpecs[i];
        const FlightWriteRule rule = flightWriteRule(paramAt(i));
        const std::string name = fullName(s.group, s.name);
        EXPECT_EQ(rule.kind, expectedKind(s.in_flight)) << name;
        EXPECT_EQ(rule.lo, s.band_lo) << name;
        EXPECT_EQ(rule.hi, s.band_hi) << name;
    }
    // A stock alias keeps the rule of the field's own name (pidRate.rollKp).
    const FlightWriteRule alias = flightWriteRule(*findParam("pid_rate.roll_kp"));
    EXPECT_EQ(alias.kind, FlightWrite::Banded);
}

TEST(CatalogAgreement, ParamTocStartsWithTheDescriptionInOrder) {
    // What a client sees: the TOC's first entries are the described parameters, typed as the
    // description types them (the services' own parameters follow).
    test::RouterFixture f;
    const ParamTable& toc = f.router.paramTable();
    ASSERT_GE(toc.count(), catalog::kParamSpecCount);
    for (std::size_t i = 0; i < catalog::kParamSpecCount; ++i) {
        const catalog::ParamSpec& s = catalog::kParamSpecs[i];
        const ParamEntry e = toc.entry(static_cast<std::uint16_t>(i));
        EXPECT_STREQ(e.group, s.group) << i;
        EXPECT_STREQ(e.name, s.name) << i;
        EXPECT_FALSE(e.service) << i;
        EXPECT_EQ(e.type, crtpTypeOf(paramAt(i))) << fullName(s.group, s.name);
    }
}

TEST(CatalogAgreement, LogTableIsTheDescriptionEntryByEntry) {
    ASSERT_EQ(logVarCount(), catalog::kLogVarSpecCount);
    for (std::size_t i = 0; i < logVarCount(); ++i) {
        const LogVarDescriptor& d = logVar(i);
        const catalog::LogVarSpec& s = catalog::kLogVarSpecs[i];
        const std::string name = fullName(s.group, s.name);
        EXPECT_STREQ(d.group, s.group) << i;
        EXPECT_STREQ(d.name, s.name) << name;
        EXPECT_STREQ(d.unit, s.unit) << name;
        EXPECT_EQ(s.type, catalog::ValueType::Float) << name;  // the frame holds floats only
        EXPECT_EQ(findLogVar(name.c_str()), &d) << name;
        EXPECT_EQ(catalog::findLogVarSpec(name.c_str()), &s) << name;
    }
}
