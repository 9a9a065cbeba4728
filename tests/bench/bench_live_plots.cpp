// bench_live_plots: the live-plot load of a small swarm. 4 vehicles × 12 traces at 100 Hz are
// pushed from a producer thread into one TelemetryModel and shown in 3 open plot docks redrawn at
// 30 fps for 10 s. The samples are real telemetry: before the measurement, 4 simulated vehicles
// (app/sim, the full flight stack) take off and fly the paper's square of 1 m steps, and
// the producer replays their log variables at the telemetry rate. Prints the process CPU time
// over wall time (% of one core) and the frame rate actually painted; the last line is JSON.
// Goal: ≤ 25 % of one core, raster, under Xvfb:
//   xvfb-run -a -s "-screen 0 1280x800x24" ./build/tests/bench_live_plots
// Options: --seconds S, --vehicles N, --rate HZ, --fps F, --window S, --presets (the full paper
// presets instead of 12 traces per vehicle), --synthetic (sines with 15 Hz noise on every trace
// instead of flight data), --opengl (asks for GL; the trace item draws raster, so no change),
// --simplify PX (the panels' line simplification tolerance; 0 = off), --screenshot FILE.PNG.
#include <sys/resource.h>

#include <QApplication>
#include <QEvent>
#include <QMainWindow>
#include <QTimer>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QXYSeries>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "app/sim/scenario_harness.hpp"
#include "firmware/params.hpp"
#include "firmware/telemetry.hpp"
#include "widgets/plot/plot_dock.hpp"
#include "widgets/plot/plot_presets.hpp"

namespace {

using ns::widgets::PlotDock;
using ns::widgets::PlotPanelSpec;
using ns::widgets::TelemetryModel;
using ns::widgets::TraceSample;
using Clock = std::chrono::steady_clock;

double cpuSeconds() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
           1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

class PaintCounter : public QObject {
public:
    using QObject::QObject;
    int paints = 0;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Paint) {
            ++paints;
        }
        return QObject::eventFilter(watched, event);
    }
};

// --synthetic: slow manoeuvres plus noise near the Nyquist rate on every trace, a worst case
// for the line simplification.
double signal(int vehicle, int var, double t) {
    const double phase = 0.7 * vehicle + 1.3 * var;
    const double noise = 0.02 * std::sin(97.0 * t + 3.1 * var) * std::cos(41.0 * t + vehicle);
    return 0.5 * std::sin(0.9 * t + phase) + 0.2 * std::sin(4.3 * t + 2.0 * phase) + noise;
}

// Every stream's values at rate_hz over `seconds` of simulated flight: take-off at 1 s, then from
// 5 s the corners of a 1 m square every 3 s (the paper's step flight, fig. 15–18), each vehicle
// a quarter of the square ahead of the previous one.
std::vector<std::vector<float>> flyAndRecord(const std::vector<std::pair<int, QString>>& streams,
                                             double rate_hz, double seconds) {
    std::vector<std::vector<float>> values(streams.size());
    std::vector<const ns::fw::LogVarDescriptor*> vars;
    for (const auto& s : streams) {
        vars.push_back(ns::fw::findLogVar(s.second.toLatin1().constData()));
    }
    std::vector<int> vehicles;
    for (const auto& s : streams) {
        if (std::find(vehicles.begin(), vehicles.end(), s.first) == vehicles.end()) {
            vehicles.push_back(s.first);
        }
    }
    const int every = std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz * 0.001))));
    for (int v : vehicles) {
        ns::sim::Harness h(ns::sim::WorldParams{}, ns::fw::defaultFlightParams(),
                           static_cast<std::uint64_t>(v));
        const float corners[4][2] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}};
        bool took_off = false;
        const long ticks = static_cast<long>(seconds / ns::sim::Harness::kTick_s);
        for (long k = 0; k < ticks; ++k) {
            const double t = k * ns::sim::Harness::kTick_s;
            if (!took_off && t >= 1.0) {
                took_off = h.vehicle().takeoff();
            }
            if (t >= 5.0) {
                const int c = (static_cast<int>((t - 5.0) / 3.0) + v) % 4;
                ns::Setpoint sp;
                sp.position_m = ns::Vec3(corners[c][0], corners[c][1], 0.6f);
                h.stream(sp);
            }
            h.step();
            if (k % every == 0) {
                for (std::size_t i = 0; i < streams.size(); ++i) {
                    if (streams[i].first == v) {
                        values[i].push_back(vars[i] ? *ns::fw::logVarPointer(h.tel(), *vars[i])
                                                    : 0.0f);
                    }
                }
            }
        }
    }
    return values;
}

struct Options {
    double seconds = 10.0;
    int vehicles = 4;
    double rate_hz = 100.0;
    double fps = 30.0;
    double window_s = 10.0;
    bool presets = false;
    bool opengl = false;
    bool synthetic = false;
    double simplify_px = -1.0;  // < 0: the panel's default
    std::string screenshot;     // PNG of the window at the end
};

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto next = [&] { return i + 1 < argc ? std::atof(argv[++i]) : 0.0; };
        if (a == "--seconds") {
            o.seconds = next();
        } else if (a == "--vehicles") {
            o.vehicles = static_cast<int>(next());
        } else if (a == "--rate") {
            o.rate_hz = next();
        } else if (a == "--fps") {
            o.fps = next();
        } else if (a == "--window") {
            o.window_s = next();
        } else if (a == "--presets") {
            o.presets = true;
        } else if (a == "--screenshot" && i + 1 < argc) {
            o.screenshot = argv[++i];
        } else if (a == "--simplify") {
            o.simplify_px = next();
        } else if (a == "--synthetic") {
            o.synthetic = true;
        } else if (a == "--opengl") {
            o.opengl = true;
        }
    }
    return o;
}

// 12 traces per vehicle, 4 in each panel: the attitude, position and force pairs an operator
// watches most.
std::vector<PlotPanelSpec> benchSpecs(const Options& o) {
    using ns::widgets::PlotPreset;
    QList<int> ids;
    for (int v = 1; v <= o.vehicles; ++v) {
        ids << v;
    }
    std::vector<PlotPanelSpec> specs;
    if (o.presets) {
        for (PlotPreset p : {PlotPreset::Attitude, PlotPreset::Position, PlotPreset::Force}) {
            specs.push_back(ns::widgets::plotPreset(p, ids));
        }
    } else {
        const char* groups[3][4] = {
            {"att.roll", "attDes.roll", "att.pitch", "attDes.pitch"},
            {"stateEstimate.x", "ctrltarget.x", "stateEstimate.z", "ctrltarget.z"},
            {"forceCtl.fiX", "forceObs.x", "forceCtl.fiZ", "forceObs.z"},
        };
        const char* titles[3] = {"attitude", "position", "force"};
        for (int p = 0; p < 3; ++p) {
            PlotPanelSpec s;
            s.title = titles[p];
            s.left_title = titles[p];
            for (int v : ids) {
                for (const char* var : groups[p]) {
                    ns::widgets::TraceSpec t;
                    t.vehicle = v;
                    t.variable = var;
                    s.traces << t;
                }
            }
            specs.push_back(s);
        }
    }
    for (PlotPanelSpec& s : specs) {
        s.window_s = o.window_s;
    }
    return specs;
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const Options opt = parse(argc, argv);
    const std::vector<PlotPanelSpec> specs = benchSpecs(opt);

    // Every (vehicle, variable) any panel shows gets a producer stream.
    std::vector<std::pair<int, QString>> streams;
    for (const PlotPanelSpec& s : specs) {
        for (const auto& t : s.traces) {
            const std::pair<int, QString> k{t.vehicle, t.variable};
            if (std::find(streams.begin(), streams.end(), k) == streams.end()) {
                streams.push_back(k);
            }
        }
    }

    TelemetryModel::Config cfg;
    cfg.history_s = 60.0;
    cfg.rate_hz = opt.rate_hz;
    TelemetryModel model(cfg);
    const auto units = [](const QString& name) {
        const ns::fw::LogVarDescriptor* d = ns::fw::findLogVar(name.toLatin1().constData());
        return d ? QString::fromLatin1(d->unit) : QString();
    };

    QMainWindow window;
    window.setWindowTitle("bench_live_plots");
    std::vector<PlotDock*> docks;
    std::vector<PaintCounter*> counters;
    for (const PlotPanelSpec& s : specs) {
        auto* dock = new PlotDock(&model, units, s, &window);
        dock->panel()->setFrameRate(opt.fps);
        if (opt.opengl) {
            dock->panel()->setUseOpenGL(true);
        }
        if (opt.simplify_px >= 0.0) {
            dock->panel()->setSimplifyTolerance(opt.simplify_px);
        }
        if (docks.empty()) {
            window.addDockWidget(Qt::LeftDockWidgetArea, dock);
        } else {
            window.splitDockWidget(docks.back(), dock, Qt::Vertical);
        }
        auto* counter = new PaintCounter(&window);
        dock->panel()->chartView()->viewport()->installEventFilter(counter);
        docks.push_back(dock);
        counters.push_back(counter);
    }
    window.resize(1280, 800);
    window.show();

    // The window is full from the start: the last window_s of history is already there.
    const int preload = static_cast<int>(opt.window_s * opt.rate_hz);
    const double recorded_s = opt.window_s + opt.seconds + 3.0;
    std::vector<std::vector<float>> flight;
    if (!opt.synthetic) {
        flight = flyAndRecord(streams, opt.rate_hz, 6.0 + recorded_s);
    }
    // Sample k of stream i: replayed flight data (from 6 s on: in the air) or the synthetic signal.
    const auto value = [&](std::size_t i, long k, double t) -> double {
        if (opt.synthetic) {
            return signal(streams[i].first, static_cast<int>(i), t);
        }
        const std::vector<float>& f = flight[i];
        const std::size_t first = static_cast<std::size_t>(6.0 * opt.rate_hz);
        return f.empty() ? 0.0 : f[std::min(f.size() - 1, first + static_cast<std::size_t>(k))];
    };
    const Clock::time_point t0 = Clock::now();
    {
        std::vector<TraceSample> batch;
        for (int j = 0; j < preload; ++j) {
            const double t = (j - preload) / opt.rate_hz;
            for (std::size_t i = 0; i < streams.size(); ++i) {
                batch.push_back({streams[i].first, streams[i].second, t, value(i, j, t)});
            }
        }
        model.push(batch);
    }

    std::atomic<bool> stop{false};
    std::thread producer([&] {
        const auto period = std::chrono::duration<double>(1.0 / opt.rate_hz);
        std::vector<TraceSample> batch;
        batch.reserve(streams.size());
        Clock::time_point next = Clock::now();
        long k = preload;
        while (!stop.load()) {
            const double t = std::chrono::duration<double>(Clock::now() - t0).count();
            batch.clear();
            for (std::size_t i = 0; i < streams.size(); ++i) {
                batch.push_back({streams[i].first, streams[i].second, t, value(i, k, t)});
            }
            ++k;
            model.push(batch);
            next += std::chrono::duration_cast<Clock::duration>(period);
            std::this_thread::sleep_until(next);
        }
    });

    // One second to settle (first layout, font caches), then measure.
    double cpu_start = 0.0;
    Clock::time_point wall_start;
    std::vector<int> paints_start(counters.size());
    std::vector<int> frames_start(docks.size());
    QTimer::singleShot(1000, [&] {
        cpu_start = cpuSeconds();
        wall_start = Clock::now();
        for (std::size_t i = 0; i < counters.size(); ++i) {
            paints_start[i] = counters[i]->paints;
            frames_start[i] = docks[i]->panel()->frameCount();
        }
        QTimer::singleShot(static_cast<int>(opt.seconds * 1000.0), &app, &QApplication::quit);
    });
    app.exec();
    const double cpu = cpuSeconds() - cpu_start;
    const double wall = std::chrono::duration<double>(Clock::now() - wall_start).count();
    if (!opt.screenshot.empty()) {
        window.grab().save(QString::fromStdString(opt.screenshot));
    }
    stop = true;
    producer.join();

    double min_fps = 1e9;
    int series = 0;
    long points = 0;
    for (std::size_t i = 0; i < docks.size(); ++i) {
        const double fps = (counters[i]->paints - paints_start[i]) / wall;
        const double updates = (docks[i]->panel()->frameCount() - frames_start[i]) / wall;
        min_fps = std::min(min_fps, fps);
        int n = 0;
        for (const auto& t : docks[i]->panel()->spec().traces) {
            if (auto* s = docks[i]->panel()->series(t.vehicle, t.variable)) {
                points += s->count();
                ++n;
            }
        }
        series += n;
        std::printf(
            "panel %zu \"%s\": %d series, %.1f updates/s, %.1f paints/s, %d px plot width\n", i,
            qPrintable(docks[i]->panel()->spec().title), n, updates, fps,
            static_cast<int>(docks[i]->panel()->chart()->plotArea().width()));
    }
    std::printf(
        "platform %s, %s, %s, %zu streams at %.0f Hz, %d series, %ld points per frame, "
        "simplify %.2f px, %.1f s wall, %.2f s CPU\n",
        qPrintable(QGuiApplication::platformName()), opt.opengl ? "opengl" : "raster",
        opt.synthetic ? "synthetic signals" : "simulated flight", streams.size(), opt.rate_hz,
        series, points, docks.front()->panel()->simplifyTolerance(), wall, cpu);
    std::printf("{\"cpu_pct\": %.1f, \"fps\": %.1f}\n", 100.0 * cpu / wall, min_fps);
    return 0;
}
