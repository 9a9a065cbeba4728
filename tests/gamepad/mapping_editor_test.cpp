#include "app/station/gamepad/mapping_editor_model.hpp"

#include <gtest/gtest.h>

#include <QVariantList>
#include <filesystem>
#include <vector>

#include "app/station/gamepad/axis_monitor_model.hpp"
#include "app/station/gamepad/binding_capture.hpp"

namespace ns::station {
namespace {

GamepadState pad(uint64_t seq = 1) {
    GamepadState s;
    s.connected = true;
    s.instance_id = 3;
    s.name = "Pad";
    s.sequence = seq;
    return s;
}

// Records a signal's emissions (QSignalSpy lives in Qt Test; this suite needs Qt Core only).
struct Spy {
    std::vector<QVariantList> calls;
    int count() const { return static_cast<int>(calls.size()); }
    const QVariantList& at(int i) const { return calls.at(static_cast<std::size_t>(i)); }
};

constexpr int row(GamepadAction a) {
    return static_cast<int>(a);
}

TEST(BindingCapture, ButtonHeldAtStartMustBeReleasedFirst) {
    BindingCapture c;
    GamepadState s = pad();
    s.buttons[static_cast<int>(GamepadButton::A)] = true;
    c.start(GamepadAction::Land, s);
    EXPECT_FALSE(c.feed(s));  // still the same press
    s.buttons[static_cast<int>(GamepadButton::A)] = false;
    EXPECT_FALSE(c.feed(s));
    ASSERT_TRUE(c.active());
    s.buttons[static_cast<int>(GamepadButton::X)] = true;
    const auto got = c.feed(s);
    ASSERT_TRUE(got);
    EXPECT_EQ(got->source, InputSource::button(GamepadButton::X));
    EXPECT_FALSE(c.active());
}

TEST(BindingCapture, AxisMovedTheActionsWaySetsInvert) {
    BindingCapture c;
    GamepadState s = pad();
    c.start(GamepadAction::X, s);
    s.axes[static_cast<int>(GamepadAxis::LeftY)] = -0.3f;  // a nudge is not a choice
    EXPECT_FALSE(c.feed(s));
    s.axes[static_cast<int>(GamepadAxis::LeftY)] = -0.9f;  // pushed forward = SDL negative
    s.axes[static_cast<int>(GamepadAxis::LeftX)] = 0.2f;   // cross-talk from the same stick
    const auto got = c.feed(s);
    ASSERT_TRUE(got);
    EXPECT_EQ(got->source, InputSource::axis(GamepadAxis::LeftY));
    EXPECT_TRUE(got->invert);
}

TEST(BindingCapture, TriggerRestingHighIsNotCaptured) {
    BindingCapture c;
    GamepadState s = pad();
    s.axes[static_cast<int>(GamepadAxis::TriggerLeft)] = 0.8f;  // rests deflected on this pad
    c.start(GamepadAction::EStop, s);
    EXPECT_FALSE(c.feed(s));
    s.axes[static_cast<int>(GamepadAxis::TriggerRight)] = 1.0f;
    const auto got = c.feed(s);
    ASSERT_TRUE(got);
    EXPECT_EQ(got->source, InputSource::axis(GamepadAxis::TriggerRight));
    EXPECT_FALSE(got->invert);
}

TEST(MappingEditorModel, CaptureBindsAndFreesTheOldUse) {
    MappingEditorModel m;
    Spy finished;
    QObject::connect(&m, &MappingEditorModel::captureFinished,
                     [&](int r, bool ok, const QString& msg) {
                         finished.calls.push_back({r, ok, msg});
                     });
    EXPECT_EQ(m.rowCount(), kGamepadActionCount);
    GamepadState s = pad();
    m.startCapture(row(GamepadAction::Land), s);
    EXPECT_EQ(m.captureRow(), row(GamepadAction::Land));
    EXPECT_TRUE(m.data(m.index(row(GamepadAction::Land), MappingEditorModel::InputColumn))
                    .toString()
                    .contains("press"));
    s.buttons[static_cast<int>(GamepadButton::Y)] = true;  // takeoff's button
    EXPECT_TRUE(m.feed(s));
    EXPECT_EQ(m.captureRow(), -1);
    ASSERT_EQ(finished.count(), 1);
    EXPECT_TRUE(finished.at(0).at(1).toBool());
    EXPECT_EQ(m.mapping().binding(GamepadAction::Land).source,
              InputSource::button(GamepadButton::Y));
    EXPECT_FALSE(m.mapping().binding(GamepadAction::Takeoff).source.bound());
    EXPECT_TRUE(finished.at(0).at(2).toString().contains("unbound"));
    EXPECT_TRUE(m.mapping().conflicts().empty());
}

TEST(MappingEditorModel, EStopInputCannotBeTakenOrCleared) {
    MappingEditorModel m;
    Spy finished;
    QObject::connect(&m, &MappingEditorModel::captureFinished,
                     [&](int r, bool ok, const QString& msg) {
                         finished.calls.push_back({r, ok, msg});
                     });
    GamepadState s = pad();
    m.startCapture(row(GamepadAction::Takeoff), s);
    s.buttons[static_cast<int>(GamepadButton::B)] = true;  // the e-stop button
    EXPECT_TRUE(m.feed(s));
    ASSERT_EQ(finished.count(), 1);
    EXPECT_FALSE(finished.at(0).at(1).toBool());
    EXPECT_EQ(m.mapping().binding(GamepadAction::EStop).source,
              InputSource::button(GamepadButton::B));
    EXPECT_EQ(m.mapping().binding(GamepadAction::Takeoff).source,
              InputSource::button(GamepadButton::Y));
    QString why;
    EXPECT_FALSE(m.clearBinding(row(GamepadAction::EStop), &why));
    EXPECT_FALSE(why.isEmpty());
    EXPECT_TRUE(m.mapping().binding(GamepadAction::EStop).source.bound());
    // Moving the e-stop itself to another button is fine.
    EXPECT_TRUE(m.bind(row(GamepadAction::EStop), {InputSource::button(GamepadButton::Back)}));
    EXPECT_EQ(m.mapping().validate(), "");
}

TEST(MappingEditorModel, EditsInvertDeadbandExpoWithinRange) {
    MappingEditorModel m;
    Spy changed;
    QObject::connect(&m, &MappingEditorModel::mappingChanged, [&] { changed.calls.push_back({}); });
    const QModelIndex db = m.index(row(GamepadAction::Z), MappingEditorModel::DeadbandColumn);
    EXPECT_TRUE(m.flags(db) & Qt::ItemIsEditable);
    EXPECT_TRUE(m.setData(db, 0.12));
    EXPECT_FLOAT_EQ(m.mapping().binding(GamepadAction::Z).deadband, 0.12f);
    EXPECT_FALSE(m.setData(db, 0.95));  // out of range: refused, old value kept
    EXPECT_FLOAT_EQ(m.mapping().binding(GamepadAction::Z).deadband, 0.12f);
    const QModelIndex ex = m.index(row(GamepadAction::Yaw), MappingEditorModel::ExpoColumn);
    EXPECT_TRUE(m.setData(ex, 1.0));
    EXPECT_FALSE(m.setData(ex, -0.1));
    const QModelIndex inv = m.index(row(GamepadAction::X), MappingEditorModel::InvertColumn);
    EXPECT_TRUE(m.setData(inv, Qt::Unchecked, Qt::CheckStateRole));
    EXPECT_FALSE(m.mapping().binding(GamepadAction::X).invert);
    // Button actions have no shaping to edit.
    const QModelIndex land_db =
        m.index(row(GamepadAction::Land), MappingEditorModel::DeadbandColumn);
    EXPECT_FALSE(m.flags(land_db) & Qt::ItemIsEditable);
    EXPECT_FALSE(m.setData(land_db, 0.1));
    EXPECT_GE(changed.count(), 3);
    // Typing an input name works like a capture.
    const QModelIndex in = m.index(row(GamepadAction::Land), MappingEditorModel::InputColumn);
    EXPECT_TRUE(m.setData(in, QStringLiteral("start")));
    EXPECT_EQ(m.mapping().binding(GamepadAction::Land).source,
              InputSource::button(GamepadButton::Start));
    EXPECT_FALSE(m.setData(in, QStringLiteral("wheel")));
}

TEST(MappingEditorModel, SaveAndLoadRoundTrip) {
    MappingEditorModel m;
    m.bind(row(GamepadAction::Yaw), {InputSource::axis(GamepadAxis::RightX), false});
    m.setData(m.index(row(GamepadAction::Yaw), MappingEditorModel::ExpoColumn), 0.55);
    const QString path = QString::fromStdString(
        (std::filesystem::temp_directory_path() / "ns_gamepad_editor_test.yaml").string());
    QString err;
    ASSERT_TRUE(m.save(path, &err)) << err.toStdString();
    MappingEditorModel other;
    ASSERT_NE(other.mapping(), m.mapping());
    ASSERT_TRUE(other.load(path, &err)) << err.toStdString();
    EXPECT_EQ(other.mapping(), m.mapping());
    EXPECT_FALSE(other.load(path + ".missing", &err));
    EXPECT_TRUE(err.contains("cannot open"));
    std::filesystem::remove(path.toStdString());
}

TEST(AxisMonitorModel, ShowsRawShapedAndCommand) {
    AxisMonitorModel model;
    Spy changed, device;
    QObject::connect(&model, &AxisMonitorModel::dataChanged, [&] { changed.calls.push_back({}); });
    QObject::connect(&model, &AxisMonitorModel::deviceChanged,
                     [&](const QString& t) { device.calls.push_back({t}); });
    EXPECT_EQ(model.rowCount(), 10);
    EXPECT_EQ(model.deviceText(), QStringLiteral("no gamepad"));
    GamepadState s = pad();
    s.axes[static_cast<int>(GamepadAxis::RightY)] = -1.0f;
    const ActionMapping mapping;
    const ns::ManualPilot::Config pilot;
    model.update(makeAxisMonitorSnapshot(s, mapping, pilot));
    EXPECT_EQ(changed.count(), 1);
    ASSERT_EQ(device.count(), 1);
    EXPECT_EQ(device.at(0).at(0).toString(), QStringLiteral("Pad"));
    const QModelIndex x_raw = model.index(0, AxisMonitorModel::RawColumn);
    EXPECT_NEAR(model.data(x_raw, AxisMonitorModel::ValueRole).toDouble(), 1.0, 1e-6);
    EXPECT_NEAR(model.data(x_raw, AxisMonitorModel::ShapedRole).toDouble(), 1.0, 1e-6);
    EXPECT_EQ(model.data(model.index(0, AxisMonitorModel::CommandColumn)).toString(),
              QStringLiteral("1.50 m/s"));
    EXPECT_EQ(model.data(model.index(0, AxisMonitorModel::InputColumn)).toString(),
              QStringLiteral("righty"));
    // Device rows show SDL's value, before invert.
    const int righty_row = AxisMonitorModel::kStickRows + static_cast<int>(GamepadAxis::RightY);
    EXPECT_NEAR(
        model
            .data(model.index(righty_row, AxisMonitorModel::RawColumn), AxisMonitorModel::ValueRole)
            .toDouble(),
        -1.0, 1e-6);
    // An unchanged snapshot repaints nothing.
    model.update(makeAxisMonitorSnapshot(s, mapping, pilot));
    EXPECT_EQ(changed.count(), 1);
    s.axes[static_cast<int>(GamepadAxis::LeftX)] = 0.02f;  // inside the deadband: raw changes
    model.update(makeAxisMonitorSnapshot(s, mapping, pilot));
    EXPECT_EQ(changed.count(), 2);
    EXPECT_EQ(model.snapshot().sticks[3].shaped, 0.0f);
}

}  // namespace
}  // namespace ns::station
