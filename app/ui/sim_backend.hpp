#pragma once
// The built-in simulated swarm: the in-process `nanoswarm-sim serve` engine in real time, one
// emulated Crazyradio (real-time pacing) on its air, and the radio's swarm scheduler on its own
// worker thread — the same packets a real swarm gets: mocap poses as packed-pose broadcasts,
// high-level take-off / land / go-to, supervisor e-stops. Vehicle state is read back from the
// simulator (the ground truth the table and top view show).
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "app/ui/swarm_backend.hpp"
#include "firmware/sitl/serve_engine.hpp"
#include "radio/emulated_dongle.hpp"
#include "radio/swarm_scheduler.hpp"

namespace nsui {

class EstopSniffer;

struct SimBackendConfig {
    int vehicles = 4;
    std::vector<std::string> names;  // empty: cf1, cf2, ...
    double spacing_m = 0.6;
    double goToSpeed_m_s = 0.5;  // average speed of planned moves
    double minSeparation_m = 0.3;
};

class SimBackend final : public SwarmBackend {
public:
    explicit SimBackend(SimBackendConfig config = {});
    ~SimBackend() override;

    SwarmSnapshot snapshot() const override;
    std::string description() const override;
    CommandResult connect(const std::vector<int>& ids) override;
    CommandResult takeoff(const std::vector<int>& ids, float height_m) override;
    CommandResult land(const std::vector<int>& ids) override;
    CommandResult goTo(int id, const ns::Vec3& target_m) override;
    CommandResult formation(const std::vector<int>& ids, FormationKind kind,
                            float height_m) override;
    CommandResult emergencyStop(const std::vector<int>& ids) override;
    void armEstopProbe() override;
    std::optional<std::chrono::steady_clock::time_point> estopSeen() const override;

    ns::sitl::ServeEngine& engine() { return *engine_; }

private:
    struct Vehicle {
        std::string name;
        radio::SwarmRadio::VehicleRef ref;
        uint8_t mocapId = 0;
        bool hasSetpoint = false;
        ns::Vec3 setpoint_m = ns::Vec3::Zero();
        std::chrono::steady_clock::time_point lastPose{};
    };

    std::vector<std::size_t> resolve(const std::vector<int>& ids, std::string& error) const;
    bool everyone(const std::vector<std::size_t>& which) const;
    void sendTo(std::size_t i, const ns::crtp::Packet& p);
    CommandResult moveTo(const std::vector<std::size_t>& which,
                         const std::vector<ns::Vec3>& targets);
    void onMocap(const ns::sitl::natnet::Frame& frame);

    SimBackendConfig config_;
    std::unique_ptr<ns::sitl::ServeEngine> engine_;
    std::shared_ptr<radio::EmulatedDongle> dongle_;
    std::unique_ptr<radio::SwarmRadio> radio_;
    std::shared_ptr<EstopSniffer> sniffer_;

    mutable std::mutex mutex_;
    std::vector<Vehicle> vehicles_;
    std::vector<std::chrono::steady_clock::time_point> frameTimes_;  // last second
};

}  // namespace nsui
