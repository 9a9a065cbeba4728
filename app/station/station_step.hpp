#pragma once
// The engine's step-test service (not part of the API; station_engine.hpp has the contract): the
// hovering vehicle's streamed setpoint jumps on one axis and back, the mocap position is recorded
// at every tick and both steps are scored (step_test.hpp). One test at a time; its run is this
// service's state.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/station/station_context.hpp"

namespace ns::station {

class FlightService;

class StepTestService {
public:
    StepTestService(StationContext& context, FlightService& flight);
    ~StepTestService();

    CommandResult start(const StepTestRequest& request, StationEngine::StepTestDone done);
    CommandResult cancel();
    bool running() const { return run_ != nullptr; }
    // Every tick, after the flight service has streamed this tick's setpoints.
    void advance(double t);

private:
    struct Run;
    std::optional<StationMessage> refusal(const StepTestRequest& request, const StationVehicle* v);
    std::optional<StationMessage> separationRefusal(const StationVehicle& v,
                                                    const PlannedPoint& from, const ns::Vec3& to,
                                                    double hold_s, double t) const;
    void finish(std::string error);
    StepTestResult score(const Run& run, std::string error) const;
    void report(const StationVehicle* v, const StepTestResult& res);

    StationContext& ctx_;
    FlightService& flight_;
    std::unique_ptr<Run> run_;
};

}  // namespace ns::station
