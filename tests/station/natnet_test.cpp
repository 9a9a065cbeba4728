// NatNet decoder and client, against packets built byte by byte here from the documented layout
// (NatNet SDK PacketClient), not with the station's own code.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <mutex>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "app/sim/natnet.hpp"
#include "app/station/natnet_client.hpp"
#include "app/station/natnet_protocol.hpp"

using namespace ns::station;

namespace {

class Bytes {
public:
    template <typename T>
    Bytes& put(T v) {
        const auto* p = reinterpret_cast<const uint8_t*>(&v);
        b_.insert(b_.end(), p, p + sizeof(T));
        return *this;
    }
    Bytes& str(const std::string& s) {
        b_.insert(b_.end(), s.begin(), s.end());
        b_.push_back(0);
        return *this;
    }
    Bytes& raw(const std::vector<uint8_t>& v) {
        b_.insert(b_.end(), v.begin(), v.end());
        return *this;
    }
    std::size_t size() const { return b_.size(); }
    const std::vector<uint8_t>& data() const { return b_; }

private:
    std::vector<uint8_t> b_;
};

struct Body {
    int32_t id;
    float x, y, z, qx, qy, qz, qw;
    bool tracked;
};

std::vector<uint8_t> rigidBody(const Body& b) {
    Bytes r;
    r.put<int32_t>(b.id).put(b.x).put(b.y).put(b.z).put(b.qx).put(b.qy).put(b.qz).put(b.qw);
    r.put<float>(0.0002f).put<int16_t>(b.tracked ? 1 : 0);
    return r.data();
}

// A section: count, [4.1: byte count], contents.
void section(Bytes& out, bool sizes, int32_t count, const std::vector<uint8_t>& contents) {
    out.put<int32_t>(count);
    if (sizes) {
        out.put<int32_t>(static_cast<int32_t>(contents.size()));
    }
    out.raw(contents);
}

std::vector<uint8_t> framePacket(bool v41, int32_t frame_number, const std::vector<Body>& bodies,
                                 double timestamp = 12.5, bool eod = true) {
    Bytes p;
    p.put<int32_t>(frame_number);
    {
        Bytes sets;  // one marker set "cf1" with two markers, one "all" with none
        sets.str("cf1").put<int32_t>(2);
        for (int i = 0; i < 6; ++i) {
            sets.put<float>(0.1f * static_cast<float>(i));
        }
        sets.str("all").put<int32_t>(0);
        section(p, v41, 2, sets.data());
    }
    {
        Bytes other;
        other.put(1.0f).put(2.0f).put(3.0f);
        section(p, v41, 1, other.data());
    }
    {
        Bytes rbs;
        for (const Body& b : bodies) {
            rbs.raw(rigidBody(b));
        }
        section(p, v41, static_cast<int32_t>(bodies.size()), rbs.data());
    }
    {
        Bytes sk;  // one skeleton with one bone
        sk.put<int32_t>(7).put<int32_t>(1).raw(rigidBody({99, 0, 0, 0, 0, 0, 0, 1, true}));
        section(p, v41, 1, sk.data());
    }
    if (v41) {
        section(p, true, 0, {});  // assets
    }
    {
        Bytes lm;  // two labeled markers, 26 bytes each
        for (int i = 0; i < 2; ++i) {
            lm.put<int32_t>(0x00010000 + i).put(0.5f).put(0.5f).put(0.5f).put(0.01f);
            lm.put<int16_t>(0).put(0.0001f);
        }
        section(p, v41, 2, lm.data());
    }
    {
        Bytes fp;  // one force plate: 2 channels with 1 and 3 frames
        fp.put<int32_t>(1).put<int32_t>(2).put<int32_t>(1).put(5.0f);
        fp.put<int32_t>(3).put(1.0f).put(2.0f).put(3.0f);
        section(p, v41, 1, fp.data());
    }
    section(p, v41, 0, {});  // devices
    p.put<uint32_t>(0x01020304).put<uint32_t>(0).put<double>(timestamp);
    p.put<uint64_t>(111).put<uint64_t>(222).put<uint64_t>(333);
    if (v41) {
        p.put<uint32_t>(0).put<uint32_t>(0);
    }
    p.put<int16_t>(0);
    if (eod) {
        p.put<int32_t>(0);
    }
    Bytes msg;
    msg.put<uint16_t>(7).put<uint16_t>(static_cast<uint16_t>(p.size())).raw(p.data());
    return msg.data();
}

const std::vector<Body> kBodies = {
    {1, 0.5f, -1.25f, 0.75f, 0.0f, 0.0f, 0.38268343f, 0.92387953f, true},  // 45° yaw
    {2, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, false},                  // lost: zeros
    {13, -2.0f, 3.0f, 1.5f, 0.0f, 0.0f, 0.0f, 1.0f, true},
};

}  // namespace

TEST(NatNetDecoder, DecodesRigidBodiesOf41Frames) {
    const auto pkt = framePacket(true, 4242, kBodies, 33.25);
    const NatNetDecoded d = decodeNatNet(pkt, NatNetVersion{4, 1});
    ASSERT_EQ(d.kind, NatNetDecoded::Kind::Frame) << d.error;
    EXPECT_EQ(d.frame.frame_number, 4242u);
    EXPECT_DOUBLE_EQ(d.frame.timestamp_s, 33.25);
    ASSERT_EQ(d.frame.bodies.size(), 3u);
    const RigidBodyPose& a = d.frame.bodies[0];
    EXPECT_EQ(a.id, 1);
    EXPECT_TRUE(a.tracked);
    EXPECT_FLOAT_EQ(a.position_m.x(), 0.5f);
    EXPECT_FLOAT_EQ(a.position_m.y(), -1.25f);
    EXPECT_FLOAT_EQ(a.position_m.z(), 0.75f);
    const ns::Vec3 x_world = a.q_mv * ns::Vec3::UnitX();  // 45° yaw: x axis to (1, 1)/√2
    EXPECT_NEAR(x_world.x(), std::sqrt(0.5f), 1e-5f);
    EXPECT_NEAR(x_world.y(), std::sqrt(0.5f), 1e-5f);
    EXPECT_FALSE(d.frame.bodies[1].tracked);
    EXPECT_EQ(d.frame.bodies[2].id, 13);
    EXPECT_EQ(d.info.marker_sets, 2u);
    EXPECT_EQ(d.info.skeletons, 1u);
    EXPECT_EQ(d.info.labeled_markers, 2u);
    EXPECT_EQ(d.info.force_plates, 1u);
    EXPECT_EQ(d.info.timecode, 0x01020304u);
    EXPECT_EQ(d.info.transmit, 333u);
}

TEST(NatNetDecoder, Decodes3xFramesAndTheLayoutsDoNotMix) {
    const auto v3 = framePacket(false, 9, kBodies);
    const auto v41 = framePacket(true, 9, kBodies);
    const NatNetDecoded d = decodeNatNet(v3, NatNetVersion{3, 1});
    ASSERT_EQ(d.kind, NatNetDecoded::Kind::Frame) << d.error;
    ASSERT_EQ(d.frame.bodies.size(), 3u);
    EXPECT_FLOAT_EQ(d.frame.bodies[2].position_m.y(), 3.0f);
    // 4.0 has the 3.x frame layout.
    EXPECT_EQ(decodeNatNet(v3, NatNetVersion{4, 0}).kind, NatNetDecoded::Kind::Frame);
    EXPECT_EQ(decodeNatNet(v3, NatNetVersion{4, 1}).kind, NatNetDecoded::Kind::Malformed);
    EXPECT_EQ(decodeNatNet(v41, NatNetVersion{3, 0}).kind, NatNetDecoded::Kind::Malformed);
    // Version 2 layouts are refused outright.
    EXPECT_EQ(decodeNatNet(v3, NatNetVersion{2, 10}).kind, NatNetDecoded::Kind::Malformed);
}

TEST(NatNetDecoder, EndOfDataMarkerIsOptionalButOtherTrailingBytesAreNot) {
    EXPECT_EQ(decodeNatNet(framePacket(true, 1, kBodies, 1.0, false), NatNetVersion{4, 1}).kind,
              NatNetDecoded::Kind::Frame);
    auto pkt = framePacket(true, 1, kBodies);
    pkt.push_back(0);
    const uint16_t n = static_cast<uint16_t>(pkt.size() - 4);
    std::memcpy(pkt.data() + 2, &n, 2);
    const NatNetDecoded d = decodeNatNet(pkt, NatNetVersion{4, 1});
    EXPECT_EQ(d.kind, NatNetDecoded::Kind::Malformed);
    EXPECT_NE(d.error.find("unexpected bytes"), std::string::npos) << d.error;
}

TEST(NatNetDecoder, EveryTruncationIsRejected) {
    for (bool v41 : {true, false}) {
        const auto pkt = framePacket(v41, 5, kBodies, 1.0, false);
        const NatNetVersion v = v41 ? NatNetVersion{4, 1} : NatNetVersion{3, 0};
        for (std::size_t len = 0; len < pkt.size(); ++len) {
            std::vector<uint8_t> cut(pkt.begin(), pkt.begin() + static_cast<long>(len));
            // As received (the length field no longer matches) ...
            EXPECT_EQ(decodeNatNet(cut, v).kind, NatNetDecoded::Kind::Malformed) << len;
            // ... and with a length field that agrees, so the inner checks must catch it.
            if (len >= 4) {
                const uint16_t n = static_cast<uint16_t>(len - 4);
                std::memcpy(cut.data() + 2, &n, 2);
                const NatNetDecoded d = decodeNatNet(cut, v);
                EXPECT_EQ(d.kind, NatNetDecoded::Kind::Malformed)
                    << "v41=" << v41 << " len=" << len;
                EXPECT_FALSE(d.error.empty());
            }
        }
    }
}

TEST(NatNetDecoder, HugeCountsAreRejectedBeforeAnythingIsRead) {
    Bytes p;
    p.put<int32_t>(1);                            // frame number
    p.put<int32_t>(0).put<int32_t>(0);            // marker sets (4.1: count, bytes)
    p.put<int32_t>(0).put<int32_t>(0);            // other markers
    p.put<int32_t>(0x7FFFFFFF).put<int32_t>(38);  // rigid bodies: absurd count
    p.raw(rigidBody(kBodies[0]));
    Bytes msg;
    msg.put<uint16_t>(7).put<uint16_t>(static_cast<uint16_t>(p.size())).raw(p.data());
    const NatNetDecoded d = decodeNatNet(msg.data(), NatNetVersion{4, 1});
    EXPECT_EQ(d.kind, NatNetDecoded::Kind::Malformed);
    EXPECT_NE(d.error.find("rigid body count"), std::string::npos) << d.error;
}

TEST(NatNetDecoder, RandomCorruptionNeverCrashesAndMostlyRejects) {
    std::mt19937 rng(7);
    const auto base = framePacket(true, 77, kBodies);
    int frames = 0, malformed = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        auto pkt = base;
        const int flips = 1 + static_cast<int>(rng() % 8);
        for (int i = 0; i < flips; ++i) {
            pkt[rng() % pkt.size()] = static_cast<uint8_t>(rng());
        }
        if (rng() % 4 == 0) {
            pkt.resize(rng() % (pkt.size() + 8));
        }
        const NatNetDecoded d = decodeNatNet(pkt, NatNetVersion{4, 1});
        if (d.kind == NatNetDecoded::Kind::Frame) {
            ++frames;
            for (const RigidBodyPose& b : d.frame.bodies) {
                ASSERT_TRUE(b.position_m.allFinite());
                ASSERT_NEAR(b.q_mv.norm(), 1.0f, 1e-4f);
            }
        } else if (d.kind == NatNetDecoded::Kind::Malformed) {
            ++malformed;
        }
    }
    EXPECT_GT(malformed, 1000);
    EXPECT_GT(frames, 0);  // flips inside float fields still decode
}

TEST(NatNetDecoder, ServerInfoGivesTheStreamVersion) {
    Bytes p;
    std::string name = "Motive";
    name.resize(256, '\0');
    p.raw(std::vector<uint8_t>(name.begin(), name.end()));
    p.put<uint8_t>(3).put<uint8_t>(1).put<uint8_t>(0).put<uint8_t>(0);
    p.put<uint8_t>(4).put<uint8_t>(1).put<uint8_t>(0).put<uint8_t>(0);
    p.put<uint64_t>(10000000);  // 4.x: high-resolution clock frequency, ignored
    Bytes msg;
    msg.put<uint16_t>(1).put<uint16_t>(static_cast<uint16_t>(p.size())).raw(p.data());
    const NatNetDecoded d = decodeNatNet(msg.data(), NatNetVersion{3, 0});
    ASSERT_EQ(d.kind, NatNetDecoded::Kind::ServerInfo) << d.error;
    EXPECT_EQ(d.server.application, "Motive");
    EXPECT_EQ(d.server.nat_net_version[0], 4);
    EXPECT_EQ(d.server.nat_net_version[1], 1);

    NatNetClientConfig c;
    c.send_connect = false;
    NatNetClient client(c);
    client.handleDatagram(msg.data());
    ASSERT_TRUE(client.streamVersion().has_value());
    EXPECT_EQ(*client.streamVersion(), (NatNetVersion{4, 1}));
}

TEST(NatNetDecoder, ConnectRequestIsFullSizeWithTheVersionAskedFor) {
    // As NaturalPoint's clients send it: 271 bytes, "Ping", the version at byte 265.
    const auto m = encodeNatNetConnect(NatNetVersion{3, 1});
    ASSERT_EQ(m.size(), 4u + 271u);
    EXPECT_EQ(m[0], 0);
    EXPECT_EQ(m[1], 0);
    EXPECT_EQ(m[2] | m[3] << 8, 271);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(m.data() + 4)), "Ping");
    EXPECT_EQ(m[4 + 265], 3);
    EXPECT_EQ(m[4 + 266], 1);
    EXPECT_EQ(encodeNatNetConnect()[4 + 265], 4);
}

TEST(NatNetDecoder, ServerInfoTellsHowTheServerStreams) {
    ns::sim::natnet::ServerInfo s;
    s.multicast = false;
    s.data_port = 1600;
    s.clock_hz = 3000000;
    const NatNetDecoded d = decodeNatNet(ns::sim::natnet::encodeServerInfo(s), NatNetVersion{4, 1});
    ASSERT_EQ(d.kind, NatNetDecoded::Kind::ServerInfo) << d.error;
    ASSERT_TRUE(d.server.connection.has_value());
    EXPECT_FALSE(d.server.connection->multicast);
    EXPECT_EQ(d.server.connection->data_port, 1600);
    EXPECT_EQ(d.server.connection->clock_hz, 3000000u);
}

TEST(NatNetClient, RepeatedAndOldFramesAreCountedNotDelivered) {
    NatNetClientConfig c;
    c.send_connect = false;
    NatNetClient client(c);
    std::vector<uint64_t> got;
    client.setFrameHandler([&](const MocapFrame& f) { got.push_back(f.frame_number); });
    for (int n : {1, 2, 2, 3, 1, 4}) {
        client.handleDatagram(framePacket(true, n, kBodies));
    }
    EXPECT_EQ(got, (std::vector<uint64_t>{1, 2, 3, 4}));
    const MocapStats s = client.stats();
    EXPECT_EQ(s.repeated, 1u);
    EXPECT_EQ(s.backwards, 1u);
    EXPECT_EQ(s.frames, 4u);
}

TEST(NatNetClient, DetectsTheLayoutCountsMalformedAndDelivers) {
    NatNetClientConfig c;
    c.send_connect = false;
    NatNetClient client(c);
    std::vector<MocapFrame> got;
    client.setFrameHandler([&](const MocapFrame& f) { got.push_back(f); });
    client.handleDatagram(framePacket(false, 1, kBodies));
    ASSERT_TRUE(client.streamVersion().has_value());
    EXPECT_FALSE(client.streamVersion()->hasSectionSizes());
    client.handleDatagram(framePacket(false, 2, kBodies));
    const std::vector<uint8_t> junk = {7, 0, 3, 0, 1, 2, 3};
    client.handleDatagram(junk);
    client.handleDatagram(framePacket(false, 5, kBodies));
    ASSERT_EQ(got.size(), 3u);
    EXPECT_EQ(got[2].frame_number, 5u);
    const MocapStats s = client.stats();
    EXPECT_EQ(s.frames, 3u);
    EXPECT_EQ(s.malformed, 1u);
    EXPECT_EQ(s.dropped, 2u);  // frames 3 and 4 never came
    EXPECT_FALSE(s.last_error.empty());
}

TEST(NatNetClient, YUpStreamsAreTurnedToZUp) {
    RigidBodyPose p;
    p.position_m = ns::Vec3(1.0f, 2.0f, 3.0f);  // Y-up: 2 m high, 3 m towards the viewer
    // Yaw of 90° in a Y-up world is a turn about y.
    p.q_mv = ns::Quat(Eigen::AngleAxisf(ns::kPi / 2.0f, ns::Vec3::UnitY()));
    const RigidBodyPose z = NatNetClient::toZUp(p, UpAxis::Y, 1.0);
    EXPECT_NEAR(z.position_m.x(), 1.0f, 1e-6f);
    EXPECT_NEAR(z.position_m.y(), -3.0f, 1e-6f);
    EXPECT_NEAR(z.position_m.z(), 2.0f, 1e-6f);
    // ... and in the z-up frame a turn about z: body z stays up, and body x, which the Y-up
    // turn takes to −z there, points along +y here.
    const ns::Vec3 up = z.q_mv * ns::Vec3::UnitZ();
    EXPECT_NEAR(up.z(), 1.0f, 1e-5f);
    const ns::Vec3 fwd = z.q_mv * ns::Vec3::UnitX();
    EXPECT_NEAR(fwd.y(), 1.0f, 1e-5f);
    const RigidBodyPose mm = NatNetClient::toZUp(p, UpAxis::Z, 0.001);
    EXPECT_NEAR(mm.position_m.z(), 0.003f, 1e-7f);
}

TEST(NatNetClient, ReceivesUnicastFramesOverUdp) {
    NatNetClientConfig c;
    c.multicast = false;
    c.local_address = "127.0.0.1";
    c.data_port = 0;  // any free port
    c.send_connect = false;
    c.version = NatNetVersion{4, 1};
    NatNetClient client(c);
    std::mutex m;
    std::vector<MocapFrame> got;
    client.setFrameHandler([&](const MocapFrame& f) {
        std::lock_guard lock(m);
        got.push_back(f);
    });
    client.start();
    ASSERT_NE(client.boundDataPort(), 0);
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(client.boundDataPort());
    ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
    for (int i = 0; i < 5; ++i) {
        const auto pkt = framePacket(true, 100 + i, kBodies);
        ASSERT_EQ(
            ::sendto(fd, pkt.data(), pkt.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
            static_cast<ssize_t>(pkt.size()));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    const uint8_t bad[] = {7, 0, 0, 0};
    ::sendto(fd, bad, sizeof bad, 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (std::chrono::steady_clock::now() < deadline) {
        if (client.stats().malformed >= 1) {
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::close(fd);
    client.stop();
    std::lock_guard lock(m);
    ASSERT_EQ(got.size(), 5u);
    EXPECT_EQ(got[4].frame_number, 104u);
    EXPECT_EQ(client.stats().malformed, 1u);
    EXPECT_GT(client.stats().rate_hz, 0.0);
}

namespace {

// A UDP socket on a loopback address of its choosing (127.0.0.2 is loopback too on Linux).
struct LoopbackSocket {
    explicit LoopbackSocket(const char* address, uint16_t port = 0) {
        fd = ::socket(AF_INET, SOCK_DGRAM, 0);
        sockaddr_in sa{};
        sa.sin_family = AF_INET;
        sa.sin_port = htons(port);
        ::inet_pton(AF_INET, address, &sa.sin_addr);
        ok = ::bind(fd, reinterpret_cast<sockaddr*>(&sa), sizeof sa) == 0;
        socklen_t len = sizeof sa;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&sa), &len);
        this->port = ntohs(sa.sin_port);
    }
    ~LoopbackSocket() { ::close(fd); }
    void sendTo(uint16_t to_port, const std::vector<uint8_t>& bytes) const {
        sockaddr_in to{};
        to.sin_family = AF_INET;
        to.sin_port = htons(to_port);
        ::inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
        ::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    }
    int fd = -1;
    bool ok = false;
    uint16_t port = 0;
};

template <class Pred>
bool waitFor(Pred pred, std::chrono::milliseconds budget = std::chrono::milliseconds(1000)) {
    const auto end = std::chrono::steady_clock::now() + budget;
    while (std::chrono::steady_clock::now() < end) {
        if (pred()) {
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return pred();
}

std::vector<uint8_t> serverInfoPacket(uint8_t major, uint8_t minor) {
    Bytes p;
    std::string name = "Motive";
    name.resize(256, '\0');
    p.raw(std::vector<uint8_t>(name.begin(), name.end()));
    p.put<uint8_t>(3).put<uint8_t>(1).put<uint8_t>(0).put<uint8_t>(0);
    p.put<uint8_t>(major).put<uint8_t>(minor).put<uint8_t>(0).put<uint8_t>(0);
    Bytes msg;
    msg.put<uint16_t>(1).put<uint16_t>(static_cast<uint16_t>(p.size())).raw(p.data());
    return msg.data();
}

}  // namespace

TEST(NatNetClient, TakesFramesOnlyFromTheConfiguredServer) {
    LoopbackSocket server("127.0.0.1"), stranger("127.0.0.2");
    ASSERT_TRUE(server.ok);
    ASSERT_TRUE(stranger.ok) << "127.0.0.2 is not usable here";
    NatNetClientConfig c;
    c.multicast = false;
    c.server_address = "127.0.0.1";
    c.local_address = "127.0.0.1";
    c.data_port = 0;
    c.send_connect = false;
    c.version = NatNetVersion{4, 1};
    NatNetClient client(c);
    std::mutex m;
    std::vector<uint64_t> numbers;
    client.setFrameHandler([&](const MocapFrame& f) {
        std::lock_guard lock(m);
        numbers.push_back(f.frame_number);
    });
    client.start();
    // A stranger's frames (a body at the wrong place) first, then the server's.
    for (int i = 0; i < 3; ++i) {
        stranger.sendTo(client.boundDataPort(), framePacket(true, 900 + i, kBodies));
    }
    ASSERT_TRUE(waitFor([&] { return client.foreignDatagrams() == 3; }));
    server.sendTo(client.boundDataPort(), framePacket(true, 1, kBodies));
    ASSERT_TRUE(waitFor([&] { return client.stats().frames == 1; }));
    client.stop();
    std::lock_guard lock(m);
    ASSERT_EQ(numbers.size(), 1u);
    EXPECT_EQ(numbers[0], 1u);
    EXPECT_EQ(client.foreignDatagrams(), 3u);
    EXPECT_NE(client.stats().last_error.find("127.0.0.2"), std::string::npos)
        << client.stats().last_error;
}

TEST(NatNetClient, TakesServerInfoOnlyFromTheServersCommandPort) {
    LoopbackSocket server("127.0.0.1"), impostor("127.0.0.1");
    NatNetClientConfig c;
    c.multicast = false;
    c.server_address = "127.0.0.1";
    c.local_address = "127.0.0.1";
    c.data_port = 0;
    c.command_port = server.port;
    c.keep_alive = std::chrono::milliseconds(50);
    NatNetClient client(c);
    client.start();
    // The client's connect tells where its command socket is.
    sockaddr_in from{};
    socklen_t len = sizeof from;
    std::array<uint8_t, 512> buf{};
    pollfd p{server.fd, POLLIN, 0};
    ASSERT_EQ(::poll(&p, 1, 2000), 1);
    ASSERT_GT(
        ::recvfrom(server.fd, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&from), &len),
        0);
    const uint16_t command = ntohs(from.sin_port);
    // Same machine, another port: its "server info" (NatNet 3.0) must not set the stream version.
    impostor.sendTo(command, serverInfoPacket(3, 0));
    ASSERT_TRUE(waitFor([&] { return client.foreignDatagrams() >= 1; }));
    EXPECT_FALSE(client.serverInfo().has_value());
    EXPECT_FALSE(client.streamVersion().has_value());
    server.sendTo(command, serverInfoPacket(4, 1));
    ASSERT_TRUE(waitFor([&] { return client.serverInfo().has_value(); }));
    ASSERT_TRUE(client.streamVersion().has_value());
    EXPECT_EQ(*client.streamVersion(), (NatNetVersion{4, 1}));
    client.stop();
}
