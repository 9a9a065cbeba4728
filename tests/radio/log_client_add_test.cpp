// LogClient::add's steps, the branches the other log tests do not reach: an empty variable list,
// which bad variable decides the refusal, that a refusal changes nothing, and which block ids a
// new configuration takes.
#include <gtest/gtest.h>

#include "fake_vehicle.hpp"
#include "log_client_rig.hpp"
#include "radio/log_client.hpp"

using namespace ns::radio;
using namespace std::chrono_literals;
using ns::crtp::LogType;

namespace {

struct AddRig : ns::radio::testing::LogClientRig {
    // Adds and waits for the vehicle to confirm; the config's id.
    LogConfigId addAndWait(const std::vector<LogVariable>& variables) {
        LogConfigId id = 0;
        std::optional<LogResult> done;
        EXPECT_EQ(client->add(variables, 10, id, [&](const LogResult& r) { done = r; }),
                  LogStatus::Ok);
        EXPECT_TRUE(wait(done).ok());
        return id;
    }
};

// The first variable of the standard vehicle's log TOC.
std::string someVariable(const AddRig& rig) {
    const auto& v = rig.services.log_vars.front();
    return v.group + "." + v.name;
}

}  // namespace

TEST(LogClientAdd, AnEmptyListIsDoneAtOnceWithoutBlocks) {
    AddRig rig;
    ASSERT_TRUE(rig.fetch());
    LogConfigId id = 0;
    std::optional<LogResult> done;
    EXPECT_EQ(rig.client->add({}, 10, id, [&](const LogResult& r) { done = r; }), LogStatus::Ok);
    // No pump: nothing had to go to the vehicle.
    ASSERT_TRUE(done.has_value());
    EXPECT_TRUE(done->ok());
    EXPECT_NE(id, 0u);
    EXPECT_TRUE(rig.client->blocksOf(id).empty());
    EXPECT_TRUE(rig.services.blocks.empty());
}

TEST(LogClientAdd, TheFirstBadVariableDecidesAndARefusalChangesNothing) {
    AddRig rig;
    ASSERT_TRUE(rig.fetch());
    const std::string good = someVariable(rig);
    const auto bad_type = static_cast<LogType>(9);
    LogConfigId id = 77;
    EXPECT_EQ(rig.client->add({{good, bad_type}, {"g.nope", {}}}, 10, id, {}),
              LogStatus::InvalidType);
    EXPECT_EQ(rig.client->add({{"g.nope", {}}, {good, bad_type}}, 10, id, {}),
              LogStatus::UnknownVariable);
    EXPECT_EQ(rig.client->add({{good, {}}}, 2, id, {}), LogStatus::InvalidPeriod);
    EXPECT_EQ(id, 77u);  // only a configuration that is made gets an id
    EXPECT_TRUE(rig.services.blocks.empty());
    // The refusals took no block id and no variable slot: the next config starts at block 0.
    const LogConfigId made = rig.addAndWait({{good, {}}});
    EXPECT_EQ(rig.client->blocksOf(made), std::vector<uint8_t>{0});
}

TEST(LogClientAdd, ANewConfigTakesTheLowestFreeBlockIds) {
    AddRig rig;
    ASSERT_TRUE(rig.fetch());
    const std::string v = someVariable(rig);
    const LogConfigId a = rig.addAndWait({{v, {}}});
    const LogConfigId b = rig.addAndWait({{v, {}}});
    EXPECT_EQ(rig.client->blocksOf(a), std::vector<uint8_t>{0});
    EXPECT_EQ(rig.client->blocksOf(b), std::vector<uint8_t>{1});
    std::optional<LogResult> removed;
    ASSERT_EQ(rig.client->remove(a, [&](const LogResult& r) { removed = r; }), LogStatus::Ok);
    ASSERT_TRUE(rig.wait(removed).ok());
    // Seven floats need two blocks (six fit the 26-byte budget): the freed 0, then 2.
    std::vector<LogVariable> seven(7, LogVariable{v, LogType::Float});
    const LogConfigId c = rig.addAndWait(seven);
    EXPECT_EQ(rig.client->blocksOf(c), (std::vector<uint8_t>{0, 2}));
    EXPECT_EQ(rig.services.blocks.size(), 3u);
}
