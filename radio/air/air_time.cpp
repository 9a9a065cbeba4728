#include "radio/air/air_time.hpp"

namespace ns::radio::airtime {

Nanos ardWait(uint8_t ard, DataRate rate) {
    constexpr Nanos kStep{250'000};
    if ((ard & kArdBytesFlag) == 0) {
        return kStep * ((ard & 0x0F) + 1);
    }
    // Largest ack payload that fits each 250 us step, per data rate, as in the dongle firmware.
    static constexpr uint8_t k250K[] = {0, 0, 8, 16, 24, 32};
    static constexpr uint8_t k1M[] = {15, 32};
    static constexpr uint8_t k2M[] = {5, 32};
    const uint8_t* table = k2M;
    int n = 2;
    if (rate == DataRate::k250K) {
        table = k250K;
        n = 6;
    } else if (rate == DataRate::k1M) {
        table = k1M;
    }
    int bytes = ard & 0x7F;
    if (bytes > 32) {
        bytes = 32;
    }
    int step = 0;
    while (step < n - 1 && table[step] < bytes) {
        ++step;
    }
    return kStep * (step + 1);
}

}  // namespace ns::radio::airtime
