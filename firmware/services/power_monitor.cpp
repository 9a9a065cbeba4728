#include "firmware/services/power_monitor.hpp"

#include <cmath>

#include "core/math/types.hpp"

namespace ns::fw {

std::uint8_t PowerMonitor::levelPercent(float v) {
    // Piecewise-linear 1S LiPo discharge curve (rest voltage → remaining charge).
    constexpr float kV[] = {3.00f, 3.50f, 3.68f, 3.74f, 3.80f, 3.90f, 4.00f, 4.10f, 4.20f};
    constexpr float kP[] = {0.0f, 5.0f, 15.0f, 30.0f, 45.0f, 60.0f, 75.0f, 90.0f, 100.0f};
    if (!(v > kV[0])) {
        return 0;
    }
    for (int i = 1; i < 9; ++i) {
        if (v <= kV[i]) {
            const float f = (v - kV[i - 1]) / (kV[i] - kV[i - 1]);
            return static_cast<std::uint8_t>(kP[i - 1] + f * (kP[i] - kP[i - 1]) + 0.5f);
        }
    }
    return 100;
}

void PowerMonitor::tick(std::uint32_t now_ms, float dt_s) {
    if (!have_) {
        return;
    }
    if (!primed_) {
        vbat_ = raw_.vbat_V;
        current_ = raw_.current_A;
        primed_ = true;
    }
    const float a = 1.0f - std::exp(-2.0f * kPi * kFilterHz * dt_s);
    vbat_ += a * (raw_.vbat_V - vbat_);
    current_ += a * (raw_.current_A - current_);
    charge_mAh_ += raw_.current_A * dt_s * (1000.0f / 3600.0f);
    const bool below = vbat_ < params_.pm_low_v;
    if (below && !below_) {
        below_since_ms_ = now_ms;
    }
    below_ = below;
    low_ = below && now_ms - below_since_ms_ >= kLowVoltageHold_ms;
}

void PowerMonitor::fill(ServiceLogFrame& log) const {
    log.pm_vbat_V = vbat_;
    const float mv = vbat_ * 1000.0f;
    log.pm_vbat_mV = static_cast<std::uint16_t>(mv < 0.0f ? 0.0f : (mv > 65535.0f ? 65535.0f : mv));
    log.pm_state = static_cast<std::int8_t>(low_ ? 3 : 0);
    log.pm_level_pct = levelPercent(vbat_);
    log.curr_A = current_;
    log.curr_raw_A = raw_.current_A;
    log.curr_power_W = vbat_ * current_;
    log.curr_charge_mAh = charge_mAh_;
}

}  // namespace ns::fw
