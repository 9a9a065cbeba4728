// Port 3 (legacy RPYT) and port 7 (generic setpoints, meta, nanoswarm packed setpoints) decoders.
#include <cmath>

#include "core/crtp/packed_setpoint.hpp"
#include "core/crtp/setpoint.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "fuzz_common.hpp"

using namespace ns::crtp;
using namespace ns::crtp::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    Packet r = packetFor(Port::Setpoint, data, size);
    if (const auto d = decodeRpyt(r); accepted(d, r)) {
        require(std::isfinite(d->roll) && std::isfinite(d->pitch) && std::isfinite(d->yaw));
        require(samePayload(encodeRpyt(*d), r));
    }

    const Packet p = packetFor(Port::SetpointGeneric, data, size);
    const auto type = genericSetpointType(p);
    (void)accepted(decodeStopSetpoint(p), p);
    if (const auto d = decodeVelocityWorld(p); accepted(d, p)) {
        const bool legacy = *type == GenericType::VelocityWorldLegacy;
        require(samePayload(encodeVelocityWorld(*d, legacy), p));
    }
    if (const auto d = decodeZDistance(p); accepted(d, p)) {
        require(samePayload(encodeZDistance(*d, *type == GenericType::ZDistanceLegacy), p));
    }
    if (const auto d = decodeHover(p); accepted(d, p)) {
        require(samePayload(encodeHover(*d, *type == GenericType::HoverLegacy), p));
    }
    if (const auto d = decodeAltHold(p); accepted(d, p)) {
        require(samePayload(encodeAltHold(*d), p));
    }
    if (const auto d = decodePositionSetpoint(p); accepted(d, p)) {
        require(samePayload(encodePositionSetpoint(*d), p));
    }
    if (const auto d = decodeCppmEmu(p); accepted(d, p)) {
        require(d->num_aux <= kCppmMaxAux);
        // The reserved upper nibble of the aux header is not kept.
        require(encodeCppmEmu(*d)->size == p.size);
    }
    if (const auto d = decodeFullState(p); accepted(d, p)) {
        // Everything decoded fits the wire again, quaternion included.
        const auto again = encodeFullState(*d);
        require(again.has_value());
        require(decodeFullState(*again).ok());
    }
    (void)accepted(decodeManualSetpoint(p), p);
    if (const auto d = decodePackedSetpoints(p); accepted(d, p)) {
        require(d->count >= 1 && d->count <= kMaxPackedSetpoints);
        for (std::size_t i = 0; i < d->count; ++i) {
            require(packedSetpointFits(d->items[i]));
        }
        const auto again =
            encodePackedSetpoints(std::span<const PackedSetpoint>(d->items.data(), d->count));
        require(again.has_value() && samePayload(*again, p));
    }
    if (const auto d = decodeNotifySetpointStop(p); accepted(d, p)) {
        require(samePayload(encodeNotifySetpointStop(*d), p));
    }
    return 0;
}
