#pragma once
// The gamepad panel: SDL gamepads (hot-plug list), the vehicle the gamepad flies (switched only
// by an explicit button, and not while manual mode flies another one), Start/Stop manual, the
// live axis monitor, the mapping editor and the deadband / expo / speed settings — glue between
// ns_gamepad's ManualFlightController and the Station.
//
// Threads: SDL is pumped by a 100 Hz QTimer on the GUI thread (GamepadInput is single-threaded
// and cheap to poll). Nothing here touches a radio: commands are queued to the Station, whose
// futures are polled by the same timer with wait_for(0), never waited on.
//
// Safety rules it keeps:
// - the gamepad's e-stop button stops EVERY vehicle, in every mode (manual on or off, any
//   target, no target) — ManualFlightController with estop_all;
// - manual mode starts only through ManualFlightController::engage: until every stick has been
//   centred the station gets zero sticks, so a vehicle never takes thrust from a stick that was
//   off-centre when manual mode started (the engine's own pilot checks the same again);
// - when the station ends manual mode by itself (land, e-stop from the keyboard, link lost),
//   the controller is turned off too, so nothing streams behind the station's back.
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/station/gamepad/gamepad_input.hpp"
#include "app/station/gamepad/manual_flight_controller.hpp"
#include "app/station/station.hpp"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QHBoxLayout;
class QLabel;
class QPushButton;
class QTabWidget;

namespace ns::station {
class AxisMonitorModel;
class MappingEditorModel;
}  // namespace ns::station

namespace ns::widgets {
class AxisMonitorView;
class MappingEditorView;
class ManualStatusStrip;
}  // namespace ns::widgets

namespace ns::ui {

struct GamepadPanelOptions {
    ns::station::GamepadInput::Config input;  // user mappings file etc.
    std::string mapping_path;                 // empty: ns::station::defaultMappingPath()
    float takeoff_height_m = 1.0f;
    int poll_interval_ms = 10;      // 100 Hz
    ns::ManualPilot::Config pilot;  // speeds (the shaping is the mapping's)
};

class GamepadPanel : public QWidget {
    Q_OBJECT
public:
    explicit GamepadPanel(ns::station::Station& station, GamepadPanelOptions options = {},
                          QWidget* parent = nullptr);
    ~GamepadPanel() override;

    // One poll: SDL events, the controller, the sticks to the station, finished commands. The
    // timer calls it; tests may too.
    void pollOnce();

    // The target combo's choice becomes the gamepad's target. Refused (false, message shown)
    // while manual mode is on for another vehicle.
    bool applyTarget();
    bool setTargetChoice(const QString& vehicle);  // selects it in the combo (no switch)
    void startManual();
    void stopManual();
    void setMaxSpeed(double m_s);
    void setDeadband(double deadband);  // all four stick axes
    void setExpo(double expo);

    ns::station::ManualFlightController& controller() { return controller_; }
    ns::station::GamepadInput& input() { return input_; }
    ns::station::MappingEditorModel& mappingModel() { return *mapping_; }
    ns::station::AxisMonitorModel& monitorModel() { return *monitor_; }
    ns::widgets::ManualStatusStrip* statusStrip() const { return strip_; }
    ns::widgets::MappingEditorView* mappingView() const { return mapping_view_; }
    QComboBox* deviceCombo() const { return devices_; }
    QComboBox* targetCombo() const { return targets_; }
    QString messageText() const;
    // True once the station confirmed manual mode for the target and until it ended.
    bool stationManual() const { return station_manual_; }
    std::optional<std::string> target() const { return controller_.target(); }

Q_SIGNALS:
    void message(const QString& text);  // every operator-facing event, for a log
    void estopSent();

private:
    template <class T>
    void whenReady(std::future<T> f, std::function<void(T)> done);
    // buildUi's steps, top to bottom as the operator sees them, then the wiring.
    void buildUi();
    QFormLayout* buildDeviceAndTargetForm();
    QHBoxLayout* buildFlightButtons();
    QGroupBox* buildStickSettings();
    QTabWidget* buildMonitorAndMappingTabs();
    void connectFlightControls();
    void connectMappingEditor();
    void wireController();
    std::optional<QString> eventText(const ns::station::ManualFlightEvent& e) const;
    void refreshDevices();
    void refreshTargetUi();
    void showMessage(const QString& text);
    void onModeChanged(const std::string& target, ns::station::ManualMode mode);
    void watchStation();
    void pushPilotConfig();
    void applyMappingToController();
    void startCapture(int row);
    std::optional<ns::station::ManualFlightController::StartPose> startPose(
        const std::string& name);

    ns::station::Station& station_;
    GamepadPanelOptions options_;
    ns::station::GamepadInput input_;
    ns::station::ManualFlightController controller_;
    bool input_ok_ = false;
    QString input_error_;

    // Station-side manual state.
    bool starting_ = false;         // startManual queued, no answer yet
    bool station_manual_ = false;   // the station said yes
    bool saw_manual_status_ = false;  // and its status showed Manual since
    bool suppress_stop_ = false;      // the station ended it itself: do not ask it to stop again

    std::vector<std::function<bool()>> pending_;
    QTimer timer_;
    QElapsedTimer clock_;
    std::optional<qint64> last_poll_ms_;  // none before the first poll
    qint64 manual_since_ms_ = 0;
    int polls_ = 0;

    ns::station::AxisMonitorModel* monitor_ = nullptr;
    ns::station::MappingEditorModel* mapping_ = nullptr;
    ns::widgets::ManualStatusStrip* strip_ = nullptr;
    ns::widgets::AxisMonitorView* monitor_view_ = nullptr;
    QTabWidget* monitor_tabs_ = nullptr;  // shown only while a gamepad is plugged in
    ns::widgets::MappingEditorView* mapping_view_ = nullptr;
    QComboBox* devices_ = nullptr;
    QComboBox* targets_ = nullptr;
    QPushButton* apply_target_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* stop_ = nullptr;
    QPushButton* takeoff_ = nullptr;
    QPushButton* land_ = nullptr;
    QDoubleSpinBox* deadband_ = nullptr;
    QDoubleSpinBox* expo_ = nullptr;
    QDoubleSpinBox* speed_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* device_note_ = nullptr;
};

}  // namespace ns::ui
