#include "app/ui/engine_messages.hpp"

#include <QCoreApplication>
#include <QStringList>

namespace ns::ui {

namespace {

using ns::station::MessageId;

struct EngineMessageRow {
    MessageId id;
    const char* source;
};

// One row per id but Verbatim (the engine's own template is "%1": shown as it is).
// clang-format off
constexpr EngineMessageRow kEngineMessages[] = {
    {MessageId::NoEnabledVehicle, QT_TRANSLATE_NOOP("EngineMessage", "no enabled vehicle in the roster")},
    {MessageId::NoSuchVehicle, QT_TRANSLATE_NOOP("EngineMessage", "%1: no such vehicle in the roster")},
    {MessageId::NoSuchEnabledVehicle, QT_TRANSLATE_NOOP("EngineMessage", "%1: no such (enabled) vehicle")},
    {MessageId::VehicleDisabled, QT_TRANSLATE_NOOP("EngineMessage", "%1: disabled in the roster")},
    {MessageId::VehicleReason, QT_TRANSLATE_NOOP("EngineMessage", "%1: %P")},
    {MessageId::NoLink, QT_TRANSLATE_NOOP("EngineMessage", "%1: no link")},
    {MessageId::NotConnected, QT_TRANSLATE_NOOP("EngineMessage", "%1: not connected (%P)")},
    {MessageId::NotOnTheGround, QT_TRANSLATE_NOOP("EngineMessage", "%1: %P, not on the ground")},
    {MessageId::NotHovering, QT_TRANSLATE_NOOP("EngineMessage", "%1: %P, not hovering")},
    {MessageId::NotTracked, QT_TRANSLATE_NOOP("EngineMessage", "%1: not tracked by the motion capture")},
    {MessageId::EStoppedRebootFirst, QT_TRANSLATE_NOOP("EngineMessage", "e-stopped — reboot it first")},
    {MessageId::LinkLost, QT_TRANSLATE_NOOP("EngineMessage", "link lost")},
    {MessageId::LinkLostBecause, QT_TRANSLATE_NOOP("EngineMessage", "link lost (%1)")},
    {MessageId::NoReports, QT_TRANSLATE_NOOP("EngineMessage", "no reports from it for %1 s — connect it again")},
    {MessageId::TakeoffHeightOutside, QT_TRANSLATE_NOOP("EngineMessage", "take-off height %1 m is outside the flight bounds")},
    {MessageId::TakeoffRefused, QT_TRANSLATE_NOOP("EngineMessage", "take-off refused: %P")},
    {MessageId::TakingOffTo, QT_TRANSLATE_NOOP("EngineMessage", "taking off to %1 m")},
    {MessageId::GoToWithoutTargets, QT_TRANSLATE_NOOP("EngineMessage", "go-to without targets")},
    {MessageId::GoToRefused, QT_TRANSLATE_NOOP("EngineMessage", "go-to refused: %P")},
    {MessageId::GoToTooShort, QT_TRANSLATE_NOOP("EngineMessage", "go-to refused: %1 s is too short, the limits need %2 s")},
    {MessageId::TwoTargets, QT_TRANSLATE_NOOP("EngineMessage", "%1: two targets")},
    {MessageId::LinkLostWatchdogLands, QT_TRANSLATE_NOOP("EngineMessage", "%1: link lost — its watchdog holds, then lands it")},
    {MessageId::TargetOutside, QT_TRANSLATE_NOOP("EngineMessage", "%1: target outside the flight bounds")},
    {MessageId::SeparationClash, QT_TRANSLATE_NOOP("EngineMessage", "%1 and %2 would come within %3 m of each other (%4 s into the move)")},
    {MessageId::SeparationConflict, QT_TRANSLATE_NOOP("EngineMessage", "%1 and %2 would come within %3 m of each other")},
    {MessageId::GoToStarted, QT_TRANSLATE_NOOP("EngineMessage", "go-to: %1 vehicle(s), %2 s")},
    {MessageId::FormationStarted, QT_TRANSLATE_NOOP("EngineMessage", "formation: %P of %1")},
    {MessageId::Landing, QT_TRANSLATE_NOOP("EngineMessage", "landing: %1")},
    {MessageId::EStopAll, QT_TRANSLATE_NOOP("EngineMessage", "EMERGENCY STOP: all")},
    {MessageId::EStopSome, QT_TRANSLATE_NOOP("EngineMessage", "EMERGENCY STOP: %1")},
    {MessageId::ManualFliesOther, QT_TRANSLATE_NOOP("EngineMessage", "the manual pilot flies %1 already")},
    {MessageId::ManualFliesNothing, QT_TRANSLATE_NOOP("EngineMessage", "the manual pilot flies nothing")},
    {MessageId::ManualEngaged, QT_TRANSLATE_NOOP("EngineMessage", "manual pilot engaged")},
    {MessageId::ManualCentreSticks, QT_TRANSLATE_NOOP("EngineMessage", "manual pilot: centre the sticks to engage")},
    {MessageId::ManualOff, QT_TRANSLATE_NOOP("EngineMessage", "manual pilot off")},
    {MessageId::GamepadBackResumed, QT_TRANSLATE_NOOP("EngineMessage", "gamepad input back: manual pilot resumed")},
    {MessageId::GamepadBackCentre, QT_TRANSLATE_NOOP("EngineMessage", "gamepad input back: centre the sticks to resume")},
    {MessageId::GamepadStale, QT_TRANSLATE_NOOP("EngineMessage", "gamepad input stale: holding position")},
    {MessageId::InTheAirWithoutLink, QT_TRANSLATE_NOOP("EngineMessage", "in the air without a link: its watchdog holds, then lands")},
    {MessageId::AirborneHovering, QT_TRANSLATE_NOOP("EngineMessage", "airborne, hovering")},
    {MessageId::TakeoffIncomplete, QT_TRANSLATE_NOOP("EngineMessage", "take-off did not complete (vehicle state %1)")},
    {MessageId::Landed, QT_TRANSLATE_NOOP("EngineMessage", "landed")},
    {MessageId::LandAgain, QT_TRANSLATE_NOOP("EngineMessage", "no touch-down yet, asking again")},
    {MessageId::TouchdownAssumed, QT_TRANSLATE_NOOP("EngineMessage", "touch-down not confirmed; assuming it is down")},
    {MessageId::WatchdogLanded, QT_TRANSLATE_NOOP("EngineMessage", "down (its watchdog landed it)")},
    {MessageId::TakeoffAfterOutage, QT_TRANSLATE_NOOP("EngineMessage", "taking off by itself after the outage (a stale setpoint?): landing it")},
    {MessageId::AirborneAfterLongOutage, QT_TRANSLATE_NOOP("EngineMessage", "airborne after an outage its watchdog should have ended: landing it")},
    {MessageId::LinkBackHovering, QT_TRANSLATE_NOOP("EngineMessage", "link back in time: hovering again")},
    {MessageId::ConnectingTo, QT_TRANSLATE_NOOP("EngineMessage", "connecting to %1")},
    {MessageId::ReconnectingTo, QT_TRANSLATE_NOOP("EngineMessage", "reconnecting to %1")},
    {MessageId::RebootedConnecting, QT_TRANSLATE_NOOP("EngineMessage", "rebooted: connecting again")},
    {MessageId::ConnectFailed, QT_TRANSLATE_NOOP("EngineMessage", "connect failed: %1")},
    {MessageId::StillConnecting, QT_TRANSLATE_NOOP("EngineMessage", "%1: still connecting")},
    {MessageId::ParamToc, QT_TRANSLATE_NOOP("EngineMessage", "parameter TOC: %1 entries")},
    {MessageId::ParamTocCached, QT_TRANSLATE_NOOP("EngineMessage", "parameter TOC: %1 entries (from the cache)")},
    {MessageId::LogToc, QT_TRANSLATE_NOOP("EngineMessage", "log TOC: %1 variables")},
    {MessageId::LogTocCached, QT_TRANSLATE_NOOP("EngineMessage", "log TOC: %1 variables (from the cache)")},
    {MessageId::NotInLogToc, QT_TRANSLATE_NOOP("EngineMessage", "not in the log TOC, not logged: %1")},
    {MessageId::ConnectedNoTelemetry, QT_TRANSLATE_NOOP("EngineMessage", "connected (no telemetry)")},
    {MessageId::Connected, QT_TRANSLATE_NOOP("EngineMessage", "connected")},
    {MessageId::LinkBack, QT_TRANSLATE_NOOP("EngineMessage", "link back")},
    {MessageId::ClockRestarted, QT_TRANSLATE_NOOP("EngineMessage", "vehicle clock restarted (reboot?)")},
    {MessageId::NotOnRadio, QT_TRANSLATE_NOOP("EngineMessage", "%1: not on a radio link (reboot it by hand)")},
    {MessageId::LandItFirst, QT_TRANSLATE_NOOP("EngineMessage", "%1: %P — land it first (a reboot stops the motors)")},
    {MessageId::RebootRefused, QT_TRANSLATE_NOOP("EngineMessage", "reboot refused: %P")},
    {MessageId::Rebooting, QT_TRANSLATE_NOOP("EngineMessage", "rebooting")},
    {MessageId::FirmwareParamsNotSet,
     QT_TRANSLATE_NOOP("EngineMessage", "firmware_params not set: %1")},
    {MessageId::FirmwareParamsSet,
     QT_TRANSLATE_NOOP("EngineMessage", "firmware_params: %1 set from the roster")},
    {MessageId::ConsoleLine, QT_TRANSLATE_NOOP("EngineMessage", "console: %1")},
    {MessageId::ParamProblem, QT_TRANSLATE_NOOP("EngineMessage", "%1: %2: %3")},
    {MessageId::ReadingParamsFailed, QT_TRANSLATE_NOOP("EngineMessage", "%1: reading the parameters: %2")},
    {MessageId::NoParamTable, QT_TRANSLATE_NOOP("EngineMessage", "%1: no parameter table yet (not connected?)")},
    {MessageId::TrajectoryHeld, QT_TRANSLATE_NOOP("EngineMessage", "trajectory: %1, %2 pieces")},
    {MessageId::TrajectoryFileProblem, QT_TRANSLATE_NOOP("EngineMessage", "%1: %2")},
    {MessageId::NoShape, QT_TRANSLATE_NOOP("EngineMessage", "no %1: %2")},
    {MessageId::TrajectoryBelowGround, QT_TRANSLATE_NOOP("EngineMessage", "the trajectory's height must be above the ground")},
    {MessageId::TrajectoryUnloaded, QT_TRANSLATE_NOOP("EngineMessage", "trajectory unloaded")},
    {MessageId::UploadNoTrajectory, QT_TRANSLATE_NOOP("EngineMessage", "upload refused: no trajectory loaded")},
    {MessageId::UploadRefused, QT_TRANSLATE_NOOP("EngineMessage", "upload refused: %P")},
    {MessageId::UploadRunning, QT_TRANSLATE_NOOP("EngineMessage", "%1: an upload is running")},
    {MessageId::FlyingTrajectory, QT_TRANSLATE_NOOP("EngineMessage", "%1: flying a trajectory")},
    {MessageId::Uploading, QT_TRANSLATE_NOOP("EngineMessage", "uploading the trajectory to %1 vehicle(s)")},
    {MessageId::Uploaded, QT_TRANSLATE_NOOP("EngineMessage", "trajectory uploaded and defined")},
    {MessageId::UploadFailed, QT_TRANSLATE_NOOP("EngineMessage", "trajectory upload failed: %1")},
    {MessageId::StartNoTrajectory, QT_TRANSLATE_NOOP("EngineMessage", "start refused: no trajectory loaded")},
    {MessageId::StartRefused, QT_TRANSLATE_NOOP("EngineMessage", "start refused: %P")},
    {MessageId::StartRefusedWhy, QT_TRANSLATE_NOOP("EngineMessage", "start refused: %1")},
    {MessageId::NotUploaded, QT_TRANSLATE_NOOP("EngineMessage", "%1: this trajectory is not uploaded to it")},
    {MessageId::TrajectoryStarted, QT_TRANSLATE_NOOP("EngineMessage", "trajectory started: %1")},
    {MessageId::TrajectoryStartedBroadcast, QT_TRANSLATE_NOOP("EngineMessage", "trajectory started: %1 (broadcast)")},
    {MessageId::TrajectoryNotStarted, QT_TRANSLATE_NOOP("EngineMessage", "trajectory not started: %1; hovering")},
    {MessageId::StepRunning, QT_TRANSLATE_NOOP("EngineMessage", "a step test is running already (%1)")},
    {MessageId::StepStillMoving, QT_TRANSLATE_NOOP("EngineMessage", "step test refused: %1 is still moving to its hover point")},
    {MessageId::StepNotHovering, QT_TRANSLATE_NOOP("EngineMessage", "step test refused: %1: %P, not hovering")},
    {MessageId::StepLimits, QT_TRANSLATE_NOOP("EngineMessage", "step test refused: amplitude must be 0.01–2 m and the hold 0.5–20 s")},
    {MessageId::StepNotTracked, QT_TRANSLATE_NOOP("EngineMessage", "step test refused: %1: not tracked by the motion capture")},
    {MessageId::StepSeparation, QT_TRANSLATE_NOOP("EngineMessage", "step test refused: %P")},
    {MessageId::StepOutside, QT_TRANSLATE_NOOP("EngineMessage", "step test refused: the stepped point is outside the bounds")},
    {MessageId::StepNotRunning, QT_TRANSLATE_NOOP("EngineMessage", "no step test is running")},
    {MessageId::StepStarted, QT_TRANSLATE_NOOP("EngineMessage", "step test: %1 m on %2, %3 s each way")},
    {MessageId::StepFailed, QT_TRANSLATE_NOOP("EngineMessage", "step test: %1")},
    {MessageId::StepResult, QT_TRANSLATE_NOOP("EngineMessage", "step test: rise %1 s, overshoot %2 %, settling %3 s, RMSE %4 m")},
    {MessageId::ExtraNotConnected, QT_TRANSLATE_NOOP("EngineMessage", "extra telemetry: %1 is not connected")},
    {MessageId::ExtraNoVariable, QT_TRANSLATE_NOOP("EngineMessage", "extra telemetry: %1 has no %2 in its log TOC")},
    {MessageId::ExtraBadRequest, QT_TRANSLATE_NOOP("EngineMessage", "extra telemetry: no variables, or a period below 10 ms")},
    {MessageId::ExtraFailed, QT_TRANSLATE_NOOP("EngineMessage", "extra telemetry: %1: %2")},
    {MessageId::MarkerNoVehicle, QT_TRANSLATE_NOOP("EngineMessage", "marker calibration: no vehicle %1")},
    {MessageId::MarkerNotUnit, QT_TRANSLATE_NOOP("EngineMessage", "marker calibration: not a unit quaternion")},
    {MessageId::MarkerNotRadio, QT_TRANSLATE_NOOP("EngineMessage", "marker calibration: %1 is not a radio vehicle; put the q_bm in the roster and restart the station")},
    {MessageId::MarkerOff, QT_TRANSLATE_NOOP("EngineMessage", "marker calibration: this station does not apply q_bm (StationConfig::applyMarkerCalibration is off)")},
    {MessageId::MarkerApplied, QT_TRANSLATE_NOOP("EngineMessage", "marker calibration applied by the station")},
    {MessageId::MarkerZeroedLater, QT_TRANSLATE_NOOP("EngineMessage", "%1 not connected: its calib.qbm* are zeroed at the next connect")},
    {MessageId::MarkerWriteFailedAgain, QT_TRANSLATE_NOOP("EngineMessage", "%1: writing %2 failed; the vehicle may apply q_bm again")},
    {MessageId::MarkerWriteFailed, QT_TRANSLATE_NOOP("EngineMessage", "%1: writing %2 failed")},
    {MessageId::MotionNoVehicle, QT_TRANSLATE_NOOP("EngineMessage", "%1: no such enabled vehicle")},
    {MessageId::MotionTwoPaths, QT_TRANSLATE_NOOP("EngineMessage", "%1: two paths, or an empty one")},
    {MessageId::MotionNotAtStart, QT_TRANSLATE_NOOP("EngineMessage", "%1: the path does not start where it hovers")},
    {MessageId::MotionTooFast, QT_TRANSLATE_NOOP("EngineMessage", "%1: the path leaves the flight bounds or is too fast")},
    {MessageId::MotionRefused, QT_TRANSLATE_NOOP("EngineMessage", "calibration motion refused: %P")},
    {MessageId::CalibNoVehicles, QT_TRANSLATE_NOOP("EngineMessage", "calibration: no vehicles")},
    {MessageId::CalibTooMany, QT_TRANSLATE_NOOP("EngineMessage", "calibration: at most 32 vehicles at a time")},
    {MessageId::CalibNoEnabledVehicle, QT_TRANSLATE_NOOP("EngineMessage", "calibration: no enabled vehicle %1")},
    {MessageId::CalibNotConnected, QT_TRANSLATE_NOOP("EngineMessage", "calibration: %1 is not connected")},
    {MessageId::CalibNotOnGround, QT_TRANSLATE_NOOP("EngineMessage", "calibration: %1 must be on the ground (it is %P)")},
    {MessageId::CalibNotSeen, QT_TRANSLATE_NOOP("EngineMessage", "calibration: the motion capture does not see %1")},
    {MessageId::CalibStarted, QT_TRANSLATE_NOOP("EngineMessage", "calibration: already started")},
    {MessageId::CalibNothing, QT_TRANSLATE_NOOP("EngineMessage", "calibration: nothing to calibrate")},
    {MessageId::CalibNoResult, QT_TRANSLATE_NOOP("EngineMessage", "calibration: no result to accept")},
    {MessageId::CalibNothingValid, QT_TRANSLATE_NOOP("EngineMessage", "calibration: nothing valid to apply")},
    {MessageId::StageIdle, QT_TRANSLATE_NOOP("EngineMessage", "idle")},
    {MessageId::StageLink, QT_TRANSLATE_NOOP("EngineMessage", "waiting for the link")},
    {MessageId::StageParamToc, QT_TRANSLATE_NOOP("EngineMessage", "parameter TOC %1/%2")},
    {MessageId::StageConfigure, QT_TRANSLATE_NOOP("EngineMessage", "configuring")},
    {MessageId::StageLogToc, QT_TRANSLATE_NOOP("EngineMessage", "log TOC %1/%2")},
    {MessageId::StageLogBlocks, QT_TRANSLATE_NOOP("EngineMessage", "log blocks %1/%2")},
    {MessageId::StageReady, QT_TRANSLATE_NOOP("EngineMessage", "ready")},
    {MessageId::StageFailed, QT_TRANSLATE_NOOP("EngineMessage", "failed: %1")},
    {MessageId::ModeGrounded, QT_TRANSLATE_NOOP("EngineMessage", "grounded")},
    {MessageId::ModeTakingOff, QT_TRANSLATE_NOOP("EngineMessage", "taking off")},
    {MessageId::ModeHovering, QT_TRANSLATE_NOOP("EngineMessage", "hovering")},
    {MessageId::ModeMoving, QT_TRANSLATE_NOOP("EngineMessage", "moving")},
    {MessageId::ModeLanding, QT_TRANSLATE_NOOP("EngineMessage", "landing")},
    {MessageId::ModeTouchdown, QT_TRANSLATE_NOOP("EngineMessage", "touchdown")},
    {MessageId::ModeManual, QT_TRANSLATE_NOOP("EngineMessage", "manual")},
    {MessageId::ModeTrajectory, QT_TRANSLATE_NOOP("EngineMessage", "trajectory")},
    {MessageId::ModeStopped, QT_TRANSLATE_NOOP("EngineMessage", "stopped")},
    {MessageId::ModeLinkLost, QT_TRANSLATE_NOOP("EngineMessage", "link lost")},
    {MessageId::ShapeGrid, QT_TRANSLATE_NOOP("EngineMessage", "grid")},
    {MessageId::ShapeCircle, QT_TRANSLATE_NOOP("EngineMessage", "circle")},
    {MessageId::ShapeLine, QT_TRANSLATE_NOOP("EngineMessage", "line")},
    {MessageId::PosesReplayed, QT_TRANSLATE_NOOP("EngineMessage", "replay: poses are from a recording; nothing is sent to the vehicles")},
};
// clang-format on

QString joinedParts(const std::vector<ns::station::StationMessage>& parts) {
    QStringList out;
    for (const auto& p : parts) {
        out << engineText(p);
    }
    return out.join(QStringLiteral(", "));
}

// %1..%9 and %P in one pass, so an argument that contains "%1" stays as it is.
QString substitute(const QString& tmpl, const ns::station::StationMessage& m) {
    QString out;
    for (qsizetype i = 0; i < tmpl.size(); ++i) {
        const QChar next = i + 1 < tmpl.size() ? tmpl[i + 1] : QChar();
        if (tmpl[i] == u'%' && next == u'P') {
            out += joinedParts(m.parts);
            ++i;
        } else if (tmpl[i] == u'%' && next >= u'1' && next <= u'9') {
            const auto k = static_cast<std::size_t>(next.unicode() - u'1');
            out += k < m.args.size() ? QString::fromStdString(m.args[k]) : QString();
            ++i;
        } else {
            out += tmpl[i];
        }
    }
    return out;
}

}  // namespace

const char* engineMessageSource(MessageId id) {
    for (const EngineMessageRow& r : kEngineMessages) {
        if (r.id == id) {
            return r.source;
        }
    }
    return nullptr;
}

QString engineText(const ns::station::StationMessage& m) {
    if (m.id == MessageId::Verbatim) {
        return m.args.empty() ? QString() : QString::fromStdString(m.args.front());
    }
    const char* source = engineMessageSource(m.id);
    if (source == nullptr) {
        return QString::fromStdString(ns::station::englishText(m));
    }
    return substitute(QCoreApplication::translate("EngineMessage", source), m);
}

QString engineText(const ns::station::CommandResult& r) {
    // A result built from a bare string (CommandResult{ok, "..."}) has no id: its English then.
    const bool bare = r.what.id == MessageId::Verbatim && r.what.args.empty();
    return bare ? QString::fromStdString(r.message) : engineText(r.what);
}

QString engineText(const ns::station::StationEvent& e) {
    const bool bare = e.what.id == MessageId::Verbatim && e.what.args.empty();
    return bare ? QString::fromStdString(e.text) : engineText(e.what);
}

}  // namespace ns::ui
