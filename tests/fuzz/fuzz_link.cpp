// Port 15 (link) and port 0 (console) decoders.
#include "core/crtp/console.hpp"
#include "core/crtp/link.hpp"
#include "fuzz_common.hpp"

using namespace ns::crtp;
using namespace ns::crtp::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const Packet p = packetFor(Port::Link, data, size);
    if (const auto d = decodeEcho(p); accepted(d, p)) {
        require(samePayload(*encodeEcho(d->view()), p));
        require(samePayload(echoReply(p), p));
    }
    if (const auto d = decodeSourceReply(p); accepted(d, p)) {
        require(d->length <= kMaxPayload);
        require(decodeSourceReply(encodeSourceReply(d->view()))->view() == d->view());
    }
    (void)accepted(decodeSourceRequest(p), p);
    (void)isNullPacket(p);

    Packet c = p;
    c.setHeader(Port::Console, p.channel(), p.linkBits());
    if (const auto d = decodeConsole(c); accepted(d, c)) {
        require(samePayload(*encodeConsole(d->view()), c));
    }
    return 0;
}
