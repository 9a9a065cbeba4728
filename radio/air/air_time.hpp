#pragma once
// nRF24L01+ Enhanced ShockBurst timing, so link budgets computed against the emulated dongle mean
// something. Frame = preamble 1 byte + address 5 bytes + packet control field 9 bits (6-bit length,
// 2-bit PID, no-ack flag) + payload + CRC 2 bytes (nRF24L01+ product spec. 7.3; Crazyflie uses a
// 5-byte address and CRC-16, docs/crtp.md, docs/protocol.md). Every radio state change (standby ->
// TX, TX -> RX, RX -> TX) costs the 130 us PLL settling time (spec. Tstby2a). ARD is measured from
// the end of a transmission to the start of the retransmission (spec. 7.4.2).
#include <chrono>
#include <cstddef>
#include <cstdint>

#include "radio/air/radio_types.hpp"

namespace ns::radio::airtime {

using Nanos = std::chrono::nanoseconds;

inline constexpr int kPreambleBits = 8;
inline constexpr int kAddressBits = 40;
inline constexpr int kControlFieldBits = 9;
inline constexpr int kCrcBits = 16;
inline constexpr int kOverheadBits = kPreambleBits + kAddressBits + kControlFieldBits + kCrcBits;
inline constexpr Nanos kSettle{130'000};

constexpr Nanos bitTime(DataRate rate) {
    switch (rate) {
        case DataRate::k250K:
            return Nanos{4000};
        case DataRate::k1M:
            return Nanos{1000};
        case DataRate::k2M:
            return Nanos{500};
    }
    return Nanos{500};
}

constexpr int frameBits(std::size_t payload_bytes) {
    return kOverheadBits + 8 * static_cast<int>(payload_bytes);
}

// One packet on air, first preamble bit to last CRC bit.
constexpr Nanos frameTime(DataRate rate, std::size_t payload_bytes) {
    return bitTime(rate) * frameBits(payload_bytes);
}

// The ARD the Crazyradio programs for a SET_RADIO_ARD byte. Byte mode uses the dongle firmware's
// table of ack payload length per 250 us step (crazyradio-firmware radio.c `ardStep`).
Nanos ardWait(uint8_t ard, DataRate rate);

// Can an ack with this payload reach the PTX before its ARD expires? (turnaround + ack frame)
constexpr bool ackFitsArd(DataRate rate, std::size_t ack_bytes, Nanos ard_wait) {
    return kSettle + frameTime(rate, ack_bytes) <= ard_wait;
}

// Acked transfer that succeeded after `retries` retransmissions: settle, the failed attempts each
// followed by the ARD wait, the good attempt, turnaround, the ack frame.
constexpr Nanos ackedExchange(DataRate rate, std::size_t up_bytes, std::size_t ack_bytes,
                              unsigned retries, Nanos ard_wait) {
    const Nanos up = frameTime(rate, up_bytes);
    return kSettle + static_cast<int>(retries) * (up + ard_wait) + up + kSettle +
           frameTime(rate, ack_bytes);
}

// Acked transfer that never got its ack: 1 + arc attempts, each followed by the full ARD wait.
constexpr Nanos failedExchange(DataRate rate, std::size_t up_bytes, unsigned arc, Nanos ard_wait) {
    return kSettle + static_cast<int>(arc + 1) * (frameTime(rate, up_bytes) + ard_wait);
}

// No-ack (broadcast) transmission of one packet.
constexpr Nanos noAckTransmission(DataRate rate, std::size_t bytes) {
    return kSettle + frameTime(rate, bytes);
}

}  // namespace ns::radio::airtime
