#pragma once
// Port 5, logging (TOC v2), docs/crtp.md, docs/protocol.md The TOC is every telemetry variable of
// the flight stack (firmware/telemetry.hpp, float) followed by the services' variables
// (service_log.hpp, typed). Blocks as the stock firmware keeps them: at most 16 blocks and 128
// variable slots in fixed pools, ≤ 26 data bytes per block; create / append / delete / start
// (10 ms units, or ms with v2) / stop / reset; data packets carry the block id, a 24-bit
// millisecond timestamp and the values converted to the requested types.
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "core/crtp/log.hpp"
#include "firmware/services/crtp_service.hpp"
#include "firmware/services/service_log.hpp"
#include "firmware/telemetry.hpp"

namespace ns::fw {

class LogTable {
public:
    LogTable();
    std::size_t count() const { return logVarCount() + serviceLogCount(); }
    bool valid(std::uint16_t id) const { return id < count(); }
    const char* group(std::uint16_t id) const;
    const char* name(std::uint16_t id) const;
    crtp::LogType storage(std::uint16_t id) const;
    std::uint32_t crc() const { return crc_; }
    // -1 if unknown.
    int find(const char* group, const char* name) const;

    // Appends the value of `id` converted to `send`; returns the bytes written (0 if none).
    std::size_t sample(std::uint16_t id, crtp::LogType send, const TelemetryFrame& tel,
                       const ServiceLogFrame& svc, std::span<std::uint8_t> out) const;

private:
    std::uint32_t crc_ = 0;
};

class LogService final : public CrtpService {
public:
    LogService(Outbox& out, const LogTable& table, const TelemetryFrame& tel,
               const ServiceLogFrame& svc);

    crtp::Port port() const override { return crtp::Port::Log; }
    void handle(const crtp::Packet& in) override;
    void tick(std::uint32_t now_ms) override;

    // Deletes every block (the RESET command, and what the firmware does when the link drops).
    void reset();
    std::size_t blocksInUse() const;
    std::size_t opsInUse() const { return ops_used_; }
    std::uint32_t packetsSent() const { return sent_; }
    std::uint32_t packetsDropped() const { return dropped_; }

private:
    struct Op {
        std::uint16_t var = 0;
        crtp::LogType send = crtp::LogType::Float;
    };
    struct Block {
        bool used = false;
        std::uint8_t id = 0;
        bool running = false;
        bool single_shot = false;
        std::uint16_t period_ms = 0;
        std::uint32_t next_ms = 0;
        std::uint8_t bytes = 0;
        std::uint8_t count = 0;
        std::array<Op, crtp::kLogMaxBlockBytes> ops{};  // one byte per var at least
    };

    void handleToc(const crtp::Packet& in);
    void handleControl(const crtp::Packet& in);
    // The command's result code (0 or an errno), or nothing for a malformed packet.
    std::optional<std::uint8_t> runControl(crtp::LogControl command, const crtp::Packet& in);
    std::uint8_t deleteBlock(std::uint8_t id);
    std::uint8_t stopBlock(std::uint8_t id);
    Block* findBlock(std::uint8_t id);
    std::uint8_t create(const crtp::LogBlockVars& v);
    std::uint8_t append(const crtp::LogBlockVars& v);
    std::uint8_t start(std::uint8_t id, std::uint16_t period_ms);
    void send(Block& b, std::uint32_t now_ms);
    void release(Block& b);

    const LogTable& table_;
    const TelemetryFrame& tel_;
    const ServiceLogFrame& svc_;
    std::array<Block, crtp::kLogMaxBlocks> blocks_{};
    std::size_t ops_used_ = 0;
    std::uint32_t now_ms_ = 0;
    std::uint32_t sent_ = 0;
    std::uint32_t dropped_ = 0;
};

}  // namespace ns::fw
