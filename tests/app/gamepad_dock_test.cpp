// The gamepad panel against a Station over the simulator in real time: an SDL virtual gamepad
// (no hardware, no display), three simulated vehicles on an emulated Crazyradio, and a sniffer
// on the air that decodes what the station really transmits to each vehicle.
#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QThread>

#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include "../gamepad/virtual_pad.hpp"
#include "../station/serve_rig.hpp"
#include "app/sim/serve_engine.hpp"
#include "app/station/gamepad/setpoint_wire.hpp"
#include "app/station/natnet_client.hpp"
#include "app/station/station.hpp"
#include "app/ui/gamepad_panel.hpp"
#include "console_fixture.hpp"
#include "radio/emulated_dongle.hpp"
#include "widgets/gamepad/manual_status_strip.hpp"

using namespace std::chrono_literals;
using ns::station::GamepadAxis;
using ns::station::GamepadButton;
using ns::station::ManualMode;
using ns::station::PilotMode;
using ns::station::test::VirtualPad;

namespace {

// Keeps the GUI thread (the panel's 100 Hz timer) running while waiting.
template <class F>
bool waitFor(F done, int budget_ms) {
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < budget_ms) {
        if (done()) {
            return true;
        }
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        QThread::msleep(2);
    }
    return done();
}

void pump(int ms) {
    waitFor([] { return false; }, ms);
}

// Hears what the dongle puts on the air for one vehicle: its unicast pipe and the broadcast.
class Sniffer final : public ns::radio::EmulatedRadioPeer {
public:
    struct Heard {
        std::chrono::steady_clock::time_point at;
        ns::Setpoint sp;
    };

    std::optional<ns::radio::AirPacket> onAirPacket(const ns::radio::AirPacket& packet,
                                                    const ns::radio::AirInfo&) override {
        if (packet.size >= 2) {
            const uint8_t port = packet.bytes[0] >> 4;
            const uint8_t channel = packet.bytes[0] & 0x03;
            // Supervisor (9) or localization (6) channel 1, command 3: emergency stop.
            if (channel == 1 && packet.bytes[1] == 0x03 && (port == 9 || port == 6)) {
                std::lock_guard lock(mutex_);
                ++estops_;
            }
        }
        if (const auto crtp = packet.toCrtp()) {
            if (const auto sp = ns::station::decodeFullStateSetpoint(*crtp)) {
                std::lock_guard lock(mutex_);
                setpoints_.push_back({std::chrono::steady_clock::now(), *sp});
            }
        }
        return std::nullopt;  // never acks: the vehicle does
    }
    int estops() const {
        std::lock_guard lock(mutex_);
        return estops_;
    }
    std::vector<Heard> since(std::chrono::steady_clock::time_point t) const {
        std::lock_guard lock(mutex_);
        std::vector<Heard> out;
        for (const auto& h : setpoints_) {
            if (h.at >= t) {
                out.push_back(h);
            }
        }
        return out;
    }

private:
    mutable std::mutex mutex_;
    int estops_ = 0;
    std::vector<Heard> setpoints_;
};

struct SimSwarm {
    explicit SimSwarm(int n) {
        ns::sim::ServeConfig sc;
        sc.vehicles = n;
        sc.udp_base_port = 0;
        sc.natnet.enabled = false;  // frames through the hook below
        sc.air = air;
        serve = std::make_unique<ns::sim::ServeEngine>(sc);
        ns::radio::EmulatedDongleConfig dc;
        dc.model = ns::radio::DongleModel::Crazyradio2;
        dc.real_time = true;
        dongle = std::make_shared<ns::radio::EmulatedDongle>(air, dc);
        ns::station::StationConfig c;
        for (std::size_t i = 0; i < serve->vehicleCount(); ++i) {
            c.roster.vehicles.push_back(rig::vehicleSpecOf(*serve, i));
            auto s = std::make_shared<Sniffer>();
            ns::radio::PeerTuning t;
            t.channel = serve->channel(i);
            t.address = serve->radioAddress(i);
            t.listen_broadcast = true;
            air->addPeer(s, t);
            sniffers[c.roster.vehicles.back().name] = s;
        }
        c.dongles = {dongle};
        c.toc_cache_dir = std::filesystem::temp_directory_path() /
                          ("ns_gamepad_dock_" + std::to_string(::getpid()));
        ns::station::NatNetClientConfig nc;
        nc.send_connect = false;
        natnet = std::make_unique<ns::station::NatNetClient>(nc);
        st = std::make_unique<ns::station::Station>(c);
        st->attachMocap(*natnet);
        serve->onMocapFrame([this](const ns::sim::natnet::Frame& f) {
            natnet->handleDatagram(ns::sim::natnet::encodeFrame(f));
        });
        serve->start();
        st->start();
    }
    ~SimSwarm() {
        st->stop();
        serve->stop();
    }
    bool all(const std::function<bool(const ns::station::VehicleStatus&)>& pred) const {
        for (const auto& s : st->status()) {
            if (!pred(s)) {
                return false;
            }
        }
        return true;
    }
    std::optional<ns::station::VehicleStatus> status(const std::string& name) const {
        return st->engine().status(name);
    }

    std::shared_ptr<ns::radio::EmulatedAir> air = std::make_shared<ns::radio::EmulatedAir>();
    std::unique_ptr<ns::sim::ServeEngine> serve;
    std::shared_ptr<ns::radio::EmulatedDongle> dongle;
    std::unique_ptr<ns::station::NatNetClient> natnet;
    std::unique_ptr<ns::station::Station> st;
    std::map<std::string, std::shared_ptr<Sniffer>> sniffers;
};

ns::ui::GamepadPanelOptions panelOptions() {
    ns::ui::GamepadPanelOptions o;
    o.input.user_mappings_path.clear();
    o.mapping_path = (std::filesystem::temp_directory_path() /
                      ("ns_gamepad_dock_" + std::to_string(::getpid()) + ".yaml"))
                         .string();  // not there: the defaults (right stick y = forward)
    return o;
}

}  // namespace

TEST(GamepadDock, SticksFlyExactlyTheTargetAfterCentringAndTheEStopButtonStopsAll) {
    console::app();  // one QApplication for the whole suite
    ns::station::test::SdlJoystickScope sdl;
    ASSERT_TRUE(sdl.ok()) << SDL_GetError();
    VirtualPad pad;
    ASSERT_TRUE(pad.attachController("Dock Test Pad"));

    SimSwarm sim(3);
    ns::ui::GamepadPanel panel(*sim.st, panelOptions());
    ASSERT_TRUE(waitFor([&] { return panel.controller().gamepadConnected(); }, 2000));
    EXPECT_EQ(panel.deviceCombo()->currentText(), QStringLiteral("Dock Test Pad"));

    ASSERT_TRUE(sim.st->connectVehicles().get().ok);
    ASSERT_TRUE(waitFor([&] { return sim.all([](auto& s) { return s.connect.ready(); }); }, 30000));
    ASSERT_TRUE(waitFor(
        [&] { return sim.all([](auto& s) { return s.has_pose && !s.mocap_lost; }); }, 3000));
    ASSERT_TRUE(sim.st->takeoff({}, 0.6f).get().ok);
    ASSERT_TRUE(waitFor(
        [&] { return sim.all([](auto& s) { return s.mode == PilotMode::Hovering; }); }, 10000));

    // Target cf2, explicitly.
    ASSERT_TRUE(panel.setTargetChoice(QStringLiteral("cf2")));
    ASSERT_TRUE(panel.applyTarget());
    EXPECT_EQ(panel.target(), std::optional<std::string>("cf2"));
    EXPECT_EQ(panel.statusStrip()->targetText(), QStringLiteral("cf2"));

    // Stick forward BEFORE manual mode starts: nothing may move until it has been centred.
    pad.setAxis(GamepadAxis::RightY, -1.0f);  // SDL: up is negative = forward in Mode 2
    pump(100);
    EXPECT_FALSE(panel.statusStrip()->warningText().isEmpty());  // "a stick is not centred"
    const auto start = sim.status("cf2");
    ASSERT_TRUE(start);
    panel.startManual();
    EXPECT_EQ(panel.controller().mode(), ManualMode::WaitingForCentre);
    ASSERT_TRUE(waitFor([&] { return sim.status("cf2")->mode == PilotMode::Manual; }, 2000));
    const auto held_from = std::chrono::steady_clock::now();
    pump(1000);
    const auto held = sim.sniffers["cf2"]->since(held_from);
    ASSERT_GT(held.size(), 30u);  // ~50 Hz for a second
    for (const auto& h : held) {
        EXPECT_LT(h.sp.velocity_m_s.norm(), 1e-3f);
        EXPECT_LT((h.sp.position_m - start->setpoint.p).norm(), 0.01f);
    }
    EXPECT_EQ(panel.controller().mode(), ManualMode::WaitingForCentre);
    EXPECT_NE(panel.statusStrip()->warningText(), QString());

    // Switching the target while manual flies cf2 is refused, in the panel and on the pad.
    ASSERT_TRUE(panel.setTargetChoice(QStringLiteral("cf1")));
    EXPECT_FALSE(panel.applyTarget());
    pad.setButton(GamepadButton::DpadRight, true);
    pump(60);
    pad.setButton(GamepadButton::DpadRight, false);
    pump(60);
    EXPECT_EQ(panel.target(), std::optional<std::string>("cf2"));

    // Centre, then full stick forward: 1.5 m/s in +x for cf2, nothing for the others.
    pad.centre();
    ASSERT_TRUE(waitFor([&] { return panel.controller().mode() == ManualMode::Engaged; }, 1000));
    pad.setAxis(GamepadAxis::RightY, -1.0f);
    pump(300);  // the setpoint stream catches up
    const auto fly_from = std::chrono::steady_clock::now();
    pump(800);
    const auto flown = sim.sniffers["cf2"]->since(fly_from);
    ASSERT_GT(flown.size(), 25u);
    for (const auto& h : flown) {
        EXPECT_NEAR(h.sp.velocity_m_s.x(), 1.5f, 0.01f);
        EXPECT_NEAR(h.sp.velocity_m_s.y(), 0.0f, 0.01f);
        EXPECT_NEAR(h.sp.velocity_m_s.z(), 0.0f, 0.01f);
    }
    const float moved_x = flown.back().sp.position_m.x() - flown.front().sp.position_m.x();
    EXPECT_GT(moved_x, 0.8f);  // ~1.2 m in 0.8 s
    for (const char* other : {"cf1", "cf3"}) {
        const auto heard = sim.sniffers[other]->since(fly_from);
        ASSERT_GT(heard.size(), 25u) << other;  // hovering: still streamed
        for (const auto& h : heard) {
            EXPECT_LT(h.sp.velocity_m_s.norm(), 1e-3f) << other;
        }
    }

    // The gamepad's e-stop (B) while manual flies cf2: every vehicle gets the stop.
    pad.centre();
    const int before1 = sim.sniffers["cf1"]->estops();
    const int before3 = sim.sniffers["cf3"]->estops();
    pad.setButton(GamepadButton::B, true);
    pump(30);
    pad.setButton(GamepadButton::B, false);
    ASSERT_TRUE(waitFor(
        [&] {
            for (auto& [name, s] : sim.sniffers) {
                if (s->estops() == 0) {
                    return false;
                }
            }
            return true;
        },
        1000));
    EXPECT_GT(sim.sniffers["cf1"]->estops(), before1);
    EXPECT_GT(sim.sniffers["cf3"]->estops(), before3);
    EXPECT_EQ(panel.controller().mode(), ManualMode::Off);
    EXPECT_TRUE(waitFor(
        [&] { return sim.all([](auto& s) { return s.mode == PilotMode::Stopped; }); }, 1000));
}

TEST(GamepadDock, NoGamepadNoManualModeAndTheStationIsNeverAskedForIt) {
    console::app();  // one QApplication for the whole suite
    ns::station::test::SdlJoystickScope sdl;
    SimSwarm sim(1);
    ns::ui::GamepadPanel panel(*sim.st, panelOptions());
    ASSERT_TRUE(panel.setTargetChoice(QStringLiteral("cf1")));
    ASSERT_TRUE(panel.applyTarget());
    pump(50);
    panel.startManual();
    pump(200);
    EXPECT_EQ(panel.controller().mode(), ManualMode::Off);
    EXPECT_FALSE(panel.stationManual());
    EXPECT_NE(panel.messageText().indexOf(QStringLiteral("gamepad")), -1)
        << panel.messageText().toStdString();
    EXPECT_NE(sim.status("cf1")->mode, PilotMode::Manual);
}
