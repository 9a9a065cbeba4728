// Vector table and reset handler for the STM32F405 (Cortex-M4F).
//
// The reset handler is naked assembly up to the point where the FPU is on: with
// -mfloat-abi=hard the compiler may use s/d registers in any function (even to move structs), and
// an FP instruction with CP10/CP11 disabled is a UsageFault. After that, plain C++ copies .data,
// zeroes .bss, runs the static constructors and calls main(); its result goes to boardExit().
#include <cstdint>

#include "firmware/cf2/board.hpp"

extern "C" {
// Linker script symbols.
extern std::uint32_t __data_start[], __data_end[], __data_load[];
extern std::uint32_t __bss_start[], __bss_end[];
extern std::uint32_t __stack_top[];
using InitFn = void (*)();
extern InitFn __preinit_array_start[], __preinit_array_end[];
extern InitFn __init_array_start[], __init_array_end[];

// C++ forbids calling main; this names the same symbol.
int ns_cf2_main() __asm__("main");
[[noreturn]] void Reset_Handler();
[[noreturn]] void ns_cf2_start();
void ns_cf2_default_handler();
}

extern "C" __attribute__((naked, noreturn)) void Reset_Handler() {
    asm volatile(
        // CPACR |= CP10, CP11 full access (bits 20..23).
        "ldr r0, =0xE000ED88\n"
        "ldr r1, [r0]\n"
        "orr r1, r1, #0x00F00000\n"
        "str r1, [r0]\n"
        "dsb\n"
        "isb\n"
        // The vector table already loaded SP; set it again in case a debugger jumped here.
        "ldr r0, =__stack_top\n"
        "mov sp, r0\n"
        "b ns_cf2_start\n"
        ".ltorg\n");
}

extern "C" [[noreturn]] void ns_cf2_start() {
    for (std::uint32_t *src = __data_load, *dst = __data_start; dst < __data_end;) {
        *dst++ = *src++;
    }
    for (std::uint32_t* dst = __bss_start; dst < __bss_end;) {
        *dst++ = 0u;
    }
    ns::cf2::paintStack();
    for (InitFn* f = __preinit_array_start; f < __preinit_array_end; ++f) {
        (*f)();
    }
    ns::cf2::boardInit();
    for (InitFn* f = __init_array_start; f < __init_array_end; ++f) {
        (*f)();
    }
    ns::cf2::boardExit(ns_cf2_main());
}

// Faults and unexpected interrupts: report (when the board can) and stop with a failure code.
extern "C" void ns_cf2_default_handler() {
    ns::cf2::boardFault();
}

extern "C" void NMI_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));
extern "C" void HardFault_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));
extern "C" void MemManage_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));
extern "C" void BusFault_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));
extern "C" void UsageFault_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));
extern "C" void SVC_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));
extern "C" void DebugMon_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));
extern "C" void PendSV_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));
extern "C" void SysTick_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));
extern "C" void IRQ_Handler() __attribute__((weak, alias("ns_cf2_default_handler")));

namespace {

using Vector = void (*)();
// 16 system exceptions + 82 STM32F405 interrupts. The first word is the initial stack pointer.
constexpr int kIrqCount = 82;

struct VectorTable {
    const void* initial_sp;
    Vector system[15];
    Vector irq[kIrqCount];
};

constexpr VectorTable makeTable() {
    VectorTable t{__stack_top,
                  {Reset_Handler, NMI_Handler, HardFault_Handler, MemManage_Handler,
                   BusFault_Handler, UsageFault_Handler, nullptr, nullptr, nullptr, nullptr,
                   SVC_Handler, DebugMon_Handler, nullptr, PendSV_Handler, SysTick_Handler},
                  {}};
    for (Vector& v : t.irq) {
        v = IRQ_Handler;
    }
    return t;
}

}  // namespace

__attribute__((section(".isr_vector"), used)) const VectorTable g_vectors = makeTable();
