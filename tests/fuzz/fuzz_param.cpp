// Port 2 (param) decoders: TOC, read, write, misc.
#include "core/crtp/param.hpp"
#include "fuzz_common.hpp"

using namespace ns::crtp;
using namespace ns::crtp::fuzz;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const Packet p = packetFor(Port::Param, data, size);
    (void)accepted(decodeParamTocInfoRequest(p), p);
    if (const auto d = decodeParamTocInfo(p); accepted(d, p)) {
        require(samePayload(encodeParamTocInfo(d->count, d->crc), p));
    }
    if (const auto d = decodeParamTocItemRequest(p); accepted(d, p)) {
        require(samePayload(encodeParamTocItemRequest(*d), p));
    }
    if (const auto d = decodeParamTocItem(p); accepted(d, p)) {
        if (d->found) {
            require(d->item.group.length + d->item.name.length <= kMaxTocNameChars);
            require(samePayload(*encodeParamTocItem(d->item), p));
        }
    }
    if (const auto d = decodeParamReadRequest(p); accepted(d, p)) {
        require(samePayload(encodeParamReadRequest(*d), p));
    }
    if (const auto d = decodeParamReadReply(p); accepted(d, p)) {
        const Packet again = d->status == 0 ? *encodeParamReadReply(d->id, d->value)
                                            : encodeParamReadError(d->id, d->status);
        require(samePayload(again, p));
    }
    if (const auto d = decodeParamWrite(p); accepted(d, p)) {
        require(samePayload(*encodeParamWrite(d->id, d->value), p));
    }
    (void)accepted(decodeParamWriteReply(p), p);
    if (const auto d = decodeParamSetByName(p); accepted(d, p)) {
        require(d->value.size == paramValueSize(d->type));
        require(samePayload(*encodeParamSetByName(*d), p));
        (void)paramValueToFloat(d->type, d->value);
    }
    if (const auto d = decodeParamSetByNameReply(p); accepted(d, p)) {
        require(samePayload(*encodeParamSetByNameReply(*d), p));
    }
    if (const auto d = decodeParamValueUpdated(p); accepted(d, p)) {
        require(samePayload(*encodeParamValueUpdated(d->id, d->value), p));
    }
    for (ParamMisc m : {ParamMisc::GetExtendedTypeV2, ParamMisc::GetDefaultValueV2}) {
        (void)accepted(decodeParamMiscRequest(p, m), p);
        if (const auto d = decodeParamMiscReply(p, m); accepted(d, p)) {
            require(samePayload(*encodeParamMiscReply(m, *d), p));
        }
    }
    // Value conversions on arbitrary bytes.
    if (size >= 2) {
        ParamValue v;
        v.assign(std::span<const uint8_t>(data + 1, size - 1 < 8 ? size - 1 : 8));
        if (const auto f = paramValueToFloat(data[0], v)) {
            (void)paramValueFromFloat(data[0], *f);
        }
    }
    return 0;
}
