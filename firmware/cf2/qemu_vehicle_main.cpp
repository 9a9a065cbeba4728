// QEMU image: fw::Vehicle and its CRTP stack (fw::CrtpRouter) on the target, open loop on a
// synthetic vehicle at rest (level IMU). Everything arrives as CRTP packets, as over the radio:
// external poses at 100 Hz (port 6), arming (port 9), high-level take-off and landing (port 8),
// emergency stop (port 9). It checks what must hold whatever the dynamics: the ground
// calibration completes, the take-off is accepted, motor commands stay finite and within the
// motor limits, the services answer, and the emergency stop zeroes the motors. Prints the
// instruction count per tick (router + vehicle; mean and worst, all ticks and position ticks)
// and the measured stack depth. Exit code 0 = pass.
#include <array>
#include <cmath>
#include <cstdint>

#include "core/crtp/hl_commander.hpp"
#include "core/crtp/localization.hpp"
#include "core/crtp/supervisor.hpp"
#include "firmware/cf2/board.hpp"
#include "firmware/cf2/qemu_cycles.hpp"
#include "firmware/crtp_router.hpp"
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
ns::fw::CrtpRouter g_router(g_vehicle);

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
    ns::crtp::ExtPose pose;
    pose.x_m = 0.1f;
    pose.y_m = -0.2f;
    const ns::crtp::Packet pose_packet = ns::crtp::encodeExtPose(pose);
    ns::crtp::HlTakeoffLand2 takeoff;
    takeoff.height_m = 0.5f;
    takeoff.use_current_yaw = true;
    takeoff.duration_s = 2.0f;
    ns::crtp::HlTakeoffLand2 land = takeoff;
    land.height_m = 0.0f;
    std::uint32_t replies = 0;

    std::uint32_t ticks_all = 0, ticks_pos = 0, ticks_router = 0, ticks_handle = 0;
    std::uint32_t worst_all = 0, worst_pos = 0, worst_router = 0, n_all = 0, n_pos = 0;
    std::uint32_t n_handle = 0;
    bool took_off = false, finite = true, in_range = true;
    const int kTicks = 3000;
    for (int k = 1; k <= kTicks; ++k) {
        std::uint32_t t0 = counter.begin();
        if (k % 10 == 5) {
            g_router.handle(pose_packet);
            ticks_handle += counter.ticksSince(t0);
            ++n_handle;
        }
        if (k == 1400) {
            g_router.handle(ns::crtp::encodeSupervisorArm(true));
        }
        if (k == 1500) {
            g_router.handle(ns::crtp::encodeHlTakeoff2(takeoff));
        }
        if (k == 2500) {
            g_router.handle(ns::crtp::encodeHlLand2(land));
        }
        t0 = counter.begin();
        g_router.tick();
        const std::uint32_t dr = counter.ticksSince(t0);
        ticks_router += dr;
        worst_router = dr > worst_router ? dr : worst_router;
        t0 = counter.begin();
        g_vehicle.tick(imu);
        const std::uint32_t dt = counter.ticksSince(t0);
        ns::crtp::Packet reply;
        while (g_router.popOutbound(reply)) {
            ++replies;
        }
        if (k == 1600) {
            took_off = g_vehicle.state() == ns::FlightState::TakingOff ||
                       g_vehicle.state() == ns::FlightState::Flying;
        }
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
    check(took_off, "CRTP arm + high-level take-off: taking off 100 ms later");
    check(replies >= 3, "the services answered the commands");
    check(finite, "motor commands finite");
    check(in_range, "motor commands within [0, motor_max]");
    check(g_hal.writes >= static_cast<std::uint32_t>(kTicks / 2), "motors written at 500 Hz");
    g_router.handle(ns::crtp::encodeSupervisorEmergencyStop());
    g_router.tick();
    g_vehicle.tick(imu);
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
    write(", \"router_tick_instr_mean\": ");
    writeInt(counter.toInstructions(ticks_router, n_all));
    write(", \"router_tick_instr_max\": ");
    writeInt(counter.toInstructions(worst_router));
    write(", \"router_pose_packet_instr\": ");
    writeInt(counter.toInstructions(ticks_handle, n_handle));
    write(", \"stack_used_bytes\": ");
    writeInt(static_cast<long long>(ns::cf2::stackUsedBytes()));
    write(", \"vehicle_bytes\": ");
    writeInt(static_cast<long long>(sizeof(ns::fw::Vehicle)));
    write("}\n");
    write(g_failures == 0 ? "PASS\n" : "FAILED\n");
    return g_failures == 0 ? 0 : 1;
}
