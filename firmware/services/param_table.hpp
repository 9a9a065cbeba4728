#pragma once
// The CRTP parameter TOC: the flight stack's table (firmware/params.hpp, FlightParams) followed by
// the services' own (service_params.hpp). Ids are positions in that order, which is also the
// order the TOC CRC chains them in, with group start/stop markers as the stock firmware's
// linker-section table has them (param_logic.c). Values travel as raw little-endian bytes of the
// declared CRTP type: float → float, uint8/bool → uint8, int32 → int32.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/crtp/param.hpp"
#include "firmware/services/service_params.hpp"
#include "firmware/vehicle.hpp"

namespace ns::fw {

struct ParamEntry {
    const char* group = "";
    const char* name = "";
    std::uint8_t type = 0;  // CRTP type byte, read-only flag included
    bool service = false;   // false: FlightParams (paramAt(index)); true: serviceParamAt(index)
    std::size_t index = 0;
};

// RefusedInFlight: a change the vehicle allows on the ground only, or beyond the band it
// allows in flight (checkFlightWrite in firmware/params.hpp); lastRefusal() says which.
enum class ParamWriteResult : std::uint8_t {
    Ok,
    Unknown,
    ReadOnly,
    BadSize,
    Refused,
    RefusedInFlight
};

struct ParamRefusal {
    ParamStatus status = ParamStatus::Ok;
    float band_lo = 0.0f, band_hi = 0.0f;  // OutsideBand: the allowed range
};

class ParamTable {
public:
    ParamTable(Vehicle& vehicle, ServiceParams& service);

    std::size_t count() const { return paramCount() + serviceParamCount(); }
    bool valid(std::uint16_t id) const { return id < count(); }
    ParamEntry entry(std::uint16_t id) const;
    // -1 if there is no such group.name.
    int find(std::string_view group, std::string_view name) const;
    std::uint32_t crc() const { return crc_; }

    crtp::ParamValue read(std::uint16_t id) const;
    crtp::ParamValue defaultValue(std::uint16_t id) const;
    // Raw bytes of exactly the declared size. Refused: out of the descriptor's range or not an
    // integer where one is needed; the value is then unchanged.
    ParamWriteResult write(std::uint16_t id, const crtp::ParamValue& value);
    const ParamRefusal& lastRefusal() const { return refusal_; }

    // The TOC CRC of any table in the firmware's chaining (exposed for tests and the log TOC).
    static std::uint32_t chainCrc(std::size_t count, const char* (*group)(std::size_t, void*),
                                  const char* (*name)(std::size_t, void*),
                                  std::uint8_t (*type)(std::size_t, void*), void* ctx);

private:
    Vehicle& vehicle_;
    ServiceParams& service_;
    std::uint32_t crc_ = 0;
    ParamRefusal refusal_{};
};

std::uint8_t crtpTypeOf(const ParamDescriptor& d);

}  // namespace ns::fw
