// Port 8 (high-level commander) decoders.
#include "core/crtp/hl_commander.hpp"
#include "fuzz_common.hpp"

using namespace ns::crtp;
using namespace ns::crtp::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const Packet p = packetFor(Port::SetpointHl, data, size);
    (void)hlCommandOf(p);
    (void)hlGroupMaskOf(p);
    if (const auto d = decodeHlSetGroupMask(p); accepted(d, p)) {
        require(samePayload(encodeHlSetGroupMask(*d), p));
    }
    if (const auto d = decodeHlStop(p); accepted(d, p)) {
        require(samePayload(encodeHlStop(*d), p));
    }
    if (const auto d = decodeHlTakeoff(p); accepted(d, p)) {
        require(samePayload(encodeHlTakeoff(*d), p));
    }
    if (const auto d = decodeHlLand(p); accepted(d, p)) {
        require(samePayload(encodeHlLand(*d), p));
    }
    if (const auto d = decodeHlTakeoff2(p); accepted(d, p)) {
        require(encodeHlTakeoff2(*d).size == p.size);
    }
    if (const auto d = decodeHlLand2(p); accepted(d, p)) {
        require(encodeHlLand2(*d).size == p.size);
    }
    (void)accepted(decodeHlTakeoffWithVelocity(p), p);
    (void)accepted(decodeHlLandWithVelocity(p), p);
    if (const auto d = decodeHlGoTo(p); accepted(d, p)) {
        require(d->duration_s >= 0.0f);
        require(decodeHlGoTo(encodeHlGoTo(*d)).ok());
    }
    if (const auto d = decodeHlGoTo2(p); accepted(d, p)) {
        require(decodeHlGoTo2(encodeHlGoTo2(*d)).ok());
    }
    (void)accepted(decodeHlSpiral(p), p);
    if (const auto d = decodeHlStartTrajectory(p); accepted(d, p)) {
        require(d->time_scale > 0.0f);
    }
    (void)accepted(decodeHlStartTrajectory2(p), p);
    if (const auto d = decodeHlDefineTrajectory(p); accepted(d, p)) {
        require(samePayload(encodeHlDefineTrajectory(*d), p));
    }
    if (const auto d = decodeHlReply(p); accepted(d, p)) {
        require(decodeHlReply(encodeHlReply(p, d->result))->command == d->command);
    }
    return 0;
}
