// Built only with SDL2 (ns_gamepad); app/CMakeLists.txt defines NANOSWARM_HAVE_GAMEPAD then.
#ifdef NANOSWARM_HAVE_GAMEPAD
#include "app/ui/gamepad_panel.hpp"
#include "app/ui/engine_messages.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <chrono>

#include "app/station/gamepad/axis_monitor_model.hpp"
#include "app/station/gamepad/mapping_editor_model.hpp"
#include "widgets/gamepad/axis_monitor_view.hpp"
#include "widgets/gamepad/manual_status_strip.hpp"
#include "widgets/gamepad/mapping_editor_view.hpp"

namespace ns::ui {

using ns::station::GamepadAction;
using ns::station::ManualFlightEvent;
using ns::station::ManualMode;

namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}
QString qs(std::string_view s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

// While a binding is being captured only the e-stop's input may act: the button the operator
// presses to bind must not also take off or switch the target.
ns::station::GamepadState onlyEStop(ns::station::GamepadState s,
                                    const ns::station::ActionMapping& m) {
    const ns::station::InputSource estop = m.binding(GamepadAction::EStop).source;
    for (int b = 0; b < ns::station::kGamepadButtonCount; ++b) {
        if (!(estop.kind == ns::station::InputSource::Kind::Button && estop.index == b)) {
            s.buttons[static_cast<std::size_t>(b)] = false;
            s.presses[static_cast<std::size_t>(b)] = 0;
        }
    }
    for (int a = 0; a < ns::station::kGamepadAxisCount; ++a) {
        if (!(estop.kind == ns::station::InputSource::Kind::Axis && estop.index == a)) {
            s.axes[static_cast<std::size_t>(a)] = 0.0f;
        }
    }
    return s;
}

}  // namespace

template <class T>
void GamepadPanel::whenReady(std::future<T> f, std::function<void(T)> done) {
    auto shared = std::make_shared<std::future<T>>(std::move(f));
    pending_.push_back([shared, done = std::move(done)] {
        if (shared->wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
            return false;
        }
        try {
            T value = shared->get();
            if (done) {
                done(std::move(value));
            }
        } catch (const std::exception&) {
            // The station went away with the command queued; nothing to report to.
        }
        return true;
    });
}

GamepadPanel::GamepadPanel(ns::station::Station& station, GamepadPanelOptions options,
                           QWidget* parent)
    : QWidget(parent), station_(station), options_(std::move(options)), input_(options_.input) {
    if (options_.mapping_path.empty()) {
        options_.mapping_path = ns::station::defaultMappingPath();
    }
    monitor_ = new ns::station::AxisMonitorModel(this);
    mapping_ = new ns::station::MappingEditorModel(this);
    buildUi();

    std::string error;
    input_ok_ = input_.open(&error);
    if (!input_ok_) {
        input_error_ =
            tr("Gamepads unavailable (SDL: %1). The rest of the station works.").arg(qs(error));
    }
    const QString path = qs(options_.mapping_path);
    if (QFileInfo::exists(path)) {
        QString why;
        if (!mapping_->load(path, &why)) {
            showMessage(tr("%1: %2 — using the default mapping").arg(path, why));
        }
    }
    wireController();
    applyMappingToController();
    pushPilotConfig();

    std::vector<std::string> names = station_.engine().vehicleNames();
    controller_.setTargets(names);
    for (const std::string& n : names) {
        targets_->addItem(qs(n));
    }
    refreshDevices();
    refreshTargetUi();

    clock_.start();
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &GamepadPanel::pollOnce);
    timer_.start(options_.poll_interval_ms);
}

GamepadPanel::~GamepadPanel() {
    timer_.stop();
    if (controller_.manual() && station_.running()) {
        // Leaves the vehicle hovering under the station, not streaming stale sticks.
        station_.setSticks(ns::Sticks{});
        station_.stopManual();
    }
}

void GamepadPanel::buildUi() {
    auto* layout = new QVBoxLayout(this);
    strip_ = new ns::widgets::ManualStatusStrip(this);
    layout->addWidget(strip_);
    layout->addLayout(buildDeviceAndTargetForm());
    layout->addLayout(buildFlightButtons());
    layout->addWidget(buildStickSettings());
    monitor_tabs_ = buildMonitorAndMappingTabs();
    layout->addWidget(monitor_tabs_, 1);
    layout->addStretch(0);  // with the tabs hidden, the rest sits at the top

    message_ = new QLabel(this);
    message_->setWordWrap(true);
    layout->addWidget(message_);

    connectFlightControls();
    connectMappingEditor();
}

QFormLayout* GamepadPanel::buildDeviceAndTargetForm() {
    auto* form = new QFormLayout;
    devices_ = new QComboBox(this);
    devices_->setToolTip(tr("Plugged-in gamepads; the chosen one flies"));
    form->addRow(tr("Gamepad"), devices_);
    device_note_ = new QLabel(this);
    device_note_->setWordWrap(true);
    device_note_->hide();
    form->addRow(device_note_);

    targets_ = new QComboBox(this);
    apply_target_ = new QPushButton(tr("Fly this vehicle"), this);
    apply_target_->setToolTip(
        tr("Make the chosen vehicle the gamepad's target (stop manual "
           "mode on the current one first)"));
    auto* targetRow = new QHBoxLayout;
    targetRow->addWidget(targets_, 1);
    targetRow->addWidget(apply_target_);
    form->addRow(tr("Vehicle"), targetRow);
    return form;
}

QHBoxLayout* GamepadPanel::buildFlightButtons() {
    start_ = new QPushButton(tr("Start manual"), this);
    stop_ = new QPushButton(tr("Stop manual"), this);
    takeoff_ = new QPushButton(tr("Take off"), this);
    land_ = new QPushButton(tr("Land"), this);
    auto* actions = new QHBoxLayout;
    actions->addWidget(start_);
    actions->addWidget(stop_);
    actions->addStretch(1);
    actions->addWidget(takeoff_);
    actions->addWidget(land_);
    return actions;
}

QGroupBox* GamepadPanel::buildStickSettings() {
    auto* settings = new QGroupBox(tr("Sticks"), this);
    auto* sform = new QFormLayout(settings);
    speed_ = new QDoubleSpinBox(settings);
    speed_->setRange(0.1, 3.0);
    speed_->setSingleStep(0.1);
    speed_->setDecimals(2);
    speed_->setSuffix(tr(" m/s"));
    speed_->setValue(static_cast<double>(options_.pilot.max_speed_m_s));
    deadband_ = new QDoubleSpinBox(settings);
    deadband_->setRange(0.0, 0.5);
    deadband_->setSingleStep(0.01);
    expo_ = new QDoubleSpinBox(settings);
    expo_->setRange(0.0, 1.0);
    expo_->setSingleStep(0.05);
    sform->addRow(tr("Max speed"), speed_);
    sform->addRow(tr("Deadband (all sticks)"), deadband_);
    sform->addRow(tr("Expo (all sticks)"), expo_);
    return settings;
}

QTabWidget* GamepadPanel::buildMonitorAndMappingTabs() {
    auto* tabs = new QTabWidget(this);
    monitor_view_ = new ns::widgets::AxisMonitorView(tabs);
    monitor_view_->setModel(monitor_);
    monitor_view_->setBarColumn(ns::station::AxisMonitorModel::RawColumn,
                                ns::station::AxisMonitorModel::ValueRole);
    monitor_view_->setBarColumn(ns::station::AxisMonitorModel::ShapedColumn,
                                ns::station::AxisMonitorModel::ShapedRole);
    mapping_view_ = new ns::widgets::MappingEditorView(tabs);
    mapping_view_->setModel(mapping_);
    tabs->addTab(monitor_view_, tr("Axes"));
    tabs->addTab(mapping_view_, tr("Mapping"));
    return tabs;
}

void GamepadPanel::connectFlightControls() {
    connect(apply_target_, &QPushButton::clicked, this, [this] { applyTarget(); });
    connect(start_, &QPushButton::clicked, this, &GamepadPanel::startManual);
    connect(stop_, &QPushButton::clicked, this, &GamepadPanel::stopManual);
    connect(takeoff_, &QPushButton::clicked, this, [this] {
        if (!controller_.takeoff()) {
            showMessage(controller_.target() ? tr("Stop manual mode before taking off.")
                                             : tr("Choose a vehicle first."));
        }
    });
    connect(land_, &QPushButton::clicked, this, [this] {
        if (!controller_.land()) {
            showMessage(tr("Choose a vehicle first."));
        }
    });
    connect(targets_, &QComboBox::currentIndexChanged, this, [this] { refreshTargetUi(); });
    connect(devices_, &QComboBox::activated, this, [this](int index) {
        const QVariant id = devices_->itemData(index);
        if (id.isValid() && !input_.setActiveDevice(id.toInt())) {
            showMessage(tr("That gamepad cannot fly: it has no mapping."));
        }
    });
    connect(speed_, &QDoubleSpinBox::valueChanged, this, &GamepadPanel::setMaxSpeed);
    connect(deadband_, &QDoubleSpinBox::valueChanged, this, &GamepadPanel::setDeadband);
    connect(expo_, &QDoubleSpinBox::valueChanged, this, &GamepadPanel::setExpo);
}

void GamepadPanel::connectMappingEditor() {
    connect(mapping_, &ns::station::MappingEditorModel::mappingChanged, this,
            &GamepadPanel::applyMappingToController);
    connect(mapping_, &ns::station::MappingEditorModel::captureFinished, this,
            [this](int, bool bound, const QString& text) {
                mapping_view_->showCaptureResult(bound, text);
            });
    connect(monitor_, &ns::station::AxisMonitorModel::deviceChanged, this,
            [this](const QString& text) { monitor_view_->setDeviceText(text); });
    connect(mapping_view_, &ns::widgets::MappingEditorView::bindRequested, this,
            &GamepadPanel::startCapture);
    connect(mapping_view_, &ns::widgets::MappingEditorView::cancelCaptureRequested, this, [this] {
        mapping_->cancelCapture();
        mapping_view_->showCaptureResult(false, tr("Binding cancelled."));
    });
    connect(mapping_view_, &ns::widgets::MappingEditorView::clearRequested, this, [this](int row) {
        QString why;
        if (!mapping_->clearBinding(row, &why)) {
            mapping_view_->setMessage(why);
        }
    });
    connect(mapping_view_, &ns::widgets::MappingEditorView::defaultsRequested, this,
            [this] { mapping_->resetToDefaults(); });
    connect(mapping_view_, &ns::widgets::MappingEditorView::reloadRequested, this, [this] {
        QString why;
        const QString path = qs(options_.mapping_path);
        mapping_view_->setMessage(mapping_->load(path, &why) ? tr("Loaded %1").arg(path)
                                                             : tr("%1: %2").arg(path, why));
    });
    connect(mapping_view_, &ns::widgets::MappingEditorView::saveRequested, this, [this] {
        QString why;
        const QString path = qs(options_.mapping_path);
        mapping_view_->setMessage(mapping_->save(path, &why) ? tr("Saved %1").arg(path)
                                                             : tr("Not saved: %1").arg(why));
    });
}

void GamepadPanel::wireController() {
    ns::station::ManualFlightController::Config c;
    c.pilot = options_.pilot;
    c.estop_all = true;  // the gamepad's e-stop is the swarm's, whatever it targets
    c.switch_target_while_manual = false;
    controller_.setConfig(c);

    ns::station::ManualFlightController::Callbacks cb;
    cb.estop = [this](const std::optional<std::string>&) {
        // Everyone: estop_all is set, and an e-stop never waits for anything.
        suppress_stop_ = true;  // manual mode ends with it; no stopManual behind it
        whenReady<ns::station::CommandResult>(
            station_.emergencyStop({}), [this](ns::station::CommandResult r) {
                if (!r.ok) {
                    showMessage(tr("E-stop: %1").arg(engineText(r)));
                }
            });
        Q_EMIT estopSent();
    };
    cb.takeoff = [this](const std::string& name) {
        whenReady<ns::station::CommandResult>(
            station_.takeoff({name}, options_.takeoff_height_m),
            [this, name](ns::station::CommandResult r) {
                if (!r.ok) {
                    showMessage(tr("Take-off of %1 refused: %2").arg(qs(name), engineText(r)));
                }
            });
    };
    cb.land = [this](const std::string& name) {
        whenReady<ns::station::CommandResult>(
            station_.land({name}), [this, name](ns::station::CommandResult r) {
                if (!r.ok) {
                    showMessage(tr("Landing of %1 refused: %2").arg(qs(name), engineText(r)));
                }
            });
    };
    cb.start_pose = [this](const std::string& name) { return startPose(name); };
    cb.mode_changed = [this](const std::string& name, ManualMode m) { onModeChanged(name, m); };
    cb.event = [this](const ManualFlightEvent& e) {
        if (const auto text = eventText(e)) {
            showMessage(*text);
        }
        refreshTargetUi();
    };
    controller_.setCallbacks(std::move(cb));
}

// What the operator reads for each of the controller's events.
std::optional<QString> GamepadPanel::eventText(const ManualFlightEvent& e) const {
    const QString who = qs(e.target);
    using K = ManualFlightEvent::Kind;
    switch (e.kind) {
        case K::TargetChanged:
            return who.isEmpty() ? tr("The gamepad flies no vehicle.")
                                 : tr("The gamepad flies %1.").arg(who);
        case K::Engaged:
            return tr("Manual: the sticks fly %1.").arg(who);
        case K::WaitingForCentre:
            return tr("Manual: centre all sticks — %1 holds until then.").arg(who);
        case K::Centred:
            return tr("Sticks centred: the sticks fly %1.").arg(who);
        case K::Disengaged:
            return tr("Manual mode off for %1.").arg(who);
        case K::EngageRefused:
            if (!controller_.target()) {
                return tr("Manual mode refused: choose a vehicle first.");
            }
            if (!controller_.gamepadConnected()) {
                return tr(
                    "Manual mode refused: no gamepad — plug one in (or check "
                    "its mapping).");
            }
            return tr("Manual mode refused: %1 is not flying — take off first.").arg(who);
        case K::GamepadLost:
            return tr("Gamepad lost — %1 holds its setpoint; reconnect and start "
                      "manual again, or land it.")
                .arg(who);
        case K::GamepadConnected:
            return tr("Gamepad ready.");
        case K::EStop:
            return tr("E-STOP sent to every vehicle — motors off, reboot to fly.");
        case K::Takeoff:
            return tr("Taking off %1.").arg(who);
        case K::Land:
            return tr("Landing %1.").arg(who);
        case K::SwitchRefused:
            return tr("Target not switched: stop manual mode on %1 first.").arg(who);
    }
    return std::nullopt;
}

std::optional<ns::station::ManualFlightController::StartPose> GamepadPanel::startPose(
    const std::string& name) {
    const auto s = station_.engine().status(name);
    if (!s) {
        return std::nullopt;
    }
    using ns::station::PilotMode;
    if (s->mode != PilotMode::Hovering && s->mode != PilotMode::Moving &&
        s->mode != PilotMode::Manual) {
        return std::nullopt;
    }
    // Where the station streams now, so starting manual mode makes no jump.
    return ns::station::ManualFlightController::StartPose{s->setpoint.p, s->setpoint.yaw_rad};
}

void GamepadPanel::onModeChanged(const std::string& name, ManualMode mode) {
    if (mode != ManualMode::Off) {
        if (starting_ || station_manual_) {
            return;  // WaitingForCentre → Engaged → Holding: the station keeps streaming
        }
        starting_ = true;
        saw_manual_status_ = false;
        station_.setSticks(ns::Sticks{});  // the engine's pilot engages on centred sticks
        whenReady<ns::station::CommandResult>(
            station_.startManual(name), [this, name](ns::station::CommandResult r) {
                starting_ = false;
                const bool still = controller_.manual() && controller_.target() == name;
                if (r.ok && still) {
                    station_manual_ = true;
                    manual_since_ms_ = clock_.elapsed();
                    return;
                }
                if (!r.ok) {
                    showMessage(tr("The station refused manual mode for %1: %2")
                                    .arg(qs(name), engineText(r)));
                    if (still) {
                        suppress_stop_ = true;
                        controller_.disengage();
                        suppress_stop_ = false;
                    }
                }
            });
        return;
    }
    if ((station_manual_ || starting_) && !suppress_stop_) {
        station_.setSticks(ns::Sticks{});
        // Queued after any startManual, so the order holds; the station hovers the vehicle.
        whenReady<ns::station::CommandResult>(station_.stopManual(), {});
    }
    station_manual_ = false;
    saw_manual_status_ = false;
}

void GamepadPanel::watchStation() {
    if (!station_manual_ || !controller_.target()) {
        return;
    }
    const std::string name = *controller_.target();
    const auto s = station_.engine().status(name);
    if (!s) {
        return;
    }
    if (s->mode == ns::station::PilotMode::Manual) {
        saw_manual_status_ = true;
        return;
    }
    // The status is a tick old when startManual answers: give it a second to show Manual.
    if (!saw_manual_status_ && clock_.elapsed() - manual_since_ms_ < 1000) {
        return;
    }
    // The station ended manual mode itself (land, e-stop, link lost): follow it, and do not
    // ask it to stop (that would turn a landing into a hover).
    station_manual_ = false;
    saw_manual_status_ = false;
    suppress_stop_ = true;
    controller_.disengage();
    suppress_stop_ = false;
    showMessage(tr("Manual mode on %1 ended by the station (%2).")
                    .arg(qs(name), engineText(ns::station::modeMessage(s->mode))));
}

void GamepadPanel::pollOnce() {
    const qint64 now = clock_.elapsed();
    const float dt_s =
        last_poll_ms_ ? std::clamp(static_cast<float>(now - *last_poll_ms_) / 1000.0f, 0.0f, 0.1f)
                      : 0.0f;
    last_poll_ms_ = now;
    ++polls_;

    if (input_ok_) {
        if (!input_.poll().empty()) {
            refreshDevices();
        }
    }
    const ns::station::GamepadState state = input_.activeState();
    suppress_stop_ = false;
    if (mapping_->captureRow() >= 0) {
        if (controller_.manual()) {
            mapping_->cancelCapture();
            mapping_view_->showCaptureResult(false, tr("Binding cancelled: manual mode is on."));
        } else {
            mapping_->feed(state);
        }
    }
    controller_.tick(dt_s,
                     mapping_->captureRow() >= 0 ? onlyEStop(state, controller_.mapping()) : state);
    suppress_stop_ = false;

    // Sticks reach the station only once the controller says Engaged — that is, after every
    // stick has been centred since manual mode started — and the station confirmed it.
    ns::Sticks sticks{};
    if (controller_.mode() == ManualMode::Engaged && station_manual_) {
        sticks = controller_.mapping().shapedSticks(state);
    }
    station_.setSticks(sticks);

    for (std::size_t i = 0; i < pending_.size();) {
        if (pending_[i]()) {
            pending_.erase(pending_.begin() + static_cast<std::ptrdiff_t>(i));
        } else {
            ++i;
        }
    }
    watchStation();
    if (polls_ % 3 == 0) {  // ~33 Hz is plenty for eyes
        monitor_->update(controller_.monitor());
        std::vector<ns::widgets::ButtonLight> lights;
        lights.reserve(ns::station::kGamepadButtonCount);
        for (int b = 0; b < ns::station::kGamepadButtonCount; ++b) {
            const auto button = static_cast<ns::station::GamepadButton>(b);
            ns::widgets::ButtonLight l;
            l.name = qs(ns::station::buttonName(button));
            l.down = state.connected && state.button(button);
            for (int a = 0; a < ns::station::kGamepadActionCount; ++a) {
                const auto action = static_cast<GamepadAction>(a);
                if (controller_.mapping().binding(action).source ==
                    ns::station::InputSource::button(button)) {
                    l.action = ns::station::actionText(action);
                }
            }
            lights.push_back(l);
        }
        monitor_view_->setButtons(lights);
        refreshTargetUi();
    }
}

bool GamepadPanel::setTargetChoice(const QString& vehicle) {
    const int i = targets_->findText(vehicle);
    if (i < 0) {
        return false;
    }
    targets_->setCurrentIndex(i);
    return true;
}

bool GamepadPanel::applyTarget() {
    const std::string choice = targets_->currentText().toStdString();
    if (choice.empty()) {
        return false;
    }
    if (controller_.target() == choice) {
        return true;
    }
    if (controller_.manual()) {
        showMessage(tr("Stop manual mode on %1 before switching to %2.")
                        .arg(qs(controller_.target().value_or(std::string())), qs(choice)));
        return false;
    }
    const bool ok = controller_.setTarget(choice);
    refreshTargetUi();
    return ok;
}

void GamepadPanel::startManual() {
    controller_.engage();
    refreshTargetUi();
}

void GamepadPanel::stopManual() {
    controller_.disengage();
    refreshTargetUi();
}

void GamepadPanel::setMaxSpeed(double m_s) {
    options_.pilot.max_speed_m_s = static_cast<float>(m_s);
    pushPilotConfig();
}

void GamepadPanel::setDeadband(double deadband) {
    ns::station::ActionMapping m = mapping_->mapping();
    for (GamepadAction a :
         {GamepadAction::X, GamepadAction::Y, GamepadAction::Z, GamepadAction::Yaw}) {
        m.binding(a).deadband = static_cast<float>(deadband);
    }
    if (!(m == mapping_->mapping())) {
        mapping_->setMapping(m);
    }
}

void GamepadPanel::setExpo(double expo) {
    ns::station::ActionMapping m = mapping_->mapping();
    for (GamepadAction a :
         {GamepadAction::X, GamepadAction::Y, GamepadAction::Z, GamepadAction::Yaw}) {
        m.binding(a).expo = static_cast<float>(expo);
    }
    if (!(m == mapping_->mapping())) {
        mapping_->setMapping(m);
    }
}

void GamepadPanel::pushPilotConfig() {
    ns::station::ManualFlightController::Config c = controller_.config();
    c.pilot = options_.pilot;
    controller_.setConfig(c);
    // The engine's pilot gets the sticks already shaped by the mapping: no second deadband.
    ns::ManualPilot::Config engine = options_.pilot;
    engine.deadband = 0.0f;
    engine.expo = 0.0f;
    station_.invoke([engine](ns::station::StationEngine& e) { e.setManualPilotConfig(engine); });
}

void GamepadPanel::applyMappingToController() {
    controller_.setMapping(mapping_->mapping());
    const ns::station::Binding& x = mapping_->mapping().binding(GamepadAction::X);
    const QSignalBlocker b1(deadband_), b2(expo_);
    deadband_->setValue(static_cast<double>(x.deadband));
    expo_->setValue(static_cast<double>(x.expo));
    mapping_view_->setConflictText(mapping_->conflictText());
}

void GamepadPanel::startCapture(int row) {
    if (controller_.manual()) {
        mapping_view_->setMessage(tr("Stop manual mode before changing a binding."));
        return;
    }
    if (!controller_.gamepadConnected()) {
        mapping_view_->setMessage(tr("Plug in a gamepad first."));
        return;
    }
    mapping_->startCapture(row, input_.activeState());
    mapping_view_->showCapturing(
        ns::station::actionText(ns::station::MappingEditorModel::actionAt(row)));
}

void GamepadPanel::refreshDevices() {
    const QSignalBlocker block(devices_);
    devices_->clear();
    QStringList unmapped;
    const auto active = input_.activeDevice();
    for (const ns::station::GamepadDeviceInfo& d : input_.devices()) {
        if (d.mapped) {
            devices_->addItem(qs(d.name), d.instance_id);
            if (active && *active == d.instance_id) {
                devices_->setCurrentIndex(devices_->count() - 1);
            }
        } else {
            unmapped << tr("%1 has no mapping (GUID %2): add a line for it to %3.")
                            .arg(qs(d.name), qs(d.guid),
                                 qs(ns::station::GamepadInput::defaultUserMappingsPath()));
        }
    }
    if (devices_->count() == 0) {
        devices_->addItem(input_ok_ ? tr("no gamepad — plug one in") : tr("gamepads unavailable"));
    }
    if (!input_ok_) {
        unmapped.prepend(input_error_);
    }
    device_note_->setText(unmapped.join(QLatin1Char('\n')));
    device_note_->setVisible(!unmapped.isEmpty());
    // The axis monitor and mapping editor are for a plugged-in pad (mapped or not); without one
    // they were a third of the window of empty rows.
    monitor_tabs_->setVisible(!input_.devices().empty());
}

void GamepadPanel::refreshTargetUi() {
    const auto& target = controller_.target();
    const bool manual = controller_.manual();
    const QString name = target ? qs(*target) : QString();
    strip_->setTarget(name);
    strip_->setGamepad(controller_.gamepadConnected() ? qs(controller_.monitor().device)
                                                      : tr("no gamepad"));
    QString warning;
    switch (controller_.mode()) {
        case ManualMode::Off: {
            strip_->setMode(tr("manual off"), ns::widgets::StripSeverity::Idle);
            ns::ManualPilot pilot(controller_.config().pilot);
            pilot.config.deadband = 0.0f;
            pilot.config.expo = 0.0f;
            const ns::Sticks s = controller_.mapping().shapedSticks(input_.activeState());
            if (controller_.gamepadConnected() && !pilot.centred(s)) {
                warning =
                    tr("A stick is not centred: manual mode will hold the vehicle until "
                       "every stick is centred.");
            }
            break;
        }
        case ManualMode::WaitingForCentre:
            strip_->setMode(tr("centre the sticks"), ns::widgets::StripSeverity::Warning);
            warning = tr("A stick was not centred when manual mode started: %1 holds its "
                         "position until every stick is centred.")
                          .arg(name);
            break;
        case ManualMode::Engaged:
            strip_->setMode(station_manual_ ? tr("MANUAL — sticks fly")
                                            : tr("MANUAL — waiting for the station"),
                            ns::widgets::StripSeverity::Active);
            break;
        case ManualMode::Holding:
            strip_->setMode(tr("holding — gamepad lost"), ns::widgets::StripSeverity::Danger);
            warning = tr("Gamepad lost: %1 holds its setpoint. Reconnect and start manual "
                         "again, or land it.")
                          .arg(name);
            break;
    }
    strip_->setWarning(warning);

    const std::string choice = targets_->currentText().toStdString();
    apply_target_->setEnabled(!choice.empty() && (!manual || target == choice) && target != choice);
    start_->setEnabled(target.has_value() && !manual);
    stop_->setEnabled(manual);
    takeoff_->setEnabled(target.has_value() && !manual);
    land_->setEnabled(target.has_value());
    mapping_view_->setEnabled(!manual);  // no re-binding under a flying vehicle
    if (target && !manual && targets_->currentText().isEmpty()) {
        setTargetChoice(name);
    }
}

void GamepadPanel::showMessage(const QString& text) {
    message_->setText(text);
    Q_EMIT message(text);
}

QString GamepadPanel::messageText() const {
    return message_->text();
}

}  // namespace ns::ui

#endif  // NANOSWARM_HAVE_GAMEPAD
