#include "app/ui/viewer_cli.hpp"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QFont>
#include <QLegend>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "app/recorder/log_reader.hpp"
#include "app/ui/log_viewer_source.hpp"
#include "app/ui/log_viewer_window.hpp"
#include "widgets/log_viewer/log_plot_panel.hpp"
#include "widgets/log_viewer/log_presets.hpp"
#include "widgets/log_viewer/log_xy_panel.hpp"

namespace ns::ui {
namespace {

// lupdate files tr() in these free functions under the enclosing namespace (docs/translations.md).
QString tr(const char* text) {
    return QCoreApplication::translate("ns::ui", text);
}

// Larger type and a white background: a figure for a paper, not a screen.
void paperStyle(QChart* chart) {
    QFont title = chart->titleFont();
    title.setPointSizeF(14);
    title.setBold(true);
    chart->setTitleFont(title);
    chart->setBackgroundBrush(Qt::white);
    chart->setBackgroundRoundness(0);
    chart->setDropShadowEnabled(false);
    QFont legend = chart->legend()->font();
    legend.setPointSizeF(11);
    chart->legend()->setFont(legend);
    for (auto* axis : chart->axes()) {
        QFont f = axis->labelsFont();
        f.setPointSizeF(10);
        axis->setLabelsFont(f);
        QFont t = axis->titleFont();
        t.setPointSizeF(11);
        axis->setTitleFont(t);
    }
}

std::optional<QSize> parseSize(const QString& s) {
    const QStringList wh = s.split(QLatin1Char('x'));
    bool ok_w = false;
    bool ok_h = false;
    if (wh.size() != 2) {
        return std::nullopt;
    }
    const int w = wh[0].toInt(&ok_w);
    const int h = wh[1].toInt(&ok_h);
    if (!ok_w || !ok_h || w < 200 || h < 150 || w > 8000 || h > 8000) {
        return std::nullopt;
    }
    return QSize(w, h);
}

const QCommandLineOption& renderOption() {
    static const QCommandLineOption o(
        QStringLiteral("render"),
        tr("Draw a figure of the flight log LOGFILE without a window and exit."),
        QStringLiteral("LOGFILE"));
    return o;
}
// "attitude, torque, position, force, track": every preset's --render key.
QString presetKeys() {
    QStringList keys;
    for (const auto p : ns::widgets::kAllPlotPresets) {
        keys << ns::widgets::plotPresetKey(p);
    }
    return keys.join(QStringLiteral(", "));
}

const QCommandLineOption& presetOption() {
    static const QCommandLineOption o(QStringLiteral("preset"),
                                      tr("Figure preset: %1.").arg(presetKeys()),
                                      QStringLiteral("NAME"), QStringLiteral("position"));
    return o;
}
const QCommandLineOption& outOption() {
    static const QCommandLineOption o(QStringLiteral("out"), tr("PNG file the figure goes to."),
                                      QStringLiteral("FIG.png"));
    return o;
}
const QCommandLineOption& sizeOption() {
    static const QCommandLineOption o(QStringLiteral("size"),
                                      tr("Figure size in pixels (default 1200x800)."),
                                      QStringLiteral("WxH"), QStringLiteral("1200x800"));
    return o;
}
const QCommandLineOption& vehiclesOption() {
    static const QCommandLineOption o(
        QStringLiteral("vehicles"),
        tr("Vehicle ids for the figure, comma separated (default: the first)."),
        QStringLiteral("IDS"));
    return o;
}
const QCommandLineOption& vehicleOption() {
    static const QCommandLineOption o(
        QStringLiteral("vehicle"),
        tr("Vehicle name for the figure, e.g. cf1 (repeat it or separate names by commas)."),
        QStringLiteral("NAME"));
    return o;
}
const QCommandLineOption& fromOption() {
    static const QCommandLineOption o(
        QStringLiteral("from"),
        tr("Start of the figure's time window in seconds of the log's time axis (default: "
           "the start of the recording)."),
        QStringLiteral("S"));
    return o;
}
const QCommandLineOption& toOption() {
    static const QCommandLineOption o(
        QStringLiteral("to"),
        tr("End of the figure's time window in seconds (default: the end of the recording)."),
        QStringLiteral("S"));
    return o;
}

// A finite number of seconds, or empty with *error saying what was wrong.
std::optional<double> parseSeconds(const QString& option, const QString& text, QString* error) {
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        *error = tr("--%1 wants a time in seconds, e.g. 12.5, got '%2'").arg(option, text);
        return std::nullopt;
    }
    return v;
}

QString seconds(double t_s) {
    return QString::number(t_s, 'g', 10);
}

}  // namespace

void prepareViewerCli(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--render") == 0 || std::strncmp(argv[i], "--render=", 9) == 0) {
            setenv("QT_QPA_PLATFORM", "offscreen", 0);  // an explicit setting wins
            return;
        }
    }
}

void addViewerOptions(QCommandLineParser& parser) {
    parser.addOptions({renderOption(), presetOption(), outOption(), sizeOption(), vehiclesOption(),
                       vehicleOption(), fromOption(), toOption()});
    parser.addPositionalArgument(QStringLiteral("LOGFILE"),
                                 tr("A flight log (.nslog) to open in the log viewer."),
                                 QStringLiteral("[LOGFILE]"));
}

namespace {

struct FigureWindow {
    double from_s = 0.0;
    double to_s = 0.0;
};

// The ids asked for plus the vehicles named; empty with *why when a name is not in the log.
std::optional<QList<int>> figureVehicles(const FigureRequest& request, const LogListings& l,
                                         QString* why) {
    QList<int> vehicles = request.vehicles;
    for (const QString& name : request.vehicle_names) {
        QStringList known;
        std::optional<int> id;
        for (const auto& v : l.vehicles) {
            known << QStringLiteral("%1 (id %2)").arg(v.name).arg(v.id);  // --vehicles takes ids
            if (v.name == name) {
                id = v.id;
            }
        }
        if (!id) {
            *why = tr("'%1' has no vehicle named '%2' (it has: %3).")
                       .arg(request.log, name, known.join(QStringLiteral(", ")));
            return std::nullopt;
        }
        if (!vehicles.contains(*id)) {
            vehicles << *id;
        }
    }
    return vehicles;
}

// The window in the log's own time axis, checked against the recording; empty with *why.
std::optional<FigureWindow> figureWindow(const FigureRequest& request, const LogListings& l,
                                         QString* why) {
    const FigureWindow w{request.from_s.value_or(l.t0_s), request.to_s.value_or(l.t1_s)};
    // A little slack for a value printed from the log's own times.
    const double slack_s = 1e-9 * std::max({1.0, std::abs(l.t0_s), std::abs(l.t1_s)});
    if (!(w.from_s < w.to_s)) {
        *why = tr("The time window must end after it starts (--from %1 s, --to %2 s).")
                   .arg(seconds(w.from_s), seconds(w.to_s));
        return std::nullopt;
    }
    if (w.from_s < l.t0_s - slack_s || w.to_s > l.t1_s + slack_s) {
        *why = tr("The time window %1 s … %2 s is not inside the recording (%3 s … %4 s).")
                   .arg(seconds(w.from_s), seconds(w.to_s), seconds(l.t0_s), seconds(l.t1_s));
        return std::nullopt;
    }
    if (w.to_s - w.from_s < ns::widgets::LogTimeModel::kMinSpan_s) {
        *why = tr("The time window must be at least 1 ms long.");
        return std::nullopt;
    }
    return w;
}

// Samples of the layout's channels in the window, from the chunk rows alone.
int64_t samplesInWindow(const ns::rec::LogReader& reader,
                        const ns::widgets::LogPresetLayout& layout, const FigureWindow& w) {
    int64_t n = 0;
    for (const auto& s : layout.series) {
        n += reader.sampleCount(s.channel, w.from_s, w.to_s);
    }
    for (const auto& t : layout.tracks) {
        n += std::min(reader.sampleCount(t.x_channel, w.from_s, w.to_s),
                      reader.sampleCount(t.y_channel, w.from_s, w.to_s));
    }
    return n;
}

// The figure's panel (a time plot or an x–y track) in the paper style, with its data.
std::unique_ptr<QWidget> figurePanel(const ns::widgets::LogPresetLayout& layout,
                                     const LogListings& l, ns::widgets::LogTimeModel* time,
                                     ns::widgets::LogFetcher* fetcher) {
    if (layout.xy) {
        auto xy = std::make_unique<ns::widgets::LogXYPanel>(time, fetcher);
        xy->setTitle(layout.title);
        xy->setTracks(layout.tracks);
        paperStyle(xy->chart());
        return xy;
    }
    auto p = std::make_unique<ns::widgets::LogPlotPanel>(time, fetcher);
    p->setReadoutVisible(false);
    p->setTitle(layout.title);
    p->setAxisTitles(layout.left_title, layout.right_title);
    p->setEvents(l.events);
    for (const auto& s : layout.series) {
        p->addSeries(s);
    }
    paperStyle(p->chart());
    return p;
}

// Lays the panel out at `size` off screen and grabs its chart.
QImage grabFigure(QWidget* panel, QSize size) {
    panel->setAttribute(Qt::WA_DontShowOnScreen);
    panel->resize(size);
    panel->show();
    QCoreApplication::processEvents();
    // The first fetch used the width before layout; ask again at the final size.
    QChartView* view = nullptr;
    if (auto* p = qobject_cast<ns::widgets::LogPlotPanel*>(panel)) {
        p->refetch();
        view = p->chartView();
    } else if (auto* xy = qobject_cast<ns::widgets::LogXYPanel*>(panel)) {
        xy->refetch();
        view = xy->chartView();
    }
    QCoreApplication::processEvents();
    QImage image = view->grab().toImage();
    if (image.size() != size) {
        image = image.scaled(size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    }
    return image;
}

// The time axis the figure was drawn with, not only what was asked for.
void describeFigure(const QWidget* panel, const ns::widgets::LogTimeModel& time, FigureInfo* info) {
    info->t0_s = time.viewStart();
    info->t1_s = time.viewEnd();
    const QChart* chart = nullptr;
    if (const auto* p = qobject_cast<const ns::widgets::LogPlotPanel*>(panel)) {
        chart = p->chart();
        if (const auto axes = p->chart()->axes(Qt::Horizontal); !axes.isEmpty()) {
            if (const auto* x = qobject_cast<const QValueAxis*>(axes.front())) {
                info->t0_s = x->min();
                info->t1_s = x->max();
            }
        }
    } else if (const auto* xy = qobject_cast<const ns::widgets::LogXYPanel*>(panel)) {
        chart = xy->chart();
    }
    if (chart != nullptr) {
        info->title = chart->title();
        for (const QAbstractSeries* s : chart->series()) {
            info->legend << s->name();
        }
    }
}

}  // namespace

QImage renderLogFigure(const FigureRequest& request, QString* error, FigureInfo* info) {
    QString why;
    auto fail = [&](const QString& reason) {
        if (error != nullptr) {
            *error = reason;
        }
        return QImage();
    };
    const auto preset = ns::widgets::plotPresetFromKey(request.preset);
    if (!preset) {
        return fail(tr("Unknown preset '%1' (%2).").arg(request.preset, presetKeys()));
    }
    std::shared_ptr<const ns::rec::LogReader> reader;
    try {
        reader = std::make_shared<const ns::rec::LogReader>(
            QFile::encodeName(request.log).toStdString());
    } catch (const std::exception& e) {
        return fail(QString::fromUtf8(e.what()));
    }
    if (info != nullptr) {
        info->warning = QString::fromStdString(reader->recoveryReport());
    }
    const LogListings l = logListings(*reader);
    std::optional<QList<int>> vehicles = figureVehicles(request, l, &why);
    const std::optional<FigureWindow> window =
        vehicles ? figureWindow(request, l, &why) : std::nullopt;
    if (!vehicles || !window) {
        return fail(why);
    }
    if (vehicles->isEmpty() && !l.vehicles.isEmpty()) {
        *vehicles << l.vehicles.front().id;
    }
    if (vehicles->isEmpty()) {
        return fail(tr("'%1' has no vehicles to plot.").arg(request.log));
    }
    const auto lookup = [&l](int v,
                             const QString& name) -> std::optional<ns::widgets::LogChannelDesc> {
        for (const auto& c : l.channels) {
            if (c.vehicle == v && c.name == name) {
                return c;
            }
        }
        return std::nullopt;
    };
    const auto layout = ns::widgets::logPreset(*preset, *vehicles, lookup,
                                               ns::widgets::logVehicleNames(l.vehicles));
    if (layout.series.isEmpty() && layout.tracks.isEmpty()) {
        return fail(
            tr("'%1' has none of the channels of the %2 preset (%3).")
                .arg(request.log, request.preset, layout.missing.join(QStringLiteral(", "))));
    }
    // A figure with nothing on it is an error, not a blank PNG.
    if (samplesInWindow(*reader, layout, *window) == 0) {
        return fail(
            tr("'%1' has no samples of the %2 preset between %3 s and %4 s: no figure.")
                .arg(request.log, request.preset, seconds(window->from_s), seconds(window->to_s)));
    }
    ns::widgets::LogTimeModel time;
    time.setFullRange(l.t0_s, l.t1_s);
    time.setView(window->from_s, window->to_s);
    ns::widgets::LogFetcher fetcher(std::make_shared<LogReaderSource>(reader));
    fetcher.setSynchronous(true);  // the figure is drawn once, with its data
    std::unique_ptr<QWidget> panel = figurePanel(layout, l, &time, &fetcher);
    const QImage image = grabFigure(panel.get(), request.size);
    if (info != nullptr) {
        describeFigure(panel.get(), time, info);
        info->vehicles = *vehicles;
        info->warning = QString::fromStdString(reader->recoveryReport());  // damage seen drawing
    }
    panel.reset();
    return image;
}

std::optional<FigureRequest> figureRequestFrom(const QCommandLineParser& parser, QString* out,
                                               QString* error) {
    FigureRequest r;
    r.log = parser.value(renderOption());
    r.preset = parser.value(presetOption());
    *out = parser.value(outOption());
    if (out->isEmpty()) {
        *error = tr("--render needs --out FIG.png");
        return std::nullopt;
    }
    const auto size = parseSize(parser.value(sizeOption()));
    if (!size) {
        *error = tr("--size wants WxH, e.g. 1200x800, got '%1'").arg(parser.value(sizeOption()));
        return std::nullopt;
    }
    r.size = *size;
    for (const QString& id :
         parser.value(vehiclesOption()).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        bool ok = false;
        r.vehicles << id.trimmed().toInt(&ok);
        if (!ok) {
            *error = tr("--vehicles wants ids like 0,1, got '%1'").arg(id);
            return std::nullopt;
        }
    }
    for (const QString& names : parser.values(vehicleOption())) {
        for (const QString& name : names.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            r.vehicle_names << name.trimmed();
        }
    }
    for (const auto* o : {&fromOption(), &toOption()}) {
        if (!parser.isSet(*o)) {
            continue;
        }
        const auto t = parseSeconds(o->names().front(), parser.value(*o), error);
        if (!t) {
            return std::nullopt;
        }
        (o == &fromOption() ? r.from_s : r.to_s) = *t;
    }
    return r;
}

std::optional<int> runViewerCli(const QCommandLineParser& parser) {
    if (parser.isSet(renderOption())) {
        QString out;
        QString why;
        const auto r = figureRequestFrom(parser, &out, &why);
        if (!r) {
            std::fprintf(stderr, "nanoswarm: %s\n", qPrintable(why));
            return 1;
        }
        FigureInfo info;
        const QImage image = renderLogFigure(*r, &why, &info);
        if (!info.warning.isEmpty()) {
            std::fprintf(stderr, "nanoswarm: %s: %s\n", qPrintable(r->log),
                         qPrintable(info.warning));
        }
        if (image.isNull()) {
            std::fprintf(stderr, "nanoswarm: %s\n", qPrintable(why));
            return 1;
        }
        if (!image.save(out, "PNG")) {
            std::fprintf(stderr, "nanoswarm: %s\n", qPrintable(tr("cannot write %1").arg(out)));
            return 1;
        }
        std::fprintf(stderr, "nanoswarm: %s\n", qPrintable(tr("figure %1 written").arg(out)));
        return 0;
    }
    const QStringList args = parser.positionalArguments();
    if (args.size() == 1) {
        auto* window = new LogViewerWindow();
        window->setAttribute(Qt::WA_DeleteOnClose);
        QString why;
        if (!window->openLog(args.front(), &why, true)) {
            std::fprintf(stderr, "nanoswarm: %s\n", qPrintable(why));
            delete window;
            return 1;
        }
        window->show();
        return QApplication::exec();
    }
    return std::nullopt;
}

}  // namespace ns::ui
