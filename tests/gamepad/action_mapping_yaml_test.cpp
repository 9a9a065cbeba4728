// ActionMapping::fromYaml's readers, one refusal each, with the exact message (line and field
// named) the user sees; the other error cases are in action_mapping_test.cpp.
#include <gtest/gtest.h>

#include "app/station/gamepad/action_mapping.hpp"

namespace ns::station {
namespace {

std::string errorOf(const std::string& text) {
    std::string err;
    EXPECT_FALSE(ActionMapping::fromYaml(text, &err)) << text;
    return err;
}

TEST(ActionMappingYaml, VersionMustBeTheNumberOne) {
    EXPECT_EQ(errorOf("version: 2\n"), "line 1: field version: only version 1 is known");
    EXPECT_EQ(errorOf("x: {source: righty}\nversion: one\n"),
              "line 2: field version: expected a number");
    EXPECT_TRUE(ActionMapping::fromYaml("version: 1\n", nullptr));
}

TEST(ActionMappingYaml, AnActionNeedsAMapOfFields) {
    EXPECT_EQ(errorOf("x: righty\n"), "line 1: field x: expected {source: ...}");
    EXPECT_EQ(errorOf("[x]: {source: righty}\n"), "line 1: expected an action name");
    EXPECT_EQ(errorOf("x: {[source]: righty}\n"), "line 1: field x: expected a name");
}

TEST(ActionMappingYaml, EachFieldIsCheckedWhereItIs) {
    EXPECT_EQ(errorOf("x: {source: [a]}\n"), "line 1: field x.source: expected an input name");
    EXPECT_EQ(errorOf("x: {expo: 1.5}\n"), "line 1: field x.expo: must be in [0, 1]");
    EXPECT_EQ(errorOf("x: {expo: lots}\n"), "line 1: field x.expo: expected a number");
    EXPECT_EQ(errorOf("x: {deadband: -0.1}\n"), "line 1: field x.deadband: must be in [0, 0.9)");
    EXPECT_EQ(errorOf("x: {colour: red}\n"), "line 1: field x.colour: not a field of this action");
    EXPECT_EQ(errorOf("land: {deadband: 0.1}\n"),
              "line 1: field land.deadband: not a field of this action");
}

TEST(ActionMappingYaml, FieldsLeftOutKeepTheBindingTheyHad) {
    const auto m = ActionMapping::fromYaml("x: {expo: 0.5}\n", nullptr);
    ASSERT_TRUE(m);
    const ActionMapping defaults;
    Binding expected = defaults.binding(GamepadAction::X);
    expected.expo = 0.5f;
    EXPECT_EQ(m->binding(GamepadAction::X), expected);
    EXPECT_EQ(m->binding(GamepadAction::Yaw), defaults.binding(GamepadAction::Yaw));
}

}  // namespace
}  // namespace ns::station
