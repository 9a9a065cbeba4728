// bench_log_viewer: writes a long multi-vehicle flight log with the real recorder (LogWriter),
// then opens it in the real log viewer window and measures
//   open_first_plot_s — LogReader open + listings + the Position preset's overview queries +
//                       the chart drawn (offscreen or under Xvfb), and
//   pan frame times   — a drag-sized pan step, its level-of-detail fetch and the repaint, at
//                       three zoom levels.
// The file is freshly written, so it is in the OS page cache (a warm open).
//   bench_log_viewer [--minutes 60] [--vehicles 10] [--channels 24] [--rate 100]
//                    [--mocap-rate 100] [--file PATH] [--keep] [--reuse] [--plot-vehicles 1]
// Last line: JSON {"open_first_plot_s": X, "record_rate_samples_per_s": Y, ...}.
#include <QApplication>
#include <QChartView>
#include <QEvent>
#include <QLineSeries>
#include <QThread>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/recorder/log_writer.hpp"
#include "app/ui/log_viewer_window.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Options {
    double minutes = 60.0;
    int vehicles = 10;
    int channels = 24;  // telemetry channels per vehicle
    double rate_hz = 100.0;
    double mocap_rate_hz = 100.0;
    std::string file;
    bool keep = false;
    bool reuse = false;     // --reuse: measure an existing --file again without recording
    int plot_vehicles = 1;  // vehicles in the panned Position panel (6 traces each)
};

// Firmware log names first, so the viewer's presets find their traces.
const char* kTelemetryNames[] = {
    "stateEstimate.x",  "stateEstimate.y",  "stateEstimate.z", "ctrltarget.x", "ctrltarget.y",
    "ctrltarget.z",     "att.roll",         "att.pitch",       "att.yaw",      "attDes.roll",
    "attDes.pitch",     "attDes.yaw",       "tau.x",           "tau.y",        "tau.z",
    "torqueObs.x",      "torqueObs.y",      "torqueObs.z",     "forceCtl.fiX", "forceCtl.fiY",
    "forceCtl.fiZ",     "forceObs.x",       "forceObs.y",      "forceObs.z",   "pm.vbat",
    "stateEstimate.vx", "stateEstimate.vy", "stateEstimate.vz"};
const char* kMocapNames[] = {"mocap.x",  "mocap.y",  "mocap.z", "mocap.qw",
                             "mocap.qx", "mocap.qy", "mocap.qz"};

struct Recorded {
    uint64_t samples = 0;
    double write_s = 0.0;
    double file_mb = 0.0;
};

Recorded record(const Options& o) {
    std::string error;
    ns::rec::WriterOptions wo;
    wo.source = "sim";
    auto w = ns::rec::LogWriter::create(o.file, wo, &error);
    if (!w) {
        std::fprintf(stderr, "bench_log_viewer: cannot create %s: %s\n", o.file.c_str(),
                     error.c_str());
        std::exit(1);
    }
    std::vector<std::vector<int>> tele(o.vehicles), mocap(o.vehicles);
    const int n_names = static_cast<int>(std::size(kTelemetryNames));
    for (int v = 0; v < o.vehicles; ++v) {
        const int id = w->addVehicle({"cf" + std::to_string(v), "", v});
        for (int c = 0; c < o.channels; ++c) {
            const std::string name =
                c < n_names ? kTelemetryNames[c] : "extra.ch" + std::to_string(c);
            tele[v].push_back(w->channel(id, name, "", ns::rec::ChannelKind::Telemetry));
        }
        for (const char* m : kMocapNames) {
            mocap[v].push_back(w->channel(id, m, "m", ns::rec::ChannelKind::Mocap));
        }
    }
    const auto start = Clock::now();
    const double end_s = o.minutes * 60.0;
    const double dt = 1.0 / o.rate_hz;
    const double dt_m = 1.0 / o.mocap_rate_hz;
    double next_mocap = 0.0;
    uint64_t samples = 0;
    double next_flush = 10.0;
    const int steps = static_cast<int>(end_s * o.rate_hz);
    for (int i = 0; i < steps; ++i) {
        const double t = i * dt;
        for (int v = 0; v < o.vehicles; ++v) {
            const double a = 0.3 * t + v;
            for (int c = 0; c < o.channels; ++c) {
                // Slow flight plus a little fast wiggle, different per channel.
                const double value = std::sin(a + 0.7 * c) + 0.02 * std::sin(31.0 * t + c);
                w->sample(tele[v][c], t, value);
            }
        }
        samples += static_cast<uint64_t>(o.vehicles) * o.channels;
        while (next_mocap <= t) {
            for (int v = 0; v < o.vehicles; ++v) {
                const double a = 0.3 * next_mocap + v;
                const double vals[] = {std::cos(a), std::sin(a), 1.0, 1.0, 0.0, 0.0, 0.0};
                for (int k = 0; k < 7; ++k) {
                    w->sample(mocap[v][k], next_mocap, vals[k]);
                }
            }
            samples += 7ull * o.vehicles;
            next_mocap += dt_m;
        }
        if (i % static_cast<int>(60 * o.rate_hz) == 0) {
            for (int v = 0; v < o.vehicles; ++v) {
                w->event(t, v, v % 2 ? "landing" : "takeoff");
            }
        }
        if (t >= next_flush) {
            w->flush();  // keeps the queue bounded: the bench measures the disk, not RAM
            next_flush += 10.0;
        }
    }
    w->close();
    Recorded r;
    r.write_s = since(start);
    const auto st = w->stats();
    r.samples = st.samples_committed;
    if (st.samples_committed != samples) {
        std::fprintf(stderr, "bench_log_viewer: %llu of %llu samples committed (%llu dropped)\n",
                     static_cast<unsigned long long>(st.samples_committed),
                     static_cast<unsigned long long>(samples),
                     static_cast<unsigned long long>(st.samples_dropped));
    }
    r.file_mb = std::filesystem::file_size(o.file) / 1e6;
    return r;
}

bool waitCurrent(ns::ui::LogViewerWindow& w, double timeout_s) {
    const auto start = Clock::now();
    while (since(start) < timeout_s) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (w.viewer() != nullptr && w.viewer()->dataCurrent() && w.viewer()->fetcher()->idle()) {
            QCoreApplication::processEvents();
            if (w.viewer()->dataCurrent()) {
                return true;
            }
        }
        QThread::usleep(200);
    }
    return false;
}

// Counts the chart's paints, so a frame is drawn once: waitCurrent's event processing usually
// paints the new detail already, and a second, forced repaint would count the drawing twice.
class PaintCounter : public QObject {
public:
    int paints = 0;
    bool eventFilter(QObject* watched, QEvent* e) override {
        if (e->type() == QEvent::Paint) {
            ++paints;
        }
        return QObject::eventFilter(watched, e);
    }
};

double percentile(std::vector<double> v, double p) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    return v[static_cast<size_t>(std::min<double>(v.size() - 1, p * (v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
        if (a == "--minutes") {
            o.minutes = std::stod(next());
        } else if (a == "--vehicles") {
            o.vehicles = std::stoi(next());
        } else if (a == "--channels") {
            o.channels = std::stoi(next());
        } else if (a == "--rate") {
            o.rate_hz = std::stod(next());
        } else if (a == "--mocap-rate") {
            o.mocap_rate_hz = std::stod(next());
        } else if (a == "--file") {
            o.file = next();
        } else if (a == "--keep") {
            o.keep = true;
        } else if (a == "--reuse") {
            o.reuse = o.keep = true;
        } else if (a == "--plot-vehicles") {
            o.plot_vehicles = std::max(1, std::stoi(next()));
        } else {
            std::fprintf(stderr,
                         "usage: bench_log_viewer [--minutes M] [--vehicles N] [--channels C] "
                         "[--rate HZ] [--mocap-rate HZ] [--file PATH] [--keep] [--reuse] "
                         "[--plot-vehicles N]\n");
            return 2;
        }
    }
    if (o.file.empty()) {
        o.file = (std::filesystem::temp_directory_path() / "bench_log_viewer.nslog").string();
    }
    if (std::getenv("QT_QPA_PLATFORM") == nullptr && std::getenv("DISPLAY") == nullptr) {
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    }
    QApplication app(argc, argv);

    std::fprintf(stderr, "bench_log_viewer: recording %.0f min, %d vehicles x (%d + 7) channels\n",
                 o.minutes, o.vehicles, o.channels);
    Recorded rec;
    if (o.reuse && std::filesystem::exists(o.file)) {
        rec.file_mb = std::filesystem::file_size(o.file) / 1e6;
    } else {
        rec = record(o);
    }
    const double rate = rec.write_s > 0 ? rec.samples / rec.write_s : 0.0;
    std::fprintf(stderr, "bench_log_viewer: %llu samples in %.1f s (%.2f M/s), %.0f MB\n",
                 static_cast<unsigned long long>(rec.samples), rec.write_s, rate / 1e6,
                 rec.file_mb);

    // Open → first plot: the window the user gets, with its Position preset of cf0.
    ns::ui::LogViewerWindow window;
    window.resize(1600, 900);
    window.show();
    QCoreApplication::processEvents();
    const auto t_open = Clock::now();
    QString why;
    if (!window.openLog(QString::fromStdString(o.file), &why, true)) {
        std::fprintf(stderr, "bench_log_viewer: %s\n", qPrintable(why));
        return 1;
    }
    const double open_s = since(t_open);
    if (!waitCurrent(window, 60.0)) {
        std::fprintf(stderr, "bench_log_viewer: the first plot never arrived\n");
        return 1;
    }
    auto* panel = window.viewer()->panels().front();
    panel->chartView()->viewport()->repaint();  // drawn, not just queued
    const double first_plot_s = since(t_open);
    const int points = panel->series(panel->seriesSpecs().front().channel)->count();
    std::fprintf(stderr,
                 "bench_log_viewer: reader open + listings %.3f s, first plot %.3f s "
                 "(%d points in the first trace)\n",
                 open_s, first_plot_s, points);
    if (o.plot_vehicles > 1) {
        // A busier panel for the pans: the Position preset of several vehicles.
        QList<int> ids;
        for (const auto& v : window.viewer()->vehicles()) {
            if (ids.size() < o.plot_vehicles) {
                ids.append(v.id);
            }
        }
        window.viewer()->applyPreset(ns::widgets::PlotPreset::Position, ids);
        waitCurrent(window, 60.0);
        panel = window.viewer()->panels().front();
        std::fprintf(stderr, "bench_log_viewer: panning %lld traces of %lld vehicles\n",
                     static_cast<long long>(panel->seriesSpecs().size()),
                     static_cast<long long>(ids.size()));
    }

    // Panning: 2 % of the window per frame (a brisk drag), 60 frames at each zoom level. Each
    // frame is split into the pan step itself (axis moved, GUI side), the wait for its detail
    // (fetch thread + apply on the GUI thread, and the paint if the event loop did it) and the
    // repaint forced when it did not.
    struct Level {
        const char* key;
        double span_s;
        std::vector<double> frame_ms, step_ms, wait_ms, fetch_ms, apply_ms, paint_ms;
    };
    const double full = window.viewer()->timeModel()->fullEnd();
    std::vector<Level> levels = {{"30min", full * 0.5, {}, {}, {}, {}, {}, {}},
                                 {"60s", 60.0, {}, {}, {}, {}, {}, {}},
                                 {"5s", 5.0, {}, {}, {}, {}, {}, {}}};
    std::vector<double> frames_ms;
    PaintCounter painted;
    panel->chartView()->viewport()->installEventFilter(&painted);
    int painted_at_data = 0;
    QObject::connect(panel, &ns::widgets::LogPlotPanel::dataShown,
                     [&] { painted_at_data = painted.paints; });
    for (auto& lv : levels) {
        auto* tm = window.viewer()->timeModel();
        tm->setView(full * 0.25, full * 0.25 + lv.span_s);
        waitCurrent(window, 30.0);
        panel->chartView()->viewport()->repaint();
        for (int k = 0; k < 60; ++k) {
            const auto t = Clock::now();
            tm->pan(0.02);
            const double step = since(t);
            waitCurrent(window, 30.0);
            const double waited = since(t);
            if (painted.paints == painted_at_data) {
                panel->chartView()->viewport()->repaint();  // not drawn with its detail yet
            }
            const double total = since(t);
            lv.frame_ms.push_back(total * 1e3);
            lv.step_ms.push_back(step * 1e3);
            lv.wait_ms.push_back((waited - step) * 1e3);
            lv.fetch_ms.push_back(panel->lastFetch_s() * 1e3);
            lv.apply_ms.push_back(panel->lastApply_s() * 1e3);
            lv.paint_ms.push_back((total - waited) * 1e3);
        }
        std::fprintf(stderr,
                     "bench_log_viewer: pan over %.0f s windows: frame p50 %.1f / p95 %.1f / max "
                     "%.1f ms; p50 of step %.1f, wait %.1f (fetch thread %.1f, apply %.1f), "
                     "forced repaint %.1f ms\n",
                     lv.span_s, percentile(lv.frame_ms, 0.5), percentile(lv.frame_ms, 0.95),
                     percentile(lv.frame_ms, 1.0), percentile(lv.step_ms, 0.5),
                     percentile(lv.wait_ms, 0.5), percentile(lv.fetch_ms, 0.5),
                     percentile(lv.apply_ms, 0.5), percentile(lv.paint_ms, 0.5));
        frames_ms.insert(frames_ms.end(), lv.frame_ms.begin(), lv.frame_ms.end());
    }
    if (!o.keep) {
        for (const char* s : {"", "-wal", "-shm"}) {
            std::filesystem::remove(o.file + s);
        }
    }
    std::string pan_keys;
    for (const auto& lv : levels) {
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      ", \"pan_%s_ms_p50\": %.1f, \"pan_%s_ms_p95\": %.1f, \"pan_%s_ms_max\": %.1f",
                      lv.key, percentile(lv.frame_ms, 0.5), lv.key, percentile(lv.frame_ms, 0.95),
                      lv.key, percentile(lv.frame_ms, 1.0));
        pan_keys += buf;
    }
    std::printf(
        "{\"open_first_plot_s\": %.3f, \"record_rate_samples_per_s\": %.0f, \"samples\": %llu, "
        "\"minutes\": %.1f, \"vehicles\": %d, \"channels_per_vehicle\": %d, \"file_mb\": %.0f, "
        "\"write_s\": %.1f, \"reader_open_s\": %.3f, \"pan_frame_ms_p50\": %.1f, "
        "\"pan_frame_ms_p95\": %.1f, \"pan_frame_ms_max\": %.1f%s}\n",
        first_plot_s, rate, static_cast<unsigned long long>(rec.samples), o.minutes, o.vehicles,
        o.channels + 7, rec.file_mb, rec.write_s, open_s, percentile(frames_ms, 0.5),
        percentile(frames_ms, 0.95), percentile(frames_ms, 1.0), pan_keys.c_str());
    return 0;
}
