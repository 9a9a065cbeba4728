// The roster's checks as functions: vehicleNameProblem, endpointKey, printableText, and
// validateRoster naming the entry at fault for rosters built in code (the roster editor's).
#include <gtest/gtest.h>

#include "app/station/roster.hpp"

using namespace ns::station;

namespace {

VehicleSpec spec(const std::string& name, const std::string& uri, int32_t mocap) {
    VehicleSpec v;
    v.name = name;
    v.uri = uri;
    v.mocap_id = mocap;
    return v;
}

}  // namespace

TEST(RosterChecks, VehicleNames) {
    EXPECT_FALSE(vehicleNameProblem("cf1"));
    EXPECT_FALSE(vehicleNameProblem(std::string(kMaxVehicleNameLength, 'a')));
    EXPECT_TRUE(vehicleNameProblem(""));
    EXPECT_TRUE(vehicleNameProblem(std::string(kMaxVehicleNameLength + 1, 'a')));
    EXPECT_TRUE(vehicleNameProblem("a b"));
    EXPECT_TRUE(vehicleNameProblem(".hidden"));
    EXPECT_TRUE(vehicleNameProblem(std::string("cf\0", 3)));
}

TEST(RosterChecks, PrintableTextEscapesAndCuts) {
    EXPECT_EQ(printableText("cf1"), "cf1");
    EXPECT_EQ(printableText("a\tb\x7f"), "a\\x09b\\x7F");
    const std::string cut = printableText(std::string(1000, 'z'));
    EXPECT_EQ(cut, std::string(40, 'z') + "... (1000 characters)");
}

TEST(RosterChecks, EndpointKeys) {
    EXPECT_EQ(endpointKey("udp://localhost:19850"), endpointKey("udp://127.0.0.1:19850"));
    EXPECT_EQ(endpointKey("udp://[::1]:7"), endpointKey("udp://127.0.0.9:7"));
    EXPECT_NE(endpointKey("udp://127.0.0.1:7"), endpointKey("udp://127.0.0.1:8"));
    EXPECT_EQ(endpointKey("udp://10.1:5"), endpointKey("udp://10.0.0.1:5"));
    EXPECT_NE(endpointKey("udp://10.0.0.1:5"), endpointKey("udp://10.0.0.2:5"));
    EXPECT_EQ(endpointKey("udp://Station.Lab:5"), endpointKey("udp://station.lab.:5"));
    EXPECT_EQ(endpointKey("radio://0/80/2M/E7E7E7E701"),
              endpointKey("radio://1/80/2M/E7E7E7E701?safelink=0&autoping=0"));
    EXPECT_NE(endpointKey("radio://0/80/2M/E7E7E7E701"), endpointKey("radio://0/80/1M/E7E7E7E701"));
    EXPECT_EQ(endpointKey("usb://0"), endpointKey("usb://0"));
    EXPECT_FALSE(endpointKey("radio://0/200/2M"));
}

TEST(RosterChecks, ValidateNamesTheLaterEntryOfAClash) {
    Roster r;
    r.vehicles = {spec("a", "udp://127.0.0.1:19850", 1), spec("b", "udp://127.0.0.1:19851", 2),
                  spec("c", "udp://localhost:19850", 3)};
    try {
        validateRoster(r);
        FAIL() << "an alias of a's endpoint passed";
    } catch (const RosterError& e) {
        EXPECT_EQ(e.vehicle(), 2);
        EXPECT_EQ(e.field(), "c.uri");
    }
    r.vehicles[2] = spec("a", "udp://127.0.0.1:19852", 3);
    try {
        validateRoster(r);
        FAIL() << "a second 'a' passed";
    } catch (const RosterError& e) {
        EXPECT_EQ(e.vehicle(), 2);
    }
    r.vehicles[2] = spec("bad name", "udp://127.0.0.1:19852", 3);
    try {
        validateRoster(r);
        FAIL();
    } catch (const RosterError& e) {
        EXPECT_EQ(e.vehicle(), 2);
        EXPECT_EQ(e.field(), "name");
    }
    r.vehicles.clear();
    EXPECT_NO_THROW(validateRoster(r));  // the engine may run without vehicles
    for (std::size_t i = 0; i <= kMaxRosterVehicles; ++i) {
        r.vehicles.push_back(spec("cf" + std::to_string(i),
                                  "udp://127.0.0.1:" + std::to_string(20000 + i),
                                  static_cast<int32_t>(i)));
    }
    EXPECT_THROW(validateRoster(r), RosterError);
    r.vehicles.pop_back();
    EXPECT_NO_THROW(validateRoster(r));
}
