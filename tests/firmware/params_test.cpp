#include "firmware/params.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <string>

using namespace ns;
using namespace ns::fw;

TEST(ParamTable, NamesAreUniqueShortAndDefaultsWithinLimits) {
    std::set<std::string> names;
    ASSERT_GT(paramCount(), 100u);
    for (std::size_t i = 0; i < paramCount(); ++i) {
        const ParamDescriptor& d = paramAt(i);
        const std::string name = std::string(d.group) + "." + d.name;
        EXPECT_TRUE(names.insert(name).second) << "duplicate " << name;
        // The CRTP TOC (docs/crtp.md) carries group and name in one packet.
        EXPECT_LE(std::strlen(d.group) + std::strlen(d.name), 24u) << name;
        EXPECT_LE(d.min, d.max) << name;
        const float def = defaultParam(d);
        EXPECT_GE(def, d.min) << name;
        EXPECT_LE(def, d.max) << name;
    }
}

TEST(ParamTable, LookupReachesTheField) {
    FlightParams p = defaultFlightParams();
    const ParamDescriptor* d = findParam("posCtl.kpY");
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(setParam(p, *d, 4.25f), ParamStatus::Ok);
    EXPECT_EQ(p.position.kp.y(), 4.25f);
    EXPECT_EQ(getParam(p, *d), 4.25f);
    // Other axes untouched.
    EXPECT_EQ(p.position.kp.x(), defaultFlightParams().position.kp.x());

    EXPECT_EQ(setParam(p, "land.thresh", 0.2f), ParamStatus::Ok);
    EXPECT_EQ(p.landing.threshold_N, 0.2f);
    EXPECT_EQ(setParam(p, "veh.mass", 0.04f), ParamStatus::Ok);
    EXPECT_EQ(p.vehicle.mass_kg, 0.04f);
    EXPECT_EQ(setParam(p, "attObs.enable", 0.0f), ParamStatus::Ok);
    EXPECT_FALSE(p.torque_observer.enabled);
    EXPECT_EQ(setParam(p, "calib.samples", 250.0f), ParamStatus::Ok);
    EXPECT_EQ(p.level_calibration.samples_required, 250);
}

TEST(ParamTable, RejectsUnknownOutOfRangeReadOnlyAndFractionalEnums) {
    FlightParams p = defaultFlightParams();
    const FlightParams before = p;
    EXPECT_EQ(findParam("posCtl.nope"), nullptr);
    EXPECT_EQ(findParam("posCtl"), nullptr);
    EXPECT_EQ(findParam("posCtl.kpX.extra"), nullptr);
    EXPECT_EQ(setParam(p, "no.such", 1.0f), ParamStatus::Unknown);
    EXPECT_EQ(setParam(p, "posCtl.kpX", -1.0f), ParamStatus::OutOfRange);
    EXPECT_EQ(setParam(p, "posCtl.kpX", 1e6f), ParamStatus::OutOfRange);
    EXPECT_EQ(setParam(p, "posCtl.kpX", std::nanf("")), ParamStatus::OutOfRange);
    EXPECT_EQ(setParam(p, "sys.attHz", 500.0f), ParamStatus::ReadOnly);
    EXPECT_EQ(setParam(p, "ctrl.type", 1.5f), ParamStatus::NotInteger);
    EXPECT_EQ(setParam(p, "ctrl.type", 3.0f), ParamStatus::OutOfRange);
    EXPECT_EQ(p.position.kp, before.position.kp);
    EXPECT_EQ(p.controller, before.controller);
}

TEST(ParamTable, ControllerSelectionAndPresets) {
    FlightParams p = defaultFlightParams();
    EXPECT_EQ(getParam(p, *findParam("ctrl.type")), 0.0f);  // nanoswarm is the default

    applyControllerPreset(p, ControllerKind::Paper);
    EXPECT_EQ(p.controller, 1);
    // Section 4 of the paper.
    EXPECT_EQ(getParam(p, *findParam("attCtl.kpX")), 64.0f);
    EXPECT_EQ(getParam(p, *findParam("attCtl.kdZ")), 10.0f);
    EXPECT_EQ(getParam(p, *findParam("attObs.kY")), 6.0f);
    EXPECT_EQ(getParam(p, *findParam("attFilt.stiffness")), 36.0f);
    EXPECT_EQ(getParam(p, *findParam("attFilt.damping")), 36.0f);
    EXPECT_EQ(getParam(p, *findParam("posCtl.kpZ")), 3.5f);
    EXPECT_EQ(getParam(p, *findParam("posCtl.kdX")), 4.5f);
    EXPECT_EQ(getParam(p, *findParam("posCtl.kiX")), 0.0f);
    EXPECT_EQ(getParam(p, *findParam("posObs.kZ")), 3.0f);
    EXPECT_EQ(getParam(p, *findParam("veh.mass")), 0.033f);
    EXPECT_EQ(getParam(p, *findParam("calib.onGround")), 0.0f);

    applyControllerPreset(p, ControllerKind::Nanoswarm);
    EXPECT_EQ(p.controller, 0);
    EXPECT_GT(getParam(p, *findParam("posCtl.kiX")), 0.0f);
    EXPECT_EQ(getParam(p, *findParam("calib.onGround")), 1.0f);

    // A preset does not depend on what was loaded before.
    FlightParams q = defaultFlightParams();
    setParam(q, "posCtl.kiX", 7.0f);
    applyControllerPreset(q, ControllerKind::Paper);
    EXPECT_EQ(q.position.ki.x(), 0.0f);

    ControllerKind k{};
    EXPECT_TRUE(parseControllerName("euler-pid", k));
    EXPECT_EQ(k, ControllerKind::EulerPid);
    EXPECT_FALSE(parseControllerName("pid", k));
}
