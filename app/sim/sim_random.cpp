#include "app/sim/sim_random.hpp"

#include <cmath>

namespace ns::sim {

std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream) {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

namespace {

// Ziggurat of 128 equal-area layers under f(x) = exp(−x²/2): x[0] is the base strip's virtual
// width V / f(R), x[1] = R the tail start, x[128] = 0.
constexpr int kLayers = 128;
constexpr double kTailStart = 3.442619855899;
constexpr double kLayerArea = 9.91256303526217e-3;

struct Ziggurat {
    double x[kLayers + 1];
    double ratio[kLayers];  // x[i+1] / x[i]: below this a point is inside the rectangle for sure
    Ziggurat() {
        auto f = [](double v) { return std::exp(-0.5 * v * v); };
        x[0] = kLayerArea / f(kTailStart);
        x[1] = kTailStart;
        for (int i = 2; i < kLayers; ++i) {
            x[i] = std::sqrt(-2.0 * std::log(kLayerArea / x[i - 1] + f(x[i - 1])));
        }
        x[kLayers] = 0.0;
        for (int i = 0; i < kLayers; ++i) {
            ratio[i] = x[i + 1] / x[i];
        }
    }
};

const Ziggurat& ziggurat() {
    static const Ziggurat z;
    return z;
}

}  // namespace

void SimRandom::reseed(std::uint64_t seed) {
    engine_.seed(seed);
}

double SimRandom::uniform01() {
    // 53 random mantissa bits, offset by half a step so neither 0 nor 1 occurs (log(0) below).
    const auto bits = static_cast<std::int64_t>(engine_() >> 11);
    return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
}

double SimRandom::uniform(double lo, double hi) {
    return lo + (hi - lo) * uniform01();
}

double SimRandom::tailSample(double sign) {
    // Marsaglia's exact sampler for the normal tail beyond R.
    double x = 0.0;
    double y = 0.0;
    do {
        x = -std::log(uniform01()) / kTailStart;
        y = -std::log(uniform01());
    } while (2.0 * y < x * x);
    return sign * (kTailStart + x);
}

double SimRandom::normal() {
    const Ziggurat& z = ziggurat();
    for (;;) {
        // One draw gives the layer (low 7 bits) and a signed uniform (top 53 bits).
        const std::uint64_t bits = engine_();
        const int i = static_cast<int>(bits & (kLayers - 1));
        const double u =
            (static_cast<double>(static_cast<std::int64_t>(bits >> 11)) + 0.5) * 0x1.0p-52 - 1.0;
        if (std::abs(u) < z.ratio[i]) {
            return u * z.x[i];
        }
        if (i == 0) {
            return tailSample(u < 0.0 ? -1.0 : 1.0);
        }
        // Wedge between layers i and i+1: accept under the curve.
        const double xx = u * z.x[i];
        const double f0 = std::exp(-0.5 * (z.x[i] * z.x[i] - xx * xx));
        const double f1 = std::exp(-0.5 * (z.x[i + 1] * z.x[i + 1] - xx * xx));
        if (f1 + uniform01() * (f0 - f1) < 1.0) {
            return xx;
        }
    }
}

}  // namespace ns::sim
