// The memory client and the trajectory upload (radio/memory_client.hpp,
// radio/trajectory_upload.hpp): against the real firmware's memory service and high-level
// commander through the emulated Crazyradio (the path of a simulated vehicle of `serve`), and
// against a scripted vehicle for the failures a real one rarely shows (no trajectory memory, a
// refused chunk, silence).
#include <gtest/gtest.h>

#include <cstdio>
#include <deque>
#include <mutex>
#include <random>

#include "firmware/crtp_router.hpp"
#include "firmware_vehicle.hpp"
#include "radio/air/nrf_radio_peer.hpp"
#include "radio/emulated_dongle.hpp"
#include "radio/memory_client.hpp"
#include "radio/swarm_scheduler.hpp"
#include "radio/trajectory_upload.hpp"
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
        vehicle = std::make_unique<FirmwareVehicle>(air, fake::vehicleAddress(0));
        scheduler->addVehicle(fake::vehicleUri(0));
        MemoryClientConfig mc;
        mc.clock = [this] { return dongle->now(); };
        memory = std::make_unique<MemoryClient>(scheduler->link(0), mc);
        uploader = std::make_unique<TrajectoryUploader>(scheduler->link(0), *memory,
                                                        RequestOptions{}, mc.clock);
        router = std::make_unique<CrtpClientRouter>(scheduler->link(0));
        router->add(*memory);
        router->add(*uploader);
    }
    template <class Pred>
    bool runUntil(Pred done, std::chrono::milliseconds budget = 5000ms) {
        for (int ms = 0; ms < budget.count(); ++ms) {
            if (done()) {
                return true;
            }
            next += 1ms;
            scheduler->runUntil(next);
            vehicle->tick();
            router->tick();
        }
        return done();
    }
    std::shared_ptr<EmulatedAir> air = std::make_shared<EmulatedAir>();
    std::unique_ptr<EmulatedDongle> dongle;
    std::unique_ptr<SwarmScheduler> scheduler;
    std::unique_ptr<FirmwareVehicle> vehicle;
    std::unique_ptr<MemoryClient> memory;
    std::unique_ptr<TrajectoryUploader> uploader;
    std::unique_ptr<CrtpClientRouter> router;
    std::chrono::nanoseconds next{0};
};

std::vector<ns::crtp::Poly4dPiece> randomPieces(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> c(-1.0f, 1.0f);
    std::vector<ns::crtp::Poly4dPiece> pieces(n);
    for (auto& p : pieces) {
        p.duration_s = 0.25f + 0.5f * (c(rng) + 1.0f);
        for (auto& axis : p.axes) {
            for (float& v : axis) {
                v = c(rng);
            }
        }
    }
    return pieces;
}

struct Upload {
    std::optional<TrajectoryUploadResult> result;
    std::vector<std::pair<std::size_t, std::size_t>> progress;
};

TrajectoryUploadStatus startUpload(TrajectoryUploader& u, Upload& out,
                                   std::vector<ns::crtp::Poly4dPiece> pieces, uint8_t id,
                                   uint32_t offset) {
    return u.upload(
        TrajectoryUploadRequest{std::move(pieces), id, offset},
        [&out](std::size_t a, std::size_t b) { out.progress.emplace_back(a, b); },
        [&out](const TrajectoryUploadResult& r) { out.result = r; });
}

}  // namespace

TEST(MemoryClient, ListsTheFirmwaresTrajectoryMemory) {
    Rig rig;
    std::optional<MemoryResult> done;
    std::vector<MemoryInfo> found;
    ASSERT_EQ(rig.memory->list([&](const MemoryResult& r, const std::vector<MemoryInfo>& m) {
        done = r;
        found = m;
    }),
              MemoryStatus::Ok);
    EXPECT_EQ(rig.memory->list({}), MemoryStatus::Busy);
    ASSERT_TRUE(rig.runUntil([&] { return done.has_value(); }));
    ASSERT_TRUE(done->ok()) << done->message;
    ASSERT_EQ(found.size(), 1u);
    EXPECT_EQ(found[0].id, 0);
    EXPECT_EQ(found[0].type, ns::crtp::mem_type::kTrajectory);
    EXPECT_EQ(found[0].size_bytes, 4096u);
    ASSERT_TRUE(rig.memory->findType(ns::crtp::mem_type::kTrajectory));
    EXPECT_FALSE(rig.memory->findType(ns::crtp::mem_type::kI2cEeprom));
    // Too long for the memory: refused before anything is sent.
    const std::vector<uint8_t> bytes(100);
    EXPECT_EQ(rig.memory->write(0, 4000, bytes, {}, {}), MemoryStatus::TooSmall);
    EXPECT_EQ(rig.memory->checkWrite(0, 4000, 100).message,
              "100 bytes at 0xfa0 do not fit memory 0 (4096 bytes): room for 96");
    EXPECT_EQ(rig.memory->write(3, 0, bytes, {}, {}), MemoryStatus::NoSuchMemory);
}

TEST(TrajectoryUpload, TheVehiclesMemoryHoldsExactlyThePiecesAndDefineSucceeds) {
    Rig rig;
    const auto pieces = randomPieces(24, 1);
    Upload up;
    ASSERT_EQ(startUpload(*rig.uploader, up, pieces, 3, 0), TrajectoryUploadStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return up.result.has_value(); }, 10000ms));
    ASSERT_TRUE(up.result->ok()) << up.result->message;
    // Listing, 132 chunks one at a time and DEFINE, in virtual radio time.
    std::printf("upload of 24 pieces: %.0f ms\n",
                std::chrono::duration<double, std::milli>(rig.next).count());
    EXPECT_LT(rig.next, 2s);

    // Written in 24-byte chunks, each reported: 3168 bytes, 132 chunks.
    const std::size_t total = 24 * ns::crtp::kPoly4dBytes;
    ASSERT_EQ(up.progress.size(), (total + 23) / 24);
    EXPECT_EQ(up.progress.front(), (std::pair<std::size_t, std::size_t>{24, total}));
    EXPECT_EQ(up.progress.back(), (std::pair<std::size_t, std::size_t>{total, total}));
    const auto& mem = rig.vehicle->router.trajectoryMemory();
    const std::vector<uint8_t> packed = packTrajectory(pieces);
    EXPECT_TRUE(std::equal(packed.begin(), packed.end(), mem.bytes().begin()));
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const auto back = mem.poly4d(0, static_cast<uint32_t>(i));
        ASSERT_TRUE(back);
        EXPECT_EQ(back->axes, pieces[i].axes);
        EXPECT_EQ(back->duration_s, pieces[i].duration_s);
    }
    EXPECT_EQ(mem.bytes()[total], 0);  // nothing beyond

    // DEFINE answered 0: the planner knows id 3. On the ground START is refused as "not
    // flying" (1), where an undefined id is ENOEXEC (8).
    std::optional<TrajectoryUploadResult> started;
    ns::crtp::HlStartTrajectory start;
    start.trajectory_id = 3;
    start.relative_position = true;
    ASSERT_EQ(rig.uploader->start(start, [&](const auto& r) { started = r; }),
              TrajectoryUploadStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return started.has_value(); }));
    EXPECT_EQ(started->status, TrajectoryUploadStatus::Refused);
    EXPECT_EQ(started->vehicle_result, 1);
    EXPECT_NE(started->message.find("must be flying"), std::string::npos);
    started.reset();
    start.trajectory_id = 4;
    rig.uploader->start(start, [&](const auto& r) { started = r; });
    ASSERT_TRUE(rig.runUntil([&] { return started.has_value(); }));
    EXPECT_EQ(started->vehicle_result, 8);
}

TEST(TrajectoryUpload, ASecondTrajectoryAtAnOffsetAndAFullMemory) {
    Rig rig;
    Upload first, second, third;
    ASSERT_EQ(startUpload(*rig.uploader, first, randomPieces(24, 2), 1, 0),
              TrajectoryUploadStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return first.result.has_value(); }, 10000ms));
    ASSERT_TRUE(first.result->ok()) << first.result->message;
    // Seven more pieces fill the memory to its last 4 bytes.
    const uint32_t offset = 24 * ns::crtp::kPoly4dBytes;
    const auto tail = randomPieces(7, 3);
    ASSERT_EQ(startUpload(*rig.uploader, second, tail, 2, offset), TrajectoryUploadStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return second.result.has_value(); }, 10000ms));
    ASSERT_TRUE(second.result->ok()) << second.result->message;
    const auto& mem = rig.vehicle->router.trajectoryMemory();
    EXPECT_EQ(mem.poly4d(offset, 6)->axes, tail[6].axes);
    // An eighth does not fit: refused without a byte written.
    const uint32_t writes = mem.writeCount();
    ASSERT_EQ(startUpload(*rig.uploader, third, randomPieces(8, 4), 3, offset),
              TrajectoryUploadStatus::Ok);
    ASSERT_TRUE(rig.runUntil([&] { return third.result.has_value(); }));
    EXPECT_EQ(third.result->status, TrajectoryUploadStatus::DoesNotFit);
    EXPECT_EQ(third.result->message,
              "8 pieces need 1056 bytes at offset 3168: the 4096-byte trajectory memory has room "
              "for 7 pieces there");
    EXPECT_EQ(mem.writeCount(), writes);
    EXPECT_TRUE(third.progress.empty());
    EXPECT_EQ(startUpload(*rig.uploader, third, {}, 3, 0), TrajectoryUploadStatus::Empty);
}

// ---- a scripted vehicle -------------------------------------------------------------------

namespace {

// Answers what `answer` returns for each packet sent, 2 ms later, on a virtual clock.
class ScriptedVehicle : public CrtpConnection {
public:
    using Answer = std::function<std::optional<ns::crtp::Packet>(const ns::crtp::Packet&)>;
    explicit ScriptedVehicle(Answer answer) : answer_(std::move(answer)) {}

    bool send(const ns::crtp::Packet& p, Priority) override {
        sent.push_back(p);
        if (auto a = answer_(p)) {
            due_.emplace_back(now + 2ms, *a);
        }
        return true;
    }
    void setReceiveHandler(std::function<void(const ns::crtp::Packet&)> h) override {
        handler_ = std::move(h);
    }
    std::optional<ns::crtp::Packet> receive(std::chrono::milliseconds) override {
        return std::nullopt;
    }
    LinkState state() const override { return LinkState::Connected; }
    LinkStats stats() const override { return {}; }
    std::string uri() const override { return "scripted://0"; }

    void run(std::chrono::milliseconds dt, CrtpClientRouter& router) {
        for (auto end = now + dt; now < end;) {
            now += 1ms;
            while (!due_.empty() && due_.front().first <= now) {
                const auto p = due_.front().second;
                due_.pop_front();
                if (handler_) {
                    handler_(p);
                }
            }
            router.tick();
        }
    }

    std::chrono::nanoseconds now{0};
    std::vector<ns::crtp::Packet> sent;

private:
    Answer answer_;
    std::deque<std::pair<std::chrono::nanoseconds, ns::crtp::Packet>> due_;
    std::function<void(const ns::crtp::Packet&)> handler_;
};

// A vehicle with `count` trajectory memories of 4096 bytes whose writes answer `write_status`
// (nullopt: never answered) and whose DEFINE answers 0.
ScriptedVehicle::Answer scripted(uint8_t count, std::optional<uint8_t> write_status,
                                 int* writes_seen = nullptr, int drop_first_answers = 0) {
    auto dropped = std::make_shared<int>(0);
    return [=](const ns::crtp::Packet& p) -> std::optional<ns::crtp::Packet> {
        if (ns::crtp::decodeMemCountRequest(p)) {
            return ns::crtp::encodeMemCountReply({count});
        }
        if (const auto info = ns::crtp::decodeMemInfoRequest(p)) {
            ns::crtp::MemInfo m;
            m.id = info->id;
            m.type = ns::crtp::mem_type::kTrajectory;
            m.size_bytes = 4096;
            return ns::crtp::encodeMemInfoReply(m);
        }
        if (const auto w = ns::crtp::decodeMemWriteRequest(p)) {
            if (writes_seen != nullptr) {
                ++*writes_seen;
            }
            if (!write_status || (*dropped)++ < drop_first_answers) {
                return std::nullopt;
            }
            return ns::crtp::encodeMemWriteReply({w->id, w->address, *write_status});
        }
        if (ns::crtp::decodeHlDefineTrajectory(p)) {
            return ns::crtp::encodeHlReply(p, 0);
        }
        return std::nullopt;
    };
}

struct ScriptedRig {
    explicit ScriptedRig(ScriptedVehicle::Answer a) : link(std::move(a)) {
        MemoryClientConfig mc;
        mc.clock = [this] { return link.now; };
        memory = std::make_unique<MemoryClient>(link, mc);
        uploader = std::make_unique<TrajectoryUploader>(link, *memory, RequestOptions{}, mc.clock);
        router = std::make_unique<CrtpClientRouter>(link);
        router->add(*memory);
        router->add(*uploader);
    }
    ScriptedVehicle link;
    std::unique_ptr<MemoryClient> memory;
    std::unique_ptr<TrajectoryUploader> uploader;
    std::unique_ptr<CrtpClientRouter> router;
};

}  // namespace

TEST(TrajectoryUpload, AVehicleWithoutTrajectoryMemory) {
    ScriptedRig rig(scripted(0, 0));
    Upload up;
    ASSERT_EQ(startUpload(*rig.uploader, up, randomPieces(2, 5), 1, 0), TrajectoryUploadStatus::Ok);
    rig.link.run(100ms, *rig.router);
    ASSERT_TRUE(up.result);
    EXPECT_EQ(up.result->status, TrajectoryUploadStatus::NoMemory);
    EXPECT_EQ(up.result->message, "the vehicle has no trajectory memory (type 0x12)");
}

TEST(TrajectoryUpload, ARefusedChunkEndsTheUploadAndSaysWhere) {
    int writes = 0;
    ScriptedRig rig(scripted(1, ns::crtp::kMemStatusIoError, &writes));
    Upload up;
    startUpload(*rig.uploader, up, randomPieces(2, 6), 1, 48);
    rig.link.run(100ms, *rig.router);
    ASSERT_TRUE(up.result);
    EXPECT_EQ(up.result->status, TrajectoryUploadStatus::WriteFailed);
    EXPECT_EQ(up.result->message, "the vehicle refused the write at 0x30 of memory 0 (status 5)");
    EXPECT_EQ(writes, 1);  // no DEFINE after a failed write, no further chunks
    for (const auto& p : rig.link.sent) {
        EXPECT_FALSE(ns::crtp::decodeHlDefineTrajectory(p));
    }
}

TEST(TrajectoryUpload, LostAnswersAreResentAndSilenceTimesOut) {
    {
        int writes = 0;
        ScriptedRig rig(scripted(1, 0, &writes, 2));  // the first two answers lost
        Upload up;
        startUpload(*rig.uploader, up, randomPieces(1, 7), 1, 0);
        rig.link.run(2000ms, *rig.router);
        ASSERT_TRUE(up.result);
        EXPECT_TRUE(up.result->ok()) << up.result->message;
        EXPECT_EQ(writes, 6 + 2);  // 132 bytes = 6 chunks, the first sent three times
    }
    {
        int writes = 0;
        ScriptedRig rig(scripted(1, std::nullopt, &writes));
        Upload up;
        startUpload(*rig.uploader, up, randomPieces(1, 8), 1, 0);
        rig.link.run(3000ms, *rig.router);
        ASSERT_TRUE(up.result);
        EXPECT_EQ(up.result->status, TrajectoryUploadStatus::WriteFailed);
        EXPECT_EQ(up.result->message,
                  "no answer to the write at 0x0 of memory 0 after every resend");
        EXPECT_EQ(writes, 6);  // the first try and five resends
        EXPECT_TRUE(up.progress.empty());
    }
}
