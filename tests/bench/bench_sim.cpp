// Cost of one simulated second of a hovering vehicle: world (rigid body, motors, sensors,
// mocap, link) and the full flight stack in lockstep at 1 kHz. Not a test; the target
// is ≥ 500× real time on one core, i.e. ≤ 2 ms per simulated second.
#include <benchmark/benchmark.h>

#include "app/sim/scenario_harness.hpp"

namespace {

void flyOneSecond(benchmark::State& state, ns::fw::ControllerKind kind) {
    ns::fw::FlightParams flight = ns::fw::defaultFlightParams();
    ns::fw::applyControllerPreset(flight, kind);
    ns::sim::Harness h(ns::sim::WorldParams{}, flight, 1);
    h.run(1.0);
    h.vehicle().takeoff();
    h.run(4.0);  // climbed and settled
    for (auto _ : state) {
        h.run(1.0);
    }
    state.counters["realtime_x"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_SimulatedSecondNanoswarm(benchmark::State& s) {
    flyOneSecond(s, ns::fw::ControllerKind::Nanoswarm);
}
void BM_SimulatedSecondPaper(benchmark::State& s) {
    flyOneSecond(s, ns::fw::ControllerKind::Paper);
}
void BM_SimulatedSecondEulerPid(benchmark::State& s) {
    flyOneSecond(s, ns::fw::ControllerKind::EulerPid);
}

}  // namespace

BENCHMARK(BM_SimulatedSecondNanoswarm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulatedSecondPaper)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulatedSecondEulerPid)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
