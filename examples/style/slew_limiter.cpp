#include "examples/style/slew_limiter.hpp"

namespace ns::examples {

Vec3 SlewLimiter::step(float dt_s, const Vec3& target_m) {
    if (!output_m_) {
        output_m_ = target_m;  // nothing to limit against yet
        return *output_m_;
    }
    const Vec3 move_m = target_m - *output_m_;
    const float max_move_m = max_speed_m_s_ * dt_s;
    const float distance_m = move_m.norm();
    // Scale the whole move rather than each axis, so a diagonal target keeps its direction.
    *output_m_ += distance_m > max_move_m ? move_m * (max_move_m / distance_m) : move_m;
    return *output_m_;
}

}  // namespace ns::examples
