#include "firmware/services/console.hpp"

#include <cstring>

#include "core/crtp/console.hpp"

namespace ns::fw {

bool Console::print(std::string_view text) {
    const std::size_t room = kBufferBytes - len_;
    const std::size_t n = text.size() < room ? text.size() : room;
    std::memcpy(buf_ + len_, text.data(), n);
    len_ += n;
    if (n < text.size()) {
        dropped_ += static_cast<std::uint32_t>(text.size() - n);
        return false;
    }
    return true;
}

void Console::flush(Outbox& out, std::size_t reserve) {
    while (len_ > 0 && out.space() > reserve) {
        std::size_t used = 0;
        const crtp::Packet p = crtp::consoleChunk(std::string_view(buf_, len_), used);
        if (used == 0) {
            break;
        }
        out.push(p);
        std::memmove(buf_, buf_ + used, len_ - used);
        len_ -= used;
    }
}

}  // namespace ns::fw
