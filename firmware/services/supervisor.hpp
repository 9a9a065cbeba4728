#pragma once
// The vehicle's supervisor as the CRTP clients see it (docs/crtp.md, docs/protocol.md): arming
// (auto-arm, as a stock Crazyflie 2.1), the latching emergency stop (port 9 cmd 3, the legacy
// port-6 path, param stabilizer.stop) and its keep-alive watchdog (armed by the first keep-alive,
// then one at least every 1000 ms), crash state and recovery, and the supervisor.info bitfield.
#include <cstdint>

#include "firmware/services/console.hpp"
#include "firmware/services/service_params.hpp"
#include "firmware/vehicle.hpp"

namespace ns::fw {

enum class StopReason : std::uint8_t { Command, Watchdog, Param };

class Supervisor {
public:
    static constexpr std::uint32_t kEstopWatchdog_ms = 1000;
    static constexpr float kTumbleTilt_rad = 1.0472f;  // 60°

    Supervisor(Vehicle& vehicle, Console& console, const ServiceParams& params);

    void tick(std::uint32_t now_ms);

    // Latching emergency stop: motors off at once, locked until reboot.
    void emergencyStop(StopReason reason);
    void watchdogKeepAlive(std::uint32_t now_ms);
    // Arming requests; false if refused (locked). Disarming in the air stops the motors.
    bool requestArming(bool arm);
    // Crash recovery; true when the vehicle is (now) not crashed.
    bool requestRecovery();

    bool armed() const { return armed_; }
    bool locked() const { return locked_; }
    bool crashed() const { return crashed_; }
    bool tumbled() const { return tumbled_; }
    bool airborne() const;
    bool poseFresh() const;
    // An external pose reached the estimator (localization service, or an onboard source).
    void notePose(std::uint32_t now_ms) {
        have_pose_ = true;
        pose_ms_ = now_ms;
    }
    // Armed, not locked or crashed, a fresh pose and a valid estimate (finite, inside the
    // flight volume: Vehicle::estimateValid).
    bool canFly() const { return flyBlocker() == nullptr; }
    // Why the vehicle may not fly ("locked", "no pose", "estimate not finite", ...), nullptr
    // when it may: the reason a refused take-off prints on the console.
    const char* flyBlocker() const;
    bool estopWatchdogArmed() const { return wdt_armed_; }
    // State bits; the high-level bits come from the commander.
    std::uint16_t bits(bool hl_active, bool hl_finished, bool hl_disabled) const;

private:
    Vehicle& vehicle_;
    Console& console_;
    const ServiceParams& params_;
    bool armed_ = true;  // auto-arm
    bool locked_ = false;
    bool crashed_ = false;
    bool tumbled_ = false;
    bool flew_ = false;
    bool wdt_armed_ = false;
    std::uint32_t wdt_last_ms_ = 0;
    std::uint32_t now_ms_ = 0;
    bool have_pose_ = false;
    std::uint32_t pose_ms_ = 0;
};

}  // namespace ns::fw
