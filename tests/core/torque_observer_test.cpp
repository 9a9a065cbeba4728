#include "core/control/torque_observer.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/control/attitude_controller.hpp"
#include "core/math/quaternion.hpp"

namespace ns {
namespace {

const Vec3 kJ(16.57e-6f, 16.66e-6f, 29.26e-6f);

// Rigid body J ω̇ = (Jω)×ω + τ + d integrated at 10 kHz; controller and observer at 500 Hz.
struct Body {
    Quat q = Quat::Identity();
    Vec3 w = Vec3::Zero();
    void advance(float dt, const Vec3& tau, const Vec3& d) {
        const int sub = 20;
        const float h = dt / sub;
        for (int i = 0; i < sub; ++i) {
            const Vec3 acc = (kJ.cwiseProduct(w).cross(w) + tau + d).cwiseQuotient(kJ);
            w += h * acc;
            q = integrateBodyRate(q, w, h);
        }
    }
};

TEST(TorqueObserver, ConvergesToConstantDisturbanceOpenLoop) {
    // Known spinning body (Coriolis active), arbitrary torque, constant disturbance.
    Body b;
    b.w = Vec3(2.0f, -1.0f, 3.0f);
    const Vec3 d(3e-6f, -2e-6f, 1e-6f);
    TorqueObserver obs;
    const float dt = 0.002f;
    Vec3 tau = Vec3::Zero();
    obs.step(dt, kJ, b.w, tau);
    for (int i = 0; i < 2000; ++i) {  // 4 s, 24 time constants
        tau = Vec3(1e-6f * std::sin(i * 0.01f), 0.5e-6f, -1e-6f * std::cos(i * 0.02f));
        b.advance(dt, tau, d);
        obs.step(dt, kJ, b.w, tau);
    }
    EXPECT_LT((obs.d_hat - d).norm(), 0.02f * d.norm());
}

TEST(TorqueObserver, FirstOrderResponseWithGainK) {
    Body b;
    const Vec3 d(0.0f, 0.0f, 2e-6f);
    TorqueObserver obs;
    const float dt = 0.002f;
    obs.step(dt, kJ, b.w, Vec3::Zero());
    const float k = obs.config.gain.z();
    const int n = static_cast<int>(1.0f / (k * dt));  // one time constant
    for (int i = 0; i < n; ++i) {
        b.advance(dt, Vec3::Zero(), d);
        obs.step(dt, kJ, b.w, Vec3::Zero());
    }
    EXPECT_NEAR(obs.d_hat.z() / d.z(), 1.0f - std::exp(-1.0f), 0.02f);
}

TEST(TorqueObserver, ClosedLoopCancelsDisturbance) {
    // The attitude law subtracts d̂: with the observer the steady attitude error vanishes.
    const AttitudeGains g;
    const Vec3 d(6e-5f, -5e-5f, 8e-5f);
    auto run = [&](bool enabled) {
        Body b;
        TorqueObserver obs;
        obs.config.enabled = enabled;
        const float dt = 0.002f;
        Vec3 tau = Vec3::Zero();
        for (int i = 0; i < 3000; ++i) {
            const Vec3 d_hat = obs.step(dt, kJ, b.w, tau);
            tau = attitudeTorque_Nm(g, kJ, Quat::Identity(), Vec3::Zero(), b.q, b.w, d_hat);
            b.advance(dt, tau, d);
        }
        return b.q.angularDistance(Quat::Identity());
    };
    const float err_without = run(false);
    const float err_with = run(true);
    EXPECT_GT(err_without, 0.05f);  // d/(J K_p) is several degrees
    EXPECT_LT(err_with, 0.01f * err_without);
}

TEST(TorqueObserver, GyroNoiseIsAttenuated) {
    // At rest with white gyro noise, d̂ stays small: the DOB form does not amplify noise by 1/dt.
    std::mt19937 rng(3);
    std::normal_distribution<float> n(0.0f, 0.01f);  // rad/s per sample
    TorqueObserver obs;
    float max_d = 0.0f;
    for (int i = 0; i < 5000; ++i) {
        const Vec3 w(n(rng), n(rng), n(rng));
        obs.step(0.002f, kJ, w, Vec3::Zero());
        if (i > 10) {
            max_d = std::max(max_d, obs.d_hat.norm());
        }
    }
    // Raw differencing gives J·σ·√2/dt ≈ 2e-4 N·m per sample; the estimate is far below.
    const float raw = kJ.z() * 0.01f * 1.414f / 0.002f;
    EXPECT_LT(max_d, 0.1f * raw);
}

TEST(TorqueObserver, ActuatorModelRemovesMotorLagFromEstimate) {
    // The plant applies the commanded torque through a 50 ms first-order lag. Without the model
    // the lag looks like a disturbance during a torque step; with a matching model it does not.
    auto peak = [](float model_tau) {
        Body b;
        TorqueObserver obs;
        obs.config.actuator_time_constant_s = model_tau;
        const float dt = 0.002f;
        Vec3 tau_act = Vec3::Zero();
        float peak_d = 0.0f;
        obs.step(dt, kJ, b.w, Vec3::Zero());
        for (int i = 0; i < 500; ++i) {
            const Vec3 cmd = (i / 100) % 2 ? Vec3(2e-5f, -1e-5f, 1e-5f) : Vec3::Zero();
            for (int s = 0; s < 20; ++s) {  // the motors lag the command by 50 ms
                tau_act += (dt / 20.0f / 0.05f) * (cmd - tau_act);
                b.advance(dt / 20.0f, tau_act, Vec3::Zero());
            }
            obs.step(dt, kJ, b.w, cmd);  // the command that acted over the interval
            peak_d = std::max(peak_d, obs.d_hat.norm());
        }
        return peak_d;
    };
    const float without = peak(0.0f);
    const float with = peak(0.05f);
    EXPECT_GT(without, 3e-6f);
    EXPECT_LT(with, 0.1f * without);
}

TEST(TorqueObserver, DisabledReturnsZero) {
    TorqueObserver obs;
    obs.config.enabled = false;
    EXPECT_EQ(obs.step(0.002f, kJ, Vec3(1, 2, 3), Vec3(1e-5f, 0, 0)), Vec3::Zero());
}

}  // namespace
}  // namespace ns
