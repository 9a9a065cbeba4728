// Port 4 (memory) decoders, and the poly4d piece unpacker over arbitrary memory bytes.
#include <array>

#include "core/crtp/memory.hpp"
#include "fuzz_common.hpp"

using namespace ns::crtp;
using namespace ns::crtp::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const Packet p = packetFor(Port::Mem, data, size);
    (void)accepted(decodeMemCountRequest(p), p);
    if (const auto d = decodeMemCountReply(p); accepted(d, p)) {
        require(samePayload(encodeMemCountReply(*d), p));
    }
    if (const auto d = decodeMemInfoRequest(p); accepted(d, p)) {
        require(samePayload(encodeMemInfoRequest(*d), p));
    }
    if (const auto d = decodeMemInfoReply(p); accepted(d, p)) {
        require(p.size >= 15 && p.size <= 19);
        require(decodeMemInfoReply(encodeMemInfoReply(*d))->serial == d->serial);
    }
    if (const auto d = decodeMemReadRequest(p); accepted(d, p)) {
        require(samePayload(encodeMemReadRequest(*d), p));
    }
    if (const auto d = decodeMemReadReply(p); accepted(d, p)) {
        const auto again = encodeMemReadReply(*d);
        require(again && samePayload(*again, p));
    }
    if (const auto d = decodeMemWriteRequest(p); accepted(d, p)) {
        const auto again = encodeMemWriteRequest(*d);
        require(again && samePayload(*again, p));
    }
    if (const auto d = decodeMemWriteReply(p); accepted(d, p)) {
        require(samePayload(encodeMemWriteReply(*d), p));
    }
    // Any 132 bytes unpack (NaN and infinities included) and pack back to the same bytes.
    std::array<uint8_t, kPoly4dBytes> raw{};
    for (std::size_t i = 0; i < raw.size() && i < size; ++i) {
        raw[i] = data[i];
    }
    std::array<uint8_t, kPoly4dBytes> again{};
    packPoly4d(unpackPoly4d(raw), again);
    require(again == raw);
    return 0;
}
