#pragma once
// Link URIs as cflib and crazyflie-link-cpp write them (docs/crtp.md, docs/protocol.md):
//   radio://<dongle>/<channel>/<rate>/<address>[?flags]   dongle = index, serial or '*'
//   radiobroadcast://<dongle>/<channel>/<rate>            address 0xFFE7E7E7E7, no ack
//   udp://<host>:<port>                                   one CRTP packet per datagram
//   usb://<index>                                         Crazyflie over its own USB port
// Flags: safelink, autoping, ackfilter, broadcast (0|1, link-cpp) and rate_limit (packets/s,
// cflib). Like cflib, trailing radio path parts may be omitted (channel 2, 2M, E7E7E7E7E7) and a
// short address is left-padded with zeros.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "radio/air/radio_types.hpp"

namespace ns::radio {

class UriError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

enum class UriScheme : uint8_t { Radio, RadioBroadcast, Udp, Usb };

// Which Crazyradio: by enumeration index, by USB serial string, or the first free one ('*').
struct DongleSelector {
    enum class Kind : uint8_t { Index, Serial, Any };
    Kind kind = Kind::Index;
    unsigned index = 0;
    std::string serial;  // upper case

    friend bool operator==(const DongleSelector&, const DongleSelector&) = default;
};

// Flags exactly as written; unset ones take the defaults below when asked for.
struct UriFlags {
    std::optional<bool> safelink;       // default on (off for radiobroadcast)
    std::optional<bool> autoping;       // default on: poll with null packets when idle
    std::optional<bool> ackfilter;      // default on: drop empty / null acks
    std::optional<bool> broadcast;      // default off: send without ack
    std::optional<unsigned> rate_limit;  // cflib rate_limit, packets per second

    friend bool operator==(const UriFlags&, const UriFlags&) = default;
};

inline constexpr uint16_t kDefaultUdpPort = 19850;

struct Uri {
    UriScheme scheme = UriScheme::Radio;

    // radio:// and radiobroadcast://
    DongleSelector dongle;
    uint8_t channel = 2;
    DataRate data_rate = DataRate::k2M;
    uint64_t address = kDefaultAddress;
    bool address_wildcard = false;  // link-cpp "radio://*/80/2M/*" (sniffing); no unicast possible
    UriFlags flags;

    // udp://
    std::string host;
    uint16_t port = kDefaultUdpPort;

    // usb://
    unsigned usb_index = 0;

    bool isRadio() const {
        return scheme == UriScheme::Radio || scheme == UriScheme::RadioBroadcast;
    }
    bool safelink() const;
    bool autoping() const;
    bool ackfilter() const;
    bool broadcast() const;  // true for radiobroadcast:// or broadcast=1
    // Channel, rate, address and ack mode of this URI on top of the dongle defaults.
    RadioSettings radioSettings() const;

    friend bool operator==(const Uri&, const Uri&) = default;
};

// Throws UriError naming what is wrong ("radio://0/126/2M: channel 126 out of range 0..125").
Uri parseUri(std::string_view text);

struct UriParseResult {
    std::optional<Uri> uri;
    std::string error;  // empty on success
};
UriParseResult tryParseUri(std::string_view text);

// Canonical form: full radio path, 10 upper-case hex address digits, flags in the order above.
std::string formatUri(const Uri& uri);

// radiobroadcast://<same dongle>/<channel>/<rate> for a radio:// URI (Crazyswarm convention).
Uri broadcastUriFor(const Uri& unicast);

}  // namespace ns::radio
