#pragma once
// The entry types of the vehicle's parameter and log descriptions (core/catalog/catalog.hpp).
// Plain aggregates of literals, so the generated tables are constexpr and cost no RAM.
#include <cstdint>

namespace ns::catalog {

// The value type as the flight stack stores it. Bool travels as uint8 0/1 on the wire.
enum class ValueType : std::uint8_t { Float, Uint8, Bool, Int32 };

// What a link may change while the vehicle flies (docs/protocol.md, "Parameters in flight").
enum class InFlight : std::uint8_t {
    Free,        // anything within [min, max]
    Banded,      // within [band_lo, band_hi] × the running controller's preset value
    GroundOnly,  // not at all
};

struct ParamSpec {
    const char* group;
    const char* name;
    ValueType type;
    const char* unit;
    float min;
    float max;
    float default_value;  // the value in the flight stack's defaults (the nanoswarm preset)
    bool read_only;
    InFlight in_flight;
    float band_lo;  // Banded: factors of the preset value; 1 otherwise
    float band_hi;
    const char* description;
};

struct LogVarSpec {
    const char* group;
    const char* name;
    ValueType type;
    const char* unit;
    const char* description;
};

}  // namespace ns::catalog
