#include "radio/crtp_router.hpp"

#include <algorithm>

namespace ns::radio {

ClientClock steadyClientClock() {
    return [] {
        return std::chrono::duration_cast<std::chrono::nanoseconds>(
            std::chrono::steady_clock::now().time_since_epoch());
    };
}

CrtpClientRouter::CrtpClientRouter(CrtpConnection& connection) : connection_(connection) {
    connection_.setReceiveHandler([this](const ns::crtp::Packet& p) { dispatch(p); });
}

CrtpClientRouter::~CrtpClientRouter() {
    connection_.setReceiveHandler({});
}

void CrtpClientRouter::add(LinkClient& client) {
    std::lock_guard lock(mutex_);
    if (std::find(clients_.begin(), clients_.end(), &client) == clients_.end()) {
        clients_.push_back(&client);
    }
}

void CrtpClientRouter::remove(LinkClient& client) {
    std::lock_guard lock(mutex_);
    clients_.erase(std::remove(clients_.begin(), clients_.end(), &client), clients_.end());
}

void CrtpClientRouter::setFallback(std::function<void(const ns::crtp::Packet&)> handler) {
    std::lock_guard lock(mutex_);
    fallback_ = std::move(handler);
}

void CrtpClientRouter::dispatch(const ns::crtp::Packet& packet) {
    std::vector<LinkClient*> clients;
    std::function<void(const ns::crtp::Packet&)> fallback;
    {
        std::lock_guard lock(mutex_);
        clients = clients_;
        fallback = fallback_;
    }
    for (LinkClient* c : clients) {
        if (c->handlePacket(packet)) {
            return;
        }
    }
    if (fallback) {
        fallback(packet);
    }
}

void CrtpClientRouter::tick() {
    std::vector<LinkClient*> clients;
    {
        std::lock_guard lock(mutex_);
        clients = clients_;
    }
    for (LinkClient* c : clients) {
        c->tick();
    }
}

}  // namespace ns::radio
