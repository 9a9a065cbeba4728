#include "core/crtp/console.hpp"

namespace ns::crtp {

std::optional<Packet> encodeConsole(std::string_view text) {
    Packet p;
    Writer w(p, Port::Console, 0, kLinkBitsVehicle);
    w.text(text);
    if (!w.ok()) {
        return std::nullopt;
    }
    return p;
}

Packet consoleChunk(std::string_view text, std::size_t& consumed) {
    std::size_t n = text.size() < kMaxPayload ? text.size() : kMaxPayload;
    const std::size_t nl = text.substr(0, n).find('\n');
    if (nl != std::string_view::npos) {
        n = nl + 1;
    }
    consumed = n;
    Packet p;
    Writer(p, Port::Console, 0, kLinkBitsVehicle).text(text.substr(0, n));
    return p;
}

Decoded<ConsoleText> decodeConsole(const Packet& p) {
    const DecodeError e = checkRoute(p, Port::Console, 0);
    if (e != DecodeError::Ok) {
        return decodeFail<ConsoleText>(e);
    }
    ConsoleText t;
    Reader r(p);
    r.rest(t);
    return decodeOk(t);
}

}  // namespace ns::crtp
