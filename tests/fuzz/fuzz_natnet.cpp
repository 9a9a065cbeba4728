// The station's NatNet decoder (app/station/natnet_protocol.*), for every stream version the
// client can be configured with. Input byte 0 picks the version, the rest is the datagram.
#include <cmath>
#include <cstdlib>

#include "app/station/natnet_protocol.hpp"
#include "fuzz_file_common.hpp"

using ns::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    if (size == 0) {
        return 0;
    }
    static constexpr ns::station::NatNetVersion kVersions[] = {{2, 9}, {3, 0}, {3, 1}, {4, 0},
                                                               {4, 1}, {4, 2}, {5, 0}};
    const ns::station::NatNetVersion v =
        kVersions[data[0] % (sizeof kVersions / sizeof kVersions[0])];
    const std::span<const uint8_t> datagram(data + 1, size - 1);
    const ns::station::NatNetDecoded d = ns::station::decodeNatNet(datagram, v);
    switch (d.kind) {
        case ns::station::NatNetDecoded::Kind::Malformed:
            require(!d.error.empty());  // a rejection always says why
            break;
        case ns::station::NatNetDecoded::Kind::Frame:
            require(datagram.size() >= ns::station::kNatNetHeaderBytes);
            // A body costs 38 bytes on the wire: more bodies than bytes means a read past the end.
            require(d.frame.bodies.size() * ns::station::kNatNetRigidBodyBytes <= datagram.size());
            for (const auto& b : d.frame.bodies) {
                (void)std::isfinite(b.position_m.x());
            }
            break;
        case ns::station::NatNetDecoded::Kind::ServerInfo:
            require(d.server.application.size() < ns::station::kNatNetMaxNameBytes);
            break;
        case ns::station::NatNetDecoded::Kind::ModelDef: {
            // Every name was read from the datagram: together they cannot outgrow it.
            std::size_t name_bytes = 0;
            for (const auto& b : d.body_names) {
                name_bytes += b.name.size();
            }
            require(name_bytes <= datagram.size());
            break;
        }
        case ns::station::NatNetDecoded::Kind::Other:
            break;
    }
    return 0;
}
