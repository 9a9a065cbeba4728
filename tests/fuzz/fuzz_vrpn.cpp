// The station's VRPN stream decoder (app/station/vrpn_protocol.*): the input is what a server
// sends on the TCP connection (cookie, then messages), fed in pieces whose sizes the first byte
// picks, as TCP may cut them anywhere.
#include <cmath>
#include <cstdlib>

#include "app/station/vrpn_protocol.hpp"
#include "fuzz_file_common.hpp"

using ns::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    if (size == 0) {
        return 0;
    }
    const std::size_t piece = 1 + data[0] % 64;
    const std::span<const uint8_t> stream(data + 1, size - 1);
    ns::station::VrpnStreamDecoder d;
    std::size_t events = 0;
    for (std::size_t at = 0; at < stream.size(); at += piece) {
        d.feed(stream.subspan(at, std::min(piece, stream.size() - at)));
        while (auto e = d.next()) {
            ++events;
            using Kind = ns::station::VrpnEvent::Kind;
            if (e->kind == Kind::Malformed || e->kind == Kind::Fatal) {
                require(!e->error.empty());  // a rejection always says why
            }
            if (e->kind == Kind::Report) {
                for (double v : e->report.position) {
                    require(std::isfinite(v));
                }
                require(!e->report.tracker.empty());
            }
            if (e->kind == Kind::Sender || e->kind == Kind::Type) {
                require(e->name.size() < ns::station::kVrpnMaxNameBytes);
            }
        }
    }
    // Every event but the cookie took at least one 24-byte header from the stream.
    require(events <= 1 + stream.size() / ns::station::kVrpnHeaderBytes);
    return 0;
}
