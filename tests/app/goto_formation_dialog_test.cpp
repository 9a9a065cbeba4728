// The go-to and formation dialogs (app/ui/goto_dialog.hpp, formation_dialog.hpp): what the
// operator types becomes the station's GoToTarget and FormationSpec.
#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>

#include <numbers>

#include "app/ui/formation_dialog.hpp"
#include "app/ui/goto_dialog.hpp"
#include "console_fixture.hpp"

namespace {

using ns::ui::GoToRequest;
using ns::ui::GoToStart;

constexpr float kPi = std::numbers::pi_v<float>;

const std::vector<GoToStart> kTwo = {{"cf1", ns::Vec3(1.0f, 2.0f, 1.0f), 0.5f},
                                     {"cf2", ns::Vec3(-1.0f, 0.0f, 0.8f), 3.0f}};

}  // namespace

TEST(GoToTargets, AbsoluteGoesToThePointAndKeepsTheHeadingUnlessAsked) {
    GoToRequest r;
    r.value_m = ns::Vec3(0.5f, -0.5f, 1.2f);
    auto t = ns::ui::goToTargets(r, kTwo);
    ASSERT_EQ(t.size(), 1u) << "one point, one vehicle";
    EXPECT_EQ(t[0].vehicle, "cf1");
    EXPECT_EQ(t[0].position_m, r.value_m);
    EXPECT_FALSE(t[0].yaw_rad.has_value());
    r.yaw_deg = 90.0f;
    t = ns::ui::goToTargets(r, kTwo);
    ASSERT_TRUE(t[0].yaw_rad.has_value());
    EXPECT_NEAR(*t[0].yaw_rad, kPi / 2.0f, 1e-6f);
}

TEST(GoToTargets, RelativeMovesEveryVehicleByTheOffsetAndTurnsByTheYaw) {
    GoToRequest r;
    r.relative = true;
    r.value_m = ns::Vec3(0.25f, 0.0f, -0.2f);
    r.yaw_deg = 45.0f;
    const auto t = ns::ui::goToTargets(r, kTwo);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_TRUE(t[0].position_m.isApprox(ns::Vec3(1.25f, 2.0f, 0.8f)));
    EXPECT_TRUE(t[1].position_m.isApprox(ns::Vec3(-0.75f, 0.0f, 0.6f)));
    EXPECT_NEAR(*t[0].yaw_rad, 0.5f + kPi / 4.0f, 1e-5f);
    // 3.0 rad + 45° is past π: wrapped to the short way round.
    EXPECT_NEAR(*t[1].yaw_rad, 3.0f + kPi / 4.0f - 2.0f * kPi, 1e-5f);
}

TEST(GoToDialog, TheDialogsFieldsBecomeTheTargets) {
    console::app();
    ns::ui::GoToDialog one({kTwo[0]});
    EXPECT_FALSE(one.relativeCheck()->isChecked());
    EXPECT_DOUBLE_EQ(one.axis(0)->value(), 1.0);  // starts where the vehicle is
    std::vector<std::vector<ns::station::GoToTarget>> sent;
    QObject::connect(&one, &ns::ui::GoToDialog::goToRequested,
                     [&](const std::vector<ns::station::GoToTarget>& t) { sent.push_back(t); });
    one.axis(0)->setValue(0.4);
    one.yawCheck()->setChecked(true);
    one.yawBox()->setValue(-90.0);
    one.accept();
    ASSERT_EQ(sent.size(), 1u);
    const auto& t = sent[0];
    ASSERT_EQ(t.size(), 1u);
    EXPECT_TRUE(t[0].position_m.isApprox(ns::Vec3(0.4f, 2.0f, 1.0f)));
    EXPECT_NEAR(*t[0].yaw_rad, -kPi / 2.0f, 1e-5f);

    // Two vehicles: relative only, starting from a zero offset.
    ns::ui::GoToDialog both(kTwo);
    EXPECT_TRUE(both.relativeCheck()->isChecked());
    EXPECT_FALSE(both.relativeCheck()->isEnabled());
    EXPECT_DOUBLE_EQ(both.axis(2)->value(), 0.0);
    both.axis(2)->setValue(0.3);
    const auto rt = ns::ui::goToTargets(both.request(), kTwo);
    ASSERT_EQ(rt.size(), 2u);
    EXPECT_NEAR(rt[1].position_m.z(), 1.1f, 1e-5f);
    EXPECT_FALSE(rt[1].yaw_rad.has_value());
}

TEST(FormationDialog, ItsParametersReachTheFormationSpec) {
    console::app();
    ns::station::FormationSpec start;
    start.shape = ns::station::FormationShape::Circle;
    start.center_m = ns::Vec3(0.3f, -0.2f, 1.0f);
    ns::ui::FormationDialog dlg(start, 6);
    EXPECT_DOUBLE_EQ(dlg.centreX()->value(), 0.3);
    EXPECT_TRUE(dlg.radius()->isEnabled());
    std::vector<ns::station::FormationSpec> sent;
    QObject::connect(&dlg, &ns::ui::FormationDialog::formationRequested,
                     [&](const ns::station::FormationSpec& f) { sent.push_back(f); });
    dlg.centreY()->setValue(0.5);
    dlg.height()->setValue(1.4);
    dlg.spacing()->setValue(0.7);
    dlg.radius()->setValue(1.5);
    dlg.rotation()->setValue(30.0);
    dlg.accept();
    ASSERT_EQ(sent.size(), 1u);
    const auto s = sent[0];
    EXPECT_EQ(s.shape, ns::station::FormationShape::Circle);
    EXPECT_TRUE(s.center_m.isApprox(ns::Vec3(0.3f, 0.5f, 1.4f)));
    EXPECT_FLOAT_EQ(s.spacing_m, 0.7f);
    EXPECT_FLOAT_EQ(s.radius_m, 1.5f);
    EXPECT_NEAR(s.rotation_rad, kPi / 6.0f, 1e-6f);
    // A grid has no radius.
    dlg.shapeBox()->setCurrentIndex(
        dlg.shapeBox()->findData(static_cast<int>(ns::station::FormationShape::Grid)));
    EXPECT_FALSE(dlg.radius()->isEnabled());
    EXPECT_EQ(dlg.spec().shape, ns::station::FormationShape::Grid);
}
