#include "firmware/services/supervisor.hpp"

#include "core/crtp/supervisor.hpp"
#include "core/math/quaternion.hpp"

namespace ns::fw {

Supervisor::Supervisor(Vehicle& vehicle, Console& console, const ServiceParams& params)
    : vehicle_(vehicle), console_(console), params_(params) {}

bool Supervisor::airborne() const {
    return isAirborne(vehicle_.state());
}

bool Supervisor::poseFresh() const {
    const float age_s = static_cast<float>(now_ms_ - pose_ms_) * 0.001f;
    return have_pose_ && age_s <= vehicle_.params().vehicle.pose_timeout_s;
}

const char* Supervisor::flyBlocker() const {
    if (locked_) {
        return "locked";
    }
    if (!armed_) {
        return "disarmed";
    }
    if (crashed_) {
        return "crashed";
    }
    if (!have_pose_) {
        return "no pose";
    }
    if (!poseFresh()) {
        return "pose stale";
    }
    // Poses arrive, but the estimator refused them or cannot use them.
    return vehicle_.estimateProblem();
}

void Supervisor::emergencyStop(StopReason reason) {
    if (!locked_) {
        switch (reason) {
            case StopReason::Command:
                console_.print("SUP: emergency stop, locked\n");
                break;
            case StopReason::Watchdog:
                console_.print("SUP: e-stop watchdog expired, locked\n");
                break;
            case StopReason::Param:
                console_.print("SUP: stabilizer.stop set, locked\n");
                break;
        }
    }
    locked_ = true;
    vehicle_.emergencyStop();
}

void Supervisor::watchdogKeepAlive(std::uint32_t now_ms) {
    wdt_armed_ = true;
    wdt_last_ms_ = now_ms;
}

bool Supervisor::requestArming(bool arm) {
    if (arm) {
        if (locked_) {
            return false;
        }
        armed_ = true;
        return true;
    }
    if (airborne()) {
        vehicle_.emergencyStop();  // disarm = motors off, but not a lock
        console_.print("SUP: disarmed in flight, motors off\n");
    }
    armed_ = false;
    return true;
}

bool Supervisor::requestRecovery() {
    if (crashed_ && !tumbled_) {
        crashed_ = false;
        console_.print("SUP: crash recovered\n");
    }
    return !crashed_;
}

void Supervisor::tick(std::uint32_t now_ms) {
    now_ms_ = now_ms;
    if (params_.stab_stop != 0 && !locked_) {
        emergencyStop(StopReason::Param);
    } else if (params_.stab_stop != 0 && airborne()) {
        vehicle_.emergencyStop();
    }
    if (wdt_armed_ && !locked_ && now_ms - wdt_last_ms_ > kEstopWatchdog_ms) {
        emergencyStop(StopReason::Watchdog);
    }
    if (locked_ && airborne()) {
        vehicle_.emergencyStop();  // nothing may spin the motors of a locked vehicle
    }
    tumbled_ = tiltAngle_rad(vehicle_.attitudeEstimate()) > kTumbleTilt_rad;
    flew_ = flew_ || airborne();
    // Lying tilted on the ground after a flight: crashed (recoverable once upright).
    if (flew_ && tumbled_ && !airborne()) {
        if (!crashed_) {
            console_.print("SUP: crashed\n");
        }
        crashed_ = true;
    }
}

std::uint16_t Supervisor::bits(bool hl_active, bool hl_finished, bool hl_disabled) const {
    using namespace crtp::supervisor_bits;
    std::uint16_t b = 0;
    b |= locked_ ? 0 : kCanBeArmed;
    b |= armed_ ? kIsArmed : 0;
    b |= kAutoArm;
    b |= canFly() ? kCanFly : 0;
    b |= airborne() ? kIsFlying : 0;
    b |= tumbled_ ? kIsTumbled : 0;
    b |= locked_ ? kIsLocked : 0;
    b |= crashed_ ? kIsCrashed : 0;
    b |= hl_active ? kHlControlActive : 0;
    b |= hl_finished ? kHlTrajectoryFinished : 0;
    b |= hl_disabled ? kHlControlDisabled : 0;
    return b;
}

}  // namespace ns::fw
