// QEMU image: fw::Vehicle's 1 kHz tick loop on the target, open loop on a synthetic vehicle at
// rest (level IMU, a pose every 10 ms). It runs the ground calibration, a take-off and a landing
// command sequence and checks what must hold whatever the dynamics: calibration completes,
// take-off is accepted, motor commands stay finite and within the motor limits, and the
// emergency stop zeroes them. Prints the instruction count per tick (mean and worst, all ticks
// and position ticks) and the measured stack depth. Exit code 0 = pass.
#include <array>
#include <cmath>
#include <cstdint>

#include "firmware/cf2/board.hpp"
#include "firmware/cf2/qemu_cycles.hpp"
#include "firmware/hal.hpp"
#include "firmware/vehicle.hpp"

namespace {

using ns::cf2::write;
using ns::cf2::writeInt;

class RecordingHal final : public ns::fw::Hal {
public:
    void setMotorThrusts(const std::array<float, 4>& thrust_N) override {
        last = thrust_N;
        ++writes;
    }
    void onEvent(ns::fw::VehicleEvent event) override {
        if (event == ns::fw::VehicleEvent::CalibrationDone) {
            calibrated = true;
        }
    }
    std::array<float, 4> last{};
    std::uint32_t writes = 0;
    bool calibrated = false;
};

RecordingHal g_hal;
ns::fw::Vehicle g_vehicle(g_hal);

int g_failures = 0;
void check(bool ok, const char* what) {
    if (!ok) {
        ++g_failures;
        write("FAIL: ");
        write(what);
        write("\n");
    }
}

}  // namespace

int main() {
    ns::cf2::QemuInstructions counter;
    counter.calibrate();

    const float motor_max = g_vehicle.params().allocation.motor_max_N;
    ns::ImuSample imu;
    imu.accel_m_s2 = ns::Vec3(0.0f, 0.0f, ns::kGravity_m_s2);
    ns::PoseMeasurement pose;
    pose.position_m = ns::Vec3(0.1f, -0.2f, 0.0f);

    std::uint32_t ticks_all = 0, ticks_pos = 0;
    std::uint32_t worst_all = 0, worst_pos = 0, n_all = 0, n_pos = 0;
    bool took_off = false, finite = true, in_range = true;
    const int kTicks = 3000;
    for (int k = 1; k <= kTicks; ++k) {
        if (k % 10 == 5) {
            g_vehicle.onExternalPose(pose);
        }
        if (k == 1500) {
            took_off = g_vehicle.takeoff();
        }
        if (k == 2500) {
            g_vehicle.land();
        }
        const std::uint32_t t0 = counter.begin();
        g_vehicle.tick(imu);
        const std::uint32_t dt = counter.ticksSince(t0);
        ticks_all += dt;
        ++n_all;
        worst_all = dt > worst_all ? dt : worst_all;
        if (k % ns::fw::Vehicle::kTicksPerPosition == 0) {
            ticks_pos += dt;
            ++n_pos;
            worst_pos = dt > worst_pos ? dt : worst_pos;
        }
        for (float m : g_hal.last) {
            finite = finite && std::isfinite(m);
            in_range = in_range && m >= 0.0f && m <= motor_max;
        }
    }
    check(g_hal.calibrated, "ground calibration completes at rest");
    check(took_off, "take-off accepted after calibration with a fresh pose");
    check(finite, "motor commands finite");
    check(in_range, "motor commands within [0, motor_max]");
    check(g_hal.writes >= static_cast<std::uint32_t>(kTicks / 2), "motors written at 500 Hz");
    g_vehicle.emergencyStop();
    check(g_hal.last[0] == 0.0f && g_hal.last[1] == 0.0f && g_hal.last[2] == 0.0f &&
              g_hal.last[3] == 0.0f,
          "emergency stop zeroes the motors");

    write("{\"vehicle_tick_instr_mean\": ");
    writeInt(counter.toInstructions(ticks_all, n_all));
    write(", \"vehicle_tick_instr_max\": ");
    writeInt(counter.toInstructions(worst_all));
    write(", \"vehicle_position_tick_instr_mean\": ");
    writeInt(counter.toInstructions(ticks_pos, n_pos));
    write(", \"vehicle_position_tick_instr_max\": ");
    writeInt(counter.toInstructions(worst_pos));
    write(", \"stack_used_bytes\": ");
    writeInt(static_cast<long long>(ns::cf2::stackUsedBytes()));
    write(", \"vehicle_bytes\": ");
    writeInt(static_cast<long long>(sizeof(ns::fw::Vehicle)));
    write("}\n");
    write(g_failures == 0 ? "PASS\n" : "FAILED\n");
    return g_failures == 0 ? 0 : 1;
}
