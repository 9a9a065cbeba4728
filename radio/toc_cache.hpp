#pragma once
// Tables of contents of the param (port 2) and log (port 5) services, TOC v2 (docs/crtp.md,
// docs/protocol.md, §6.1): the in-memory table, its on-disk cache keyed by the vehicle's TOC CRC
// (like cflib's toccache: a vehicle with an unchanged firmware answers GET_INFO and is ready
// without fetching hundreds of items), and the fetcher that downloads info and items through a
// RequestQueue.
//
// Cache files are text, one item per line, ending with a CRC-32 of everything before it; a file
// that fails any check (truncated, edited, wrong kind/CRC/count) is ignored and refetched.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/crtp/toc.hpp"
#include "radio/crtp_request.hpp"

namespace ns::radio {

enum class TocKind : uint8_t { Param, Log };
const char* toString(TocKind k);

struct TocEntry {
    uint16_t id = 0;
    uint8_t type = 0;  // param type byte (flags included) or log type code
    std::string group;
    std::string name;
    std::string fullName() const { return group + "." + name; }
};

class Toc {
public:
    Toc() = default;
    // Entry i must have id i (the firmware numbers variables consecutively).
    Toc(TocKind kind, uint32_t crc, std::vector<TocEntry> entries);

    TocKind kind() const { return kind_; }
    uint32_t crc() const { return crc_; }
    std::size_t size() const { return entries_.size(); }
    const std::vector<TocEntry>& entries() const { return entries_; }
    const TocEntry* find(std::string_view full_name) const;  // "group.name"
    const TocEntry* find(std::string_view group, std::string_view name) const;
    const TocEntry* byId(uint16_t id) const;

private:
    TocKind kind_ = TocKind::Param;
    uint32_t crc_ = 0;
    std::vector<TocEntry> entries_;
    std::unordered_map<std::string, uint16_t> index_;
};

// Is `type` a valid item type for this kind of table?
bool tocTypeValid(TocKind kind, uint8_t type);

class TocCache {
public:
    TocCache() = default;  // disabled: load() finds nothing, store() does nothing
    explicit TocCache(std::filesystem::path directory);
    // $XDG_CACHE_HOME/nanoswarm/toc, else ~/.cache/nanoswarm/toc (empty if neither is known).
    static std::filesystem::path defaultDirectory();

    bool enabled() const { return !dir_.empty(); }
    const std::filesystem::path& directory() const { return dir_; }
    std::filesystem::path pathFor(TocKind kind, uint32_t crc) const;
    // nullopt when missing or invalid; `count` additionally has to match if given.
    std::optional<Toc> load(TocKind kind, uint32_t crc,
                            std::optional<std::size_t> count = std::nullopt) const;
    // Written to a temporary file and renamed, so a reader never sees half a file.
    bool store(const Toc& toc) const;

    static std::string serialize(const Toc& toc);
    static std::optional<Toc> parse(std::string_view text);

private:
    std::filesystem::path dir_;
};

// Downloads one TOC: GET_INFO_V2, then the table fetched last time if the CRC is unchanged, the
// disk cache for that CRC, else GET_ITEM_V2 for every id.
class TocFetcher {
public:
    using Progress = std::function<void(std::size_t received, std::size_t total)>;
    struct Result {
        bool ok = false;
        bool from_cache = false;
        std::string error;
        std::shared_ptr<const Toc> toc;
        ns::crtp::TocInfo info;
    };
    using Done = std::function<void(const Result&)>;

    TocFetcher(TocKind kind, RequestQueue& requests, TocCache cache);
    // False if a fetch is already running. Callbacks run on whichever thread completes requests.
    bool start(Progress progress, Done done);
    bool busy() const;
    void cancel();

private:
    void onInfo(uint64_t generation, const ns::crtp::Packet* reply);
    void onItem(uint64_t generation, uint16_t id, const ns::crtp::Packet* reply);
    void requestInfo(uint64_t generation);
    void finish(uint64_t generation, Result result);

    TocKind kind_;
    RequestQueue& requests_;
    TocCache cache_;
    ns::crtp::Port port_;

    mutable std::mutex mutex_;
    bool busy_ = false;
    uint64_t generation_ = 0;
    unsigned restarts_ = 0;
    Progress progress_;
    Done done_;
    ns::crtp::TocInfo info_;
    std::vector<std::optional<TocEntry>> items_;
    std::size_t received_ = 0;
    std::shared_ptr<const Toc> last_;
};

}  // namespace ns::radio
