#pragma once
// A vehicle-side CRTP service: it takes the packets of its port and answers into the shared
// outbox. Services never block and never allocate; a packet they cannot parse is dropped (the
// core/crtp decoders check port, channel, command, length and ranges).
#include <cstdint>

#include "core/crtp/packet.hpp"
#include "firmware/services/packet_ring.hpp"

namespace ns::fw {

class CrtpService {
public:
    virtual crtp::Port port() const = 0;
    // One uplink packet of this service's port.
    virtual void handle(const crtp::Packet& in) = 0;
    // Once per firmware tick (1 kHz); `now_ms` is the time since boot.
    virtual void tick(std::uint32_t /*now_ms*/) {}

    // Packets handled and refused (malformed, wrong length, unknown command) since boot.
    std::uint32_t handled() const { return handled_; }
    std::uint32_t rejected() const { return rejected_; }

protected:
    explicit CrtpService(Outbox& out) : out_(out) {}
    ~CrtpService() = default;  // never deleted through the base: no heap on the vehicle

    bool reply(const crtp::Packet& p) { return out_.push(p); }
    void accepted() { ++handled_; }
    void reject() { ++rejected_; }

    Outbox& out_;

private:
    std::uint32_t handled_ = 0;
    std::uint32_t rejected_ = 0;
};

}  // namespace ns::fw
