// The generated description of parameters and log variables (core/catalog/catalog.hpp): lookups
// and the rules docs/parameters.md states for its entries.
#include "core/catalog/catalog.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

using namespace ns::catalog;

TEST(Catalog, FullNameMatchesGroupDotNameExactly) {
    static_assert(isFullName("posCtl", "kpX", "posCtl.kpX"));
    EXPECT_TRUE(isFullName("a", "b", "a.b"));
    EXPECT_FALSE(isFullName("posCtl", "kpX", "posCtl.kp"));
    EXPECT_FALSE(isFullName("posCtl", "kp", "posCtl.kpX"));
    EXPECT_FALSE(isFullName("posCtl", "kpX", "posCtlkpX"));
    EXPECT_FALSE(isFullName("posCtl", "kpX", "posCt"));
    EXPECT_FALSE(isFullName("posCtl", "kpX", ""));
}

TEST(Catalog, LookupsFindTheEntryOrNothing) {
    const ParamSpec* kp = findParamSpec("posCtl.kpY");
    ASSERT_NE(kp, nullptr);
    EXPECT_STREQ(kp->unit, "1/s2");
    EXPECT_EQ(kp->type, ValueType::Float);
    EXPECT_EQ(kp->in_flight, InFlight::Banded);
    EXPECT_EQ(findParamSpec("posCtl.kpW"), nullptr);
    EXPECT_EQ(findParamSpec("posCtl"), nullptr);

    const LogVarSpec* z = findLogVarSpec("stateEstimate.z");
    ASSERT_NE(z, nullptr);
    EXPECT_STREQ(z->unit, "m");
    EXPECT_EQ(findLogVarSpec("stateEstimate.w"), nullptr);
}

TEST(Catalog, ParamEntriesAreUniqueShortAndHoldTheirDefault) {
    std::set<std::string> names;
    ASSERT_GT(kParamSpecCount, 100u);
    for (const ParamSpec& s : kParamSpecs) {
        const std::string name = std::string(s.group) + "." + s.name;
        EXPECT_TRUE(names.insert(name).second) << "duplicate " << name;
        // The CRTP TOC carries group and name of one entry in one packet.
        EXPECT_LE(std::strlen(s.group) + std::strlen(s.name), 24u) << name;
        EXPECT_LE(s.min, s.default_value) << name;
        EXPECT_LE(s.default_value, s.max) << name;
        if (s.in_flight == InFlight::Banded) {
            EXPECT_EQ(s.type, ValueType::Float) << name;
            EXPECT_LE(s.band_lo, 1.0f) << name;
            EXPECT_GE(s.band_hi, 1.0f) << name;
        }
    }
}

TEST(Catalog, LogEntriesAreUniqueAndHaveAUnit) {
    std::set<std::string> names;
    ASSERT_GT(kLogVarSpecCount, 50u);
    for (const LogVarSpec& s : kLogVarSpecs) {
        const std::string name = std::string(s.group) + "." + s.name;
        EXPECT_TRUE(names.insert(name).second) << "duplicate " << name;
        EXPECT_GT(std::strlen(s.unit), 0u) << name;
    }
}
