#include "radio/log_client.hpp"

#include <bit>

#include "core/crtp/fp16.hpp"

namespace ns::radio {
namespace {

using ns::crtp::LogControl;
using ns::crtp::LogType;

constexpr uint8_t kControlChannel = static_cast<uint8_t>(ns::crtp::LogPortChannel::Control);
constexpr uint8_t kDataChannel = static_cast<uint8_t>(ns::crtp::LogPortChannel::Data);
constexpr int64_t kRing = int64_t{1} << 24;

uint8_t cmd(LogControl c) {
    return static_cast<uint8_t>(c);
}

double decodeValue(LogType t, std::span<const uint8_t> b) {
    uint32_t r = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
        r |= static_cast<uint32_t>(b[i]) << (8 * i);
    }
    switch (t) {
        case LogType::Uint8:
        case LogType::Uint16:
        case LogType::Uint32:
            return r;
        case LogType::Int8:
            return static_cast<int8_t>(r);
        case LogType::Int16:
            return static_cast<int16_t>(r);
        case LogType::Int32:
            return static_cast<int32_t>(r);
        case LogType::Float:
            return std::bit_cast<float>(r);
        case LogType::Fp16:
            return ns::crtp::floatFromHalf(static_cast<uint16_t>(r));
    }
    return 0.0;
}

}  // namespace

const char* toString(LogStatus s) {
    switch (s) {
        case LogStatus::Ok:
            return "ok";
        case LogStatus::NoToc:
            return "no log TOC yet";
        case LogStatus::UnknownVariable:
            return "unknown log variable";
        case LogStatus::InvalidType:
            return "invalid log type";
        case LogStatus::TooManyBlocks:
            return "not enough log blocks or variable slots on the vehicle";
        case LogStatus::NoSuchConfig:
            return "no such log configuration";
        case LogStatus::InvalidPeriod:
            return "period not representable";
        case LogStatus::Rejected:
            return "refused by the vehicle";
        case LogStatus::Timeout:
            return "no reply from the vehicle";
    }
    return "?";
}

std::vector<std::vector<std::size_t>> planLogBlocks(std::span<const std::size_t> sizes,
                                                    std::size_t budget) {
    std::vector<std::vector<std::size_t>> blocks;
    std::size_t used = budget;  // forces a first block
    for (std::size_t i = 0; i < sizes.size(); ++i) {
        if (sizes[i] == 0 || sizes[i] > budget) {
            return {};
        }
        if (used + sizes[i] > budget) {
            blocks.emplace_back();
            used = 0;
        }
        blocks.back().push_back(i);
        used += sizes[i];
    }
    return blocks;
}

uint64_t TimestampUnwrapper::unwrap(uint32_t raw24) {
    const int64_t raw = static_cast<int64_t>(raw24 & 0xFFFFFFu);
    if (!started_) {
        started_ = true;
        last_ = raw;
        return static_cast<uint64_t>(raw);
    }
    // Shortest signed step on the 2^24 ring from the latest time seen.
    int64_t delta = (raw - (last_ % kRing)) % kRing;
    if (delta >= kRing / 2) {
        delta -= kRing;
    } else if (delta < -kRing / 2) {
        delta += kRing;
    }
    const int64_t v = last_ + delta;
    if (v > last_) {
        last_ = v;
    }
    return v < 0 ? 0 : static_cast<uint64_t>(v);
}

void TimestampUnwrapper::reset() {
    started_ = false;
    last_ = 0;
}

LogClient::LogClient(CrtpConnection& connection, LogClientConfig config)
    : connection_(connection),
      config_(std::move(config)),
      requests_(connection_, config_.clock ? config_.clock : steadyClientClock(), config_.requests),
      fetcher_(TocKind::Log, requests_, TocCache(config_.cache_dir)) {}

bool LogClient::fetchToc(Progress progress, TocDone done) {
    return fetcher_.start(std::move(progress), [this, done](const TocFetcher::Result& r) {
        if (r.ok) {
            std::lock_guard lock(mutex_);
            toc_ = r.toc;
            info_ = r.info;
        }
        if (done) {
            done(r);
        }
    });
}

std::shared_ptr<const Toc> LogClient::toc() const {
    std::lock_guard lock(mutex_);
    return toc_;
}

void LogClient::submitControl(const ns::crtp::Packet& request, uint8_t command, uint8_t block_id,
                              std::function<void(const LogResult&)> done) {
    const bool any_block = command == cmd(LogControl::Reset);
    requests_.submit(
        request,
        [command, block_id, any_block](const ns::crtp::Packet& p) {
            return p.is(ns::crtp::Port::Log, kControlChannel) && p.size >= 3 &&
                   p.data[0] == command && (any_block || p.data[1] == block_id);
        },
        [done](const ns::crtp::Packet* reply) {
            LogResult r;
            if (reply == nullptr) {
                r.status = LogStatus::Timeout;
            } else if (const auto d = ns::crtp::decodeLogControlReply(*reply); !d) {
                r.status = LogStatus::Rejected;
                r.detail = ns::crtp::toString(d.error);
            } else if (d->result != 0 && d->command != LogControl::Reset) {
                r.status = LogStatus::Rejected;
                r.error_code = d->result;
            }
            if (done) {
                done(r);
            }
        },
        0, static_cast<uint32_t>(block_id) + 1);
}

void LogClient::reset(Done done) {
    submitControl(ns::crtp::encodeLogReset(), cmd(LogControl::Reset), 0,
                  [this, done](const LogResult& r) {
                      if (r.ok()) {
                          std::lock_guard lock(mutex_);
                          blocks_.clear();
                          configs_.clear();
                          ops_used_ = 0;
                      }
                      if (done) {
                          done(r);
                      }
                  });
}

namespace {

// One completion for `count` block creations: `done` runs once, after the last of them, with
// the first failure (or Ok).
std::shared_ptr<std::function<void(const LogResult&)>> completionAfterAll(std::size_t count,
                                                                          LogClient::Done done) {
    struct Tally {
        std::mutex m;
        std::size_t left = 0;
        LogResult first;
    };
    auto tally = std::make_shared<Tally>();
    tally->left = count;
    return std::make_shared<std::function<void(const LogResult&)>>(
        [tally, done](const LogResult& r) {
            bool last;
            LogResult result;
            {
                std::lock_guard lock(tally->m);
                if (!r.ok() && tally->first.ok()) {
                    tally->first = r;
                }
                last = --tally->left == 0;
                result = tally->first;
            }
            if (last && done) {
                done(result);
            }
        });
}

}  // namespace

LogStatus LogClient::resolveVariablesLocked(const std::vector<LogVariable>& variables,
                                            std::vector<Var>& vars) const {
    for (const LogVariable& v : variables) {
        const TocEntry* e = toc_->find(v.name);
        if (e == nullptr) {
            return LogStatus::UnknownVariable;
        }
        Var var;
        var.name = e->fullName();
        var.var_id = e->id;
        var.stored = static_cast<LogType>(e->type);
        var.sent = v.send_as.value_or(var.stored);
        if (!ns::crtp::logTypeValid(static_cast<uint8_t>(var.sent))) {
            return LogStatus::InvalidType;
        }
        vars.push_back(std::move(var));
    }
    return LogStatus::Ok;
}

bool LogClient::fitsOnVehicleLocked(std::size_t new_blocks, std::size_t new_vars) const {
    // A TOC info of 0 means the vehicle did not say: assume the firmware's defaults.
    const std::size_t max_blocks =
        info_.max_blocks != 0 ? info_.max_blocks : ns::crtp::kLogMaxBlocks;
    const std::size_t max_ops = info_.max_ops != 0 ? info_.max_ops : ns::crtp::kLogMaxOps;
    return blocks_.size() + new_blocks <= max_blocks && ops_used_ + new_vars <= max_ops;
}

std::vector<LogClient::Block> LogClient::registerConfigLocked(
    LogConfigId id, Config config, const std::vector<Var>& vars,
    const std::vector<std::size_t>& sizes, const std::vector<std::vector<std::size_t>>& plan) {
    std::vector<Block> created;
    uint8_t next_id = 0;
    for (const auto& members : plan) {
        // The lowest block id not in use by another config.
        while (blocks_.count(next_id) != 0) {
            ++next_id;
        }
        Block b;
        b.id = next_id;
        b.config = id;
        for (std::size_t i : members) {
            b.vars.push_back(vars[i]);
            b.bytes += sizes[i];
        }
        blocks_[b.id] = b;
        config.blocks.push_back(b.id);
        created.push_back(std::move(b));
    }
    ops_used_ += vars.size();
    configs_[id] = std::move(config);
    return created;
}

LogStatus LogClient::add(const std::vector<LogVariable>& variables, uint16_t period_ms,
                         LogConfigId& id, Done done, SampleHandler handler) {
    // start() sends the legacy START in 10 ms units, where 1..4 ms would round to 0 ("sample
    // once"): refused rather than given another meaning.
    if (period_ms >= 1 && period_ms <= 4) {
        return LogStatus::InvalidPeriod;
    }
    std::vector<Block> created;
    {
        std::lock_guard lock(mutex_);
        if (!toc_) {
            return LogStatus::NoToc;
        }
        std::vector<Var> vars;
        if (const LogStatus s = resolveVariablesLocked(variables, vars); s != LogStatus::Ok) {
            return s;
        }
        std::vector<std::size_t> sizes;
        for (const Var& var : vars) {
            sizes.push_back(ns::crtp::logTypeSize(var.sent));
        }
        const auto plan = planLogBlocks(sizes);
        if (plan.empty() && !vars.empty()) {
            return LogStatus::InvalidType;
        }
        if (!fitsOnVehicleLocked(plan.size(), vars.size())) {
            return LogStatus::TooManyBlocks;
        }
        id = next_config_++;
        Config config;
        config.period_ms = period_ms;
        config.handler = std::move(handler);
        created = registerConfigLocked(id, std::move(config), vars, sizes, plan);
    }
    if (created.empty()) {
        if (done) {
            done(LogResult{});
        }
        return LogStatus::Ok;
    }
    auto one = completionAfterAll(created.size(), done);
    for (const Block& b : created) {
        createBlock(b, one, false);
    }
    return LogStatus::Ok;
}

void LogClient::createBlock(const Block& block,
                            std::shared_ptr<std::function<void(const LogResult&)>> one,
                            bool retried_exists) {
    // CREATE with the first nine variables, then APPEND the rest nine at a time, each after the
    // previous one was acknowledged.
    std::vector<ns::crtp::LogBlockVar> wire;
    for (const Var& v : block.vars) {
        wire.push_back(
            ns::crtp::LogBlockVar{ns::crtp::LogBlockVar::makeFormat(v.sent, v.stored), v.var_id});
    }
    // The chain holds itself only through the pending request's completion (weak otherwise),
    // so it is freed once the last reply is handled.
    auto step = std::make_shared<std::function<void(std::size_t)>>();
    const uint8_t bid = block.id;
    std::weak_ptr<std::function<void(std::size_t)>> weak = step;
    *step = [this, wire, bid, one, weak, block, retried_exists](std::size_t offset) {
        auto self = weak.lock();
        const std::size_t n = std::min(ns::crtp::kLogMaxVarsPerPacket, wire.size() - offset);
        const std::span<const ns::crtp::LogBlockVar> chunk(wire.data() + offset, n);
        const bool first = offset == 0;
        const auto packet = first ? ns::crtp::encodeLogCreateBlock(bid, chunk)
                                  : ns::crtp::encodeLogAppendBlock(bid, chunk);
        const uint8_t c = cmd(first ? LogControl::CreateBlockV2 : LogControl::AppendBlockV2);
        submitControl(*packet, c, bid,
                      [this, offset, n, total = wire.size(), self, one, block, retried_exists,
                       first](const LogResult& r) {
                          if (first && !retried_exists && r.status == LogStatus::Rejected &&
                              r.error_code == ns::crtp::kLogErrExist) {
                              // Left over from an earlier session: delete it and start again.
                              submitControl(ns::crtp::encodeLogDeleteBlock(block.id),
                                            cmd(LogControl::DeleteBlock), block.id,
                                            [this, block, one](const LogResult&) {
                                                createBlock(block, one, true);
                                            });
                              return;
                          }
                          if (!r.ok() || offset + n >= total) {
                              (*one)(r);
                              return;
                          }
                          (*self)(offset + n);
                      });
    };
    (*step)(0);
}

void LogClient::forBlocks(const std::vector<uint8_t>& blocks, Done done,
                          const std::function<ns::crtp::Packet(uint8_t)>& encode,
                          uint8_t reply_command) {
    if (blocks.empty()) {
        if (done) {
            done(LogResult{});
        }
        return;
    }
    auto one = completionAfterAll(blocks.size(), done);
    for (uint8_t b : blocks) {
        submitControl(encode(b), reply_command, b, [one](const LogResult& r) { (*one)(r); });
    }
}

LogStatus LogClient::start(LogConfigId id, Done done) {
    std::vector<uint8_t> blocks;
    uint16_t period = 0;
    {
        std::lock_guard lock(mutex_);
        const auto it = configs_.find(id);
        if (it == configs_.end()) {
            return LogStatus::NoSuchConfig;
        }
        blocks = it->second.blocks;
        period = it->second.period_ms;
    }
    // Legacy START (10 ms units, what cflib sends) where it can express the period, START_V2
    // (plain ms) for longer ones.
    const bool legacy = period <= 2554;
    forBlocks(
        blocks, std::move(done),
        [period, legacy](uint8_t b) {
            return legacy ? *ns::crtp::encodeLogStartBlock(b, period)
                          : ns::crtp::encodeLogStartBlockV2(b, period);
        },
        cmd(legacy ? LogControl::StartBlock : LogControl::StartBlockV2));
    return LogStatus::Ok;
}

LogStatus LogClient::stop(LogConfigId id, Done done) {
    std::vector<uint8_t> blocks;
    {
        std::lock_guard lock(mutex_);
        const auto it = configs_.find(id);
        if (it == configs_.end()) {
            return LogStatus::NoSuchConfig;
        }
        blocks = it->second.blocks;
    }
    forBlocks(
        blocks, std::move(done), [](uint8_t b) { return ns::crtp::encodeLogStopBlock(b); },
        cmd(LogControl::StopBlock));
    return LogStatus::Ok;
}

LogStatus LogClient::remove(LogConfigId id, Done done) {
    std::vector<uint8_t> blocks;
    {
        std::lock_guard lock(mutex_);
        const auto it = configs_.find(id);
        if (it == configs_.end()) {
            return LogStatus::NoSuchConfig;
        }
        blocks = it->second.blocks;
        for (uint8_t b : blocks) {
            const auto bit = blocks_.find(b);
            if (bit != blocks_.end()) {
                ops_used_ -= std::min(ops_used_, bit->second.vars.size());
                blocks_.erase(bit);
            }
        }
        configs_.erase(it);
    }
    forBlocks(
        blocks, std::move(done), [](uint8_t b) { return ns::crtp::encodeLogDeleteBlock(b); },
        cmd(LogControl::DeleteBlock));
    return LogStatus::Ok;
}

std::vector<uint8_t> LogClient::blocksOf(LogConfigId id) const {
    std::lock_guard lock(mutex_);
    const auto it = configs_.find(id);
    return it == configs_.end() ? std::vector<uint8_t>{} : it->second.blocks;
}

std::vector<std::string> LogClient::variablesOf(uint8_t block_id) const {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    const auto it = blocks_.find(block_id);
    if (it != blocks_.end()) {
        for (const Var& v : it->second.vars) {
            out.push_back(v.name);
        }
    }
    return out;
}

void LogClient::setSampleHandler(SampleHandler handler) {
    std::lock_guard lock(mutex_);
    on_samples_ = std::move(handler);
}

LogClient::Stats LogClient::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

bool LogClient::handlePacket(const ns::crtp::Packet& packet) {
    if (packet.port() != ns::crtp::Port::Log) {
        return false;
    }
    if (packet.channel() != kDataChannel) {
        return requests_.handle(packet);
    }
    LogPacket out;
    SampleHandler global;
    SampleHandler own;
    {
        std::lock_guard lock(mutex_);
        const auto d = ns::crtp::decodeLogData(packet);
        if (!d) {
            ++stats_.malformed;
            return true;
        }
        const auto it = blocks_.find(d->block_id);
        if (it == blocks_.end()) {
            ++stats_.unknown_block;
            return false;  // maybe another client's block
        }
        const Block& b = it->second;
        const auto values = d->values.view();
        if (values.size() != b.bytes) {
            ++stats_.malformed;
            return true;
        }
        out.config = b.config;
        out.block_id = b.id;
        out.timestamp_ms = clock_.unwrap(d->timestamp_ms);
        std::size_t pos = 0;
        for (const Var& v : b.vars) {
            const std::size_t n = ns::crtp::logTypeSize(v.sent);
            out.samples.push_back(LogVariableSample{v.name, out.timestamp_ms,
                                                    decodeValue(v.sent, values.subspan(pos, n))});
            pos += n;
        }
        ++stats_.data_packets;
        stats_.samples += out.samples.size();
        global = on_samples_;
        if (const auto c = configs_.find(b.config); c != configs_.end()) {
            own = c->second.handler;
        }
    }
    if (own) {
        own(out);
    }
    if (global) {
        global(out);
    }
    return true;
}

void LogClient::tick() {
    requests_.tick();
}

}  // namespace ns::radio
