#pragma once
// The CRTP decoders the vehicle runs on received packets, behind one entry point that flattens
// each decoder's verdict and fields into floats. The host recorder (tests/cf2) feeds it encoded
// and corrupted packets and records the result; the QEMU image decodes the same bytes and must
// get the same verdict and fields.
#include <cstdint>

#include "core/crtp/packet.hpp"

namespace ns::cf2::vectors {

enum class CrtpDecoder : std::uint8_t {
    Rpyt,
    Stop,
    VelocityWorld,
    ZDistance,
    Hover,
    FullState,
    Position,
    Manual,
    ExtPosition,
    ExtPose,
    PackedPositions,
    PackedPoses,
    HlTakeoff2,
    HlLand2,
    HlGoTo2,
    ParamWrite,
    Count,
};

inline constexpr int kCrtpMaxValues = 20;

// values[0] = the DecodeError code, then the decoded fields (integers as floats, exact below
// 2^24); returns how many values were written. Fields are written only when decoding succeeded.
int decodeToValues(CrtpDecoder decoder, const crtp::Packet& packet, float* values);

}  // namespace ns::cf2::vectors
