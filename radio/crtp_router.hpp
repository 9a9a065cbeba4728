#pragma once
// One vehicle's downlink fanned out to the services that talk to it (param, log, console
// clients, the station's own handlers). A CrtpConnection has a single receive handler; the
// router owns it and offers each packet to every attached client in order until one takes it.
// The router also drives the clients' timers (request timeouts and retries) through tick().
#include <chrono>
#include <functional>
#include <mutex>
#include <vector>

#include "core/crtp/packet.hpp"
#include "radio/crtp_connection.hpp"

namespace ns::radio {

using ClientClock = std::function<std::chrono::nanoseconds()>;
// steady_clock since its epoch; for emulated links pass the dongle's clock instead.
ClientClock steadyClientClock();

// Something that consumes downlink packets of a vehicle and may have timers.
class LinkClient {
public:
    virtual ~LinkClient() = default;
    // True if the packet was for this client (it is then not offered to later clients).
    virtual bool handlePacket(const ns::crtp::Packet& packet) = 0;
    // Timeouts and retries; call at least every few tens of milliseconds.
    virtual void tick() = 0;
};

class CrtpClientRouter {
public:
    // Installs itself as `connection`'s receive handler (and removes it again on destruction).
    explicit CrtpClientRouter(CrtpConnection& connection);
    ~CrtpClientRouter();
    CrtpClientRouter(const CrtpClientRouter&) = delete;
    CrtpClientRouter& operator=(const CrtpClientRouter&) = delete;

    // Clients must outlive the router or be removed first.
    void add(LinkClient& client);
    void remove(LinkClient& client);
    // Packets no client took (e.g. HL commander replies, supervisor answers).
    void setFallback(std::function<void(const ns::crtp::Packet&)> handler);

    void dispatch(const ns::crtp::Packet& packet);
    void tick();
    CrtpConnection& connection() { return connection_; }

private:
    CrtpConnection& connection_;
    mutable std::mutex mutex_;
    std::vector<LinkClient*> clients_;
    std::function<void(const ns::crtp::Packet&)> fallback_;
};

}  // namespace ns::radio
