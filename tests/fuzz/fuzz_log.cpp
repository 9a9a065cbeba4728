// Port 5 (log) decoders: TOC, block control, data, value conversion.
#include <array>

#include "core/crtp/log.hpp"
#include "fuzz_common.hpp"

using namespace ns::crtp;
using namespace ns::crtp::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const Packet p = packetFor(Port::Log, data, size);
    (void)accepted(decodeLogTocInfoRequest(p), p);
    if (const auto d = decodeLogTocInfo(p); accepted(d, p)) {
        require(samePayload(encodeLogTocInfo(*d), p));
    }
    (void)accepted(decodeLogTocItemRequest(p), p);
    if (const auto d = decodeLogTocItem(p); accepted(d, p) && d->found) {
        require(samePayload(*encodeLogTocItem(d->item), p));
    }
    for (bool create : {true, false}) {
        const auto d = create ? decodeLogCreateBlock(p) : decodeLogAppendBlock(p);
        if (accepted(d, p)) {
            require(d->count <= kLogMaxVarsPerPacket);
            const std::span vars(d->vars.data(), d->count);
            const auto again = create ? encodeLogCreateBlock(d->block_id, vars)
                                      : encodeLogAppendBlock(d->block_id, vars);
            require(again && samePayload(*again, p));
        }
    }
    if (const auto d = decodeLogDeleteBlock(p); accepted(d, p)) {
        require(samePayload(encodeLogDeleteBlock(*d), p));
    }
    if (const auto d = decodeLogStopBlock(p); accepted(d, p)) {
        require(samePayload(encodeLogStopBlock(*d), p));
    }
    (void)accepted(decodeLogReset(p), p);
    if (const auto d = decodeLogStartBlock(p); accepted(d, p)) {
        require(samePayload(*encodeLogStartBlock(d->block_id, d->period_ms), p));
    }
    if (const auto d = decodeLogStartBlockV2(p); accepted(d, p)) {
        require(samePayload(encodeLogStartBlockV2(d->block_id, d->period_ms), p));
    }
    if (const auto d = decodeLogControlReply(p); accepted(d, p)) {
        require(samePayload(encodeLogControlReply(*d), p));
    }
    if (const auto d = decodeLogData(p); accepted(d, p)) {
        require(d->timestamp_ms <= 0xFFFFFFu);
        require(samePayload(*encodeLogData(d->block_id, d->timestamp_ms, d->values.view()), p));
        // Interpret the values with types taken from the input.
        std::array<LogType, kLogMaxBlockBytes> types{};
        std::array<float, kLogMaxBlockBytes> out{};
        const std::size_t n = d->values.size;
        for (std::size_t i = 0; i < n; ++i) {
            types[i] = static_cast<LogType>(1 + d->values.bytes[i] % 8);
        }
        (void)unpackLogValues(d->values.view(), std::span(types.data(), n / 2), out);
    }
    if (size >= 5) {
        std::array<uint8_t, 4> b{};
        const auto t = static_cast<LogType>(data[0] % 10);
        if (const auto v = getLogValue(t, std::span<const uint8_t>(data + 1, 4))) {
            require(putLogValue(t, *v, b) == logTypeSize(t));
        }
    }
    return 0;
}
