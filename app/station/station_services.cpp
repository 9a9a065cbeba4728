// The engine's public commands, each handed to the service that owns it (station_context.hpp):
// the API of station_engine.hpp stays as the UI and the tests know it.
#include "app/station/station_calibration.hpp"
#include "app/station/station_connect.hpp"
#include "app/station/station_context.hpp"
#include "app/station/station_engine.hpp"
#include "app/station/station_flight.hpp"
#include "app/station/station_params.hpp"
#include "app/station/station_step.hpp"
#include "app/station/station_trajectory.hpp"

namespace ns::station {

CommandResult StationEngine::noteRefusal(CommandResult r, const std::vector<std::string>& names) {
    return noteRefusal(std::move(r), names.size() == 1 ? names.front() : std::string());
}

CommandResult StationEngine::noteRefusal(CommandResult r, const std::string& vehicle) {
    if (!r.ok) {
        event(vehicle.empty() ? nullptr : context_->find(vehicle), r.what,
              StationEventKind::Refusal);
    }
    return r;
}

// A replayed mocap stream (mocap_replay.hpp) must never fly, configure or even dial a vehicle:
// every command that would put something on the air is refused, an e-stop still goes out.
CommandResult StationEngine::replayRefusal() {
    return CommandResult::fail(stationMessage(MessageId::PosesReplayed));
}

// --- connect sequencing
// ---------------------------------------------------------------------------

CommandResult StationEngine::connect(const std::vector<std::string>& names) {
    return noteRefusal(config_.poses_replayed ? replayRefusal() : connect_->connect(names), names);
}

CommandResult StationEngine::refreshTocs(const std::string& vehicle) {
    return noteRefusal(config_.poses_replayed ? replayRefusal() : connect_->refreshTocs(vehicle),
                       vehicle);
}

// --- flight
// ---------------------------------------------------------------------------------------

CommandResult StationEngine::takeoff(const std::vector<std::string>& names, float height_m,
                                     std::optional<double> duration_s) {
    return noteRefusal(
        config_.poses_replayed ? replayRefusal() : flight_->takeoff(names, height_m, duration_s),
        names);
}

CommandResult StationEngine::land(const std::vector<std::string>& names) {
    return noteRefusal(flight_->land(names), names);
}

CommandResult StationEngine::goTo(const std::vector<GoToTarget>& targets,
                                  std::optional<double> duration_s) {
    std::vector<std::string> names;
    for (const GoToTarget& g : targets) {
        names.push_back(g.vehicle);
    }
    return noteRefusal(
        config_.poses_replayed ? replayRefusal() : flight_->goTo(targets, duration_s), names);
}

CommandResult StationEngine::formation(const std::vector<std::string>& names,
                                       const FormationSpec& spec,
                                       std::optional<double> duration_s) {
    return noteRefusal(
        config_.poses_replayed ? replayRefusal() : flight_->formation(names, spec, duration_s),
        names);
}

CommandResult StationEngine::hover(const std::vector<std::string>& names) {
    return noteRefusal(flight_->hover(names), names);
}

CommandResult StationEngine::reboot(const std::vector<std::string>& names) {
    return noteRefusal(config_.poses_replayed ? replayRefusal() : connect_->reboot(names), names);
}

CommandResult StationEngine::emergencyStop(const std::vector<std::string>& names) {
    return noteRefusal(flight_->emergencyStop(names), names);
}

CommandResult StationEngine::startManual(const std::string& name) {
    return noteRefusal(config_.poses_replayed ? replayRefusal() : flight_->startManual(name), name);
}

CommandResult StationEngine::stopManual() {
    return noteRefusal(flight_->stopManual());
}

void StationEngine::setSticks(const ns::Sticks& sticks) {
    flight_->setSticks(sticks);
}

ns::Sticks StationEngine::sticks() const {
    return flight_->sticks();
}

void StationEngine::setManualPilotConfig(const ns::ManualPilot::Config& c) {
    flight_->setManualPilotConfig(c);
}

ns::ManualPilot::Config StationEngine::manualPilotConfig() const {
    return flight_->manualPilotConfig();
}

// --- parameters
// -----------------------------------------------------------------------------------

CommandResult StationEngine::setParam(const std::string& vehicle, const std::string& param,
                                      double value, ParamDone done) {
    return noteRefusal(config_.poses_replayed
                           ? replayRefusal()
                           : params_->setParam(vehicle, param, value, std::move(done)),
                       vehicle);
}

CommandResult StationEngine::readParam(const std::string& vehicle, const std::string& param,
                                       ParamDone done) {
    return noteRefusal(config_.poses_replayed ? replayRefusal()
                                              : params_->readParam(vehicle, param, std::move(done)),
                       vehicle);
}

std::optional<ParamCatalog> StationEngine::paramCatalog(const std::string& vehicle) {
    return params_->paramCatalog(vehicle);
}

CommandResult StationEngine::readAllParams(const std::string& vehicle,
                                           std::function<void(std::size_t, std::size_t)> progress,
                                           std::function<void(std::size_t failed)> done) {
    return noteRefusal(config_.poses_replayed
                           ? replayRefusal()
                           : params_->readAllParams(vehicle, std::move(progress), std::move(done)),
                       vehicle);
}

CommandResult StationEngine::writeParam(const std::string& vehicle, const std::string& param,
                                        double value, ParamDone done) {
    return noteRefusal(config_.poses_replayed
                           ? replayRefusal()
                           : params_->writeParam(vehicle, param, value, std::move(done)),
                       vehicle);
}

void StationEngine::setParamUpdateHandler(ParamUpdateHandler handler) {
    params_->setParamUpdateHandler(std::move(handler));
}

// --- step test
// ------------------------------------------------------------------------------------

CommandResult StationEngine::stepTest(const StepTestRequest& request, StepTestDone done) {
    return noteRefusal(
        config_.poses_replayed ? replayRefusal() : steps_->start(request, std::move(done)),
        request.vehicle);
}

CommandResult StationEngine::cancelStepTest() {
    return noteRefusal(steps_->cancel());
}

bool StationEngine::stepTestRunning() const {
    return steps_->running();
}

// --- calibration
// ----------------------------------------------------------------------------------

CommandResult StationEngine::startExtraTelemetry(const std::vector<std::string>& names,
                                                 const std::vector<std::string>& variables,
                                                 uint16_t period_ms, TelemetryStarted done,
                                                 const std::string& owner) {
    return noteRefusal(config_.poses_replayed
                           ? replayRefusal()
                           : calibration_->startExtraTelemetry(names, variables, period_ms,
                                                               std::move(done), owner),
                       names);
}

void StationEngine::stopExtraTelemetry(const std::vector<std::string>& names,
                                       const std::string& owner) {
    calibration_->stopExtraTelemetry(names, owner);
}

std::vector<StationEngine::LogTocVariable> StationEngine::logToc(const std::string& vehicle) const {
    return calibration_->logToc(vehicle);
}

CommandResult StationEngine::setMarkerCalibration(const std::string& vehicle, const ns::Quat& q_bm,
                                                  std::function<void(CommandResult)> done) {
    return noteRefusal(config_.poses_replayed
                           ? replayRefusal()
                           : calibration_->setMarkerCalibration(vehicle, q_bm, std::move(done)),
                       vehicle);
}

CommandResult StationEngine::flyCalibrationMotion(const std::vector<PlannedPath>& paths) {
    return noteRefusal(config_.poses_replayed ? replayRefusal()
                                              : calibration_->flyCalibrationMotion(paths));
}

Roster StationEngine::currentRoster() const {
    return calibration_->currentRoster();
}

void StationEngine::setFrameCorrection(const ns::Quat& q) {
    calibration_->setFrameCorrection(q);
}

ns::Quat StationEngine::frameCorrection() const {
    return calibration_->frameCorrection();
}

void StationEngine::setMocapObserver(MocapObserver observer) {
    calibration_->setMocapObserver(std::move(observer));
}

// --- uploaded trajectories
// -----------------------------------------------------------------------

CommandResult StationEngine::loadTrajectory(const std::filesystem::path& file) {
    return noteRefusal(trajectory_->load(file));
}

CommandResult StationEngine::generateTrajectory(const TrajectoryGenerateSpec& spec) {
    return noteRefusal(trajectory_->generate(spec));
}

void StationEngine::unloadTrajectory() {
    trajectory_->unload();
}

std::optional<HeldTrajectory> StationEngine::heldTrajectory() const {
    return trajectory_->held();
}

TrajectoryCheckReport StationEngine::checkTrajectory(
    const std::vector<std::string>& names, const TrajectoryFlightOptions& how,
    const std::map<std::string, ns::Vec3>& offsets) {
    return trajectory_->check(names, how, offsets);
}

CommandResult StationEngine::uploadTrajectory(const std::vector<std::string>& names,
                                              TrajectoryProgress progress,
                                              TrajectoryUploaded done) {
    return noteRefusal(config_.poses_replayed
                           ? replayRefusal()
                           : trajectory_->upload(names, std::move(progress), std::move(done)),
                       names);
}

CommandResult StationEngine::startTrajectory(const std::vector<std::string>& names,
                                             const TrajectoryFlightOptions& how) {
    return noteRefusal(config_.poses_replayed ? replayRefusal() : trajectory_->start(names, how),
                       names);
}

std::vector<TrajectoryVehicleUpload> StationEngine::trajectoryUploads() const {
    return trajectory_->uploads();
}

}  // namespace ns::station
