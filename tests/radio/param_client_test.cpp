#include "radio/param_client.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "client_rig.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;

namespace {

struct Rig : ns::radio::testing::ClientRig<ParamClient, ParamClientConfig> {
    explicit Rig(std::filesystem::path cache = {}, double loss = 0.0)
        : ClientRig(fake::standardVehicle(), std::move(cache), loss) {}
    TocFetcher::Result fetch(std::vector<std::pair<std::size_t, std::size_t>>* progress = nullptr) {
        std::optional<TocFetcher::Result> result;
        EXPECT_TRUE(client->fetchToc(
            [&](std::size_t a, std::size_t b) {
                if (progress) {
                    progress->emplace_back(a, b);
                }
            },
            [&](const TocFetcher::Result& r) { result = r; }));
        for (int i = 0; i < 2000 && !result; ++i) {
            pump(1ms);
        }
        EXPECT_TRUE(result.has_value());
        return result.value_or(TocFetcher::Result{});
    }
    ParamResult waitFor(std::optional<ParamResult>& r, std::chrono::nanoseconds budget = 5s) {
        for (auto t = 0ns; t < budget && !r; t += 1ms) {
            pump(1ms);
        }
        EXPECT_TRUE(r.has_value());
        return r.value_or(ParamResult{ParamClientStatus::Timeout, {}, {}});
    }
};

}  // namespace

TEST(ParamClient, FetchesTheTocWithProgressAndTypes) {
    Rig rig;
    std::vector<std::pair<std::size_t, std::size_t>> progress;
    const auto r = rig.fetch(&progress);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_FALSE(r.from_cache);
    const auto toc = rig.client->toc();
    ASSERT_TRUE(toc);
    ASSERT_EQ(toc->size(), rig.services.params.size());
    EXPECT_EQ(toc->crc(), rig.services.paramCrc());
    for (std::size_t i = 0; i < rig.services.params.size(); ++i) {
        const auto& p = rig.services.params[i];
        const TocEntry* e = toc->find(p.group + "." + p.name);
        ASSERT_NE(e, nullptr);
        EXPECT_EQ(e->id, i);
        EXPECT_EQ(e->type, p.type);
    }
    EXPECT_EQ(rig.services.param_toc_item_requests, static_cast<int>(rig.services.params.size()));
    // Progress counts up to the total, ending at total/total.
    ASSERT_EQ(progress.size(), rig.services.params.size());
    for (std::size_t i = 0; i < progress.size(); ++i) {
        EXPECT_EQ(progress[i].first, i + 1);
        EXPECT_EQ(progress[i].second, rig.services.params.size());
    }
}

TEST(ParamClient, SecondConnectLoadsTheTocFromTheDiskCache) {
    fake::TempDir dir;
    {
        Rig first(dir.path());
        ASSERT_TRUE(first.fetch().ok);
    }
    Rig second(dir.path());
    const auto r = second.fetch();
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(r.from_cache);
    EXPECT_EQ(second.services.param_toc_info_requests, 1);
    EXPECT_EQ(second.services.param_toc_item_requests, 0);
    ASSERT_TRUE(second.client->toc());
    EXPECT_NE(second.client->toc()->find("ctrl.counter"), nullptr);
}

TEST(ParamClient, CorruptCacheFileIsIgnoredAndRefetched) {
    fake::TempDir dir;
    uint32_t crc;
    {
        Rig first(dir.path());
        ASSERT_TRUE(first.fetch().ok);
        crc = first.services.paramCrc();
    }
    const auto path = TocCache(dir.path()).pathFor(TocKind::Param, crc);
    ASSERT_TRUE(std::filesystem::exists(path));
    {
        std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(40);
        f.put('#');
    }
    Rig second(dir.path());
    const auto r = second.fetch();
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(r.from_cache);
    EXPECT_EQ(second.services.param_toc_item_requests,
              static_cast<int>(second.services.params.size()));
    // ...and the cache holds a good copy again.
    EXPECT_TRUE(TocCache(dir.path()).load(TocKind::Param, crc).has_value());
}

TEST(ParamClient, TocCrcChangeMakesTheNextConnectRefetch) {
    fake::TempDir dir;
    Rig rig(dir.path());
    ASSERT_TRUE(rig.fetch().ok);
    const uint32_t old_crc = rig.client->toc()->crc();
    // Unchanged firmware: info only.
    ASSERT_TRUE(rig.fetch().from_cache);
    const int items_before = rig.services.param_toc_item_requests;
    // New firmware with one more parameter.
    rig.services.params.push_back(
        {"ctrl", "newGain", ns::crtp::param_type::kFloat, fake::floatValue(2.0f)});
    ASSERT_NE(rig.services.paramCrc(), old_crc);
    const auto r = rig.fetch();
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(r.from_cache);
    EXPECT_EQ(rig.services.param_toc_item_requests - items_before,
              static_cast<int>(rig.services.params.size()));
    EXPECT_EQ(rig.client->toc()->crc(), rig.services.paramCrc());
    EXPECT_NE(rig.client->toc()->find("ctrl.newGain"), nullptr);
}

TEST(ParamClient, TocChangingDuringTheFetchRestartsIt) {
    Rig rig;
    std::optional<TocFetcher::Result> result;
    ASSERT_TRUE(rig.client->fetchToc({}, [&](const TocFetcher::Result& r) { result = r; }));
    rig.pump(3ms);                  // info answered, some items on their way
    rig.services.params.resize(3);  // firmware swapped: ids beyond 2 now unknown
    for (int i = 0; i < 3000 && !result; ++i) {
        rig.pump(1ms);
    }
    ASSERT_TRUE(result.has_value());
    ASSERT_TRUE(result->ok) << result->error;
    EXPECT_EQ(rig.client->toc()->size(), 3u);
}

TEST(ParamClient, ReadReturnsTypedValues) {
    Rig rig;
    ASSERT_TRUE(rig.fetch().ok);
    std::optional<ParamResult> kp, off, cnt;
    ASSERT_EQ(rig.client->read("pid_rate.roll_kp", [&](const ParamResult& r) { kp = r; }),
              ParamClientStatus::Ok);
    ASSERT_EQ(rig.client->read("ctrl.offset", [&](const ParamResult& r) { off = r; }),
              ParamClientStatus::Ok);
    ASSERT_EQ(rig.client->read("ctrl.counter", [&](const ParamResult& r) { cnt = r; }),
              ParamClientStatus::Ok);
    ASSERT_TRUE(rig.waitFor(kp).ok());
    ASSERT_TRUE(rig.waitFor(off).ok());
    ASSERT_TRUE(rig.waitFor(cnt).ok());
    EXPECT_DOUBLE_EQ(kp->value->toDouble(), 250.0);
    EXPECT_TRUE(kp->value->isFloat());
    EXPECT_EQ(off->value->toInt(), -7);
    EXPECT_EQ(cnt->value->toInt(), 123456);
    EXPECT_EQ(rig.client->value("ctrl.offset")->toInt(), -7);
}

TEST(ParamClient, WriteCompletesOnlyWhenTheEchoArrives) {
    Rig rig;
    ASSERT_TRUE(rig.fetch().ok);
    rig.conn.latency = 20ms;
    std::optional<ParamResult> r;
    ASSERT_EQ(rig.client->write("pid_rate.roll_kp", 300.0, [&](const ParamResult& x) { r = x; }),
              ParamClientStatus::Ok);
    rig.pump(15ms);
    EXPECT_FALSE(r.has_value());  // request handled by the vehicle, echo still on its way
    float on_vehicle;
    std::memcpy(&on_vehicle, rig.services.param("pid_rate.roll_kp")->value.bytes.data(), 4);
    EXPECT_FLOAT_EQ(on_vehicle, 300.0f);
    ASSERT_TRUE(rig.waitFor(r).ok());
    EXPECT_DOUBLE_EQ(r->value->toDouble(), 300.0);
    EXPECT_DOUBLE_EQ(rig.client->value("pid_rate.roll_kp")->toDouble(), 300.0);
}

TEST(ParamClient, LostEchoesAreRetriedUntilConfirmed) {
    Rig rig;
    ASSERT_TRUE(rig.fetch().ok);
    rig.services.drop_param_write_replies = 2;
    std::optional<ParamResult> r;
    ASSERT_EQ(rig.client->write("stabilizer.controller", 2.0, [&](const ParamResult& x) { r = x; }),
              ParamClientStatus::Ok);
    ASSERT_TRUE(rig.waitFor(r).ok());
    EXPECT_EQ(rig.services.param_writes, 3);
    EXPECT_GE(rig.client->requestStats().resent, 2u);
    EXPECT_EQ(r->value->toInt(), 2);
}

TEST(ParamClient, SilentVehicleGivesTimeoutAfterTheRetries) {
    Rig rig;
    ASSERT_TRUE(rig.fetch().ok);
    rig.services.drop_param_write_replies = 1000;
    std::optional<ParamResult> r;
    const auto t0 = rig.conn.now;
    ASSERT_EQ(rig.client->write("stabilizer.controller", 2.0, [&](const ParamResult& x) { r = x; }),
              ParamClientStatus::Ok);
    EXPECT_EQ(rig.waitFor(r, 10s).status, ParamClientStatus::Timeout);
    const auto& o = rig.client->requestStats();
    EXPECT_EQ(o.timed_out, 1u);
    // 1 + retries attempts, each waiting one timeout.
    const RequestOptions defaults;
    EXPECT_EQ(rig.services.param_writes, static_cast<int>(1 + defaults.retries));
    EXPECT_GE(rig.conn.now - t0, defaults.timeout * (1 + defaults.retries));
}

TEST(ParamClient, ReadOnlyParameterIsRefusedWithoutSending) {
    Rig rig;
    ASSERT_TRUE(rig.fetch().ok);
    const int sent = rig.conn.sent;
    bool called = false;
    EXPECT_EQ(rig.client->write("deck.bcLoco", 1.0, [&](const ParamResult&) { called = true; }),
              ParamClientStatus::ReadOnly);
    rig.pump(50ms);
    EXPECT_FALSE(called);
    EXPECT_EQ(rig.conn.sent, sent);
    EXPECT_EQ(rig.services.param_writes, 0);
}

TEST(ParamClient, RefusesUnknownNamesOutOfRangeValuesAndCallsBeforeTheToc) {
    Rig rig;
    EXPECT_EQ(rig.client->read("pid_rate.roll_kp", {}), ParamClientStatus::NoToc);
    ASSERT_TRUE(rig.fetch().ok);
    EXPECT_EQ(rig.client->read("pid_rate.nothing", {}), ParamClientStatus::UnknownName);
    EXPECT_EQ(rig.client->write("stabilizer.controller", 300.0, {}),
              ParamClientStatus::InvalidValue);
    EXPECT_EQ(rig.client->write("stabilizer.controller", -1.0, {}),
              ParamClientStatus::InvalidValue);
    EXPECT_EQ(rig.client->write("pid_rate.roll_kp", std::nan(""), {}),
              ParamClientStatus::InvalidValue);
    EXPECT_EQ(rig.services.param_writes, 0);
}

TEST(ParamClient, IntegerWritesRoundToNearest) {
    Rig rig;
    ASSERT_TRUE(rig.fetch().ok);
    std::optional<ParamResult> r;
    ASSERT_EQ(rig.client->write("ctrl.offset", -3.6, [&](const ParamResult& x) { r = x; }),
              ParamClientStatus::Ok);
    ASSERT_TRUE(rig.waitFor(r).ok());
    EXPECT_EQ(r->value->toInt(), -4);
}

TEST(ParamClient, ValueUpdatedPushReachesTheHandler) {
    Rig rig;
    ASSERT_TRUE(rig.fetch().ok);
    std::vector<std::pair<std::string, double>> updates;
    rig.client->setUpdateHandler(
        [&](const std::string& n, const ParamNumber& v) { updates.emplace_back(n, v.toDouble()); });
    rig.conn.vehicleSends(*rig.services.pushParam("stabilizer.stop", fake::intValue(1, 1)));
    rig.pump(10ms);
    ASSERT_EQ(updates.size(), 1u);
    EXPECT_EQ(updates[0].first, "stabilizer.stop");
    EXPECT_EQ(updates[0].second, 1.0);
    EXPECT_EQ(rig.client->value("stabilizer.stop")->toInt(), 1);
}

TEST(ParamClient, ReadAllSurvivesThirtyPercentReplyLoss) {
    Rig rig({}, 0.3);
    ASSERT_TRUE(rig.fetch().ok);
    std::optional<std::size_t> failed;
    std::size_t last_progress = 0;
    ASSERT_EQ(rig.client->readAll([&](std::size_t a, std::size_t) { last_progress = a; },
                                  [&](std::size_t f) { failed = f; }),
              ParamClientStatus::Ok);
    for (int i = 0; i < 10000 && !failed; ++i) {
        rig.pump(1ms);
    }
    ASSERT_TRUE(failed.has_value());
    EXPECT_EQ(*failed, 0u);
    EXPECT_EQ(last_progress, rig.services.params.size());
    EXPECT_GT(rig.client->requestStats().resent, 0u);
    for (const auto& p : rig.services.params) {
        EXPECT_TRUE(rig.client->value(p.group + "." + p.name).has_value()) << p.name;
    }
}

TEST(ParamNumber, ConversionsRespectTypeRanges) {
    using namespace ns::crtp::param_type;
    EXPECT_EQ(ParamNumber::fromDouble(kInt8, -128.0)->toInt(), -128);
    EXPECT_FALSE(ParamNumber::fromDouble(kInt8, -129.0));
    EXPECT_FALSE(ParamNumber::fromDouble(kUint16, 65536.0));
    EXPECT_EQ(ParamNumber::fromDouble(kUint16, 65535.0)->toInt(), 65535);
    EXPECT_EQ(ParamNumber::fromInt(kUint32, 4000000000LL)->toInt(), 4000000000LL);
    EXPECT_FALSE(ParamNumber::fromInt(kUint32, -1));
    EXPECT_NEAR(ParamNumber::fromDouble(kFp16, 1.5)->toDouble(), 1.5, 1e-6);
    EXPECT_FALSE(ParamNumber::fromDouble(kFp16, 70000.0));
    EXPECT_DOUBLE_EQ(ParamNumber::fromDouble(kDouble, 0.1)->toDouble(), 0.1);
    EXPECT_EQ(ParamNumber::fromDouble(kFloat, 0.1)->raw.size, 4);
    EXPECT_FALSE(ParamNumber::fromDouble(kFloat, 0.1)->toInt());
    EXPECT_FALSE(ParamNumber::fromRaw(kInt16, std::array<uint8_t, 3>{1, 2, 3}));
}

TEST(ParamClient, ReconnectWithoutDiskCacheReusesTheTocWhileTheCrcIsUnchanged) {
    Rig rig;  // no cache directory
    ASSERT_TRUE(rig.fetch().ok);
    const int items = rig.services.param_toc_item_requests;
    const auto again = rig.fetch();
    ASSERT_TRUE(again.ok);
    EXPECT_TRUE(again.from_cache);
    EXPECT_EQ(rig.services.param_toc_item_requests, items);
    EXPECT_EQ(rig.services.param_toc_info_requests, 2);
    rig.services.params[0].name = "roll_kq";  // same count, other table: other CRC
    const auto changed = rig.fetch();
    ASSERT_TRUE(changed.ok);
    EXPECT_FALSE(changed.from_cache);
    EXPECT_EQ(rig.services.param_toc_item_requests, 2 * items);
    EXPECT_NE(rig.client->toc()->find("pid_rate.roll_kq"), nullptr);
    EXPECT_EQ(rig.client->toc()->find("pid_rate.roll_kp"), nullptr);
}
