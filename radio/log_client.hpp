#pragma once
// Telemetry of one vehicle (port 5, TOC v2, docs/crtp.md, docs/protocol.md): log TOC fetch (cached
// by CRC like the param TOC), log configurations built from a list of variable names and split by
// the client into as many blocks as the 26-byte payload budget needs, start/stop/delete/reset, and
// data packets decoded into samples (variable, vehicle time in ms, value) with the 24-bit timestamp
// unwrapped.
//
// Asynchronous like ParamClient: callbacks run on the thread that delivers replies or ticks.
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/crtp/log.hpp"
#include "radio/crtp_request.hpp"
#include "radio/crtp_router.hpp"
#include "radio/toc_cache.hpp"

namespace ns::radio {

// Order-preserving split of values with these byte sizes into blocks of at most `budget` bytes:
// a block takes variables until the next one would not fit. Each inner vector lists indices.
// A single variable bigger than the budget yields an empty result.
std::vector<std::vector<std::size_t>> planLogBlocks(
    std::span<const std::size_t> sizes, std::size_t budget = ns::crtp::kLogMaxBlockBytes);

// The vehicle's 24-bit millisecond clock as a 64-bit one: every step is taken as the shortest
// way around the 2^24 ring, so wraps (every ~4.66 h) and slightly reordered packets both work.
class TimestampUnwrapper {
public:
    uint64_t unwrap(uint32_t raw24);
    void reset();

private:
    bool started_ = false;
    int64_t last_ = 0;
};

struct LogVariable {
    std::string name;                         // "group.name"
    std::optional<ns::crtp::LogType> send_as;  // default: as stored (e.g. Fp16 halves a float)
};

struct LogVariableSample {
    std::string name;
    uint64_t timestamp_ms = 0;  // unwrapped vehicle time
    double value = 0.0;
};

using LogConfigId = uint32_t;

struct LogPacket {
    LogConfigId config = 0;
    uint8_t block_id = 0;
    uint64_t timestamp_ms = 0;
    std::vector<LogVariableSample> samples;
};

enum class LogStatus : uint8_t {
    Ok,
    NoToc,
    UnknownVariable,
    InvalidType,    // send_as is not a log type
    TooManyBlocks,  // more blocks or variables than the vehicle offers
    NoSuchConfig,
    InvalidPeriod,  // 1..4 ms, or above 65535
    Rejected,       // the vehicle answered an errno (see LogResult::error_code)
    Timeout,
};
const char* toString(LogStatus s);

struct LogResult {
    LogStatus status = LogStatus::Ok;
    uint8_t error_code = 0;  // errno from the vehicle for Rejected
    std::string detail;
    bool ok() const { return status == LogStatus::Ok; }
};

struct LogClientConfig {
    std::filesystem::path cache_dir;  // empty: no disk cache
    RequestOptions requests;
    ClientClock clock;
};

class LogClient : public LinkClient {
public:
    using Progress = TocFetcher::Progress;
    using TocDone = TocFetcher::Done;
    using Done = std::function<void(const LogResult&)>;
    using SampleHandler = std::function<void(const LogPacket&)>;

    explicit LogClient(CrtpConnection& connection, LogClientConfig config = {});

    bool fetchToc(Progress progress, TocDone done);
    std::shared_ptr<const Toc> toc() const;

    // Deletes every block on the vehicle (what cflib does on connect) and forgets all configs.
    void reset(Done done);

    // Plans and creates the blocks for `variables` (not started). `id` is set at once; `done`
    // runs when every block exists on the vehicle. `handler` (optional) gets this config's data.
    LogStatus add(const std::vector<LogVariable>& variables, uint16_t period_ms, LogConfigId& id,
                  Done done, SampleHandler handler = {});
    LogStatus start(LogConfigId id, Done done);
    LogStatus stop(LogConfigId id, Done done);
    // Deletes the config's blocks on the vehicle and forgets it.
    LogStatus remove(LogConfigId id, Done done);

    std::vector<uint8_t> blocksOf(LogConfigId id) const;
    // Variables of one block, in packet order.
    std::vector<std::string> variablesOf(uint8_t block_id) const;
    // Every config's data (in addition to the per-config handlers).
    void setSampleHandler(SampleHandler handler);

    struct Stats {
        uint64_t data_packets = 0;
        uint64_t samples = 0;
        uint64_t malformed = 0;     // wrong length for the block's layout, undecodable
        uint64_t unknown_block = 0;  // data for a block this client did not create
    };
    Stats stats() const;

    // True for replies to this client's requests and data of its blocks.
    bool handlePacket(const ns::crtp::Packet& packet) override;
    void tick() override;
    RequestQueue::Stats requestStats() const { return requests_.stats(); }

private:
    struct Var {
        std::string name;
        uint16_t var_id = 0;
        ns::crtp::LogType stored = ns::crtp::LogType::Float;
        ns::crtp::LogType sent = ns::crtp::LogType::Float;
    };
    struct Block {
        uint8_t id = 0;
        LogConfigId config = 0;
        std::vector<Var> vars;
        std::size_t bytes = 0;
    };
    struct Config {
        uint16_t period_ms = 0;
        std::vector<uint8_t> blocks;
        SampleHandler handler;
    };
    // Sends one control command per block and calls `done` once all replied (first error wins).
    void forBlocks(const std::vector<uint8_t>& blocks, Done done,
                   const std::function<ns::crtp::Packet(uint8_t)>& encode, uint8_t reply_command);
    // The steps of add(): the TOC entries of the variables (UnknownVariable/InvalidType at the
    // first bad one), whether the vehicle has room, and the bookkeeping of the new blocks.
    LogStatus resolveVariablesLocked(const std::vector<LogVariable>& variables,
                                     std::vector<Var>& vars) const;
    bool fitsOnVehicleLocked(std::size_t new_blocks, std::size_t new_vars) const;
    std::vector<Block> registerConfigLocked(LogConfigId id, Config config,
                                            const std::vector<Var>& vars,
                                            const std::vector<std::size_t>& sizes,
                                            const std::vector<std::vector<std::size_t>>& plan);
    void createBlock(const Block& block, std::shared_ptr<std::function<void(const LogResult&)>> one,
                     bool retried_exists);
    void submitControl(const ns::crtp::Packet& request, uint8_t command, uint8_t block_id,
                       std::function<void(const LogResult&)> done);

    CrtpConnection& connection_;
    LogClientConfig config_;
    RequestQueue requests_;
    TocFetcher fetcher_;

    mutable std::mutex mutex_;
    std::shared_ptr<const Toc> toc_;
    ns::crtp::TocInfo info_;
    std::map<uint8_t, Block> blocks_;
    std::map<LogConfigId, Config> configs_;
    LogConfigId next_config_ = 1;
    std::size_t ops_used_ = 0;
    TimestampUnwrapper clock_;
    SampleHandler on_samples_;
    Stats stats_;
};

}  // namespace ns::radio
