#pragma once
// Battery voltage and the onboard current measurement (the paper's current-measurement module).
// The board (or the simulator) hands in raw samples every tick; this low-passes them, integrates
// the charge used and derives pm.state / pm.batteryLevel as the stock firmware reports them.
#include <cstdint>

#include "firmware/services/service_log.hpp"
#include "firmware/services/service_params.hpp"

namespace ns::fw {

struct PowerSample {
    float vbat_V = 0.0f;
    float current_A = 0.0f;
};

class PowerMonitor {
public:
    static constexpr float kFilterHz = 10.0f;
    static constexpr std::uint32_t kLowVoltageHold_ms = 5000;  // as the stock firmware

    explicit PowerMonitor(const ServiceParams& params) : params_(params) {}

    void sample(const PowerSample& s) {
        raw_ = s;
        have_ = true;
    }
    void tick(std::uint32_t now_ms, float dt_s);
    void fill(ServiceLogFrame& log) const;

    float vbat_V() const { return vbat_; }
    float current_A() const { return current_; }
    float charge_mAh() const { return charge_mAh_; }
    bool lowPower() const { return low_; }

    // Charge left of a 1S LiPo at rest voltage v, 0..100 %.
    static std::uint8_t levelPercent(float v);

private:
    const ServiceParams& params_;
    PowerSample raw_{};
    bool have_ = false;
    bool primed_ = false;
    float vbat_ = 0.0f;
    float current_ = 0.0f;
    float charge_mAh_ = 0.0f;
    bool low_ = false;
    std::uint32_t below_since_ms_ = 0;
    bool below_ = false;
};

}  // namespace ns::fw
