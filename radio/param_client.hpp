#pragma once
// Parameters of one vehicle (port 2, TOC v2, docs/crtp.md, docs/protocol.md): TOC fetch with
// progress and an on-disk cache by CRC, typed read/write by "group.name", writes confirmed by the
// vehicle's echo, and the vehicle's value-updated pushes. A fresh fetchToc() after a reconnect
// re-reads the TOC info and refetches the items when the CRC changed (new firmware).
//
// Asynchronous: calls return at once and report through callbacks, which run on the thread that
// delivers the reply (the link's) or calls tick() (timeouts). Feed downlink packets through a
// CrtpClientRouter (or handlePacket) and call tick() periodically.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "core/crtp/param.hpp"
#include "radio/crtp_request.hpp"
#include "radio/crtp_router.hpp"
#include "radio/toc_cache.hpp"

namespace ns::radio {

// A parameter value with its type: raw little-endian bytes as on the wire.
struct ParamNumber {
    uint8_t type = ns::crtp::param_type::kFloat;  // param type byte (flags ignored)
    ns::crtp::ParamValue raw;

    bool isFloat() const { return (type & 0x04) != 0; }
    bool isUnsigned() const { return !isFloat() && (type & 0x08) != 0; }
    double toDouble() const;
    // Integer types only; nullopt for floats and uint64 values beyond int64.
    std::optional<int64_t> toInt() const;
    std::string toString() const;

    // Integers: rounded to nearest; nullopt when not finite or outside the type's range (a
    // write is refused rather than silently clamped). Floats: nullopt when not finite.
    static std::optional<ParamNumber> fromDouble(uint8_t type, double value);
    static std::optional<ParamNumber> fromInt(uint8_t type, int64_t value);
    static std::optional<ParamNumber> fromRaw(uint8_t type, std::span<const uint8_t> bytes);
    friend bool operator==(const ParamNumber& a, const ParamNumber& b) {
        return ns::crtp::paramValueType(a.type) == ns::crtp::paramValueType(b.type) &&
               a.raw == b.raw;
    }
};

enum class ParamClientStatus : uint8_t {
    Ok,
    NoToc,         // fetchToc() has not completed
    UnknownName,   // not in the TOC
    ReadOnly,      // refused locally: the firmware would not answer a write to it
    InvalidValue,  // not representable in the parameter's type
    NotFound,      // the vehicle answered ENOENT
    Mismatch,      // the write echo carried other bytes than were written
    Timeout,       // no reply after every retry
};
const char* toString(ParamClientStatus s);

struct ParamResult {
    ParamClientStatus status = ParamClientStatus::Ok;
    std::string name;
    std::optional<ParamNumber> value;  // read: the value; write: the confirmed value
    bool ok() const { return status == ParamClientStatus::Ok; }
};

struct ParamClientConfig {
    std::filesystem::path cache_dir;  // empty: no disk cache (TocCache::defaultDirectory() is one)
    RequestOptions requests;
    ClientClock clock;  // default steady_clock; pass the dongle's clock for emulated links
};

class ParamClient : public LinkClient {
public:
    using Progress = TocFetcher::Progress;
    using TocDone = TocFetcher::Done;
    using Done = std::function<void(const ParamResult&)>;
    using UpdateHandler = std::function<void(const std::string& name, const ParamNumber& value)>;

    explicit ParamClient(CrtpConnection& connection, ParamClientConfig config = {});

    // False if a fetch is running already. Progress reports items received / total.
    bool fetchToc(Progress progress, TocDone done);
    std::shared_ptr<const Toc> toc() const;
    bool tocFetching() const;

    ParamClientStatus read(std::string_view name, Done done);
    // Completes when the vehicle's echo arrives (or after the last retry, Timeout).
    ParamClientStatus write(std::string_view name, double value, Done done);
    ParamClientStatus write(std::string_view name, const ParamNumber& value, Done done);
    // Reads every parameter (cflib does this after the TOC); `done` gets the number that failed.
    ParamClientStatus readAll(Progress progress, std::function<void(std::size_t failed)> done);

    // Last known value (from a read, a confirmed write or a push).
    std::optional<ParamNumber> value(std::string_view name) const;
    // Called for every value learnt: read replies, confirmed writes, the vehicle's pushes.
    void setUpdateHandler(UpdateHandler handler);

    // True for replies to this client's requests and for value updates of known parameters.
    bool handlePacket(const ns::crtp::Packet& packet) override;
    void tick() override;
    RequestQueue::Stats requestStats() const { return requests_.stats(); }

private:
    void adoptToc(const TocFetcher::Result& r);
    void learn(const TocEntry& e, const ParamNumber& v);

    CrtpConnection& connection_;
    ParamClientConfig config_;
    RequestQueue requests_;
    TocFetcher fetcher_;

    mutable std::mutex mutex_;
    std::shared_ptr<const Toc> toc_;
    std::unordered_map<uint16_t, ParamNumber> values_;
    UpdateHandler on_update_;
};

}  // namespace ns::radio
