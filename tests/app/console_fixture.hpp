#pragma once
// The console over the built-in simulated swarm for the app tests: a QApplication, a session
// with a TOC cache shared by every test of the process (the first connect fetches the TOCs,
// the later ones load them), and waits that keep the event loop running.
#include <unistd.h>

#include <QApplication>
#include <QTest>
#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "app/ui/console_session.hpp"
#include "app/ui/main_window.hpp"

namespace console {

inline QApplication& app() {
    static int argc = 1;
    static char name[] = "test_app";
    static char* argv[] = {name, nullptr};
    static QApplication* a = new QApplication(argc, argv);
    return *a;
}

struct TempDir {
    TempDir() {
        static int counter = 0;
        path = std::filesystem::temp_directory_path() /
               ("ns_console_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        std::filesystem::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    std::filesystem::path path;
};

inline const std::filesystem::path& sharedCache() {
    static TempDir dir;
    return dir.path;
}

// Processes events until `done` holds or the time is up.
inline bool waitFor(const std::function<bool()>& done, int timeout_ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::chrono::steady_clock::now() < end) {
        if (done()) {
            return true;
        }
        QTest::qWait(20);
    }
    return done();
}

struct Console {
    static ns::ui::SessionOptions options(int vehicles) {
        ns::ui::SessionOptions o;
        o.sim_vehicles = vehicles;
        o.toc_cache_dir = sharedCache();
        return o;
    }
    explicit Console(int vehicles) : Console(options(vehicles)) {}
    explicit Console(const ns::ui::SessionOptions& o) {
        app();
        window = std::make_unique<ns::ui::MainWindow>(std::make_unique<ns::ui::ConsoleSession>(o));
        window->show();
        QApplication::setActiveWindow(window.get());
    }

    ns::ui::ConsoleSession& session() { return window->session(); }
    std::vector<ns::station::VehicleStatus> status() { return window->station().status(); }
    bool all(const std::function<bool(const ns::station::VehicleStatus&)>& pred) {
        const auto st = status();
        for (const auto& s : st) {
            if (!pred(s)) {
                return false;
            }
        }
        return !st.empty();
    }
    // Connected (the session connects by itself), with fresh poses.
    bool waitReady(int timeout_ms = 30000) {
        return waitFor(
            [&] {
                return all([](const auto& s) {
                    return s.connect.ready() && s.has_pose && !s.mocap_lost &&
                           s.link == ns::radio::LinkState::Connected;
                });
            },
            timeout_ms);
    }
    bool waitFlying(float min_z, int timeout_ms = 20000) {
        return waitFor(
            [&] {
                return all([&](const auto& s) {
                    return s.mode == ns::station::PilotMode::Hovering && s.position_m.z() > min_z;
                });
            },
            timeout_ms);
    }
    std::string describe() {
        std::string out;
        for (const auto& e : window->station().engine().events()) {
            out += "\n  " + e.vehicle + ": " + e.text;
        }
        for (const auto& s : status()) {
            out += "\n  " + s.name + ": " + s.connect.describe() + ", " +
                   ns::station::toString(s.mode) + ", link " + ns::radio::toString(s.link) +
                   (s.mocap_lost ? ", mocap lost" : "");
        }
        return out;
    }

    std::unique_ptr<ns::ui::MainWindow> window;
};

}  // namespace console
