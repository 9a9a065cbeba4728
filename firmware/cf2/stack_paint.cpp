// Stack high-water mark by painting: the stack grows down from __stack_top, so the first word
// from the bottom that no longer holds the pattern is the deepest point reached.
#include <cstdint>

#include "firmware/cf2/board.hpp"

extern "C" std::uint32_t __stack_bottom[], __stack_top[];

namespace ns::cf2 {
namespace {
constexpr std::uint32_t kPaint = 0xC0FFEE55u;
}

void paintStack() {
    std::uint32_t* sp;
    asm volatile("mov %0, sp" : "=r"(sp));
    // Leave a margin below the current frame: this function's own frame is below sp already.
    for (std::uint32_t* p = __stack_bottom; p < sp - 16; ++p) {
        *p = kPaint;
    }
}

std::size_t stackUsedBytes() {
    const std::uint32_t* p = __stack_bottom;
    while (p < __stack_top && *p == kPaint) {
        ++p;
    }
    return static_cast<std::size_t>(__stack_top - p) * sizeof(std::uint32_t);
}

std::size_t stackSizeBytes() {
    return static_cast<std::size_t>(__stack_top - __stack_bottom) * sizeof(std::uint32_t);
}

}  // namespace ns::cf2
