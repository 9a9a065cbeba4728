#pragma once
// The vehicle-side safety property (docs/security.md: validation of state and commands), for the
// property tests of services_safety_test.cpp and for fuzzers of the stateful services:
//
//   after any sequence of uplink packets and ticks,
//   - the position estimate is finite and inside the flight volume (safety.*, grown by
//     safety.poseMargin, the distance up to which poses are still believed);
//   - can-fly is set only while the estimate is valid (Vehicle::estimateValid);
//   - the motor commands are finite.
//
// SafetyFuzzer makes random and adversarial packet sequences from a seed (std::mt19937): good
// poses of a vehicle wandering inside the volume, huge / non-finite / jumping poses, every kind
// of low-level setpoint with ordinary, huge and non-finite values, high-level commands.
#include <cmath>
#include <cstring>
#include <random>

#include "core/crtp/crtp.hpp"
#include "firmware/crtp_router.hpp"

namespace ns::fw::test {

inline bool finite3(const Vec3& v) {
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

// nullptr when the property holds, else what broke. A sequence that writes the volume itself
// (safety.*, on the ground) can leave a resting vehicle outside the new volume: pass
// volume_may_change = true, and an estimate outside it must then at least be flagged invalid.
inline const char* safetyViolation(CrtpRouter& router, bool volume_may_change = false) {
    Vehicle& v = router.vehicle();
    const Vec3 p = v.positionEstimate();
    if (!finite3(p)) {
        return "estimate not finite";
    }
    if (!v.insideVolume(p, v.params().safety.pose_margin_m + 1e-3f) &&
        (!volume_may_change || v.estimateValid())) {
        return "estimate outside the flight volume";
    }
    if (router.supervisor().canFly() && !v.estimateValid()) {
        return "can-fly with an invalid estimate";
    }
    for (float m : v.motorCommands()) {
        if (!std::isfinite(m)) {
            return "motor command not finite";
        }
    }
    return nullptr;
}

class SafetyFuzzer {
public:
    // param_writes: also random writes to random parameter ids (the flight volume among them);
    // check with safetyViolation(router, true) then.
    explicit SafetyFuzzer(std::uint32_t seed, bool param_writes = false)
        : rng_(seed), param_writes_(param_writes) {}

    // One tick's worth of uplink traffic (often nothing).
    void step(CrtpRouter& r) {
        ++t_;
        walk();
        // Now and then the mocap drops out for a while (only bad poses, if any, arrive).
        if (outage_ > 0) {
            --outage_;
        } else if (chance(1.0f / 1500.0f)) {
            outage_ = 100 + pick(700);
        }
        if (outage_ == 0 && t_ % 10 == 0 && chance(0.9f)) {
            goodPose(r);
        } else if (outage_ > 0 && chance(0.02f)) {
            badPose(r);
        }
        const float u = uniform(0.0f, 1.0f);
        if (u < 0.01f) {
            badPose(r);
        } else if (u < 0.05f) {
            setpoint(r);
        } else if (u < 0.056f) {
            highLevel(r);
        } else if (param_writes_ && u < 0.06f) {
            paramWrite(r);
        }
    }

private:
    bool chance(float p) { return uniform(0.0f, 1.0f) < p; }
    float uniform(float lo, float hi) {
        return std::uniform_real_distribution<float>(lo, hi)(rng_);
    }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

    // Ordinary, large, huge and non-finite values.
    float anyFloat() {
        switch (pick(8)) {
            case 0:
                return uniform(-1e6f, 1e6f);
            case 1:
                return (chance(0.5f) ? 1.0f : -1.0f) * uniform(1e30f, 3e38f);
            case 2:
                return std::numeric_limits<float>::quiet_NaN();
            case 3:
                return chance(0.5f) ? INFINITY : -INFINITY;
            default:
                return uniform(-3.0f, 3.0f);
        }
    }

    void walk() {
        // A vehicle carried around inside the volume (moved by hand, or flying).
        for (int i = 0; i < 3; ++i) {
            truth_[i] += uniform(-0.002f, 0.002f);
        }
        truth_.z() = std::fmin(std::fmax(truth_.z(), 0.0f), 2.0f);
        truth_.x() = std::fmin(std::fmax(truth_.x(), -2.0f), 2.0f);
        truth_.y() = std::fmin(std::fmax(truth_.y(), -2.0f), 2.0f);
    }

    void goodPose(CrtpRouter& r) {
        crtp::PackedPose item;
        item.id = r.ownId();
        item.x_m = truth_.x();
        item.y_m = truth_.y();
        item.z_m = truth_.z();
        item.q = crtp::fromQuat(Quat::Identity());
        r.handle(*crtp::encodePackedPoses(std::span<const crtp::PackedPose>(&item, 1)), true);
    }

    void badPose(CrtpRouter& r) {
        const int kind = pick(3);
        const Vec3 p = kind == 0   ? Vec3(anyFloat(), anyFloat(), anyFloat())
                       : kind == 1 ? Vec3(uniform(-9.0f, 9.0f), uniform(-9.0f, 9.0f),
                                          uniform(0.0f, 2.5f))  // a jump inside the volume
                                   : Vec3(1e37f, -3e38f, 2e38f);
        if (chance(0.5f)) {
            r.handle(crtp::encodeExtPosition({p.x(), p.y(), p.z()}));
        } else {
            crtp::ExtPose pose;
            pose.x_m = p.x();
            pose.y_m = p.y();
            pose.z_m = p.z();
            pose.q = {anyFloat(), anyFloat(), anyFloat(), anyFloat()};
            r.handle(crtp::encodeExtPose(pose));
        }
    }

    void setpoint(CrtpRouter& r) {
        switch (pick(9)) {
            case 0:
                r.handle(
                    crtp::encodePositionSetpoint({anyFloat(), anyFloat(), anyFloat(), anyFloat()}));
                return;
            case 1:
                r.handle(
                    crtp::encodeVelocityWorld({anyFloat(), anyFloat(), anyFloat(), anyFloat()}));
                return;
            case 2:
                r.handle(crtp::encodeHover({anyFloat(), anyFloat(), anyFloat(), anyFloat()}));
                return;
            case 3:
                r.handle(crtp::encodeZDistance({anyFloat(), anyFloat(), anyFloat(), anyFloat()}));
                return;
            case 4:
                r.handle(crtp::encodeRpyt(
                    {anyFloat(), anyFloat(), anyFloat(), static_cast<std::uint16_t>(pick(65536))}));
                return;
            case 5:
                r.handle(crtp::encodeAltHold({anyFloat(), anyFloat(), anyFloat(), anyFloat()}));
                return;
            case 6:
                r.handle(crtp::encodeStopSetpoint());
                return;
            case 7:
                r.handle(crtp::encodeNotifySetpointStop());
                return;
            default:
                // A plausible stream point: the vehicle may fly on it.
                r.handle(crtp::encodePositionSetpoint(
                    {uniform(-1.0f, 1.0f), uniform(-1.0f, 1.0f), uniform(0.0f, 1.5f), 0.0f}));
                return;
        }
    }

    void highLevel(CrtpRouter& r) {
        crtp::HlTakeoffLand2 t;
        t.height_m = chance(0.5f) ? uniform(0.2f, 1.5f) : anyFloat();
        t.duration_s = chance(0.5f) ? uniform(0.5f, 4.0f) : anyFloat();
        t.use_current_yaw = chance(0.5f);
        t.yaw_rad = anyFloat();
        crtp::HlGoTo g;
        g.relative = chance(0.5f);
        g.linear = chance(0.3f);
        g.x_m = anyFloat();
        g.y_m = anyFloat();
        g.z_m = anyFloat();
        g.yaw_rad = anyFloat();
        g.duration_s = anyFloat();
        switch (pick(4)) {
            case 0:
                r.handle(crtp::encodeHlTakeoff2(t));
                return;
            case 1:
                r.handle(crtp::encodeHlLand2(t));
                return;
            case 2:
                r.handle(crtp::encodeHlGoTo2(g));
                return;
            default:
                r.handle(crtp::encodeHlStop({0}));
                return;
        }
    }

    void paramWrite(CrtpRouter& r) {
        ParamTable& t = r.paramTable();
        const auto id = static_cast<std::uint16_t>(pick(static_cast<int>(t.count())));
        const std::uint8_t type = t.entry(id).type;
        const ParamEntry e = t.entry(id);
        if (std::strcmp(e.group, "stabilizer") == 0) {
            return;  // the e-stop latch would end the sequence
        }
        const float value = chance(0.5f) ? anyFloat() : uniform(-20.0f, 20.0f);
        if (const auto v = crtp::paramValueFromFloat(type, value)) {
            if (const auto p = crtp::encodeParamWrite(id, *v)) {
                r.handle(*p);
            }
        }
    }

    std::mt19937 rng_;
    bool param_writes_ = false;
    Vec3 truth_ = Vec3(0.0f, 0.0f, 0.02f);
    std::uint64_t t_ = 0;
    int outage_ = 0;
};

}  // namespace ns::fw::test
