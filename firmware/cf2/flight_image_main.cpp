// The flight image: fw::Vehicle on the Crazyflie's 1 kHz loop with its CRTP inputs.
//
// The board drivers (BMI088 over SPI, motor PWM timers, the nRF51 radio link over UART) are not
// part of this tree. Mailboxes in RAM stand in for them — on a board, the drivers' interrupt
// handlers fill them — so the structure and everything that gets linked is the flight stack as
// it would fly. This image is what the size and stack report measures; it is built, not run.
//
// Until firmware/services exists, the CRTP routing below covers what a flight needs: mocap poses
// (port 6), position setpoints (port 7), high-level take-off/land (port 8), emergency stops
// (ports 6 and 9) and parameter writes (port 2).
#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>

#include "core/crtp/hl_commander.hpp"
#include "core/crtp/localization.hpp"
#include "core/crtp/param.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "core/crtp/supervisor.hpp"
#include "firmware/hal.hpp"
#include "firmware/params.hpp"
#include "firmware/vehicle.hpp"

namespace {

constexpr std::uint32_t kCoreClock_Hz = 168000000u;
constexpr std::uint32_t kTickRate_Hz = 1000u;

// Board mailboxes (written by drivers on a real board).
struct Mailboxes {
    volatile std::uint32_t tick_pending = 0;  // SysTick, 1 kHz
    volatile std::uint32_t imu_seq = 0;
    ns::ImuSample imu;
    volatile std::uint32_t rx_count = 0;  // radio packets pending in `rx`
    std::array<ns::crtp::Packet, 4> rx{};
    volatile std::uint16_t pwm[4] = {0, 0, 0, 0};  // motor timer compare values
};
Mailboxes g_board;

class Cf2Hal final : public ns::fw::Hal {
public:
    void setMotorThrusts(const std::array<float, 4>& thrust_N) override {
        // Thrust → PWM through the motor map belongs to the board; linear in N here.
        for (int i = 0; i < 4; ++i) {
            const float r = thrust_N[i] / motor_max_N;
            const float c = r < 0.0f ? 0.0f : (r > 1.0f ? 1.0f : r);
            g_board.pwm[i] = static_cast<std::uint16_t>(c * 65535.0f);
        }
    }
    float motor_max_N = 0.14f;
};

Cf2Hal g_hal;
ns::fw::Vehicle g_vehicle(g_hal);

void onPose(float x, float y, float z, const ns::crtp::WireQuat* q) {
    ns::PoseMeasurement pose;
    pose.position_m = ns::Vec3(x, y, z);
    pose.has_attitude = q != nullptr;
    if (q != nullptr) {
        pose.attitude_mv = ns::crtp::toQuat(*q).normalized();
    }
    g_vehicle.onExternalPose(pose);
}

// This vehicle's id in packed pose broadcasts (low byte of the radio address).
constexpr std::uint8_t kPackedId = 0xE7;

void paramWrite(const ns::crtp::ParamWrite& w) {
    if (w.id >= ns::fw::paramCount()) {
        return;
    }
    const ns::fw::ParamDescriptor& d = ns::fw::paramAt(w.id);
    std::uint8_t type = ns::crtp::param_type::kFloat;
    switch (d.type) {
        case ns::fw::ParamType::Float:
            type = ns::crtp::param_type::kFloat;
            break;
        case ns::fw::ParamType::Uint8:
            type = ns::crtp::param_type::kUint8;
            break;
        case ns::fw::ParamType::Bool:
            type = ns::crtp::param_type::kUint8;
            break;
        case ns::fw::ParamType::Int32:
            type = ns::crtp::param_type::kInt32;
            break;
    }
    if (w.value.size != ns::crtp::paramValueSize(type)) {
        return;
    }
    const std::optional<float> v = ns::crtp::paramValueToFloat(type, w.value);
    if (!v) {
        return;
    }
    // "group.name" (stdio's snprintf would pull in the allocator).
    char name[48];
    std::size_t n = 0;
    for (const char* s : {d.group, ".", d.name}) {
        while (*s != '\0' && n + 1 < sizeof name) {
            name[n++] = *s++;
        }
    }
    name[n] = '\0';
    g_vehicle.setParam(name, *v);
}

void dispatch(const ns::crtp::Packet& p) {
    using namespace ns::crtp;
    switch (p.port()) {
        case Port::Localization:
            if (const auto m = decodeExtPose(p)) {
                onPose(m->x_m, m->y_m, m->z_m, &m->q);
            } else if (const auto m = decodeExtPosition(p)) {
                onPose(m->x_m, m->y_m, m->z_m, nullptr);
            } else if (const auto m = decodePackedPoses(p)) {
                for (std::uint8_t i = 0; i < m->count; ++i) {
                    const PackedPose& it = m->items[i];
                    if (it.id == kPackedId) {
                        onPose(it.x_m, it.y_m, it.z_m, &it.q);
                    }
                }
            } else if (decodeLocEmergencyStop(p)) {
                g_vehicle.emergencyStop();
            }
            break;
        case Port::SetpointGeneric:
            if (const auto m = decodePositionSetpoint(p)) {
                ns::Setpoint sp;
                sp.position_m = ns::Vec3(m->x_m, m->y_m, m->z_m);
                sp.yaw_rad = ns::degToRad(m->yaw_deg);
                g_vehicle.onSetpoint(sp);
            } else if (const auto m = decodeFullState(p)) {
                ns::Setpoint sp;
                sp.position_m = ns::Vec3(m->position_m[0], m->position_m[1], m->position_m[2]);
                sp.velocity_m_s =
                    ns::Vec3(m->velocity_m_s[0], m->velocity_m_s[1], m->velocity_m_s[2]);
                sp.accel_m_s2 = ns::Vec3(m->accel_m_s2[0], m->accel_m_s2[1], m->accel_m_s2[2]);
                sp.yaw_rate_rad_s = m->rate_rad_s[2];
                g_vehicle.onSetpoint(sp);
            } else if (decodeStopSetpoint(p)) {
                g_vehicle.land();
            }
            break;
        case Port::SetpointHl:
            if (decodeHlTakeoff2(p) || decodeHlTakeoff(p)) {
                g_vehicle.takeoff();
            } else if (decodeHlLand2(p) || decodeHlLand(p)) {
                g_vehicle.land();
            } else if (decodeHlStop(p)) {
                g_vehicle.emergencyStop();
            }
            break;
        case Port::Supervisor:
            if (p.channel() == static_cast<std::uint8_t>(SupervisorChannel::Command) &&
                p.size >= 1 &&
                p.data[0] == static_cast<std::uint8_t>(SupervisorCommand::EmergencyStop)) {
                g_vehicle.emergencyStop();
            }
            break;
        case Port::Param:
            if (const auto m = decodeParamWrite(p)) {
                paramWrite(*m);
            }
            break;
        default:
            break;
    }
}

}  // namespace

extern "C" void SysTick_Handler() {
    g_board.tick_pending = g_board.tick_pending + 1u;
}

int main() {
    g_hal.motor_max_N = g_vehicle.params().allocation.motor_max_N;
    // SysTick at 1 kHz from the core clock, with its interrupt.
    *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u) = kCoreClock_Hz / kTickRate_Hz - 1u;
    *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u) = 0u;
    *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u) = 0x7u;

    for (;;) {
        while (g_board.tick_pending == 0u) {
            asm volatile("wfi");
        }
        g_board.tick_pending = g_board.tick_pending - 1u;
        const std::uint32_t n = g_board.rx_count;
        for (std::uint32_t i = 0; i < n && i < g_board.rx.size(); ++i) {
            dispatch(g_board.rx[i]);
        }
        g_board.rx_count = 0u;
        g_vehicle.tick(g_board.imu);
    }
}
