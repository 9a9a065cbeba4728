#include "core/filter/lowpass2.hpp"

#include <cmath>

namespace ns {

void LowPass2::init(const Config& c) {
    config = c;
    const float nyquist_hz = 0.5f * c.sample_rate_hz;
    pass_through_ = !(c.cutoff_hz > 0.0f && c.sample_rate_hz > 0.0f && c.cutoff_hz < nyquist_hz);
    if (pass_through_) {
        b0_ = 1.0f;
        b1_ = b2_ = a1_ = a2_ = 0.0f;
    } else {
        // Bilinear transform of H(s) = ω²/(s² + √2 ω s + ω²) with the cutoff pre-warped, so the
        // digital filter is exactly −3 dB at cutoff_hz whatever the ratio to the sample rate.
        const float k = std::tan(kPi * c.cutoff_hz / c.sample_rate_hz);
        const float k2 = k * k;
        const float sqrt2 = 1.41421356f;
        const float norm = 1.0f / (1.0f + sqrt2 * k + k2);
        a1_ = 2.0f * (k2 - 1.0f) * norm;
        a2_ = (1.0f - sqrt2 * k + k2) * norm;
        // b0 = k²·norm analytically; taking it from the poles keeps the DC gain exactly 1 after
        // float rounding, which matters for a filter that sits on the accelerometer.
        b0_ = 0.25f * (1.0f + a1_ + a2_);
        b1_ = 2.0f * b0_;
        b2_ = b0_;
    }
    reset(0.0f);
}

void LowPass2::reset(float value) {
    // Steady state of the transposed direct form II for a constant input equal to the output
    // (unit DC gain): s2 = (b2 − a2)·x, s1 = x − b0·x.
    y_ = value;
    s2_ = (b2_ - a2_) * value;
    s1_ = value - b0_ * value;
}

float LowPass2::step(float input) {
    if (pass_through_) {
        y_ = input;
        return y_;
    }
    y_ = b0_ * input + s1_;
    s1_ = b1_ * input - a1_ * y_ + s2_;
    s2_ = b2_ * input - a2_ * y_;
    return y_;
}

void LowPass2Vec3::init(const LowPass2::Config& config) {
    for (auto& a : axis) {
        a.init(config);
    }
}

void LowPass2Vec3::reset(const Vec3& value) {
    for (int i = 0; i < 3; ++i) {
        axis[i].reset(value[i]);
    }
}

Vec3 LowPass2Vec3::step(const Vec3& input) {
    return {axis[0].step(input.x()), axis[1].step(input.y()), axis[2].step(input.z())};
}

}  // namespace ns
