// The ground clients against the real vehicle-side CRTP services (firmware/services) through the
// emulated Crazyradio, the nRF radio peer and the swarm scheduler: the same path a simulated
// vehicle of `nanoswarm-sim serve` takes.
#include <gtest/gtest.h>

#include <deque>
#include <mutex>
#include <set>

#include "firmware/crtp_router.hpp"
#include "firmware_vehicle.hpp"
#include "radio/air/nrf_radio_peer.hpp"
#include "radio/emulated_dongle.hpp"
#include "radio/log_client.hpp"
#include "radio/param_client.hpp"
#include "radio/swarm_scheduler.hpp"
#include "swarm_rig.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;

namespace {

using ns::radio::testing::FirmwareVehicle;

struct Rig {
    Rig() {
        EmulatedDongleConfig c;
        c.model = DongleModel::Crazyradio2;
        dongle = std::make_unique<EmulatedDongle>(air, c);
        scheduler = std::make_unique<SwarmScheduler>(*dongle);
        for (int i = 0; i < 2; ++i) {
            vehicles.push_back(std::make_unique<FirmwareVehicle>(air, fake::vehicleAddress(i)));
            scheduler->addVehicle(fake::vehicleUri(i));
        }
        ParamClientConfig pc;
        pc.clock = [this] { return dongle->now(); };
        pc.cache_dir = cache.path();
        LogClientConfig lc;
        lc.clock = pc.clock;
        lc.cache_dir = cache.path();
        params = std::make_unique<ParamClient>(scheduler->link(0), pc);
        logs = std::make_unique<LogClient>(scheduler->link(0), lc);
        router = std::make_unique<CrtpClientRouter>(scheduler->link(0));
        router->add(*params);
        router->add(*logs);
    }
    template <class Pred>
    bool runUntil(Pred done, std::chrono::milliseconds budget = 5000ms) {
        for (int ms = 0; ms < budget.count(); ++ms) {
            if (done()) {
                return true;
            }
            step();
        }
        return done();
    }
    void step() {
        next += 1ms;
        scheduler->runUntil(next);
        for (auto& v : vehicles) {
            v->tick();
        }
        router->tick();
    }
    fake::TempDir cache;
    std::shared_ptr<EmulatedAir> air = std::make_shared<EmulatedAir>();
    std::unique_ptr<EmulatedDongle> dongle;
    std::unique_ptr<SwarmScheduler> scheduler;
    std::vector<std::unique_ptr<FirmwareVehicle>> vehicles;
    std::unique_ptr<ParamClient> params;
    std::unique_ptr<LogClient> logs;
    std::unique_ptr<CrtpClientRouter> router;
    std::chrono::nanoseconds next{0};
};

}  // namespace

TEST(FirmwareServices, ParamTocFetchWriteAndReadOnlyRefusal) {
    Rig rig;
    std::optional<TocFetcher::Result> toc;
    std::size_t last_progress = 0, total = 0;
    ASSERT_TRUE(rig.params->fetchToc(
        [&](std::size_t a, std::size_t b) {
            last_progress = a;
            total = b;
        },
        [&](const TocFetcher::Result& r) { toc = r; }));
    ASSERT_TRUE(rig.runUntil([&] { return toc.has_value(); }, 20000ms));
    ASSERT_TRUE(toc->ok) << toc->error;
    const auto t = rig.params->toc();
    EXPECT_EQ(t->size(), rig.vehicles[0]->router.paramTable().count());
    EXPECT_EQ(last_progress, total);
    ASSERT_NE(t->find("hlCommander.vtoff"), nullptr);
    ASSERT_NE(t->find("stabilizer.stop"), nullptr);

    std::optional<ParamResult> w;
    ASSERT_EQ(rig.params->write("hlCommander.vtoff", 0.7, [&](const ParamResult& r) { w = r; }),
              ParamClientStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return w.has_value(); }));
    EXPECT_TRUE(w->ok()) << toString(w->status);
    EXPECT_FLOAT_EQ(rig.vehicles[0]->router.serviceParams().hl_vtoff_m_s, 0.7f);
    EXPECT_FLOAT_EQ(rig.vehicles[1]->router.serviceParams().hl_vtoff_m_s, 0.5f);  // only ours

    std::optional<ParamResult> r;
    ASSERT_EQ(rig.params->read("hlCommander.vtoff", [&](const ParamResult& x) { r = x; }),
              ParamClientStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return r.has_value(); }));
    EXPECT_NEAR(r->value->toDouble(), 0.7, 1e-6);

    for (const TocEntry& e : t->entries()) {
        if (ns::crtp::paramReadOnly(e.type)) {
            EXPECT_EQ(rig.params->write(e.fullName(), 1.0, {}), ParamClientStatus::ReadOnly);
        }
    }

    // Second session on the same cache: the TOC comes from disk.
    ParamClientConfig pc;
    pc.clock = [&] { return rig.dongle->now(); };
    pc.cache_dir = rig.cache.path();
    ParamClient again(rig.scheduler->link(0), pc);
    rig.router->remove(*rig.params);
    rig.router->add(again);
    std::optional<TocFetcher::Result> cached;
    again.fetchToc({}, [&](const TocFetcher::Result& x) { cached = x; });
    ASSERT_TRUE(rig.runUntil([&] { return cached.has_value(); }));
    EXPECT_TRUE(cached->ok);
    EXPECT_TRUE(cached->from_cache);
    rig.router->remove(again);
}

TEST(FirmwareServices, LogBlocksFromAVariableListDeliverSamples) {
    Rig rig;
    std::optional<TocFetcher::Result> toc;
    rig.logs->fetchToc({}, [&](const TocFetcher::Result& r) { toc = r; });
    ASSERT_TRUE(rig.runUntil([&] { return toc.has_value(); }, 20000ms));
    ASSERT_TRUE(toc->ok) << toc->error;
    const auto t = rig.logs->toc();
    // Every float variable of the firmware (more than one block holds).
    std::vector<LogVariable> vars;
    for (const TocEntry& e : t->entries()) {
        if (e.type == static_cast<uint8_t>(ns::crtp::LogType::Float) && vars.size() < 20) {
            vars.push_back({e.fullName(), {}});
        }
    }
    ASSERT_GE(vars.size(), 7u);
    std::optional<LogResult> reset, created, started;
    rig.logs->reset([&](const LogResult& r) { reset = r; });
    ASSERT_TRUE(rig.runUntil([&] { return reset.has_value(); }));
    LogConfigId id = 0;
    std::vector<LogPacket> packets;
    ASSERT_EQ(rig.logs->add(
                  vars, 100, id, [&](const LogResult& r) { created = r; },
                  [&](const LogPacket& p) { packets.push_back(p); }),
              LogStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return created.has_value(); }));
    ASSERT_TRUE(created->ok()) << toString(created->status) << " errno "
                               << int(created->error_code);
    EXPECT_EQ(rig.logs->blocksOf(id).size(), (vars.size() + 5) / 6);
    ASSERT_EQ(rig.logs->start(id, [&](const LogResult& r) { started = r; }), LogStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return started.has_value(); }));
    ASSERT_TRUE(started->ok()) << int(started->error_code);
    rig.runUntil([] { return false; }, 1000ms);
    const std::size_t blocks = rig.logs->blocksOf(id).size();
    EXPECT_GE(packets.size(), 8 * blocks);
    EXPECT_LE(packets.size(), 11 * blocks);
    std::set<std::string> names;
    for (const auto& p : packets) {
        for (const auto& s : p.samples) {
            names.insert(s.name);
        }
    }
    EXPECT_EQ(names.size(), vars.size());
    // Vehicle timestamps of one block step by the period.
    std::vector<uint64_t> ts;
    for (const auto& p : packets) {
        if (p.block_id == rig.logs->blocksOf(id).front()) {
            ts.push_back(p.timestamp_ms);
        }
    }
    ASSERT_GE(ts.size(), 3u);
    for (std::size_t i = 1; i < ts.size(); ++i) {
        EXPECT_NEAR(static_cast<double>(ts[i] - ts[i - 1]), 100.0, 2.0);
    }
}
