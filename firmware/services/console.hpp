#pragma once
// Port 0: console text from the vehicle. Text is buffered and sent in packets of up to 30 bytes,
// split after a newline like the stock firmware's consoleprintf. When the buffer is full, new text
// is dropped (and counted) rather than blocking the flight loop.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "firmware/services/packet_ring.hpp"

namespace ns::fw {

class Console {
public:
    static constexpr std::size_t kBufferBytes = 512;

    // Appends text; returns false if some of it did not fit.
    bool print(std::string_view text);
    // Moves buffered text into packets while the outbox has room (keeps `reserve` slots free
    // for replies).
    void flush(Outbox& out, std::size_t reserve = 8);
    std::size_t pending() const { return len_; }
    std::uint32_t droppedBytes() const { return dropped_; }
    void clear() { len_ = 0; }

private:
    char buf_[kBufferBytes]{};
    std::size_t len_ = 0;
    std::uint32_t dropped_ = 0;
};

}  // namespace ns::fw
