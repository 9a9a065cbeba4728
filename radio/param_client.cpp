#include "radio/param_client.hpp"

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/crtp/fp16.hpp"

namespace ns::radio {
namespace {

using namespace ns::crtp::param_type;

uint64_t fromLe(const ns::crtp::ParamValue& v) {
    uint64_t r = 0;
    for (std::size_t i = 0; i < v.size; ++i) {
        r |= static_cast<uint64_t>(v.bytes[i]) << (8 * i);
    }
    return r;
}

ns::crtp::ParamValue toLe(uint64_t v, std::size_t n) {
    ns::crtp::ParamValue out;
    out.size = static_cast<uint8_t>(n);
    for (std::size_t i = 0; i < n; ++i) {
        out.bytes[i] = static_cast<uint8_t>(v >> (8 * i));
    }
    return out;
}

bool isIntegerType(uint8_t vt) {
    return (vt & 0x04) == 0;
}

// Inclusive range of an integer value type.
void intRange(uint8_t vt, long double& lo, long double& hi) {
    const int bits = 8 << (vt & 0x03);
    if ((vt & 0x08) != 0) {
        lo = 0;
        hi = std::ldexp(1.0L, bits) - 1;
    } else {
        lo = -std::ldexp(1.0L, bits - 1);
        hi = std::ldexp(1.0L, bits - 1) - 1;
    }
}

constexpr uint8_t kWriteChannel = static_cast<uint8_t>(ns::crtp::ParamChannel::Write);
constexpr uint8_t kReadChannel = static_cast<uint8_t>(ns::crtp::ParamChannel::Read);
constexpr uint8_t kMiscChannel = static_cast<uint8_t>(ns::crtp::ParamChannel::Misc);

uint16_t idOf(const ns::crtp::Packet& p) {
    return static_cast<uint16_t>(p.data[0] | p.data[1] << 8);
}

}  // namespace

const char* toString(ParamClientStatus s) {
    switch (s) {
        case ParamClientStatus::Ok:
            return "ok";
        case ParamClientStatus::NoToc:
            return "no TOC yet";
        case ParamClientStatus::UnknownName:
            return "unknown parameter";
        case ParamClientStatus::ReadOnly:
            return "parameter is read-only";
        case ParamClientStatus::InvalidValue:
            return "value not representable in the parameter's type";
        case ParamClientStatus::NotFound:
            return "vehicle does not know the parameter";
        case ParamClientStatus::Mismatch:
            return "write echo differs from the value written";
        case ParamClientStatus::Timeout:
            return "no reply from the vehicle";
    }
    return "?";
}

// --- ParamNumber ---

double ParamNumber::toDouble() const {
    const uint64_t r = fromLe(raw);
    switch (ns::crtp::paramValueType(type)) {
        case kInt8:
            return static_cast<int8_t>(r);
        case kInt16:
            return static_cast<int16_t>(r);
        case kInt32:
            return static_cast<int32_t>(r);
        case kInt64:
            return static_cast<double>(static_cast<int64_t>(r));
        case kUint8:
        case kUint16:
        case kUint32:
        case kUint64:
            return static_cast<double>(r);
        case kFp16:
            return ns::crtp::floatFromHalf(static_cast<uint16_t>(r));
        case kFloat:
            return std::bit_cast<float>(static_cast<uint32_t>(r));
        case kDouble:
            return std::bit_cast<double>(r);
        default:
            return std::numeric_limits<double>::quiet_NaN();
    }
}

std::optional<int64_t> ParamNumber::toInt() const {
    const uint8_t vt = ns::crtp::paramValueType(type);
    if (!isIntegerType(vt)) {
        return std::nullopt;
    }
    const uint64_t r = fromLe(raw);
    switch (vt) {
        case kInt8:
            return static_cast<int8_t>(r);
        case kInt16:
            return static_cast<int16_t>(r);
        case kInt32:
            return static_cast<int32_t>(r);
        case kInt64:
            return static_cast<int64_t>(r);
        case kUint64:
            if (r > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
                return std::nullopt;
            }
            return static_cast<int64_t>(r);
        default:
            return static_cast<int64_t>(r);
    }
}

std::string ParamNumber::toString() const {
    const uint8_t vt = ns::crtp::paramValueType(type);
    if (isIntegerType(vt)) {
        if (vt == kUint64) {
            return std::to_string(fromLe(raw));
        }
        return std::to_string(toInt().value_or(0));
    }
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", toDouble());
    return buf;
}

std::optional<ParamNumber> ParamNumber::fromDouble(uint8_t type, double value) {
    const uint8_t vt = ns::crtp::paramValueType(type);
    if (!ns::crtp::paramTypeValid(vt) || !std::isfinite(value)) {
        return std::nullopt;
    }
    const std::size_t n = ns::crtp::paramValueSize(vt);
    ParamNumber out;
    out.type = vt;
    if (isIntegerType(vt)) {
        long double lo;
        long double hi;
        intRange(vt, lo, hi);
        const long double r = std::round(static_cast<long double>(value));
        if (r < lo || r > hi) {
            return std::nullopt;
        }
        const uint64_t bits = (vt & 0x08) != 0 ? static_cast<uint64_t>(r)
                                               : static_cast<uint64_t>(static_cast<int64_t>(r));
        out.raw = toLe(bits, n);
        return out;
    }
    switch (vt) {
        case kFp16: {
            if (std::fabs(value) > 65504.0) {
                return std::nullopt;
            }
            out.raw = toLe(ns::crtp::halfFromFloat(static_cast<float>(value)), 2);
            return out;
        }
        case kFloat:
            if (std::fabs(value) > static_cast<double>(FLT_MAX)) {
                return std::nullopt;
            }
            out.raw = toLe(std::bit_cast<uint32_t>(static_cast<float>(value)), 4);
            return out;
        case kDouble:
            out.raw = toLe(std::bit_cast<uint64_t>(value), 8);
            return out;
        default:
            return std::nullopt;
    }
}

std::optional<ParamNumber> ParamNumber::fromInt(uint8_t type, int64_t value) {
    const uint8_t vt = ns::crtp::paramValueType(type);
    if (!ns::crtp::paramTypeValid(vt)) {
        return std::nullopt;
    }
    if (!isIntegerType(vt)) {
        return fromDouble(vt, static_cast<double>(value));
    }
    long double lo;
    long double hi;
    intRange(vt, lo, hi);
    if (static_cast<long double>(value) < lo || static_cast<long double>(value) > hi) {
        return std::nullopt;
    }
    ParamNumber out;
    out.type = vt;
    out.raw = toLe(static_cast<uint64_t>(value), ns::crtp::paramValueSize(vt));
    return out;
}

std::optional<ParamNumber> ParamNumber::fromRaw(uint8_t type, std::span<const uint8_t> bytes) {
    const uint8_t vt = ns::crtp::paramValueType(type);
    if (!ns::crtp::paramTypeValid(vt) || bytes.size() != ns::crtp::paramValueSize(vt)) {
        return std::nullopt;
    }
    ParamNumber out;
    out.type = vt;
    out.raw.assign(bytes);
    return out;
}

// --- ParamClient ---

ParamClient::ParamClient(CrtpConnection& connection, ParamClientConfig config)
    : connection_(connection),
      config_(std::move(config)),
      requests_(connection_, config_.clock ? config_.clock : steadyClientClock(), config_.requests),
      fetcher_(TocKind::Param, requests_, TocCache(config_.cache_dir)) {}

bool ParamClient::fetchToc(Progress progress, TocDone done) {
    return fetcher_.start(std::move(progress), [this, done](const TocFetcher::Result& r) {
        if (r.ok) {
            adoptToc(r);
        }
        if (done) {
            done(r);
        }
    });
}

void ParamClient::adoptToc(const TocFetcher::Result& r) {
    std::lock_guard lock(mutex_);
    if (!toc_ || toc_->crc() != r.toc->crc() || toc_->size() != r.toc->size()) {
        values_.clear();  // ids may mean other parameters now
    }
    toc_ = r.toc;
}

std::shared_ptr<const Toc> ParamClient::toc() const {
    std::lock_guard lock(mutex_);
    return toc_;
}

bool ParamClient::tocFetching() const {
    return fetcher_.busy();
}

ParamClientStatus ParamClient::read(std::string_view name, Done done) {
    std::shared_ptr<const Toc> toc = this->toc();
    if (!toc) {
        return ParamClientStatus::NoToc;
    }
    const TocEntry* e = toc->find(name);
    if (e == nullptr) {
        return ParamClientStatus::UnknownName;
    }
    const TocEntry entry = *e;
    const uint16_t id = entry.id;
    requests_.submit(
        ns::crtp::encodeParamReadRequest(id),
        [id](const ns::crtp::Packet& p) {
            return p.is(ns::crtp::Port::Param, kReadChannel) && p.size >= 3 && idOf(p) == id;
        },
        [this, entry, done](const ns::crtp::Packet* reply) {
            ParamResult r;
            r.name = entry.fullName();
            if (reply == nullptr) {
                r.status = ParamClientStatus::Timeout;
            } else if (const auto d = ns::crtp::decodeParamReadReply(*reply); !d) {
                r.status = ParamClientStatus::Mismatch;
            } else if (d->status != 0) {
                r.status = ParamClientStatus::NotFound;
            } else if (auto v = ParamNumber::fromRaw(entry.type, d->value.view())) {
                r.value = *v;
                learn(entry, *v);
            } else {
                r.status = ParamClientStatus::Mismatch;  // size differs from the declared type
            }
            if (done) {
                done(r);
            }
        },
        0, static_cast<uint32_t>(id) + 1);
    return ParamClientStatus::Ok;
}

ParamClientStatus ParamClient::write(std::string_view name, double value, Done done) {
    std::shared_ptr<const Toc> toc = this->toc();
    if (!toc) {
        return ParamClientStatus::NoToc;
    }
    const TocEntry* e = toc->find(name);
    if (e == nullptr) {
        return ParamClientStatus::UnknownName;
    }
    const auto v = ParamNumber::fromDouble(e->type, value);
    if (!v) {
        return ns::crtp::paramReadOnly(e->type) ? ParamClientStatus::ReadOnly
                                                : ParamClientStatus::InvalidValue;
    }
    return write(name, *v, std::move(done));
}

ParamClientStatus ParamClient::write(std::string_view name, const ParamNumber& value, Done done) {
    std::shared_ptr<const Toc> toc = this->toc();
    if (!toc) {
        return ParamClientStatus::NoToc;
    }
    const TocEntry* e = toc->find(name);
    if (e == nullptr) {
        return ParamClientStatus::UnknownName;
    }
    if (ns::crtp::paramReadOnly(e->type)) {
        return ParamClientStatus::ReadOnly;
    }
    if (ns::crtp::paramValueType(value.type) != ns::crtp::paramValueType(e->type) ||
        value.raw.size != ns::crtp::paramValueSize(e->type)) {
        return ParamClientStatus::InvalidValue;
    }
    const auto packet = ns::crtp::encodeParamWrite(e->id, value.raw);
    if (!packet) {
        return ParamClientStatus::InvalidValue;
    }
    const TocEntry entry = *e;
    const uint16_t id = entry.id;
    requests_.submit(
        *packet,
        [id](const ns::crtp::Packet& p) {
            return p.is(ns::crtp::Port::Param, kWriteChannel) && p.size >= 3 && idOf(p) == id;
        },
        [this, entry, value, done](const ns::crtp::Packet* reply) {
            ParamResult r;
            r.name = entry.fullName();
            if (reply == nullptr) {
                r.status = ParamClientStatus::Timeout;
            } else {
                const auto echoed = reply->payload().subspan(2);
                const std::size_t n = ns::crtp::paramValueSize(entry.type);
                if (n != 1 && echoed.size() == 1 && echoed[0] == ns::crtp::kErrNoEnt) {
                    r.status = ParamClientStatus::NotFound;
                } else if (auto v = ParamNumber::fromRaw(entry.type, echoed)) {
                    r.value = *v;
                    r.status = *v == value ? ParamClientStatus::Ok : ParamClientStatus::Mismatch;
                    learn(entry, *v);
                } else {
                    r.status = ParamClientStatus::Mismatch;
                }
            }
            if (done) {
                done(r);
            }
        },
        0, static_cast<uint32_t>(id) + 1);
    return ParamClientStatus::Ok;
}

ParamClientStatus ParamClient::readAll(Progress progress, std::function<void(std::size_t)> done) {
    std::shared_ptr<const Toc> toc = this->toc();
    if (!toc) {
        return ParamClientStatus::NoToc;
    }
    struct Tally {
        std::mutex m;
        std::size_t completed = 0;
        std::size_t failed = 0;
    };
    auto tally = std::make_shared<Tally>();
    const std::size_t total = toc->size();
    if (total == 0) {
        if (done) {
            done(0);
        }
        return ParamClientStatus::Ok;
    }
    for (const TocEntry& e : toc->entries()) {
        read(e.fullName(), [tally, total, progress, done](const ParamResult& r) {
            std::size_t completed;
            std::size_t failed;
            {
                std::lock_guard lock(tally->m);
                completed = ++tally->completed;
                if (!r.ok()) {
                    ++tally->failed;
                }
                failed = tally->failed;
            }
            if (progress) {
                progress(completed, total);
            }
            if (completed == total && done) {
                done(failed);
            }
        });
    }
    return ParamClientStatus::Ok;
}

std::optional<ParamNumber> ParamClient::value(std::string_view name) const {
    std::lock_guard lock(mutex_);
    if (!toc_) {
        return std::nullopt;
    }
    const TocEntry* e = toc_->find(name);
    if (e == nullptr) {
        return std::nullopt;
    }
    const auto it = values_.find(e->id);
    return it == values_.end() ? std::nullopt : std::optional<ParamNumber>(it->second);
}

void ParamClient::setUpdateHandler(UpdateHandler handler) {
    std::lock_guard lock(mutex_);
    on_update_ = std::move(handler);
}

void ParamClient::learn(const TocEntry& e, const ParamNumber& v) {
    UpdateHandler handler;
    {
        std::lock_guard lock(mutex_);
        values_[e.id] = v;
        handler = on_update_;
    }
    if (handler) {
        handler(e.fullName(), v);
    }
}

bool ParamClient::handlePacket(const ns::crtp::Packet& packet) {
    if (packet.port() != ns::crtp::Port::Param) {
        return false;
    }
    if (requests_.handle(packet)) {
        return true;
    }
    if (packet.channel() == kMiscChannel) {
        if (const auto u = ns::crtp::decodeParamValueUpdated(packet)) {
            std::optional<TocEntry> entry;
            {
                std::lock_guard lock(mutex_);
                if (toc_) {
                    if (const TocEntry* e = toc_->byId(u->id)) {
                        entry = *e;
                    }
                }
            }
            if (entry) {
                if (auto v = ParamNumber::fromRaw(entry->type, u->value.view())) {
                    learn(*entry, *v);
                }
                return true;
            }
        }
    }
    // Not ours (e.g. a late duplicate of an answered request): let another client have it.
    return false;
}

void ParamClient::tick() {
    requests_.tick();
}

}  // namespace ns::radio
