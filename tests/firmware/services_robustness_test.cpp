// Every decoder path of the vehicle's CRTP stack against hostile input: random bytes on every
// port and channel, empty and oversize payloads, corrupt size fields. Nothing may crash, every
// reply must be a well-formed packet, the outbox never grows past its capacity, and the safety
// property holds throughout (safety_property.hpp: a finite estimate inside the flight volume,
// can-fly only with a valid estimate, finite motor commands).
#include <random>

#include "crtp_test_fixture.hpp"
#include "safety_property.hpp"

namespace ns::fw {
namespace {

using test::RouterFixture;

void checkReplies(RouterFixture& f) {
    for (const crtp::Packet& p : f.out) {
        EXPECT_TRUE(p.sizeValid());
    }
    EXPECT_LE(f.router.outboundCount(), Outbox::kCapacity);
    f.out.clear();
}

TEST(ServicesRobustness, RandomPacketsOnEveryPortNeverCrash) {
    RouterFixture f;
    std::mt19937 rng(1234);
    std::uniform_int_distribution<int> byte(0, 255), len(0, 30);
    for (int i = 0; i < 60000; ++i) {
        crtp::Packet p;
        p.header = static_cast<std::uint8_t>(byte(rng));
        // Bias towards the command bytes the services know.
        p.size = static_cast<std::uint8_t>(len(rng));
        for (std::size_t k = 0; k < p.size; ++k) {
            p.data[k] = static_cast<std::uint8_t>(k == 0 ? byte(rng) % 16 : byte(rng));
        }
        f.router.handle(p, (i & 7) == 0);
        if (i % 50 == 0) {
            f.tick();
            const char* violation = test::safetyViolation(f.router);
            ASSERT_EQ(violation, nullptr) << i << ": " << violation;
        }
        f.drain();
        checkReplies(f);
    }
    EXPECT_GT(f.router.rejected(), 1000u);
}

TEST(ServicesRobustness, EmptyAndFullLengthPayloadsOnEveryChannel) {
    RouterFixture f;
    for (int port = 0; port < 16; ++port) {
        for (int ch = 0; ch < 4; ++ch) {
            for (int size : {0, 1, 2, 3, 29, 30}) {
                for (int fill : {0x00, 0xFF, 0x41}) {
                    crtp::Packet p;
                    p.header = static_cast<std::uint8_t>(port << 4 | 0x0C | ch);
                    p.size = static_cast<std::uint8_t>(size);
                    p.data.fill(static_cast<std::uint8_t>(fill));
                    f.send(p);
                    checkReplies(f);
                }
            }
        }
    }
    f.tick(100);
    checkReplies(f);
}

TEST(ServicesRobustness, CorruptSizeFieldIsNotRouted) {
    RouterFixture f;
    crtp::Packet p = crtp::encodeParamTocInfoRequest();
    p.size = 200;
    const std::uint32_t before = f.router.unroutable();
    f.send(p);
    EXPECT_EQ(f.router.unroutable(), before + 1);
    EXPECT_TRUE(f.take(crtp::Port::Param).empty());
}

TEST(ServicesRobustness, TruncatedAndOversizeKnownCommandsGetNoReply) {
    RouterFixture f;
    std::vector<crtp::Packet> requests = {
        crtp::encodeParamTocItemRequest(3),
        crtp::encodeParamReadRequest(3),
        crtp::encodeLogTocItemRequest(3),
        crtp::encodeLogDeleteBlock(1),
        crtp::encodeVersionRequest(crtp::VersionCommand::GetProtocolVersion),
        crtp::encodeSupervisorQuery(crtp::SupervisorQuery::StateBitfield),
        crtp::encodeHlStop({0}),
        crtp::encodeSourceRequest()};
    for (crtp::Packet p : requests) {
        const crtp::Port port = p.port();
        p.size = static_cast<std::uint8_t>(p.size + 1);  // one byte too long
        f.send(p);
        EXPECT_TRUE(f.take(port).empty() || port == crtp::Port::Link) << int(port);
        if (p.size >= 2) {
            p.size = static_cast<std::uint8_t>(p.size - 2);  // one byte short
            f.send(p);
            EXPECT_TRUE(f.take(port).empty() || port == crtp::Port::Link) << int(port);
        }
    }
}

}  // namespace
}  // namespace ns::fw
