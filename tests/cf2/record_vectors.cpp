// Records the inputs and outputs of the flight stack's attitude and position steps and of the
// CRTP decoders on the host, for the QEMU image to replay on the Cortex-M4F.
//
//   cf2_record_vectors <out.inc>            write the tables (hex-float literals: exact)
//   cf2_record_vectors --check              fly the recording run and check it flew
//
// The steps run in closed loop with the host simulator (app/sim World: motor lag, drag,
// IMU noise and bias, mocap noise and latency): a hover at 1 m, then a position and yaw step.
// The CRTP vectors are encoded messages with random fields plus corrupted variants (truncated,
// extended, wrong channel, random bytes, NaN fields), so the decoders' error paths are compared
// as well as their values.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "app/sim/world.hpp"
#include "core/crtp/hl_commander.hpp"
#include "core/crtp/localization.hpp"
#include "core/crtp/param.hpp"
#include "core/crtp/setpoint.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "core/math/quaternion.hpp"
#include "firmware/cf2/crtp_vectors.hpp"
#include "firmware/cf2/flight_steps.hpp"
#include "firmware/cf2/step_vectors.hpp"
#include "firmware/params.hpp"

namespace {

using namespace ns;
using namespace ns::cf2;
using namespace ns::cf2::vectors;

constexpr int kTicks = 1200;  // 1.2 s at 1 kHz: 600 attitude and 120 position steps
constexpr double kStepTime_s = 0.1;
const Vec3 kStart_m(0.0f, 0.0f, 1.0f);
const Vec3 kTarget_m(0.3f, -0.2f, 1.2f);
constexpr float kTargetYaw_rad = 0.3f;

struct Recording {
    std::vector<std::array<float, kAttitudeIn>> att_in;
    std::vector<std::array<float, kAttitudeOut>> att_out;
    std::vector<std::array<float, kPositionIn>> pos_in;
    std::vector<std::array<float, kPositionOut>> pos_out;
    // Flight summary for --check.
    float start_distance_m = 0.0f;
    float final_distance_m = 0.0f;
    float max_tilt_deg = 0.0f;
    float final_yaw_rad = 0.0f;
    bool finite = true;
};

Recording flyRecordingRun() {
    Recording rec;
    const fw::FlightParams params = fw::defaultFlightParams();
    AttitudeStep attitude(attitudeStepConfig(params));
    PositionStep position(positionStepConfig(params));

    sim::World world(sim::WorldParams{}, 1);
    world.resetState(kStart_m.cast<double>(), sim::Quatd::Identity());
    const float hover_N = params.vehicle.mass_kg * kGravity_m_s2;
    world.resetMotors(hover_N / 4.0f);
    attitude.reset(Quat::Identity());
    position.reset(kStart_m);

    PositionStepOutput pos_out;
    pos_out.thrust_N = hover_N;
    std::array<float, 4> motors{};
    motors.fill(hover_N / 4.0f);
    Vec3 pose_m = kStart_m;
    rec.start_distance_m = (kTarget_m - kStart_m).norm();

    for (int k = 1; k <= kTicks; ++k) {
        const ImuSample imu = world.sampleImu();
        while (const std::optional<PoseMeasurement> pose = world.pollMocap()) {
            pose_m = pose->position_m;
        }
        const sim::TruthState truth = world.truth();
        const Quat q_bi = truth.q_bv.cast<float>();
        const bool stepped = world.time_s() >= kStepTime_s;

        if (k % 10 == 0) {
            PositionStepInput in;
            in.dt_s = 0.01f;
            in.setpoint_m = stepped ? kTarget_m : kStart_m;
            in.yaw_rad = stepped ? kTargetYaw_rad : 0.0f;
            in.position_m = pose_m;
            in.q_bi = q_bi;
            in.accel_body_m_s2 = imu.accel_m_s2;
            in.thrust_N = motors[0] + motors[1] + motors[2] + motors[3];
            in.integrate = true;
            pos_out = position.step(in);
            rec.pos_in.emplace_back();
            pack(in, rec.pos_in.back().data());
            rec.pos_out.emplace_back();
            pack(pos_out, rec.pos_out.back().data());
        }
        if (k % 2 == 0) {
            AttitudeStepInput in;
            in.dt_s = 0.002f;
            in.q_di = pos_out.q_di;
            in.q_bi = q_bi;
            in.omega_body_rad_s = imu.gyro_rad_s;
            in.thrust_N = pos_out.thrust_N;
            const AttitudeStepOutput out = attitude.step(in);
            motors = out.motor_thrust_N;
            rec.att_in.emplace_back();
            pack(in, rec.att_in.back().data());
            rec.att_out.emplace_back();
            pack(out, rec.att_out.back().data());
        }
        world.setMotorThrusts(motors);
        world.advance(0.001);

        const float tilt_deg = static_cast<float>(sim::tiltDeg(world.truth().q_bg));
        rec.max_tilt_deg = std::max(rec.max_tilt_deg, tilt_deg);
    }
    const sim::TruthState end = world.truth();
    rec.final_distance_m = (kTarget_m - end.position_v_m.cast<float>()).norm();
    rec.final_yaw_rad = quatToEuler(end.q_bv.cast<float>()).z();
    for (const auto& row : rec.att_out) {
        for (float v : row) {
            rec.finite = rec.finite && std::isfinite(v);
        }
    }
    for (const auto& row : rec.pos_out) {
        for (float v : row) {
            rec.finite = rec.finite && std::isfinite(v);
        }
    }
    return rec;
}

// --- CRTP vectors ------------------------------------------------------------------------------

struct CrtpRecord {
    CrtpDecoder decoder;
    crtp::Packet packet;
    std::vector<float> values;
};

class CrtpGenerator {
public:
    std::vector<CrtpRecord> records;

    void generate() {
        for (int i = 0; i < 6; ++i) {
            add(CrtpDecoder::Rpyt, crtp::encodeRpyt({f(90), f(90), f(180), u16()}));
            add(CrtpDecoder::Stop, crtp::encodeStopSetpoint());
            add(CrtpDecoder::VelocityWorld,
                crtp::encodeVelocityWorld({f(2), f(2), f(1), f(200)}, i % 2 == 0));
            add(CrtpDecoder::ZDistance,
                crtp::encodeZDistance({f(30), f(30), f(200), f(2) + 2.0f}, i % 2 == 0));
            add(CrtpDecoder::Hover,
                crtp::encodeHover({f(1), f(1), f(100), f(1) + 1.0f}, i % 2 == 0));
            crtp::FullState fs;
            for (int a = 0; a < 3; ++a) {
                fs.position_m[a] = f(5);
                fs.velocity_m_s[a] = f(2);
                fs.accel_m_s2[a] = f(5);
                fs.rate_rad_s[a] = f(3);
            }
            fs.attitude = crtp::fromQuat(randomQuat());
            add(CrtpDecoder::FullState, crtp::encodeFullState(fs));
            add(CrtpDecoder::Position,
                crtp::encodePositionSetpoint({f(5), f(5), f(2) + 2.0f, f(180)}));
            add(CrtpDecoder::Manual,
                crtp::encodeManualSetpoint({f(30), f(30), f(200), u16(), i % 2 == 1}));
            add(CrtpDecoder::ExtPosition, crtp::encodeExtPosition({f(5), f(5), f(3)}));
            const Quat q = randomQuat();
            add(CrtpDecoder::ExtPose, crtp::encodeExtPose({f(5), f(5), f(3), crtp::fromQuat(q)}));
            std::array<crtp::PackedPosition, 4> pp{};
            const std::size_t npp = 1 + i % 4;
            for (std::size_t j = 0; j < npp; ++j) {
                pp[j] = {static_cast<std::uint8_t>(rng_() & 0xFF), f(5), f(5), f(3)};
            }
            add(CrtpDecoder::PackedPositions, crtp::encodePackedPositions({pp.data(), npp}));
            std::array<crtp::PackedPose, 2> ps{};
            const std::size_t nps = 1 + i % 2;
            for (std::size_t j = 0; j < nps; ++j) {
                ps[j] = {static_cast<std::uint8_t>(rng_() & 0xFF), f(5), f(5), f(3),
                         crtp::fromQuat(randomQuat())};
            }
            add(CrtpDecoder::PackedPoses, crtp::encodePackedPoses({ps.data(), nps}));
            add(CrtpDecoder::HlTakeoff2,
                crtp::encodeHlTakeoff2({u8(), f(1) + 1.0f, f(3), i % 3 == 0, f(2) + 2.0f}));
            add(CrtpDecoder::HlLand2,
                crtp::encodeHlLand2({u8(), f(0.1f) + 0.1f, f(3), i % 3 == 1, f(2) + 2.0f}));
            add(CrtpDecoder::HlGoTo2, crtp::encodeHlGoTo2({u8(), i % 2 == 0, i % 3 == 0, f(3), f(3),
                                                           f(2), f(3), f(3) + 3.0f}));
            crtp::ParamValue v;
            const std::uint8_t n = static_cast<std::uint8_t>(1u << (rng_() % 3));
            v.size = n;
            for (std::uint8_t b = 0; b < n; ++b) {
                v.bytes[b] = static_cast<std::uint8_t>(rng_() & 0xFF);
            }
            add(CrtpDecoder::ParamWrite,
                crtp::encodeParamWrite(static_cast<std::uint16_t>(rng_() % 300), v));
        }
    }

private:
    float f(float range) { return std::uniform_real_distribution<float>(-range, range)(rng_); }
    std::uint16_t u16() { return static_cast<std::uint16_t>(rng_() & 0xFFFF); }
    std::uint8_t u8() { return static_cast<std::uint8_t>(rng_() & 0xFF); }
    Quat randomQuat() {
        Quat q(f(1), f(1), f(1), f(1));
        if (q.norm() < 0.1f) {
            q = Quat::Identity();
        }
        return q.normalized();
    }

    void record(CrtpDecoder d, const crtp::Packet& p) {
        CrtpRecord r{d, p, {}};
        r.values.resize(kCrtpMaxValues);
        const int n = decodeToValues(d, p, r.values.data());
        r.values.resize(static_cast<std::size_t>(n));
        records.push_back(r);
    }

    void add(CrtpDecoder d, const std::optional<crtp::Packet>& maybe) {
        if (!maybe) {
            return;
        }
        add(d, *maybe);
    }

    // The packet itself and a few corruptions of it.
    void add(CrtpDecoder d, const crtp::Packet& p) {
        record(d, p);
        crtp::Packet q = p;
        if (q.size > 0) {  // truncated
            --q.size;
            record(d, q);
        }
        q = p;
        if (q.size < crtp::kMaxPayload) {  // one byte too many
            q.data[q.size++] = u8();
            record(d, q);
        }
        q = p;
        q.header = static_cast<std::uint8_t>(q.header ^ 0x01u);  // wrong channel
        record(d, q);
        q = p;
        if (q.size >= 5) {  // a NaN where a float may sit
            const std::size_t at = 1 + rng_() % (q.size - 4u);
            const std::uint32_t nan = 0x7FC00000u;
            std::memcpy(&q.data[at], &nan, 4);
            record(d, q);
        }
        q = p;
        for (std::uint8_t i = 1; i < q.size; ++i) {  // random body, same type byte
            q.data[i] = u8();
        }
        record(d, q);
        q = p;
        q.size = static_cast<std::uint8_t>(crtp::kMaxPayload + 1 + rng_() % 8);  // corrupt size
        record(d, q);
    }

    std::mt19937 rng_{20240601u};
};

// --- output ------------------------------------------------------------------------------------

std::string hexFloat(float v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%af", static_cast<double>(v));
    return buf;
}

template <std::size_t N>
void writeTable(std::FILE* out, const char* name, const std::vector<std::array<float, N>>& rows) {
    std::fprintf(out, "inline constexpr float %s[%zu][%zu] = {\n", name, rows.size(), N);
    for (const auto& row : rows) {
        std::fprintf(out, "    {");
        for (std::size_t i = 0; i < N; ++i) {
            std::fprintf(out, "%s%s", i ? ", " : "", hexFloat(row[i]).c_str());
        }
        std::fprintf(out, "},\n");
    }
    std::fprintf(out, "};\n");
}

// Per output value: the largest magnitude of its physical quantity over the run (all torques,
// all forces, ...). The image's absolute floor is a small fraction of it, so a value that is zero
// up to rounding compares against the scale of the terms it is computed from.
template <std::size_t N>
void writeScale(std::FILE* out, const char* name, const std::vector<std::array<float, N>>& rows,
                const Quantity (&quantity)[N]) {
    std::array<float, 8> per_quantity{};
    for (const auto& row : rows) {
        for (std::size_t i = 0; i < N; ++i) {
            per_quantity[quantity[i]] = std::max(per_quantity[quantity[i]], std::fabs(row[i]));
        }
    }
    std::array<float, N> scale{};
    for (std::size_t i = 0; i < N; ++i) {
        scale[i] = per_quantity[quantity[i]];
    }
    std::fprintf(out, "inline constexpr float %s[%zu] = {", name, N);
    for (std::size_t i = 0; i < N; ++i) {
        std::fprintf(out, "%s%s", i ? ", " : "", hexFloat(scale[i]).c_str());
    }
    std::fprintf(out, "};\n");
}

bool writeInc(const char* path, const Recording& rec, const std::vector<CrtpRecord>& crtp) {
    std::FILE* out = std::fopen(path, "w");
    if (out == nullptr) {
        std::perror(path);
        return false;
    }
    std::fprintf(out,
                 "// Generated by tests/cf2/record_vectors from the host build; do not edit.\n"
                 "#pragma once\n#include <cstdint>\n\nnamespace ns::cf2::vectors::recorded {\n\n");
    std::fprintf(out, "inline constexpr int kAttitudeSteps = %zu;\n", rec.att_in.size());
    writeTable(out, "kAttitudeInput", rec.att_in);
    writeTable(out, "kAttitudeOutput", rec.att_out);
    writeScale(out, "kAttitudeScale", rec.att_out, kAttitudeOutQuantity);
    std::fprintf(out, "\ninline constexpr int kPositionSteps = %zu;\n", rec.pos_in.size());
    writeTable(out, "kPositionInput", rec.pos_in);
    writeTable(out, "kPositionOutput", rec.pos_out);
    writeScale(out, "kPositionScale", rec.pos_out, kPositionOutQuantity);

    std::fprintf(out,
                 "\nstruct CrtpVector {\n    std::uint8_t decoder;\n    std::uint8_t header;\n"
                 "    std::uint8_t size;\n    std::uint8_t data[30];\n    std::uint8_t count;\n"
                 "    float values[%d];\n};\n",
                 kCrtpMaxValues);
    std::fprintf(out, "inline constexpr int kCrtpCount = %zu;\n", crtp.size());
    std::fprintf(out, "inline constexpr CrtpVector kCrtp[%zu] = {\n", crtp.size());
    for (const CrtpRecord& r : crtp) {
        std::fprintf(out, "    {%u, 0x%02X, %u, {", static_cast<unsigned>(r.decoder),
                     r.packet.header, r.packet.size);
        for (std::size_t i = 0; i < crtp::kMaxPayload; ++i) {
            std::fprintf(out, "%s0x%02X", i ? ", " : "", r.packet.data[i]);
        }
        std::fprintf(out, "}, %zu, {", r.values.size());
        for (std::size_t i = 0; i < r.values.size(); ++i) {
            std::fprintf(out, "%s%s", i ? ", " : "", hexFloat(r.values[i]).c_str());
        }
        std::fprintf(out, "}},\n");
    }
    std::fprintf(out, "};\n\n}  // namespace ns::cf2::vectors::recorded\n");
    return std::fclose(out) == 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <out.inc> | --check\n", argv[0]);
        return 2;
    }
    const Recording rec = flyRecordingRun();
    std::printf(
        "recording run: %zu attitude / %zu position steps; distance to target %.3f m -> %.3f m, "
        "max tilt %.1f deg, final yaw %.3f rad\n",
        rec.att_in.size(), rec.pos_in.size(), static_cast<double>(rec.start_distance_m),
        static_cast<double>(rec.final_distance_m), static_cast<double>(rec.max_tilt_deg),
        static_cast<double>(rec.final_yaw_rad));

    if (std::strcmp(argv[1], "--check") == 0) {
        // The vectors are only worth comparing if the steps fly: the run must close most of the
        // distance to the target (eq. 18 with Λ = 5 takes ~1.3 s to reach 95 %), turn toward the
        // target yaw, stay upright and produce finite outputs.
        int failures = 0;
        auto check = [&](bool ok, const char* what) {
            if (!ok) {
                std::printf("FAIL: %s\n", what);
                ++failures;
            }
        };
        check(rec.finite, "every recorded output is finite");
        check(rec.final_distance_m < 0.5f * rec.start_distance_m,
              "more than half of the position step done after 1.1 s");
        check(
            rec.final_yaw_rad > 0.5f * kTargetYaw_rad && rec.final_yaw_rad < 1.5f * kTargetYaw_rad,
            "yaw turned toward the target");
        check(rec.max_tilt_deg < 45.0f, "tilt stays below 45 deg");
        std::printf(failures == 0 ? "PASS\n" : "FAILED\n");
        return failures == 0 ? 0 : 1;
    }

    CrtpGenerator gen;
    gen.generate();
    if (!rec.finite) {
        std::fprintf(stderr, "recording run produced non-finite outputs\n");
        return 1;
    }
    if (!writeInc(argv[1], rec, gen.records)) {
        return 1;
    }
    std::printf("wrote %s: %zu CRTP vectors\n", argv[1], gen.records.size());
    return 0;
}
