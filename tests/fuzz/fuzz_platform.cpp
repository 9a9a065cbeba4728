// Port 13 (platform) decoders.
#include "core/crtp/platform.hpp"
#include "fuzz_common.hpp"

using namespace ns::crtp;
using namespace ns::crtp::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const Packet p = packetFor(Port::Platform, data, size);
    for (VersionCommand c : {VersionCommand::GetProtocolVersion, VersionCommand::GetFirmwareVersion,
                             VersionCommand::GetDeviceTypeName}) {
        (void)accepted(decodeVersionRequest(p, c), p);
    }
    if (const auto d = decodeProtocolVersionReply(p); accepted(d, p)) {
        require(*d >= 0);
    }
    if (const auto d = decodeFirmwareVersionReply(p); accepted(d, p)) {
        require(decodeFirmwareVersionReply(encodeFirmwareVersionReply(d->view()))->view() ==
                d->view());
    }
    (void)accepted(decodeDeviceTypeNameReply(p), p);
    (void)accepted(decodePlatformArmRequest(p), p);
    (void)accepted(decodePlatformArmReply(p), p);
    (void)accepted(decodePlatformRecoverRequest(p), p);
    (void)accepted(decodePlatformRecoverReply(p), p);
    (void)accepted(decodeContinuousWave(p), p);
    if (const auto d = decodeAppChannel(p); accepted(d, p)) {
        require(samePayload(*encodeAppChannel(d->view(), true), p));
    }
    return 0;
}
