#include "firmware/stabilizer/landing_probe.hpp"

#include <cmath>

namespace ns::fw {

std::optional<float> LandingProbe::step(float dt_s, bool landing, float landing_fast_z_N,
                                        float mass_kg, const VehicleConfig& v) {
    cooldown_s_ = std::fmax(0.0f, cooldown_s_ - dt_s);
    if (!landing || v.landing_probe_thrust <= 0.0f) {
        elapsed_s_.reset();
        return std::nullopt;
    }
    if (!elapsed_s_ && cooldown_s_ <= 0.0f && landing_fast_z_N > v.landing_probe_trigger_N) {
        elapsed_s_ = 0.0f;
    }
    if (!elapsed_s_) {
        return std::nullopt;
    }
    *elapsed_s_ += dt_s;
    if (*elapsed_s_ > v.landing_probe_max_s) {
        elapsed_s_.reset();
        cooldown_s_ = 2.0f * v.landing_probe_max_s;  // let the loop settle before the next spike
        return std::nullopt;
    }
    return v.landing_probe_thrust * mass_kg * kGravity_m_s2;
}

}  // namespace ns::fw
