#include "firmware/services/param_service.hpp"

#include "core/crtp/param.hpp"
#include "firmware/services/text.hpp"

namespace ns::fw {
namespace {

std::uint32_t bitsOf(const crtp::ParamValue& v) {
    std::uint32_t bits = 0;
    for (std::size_t i = 0; i < v.size && i < 4; ++i) {
        bits |= static_cast<std::uint32_t>(v.bytes[i]) << (8 * i);
    }
    return bits;
}

constexpr std::size_t kPushReserve = 16;  // outbox slots left for replies and log data
// Parameters compared with their shadow per tick: the whole table of ~200 in ~13 ms, at a cost
// per tick that does not grow with the table (docs/cf2.md).
constexpr std::size_t kScanPerTick = 16;

}  // namespace

ParamService::ParamService(Outbox& out, ParamTable& table) : CrtpService(out), table_(table) {
    resync();
}

void ParamService::resync() {
    for (std::size_t i = 0; i < table_.count() && i < kMaxParams; ++i) {
        shadow_[i] = bitsOf(table_.read(static_cast<std::uint16_t>(i)));
        pending_[i] = false;
    }
    pending_count_ = 0;
}

void ParamService::remember(std::uint16_t id) {
    if (id < kMaxParams) {
        shadow_[id] = bitsOf(table_.read(id));
        if (pending_[id]) {
            pending_[id] = false;
            --pending_count_;
        }
    }
}

void ParamService::explainRefusal(std::uint16_t id) {
    if (console_ == nullptr) {
        return;
    }
    const ParamEntry e = table_.entry(id);
    const ParamRefusal& r = table_.lastRefusal();
    Line l;
    l.add("PARAM: ").add(e.group).add(".").add(e.name).add(" refused in flight: ");
    if (r.status == ParamStatus::OutsideBand) {
        l.add("band ").fixed(r.band_lo, 3).add("..").fixed(r.band_hi, 3);
    } else {
        l.add("ground only");
    }
    l.add("\n");
    console_->print(l.view());
}

void ParamService::handle(const crtp::Packet& in) {
    switch (static_cast<crtp::ParamChannel>(in.channel())) {
        case crtp::ParamChannel::Toc:
            handleToc(in);
            break;
        case crtp::ParamChannel::Read:
            handleRead(in);
            break;
        case crtp::ParamChannel::Write:
            handleWrite(in);
            break;
        case crtp::ParamChannel::Misc:
            handleMisc(in);
            break;
    }
}

void ParamService::handleToc(const crtp::Packet& in) {
    if (crtp::decodeParamTocInfoRequest(in)) {
        accepted();
        reply(crtp::encodeParamTocInfo(static_cast<std::uint16_t>(table_.count()), table_.crc()));
        return;
    }
    const auto item = crtp::decodeParamTocItemRequest(in);
    if (!item) {
        reject();
        return;
    }
    accepted();
    if (!table_.valid(item.value)) {
        reply(crtp::encodeParamTocItemNotFound());
        return;
    }
    const ParamEntry e = table_.entry(item.value);
    crtp::TocItem t;
    t.id = item.value;
    t.type = e.type;
    t.group.assign(e.group);
    t.name.assign(e.name);
    if (auto p = crtp::encodeParamTocItem(t)) {
        reply(*p);
    } else {
        reply(crtp::encodeParamTocItemNotFound());  // a name the table test should have caught
    }
}

void ParamService::handleRead(const crtp::Packet& in) {
    const auto id = crtp::decodeParamReadRequest(in);
    if (!id) {
        reject();
        return;
    }
    accepted();
    if (!table_.valid(id.value)) {
        reply(crtp::encodeParamReadError(id.value));
        return;
    }
    if (auto p = crtp::encodeParamReadReply(id.value, table_.read(id.value))) {
        reply(*p);
    }
}

void ParamService::handleWrite(const crtp::Packet& in) {
    const auto w = crtp::decodeParamWrite(in);
    if (!w) {
        reject();
        return;
    }
    const std::uint16_t id = w.value.id;
    switch (table_.write(id, w.value.value)) {
        case ParamWriteResult::Ok:
            accepted();
            remember(id);
            reply(crtp::paramWriteReply(in));
            return;
        case ParamWriteResult::Unknown:
            accepted();
            reply(crtp::encodeParamWriteNotFound(id));
            return;
        case ParamWriteResult::RefusedInFlight:
            explainRefusal(id);
            [[fallthrough]];
        case ParamWriteResult::Refused: {
            accepted();
            remember(id);
            if (auto echo = crtp::encodeParamWrite(id, table_.read(id))) {
                reply(crtp::paramWriteReply(*echo));
            }
            return;
        }
        case ParamWriteResult::ReadOnly:  // the stock firmware stays silent
        case ParamWriteResult::BadSize:
            reject();
            return;
    }
}

void ParamService::handleMisc(const crtp::Packet& in) {
    if (in.size < 1 || !in.sizeValid()) {
        reject();
        return;
    }
    const auto cmd = static_cast<crtp::ParamMisc>(in.data[0]);
    if (cmd == crtp::ParamMisc::SetByName) {
        const auto m = crtp::decodeParamSetByName(in);
        if (!m) {
            reject();
            return;
        }
        accepted();
        crtp::ParamSetByNameReply r;
        r.group = m.value.group;
        r.name = m.value.name;
        const int id = table_.find(m.value.group.view(), m.value.name.view());
        if (id < 0) {
            r.result = crtp::kErrNoEnt;
        } else {
            const auto uid = static_cast<std::uint16_t>(id);
            const std::uint8_t type = table_.entry(uid).type;
            const std::uint8_t plain =
                type &
                static_cast<std::uint8_t>(~(crtp::param_type::kCore | crtp::param_type::kReadOnly));
            if (m.value.type != plain) {
                r.result = crtp::kErrInval;
            } else if (crtp::paramReadOnly(type)) {
                r.result = crtp::kErrAccess;
            } else {
                const ParamWriteResult wr = table_.write(uid, m.value.value);
                r.result = wr == ParamWriteResult::Ok ? 0 : crtp::kErrInval;
                if (wr == ParamWriteResult::RefusedInFlight) {
                    explainRefusal(uid);
                    r.result = crtp::kErrAccess;
                }
                remember(uid);
            }
        }
        if (auto p = crtp::encodeParamSetByNameReply(r)) {
            reply(*p);
        }
        return;
    }
    if (cmd == crtp::ParamMisc::GetExtendedTypeV2 || cmd == crtp::ParamMisc::GetDefaultValueV2) {
        const auto id = crtp::decodeParamMiscRequest(in, cmd);
        if (!id) {
            reject();
            return;
        }
        accepted();
        crtp::ParamMiscReply r;
        r.id = id.value;
        if (!table_.valid(id.value)) {
            r.result = crtp::kErrNoEnt;
        } else if (cmd == crtp::ParamMisc::GetExtendedTypeV2) {
            r.value.size = 1;
            r.value.bytes[0] = 0;  // nothing is persistent
        } else {
            r.value = table_.defaultValue(id.value);
        }
        if (auto p = crtp::encodeParamMiscReply(cmd, r)) {
            reply(*p);
        }
        return;
    }
    // Persistent storage (0x03..0x05) and the deprecated 0x02 / 0x06 are not implemented.
    reject();
}

void ParamService::tick(std::uint32_t) {
    const std::size_t n = table_.count() < kMaxParams ? table_.count() : kMaxParams;
    if (n == 0) {
        return;
    }
    // A slice of the table per tick; the firmware changes parameters by plain stores, so the
    // shadow comparison is what notices them.
    for (std::size_t k = 0; k < kScanPerTick && k < n; ++k) {
        if (scan_next_ >= n) {
            scan_next_ = 0;
        }
        const std::size_t i = scan_next_++;
        const std::uint32_t bits = bitsOf(table_.read(static_cast<std::uint16_t>(i)));
        if (bits != shadow_[i]) {
            shadow_[i] = bits;
            if (!pending_[i]) {
                pending_[i] = true;
                ++pending_count_;
            }
        }
    }
    for (std::size_t i = 0; i < n && pending_count_ > 0; ++i) {
        if (!pending_[i]) {
            continue;
        }
        if (out_.space() <= kPushReserve) {
            return;
        }
        const auto id = static_cast<std::uint16_t>(i);
        if (auto p = crtp::encodeParamValueUpdated(id, table_.read(id))) {
            reply(*p);
            ++updates_sent_;
        }
        pending_[i] = false;
        --pending_count_;
    }
}

}  // namespace ns::fw
