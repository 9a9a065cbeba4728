#include "app/ui/calibration_dock.hpp"

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QTimer>

#include <numbers>

#include "app/station/calibration_store.hpp"
#include "app/ui/engine_messages.hpp"
#include "app/ui/main_window.hpp"
#include "core/math/quaternion.hpp"

namespace ns::ui {

namespace {

using ns::station::CalibrationStage;
using ns::widgets::CalibrationPhase;

CalibrationPhase phaseOf(CalibrationStage s) {
    switch (s) {
        case CalibrationStage::StillBefore:
            return CalibrationPhase::StillBefore;
        case CalibrationStage::TakingOff:
            return CalibrationPhase::TakingOff;
        case CalibrationStage::Motion:
            return CalibrationPhase::Motion;
        case CalibrationStage::Landing:
            return CalibrationPhase::Landing;
        case CalibrationStage::Settling:
            return CalibrationPhase::Settling;
        case CalibrationStage::StillAfter:
            return CalibrationPhase::StillAfter;
        default:
            return CalibrationPhase::Preparing;
    }
}

ns::widgets::CalibrationResultData toView(const ns::station::CalibrationReport& r) {
    ns::widgets::CalibrationResultData out;
    for (const auto& v : r.vehicles) {
        ns::widgets::CalibrationVehicleResult w{QString::fromStdString(v.vehicle),
                                                v.valid,
                                                v.angle_deg,
                                                v.change_deg,
                                                v.residual_deg,
                                                v.confidence_deg,
                                                QString::fromStdString(v.problem)};
        w.q_bm_wxyz = {v.q_bm.w(), v.q_bm.x(), v.q_bm.y(), v.q_bm.z()};
        const ns::Vec3 rpy = ns::quatToEuler(v.q_bm);
        for (int k = 0; k < 3; ++k) {
            w.q_bm_rpy_deg[static_cast<std::size_t>(k)] = rpy[k] * 180.0 / std::numbers::pi;
        }
        out.vehicles.push_back(w);
    }
    out.frame = {r.frame.estimated,
                 r.frame.valid,
                 r.frame.tilt_deg,
                 r.frame.residual_deg,
                 r.frame.confidence_deg,
                 r.frame.observability,
                 QString::fromStdString(r.frame.problem)};
    return out;
}

}  // namespace

CalibrationController::CalibrationController(ns::station::Station& station,
                                             ns::widgets::CalibrationKind kind, NamesFn vehicles,
                                             ns::station::CalibrationOptions base, QObject* parent)
    : QObject(parent),
      station_(station),
      kind_(kind),
      vehicles_(std::move(vehicles)),
      base_(std::move(base)),
      wizard_(new ns::widgets::CalibrationWizard(kind)),
      timer_(new QTimer(this)) {
    base_.marker = kind == ns::widgets::CalibrationKind::Marker;
    base_.frame = true;
    timer_->setInterval(100);
    connect(timer_, &QTimer::timeout, this, &CalibrationController::poll);
    connect(wizard_, &ns::widgets::CalibrationWizard::startRequested, this,
            &CalibrationController::start);
    connect(wizard_, &ns::widgets::CalibrationWizard::acceptRequested, this,
            &CalibrationController::acceptResult);
    connect(wizard_, &ns::widgets::CalibrationWizard::cancelRequested, this,
            &CalibrationController::cancel);
    connect(wizard_, &ns::widgets::CalibrationWizard::closeRequested, this, [this] {
        release();
        refreshVehicles();
        wizard_->restart();
    });
    refreshVehicles();
}

CalibrationController::~CalibrationController() {
    release();
    if (wizard_->parent() == nullptr) {
        delete wizard_;
    }
}

void CalibrationController::refreshVehicles() {
    QStringList names;
    for (const std::string& n : vehicles_()) {
        names << QString::fromStdString(n);
    }
    wizard_->setVehicles(names);
}

void CalibrationController::start() {
    if (proc_ || !station_.running()) {
        return;
    }
    ns::station::CalibrationOptions o = base_;
    o.vehicles = vehicles_();
    auto proc = std::make_shared<std::shared_ptr<ns::station::CalibrationProcedure>>();
    shown_result_ = false;
    applied_ = std::make_shared<Applied>();
    starting_ = station_.invoke([o, proc](ns::station::StationEngine& e) {
        *proc = std::make_shared<ns::station::CalibrationProcedure>(e, o);
        return (*proc)->start();
    });
    // The procedure object exists once the station ran the lambda; poll() picks it up.
    starting_proc_ = proc;
    wizard_->showProgress({});
    timer_->start();
}

void CalibrationController::poll() {
    if (starting_) {
        if (starting_->wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
            return;
        }
        const ns::station::CommandResult r = starting_->get();
        starting_.reset();
        proc_ = *starting_proc_;
        starting_proc_.reset();
        if (!r.ok) {
            wizard_->showFailed(engineText(r));
            release();
            return;
        }
    }
    if (!proc_) {
        timer_->stop();
        return;
    }
    auto p = proc_;
    station_.invoke([p](ns::station::StationEngine&) { p->tick(); });
    const ns::station::CalibrationProgress pr = p->progress();
    if (pr.stage == CalibrationStage::Failed) {
        wizard_->showFailed(QString::fromStdString(pr.error));
        release();
        return;
    }
    if (pr.stage == CalibrationStage::Cancelled) {
        wizard_->showFailed(tr("cancelled by the operator"));
        release();
        return;
    }
    if (pr.stage == CalibrationStage::Result) {
        if (!shown_result_) {
            if (const auto rep = p->report()) {
                wizard_->showResult(toView(*rep));
                shown_result_ = true;
            }
        }
        return;
    }
    if (pr.stage == CalibrationStage::Applying || pr.stage == CalibrationStage::Done) {
        std::optional<ns::station::CommandResult> done;
        {
            std::lock_guard lock(applied_->mutex);
            done = applied_->result;
        }
        if (done) {
            QString note;
            if (base_.roster_path.empty()) {
                note = tr("The roster in memory is updated (no roster file to save to).");
            }
            wizard_->showFinished(done->ok, done->ok ? note : engineText(*done));
            release();
        }
        return;
    }
    ns::widgets::CalibrationProgressData d;
    d.phase = phaseOf(pr.stage);
    d.phase_fraction = pr.stage_fraction;
    d.overall = pr.overall;
    d.live_residual_deg = pr.live_residual_deg;
    d.imu_samples = static_cast<int>(pr.imu_samples);
    d.mocap_frames = static_cast<int>(pr.mocap_frames);
    wizard_->showProgress(d);
}

void CalibrationController::acceptResult() {
    if (!proc_) {
        return;
    }
    auto p = proc_;
    auto applied = applied_;
    station_.invoke([p, applied](ns::station::StationEngine&) {
        const ns::station::CommandResult r = p->accept([applied](ns::station::CommandResult c) {
            std::lock_guard lock(applied->mutex);
            applied->result = c;
        });
        if (!r.ok) {
            std::lock_guard lock(applied->mutex);
            applied->result = r;
        }
        return r;
    });
}

void CalibrationController::cancel() {
    if (!proc_) {
        wizard_->restart();
        return;
    }
    auto p = proc_;
    station_.invoke([p](ns::station::StationEngine&) { p->cancel(); });
}

void CalibrationController::release() {
    timer_->stop();
    if (proc_) {
        // Destroyed on the station thread: its destructor talks to the engine.
        auto p = std::move(proc_);
        if (station_.running()) {
            station_.invoke([p](ns::station::StationEngine&) mutable { p.reset(); });
        }
    }
}

void installCalibration(MainWindow& window) {
    const std::filesystem::path roster = window.session().options().roster;
    ns::station::CalibrationOptions base;
    if (!roster.empty()) {
        base.roster_path = roster.string();
        base.frame_correction_path = ns::station::frameCorrectionPathFor(roster).string();
        try {
            if (const auto q = ns::station::loadFrameCorrection(base.frame_correction_path)) {
                window.station().engine().setFrameCorrection(*q);
            }
        } catch (const std::exception& e) {
            qWarning("%s", e.what());
        }
    }
    auto names = [&window] {
        std::vector<std::string> n = window.selectedVehicleNames();
        if (n.empty()) {
            n = window.station().engine().vehicleNames();
        }
        return n;
    };
    auto add = [&](ns::widgets::CalibrationKind kind, const QString& menu_text,
                   const QString& dock_title) {
        auto* ctl = new CalibrationController(window.station(), kind, names, base, &window);
        auto* dock = new QDockWidget(dock_title, &window);
        dock->setObjectName(kind == ns::widgets::CalibrationKind::Marker
                                ? QStringLiteral("calibrationMarkerDock")
                                : QStringLiteral("calibrationFrameDock"));
        dock->setWidget(ctl->wizard());
        window.addDock(dock);
        dock->hide();
        QAction* a = window.toolsMenu()->addAction(menu_text);
        QObject::connect(a, &QAction::triggered, ctl, [ctl, dock] {
            if (!ctl->running()) {
                ctl->refreshVehicles();
            }
            dock->show();
            dock->raise();
        });
    };
    add(ns::widgets::CalibrationKind::Marker,
        QCoreApplication::translate("ns::ui::Calibration", "Marker calibration (q_bm)…"),
        QCoreApplication::translate("ns::ui::Calibration", "Marker calibration"));
    add(ns::widgets::CalibrationKind::FrameAlignment,
        QCoreApplication::translate("ns::ui::Calibration", "Align mocap frame to gravity…"),
        QCoreApplication::translate("ns::ui::Calibration", "Mocap frame alignment"));
}

}  // namespace ns::ui
