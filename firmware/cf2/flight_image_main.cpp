// The flight image: fw::Vehicle and its CRTP stack (fw::CrtpRouter with every port service) on
// the Crazyflie's 1 kHz loop.
//
// The board drivers (BMI088 over SPI, motor PWM timers, the nRF51 radio link over UART, battery
// ADC) are not part of this tree. Mailboxes in RAM stand in for them — on a board, the drivers'
// interrupt handlers fill and drain them — so the structure and everything that gets linked is
// the flight stack as it would fly. This image is what the size and stack report measures; it is
// built, not run.
#include <array>
#include <cstdint>

#include "core/crtp/packet.hpp"
#include "firmware/crtp_router.hpp"
#include "firmware/hal.hpp"
#include "firmware/vehicle.hpp"

namespace {

constexpr std::uint32_t kCoreClock_Hz = 168000000u;
constexpr std::uint32_t kTickRate_Hz = 1000u;
constexpr std::size_t kRxSlots = 8;
constexpr std::size_t kTxSlots = 8;

// Board mailboxes (filled and drained by drivers on a real board).
struct Mailboxes {
    volatile std::uint32_t tick_pending = 0;  // SysTick, 1 kHz
    ns::ImuSample imu;
    volatile std::uint32_t rx_count = 0;  // uplink packets pending in `rx`
    std::array<ns::crtp::Packet, kRxSlots> rx{};
    std::array<bool, kRxSlots> rx_broadcast{};
    volatile std::uint32_t tx_count = 0;  // downlink packets for the radio
    std::array<ns::crtp::Packet, kTxSlots> tx{};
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
    void onEvent(ns::fw::VehicleEvent event) override;
    float motor_max_N = 0.14f;
};

Cf2Hal g_hal;
ns::fw::Vehicle g_vehicle(g_hal);
ns::fw::CrtpRouter g_router(g_vehicle);

void Cf2Hal::onEvent(ns::fw::VehicleEvent event) {
    g_router.onVehicleEvent(event);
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
        // The router's order: uplink packets, its own tick, then the vehicle's.
        const std::uint32_t n = g_board.rx_count;
        for (std::uint32_t i = 0; i < n && i < kRxSlots; ++i) {
            g_router.handle(g_board.rx[i], g_board.rx_broadcast[i]);
        }
        if (n != 0u) {
            g_router.onLinkActivity();
        }
        g_board.rx_count = 0u;
        g_router.tick();
        g_vehicle.tick(g_board.imu);
        std::uint32_t t = g_board.tx_count;
        while (t < kTxSlots && g_router.popOutbound(g_board.tx[t])) {
            ++t;
        }
        g_board.tx_count = t;
    }
}
