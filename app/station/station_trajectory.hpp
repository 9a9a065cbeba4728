#pragma once
// The engine's trajectory service (not part of the API; station_engine.hpp has the commands'
// contracts, docs/trajectories.md "In the station"): the trajectory the station holds, its check
// for the vehicles that would fly it, the upload to each (radio/trajectory_upload.hpp on the
// vehicle's own router) and the start — one START_TRAJECTORY_2 broadcast per channel when the
// whole channel flies it, a confirmed unicast to each otherwise.
//
// While a vehicle flies it, its high-level commander is in charge and the station streams
// nothing (PilotMode::Trajectory). The station still knows where it is meant to be: the vehicle's
// plan is the trajectory as flown, sampled every kFollowStep_s and joined by quintics matching
// position, velocity and acceleration, so land, hover, the separation check of other commands and
// the status all see the right point; at the end the vehicle hovers where the trajectory ends.
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/station/station_context.hpp"
#include "app/station/trajectory_commands.hpp"

namespace ns::station {

class FlightService;

class TrajectoryService {
public:
    using Progress = std::function<void(const std::string& vehicle, double fraction)>;
    using Uploaded = std::function<void(const std::string& vehicle, const CommandResult& r)>;

    static constexpr uint8_t kTrajectoryId = 1;
    static constexpr double kFollowStep_s = 0.05;
    // A broadcast start is not answered: the vehicle's hlCommander.state must say Trajectory
    // within this time (two status periods and the radio's round), or it did not start.
    static constexpr double kConfirm_s = 0.6;

    TrajectoryService(StationContext& context, FlightService& flight);

    CommandResult load(const std::filesystem::path& file);
    CommandResult generate(const TrajectoryGenerateSpec& spec);
    void unload();
    const std::optional<HeldTrajectory>& held() const { return held_; }

    TrajectoryCheckReport check(const std::vector<std::string>& names,
                                const TrajectoryFlightOptions& how,
                                const std::map<std::string, ns::Vec3>& offsets) const;
    CommandResult upload(const std::vector<std::string>& names, Progress progress, Uploaded done);
    CommandResult start(const std::vector<std::string>& names, const TrajectoryFlightOptions& how);
    std::vector<TrajectoryVehicleUpload> uploads() const;

    // The tick, before the flight service's: confirms (or gives up on) a broadcast start.
    void advance(StationVehicle& v, double t);
    // A vehicle whose link came up may have restarted: nothing it defined counts any more.
    void onLinkUp(StationVehicle& v);

private:
    struct Flight {
        double start_s = 0.0;
        bool confirmed = false;
    };

    CommandResult hold(PolyTrajectory trajectory, std::string source);
    TrajectoryLimits limits() const;
    ns::Vec3 startPoint(const StationVehicle& v, const PolyTrajectory& flown, double t) const;
    std::vector<StationMessage> uploadProblems(const std::vector<StationVehicle*>& sel) const;
    std::vector<StationMessage> startProblems(const std::vector<StationVehicle*>& sel) const;
    void uploadTo(StationVehicle& v, const Progress& progress, const Uploaded& done);
    void onUploaded(StationVehicle& v, uint64_t generation,
                    const ns::radio::TrajectoryUploadResult& r, const Uploaded& done);
    std::vector<std::size_t> broadcastLanes(const std::vector<StationVehicle*>& sel) const;
    void handOver(StationVehicle& v, const PolyTrajectory& flown, const ns::Vec3& offset_m,
                  double t);
    void startUnicast(StationVehicle& v, const ns::crtp::HlStartTrajectory& m);
    void abandon(StationVehicle& v, const std::string& why);

    StationContext& ctx_;
    FlightService& flight_;
    std::optional<HeldTrajectory> held_;
    uint64_t generation_ = 0;
    std::map<const StationVehicle*, TrajectoryVehicleUpload> uploads_;
    std::map<const StationVehicle*, Flight> flights_;
};

// The trajectory as flown from `t_s`, shifted by `offset_m`, as the station's plan.
Trajectory followPlan(const PolyTrajectory& flown, const ns::Vec3& offset_m, double t_s,
                      double step_s = TrajectoryService::kFollowStep_s);

}  // namespace ns::station
