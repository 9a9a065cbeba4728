#include "firmware/services/memory_service.hpp"

#include <algorithm>

namespace ns::fw {

bool TrajectoryMemory::read(std::uint32_t address, std::span<std::uint8_t> out) const {
    if (!memRangeInside(address, static_cast<std::uint32_t>(out.size()), kSize)) {
        return false;
    }
    std::copy_n(bytes_.begin() + address, out.size(), out.begin());
    return true;
}

bool TrajectoryMemory::write(std::uint32_t address, std::span<const std::uint8_t> in) {
    if (!memRangeInside(address, static_cast<std::uint32_t>(in.size()), kSize)) {
        return false;
    }
    std::copy(in.begin(), in.end(), bytes_.begin() + address);
    ++writes_;
    return true;
}

std::optional<crtp::Poly4dPiece> TrajectoryMemory::poly4d(std::uint32_t offset,
                                                          std::uint32_t index) const {
    const std::uint64_t start = offset + static_cast<std::uint64_t>(index) * crtp::kPoly4dBytes;
    if (start + crtp::kPoly4dBytes > kSize) {
        return std::nullopt;
    }
    return crtp::unpackPoly4d(std::span<const std::uint8_t, crtp::kPoly4dBytes>(
        bytes_.data() + start, crtp::kPoly4dBytes));
}

MemoryService::MemoryService(Outbox& out, std::span<MemoryDevice* const> memories)
    : CrtpService(out), memories_(memories.first(std::min<std::size_t>(memories.size(), 255))) {}

MemoryDevice* MemoryService::memory(std::uint8_t id) const {
    return id < memories_.size() ? memories_[id] : nullptr;
}

void MemoryService::handle(const crtp::Packet& in) {
    switch (static_cast<crtp::MemChannel>(in.channel())) {
        case crtp::MemChannel::Info:
            handleInfo(in);
            return;
        case crtp::MemChannel::Read:
            handleRead(in);
            return;
        case crtp::MemChannel::Write:
            handleWrite(in);
            return;
    }
    reject();  // channel 3: unused by the stock port, dropped
}

void MemoryService::handleInfo(const crtp::Packet& in) {
    if (crtp::decodeMemCountRequest(in)) {
        accepted();
        reply(crtp::encodeMemCountReply({count()}));
        return;
    }
    const auto request = crtp::decodeMemInfoRequest(in);
    const MemoryDevice* m = request ? memory(request->id) : nullptr;
    if (m == nullptr) {
        // Stock asserts (and halts) on an unknown id. No answer is safer than a short one:
        // cflib reads a short info reply as "one memory only" and drops the rest of the list.
        reject();
        return;
    }
    crtp::MemInfo info;
    info.id = request->id;
    info.type = m->type();
    info.size_bytes = m->size();
    info.serial = m->serial();
    accepted();
    reply(crtp::encodeMemInfoReply(info));
}

void MemoryService::handleRead(const crtp::Packet& in) {
    const auto request = crtp::decodeMemReadRequest(in);
    if (!request) {
        reject();
        return;
    }
    crtp::MemReadReply r;
    r.id = request->id;
    r.address = request->address;
    r.status = crtp::kMemStatusIoError;
    const MemoryDevice* m = memory(request->id);
    // A length above 24 does not fit the reply (stock would write past its packet): refused.
    if (m != nullptr && request->length <= crtp::kMemMaxReadBytes &&
        m->read(request->address, std::span<std::uint8_t>(r.data.bytes.data(), request->length))) {
        r.status = crtp::kMemStatusOk;
        r.data.size = request->length;
    }
    accepted();
    reply(*crtp::encodeMemReadReply(r));  // fits by construction: ≤ 24 data bytes, none on EIO
}

void MemoryService::handleWrite(const crtp::Packet& in) {
    const auto request = crtp::decodeMemWriteRequest(in);
    if (!request) {
        reject();  // shorter than [id, addr]: stock would compute a wrapped length
        return;
    }
    MemoryDevice* m = memory(request->id);
    const bool ok = m != nullptr && m->write(request->address, request->data.view());
    accepted();
    reply(crtp::encodeMemWriteReply(
        {request->id, request->address, ok ? crtp::kMemStatusOk : crtp::kMemStatusIoError}));
}

}  // namespace ns::fw
