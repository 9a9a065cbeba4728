#pragma once
// The style guide's compiled example (docs/style.md): a small class with one purpose, its units in
// its names, std::optional instead of a sentinel, and its test beside it (slew_limiter_test.cpp).
//
// SlewLimiter limits how fast a setpoint may move, as a pilot's stick target is limited before the
// position loop sees it: the output follows the input at no more than max_speed_m_s.
#include <optional>

#include "core/math/types.hpp"

namespace ns::examples {

class SlewLimiter {
public:
    explicit SlewLimiter(float max_speed_m_s) : max_speed_m_s_(max_speed_m_s) {}

    // One step of dt_s [s] towards target_m [m]; the first step starts at the target.
    Vec3 step(float dt_s, const Vec3& target_m);
    void reset() { output_m_.reset(); }

    // The last output, or nothing before the first step (not a zero vector: that is a place).
    std::optional<Vec3> output_m() const { return output_m_; }

private:
    float max_speed_m_s_;           // [m/s], > 0
    std::optional<Vec3> output_m_;  // [m]
};

}  // namespace ns::examples
