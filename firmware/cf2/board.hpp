#pragma once
// What the startup code needs from the image it is linked into. Two implementations:
// board_semihost.cpp (QEMU test images: console and exit code over semihosting) and
// board_flight.cpp (the flight image: no debugger attached, so nothing may trap to one).
#include <cstddef>
#include <cstdint>

namespace ns::cf2 {

void boardInit();
[[noreturn]] void boardExit(int code);
[[noreturn]] void boardFault();

// Console output (semihosting in test images; discarded in the flight image).
void write(const char* text);
void writeInt(long long value);
// Shortest form that round-trips is not needed here: 9 significant digits, exponent notation.
void writeFloat(float value);

// Stack painting: the startup code fills the unused main stack with a pattern, so a test can
// measure the deepest point the stack reached (a runtime check of the static stack report).
void paintStack();
std::size_t stackUsedBytes();
std::size_t stackSizeBytes();

}  // namespace ns::cf2
