// Port 9 (supervisor) decoders.
#include "core/crtp/supervisor.hpp"
#include "fuzz_common.hpp"

using namespace ns::crtp;
using namespace ns::crtp::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const Packet p = packetFor(Port::Supervisor, data, size);
    if (const auto d = decodeSupervisorQuery(p); accepted(d, p)) {
        require(samePayload(encodeSupervisorQuery(*d), p));
    }
    if (const auto d = decodeSupervisorQueryReply(p); accepted(d, p)) {
        // Rebuild from a bitfield with the reported flag in place.
        const bool all = d->query == SupervisorQuery::StateBitfield;
        const auto bits = static_cast<uint16_t>(
            all ? d->value : d->value << (static_cast<uint8_t>(d->query) - 1));
        require(samePayload(encodeSupervisorQueryReply(d->query, bits), p));
    }
    (void)accepted(decodeSupervisorArm(p), p);
    (void)accepted(decodeSupervisorRecover(p), p);
    (void)accepted(decodeSupervisorEmergencyStop(p), p);
    (void)accepted(decodeSupervisorWatchdog(p), p);
    if (const auto d = decodeSupervisorCommandReply(p); accepted(d, p)) {
        require(encodeSupervisorCommandReply(*d).has_value());
    }
    return 0;
}
