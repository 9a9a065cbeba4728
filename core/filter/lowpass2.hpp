#pragma once
// Second-order Butterworth low-pass (one biquad), the software filter the Crazyflie firmware puts
// on its IMU: gyro at 80 Hz and accelerometer at 30 Hz, both sampled at 1 kHz. The sample rate is
// fixed when the filter is set up because the coefficients depend on it; step() takes one sample.
#include "core/math/types.hpp"

namespace ns {

struct LowPass2 {
    struct Config {
        float cutoff_hz =
            80.0f;  // −3 dB frequency; ≤ 0 or ≥ Nyquist makes the filter a pass-through
        float sample_rate_hz = 1000.0f;
    };

    LowPass2() = default;
    explicit LowPass2(const Config& config) { init(config); }

    void init(const Config& config);
    void init(float sample_rate_hz, float cutoff_hz) { init(Config{cutoff_hz, sample_rate_hz}); }
    // Sets the internal state as if `value` had been applied forever (no start-up transient).
    void reset(float value = 0.0f);
    float step(float input);
    float output() const { return y_; }
    bool passThrough() const { return pass_through_; }

    Config config;

private:
    float b0_ = 1.0f, b1_ = 0.0f, b2_ = 0.0f, a1_ = 0.0f, a2_ = 0.0f;
    float s1_ = 0.0f, s2_ = 0.0f;  // transposed direct form II state
    float y_ = 0.0f;
    bool pass_through_ = true;
};

// The same filter on each axis of a vector (gyro, accelerometer).
struct LowPass2Vec3 {
    LowPass2Vec3() = default;
    explicit LowPass2Vec3(const LowPass2::Config& config) { init(config); }

    void init(const LowPass2::Config& config);
    void init(float sample_rate_hz, float cutoff_hz) {
        init(LowPass2::Config{cutoff_hz, sample_rate_hz});
    }
    void reset(const Vec3& value = Vec3::Zero());
    Vec3 step(const Vec3& input);
    Vec3 output() const { return {axis[0].output(), axis[1].output(), axis[2].output()}; }

    LowPass2 axis[3];
};

}  // namespace ns
