#pragma once
// The engine's flight service (not part of the API; station_engine.hpp has the commands'
// contracts): take-off, land, go-to, formation, hover, e-stop, the manual pilot, and once per tick
// the pilot-mode step (pilot_mode.hpp) with its actions — streaming setpoints, handing landings
// over to the vehicles. Its own state is the manual pilot and the sticks; the sticks are the one
// thing set from other threads (their own lock).
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/station/pilot_mode.hpp"
#include "app/station/station_context.hpp"

namespace ns::station {

class FlightService {
public:
    explicit FlightService(StationContext& context);

    // --- commands (the engine forwards its own) -----------------------------------------------
    CommandResult takeoff(const std::vector<std::string>& names, float height_m,
                          std::optional<double> duration_s);
    CommandResult land(const std::vector<std::string>& names);
    CommandResult goTo(const std::vector<GoToTarget>& targets, std::optional<double> duration_s);
    CommandResult formation(const std::vector<std::string>& names, const FormationSpec& spec,
                            std::optional<double> duration_s);
    CommandResult hover(const std::vector<std::string>& names);
    CommandResult emergencyStop(const std::vector<std::string>& names);
    CommandResult startManual(const std::string& name);
    CommandResult stopManual();
    void setSticks(const ns::Sticks& sticks);  // thread-safe
    ns::Sticks sticks() const;                 // thread-safe
    void setManualPilotConfig(const ns::ManualPilot::Config& c);
    ns::ManualPilot::Config manualPilotConfig() const;

    // --- the tick ------------------------------------------------------------------------------
    void advance(StationVehicle& v, double t);
    void endTick(double t) { last_tick_s_ = t; }
    // The link went down while it flew: its watchdog takes over (the engine's link handling).
    void onLinkLost(StationVehicle& v);

    // --- for the other services (step test, calibration motion) ---------------------------------
    // `v` flies `plan` from now on (mode Moving); the manual pilot lets go of it.
    void startPlan(StationVehicle& v, const Trajectory& plan, double t);
    PlannedPoint currentSetpoint(const StationVehicle& v, double t) const;
    // Where a vehicle that is not being replanned is or goes, for the separation check of
    // someone else's new path; none if it is nowhere known (grounded without a pose).
    std::optional<Trajectory> obstaclePath(const StationVehicle& v, double t) const;
    bool insideFlightBounds(const ns::Vec3& p) const;
    // Why it must not fly until rebooted (an e-stop, the supervisor's lock); none: it may.
    std::optional<StationMessage> stopReason(const StationVehicle& v) const;
    // Why the station cannot tell what it does: the link is lost, or its status telemetry is
    // older than report_stale_s; none when it reports.
    std::optional<StationMessage> silence(const StationVehicle& v, double t) const;

private:
    PilotTimings pilotTimings() const;
    PilotFacts pilotFacts(const StationVehicle& v, double t) const;
    void carryOut(StationVehicle& v, const PilotActions& actions, double t);
    void holdAt(StationVehicle& v, HoldAt where, double t);
    StationMessage noteText(const StationVehicle& v, PilotNote note, double t) const;
    void flyManual(StationVehicle& v, double t);
    ns::Sticks freshSticks(StationVehicle& v, double t);  // and the stale-input hold

    using TakeoffStarts = std::map<StationVehicle*, ns::Vec3>;  // where each takes off from
    TakeoffStarts takeoffStarts(const std::vector<StationVehicle*>& sel,
                                std::vector<StationMessage>& problems);
    double takeoffClimb_s(const TakeoffStarts& starts, float height_m,
                          std::optional<double> duration_s) const;
    std::set<std::size_t> broadcastTakeoff(const TakeoffStarts& starts, float height_m,
                                           double climb_s);  // the lanes that got it
    void startTakeoff(StationVehicle& v, const ns::Vec3& from, float height_m, double climb_s,
                      bool broadcast);

    struct GoToMove {
        PlannedPoint from;
        GoToTarget target;
    };
    using GoToMoves = std::map<StationVehicle*, GoToMove>;
    GoToMoves goToMoves(const std::vector<GoToTarget>& targets, double t,
                        std::vector<StationMessage>& problems);
    double goToDuration_s(const GoToMoves& moves) const;
    // Why `plans` (and everybody else where they are or go) would come too close; none: fine.
    std::optional<StationMessage> separationClash(
        const std::map<StationVehicle*, Trajectory>& plans, double t) const;

    Trajectory descentPlan(const StationVehicle& v, double t) const;
    void releaseManual(const StationVehicle& v);  // if the manual pilot flies `v`
    void stream(StationVehicle& v, const PlannedPoint& sp);
    void handOverLanding(StationVehicle& v);      // the packets and the Touchdown mode
    void sendLandingHandOver(StationVehicle& v);  // the packets alone

    StationContext& ctx_;

    // The manual pilot.
    StationVehicle* manual_vehicle_ = nullptr;
    ns::ManualPilot pilot_;
    mutable std::mutex sticks_mutex_;
    ns::Sticks sticks_{};
    uint64_t sticks_seq_ = 0;  // counts setSticks() calls, so the tick can tell fresh from held
    uint64_t sticks_seq_seen_ = 0;
    double sticks_fresh_s_ = 0.0;
    bool sticks_stale_ = false;

    std::optional<double> last_tick_s_;  // none before the first tick
};

}  // namespace ns::station
