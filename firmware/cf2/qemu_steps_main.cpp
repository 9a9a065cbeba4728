// QEMU image: replays the host-recorded inputs of the attitude step (prefilter, torque observer,
// attitude law, allocation) and the position step (third-order filters, force observer,
// position law, thrust and attitude) through the same code compiled for the Cortex-M4F, and the
// recorded CRTP packets through the decoders; every output must match the host's:
//   |target − host| ≤ kRelTol · max(|target|, |host|) + kFloorFraction · (largest |host| of that
//   physical quantity — torque, force, position, ... — over the run).
// The second term is the "small absolute floor", scaled per quantity: an output that passes
// through zero or is a difference of larger terms (the achieved torque B·u of four ~0.08 N motor
// thrusts, the torque observer's d̂ = z + K J ω) differs between the two builds by a few ulps of
// those terms — libm's sinf/cosf/expf are not bit-identical between glibc and newlib — which is
// far more than 1e-5 of a value near zero but far less than 1e-5 of the run's torques.
// Then it prints the instruction count per step as one JSON line. Exit code 0 = all matched.
#include <cstdint>

#include "cf2_vectors.inc"
#include "firmware/cf2/board.hpp"
#include "firmware/cf2/crtp_vectors.hpp"
#include "firmware/cf2/flight_steps.hpp"
#include "firmware/cf2/qemu_cycles.hpp"
#include "firmware/cf2/step_vectors.hpp"
#include "firmware/params.hpp"

namespace {

using namespace ns::cf2;
using namespace ns::cf2::vectors;
namespace rec = ns::cf2::vectors::recorded;

constexpr float kFloorFraction = 1e-5f;
constexpr int kMaxReports = 10;

struct Compare {
    const char* what;
    int mismatches = 0;
    float worst_rel = 0.0f;     // |Δ| / |host| (where |host| > floor)
    float worst_budget = 0.0f;  // |Δ| / allowed: ≤ 1 passes

    void row(int index, const float* got, const float* want, const float* scale, int n) {
        for (int i = 0; i < n; ++i) {
            const float floor = kFloorFraction * scale[i];
            if (!close(got[i], want[i], kRelTol, floor)) {
                if (mismatches < kMaxReports) {
                    write("MISMATCH ");
                    write(what);
                    write(" step ");
                    writeInt(index);
                    write(" value ");
                    writeInt(i);
                    write(": target ");
                    writeFloat(got[i]);
                    write(" host ");
                    writeFloat(want[i]);
                    write("\n");
                }
                ++mismatches;
            }
            const float d = got[i] > want[i] ? got[i] - want[i] : want[i] - got[i];
            const float m = want[i] < 0.0f ? -want[i] : want[i];
            if (m > floor && d / m > worst_rel) {
                worst_rel = d / m;
            }
            const float a = got[i] < 0.0f ? -got[i] : got[i];
            const float allowed = kRelTol * (a > m ? a : m) + floor;
            if (allowed > 0.0f && d / allowed > worst_budget) {
                worst_budget = d / allowed;
            } else if (allowed == 0.0f && d > 0.0f) {
                worst_budget = 1e9f;
            }
        }
    }
    void summary() const {
        write(what);
        write(": ");
        write(mismatches == 0 ? "match" : "MISMATCHES ");
        if (mismatches != 0) {
            writeInt(mismatches);
        }
        write(", worst relative difference ");
        writeFloat(worst_rel);
        write(", worst difference / tolerance ");
        writeFloat(worst_budget);
        write("\n");
    }
};

}  // namespace

int main() {
    QemuInstructions counter;
    counter.calibrate();
    const ns::fw::FlightParams params = ns::fw::defaultFlightParams();

    // Attitude step. The state evolves from the replayed inputs exactly as on the host, so a
    // difference in one step would also show in the following ones.
    static AttitudeStep attitude(attitudeStepConfig(params));
    attitude.reset(ns::Quat::Identity());
    Compare att{"attitude step"};
    std::uint32_t att_ticks = 0;
    for (int k = 0; k < rec::kAttitudeSteps; ++k) {
        const AttitudeStepInput in = unpackAttitudeInput(rec::kAttitudeInput[k]);
        const std::uint32_t t0 = counter.begin();
        const AttitudeStepOutput out = attitude.step(in);
        att_ticks += counter.ticksSince(t0);
        float got[kAttitudeOut];
        pack(out, got);
        att.row(k, got, rec::kAttitudeOutput[k], rec::kAttitudeScale, kAttitudeOut);
    }

    // Position step; the recording starts at rest at 1 m, as the host did.
    static PositionStep position(positionStepConfig(params));
    position.reset(ns::Vec3(0.0f, 0.0f, 1.0f));
    Compare pos{"position step"};
    std::uint32_t pos_ticks = 0;
    for (int k = 0; k < rec::kPositionSteps; ++k) {
        const PositionStepInput in = unpackPositionInput(rec::kPositionInput[k]);
        const std::uint32_t t0 = counter.begin();
        const PositionStepOutput out = position.step(in);
        pos_ticks += counter.ticksSince(t0);
        float got[kPositionOut];
        pack(out, got);
        pos.row(k, got, rec::kPositionOutput[k], rec::kPositionScale, kPositionOut);
    }

    // CRTP decoders: same verdict, same number of fields, same values.
    Compare crtp{"crtp decoders"};
    int crtp_count_mismatch = 0;
    for (int k = 0; k < rec::kCrtpCount; ++k) {
        const rec::CrtpVector& v = rec::kCrtp[k];
        ns::crtp::Packet p;
        p.header = v.header;
        p.size = v.size;
        for (int i = 0; i < 30; ++i) {
            p.data[static_cast<std::size_t>(i)] = v.data[i];
        }
        float got[kCrtpMaxValues];
        const int n = decodeToValues(static_cast<CrtpDecoder>(v.decoder), p, got);
        if (n != v.count) {
            if (crtp_count_mismatch < kMaxReports) {
                write("MISMATCH crtp vector ");
                writeInt(k);
                write(": field count ");
                writeInt(n);
                write(" host ");
                writeInt(v.count);
                write("\n");
            }
            ++crtp_count_mismatch;
            continue;
        }
        // Decoded fields are exact conversions: compare against their own magnitude only.
        float scale[kCrtpMaxValues] = {};
        crtp.row(k, got, v.values, scale, n);
    }
    crtp.mismatches += crtp_count_mismatch;

    att.summary();
    pos.summary();
    crtp.summary();
    write("compared ");
    writeInt(rec::kAttitudeSteps);
    write(" attitude steps, ");
    writeInt(rec::kPositionSteps);
    write(" position steps, ");
    writeInt(rec::kCrtpCount);
    write(" CRTP packets\n");

    write("{\"attitude_step_instr\": ");
    writeInt(counter.toInstructions(att_ticks, static_cast<std::uint32_t>(rec::kAttitudeSteps)));
    write(", \"position_step_instr\": ");
    writeInt(counter.toInstructions(pos_ticks, static_cast<std::uint32_t>(rec::kPositionSteps)));
    write(", \"instr_per_systick\": ");
    writeFloat(counter.instructionsPerTick());
    write(", \"stack_used_bytes\": ");
    writeInt(static_cast<long long>(stackUsedBytes()));
    write("}\n");

    const bool ok = att.mismatches == 0 && pos.mismatches == 0 && crtp.mismatches == 0;
    write(ok ? "PASS\n" : "FAILED\n");
    return ok ? 0 : 1;
}
