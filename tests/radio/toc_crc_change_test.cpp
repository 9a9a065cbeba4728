// TOC CRC change end to end: a vehicle on the emulated radio behind the swarm scheduler, ground
// param and log clients with an on-disk TOC cache. The vehicle restarts with the same firmware
// (same CRCs: both TOCs come from the cache, no item requests) and then with a firmware that has
// an extra parameter and log variable (new CRCs: both TOCs are fetched again, and the new
// entries work).
#include <gtest/gtest.h>

#include <memory>
#include <optional>

#include "radio/crtp_router.hpp"
#include "radio/log_client.hpp"
#include "radio/param_client.hpp"
#include "swarm_rig.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;
using fake::SwarmRig;

namespace {

struct Session {
    Session(SwarmRig& rig, const std::filesystem::path& cache) {
        ParamClientConfig pc;
        pc.cache_dir = cache;
        pc.clock = [&rig] { return rig.now(); };
        LogClientConfig lc;
        lc.cache_dir = cache;
        lc.clock = pc.clock;
        params = std::make_unique<ParamClient>(rig.scheduler->link(0), pc);
        logs = std::make_unique<LogClient>(rig.scheduler->link(0), lc);
        router = std::make_unique<CrtpClientRouter>(rig.scheduler->link(0));
        router->add(*params);
        router->add(*logs);
    }
    ~Session() {
        router->remove(*logs);
        router->remove(*params);
    }
    // Both TOC fetches, pumping the rig until they finish.
    std::pair<TocFetcher::Result, TocFetcher::Result> fetch(SwarmRig& rig) {
        std::optional<TocFetcher::Result> p, l;
        params->fetchToc({}, [&](const TocFetcher::Result& r) { p = r; });
        logs->fetchToc({}, [&](const TocFetcher::Result& r) { l = r; });
        for (int ms = 0; ms < 10000 && (!p || !l); ms += 5) {
            rig.run(5ms);
            router->tick();
        }
        EXPECT_TRUE(p && l) << "TOC fetch did not finish";
        return {p.value_or(TocFetcher::Result{}), l.value_or(TocFetcher::Result{})};
    }
    std::unique_ptr<ParamClient> params;
    std::unique_ptr<LogClient> logs;
    std::unique_ptr<CrtpClientRouter> router;
};

// Power the vehicle off long enough for the link to notice, then on with `firmware`.
void restart(SwarmRig& rig, const fake::FakeServices& firmware) {
    rig.vehicles[0]->powerOff();
    rig.run(800ms);
    EXPECT_EQ(rig.scheduler->state(0), LinkState::Lost);
    rig.vehicles[0] = std::make_unique<fake::RadioVehicle>(rig.air, fake::vehicleAddress(0));
    rig.vehicles[0]->services = std::make_unique<fake::FakeServices>(firmware);
    for (int ms = 0; ms < 1000 && rig.scheduler->state(0) != LinkState::Connected; ms += 10) {
        rig.run(10ms);
    }
    EXPECT_EQ(rig.scheduler->state(0), LinkState::Connected);
}

}  // namespace

TEST(TocCrcChange, SameFirmwareUsesTheCacheNewFirmwareIsRefetched) {
    fake::TempDir cache;
    SwarmRig rig(1);
    const fake::FakeServices v1 = fake::standardVehicle();
    rig.vehicles[0]->services = std::make_unique<fake::FakeServices>(v1);
    rig.run(100ms);

    uint32_t param_crc = 0, log_crc = 0;
    {
        Session s(rig, cache.path());
        const auto [p, l] = s.fetch(rig);
        ASSERT_TRUE(p.ok && l.ok) << p.error << " / " << l.error;
        EXPECT_FALSE(p.from_cache);
        EXPECT_FALSE(l.from_cache);
        EXPECT_EQ(rig.vehicles[0]->services->param_toc_item_requests,
                  static_cast<int>(v1.params.size()));
        param_crc = p.toc->crc();
        log_crc = l.toc->crc();
    }

    // Restart, same firmware: the CRCs match the cache, no item is asked for.
    restart(rig, v1);
    {
        Session s(rig, cache.path());
        const auto [p, l] = s.fetch(rig);
        ASSERT_TRUE(p.ok && l.ok);
        EXPECT_TRUE(p.from_cache);
        EXPECT_TRUE(l.from_cache);
        EXPECT_EQ(p.toc->crc(), param_crc);
        EXPECT_EQ(rig.vehicles[0]->services->param_toc_info_requests, 1);
        EXPECT_EQ(rig.vehicles[0]->services->param_toc_item_requests, 0);
        EXPECT_EQ(rig.vehicles[0]->services->log_toc_item_requests, 0);
    }

    // Restart with new firmware: one more parameter and log variable, so both CRCs change.
    fake::FakeServices v2 = v1;
    v2.params.push_back(
        {"firmware", "revision", ns::crtp::param_type::kUint16, fake::intValue(2, 2)});
    v2.log_vars.push_back({"pm", "current", ns::crtp::LogType::Float, 0.25f});
    ASSERT_NE(v2.paramCrc(), param_crc);
    ASSERT_NE(v2.logCrc(), log_crc);
    restart(rig, v2);
    {
        Session s(rig, cache.path());
        const auto [p, l] = s.fetch(rig);
        ASSERT_TRUE(p.ok && l.ok);
        EXPECT_FALSE(p.from_cache);
        EXPECT_FALSE(l.from_cache);
        EXPECT_EQ(p.toc->crc(), v2.paramCrc());
        EXPECT_EQ(l.toc->crc(), v2.logCrc());
        EXPECT_EQ(rig.vehicles[0]->services->param_toc_item_requests,
                  static_cast<int>(v2.params.size()));
        EXPECT_EQ(rig.vehicles[0]->services->log_toc_item_requests,
                  static_cast<int>(v2.log_vars.size()));
        // The new parameter is usable at once.
        std::optional<ParamResult> read;
        ASSERT_EQ(s.params->read("firmware.revision", [&](const ParamResult& r) { read = r; }),
                  ParamClientStatus::Ok);
        for (int ms = 0; ms < 1000 && !read; ms += 5) {
            rig.run(5ms);
            s.router->tick();
        }
        ASSERT_TRUE(read && read->ok());
        EXPECT_EQ(read->value->toInt(), 2);
    }
    // Both versions now sit side by side in the cache.
    EXPECT_TRUE(TocCache(cache.path()).load(TocKind::Param, param_crc).has_value());
    EXPECT_TRUE(TocCache(cache.path()).load(TocKind::Param, v2.paramCrc()).has_value());
}
