// Test-image board: console and exit code through ARM semihosting. Under
// `qemu-system-arm -semihosting-config enable=on,target=native` SYS_EXIT_EXTENDED's code becomes
// QEMU's exit status, so ctest sees the image's verdict directly.
//
// The two semihosting calls are made here rather than through librdimon (--specs=rdimon.specs):
// its syscalls object initialises newlib's stdio (__sinit), which pulls in malloc, and no image
// may link an allocator. For the same reason nothing here uses printf; numbers are formatted by
// hand with 32-bit integers only (64-bit division and float→int64 would pull in soft-double
// helpers from libgcc).
#include <cstdint>

#include "firmware/cf2/board.hpp"

namespace ns::cf2 {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

std::uint32_t semihostCall(std::uint32_t op, const void* arg) {
    register std::uint32_t r0 asm("r0") = op;
    register const void* r1 asm("r1") = arg;
    asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

}  // namespace

void boardInit() {}

void boardExit(int code) {
    const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(code)};
    semihostCall(kSysExitExtended, block);
    for (;;) {
    }
}

void boardFault() {
    write("FAULT: hard fault or unexpected interrupt\n");
    boardExit(3);
}

void write(const char* text) {
    semihostCall(kSysWrite0, text);
}

void writeInt(long long value) {
    // Values printed here (counts, sizes, exponents) fit 32 bits; clamp rather than divide 64-bit.
    if (value > 2147483647ll) {
        value = 2147483647ll;
    } else if (value < -2147483647ll) {
        value = -2147483647ll;
    }
    const bool negative = value < 0;
    std::uint32_t u = static_cast<std::uint32_t>(negative ? -value : value);
    char buf[16];
    char* p = buf + sizeof buf;
    *--p = '\0';
    do {
        *--p = static_cast<char>('0' + u % 10u);
        u /= 10u;
    } while (u != 0u);
    if (negative) {
        *--p = '-';
    }
    write(p);
}

void writeFloat(float value) {
    if (value != value) {
        write("nan");
        return;
    }
    if (value < 0.0f) {
        write("-");
        value = -value;
    }
    if (value > 3.4e38f) {
        write("inf");
        return;
    }
    // Scale into [1, 10) by powers of ten: 7 significant digits, what a float holds.
    int exponent = 0;
    if (value != 0.0f) {
        while (value >= 10.0f) {
            value /= 10.0f;
            ++exponent;
        }
        while (value < 1.0f) {
            value *= 10.0f;
            --exponent;
        }
    }
    auto digits = static_cast<std::uint32_t>(value * 1e6f + 0.5f);
    if (digits >= 10000000u) {  // rounding carried into a new digit
        digits /= 10u;
        ++exponent;
    }
    char buf[12];
    buf[0] = static_cast<char>('0' + digits / 1000000u);
    buf[1] = '.';
    std::uint32_t rest = digits % 1000000u;
    for (int i = 7; i >= 2; --i) {
        buf[i] = static_cast<char>('0' + rest % 10u);
        rest /= 10u;
    }
    buf[8] = 'e';
    buf[9] = '\0';
    write(buf);
    writeInt(exponent);
}

}  // namespace ns::cf2
