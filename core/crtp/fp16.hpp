#pragma once
// IEEE 754 binary16, the FP16 of log type 8 and param type 0x05. Conversions are exact IEEE ones
// (round to nearest even, subnormals, ±inf on overflow, NaN kept); the stock firmware's own
// converter flushes small values to zero and rounds half up, so a value it sends can differ from
// ours by one unit in the last place, never more.
#include <cstdint>

namespace ns::crtp {

uint16_t halfFromFloat(float value);
float floatFromHalf(uint16_t half);

}  // namespace ns::crtp
