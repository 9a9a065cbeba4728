#pragma once
// A LogClient on a CrtpClientRouter over a fake connection to a fake vehicle's log service: the rig
// of the log client's tests.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "fake_vehicle.hpp"
#include "radio/crtp_router.hpp"
#include "radio/log_client.hpp"

namespace ns::radio::testing {

struct LogClientRig {
    explicit LogClientRig(fake::FakeServices s = fake::standardVehicle(),
                          std::filesystem::path cache = {})
        : services(std::move(s)), conn(services) {
        LogClientConfig c;
        c.cache_dir = std::move(cache);
        c.clock = conn.clock();
        client = std::make_unique<LogClient>(conn, c);
        router = std::make_unique<CrtpClientRouter>(conn);
        router->add(*client);
    }
    void pump(std::chrono::nanoseconds dt) {
        conn.pump(dt, [this] { router->tick(); });
    }
    bool fetch() {
        std::optional<TocFetcher::Result> r;
        client->fetchToc({}, [&](const TocFetcher::Result& x) { r = x; });
        for (int i = 0; i < 3000 && !r; ++i) {
            pump(std::chrono::milliseconds(1));
        }
        return r && r->ok;
    }
    LogResult wait(std::optional<LogResult>& r) {
        for (int i = 0; i < 5000 && !r; ++i) {
            pump(std::chrono::milliseconds(1));
        }
        EXPECT_TRUE(r.has_value());
        return r.value_or(LogResult{LogStatus::Timeout, 0, {}});
    }
    fake::FakeServices services;
    fake::FakeConnection conn;
    std::unique_ptr<LogClient> client;
    std::unique_ptr<CrtpClientRouter> router;
};

}  // namespace ns::radio::testing
