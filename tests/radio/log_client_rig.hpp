#pragma once
// The log client's test rig (client_rig.hpp) with its TOC fetch and the wait for an answer.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "client_rig.hpp"
#include "radio/log_client.hpp"

namespace ns::radio::testing {

struct LogClientRig : ClientRig<LogClient, LogClientConfig> {
    explicit LogClientRig(fake::FakeServices s = fake::standardVehicle(),
                          std::filesystem::path cache = {})
        : ClientRig(std::move(s), std::move(cache)) {}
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
};

}  // namespace ns::radio::testing
