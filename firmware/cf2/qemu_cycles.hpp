#pragma once
// Instruction counting for the QEMU images: SysTick ticks converted to instructions with a
// calibration loop of known length. Under `-icount shift=0` QEMU retires one instruction per
// virtual nanosecond while SysTick counts the 168 MHz core clock, so one tick is ≈ 5.95
// instructions; the image measures the ratio instead of assuming it.
#include <cstdint>

#include "firmware/cf2/instr_counter.hpp"

namespace ns::cf2 {

class QemuInstructions {
public:
    // Starts SysTick and measures instructions per tick on a loop of 2·n + 3 instructions.
    void calibrate(std::uint32_t n = 500000u) {
        InstrCounter::start();
        const std::uint32_t overhead = measureLoop(0u);
        const std::uint32_t ticks = measureLoop(n) - overhead;
        instr_per_tick_ = static_cast<float>(2u * n) / static_cast<float>(ticks);
        overhead_ticks_ = overhead;
    }
    float instructionsPerTick() const { return instr_per_tick_; }
    std::uint32_t begin() const { return InstrCounter::now(); }
    // Ticks since `from`, less the cost of the two counter reads.
    std::uint32_t ticksSince(std::uint32_t from) const {
        const std::uint32_t t = InstrCounter::elapsed(from, InstrCounter::now());
        return t > overhead_ticks_ ? t - overhead_ticks_ : 0u;
    }
    std::uint32_t toInstructions(std::uint32_t ticks, std::uint32_t count = 1u) const {
        return static_cast<std::uint32_t>(
            static_cast<float>(ticks) * instr_per_tick_ / static_cast<float>(count) + 0.5f);
    }

private:
    static std::uint32_t measureLoop(std::uint32_t n) {
        const std::uint32_t a = InstrCounter::now();
        asm volatile(
            "   movs r0, %0\n"
            "   cbz r0, 2f\n"
            "1: subs r0, r0, #1\n"
            "   bne 1b\n"
            "2:\n"
            :
            : "r"(n)
            : "r0", "cc");
        return InstrCounter::elapsed(a, InstrCounter::now());
    }

    float instr_per_tick_ = 1.0f;
    std::uint32_t overhead_ticks_ = 0u;
};

}  // namespace ns::cf2
