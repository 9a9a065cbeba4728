#pragma once
// A small stand-in for the vehicle's CRTP services (param and log TOC v2, param read/write with
// echo, value-updated pushes, log blocks with periodic data, console), written from the protocol
// reference (docs/crtp.md, docs/protocol.md) so the ground clients can be tested before and
// independently of the firmware's services. Plus two transports for it: a direct CrtpConnection
// with a virtual clock (FakeConnection) and, in radio_vehicle.hpp, a vehicle on the emulated air.
#include <atomic>
#include <chrono>
#include <cstring>
#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/crtp/console.hpp"
#include "core/crtp/crc32.hpp"
#include "core/crtp/log.hpp"
#include "core/crtp/param.hpp"
#include "radio/crtp_connection.hpp"
#include "radio/crtp_router.hpp"

namespace fake {

using ns::crtp::Packet;
using ns::crtp::Port;

struct FakeParam {
    std::string group, name;
    uint8_t type = ns::crtp::param_type::kFloat;
    ns::crtp::ParamValue value;
};

struct FakeLogVar {
    std::string group, name;
    ns::crtp::LogType type = ns::crtp::LogType::Float;
    float value = 0.0f;
};

inline ns::crtp::ParamValue floatValue(float f) {
    ns::crtp::ParamValue v;
    v.size = 4;
    std::memcpy(v.bytes.data(), &f, 4);
    return v;
}
inline ns::crtp::ParamValue intValue(int64_t x, std::size_t n) {
    ns::crtp::ParamValue v;
    v.size = static_cast<uint8_t>(n);
    for (std::size_t i = 0; i < n; ++i) {
        v.bytes[i] = static_cast<uint8_t>(static_cast<uint64_t>(x) >> (8 * i));
    }
    return v;
}

class FakeServices {
public:
    std::vector<FakeParam> params;
    std::vector<FakeLogVar> log_vars;
    uint32_t boot_offset_ms = 0;  // added to the clock the log timestamps come from

    // Counters the tests look at.
    int param_toc_info_requests = 0;
    int param_toc_item_requests = 0;
    int log_toc_item_requests = 0;
    int param_writes = 0;
    int drop_param_write_replies = 0;  // swallow this many write echoes (retry tests)
    std::vector<Packet> uplink;     // everything the vehicle got

    static uint32_t crcOf(const std::vector<std::pair<uint8_t, std::string>>& items) {
        uint32_t crc = 0;
        for (const auto& [t, n] : items) {
            crc = ns::crtp::tocCrcAppend(crc, t, n);
        }
        return crc;
    }
    uint32_t paramCrc() const {
        std::vector<std::pair<uint8_t, std::string>> items;
        for (const auto& p : params) {
            items.emplace_back(p.type, p.group + "." + p.name);
        }
        return crcOf(items);
    }
    uint32_t logCrc() const {
        std::vector<std::pair<uint8_t, std::string>> items;
        for (const auto& v : log_vars) {
            items.emplace_back(static_cast<uint8_t>(v.type), v.group + "." + v.name);
        }
        return crcOf(items) ^ 0x5A5A5A5Au;
    }
    FakeParam* param(const std::string& full) {
        for (auto& p : params) {
            if (p.group + "." + p.name == full) {
                return &p;
            }
        }
        return nullptr;
    }
    FakeLogVar* logVar(const std::string& full) {
        for (auto& v : log_vars) {
            if (v.group + "." + v.name == full) {
                return &v;
            }
        }
        return nullptr;
    }

    // The vehicle changes a parameter itself: the firmware pushes VALUE_UPDATED.
    std::optional<Packet> pushParam(const std::string& full, const ns::crtp::ParamValue& v) {
        for (std::size_t i = 0; i < params.size(); ++i) {
            if (params[i].group + "." + params[i].name == full) {
                params[i].value = v;
                return ns::crtp::encodeParamValueUpdated(static_cast<uint16_t>(i), v);
            }
        }
        return std::nullopt;
    }

    std::vector<Packet> handle(const Packet& p) {
        uplink.push_back(p);
        std::vector<Packet> out;
        if (p.port() == Port::Param) {
            handleParam(p, out);
        } else if (p.port() == Port::Log) {
            handleLog(p, out);
        }
        return out;
    }

    struct Block {
        std::vector<std::pair<ns::crtp::LogType, uint16_t>> vars;  // send type, var id
        std::size_t bytes = 0;
        uint16_t period_ms = 0;
        bool running = false;
        uint64_t next_ms = 0;
    };
    std::map<uint8_t, Block> blocks;

    // Data packets of every running block that is due at `now_ms`.
    std::vector<Packet> produce(uint64_t now_ms) {
        std::vector<Packet> out;
        for (auto& [id, b] : blocks) {
            if (!b.running || now_ms < b.next_ms) {
                continue;
            }
            b.next_ms = now_ms + std::max<uint16_t>(b.period_ms, 1);
            std::array<uint8_t, 26> buf{};
            std::size_t pos = 0;
            for (const auto& [t, var] : b.vars) {
                pos += ns::crtp::putLogValue(t, log_vars[var].value,
                                             std::span<uint8_t>(buf.data() + pos, 26 - pos));
            }
            out.push_back(*ns::crtp::encodeLogData(id,
                                                   static_cast<uint32_t>(now_ms + boot_offset_ms),
                                                   std::span<const uint8_t>(buf.data(), pos)));
        }
        return out;
    }

private:
    void handleParam(const Packet& p, std::vector<Packet>& out) {
        using namespace ns::crtp;
        if (p.channel() == 0) {
            if (decodeParamTocInfoRequest(p)) {
                ++param_toc_info_requests;
                out.push_back(encodeParamTocInfo(static_cast<uint16_t>(params.size()), paramCrc()));
            } else if (auto id = decodeParamTocItemRequest(p)) {
                ++param_toc_item_requests;
                if (*id >= params.size()) {
                    out.push_back(encodeParamTocItemNotFound());
                    return;
                }
                TocItem item;
                item.id = *id;
                item.type = params[*id].type;
                item.group.assign(params[*id].group);
                item.name.assign(params[*id].name);
                out.push_back(*encodeParamTocItem(item));
            }
        } else if (p.channel() == 1) {
            if (auto id = decodeParamReadRequest(p)) {
                if (*id >= params.size()) {
                    out.push_back(encodeParamReadError(*id));
                } else {
                    out.push_back(*encodeParamReadReply(*id, params[*id].value));
                }
            }
        } else if (p.channel() == 2) {
            if (auto w = decodeParamWrite(p)) {
                ++param_writes;
                if (w->id >= params.size()) {
                    out.push_back(encodeParamWriteNotFound(w->id));
                    return;
                }
                FakeParam& fp = params[w->id];
                if (paramReadOnly(fp.type) || w->value.size != paramValueSize(fp.type)) {
                    return;  // read-only: the firmware stays silent
                }
                fp.value = w->value;
                if (drop_param_write_replies > 0) {
                    --drop_param_write_replies;
                    return;
                }
                out.push_back(paramWriteReply(p));
            }
        }
    }

    void handleLog(const Packet& p, std::vector<Packet>& out) {
        using namespace ns::crtp;
        if (p.channel() == 0) {
            if (decodeLogTocInfoRequest(p)) {
                TocInfo info;
                info.count = static_cast<uint16_t>(log_vars.size());
                info.crc = logCrc();
                info.max_blocks = kLogMaxBlocks;
                info.max_ops = kLogMaxOps;
                out.push_back(encodeLogTocInfo(info));
            } else if (auto id = decodeLogTocItemRequest(p)) {
                ++log_toc_item_requests;
                if (*id >= log_vars.size()) {
                    out.push_back(encodeLogTocItemNotFound());
                    return;
                }
                TocItem item;
                item.id = *id;
                item.type = static_cast<uint8_t>(log_vars[*id].type);
                item.group.assign(log_vars[*id].group);
                item.name.assign(log_vars[*id].name);
                out.push_back(*encodeLogTocItem(item));
            }
            return;
        }
        if (p.channel() != 1 || p.size < 1) {
            return;
        }
        auto reply = [&](LogControl c, uint8_t id, uint8_t result) {
            out.push_back(encodeLogControlReply(LogControlReply{c, id, result}));
        };
        const auto c = static_cast<LogControl>(p.data[0]);
        switch (c) {
            case LogControl::CreateBlockV2:
            case LogControl::AppendBlockV2: {
                const auto m = c == LogControl::CreateBlockV2 ? decodeLogCreateBlock(p)
                                                              : decodeLogAppendBlock(p);
                if (!m) {
                    return;
                }
                if (c == LogControl::CreateBlockV2) {
                    if (blocks.count(m->block_id) != 0) {
                        reply(c, m->block_id, kLogErrExist);
                        return;
                    }
                    blocks[m->block_id] = Block{};
                } else if (blocks.count(m->block_id) == 0) {
                    reply(c, m->block_id, kLogErrNoEnt);
                    return;
                }
                Block& b = blocks[m->block_id];
                for (std::size_t i = 0; i < m->count; ++i) {
                    const auto& v = m->vars[i];
                    if (v.var_id >= log_vars.size()) {
                        reply(c, m->block_id, kLogErrNoEnt);
                        return;
                    }
                    const std::size_t n = logTypeSize(v.sendType());
                    if (b.bytes + n > kLogMaxBlockBytes) {
                        reply(c, m->block_id, kLogErrTooBig);
                        return;
                    }
                    b.vars.emplace_back(v.sendType(), v.var_id);
                    b.bytes += n;
                }
                reply(c, m->block_id, 0);
                return;
            }
            case LogControl::StartBlock:
            case LogControl::StartBlockV2: {
                const auto m =
                    c == LogControl::StartBlock ? decodeLogStartBlock(p) : decodeLogStartBlockV2(p);
                if (!m) {
                    return;
                }
                auto it = blocks.find(m->block_id);
                if (it == blocks.end()) {
                    reply(c, m->block_id, kLogErrNoEnt);
                    return;
                }
                it->second.period_ms = m->period_ms;
                it->second.running = true;
                it->second.next_ms = 0;
                reply(c, m->block_id, 0);
                return;
            }
            case LogControl::StopBlock:
            case LogControl::DeleteBlock: {
                const auto id =
                    c == LogControl::StopBlock ? decodeLogStopBlock(p) : decodeLogDeleteBlock(p);
                if (!id) {
                    return;
                }
                auto it = blocks.find(*id);
                if (it == blocks.end()) {
                    reply(c, *id, kLogErrNoEnt);
                    return;
                }
                if (c == LogControl::StopBlock) {
                    it->second.running = false;
                } else {
                    blocks.erase(it);
                }
                reply(c, *id, 0);
                return;
            }
            case LogControl::Reset:
                blocks.clear();
                reply(c, 0, 0);
                return;
        }
    }
};

// A CrtpConnection straight into FakeServices with a virtual clock: sent packets are handled on
// pump(), replies are delivered `latency` later; replies can be dropped at random.
class FakeConnection : public ns::radio::CrtpConnection {
public:
    explicit FakeConnection(FakeServices& services, double reply_loss = 0.0, uint64_t seed = 3)
        : services_(services), loss_(reply_loss), rng_(seed) {}

    std::chrono::nanoseconds latency{std::chrono::milliseconds(2)};
    std::chrono::nanoseconds now{0};
    int sent = 0;
    bool refuse_sends = false;

    ns::radio::ClientClock clock() {
        return [this] { return now; };
    }

    bool send(const Packet& packet, ns::radio::Priority) override {
        std::lock_guard lock(m_);
        if (refuse_sends) {
            return false;
        }
        ++sent;
        up_.push_back(packet);
        return true;
    }
    void setReceiveHandler(std::function<void(const Packet&)> h) override {
        std::lock_guard lock(m_);
        handler_ = std::move(h);
    }
    std::optional<Packet> receive(std::chrono::milliseconds) override { return std::nullopt; }
    ns::radio::LinkState state() const override { return ns::radio::LinkState::Connected; }
    ns::radio::LinkStats stats() const override { return {}; }
    std::string uri() const override { return "fake://0"; }

    // Pushes a packet from the vehicle (console text, value updates).
    void vehicleSends(const Packet& p) {
        std::lock_guard lock(m_);
        down_.push_back({now + latency, p});
    }

    // Advances the clock by dt in 1 ms steps, running the vehicle and delivering replies.
    void pump(std::chrono::nanoseconds dt, const std::function<void()>& each_ms = {}) {
        const auto end = now + dt;
        while (now < end) {
            now += std::chrono::milliseconds(1);
            std::deque<Packet> up;
            {
                std::lock_guard lock(m_);
                up.swap(up_);
            }
            for (const auto& p : up) {
                for (const auto& r : services_.handle(p)) {
                    queueReply(r);
                }
            }
            for (const auto& d : services_.produce(static_cast<uint64_t>(now.count() / 1000000))) {
                queueReply(d);
            }
            std::vector<Packet> due;
            std::function<void(const Packet&)> h;
            {
                std::lock_guard lock(m_);
                while (!down_.empty() && down_.front().first <= now) {
                    due.push_back(down_.front().second);
                    down_.pop_front();
                }
                h = handler_;
            }
            for (const auto& p : due) {
                if (h) {
                    h(p);
                }
            }
            if (each_ms) {
                each_ms();
            }
        }
    }

private:
    void queueReply(const Packet& p) {
        std::lock_guard lock(m_);
        if (loss_ > 0.0 && std::uniform_real_distribution<double>(0, 1)(rng_) < loss_) {
            return;
        }
        down_.push_back({now + latency, p});
    }

    FakeServices& services_;
    double loss_;
    std::mt19937_64 rng_;
    std::mutex m_;
    std::deque<Packet> up_;
    std::deque<std::pair<std::chrono::nanoseconds, Packet>> down_;
    std::function<void(const Packet&)> handler_;
};

// A standard little parameter/log table.
inline FakeServices standardVehicle() {
    using namespace ns::crtp::param_type;
    FakeServices s;
    s.params = {
        {"pid_rate", "roll_kp", kFloat, floatValue(250.0f)},
        {"pid_rate", "roll_ki", kFloat, floatValue(500.0f)},
        {"stabilizer", "controller", kUint8, intValue(1, 1)},
        {"stabilizer", "stop", kUint8, intValue(0, 1)},
        {"hlCommander", "groupmask", kUint8, intValue(0, 1)},
        {"deck", "bcLoco", static_cast<uint8_t>(kUint8 | kReadOnly), intValue(0, 1)},
        {"ctrl", "offset", kInt16, intValue(-7, 2)},
        {"ctrl", "counter", kUint32, intValue(123456, 4)},
    };
    s.log_vars = {
        {"stateEstimate", "x", ns::crtp::LogType::Float, 1.5f},
        {"stateEstimate", "y", ns::crtp::LogType::Float, -2.25f},
        {"stateEstimate", "z", ns::crtp::LogType::Float, 0.75f},
        {"pm", "vbat", ns::crtp::LogType::Float, 3.9f},
        {"supervisor", "info", ns::crtp::LogType::Uint16, 27.0f},
        {"radio", "rssi", ns::crtp::LogType::Uint8, 42.0f},
        {"motor", "m1", ns::crtp::LogType::Int32, -1234.0f},
    };
    return s;
}

// A fresh directory under the system temp dir, removed afterwards.
class TempDir {
public:
    TempDir() {
        static std::atomic<int> n{0};
        path_ = std::filesystem::temp_directory_path() /
                ("nanoswarm_ground_test_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace fake
