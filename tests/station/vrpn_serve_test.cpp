// The whole VRPN path on loopback: `nanoswarm-sim serve`'s VRPN server (app/sim/vrpn_server.*,
// its own encoder) and the station's VRPN client (app/station/vrpn_client.*, its own decoder)
// in real time, on ephemeral ports so a running simulator never disturbs the test.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

#include "app/sim/serve_engine.hpp"
#include "app/station/vrpn_client.hpp"
#include "core/crtp/hl_commander.hpp"

namespace ns::station {
namespace {

using namespace std::chrono_literals;

sim::ServeConfig vrpnServe(int vehicles, std::optional<uint16_t> port = std::nullopt) {
    sim::ServeConfig c;
    c.vehicles = vehicles;
    c.udp_base_port = 0;
    c.radio = false;
    c.natnet.enabled = false;
    c.onboard_pose = true;  // they fly on the simulator's own mocap: no station needed
    c.vrpn.enabled = true;
    c.vrpn.ephemeral = !port;
    c.vrpn.port = port.value_or(0);
    return c;
}

VrpnClientConfig clientFor(uint16_t port, int vehicles) {
    VrpnClientConfig c;
    for (int i = 0; i < vehicles; ++i) {
        // As serve names them: cf<low address byte>, sensor 0; the station's mocap_id alike.
        c.trackers.push_back({{"cf" + std::to_string(i + 1), "127.0.0.1", port}, 0, i + 1});
    }
    c.retry_min = 50ms;
    c.retry_max = 200ms;
    return c;
}

bool waitFor(const std::function<bool()>& done, std::chrono::milliseconds limit) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (!done()) {
        if (std::chrono::steady_clock::now() > until) {
            return false;
        }
        std::this_thread::sleep_for(5ms);
    }
    return true;
}

// What both ends saw: the simulator's frames by timestamp, the client's poses by body.
struct Seen {
    std::mutex mutex;
    std::map<std::pair<int64_t, int32_t>, ns::Vec3> served;  // (µs, id) -> position
    std::map<int32_t, std::vector<std::pair<double, ns::Vec3>>> received;
    uint64_t served_frames = 0;

    static int64_t micros(double t) { return std::llround(t * 1e6); }
};

TEST(VrpnServe, PosesOfFlyingVehiclesArriveAtTheServedRateAndMatch) {
    sim::ServeEngine engine(vrpnServe(2));
    ASSERT_NE(engine.vrpnPort(), 0);
    Seen seen;
    engine.onMocapFrame([&](const sim::natnet::Frame& f) {
        std::lock_guard lock(seen.mutex);
        ++seen.served_frames;
        for (const auto& b : f.bodies) {
            seen.served[{Seen::micros(f.timestamp_s), b.id}] = ns::Vec3(b.x, b.y, b.z);
        }
    });
    VrpnClient client(clientFor(engine.vrpnPort(), 2));
    client.setFrameHandler([&](const MocapFrame& f) {
        std::lock_guard lock(seen.mutex);
        for (const auto& b : f.bodies) {
            seen.received[b.id].push_back({f.timestamp_s, b.position_m});
        }
    });
    engine.start();
    client.start();
    ASSERT_TRUE(waitFor([&] { return client.connectedServers() == 1; }, 3s))
        << client.stats().last_error;
    std::this_thread::sleep_for(1500ms);  // the estimator settles before a take-off is taken
    crtp::HlTakeoffLand2 t;
    t.height_m = 0.5f;
    t.duration_s = 1.5f;
    t.use_current_yaw = true;
    engine.post(1, crtp::encodeHlTakeoff2(t));  // cf2 climbs, cf1 stays on the ground
    std::this_thread::sleep_for(300ms);
    uint64_t frames_before = 0;
    std::size_t poses_before = 0;
    {
        std::lock_guard lock(seen.mutex);
        frames_before = seen.served_frames;
        poses_before = seen.received[2].size();
    }
    std::this_thread::sleep_for(2s);
    client.stop();
    engine.stop();

    std::lock_guard lock(seen.mutex);
    const uint64_t served = seen.served_frames - frames_before;
    const std::size_t received = seen.received[2].size() - poses_before;
    ASSERT_GT(served, 150u);  // the simulator's 100 Hz mocap, give or take a loaded machine
    // Every served frame arrives (TCP: none lost), at most the frames still in flight missing.
    EXPECT_GE(received + 3, served);
    EXPECT_LE(received, served + 3);
    EXPECT_NEAR(client.stats().rate_hz, 100.0, 15.0);
    // Each pose is the simulator's of the same timestamp, to the float the server sent.
    std::size_t matched = 0;
    float highest = 0.0f;
    for (const auto& [id, poses] : seen.received) {
        for (const auto& [time_s, p] : poses) {
            const auto it = seen.served.find({Seen::micros(time_s), id});
            ASSERT_NE(it, seen.served.end()) << "a pose of body " << id << " nobody served";
            EXPECT_LT((it->second - p).norm(), 1e-6f);
            ++matched;
            highest = id == 2 ? std::max(highest, p.z()) : highest;
        }
    }
    EXPECT_GT(matched, 2 * served);
    EXPECT_GT(highest, 0.3f) << "cf2 took off: its poses must show it";
    EXPECT_LT(seen.received[1].back().second.z(), 0.1f);
    EXPECT_EQ(client.stats().malformed, 0u);
}

TEST(VrpnServe, TheClientReconnectsAfterTheServerIsRestarted) {
    auto engine = std::make_unique<sim::ServeEngine>(vrpnServe(1));
    const uint16_t port = engine->vrpnPort();
    std::atomic<uint64_t> poses{0};
    VrpnClient client(clientFor(port, 1));
    client.setFrameHandler([&](const MocapFrame& f) { poses += f.bodies.size(); });
    engine->start();
    client.start();
    ASSERT_TRUE(waitFor([&] { return poses.load() > 10; }, 3s)) << client.stats().last_error;
    engine.reset();  // serve is stopped
    ASSERT_TRUE(waitFor([&] { return client.connectedServers() == 0; }, 2s));
    const std::string lost = client.stats().last_error;  // or already the first retry's
    EXPECT_TRUE(lost.find("closed the connection") != std::string::npos ||
                lost.find("refused") != std::string::npos)
        << lost;
    std::this_thread::sleep_for(300ms);  // it keeps trying meanwhile: refused, back off
    EXPECT_NE(client.stats().last_error.find("refused"), std::string::npos)
        << client.stats().last_error;
    engine = std::make_unique<sim::ServeEngine>(vrpnServe(1, port));  // and started again
    engine->start();
    const uint64_t before = poses.load();
    ASSERT_TRUE(waitFor([&] { return poses.load() > before + 10; }, 3s))
        << client.stats().last_error;
    EXPECT_EQ(client.connections(), 2u);
    client.stop();
}

// A listening socket that greets with `cookie` (or stays silent when empty).
struct FakeServer {
    explicit FakeServer(std::string cookie) {
        fd = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        EXPECT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
        EXPECT_EQ(::listen(fd, 4), 0);
        socklen_t len = sizeof a;
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
        port = ntohs(a.sin_port);
        thread = std::thread([this, cookie] {
            const int c = ::accept(fd, nullptr, nullptr);
            if (c >= 0) {
                std::string b = cookie;
                b.resize(cookie.empty() ? 0 : 24, '\0');
                (void)::send(c, b.data(), b.size(), MSG_NOSIGNAL);
                std::this_thread::sleep_for(600ms);
                ::close(c);
            }
        });
    }
    ~FakeServer() {
        ::shutdown(fd, SHUT_RDWR);
        thread.join();
        ::close(fd);
    }
    int fd = -1;
    uint16_t port = 0;
    std::thread thread;
};

TEST(VrpnServe, ServersThatDoNotAnswerOrSpeakAnotherVersionAreNamed) {
    {
        FakeServer old("vrpn: ver. 06.00  0");
        VrpnClient client(clientFor(old.port, 1));
        client.start();
        ASSERT_TRUE(waitFor([&] { return !client.stats().last_error.empty(); }, 2s));
        EXPECT_NE(client.stats().last_error.find("06.00"), std::string::npos)
            << client.stats().last_error;
        EXPECT_EQ(client.connections(), 0u);
        client.stop();
    }
    {
        FakeServer silent("");
        VrpnClientConfig c = clientFor(silent.port, 1);
        c.answer_timeout = 200ms;
        VrpnClient client(c);
        client.start();
        ASSERT_TRUE(waitFor([&] { return !client.stats().last_error.empty(); }, 2s));
        EXPECT_NE(client.stats().last_error.find("no VRPN cookie"), std::string::npos)
            << client.stats().last_error;
        client.stop();
    }
}

}  // namespace
}  // namespace ns::station
