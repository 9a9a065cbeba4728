#pragma once
// Deterministic random numbers for the simulator. std::normal_distribution's algorithm is
// implementation-defined, so noise would differ between standard libraries; this draws from
// std::mt19937_64 (whose sequence the standard fixes) and makes Gaussians itself with the
// ziggurat method (Marsaglia & Tsang 2000, 128 layers). Box-Muller needs log, sin and cos per
// pair, which made noise the largest cost of a world tick; the ziggurat mostly needs one draw.
#include <cstdint>
#include <random>

namespace ns::sim {

// splitmix64 finaliser: turns (seed, stream) into well-mixed independent engine seeds, so each
// noise source has its own stream and adding one source never shifts another's numbers.
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream);

class SimRandom {
public:
    explicit SimRandom(std::uint64_t seed = 0) : engine_(seed) {}
    void reseed(std::uint64_t seed);

    double uniform01();  // in the open interval (0, 1)
    double uniform(double lo, double hi);
    double normal();  // zero mean, unit variance
    double normal(double sigma) { return sigma * normal(); }
    bool bernoulli(double p) { return uniform01() < p; }

private:
    double tailSample(double sign);

    std::mt19937_64 engine_;
};

}  // namespace ns::sim
