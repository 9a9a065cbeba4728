#pragma once
// Console text of one vehicle (port 0 channel 0, docs/crtp.md, docs/protocol.md): packets of 0..30
// bytes split anywhere, assembled into lines. "\r\n" and "\n" both end a line; bytes are passed
// through as they come (the firmware does not promise UTF-8).
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "core/crtp/packet.hpp"
#include "radio/crtp_router.hpp"

namespace ns::radio {

class ConsoleClient : public LinkClient {
public:
    using LineHandler = std::function<void(const std::string& line)>;

    // Keeps the last `history` lines for lines(). A line longer than `max_line` is cut there.
    explicit ConsoleClient(std::size_t history = 200, std::size_t max_line = 4096);

    void setLineHandler(LineHandler handler);
    std::vector<std::string> lines() const;
    std::string partial() const;  // text after the last newline
    // Emits the partial line as a line (e.g. when the link closes).
    void flush();
    uint64_t bytesReceived() const;

    bool handlePacket(const ns::crtp::Packet& packet) override;
    void tick() override {}

private:
    void emitLocked(std::vector<std::string>& out);

    std::size_t history_;
    std::size_t max_line_;
    mutable std::mutex mutex_;
    std::string partial_;
    std::deque<std::string> lines_;
    LineHandler on_line_;
    uint64_t bytes_ = 0;
};

}  // namespace ns::radio
