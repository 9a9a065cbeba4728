#pragma once
// One ground client (LogClient, ParamClient, …) on a CrtpClientRouter over a fake connection to
// fake vehicle services: the set-up the clients' test rigs share. `Config` is the client's config
// struct; the rig fills in the TOC cache folder and the connection's clock.
#include <chrono>
#include <filesystem>
#include <memory>
#include <utility>

#include "fake_vehicle.hpp"
#include "radio/crtp_router.hpp"

namespace ns::radio::testing {

template <class Client, class Config>
struct ClientRig {
    ClientRig(fake::FakeServices s, std::filesystem::path cache, double reply_loss = 0.0)
        : services(std::move(s)), conn(services, reply_loss) {
        Config c;
        c.cache_dir = std::move(cache);
        c.clock = conn.clock();
        client = std::make_unique<Client>(conn, c);
        router = std::make_unique<CrtpClientRouter>(conn);
        router->add(*client);
    }
    void pump(std::chrono::nanoseconds dt) {
        conn.pump(dt, [this] { router->tick(); });
    }

    fake::FakeServices services;
    fake::FakeConnection conn;
    std::unique_ptr<Client> client;
    std::unique_ptr<CrtpClientRouter> router;
};

}  // namespace ns::radio::testing
