#include "radio/uri.hpp"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <vector>

namespace ns::radio {
namespace {

constexpr std::string_view kRadio = "radio://";
constexpr std::string_view kRadioBroadcast = "radiobroadcast://";
constexpr std::string_view kUdp = "udp://";
constexpr std::string_view kUsb = "usb://";

[[noreturn]] void fail(std::string_view text, const std::string& why) {
    throw UriError("invalid URI '" + std::string(text) + "': " + why);
}

bool allDigits(std::string_view s) {
    if (s.empty()) {
        return false;
    }
    for (char c : s) {
        if (!std::isdigit(static_cast<unsigned char>(c))) {
            return false;
        }
    }
    return true;
}

bool allHex(std::string_view s) {
    if (s.empty()) {
        return false;
    }
    for (char c : s) {
        if (!std::isxdigit(static_cast<unsigned char>(c))) {
            return false;
        }
    }
    return true;
}

bool allAlnum(std::string_view s) {
    if (s.empty()) {
        return false;
    }
    for (char c : s) {
        if (!std::isalnum(static_cast<unsigned char>(c))) {
            return false;
        }
    }
    return true;
}

std::optional<unsigned long> toUnsigned(std::string_view s) {
    if (!allDigits(s) || s.size() > 9) {
        return std::nullopt;
    }
    unsigned long v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc{} || r.ptr != s.data() + s.size()) {
        return std::nullopt;
    }
    return v;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t pos = s.find(sep, start);
        if (pos == std::string_view::npos) {
            parts.push_back(s.substr(start));
            return parts;
        }
        parts.push_back(s.substr(start, pos - start));
        start = pos + 1;
    }
}

std::string upper(std::string_view s) {
    std::string out(s);
    for (char& c : out) {
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return out;
}

DongleSelector parseDongle(std::string_view text, std::string_view d) {
    DongleSelector sel;
    if (d == "*") {
        sel.kind = DongleSelector::Kind::Any;
        return sel;
    }
    // cflib: fewer than 10 digits is an index, anything else a dongle serial.
    if (allDigits(d) && d.size() < 10) {
        sel.kind = DongleSelector::Kind::Index;
        sel.index = static_cast<unsigned>(*toUnsigned(d));
        return sel;
    }
    if (!allAlnum(d)) {
        fail(text, "dongle '" + std::string(d) + "' is neither an index, a serial nor '*'");
    }
    sel.kind = DongleSelector::Kind::Serial;
    sel.serial = upper(d);
    return sel;
}

uint8_t parseChannel(std::string_view text, std::string_view c) {
    const auto v = toUnsigned(c);
    if (!v) {
        fail(text, "channel '" + std::string(c) + "' is not a number");
    }
    if (*v > kMaxChannel) {
        fail(text, "channel " + std::to_string(*v) + " out of range 0..125");
    }
    return static_cast<uint8_t>(*v);
}

DataRate parseRate(std::string_view text, std::string_view r) {
    const auto rate = dataRateFromString(r);
    if (!rate) {
        fail(text, "data rate '" + std::string(r) + "' is not one of 250K, 1M, 2M");
    }
    return *rate;
}

bool parseBoolFlag(std::string_view text, std::string_view key, std::string_view value) {
    if (value == "0") {
        return false;
    }
    if (value == "1") {
        return true;
    }
    fail(text, "flag " + std::string(key) + "=" + std::string(value) + " must be 0 or 1");
}

UriFlags parseFlags(std::string_view text, std::string_view query) {
    UriFlags flags;
    if (query.empty()) {
        fail(text, "empty flag list after '?'");
    }
    for (std::string_view kv : split(query, '&')) {
        const std::size_t eq = kv.find('=');
        if (eq == std::string_view::npos || eq == 0) {
            fail(text, "flag '" + std::string(kv) + "' is not key=value");
        }
        const std::string_view key = kv.substr(0, eq);
        const std::string_view value = kv.substr(eq + 1);
        std::optional<bool>* target = nullptr;
        if (key == "safelink") {
            target = &flags.safelink;
        } else if (key == "autoping") {
            target = &flags.autoping;
        } else if (key == "ackfilter") {
            target = &flags.ackfilter;
        } else if (key == "broadcast") {
            target = &flags.broadcast;
        } else if (key == "rate_limit") {
            if (flags.rate_limit) {
                fail(text, "flag rate_limit given twice");
            }
            const auto v = toUnsigned(value);
            if (!v || *v == 0) {
                fail(text, "rate_limit '" + std::string(value) + "' must be a positive integer");
            }
            flags.rate_limit = static_cast<unsigned>(*v);
            continue;
        } else {
            fail(text, "unknown flag '" + std::string(key) +
                           "' (known: safelink, autoping, ackfilter, broadcast, rate_limit)");
        }
        if (target->has_value()) {
            fail(text, "flag " + std::string(key) + " given twice");
        }
        *target = parseBoolFlag(text, key, value);
    }
    return flags;
}

Uri parseRadio(std::string_view text, std::string_view rest, bool broadcast_scheme) {
    Uri uri;
    uri.scheme = broadcast_scheme ? UriScheme::RadioBroadcast : UriScheme::Radio;
    std::string_view query;
    if (const std::size_t q = rest.find('?'); q != std::string_view::npos) {
        query = rest.substr(q + 1);
        rest = rest.substr(0, q);
        if (broadcast_scheme) {
            fail(text, "radiobroadcast:// takes no flags");
        }
        uri.flags = parseFlags(text, query);
    }
    if (!rest.empty() && rest.back() == '/') {
        rest.remove_suffix(1);  // cflib strips a trailing slash
    }
    const auto parts = split(rest, '/');
    if (parts[0].empty()) {
        fail(text, "missing dongle (index, serial or '*')");
    }
    if (parts.size() > (broadcast_scheme ? 3u : 4u)) {
        fail(text, broadcast_scheme ? "expected radiobroadcast://<dongle>/<channel>/<rate>"
                                    : "expected radio://<dongle>/<channel>/<rate>/<address>");
    }
    uri.dongle = parseDongle(text, parts[0]);
    if (parts.size() > 1) {
        uri.channel = parseChannel(text, parts[1]);
    } else if (broadcast_scheme) {
        fail(text, "radiobroadcast:// needs a channel and a data rate");
    }
    if (parts.size() > 2) {
        uri.data_rate = parseRate(text, parts[2]);
    } else if (broadcast_scheme) {
        fail(text, "radiobroadcast:// needs a data rate");
    }
    if (broadcast_scheme) {
        uri.address = kBroadcastAddress;
        return uri;
    }
    if (parts.size() > 3) {
        const std::string_view a = parts[3];
        if (a == "*") {
            uri.address_wildcard = true;
        } else if (!allHex(a)) {
            fail(text, "address '" + std::string(a) + "' is not hexadecimal");
        } else if (a.size() > 10) {
            fail(text, "address '" + std::string(a) + "' longer than 5 bytes (10 hex digits)");
        } else {
            uint64_t v = 0;
            std::from_chars(a.data(), a.data() + a.size(), v, 16);
            uri.address = v;
        }
    }
    return uri;
}

Uri parseUdp(std::string_view text, std::string_view rest) {
    Uri uri;
    uri.scheme = UriScheme::Udp;
    if (rest.empty()) {
        fail(text, "missing host (udp://<host>:<port>)");
    }
    std::string_view host;
    std::string_view port;
    if (rest.front() == '[') {
        const std::size_t close = rest.find(']');
        if (close == std::string_view::npos) {
            fail(text, "unterminated IPv6 address");
        }
        host = rest.substr(1, close - 1);
        const std::string_view after = rest.substr(close + 1);
        if (!after.empty()) {
            if (after.front() != ':') {
                fail(text, "expected ':' after ']'");
            }
            port = after.substr(1);
            if (port.empty()) {
                fail(text, "empty port");
            }
        }
    } else {
        const std::size_t colon = rest.rfind(':');
        if (colon != std::string_view::npos) {
            if (rest.find(':') != colon) {
                fail(text, "IPv6 hosts must be written in brackets: udp://[::1]:19850");
            }
            host = rest.substr(0, colon);
            port = rest.substr(colon + 1);
            if (port.empty()) {
                fail(text, "empty port");
            }
        } else {
            host = rest;
        }
    }
    if (host.empty()) {
        fail(text, "missing host (udp://<host>:<port>)");
    }
    for (char c : host) {
        const auto u = static_cast<unsigned char>(c);
        if (!(std::isalnum(u) || c == '.' || c == '-' || c == ':' || c == '_')) {
            fail(text, "host '" + std::string(host) + "' contains '" + std::string(1, c) + "'");
        }
    }
    uri.host = std::string(host);
    if (!port.empty()) {
        const auto v = toUnsigned(port);
        if (!v || *v == 0 || *v > 65535) {
            fail(text, "port '" + std::string(port) + "' out of range 1..65535");
        }
        uri.port = static_cast<uint16_t>(*v);
    }
    return uri;
}

Uri parseUsb(std::string_view text, std::string_view rest) {
    const auto v = toUnsigned(rest);
    if (!v) {
        fail(text, "expected usb://<index>");
    }
    Uri uri;
    uri.scheme = UriScheme::Usb;
    uri.usb_index = static_cast<unsigned>(*v);
    return uri;
}

void appendFlag(std::string& out, bool& first, std::string_view key, const std::string& value) {
    out += first ? '?' : '&';
    first = false;
    out += key;
    out += '=';
    out += value;
}

}  // namespace

bool Uri::safelink() const {
    return scheme == UriScheme::Radio && !broadcast() && flags.safelink.value_or(true);
}
bool Uri::autoping() const {
    return scheme == UriScheme::Radio && !broadcast() && flags.autoping.value_or(true);
}
bool Uri::ackfilter() const {
    return scheme == UriScheme::Radio && flags.ackfilter.value_or(true);
}
bool Uri::broadcast() const {
    return scheme == UriScheme::RadioBroadcast || flags.broadcast.value_or(false);
}

RadioSettings Uri::radioSettings() const {
    RadioSettings s;
    s.channel = channel;
    s.data_rate = data_rate;
    s.address = address;
    s.ack_enable = !broadcast();
    if (!s.ack_enable) {
        s.arc = 0;
    }
    return s;
}

Uri parseUri(std::string_view text) {
    if (text.starts_with(kRadio)) {
        return parseRadio(text, text.substr(kRadio.size()), false);
    }
    if (text.starts_with(kRadioBroadcast)) {
        return parseRadio(text, text.substr(kRadioBroadcast.size()), true);
    }
    if (text.starts_with(kUdp)) {
        return parseUdp(text, text.substr(kUdp.size()));
    }
    if (text.starts_with(kUsb)) {
        return parseUsb(text, text.substr(kUsb.size()));
    }
    fail(text, "unknown scheme (expected radio://, radiobroadcast://, udp:// or usb://)");
}

UriParseResult tryParseUri(std::string_view text) {
    try {
        return {parseUri(text), {}};
    } catch (const UriError& e) {
        return {std::nullopt, e.what()};
    }
}

std::string formatUri(const Uri& uri) {
    std::string out;
    switch (uri.scheme) {
        case UriScheme::Udp: {
            const bool v6 = uri.host.find(':') != std::string::npos;
            out = std::string(kUdp) + (v6 ? "[" + uri.host + "]" : uri.host) + ":" +
                  std::to_string(uri.port);
            return out;
        }
        case UriScheme::Usb:
            return std::string(kUsb) + std::to_string(uri.usb_index);
        case UriScheme::Radio:
        case UriScheme::RadioBroadcast:
            break;
    }
    out = uri.scheme == UriScheme::Radio ? std::string(kRadio) : std::string(kRadioBroadcast);
    switch (uri.dongle.kind) {
        case DongleSelector::Kind::Any:
            out += '*';
            break;
        case DongleSelector::Kind::Index:
            out += std::to_string(uri.dongle.index);
            break;
        case DongleSelector::Kind::Serial:
            out += uri.dongle.serial;
            break;
    }
    out += '/' + std::to_string(uri.channel) + '/' + std::string(toString(uri.data_rate));
    if (uri.scheme == UriScheme::RadioBroadcast) {
        return out;
    }
    if (uri.address_wildcard) {
        out += "/*";
    } else {
        char hex[16];
        std::snprintf(hex, sizeof hex, "%010llX",
                      static_cast<unsigned long long>(uri.address & kAddressMask));
        out += '/';
        out += hex;
    }
    bool first = true;
    const auto b = [](bool v) { return std::string(v ? "1" : "0"); };
    if (uri.flags.safelink) {
        appendFlag(out, first, "safelink", b(*uri.flags.safelink));
    }
    if (uri.flags.autoping) {
        appendFlag(out, first, "autoping", b(*uri.flags.autoping));
    }
    if (uri.flags.ackfilter) {
        appendFlag(out, first, "ackfilter", b(*uri.flags.ackfilter));
    }
    if (uri.flags.broadcast) {
        appendFlag(out, first, "broadcast", b(*uri.flags.broadcast));
    }
    if (uri.flags.rate_limit) {
        appendFlag(out, first, "rate_limit", std::to_string(*uri.flags.rate_limit));
    }
    return out;
}

Uri broadcastUriFor(const Uri& unicast) {
    Uri b;
    b.scheme = UriScheme::RadioBroadcast;
    b.dongle = unicast.dongle;
    b.channel = unicast.channel;
    b.data_rate = unicast.data_rate;
    b.address = kBroadcastAddress;
    return b;
}

}  // namespace ns::radio
