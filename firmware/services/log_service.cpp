#include "firmware/services/log_service.hpp"

#include <cstring>
#include <optional>

#include "firmware/services/param_table.hpp"

namespace ns::fw {
namespace {

constexpr std::uint8_t kErrOk = 0;
constexpr std::uint8_t kErrInval = 22;

}  // namespace

// --- TOC --------------------------------------------------------------------------------------

LogTable::LogTable() {
    crc_ = ParamTable::chainCrc(
        count(),
        [](std::size_t i, void* c) {
            return static_cast<LogTable*>(c)->group(static_cast<std::uint16_t>(i));
        },
        [](std::size_t i, void* c) {
            return static_cast<LogTable*>(c)->name(static_cast<std::uint16_t>(i));
        },
        [](std::size_t i, void* c) {
            return static_cast<std::uint8_t>(
                static_cast<LogTable*>(c)->storage(static_cast<std::uint16_t>(i)));
        },
        this);
}

const char* LogTable::group(std::uint16_t id) const {
    if (id < logVarCount()) {
        return logVar(id).group;
    }
    return id < count() ? serviceLogAt(id - logVarCount()).group : "";
}

const char* LogTable::name(std::uint16_t id) const {
    if (id < logVarCount()) {
        return logVar(id).name;
    }
    return id < count() ? serviceLogAt(id - logVarCount()).name : "";
}

crtp::LogType LogTable::storage(std::uint16_t id) const {
    if (id < logVarCount()) {
        return crtp::LogType::Float;
    }
    return id < count() ? serviceLogAt(id - logVarCount()).type : crtp::LogType::Float;
}

int LogTable::find(const char* g, const char* n) const {
    for (std::size_t i = 0; i < count(); ++i) {
        const auto id = static_cast<std::uint16_t>(i);
        if (std::strcmp(group(id), g) == 0 && std::strcmp(name(id), n) == 0) {
            return static_cast<int>(i);
        }
    }
    return -1;
}

std::size_t LogTable::sample(std::uint16_t id, crtp::LogType send, const TelemetryFrame& tel,
                             const ServiceLogFrame& svc, std::span<std::uint8_t> out) const {
    if (id < logVarCount()) {
        return crtp::putLogValue(send, *logVarPointer(tel, logVar(id)), out);
    }
    if (id >= count()) {
        return 0;
    }
    const ServiceLogDescriptor& d = serviceLogAt(id - logVarCount());
    // As the stock log task: integer storage converts exactly to integer types and to float.
    if (serviceLogIsFloat(d)) {
        return crtp::putLogValue(send, serviceLogFloat(svc, d), out);
    }
    if (send == crtp::LogType::Float || send == crtp::LogType::Fp16) {
        return crtp::putLogValue(send, static_cast<float>(serviceLogInt(svc, d)), out);
    }
    return crtp::putLogValueInt(send, serviceLogInt(svc, d), out);
}

// --- service ----------------------------------------------------------------------------------

LogService::LogService(Outbox& out, const LogTable& table, const TelemetryFrame& tel,
                       const ServiceLogFrame& svc)
    : CrtpService(out), table_(table), tel_(tel), svc_(svc) {}

void LogService::handle(const crtp::Packet& in) {
    switch (static_cast<crtp::LogPortChannel>(in.channel())) {
        case crtp::LogPortChannel::Toc:
            handleToc(in);
            break;
        case crtp::LogPortChannel::Control:
            handleControl(in);
            break;
        default:
            reject();  // data flows from the vehicle only
            break;
    }
}

void LogService::handleToc(const crtp::Packet& in) {
    if (crtp::decodeLogTocInfoRequest(in)) {
        accepted();
        crtp::TocInfo info;
        info.count = static_cast<std::uint16_t>(table_.count());
        info.crc = table_.crc();
        info.max_blocks = crtp::kLogMaxBlocks;
        info.max_ops = crtp::kLogMaxOps;
        reply(crtp::encodeLogTocInfo(info));
        return;
    }
    const auto id = crtp::decodeLogTocItemRequest(in);
    if (!id) {
        reject();
        return;
    }
    accepted();
    if (!table_.valid(id.value)) {
        reply(crtp::encodeLogTocItemNotFound());
        return;
    }
    crtp::TocItem t;
    t.id = id.value;
    t.type = static_cast<std::uint8_t>(table_.storage(id.value));
    t.group.assign(table_.group(id.value));
    t.name.assign(table_.name(id.value));
    if (auto p = crtp::encodeLogTocItem(t)) {
        reply(*p);
    } else {
        reply(crtp::encodeLogTocItemNotFound());
    }
}

void LogService::handleControl(const crtp::Packet& in) {
    if (in.size < 1 || !in.sizeValid()) {
        reject();
        return;
    }
    crtp::LogControlReply r;
    r.command = static_cast<crtp::LogControl>(in.data[0]);
    r.block_id = in.size > 1 ? in.data[1] : 0;
    const std::optional<std::uint8_t> result = runControl(r.command, in);
    if (!result) {
        reject();  // malformed for its command: no reply
        return;
    }
    r.result = *result;
    accepted();
    reply(crtp::encodeLogControlReply(r));
}

std::optional<std::uint8_t> LogService::runControl(crtp::LogControl command,
                                                   const crtp::Packet& in) {
    switch (command) {
        case crtp::LogControl::CreateBlockV2: {
            const auto v = crtp::decodeLogCreateBlock(in);
            return v ? std::optional(create(v.value)) : std::nullopt;
        }
        case crtp::LogControl::AppendBlockV2: {
            const auto v = crtp::decodeLogAppendBlock(in);
            return v ? std::optional(append(v.value)) : std::nullopt;
        }
        case crtp::LogControl::DeleteBlock: {
            const auto id = crtp::decodeLogDeleteBlock(in);
            return id ? std::optional(deleteBlock(id.value)) : std::nullopt;
        }
        case crtp::LogControl::StartBlock:
        case crtp::LogControl::StartBlockV2: {
            // The two differ only in the period's unit on the wire (10 ms vs 1 ms).
            const auto s = command == crtp::LogControl::StartBlock
                               ? crtp::decodeLogStartBlock(in)
                               : crtp::decodeLogStartBlockV2(in);
            return s ? std::optional(start(s.value.block_id, s.value.period_ms)) : std::nullopt;
        }
        case crtp::LogControl::StopBlock: {
            const auto id = crtp::decodeLogStopBlock(in);
            return id ? std::optional(stopBlock(id.value)) : std::nullopt;
        }
        case crtp::LogControl::Reset:
            if (!crtp::decodeLogReset(in)) {
                return std::nullopt;
            }
            reset();
            return kErrOk;
        default:
            return crtp::kLogErrNoExec;  // the removed v1 create/append and anything else
    }
}

std::uint8_t LogService::deleteBlock(std::uint8_t id) {
    Block* b = findBlock(id);
    if (!b) {
        return crtp::kLogErrNoEnt;
    }
    release(*b);
    return kErrOk;
}

std::uint8_t LogService::stopBlock(std::uint8_t id) {
    Block* b = findBlock(id);
    if (!b) {
        return crtp::kLogErrNoEnt;
    }
    b->running = false;
    return kErrOk;
}

LogService::Block* LogService::findBlock(std::uint8_t id) {
    for (Block& b : blocks_) {
        if (b.used && b.id == id) {
            return &b;
        }
    }
    return nullptr;
}

std::uint8_t LogService::create(const crtp::LogBlockVars& v) {
    if (findBlock(v.block_id)) {
        return crtp::kLogErrExist;
    }
    for (Block& b : blocks_) {
        if (!b.used) {
            b = Block{};
            b.used = true;
            b.id = v.block_id;
            return append(v);
        }
    }
    return crtp::kLogErrNoMem;
}

std::uint8_t LogService::append(const crtp::LogBlockVars& v) {
    Block* b = findBlock(v.block_id);
    if (!b) {
        return crtp::kLogErrNoEnt;
    }
    // Like the firmware: variables before a failing one stay in the block.
    for (std::size_t i = 0; i < v.count && i < v.vars.size(); ++i) {
        const crtp::LogBlockVar& var = v.vars[i];
        const std::uint8_t send_code = var.format & 0x0F;
        if (!crtp::logTypeValid(send_code)) {
            return kErrInval;
        }
        const std::size_t size = crtp::logTypeSize(send_code);
        if (b->bytes + size > crtp::kLogMaxBlockBytes) {
            return crtp::kLogErrTooBig;
        }
        if (ops_used_ >= crtp::kLogMaxOps || b->count >= b->ops.size()) {
            return crtp::kLogErrNoMem;
        }
        if (!table_.valid(var.var_id)) {
            return crtp::kLogErrNoEnt;  // 0xFFFF (raw memory) included: not supported
        }
        b->ops[b->count].var = var.var_id;
        b->ops[b->count].send = static_cast<crtp::LogType>(send_code);
        ++b->count;
        b->bytes = static_cast<std::uint8_t>(b->bytes + size);
        ++ops_used_;
    }
    return kErrOk;
}

std::uint8_t LogService::start(std::uint8_t id, std::uint16_t period_ms) {
    Block* b = findBlock(id);
    if (!b) {
        return crtp::kLogErrNoEnt;
    }
    if (period_ms == 0) {
        b->single_shot = true;  // one sample, at the next tick
        b->next_ms = now_ms_;
    } else {
        // A timer: the first sample one period after the start.
        b->single_shot = false;
        b->running = true;
        b->period_ms = period_ms;
        b->next_ms = now_ms_ + period_ms;
    }
    return kErrOk;
}

void LogService::release(Block& b) {
    ops_used_ -= b.count;
    b = Block{};
}

void LogService::reset() {
    for (Block& b : blocks_) {
        if (b.used) {
            release(b);
        }
    }
    ops_used_ = 0;
}

std::size_t LogService::blocksInUse() const {
    std::size_t n = 0;
    for (const Block& b : blocks_) {
        n += b.used ? 1 : 0;
    }
    return n;
}

void LogService::send(Block& b, std::uint32_t now_ms) {
    std::array<std::uint8_t, crtp::kLogMaxBlockBytes> values{};
    std::size_t n = 0;
    for (std::size_t i = 0; i < b.count; ++i) {
        n += table_.sample(b.ops[i].var, b.ops[i].send, tel_, svc_,
                           std::span<std::uint8_t>(values.data() + n, values.size() - n));
    }
    const auto p =
        crtp::encodeLogData(b.id, now_ms, std::span<const std::uint8_t>(values.data(), n));
    if (p && reply(*p)) {
        ++sent_;
    } else {
        ++dropped_;  // no blocking: logging is best effort, as on the stock firmware
    }
}

void LogService::tick(std::uint32_t now_ms) {
    now_ms_ = now_ms;
    for (Block& b : blocks_) {
        if (!b.used) {
            continue;
        }
        if (b.single_shot && now_ms >= b.next_ms) {
            b.single_shot = false;
            send(b, now_ms);
        }
        if (!b.running || now_ms < b.next_ms) {
            continue;
        }
        send(b, now_ms);
        b.next_ms += b.period_ms;
        if (b.next_ms <= now_ms) {
            b.next_ms = now_ms + b.period_ms;  // fell behind: no burst to catch up
        }
    }
}

}  // namespace ns::fw
