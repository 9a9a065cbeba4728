#pragma once
// The landing probe. While landing, a touch-down shows first as an upward spike in the raw f_e,
// but the support force that proves a landing only builds up as the position loop slowly gives up
// thrust. So on a spike, probe: drop the thrust to a fraction of the hover thrust for a moment. On
// the ground the support force then jumps to the rest of the weight and the landing detector
// confirms within its hold time; in the air (a bump from below) nothing supports the vehicle,
// f_e stays small, and after landing_probe_max_s it flies on, a few centimetres lower.
#include <optional>

#include "firmware/params.hpp"

namespace ns::fw {

class LandingProbe {
public:
    // One position step. landing: the state machine is in Landing; landing_fast_z_N the upward
    // component of the fast-filtered raw f_e. Returns the thrust ceiling while a probe runs.
    std::optional<float> step(float dt_s, bool landing, float landing_fast_z_N, float mass_kg,
                              const VehicleConfig& v);

    bool probing() const { return elapsed_s_.has_value(); }

private:
    std::optional<float> elapsed_s_;  // time since the running probe began
    float cooldown_s_ = 0.0f;         // no new probe before this has run out
};

}  // namespace ns::fw
