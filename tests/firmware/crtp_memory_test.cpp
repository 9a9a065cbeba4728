// Memory service (port 4): the list, reads and writes against memories of our own (one
// read-only), and the choices where the stock firmware would crash or overrun its packet:
// unknown ids, reads longer than a reply can carry, packets too short to hold [id, addr].
#include <array>

#include "crtp_test_fixture.hpp"

namespace ns::fw {
namespace {

// A read-only memory with a serial (like a 1-wire deck EEPROM): byte i reads as i ^ 0x5A.
class RomDevice final : public MemoryDevice {
public:
    std::uint8_t type() const override { return crtp::mem_type::kOneWire; }
    std::uint32_t size() const override { return 112; }
    std::array<std::uint8_t, crtp::kMemSerialBytes> serial() const override {
        return {0xBC, 1, 2, 3, 4, 5, 6, 7};
    }
    bool read(std::uint32_t address, std::span<std::uint8_t> out) const override {
        if (!memRangeInside(address, static_cast<std::uint32_t>(out.size()), size())) {
            return false;
        }
        for (std::size_t i = 0; i < out.size(); ++i) {
            out[i] = static_cast<std::uint8_t>((address + i) ^ 0x5A);
        }
        return true;
    }
    bool write(std::uint32_t, std::span<const std::uint8_t>) override { return false; }
};

struct ServiceRig {
    ServiceRig() : service(out, memories) {}
    std::optional<crtp::Packet> send(const crtp::Packet& p) {
        out.clear();
        service.handle(p);
        crtp::Packet r;
        if (out.size() != 1 || !out.pop(r)) {
            return std::nullopt;
        }
        return r;
    }

    Outbox out;
    TrajectoryMemory trajectory;
    RomDevice rom;
    std::array<MemoryDevice*, 2> memories{&trajectory, &rom};
    MemoryService service;
};

crtp::Packet writeRequest(std::uint8_t id, std::uint32_t address, std::size_t n,
                          std::uint8_t fill) {
    crtp::MemWriteRequest w;
    w.id = id;
    w.address = address;
    std::array<std::uint8_t, crtp::kMemMaxWriteBytes> bytes{};
    bytes.fill(fill);
    w.data.assign(std::span<const std::uint8_t>(bytes.data(), n));
    return *crtp::encodeMemWriteRequest(w);
}

std::uint8_t writeStatus(ServiceRig& r, const crtp::Packet& request) {
    const auto reply = r.send(request);
    EXPECT_TRUE(reply);
    const auto d = reply ? crtp::decodeMemWriteReply(*reply) : crtp::Decoded<crtp::MemWriteReply>{};
    EXPECT_TRUE(d);
    EXPECT_EQ(d->id, request.data[0]);
    return d ? d->status : 0xFF;
}

crtp::Decoded<crtp::MemReadReply> read(ServiceRig& r, std::uint8_t id, std::uint32_t address,
                                       std::uint8_t length) {
    const auto reply = r.send(crtp::encodeMemReadRequest({id, address, length}));
    EXPECT_TRUE(reply);
    return reply ? crtp::decodeMemReadReply(*reply) : crtp::Decoded<crtp::MemReadReply>{};
}

TEST(MemoryService, ListsEveryMemoryWithTypeSizeAndSerial) {
    ServiceRig r;
    const auto count = r.send(crtp::encodeMemCountRequest());
    const auto traj_reply = r.send(crtp::encodeMemInfoRequest({0}));
    const auto rom_reply = r.send(crtp::encodeMemInfoRequest({1}));
    ASSERT_TRUE(count && traj_reply && rom_reply);
    EXPECT_EQ(crtp::decodeMemCountReply(*count)->count, 2);
    const auto traj = crtp::decodeMemInfoReply(*traj_reply);
    ASSERT_TRUE(traj);
    EXPECT_EQ(traj->type, 0x12);
    EXPECT_EQ(traj->size_bytes, 4096u);
    EXPECT_EQ(traj->serial, (std::array<std::uint8_t, 8>{}));
    const auto rom = crtp::decodeMemInfoReply(*rom_reply);
    ASSERT_TRUE(rom);
    EXPECT_EQ(rom->type, 0x01);
    EXPECT_EQ(rom->size_bytes, 112u);
    EXPECT_EQ(rom->serial[0], 0xBC);
}

TEST(MemoryService, UnknownIdInfoIsDroppedAndCounted) {
    ServiceRig r;
    EXPECT_FALSE(r.send(crtp::encodeMemInfoRequest({2})));
    EXPECT_FALSE(r.send(crtp::encodeMemInfoRequest({255})));
    EXPECT_EQ(r.service.rejected(), 2u);
}

TEST(MemoryService, ReadOnlyUnknownIdAndOutOfRangeAnswerEio) {
    ServiceRig r;
    EXPECT_EQ(writeStatus(r, writeRequest(1, 0, 4, 0x11)), crtp::kMemStatusIoError);  // read-only
    EXPECT_EQ(writeStatus(r, writeRequest(2, 0, 4, 0x11)), crtp::kMemStatusIoError);  // no id 2
    EXPECT_EQ(writeStatus(r, writeRequest(0, 4095, 2, 0x11)), crtp::kMemStatusIoError);
    EXPECT_EQ(writeStatus(r, writeRequest(0, 4095, 1, 0x11)), crtp::kMemStatusOk);
    EXPECT_EQ(writeStatus(r, writeRequest(0, 4096, 0, 0x11)), crtp::kMemStatusOk);  // empty, stock
    EXPECT_EQ(r.trajectory.bytes()[4095], 0x11);
    EXPECT_EQ(r.trajectory.writeCount(), 2u);

    const auto rom = read(r, 1, 100, 12);
    ASSERT_TRUE(rom);
    EXPECT_EQ(rom->status, 0);
    ASSERT_EQ(rom->data.size, 12);
    EXPECT_EQ(rom->data.bytes[0], 100 ^ 0x5A);
    EXPECT_EQ(read(r, 1, 101, 12)->status, crtp::kMemStatusIoError);
    EXPECT_EQ(read(r, 1, 101, 12)->data.size, 0);
    EXPECT_EQ(read(r, 7, 0, 1)->status, crtp::kMemStatusIoError);
    // A reply holds 24 data bytes; stock would write past its packet for more.
    EXPECT_EQ(read(r, 0, 0, 24)->data.size, 24);
    EXPECT_EQ(read(r, 0, 0, 25)->status, crtp::kMemStatusIoError);
    EXPECT_EQ(read(r, 0, 0, 255)->status, crtp::kMemStatusIoError);
}

TEST(MemoryService, MalformedPacketsGetNoAnswer) {
    ServiceRig r;
    // Write shorter than [id, addr]: stock computes a wrapped length and copies garbage.
    crtp::Packet w = writeRequest(0, 0, 0, 0);
    w.size = 4;
    EXPECT_FALSE(r.send(w));
    crtp::Packet rd = crtp::encodeMemReadRequest({0, 0, 4});
    rd.size = 7;
    EXPECT_FALSE(r.send(rd));
    crtp::Packet count = crtp::encodeMemCountRequest();
    count.size = 2;
    EXPECT_FALSE(r.send(count));
    crtp::Packet version = crtp::encodeMemCountRequest();
    version.data[0] = 0;  // CMD_INFO_VER: named by cflib, ignored by stock
    EXPECT_FALSE(r.send(version));
    crtp::Packet ch3 = crtp::encodeMemCountRequest();
    ch3.header = static_cast<std::uint8_t>(ch3.header | 0x03);
    EXPECT_FALSE(r.send(ch3));
    EXPECT_EQ(r.trajectory.writeCount(), 0u);
    EXPECT_EQ(r.service.handled(), 0u);
}

TEST(MemoryService, PieceAccessorRefusesPiecesPastTheEnd) {
    TrajectoryMemory m;
    EXPECT_TRUE(m.poly4d(0, 30));   // 30 × 132 + 132 = 4092
    EXPECT_FALSE(m.poly4d(0, 31));  // would end at 4224
    EXPECT_TRUE(m.poly4d(4096 - 132, 0));
    EXPECT_FALSE(m.poly4d(4096 - 131, 0));
    EXPECT_FALSE(m.poly4d(0xFFFFFFFFu, 0xFFFFFFFFu));
}

TEST(MemoryService, RouterAnswersPort4AndCountsNothingUnroutable) {
    test::RouterFixture f;
    const std::uint32_t before = f.router.unroutable();
    const auto reply = f.exchange(crtp::encodeMemCountRequest());
    ASSERT_TRUE(reply);
    EXPECT_EQ(crtp::decodeMemCountReply(*reply)->count, 1);
    EXPECT_EQ(f.router.unroutable(), before);
}

}  // namespace
}  // namespace ns::fw
