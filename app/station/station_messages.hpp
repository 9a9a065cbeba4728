#pragma once
// What the engine says (a refusal, a connect step, a console line) as an id and its arguments,
// so that the console can show it in the operator's language: the engine stays below the UI and
// knows only the English (for the CLI, the logs and the recordings); app/ui/engine_messages.cpp
// holds one translatable text per id and must cover every one (a test compares the two tables).
//
// A template names its arguments %1..%9 (vehicle names, numbers already formatted in the C
// locale, identifiers) and its sub-messages %P (the reasons of a refusal, a pilot mode), joined
// by ", ". An argument is never a sentence: text that needs translating is a sub-message.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "app/station/formation.hpp"
#include "app/station/pilot_mode.hpp"

namespace ns::station {

struct SeparationConflict;

// One row per message: its id and its English template. Kept as one list so the enum, the
// English and the count cannot disagree.
#define NS_STATION_MESSAGES(X)                                                                     \
    X(Verbatim, "%1") /* a text from outside the engine (an exception), shown as it is */          \
    X(NoEnabledVehicle, "no enabled vehicle in the roster")                                        \
    X(NoSuchVehicle, "%1: no such vehicle in the roster")                                          \
    X(NoSuchEnabledVehicle, "%1: no such (enabled) vehicle")                                       \
    X(VehicleDisabled, "%1: disabled in the roster")                                               \
    X(VehicleReason, "%1: %P")                                                                     \
    X(NoLink, "%1: no link")                                                                       \
    X(NotConnected, "%1: not connected (%P)")                                                      \
    X(NotOnTheGround, "%1: %P, not on the ground")                                                 \
    X(NotHovering, "%1: %P, not hovering")                                                         \
    X(NotTracked, "%1: not tracked by the motion capture")                                         \
    X(EStoppedRebootFirst, "e-stopped — reboot it first")                                          \
    X(LinkLost, "link lost")                                                                       \
    X(LinkLostBecause, "link lost (%1)")                                                           \
    X(NoReports, "no reports from it for %1 s — connect it again")                                 \
    X(TakeoffHeightOutside, "take-off height %1 m is outside the flight bounds")                   \
    X(TakeoffRefused, "take-off refused: %P")                                                      \
    X(TakingOffTo, "taking off to %1 m")                                                           \
    X(GoToWithoutTargets, "go-to without targets")                                                 \
    X(GoToRefused, "go-to refused: %P")                                                            \
    X(GoToTooShort, "go-to refused: %1 s is too short, the limits need %2 s")                      \
    X(TwoTargets, "%1: two targets")                                                               \
    X(LinkLostWatchdogLands, "%1: link lost — its watchdog holds, then lands it")                  \
    X(TargetOutside, "%1: target outside the flight bounds")                                       \
    X(SeparationClash, "%1 and %2 would come within %3 m of each other (%4 s into the move)")      \
    X(SeparationConflict, "%1 and %2 would come within %3 m of each other")                        \
    X(GoToStarted, "go-to: %1 vehicle(s), %2 s")                                                   \
    X(FormationStarted, "formation: %P of %1")                                                     \
    X(Landing, "landing: %1")                                                                      \
    X(EStopAll, "EMERGENCY STOP: all")                                                             \
    X(EStopSome, "EMERGENCY STOP: %1")                                                             \
    X(ManualFliesOther, "the manual pilot flies %1 already")                                       \
    X(ManualFliesNothing, "the manual pilot flies nothing")                                        \
    X(ManualEngaged, "manual pilot engaged")                                                       \
    X(ManualCentreSticks, "manual pilot: centre the sticks to engage")                             \
    X(ManualOff, "manual pilot off")                                                               \
    X(GamepadBackResumed, "gamepad input back: manual pilot resumed")                              \
    X(GamepadBackCentre, "gamepad input back: centre the sticks to resume")                        \
    X(GamepadStale, "gamepad input stale: holding position")                                       \
    X(InTheAirWithoutLink, "in the air without a link: its watchdog holds, then lands")            \
    X(AirborneHovering, "airborne, hovering")                                                      \
    X(TakeoffIncomplete, "take-off did not complete (vehicle state %1)")                           \
    X(Landed, "landed")                                                                            \
    X(LandAgain, "no touch-down yet, asking again")                                                \
    X(TouchdownAssumed, "touch-down not confirmed; assuming it is down")                           \
    X(WatchdogLanded, "down (its watchdog landed it)")                                             \
    X(TakeoffAfterOutage, "taking off by itself after the outage (a stale setpoint?): landing it") \
    X(AirborneAfterLongOutage,                                                                     \
      "airborne after an outage its watchdog should have ended: landing it")                       \
    X(LinkBackHovering, "link back in time: hovering again")                                       \
    X(ConnectingTo, "connecting to %1")                                                            \
    X(ReconnectingTo, "reconnecting to %1")                                                        \
    X(RebootedConnecting, "rebooted: connecting again")                                            \
    X(ConnectFailed, "connect failed: %1")                                                         \
    X(StillConnecting, "%1: still connecting")                                                     \
    X(ParamToc, "parameter TOC: %1 entries")                                                       \
    X(ParamTocCached, "parameter TOC: %1 entries (from the cache)")                                \
    X(LogToc, "log TOC: %1 variables")                                                             \
    X(LogTocCached, "log TOC: %1 variables (from the cache)")                                      \
    X(NotInLogToc, "not in the log TOC, not logged: %1")                                           \
    X(ConnectedNoTelemetry, "connected (no telemetry)")                                            \
    X(Connected, "connected")                                                                      \
    X(LinkBack, "link back")                                                                       \
    X(ClockRestarted, "vehicle clock restarted (reboot?)")                                         \
    X(NotOnRadio, "%1: not on a radio link (reboot it by hand)")                                   \
    X(LandItFirst, "%1: %P — land it first (a reboot stops the motors)")                           \
    X(RebootRefused, "reboot refused: %P")                                                         \
    X(Rebooting, "rebooting")                                                                      \
    X(FirmwareParamsNotSet, "firmware_params not set: %1")                                         \
    X(FirmwareParamsSet, "firmware_params: %1 set from the roster")                                \
    X(ConsoleLine, "console: %1")                                                                  \
    X(ParamProblem, "%1: %2: %3")                                                                  \
    X(ReadingParamsFailed, "%1: reading the parameters: %2")                                       \
    X(NoParamTable, "%1: no parameter table yet (not connected?)")                                 \
    X(TrajectoryHeld, "trajectory: %1, %2 pieces")                                                 \
    X(TrajectoryFileProblem, "%1: %2")                                                             \
    X(NoShape, "no %1: %2")                                                                        \
    X(TrajectoryBelowGround, "the trajectory's height must be above the ground")                   \
    X(TrajectoryUnloaded, "trajectory unloaded")                                                   \
    X(UploadNoTrajectory, "upload refused: no trajectory loaded")                                  \
    X(UploadRefused, "upload refused: %P")                                                         \
    X(UploadRunning, "%1: an upload is running")                                                   \
    X(FlyingTrajectory, "%1: flying a trajectory")                                                 \
    X(Uploading, "uploading the trajectory to %1 vehicle(s)")                                      \
    X(Uploaded, "trajectory uploaded and defined")                                                 \
    X(UploadFailed, "trajectory upload failed: %1")                                                \
    X(StartNoTrajectory, "start refused: no trajectory loaded")                                    \
    X(StartRefused, "start refused: %P")                                                           \
    X(StartRefusedWhy, "start refused: %1")                                                        \
    X(NotUploaded, "%1: this trajectory is not uploaded to it")                                    \
    X(TrajectoryStarted, "trajectory started: %1")                                                 \
    X(TrajectoryStartedBroadcast, "trajectory started: %1 (broadcast)")                            \
    X(TrajectoryNotStarted, "trajectory not started: %1; hovering")                                \
    X(StepRunning, "a step test is running already (%1)")                                          \
    X(StepStillMoving, "step test refused: %1 is still moving to its hover point")                 \
    X(StepNotHovering, "step test refused: %1: %P, not hovering")                                  \
    X(StepLimits, "step test refused: amplitude must be 0.01–2 m and the hold 0.5–20 s")           \
    X(StepNotTracked, "step test refused: %1: not tracked by the motion capture")                  \
    X(StepSeparation, "step test refused: %P")                                                     \
    X(StepOutside, "step test refused: the stepped point is outside the bounds")                   \
    X(StepNotRunning, "no step test is running")                                                   \
    X(StepStarted, "step test: %1 m on %2, %3 s each way")                                         \
    X(StepFailed, "step test: %1")                                                                 \
    X(StepResult, "step test: rise %1 s, overshoot %2 %, settling %3 s, RMSE %4 m")                \
    X(ExtraNotConnected, "extra telemetry: %1 is not connected")                                   \
    X(ExtraNoVariable, "extra telemetry: %1 has no %2 in its log TOC")                             \
    X(ExtraBadRequest, "extra telemetry: no variables, or a period below 10 ms")                   \
    X(ExtraFailed, "extra telemetry: %1: %2")                                                      \
    X(MarkerNoVehicle, "marker calibration: no vehicle %1")                                        \
    X(MarkerNotUnit, "marker calibration: not a unit quaternion")                                  \
    X(MarkerNotRadio,                                                                              \
      "marker calibration: %1 is not a radio vehicle; put the q_bm in the roster and restart "     \
      "the station")                                                                               \
    X(MarkerOff,                                                                                   \
      "marker calibration: this station does not apply q_bm "                                      \
      "(StationConfig::applyMarkerCalibration is off)")                                            \
    X(MarkerApplied, "marker calibration applied by the station")                                  \
    X(MarkerZeroedLater, "%1 not connected: its calib.qbm* are zeroed at the next connect")        \
    X(MarkerWriteFailedAgain, "%1: writing %2 failed; the vehicle may apply q_bm again")           \
    X(MarkerWriteFailed, "%1: writing %2 failed")                                                  \
    X(MotionNoVehicle, "%1: no such enabled vehicle")                                              \
    X(MotionTwoPaths, "%1: two paths, or an empty one")                                            \
    X(MotionNotAtStart, "%1: the path does not start where it hovers")                             \
    X(MotionTooFast, "%1: the path leaves the flight bounds or is too fast")                       \
    X(MotionRefused, "calibration motion refused: %P")                                             \
    X(CalibNoVehicles, "calibration: no vehicles")                                                 \
    X(CalibTooMany, "calibration: at most 32 vehicles at a time")                                  \
    X(CalibNoEnabledVehicle, "calibration: no enabled vehicle %1")                                 \
    X(CalibNotConnected, "calibration: %1 is not connected")                                       \
    X(CalibNotOnGround, "calibration: %1 must be on the ground (it is %P)")                        \
    X(CalibNotSeen, "calibration: the motion capture does not see %1")                             \
    X(CalibStarted, "calibration: already started")                                                \
    X(CalibNothing, "calibration: nothing to calibrate")                                           \
    X(CalibNoResult, "calibration: no result to accept")                                           \
    X(CalibNothingValid, "calibration: nothing valid to apply")                                    \
    X(StageIdle, "idle")                                                                           \
    X(StageLink, "waiting for the link")                                                           \
    X(StageParamToc, "parameter TOC %1/%2")                                                        \
    X(StageConfigure, "configuring")                                                               \
    X(StageLogToc, "log TOC %1/%2")                                                                \
    X(StageLogBlocks, "log blocks %1/%2")                                                          \
    X(StageReady, "ready")                                                                         \
    X(StageFailed, "failed: %1")                                                                   \
    X(ModeGrounded, "grounded")                                                                    \
    X(ModeTakingOff, "taking off")                                                                 \
    X(ModeHovering, "hovering")                                                                    \
    X(ModeMoving, "moving")                                                                        \
    X(ModeLanding, "landing")                                                                      \
    X(ModeTouchdown, "touchdown")                                                                  \
    X(ModeManual, "manual")                                                                        \
    X(ModeTrajectory, "trajectory")                                                                \
    X(ModeStopped, "stopped")                                                                      \
    X(ModeLinkLost, "link lost")                                                                   \
    X(ShapeGrid, "grid")                                                                           \
    X(ShapeCircle, "circle")                                                                       \
    X(ShapeLine, "line")                                                                           \
    X(PosesReplayed, "replay: poses are from a recording; nothing is sent to the vehicles")

enum class MessageId : uint16_t {
#define NS_STATION_MESSAGE_ID(id, text) id,
    NS_STATION_MESSAGES(NS_STATION_MESSAGE_ID)
#undef NS_STATION_MESSAGE_ID
};

inline constexpr std::size_t kMessageIdCount = 0
#define NS_STATION_MESSAGE_COUNT(id, text) +1
    NS_STATION_MESSAGES(NS_STATION_MESSAGE_COUNT)
#undef NS_STATION_MESSAGE_COUNT
    ;

struct StationMessage {
    MessageId id = MessageId::Verbatim;
    std::vector<std::string> args;      // %1..%9
    std::vector<StationMessage> parts;  // %P, joined by ", "
};

// The message `id` with its arguments and sub-messages.
StationMessage stationMessage(MessageId id, std::vector<std::string> args = {},
                              std::vector<StationMessage> parts = {});
// The id's English template, and its name in the source ("NoLink"), for tests and logs.
const char* englishTemplate(MessageId id);
const char* messageIdName(MessageId id);
// The message in English, as the CLI, the logs and the recordings show it.
std::string englishText(const StationMessage& m);
// A pilot mode or a formation shape as a sub-message ("cf3: hovering, not on the ground").
StationMessage modeMessage(PilotMode mode);
StationMessage shapeMessage(FormationShape shape);
// "cf1 and cf2 would come within 0.21 m of each other".
StationMessage conflictMessage(const SeparationConflict& c);
// `value` with `decimals` digits after the point, C locale (an argument of a message).
std::string fixedText(double value, int decimals);

}  // namespace ns::station
