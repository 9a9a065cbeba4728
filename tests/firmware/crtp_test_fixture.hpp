#pragma once
// A vehicle with its CRTP stack on a null HAL, for packet-level tests of the services: packets in
// through CrtpRouter::handle, replies collected from the outbox.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <vector>

#include "core/crtp/crtp.hpp"
#include "firmware/crtp_router.hpp"

namespace ns::fw::test {

inline ImuSample restingImu() {
    ImuSample s;
    s.accel_m_s2 = Vec3(0.0f, 0.0f, kGravity_m_s2);
    return s;
}

inline RouterConfig routerConfig(std::uint64_t address) {
    RouterConfig c;
    c.radio_address = address;
    return c;
}

struct RouterFixture {
    explicit RouterFixture(std::uint64_t address = 0xE7E7E7E705ull)
        : router(vehicle, routerConfig(address)) {}

    void send(const crtp::Packet& p, bool broadcast = false) {
        router.handle(p, broadcast);
        drain();
    }
    void tick(int n = 1) {
        for (int i = 0; i < n; ++i) {
            router.tick();
            vehicle.tick(restingImu());
            drain();
        }
    }
    void drain() {
        crtp::Packet p;
        while (router.popOutbound(p)) {
            out.push_back(p);
        }
    }
    // Removes and returns the packets on one port / channel.
    std::vector<crtp::Packet> take(crtp::Port port, int channel = -1) {
        std::vector<crtp::Packet> got, rest;
        for (const crtp::Packet& p : out) {
            const bool match = p.port() == port && (channel < 0 || p.channel() == channel);
            (match ? got : rest).push_back(p);
        }
        out = rest;
        return got;
    }
    // One request, the one reply on its port and channel (nullopt if none or several).
    std::optional<crtp::Packet> exchange(const crtp::Packet& request) {
        take(request.port(), request.channel());
        send(request);
        auto got = take(request.port(), request.channel());
        if (got.size() != 1) {
            return std::nullopt;
        }
        return got.front();
    }
    // Feeds poses at 100 Hz while ticking, as a mocap stream would.
    void tickWithPose(int n, const PoseMeasurement& pose) {
        for (int i = 0; i < n; ++i) {
            if (router.nowMs() % 10 == 0) {
                crtp::PackedPose item;
                item.id = router.ownId();
                item.x_m = pose.position_m.x();
                item.y_m = pose.position_m.y();
                item.z_m = pose.position_m.z();
                item.q = crtp::fromQuat(pose.attitude_mv);
                const auto p = crtp::encodePackedPoses(std::span<const crtp::PackedPose>(&item, 1));
                router.handle(*p, true);
            }
            tick();
        }
    }

    // A setpoint stream as a client flying the vehicle sends it: `p` every period_ms for
    // duration_ms, poses at 100 Hz in between (the take-off stream rule of the commander).
    void stream(const crtp::Packet& p, int duration_ms, const PoseMeasurement& pose,
                int period_ms = 20, bool broadcast = false) {
        for (int t = 0; t < duration_ms; ++t) {
            if (t % period_ms == 0) {
                router.handle(p, broadcast);
            }
            tickWithPose(1, pose);
        }
    }

    NullHal hal;
    Vehicle vehicle{hal};
    CrtpRouter router;
    std::vector<crtp::Packet> out;
};


// A vehicle standing on the floor, as the mocap sees it.
inline PoseMeasurement groundPose() {
    PoseMeasurement p;
    p.position_m = Vec3(0.0f, 0.0f, 0.02f);
    return p;
}

// The result byte of a high-level command's reply (255 when there is none or it is not the
// reply to this command).
inline std::uint8_t hlResult(RouterFixture& f, const crtp::Packet& req) {
    const auto reply = f.exchange(req);
    EXPECT_TRUE(reply);
    const auto d = reply ? crtp::decodeHlReply(*reply) : crtp::Decoded<crtp::HlReply>{};
    EXPECT_TRUE(d);
    if (!d) {
        return 255;
    }
    EXPECT_EQ(d->command, req.data[0]);
    return d->result;
}

}  // namespace ns::fw::test
