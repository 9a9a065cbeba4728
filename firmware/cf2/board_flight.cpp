// Flight-image board: no debugger, no semihosting. Exit and faults park the CPU with the
// motors never re-enabled (the flight loop owns them; a real board would also cut the PWM here).
#include "firmware/cf2/board.hpp"

namespace ns::cf2 {

void boardInit() {}

void boardExit(int /*code*/) {
    for (;;) {
        asm volatile("wfi");
    }
}

void boardFault() {
    for (;;) {
        asm volatile("wfi");
    }
}

void write(const char* /*text*/) {}
void writeInt(long long /*value*/) {}
void writeFloat(float /*value*/) {}

}  // namespace ns::cf2
