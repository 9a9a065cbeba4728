#pragma once
// SysTick as an instruction counter. QEMU emulates no DWT cycle counter; under
// `-icount shift=0` its virtual clock advances one nanosecond per instruction and SysTick counts
// that clock, so a SysTick difference is a deterministic instruction count (not M4 cycles: no
// wait states, pipeline or FPU latencies). On hardware the same code counts core cycles.
#include <cstdint>

namespace ns::cf2 {

class InstrCounter {
public:
    static void start() {
        csr() = 0u;
        rvr() = kMask;
        cvr() = 0u;    // any write clears the counter; it reloads to kMask
        csr() = 0x5u;  // ENABLE | CLKSOURCE (processor clock), no interrupt
    }
    static std::uint32_t now() { return cvr(); }
    // SysTick counts down and wraps at 24 bits: a region must stay below 2^24 ticks.
    static std::uint32_t elapsed(std::uint32_t from, std::uint32_t to) {
        return (from - to) & kMask;
    }

private:
    static constexpr std::uint32_t kMask = 0x00FFFFFFu;
    static volatile std::uint32_t& csr() {
        return *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
    }
    static volatile std::uint32_t& rvr() {
        return *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
    }
    static volatile std::uint32_t& cvr() {
        return *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);
    }
};

}  // namespace ns::cf2
