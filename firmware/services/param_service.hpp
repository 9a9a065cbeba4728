#pragma once
// Port 2, parameters (TOC v2, 16-bit ids), docs/crtp.md, docs/protocol.md: TOC info + CRC and
// items, read, write (echo; unknown id → [id, ENOENT]; read-only → no reply), set-by-name, extended
// type and default value (misc v2), and VALUE_UPDATED pushes whenever the firmware itself changes a
// parameter (e.g. the ground calibration of q_bm or a controller preset).
//
// One deviation from the stock firmware, which stores whatever it is sent: a value outside the
// table's limits is refused, and the write reply then carries the value actually kept, so a
// client that updates its cache from the reply (cflib does) stays right. In flight, a change
// to a ground-only parameter or beyond a gain's flight band (firmware/params.hpp,
// checkFlightWrite) is refused the same way, with a console line saying why; set-by-name
// answers it with EACCES, as the stock firmware does for a read-only parameter.
#include <array>
#include <cstdint>

#include "firmware/services/console.hpp"
#include "firmware/services/crtp_service.hpp"
#include "firmware/services/param_table.hpp"

namespace ns::fw {

class ParamService final : public CrtpService {
public:
    static constexpr std::size_t kMaxParams = 320;

    ParamService(Outbox& out, ParamTable& table);

    crtp::Port port() const override { return crtp::Port::Param; }
    void handle(const crtp::Packet& in) override;
    void tick(std::uint32_t now_ms) override;

    ParamTable& table() { return table_; }
    // Where refusals in flight are explained (the vehicle console); none: silent.
    void setConsole(Console* console) { console_ = console; }
    std::uint32_t valueUpdatesSent() const { return updates_sent_; }
    // Take the current values as known to the host (no pushes for them).
    void resync();

private:
    void handleToc(const crtp::Packet& in);
    void handleRead(const crtp::Packet& in);
    void handleWrite(const crtp::Packet& in);
    void handleMisc(const crtp::Packet& in);
    void remember(std::uint16_t id);
    void explainRefusal(std::uint16_t id);

    ParamTable& table_;
    Console* console_ = nullptr;
    std::array<std::uint32_t, kMaxParams> shadow_{};
    std::array<bool, kMaxParams> pending_{};
    std::size_t pending_count_ = 0;  // the push loop runs only when something is pending
    std::size_t scan_next_ = 0;      // next parameter the sliced scan compares
    std::uint32_t updates_sent_ = 0;
};

}  // namespace ns::fw
