#pragma once
// The log viewer's command line: `nanoswarm LOGFILE` opens only the viewer (no live swarm), and
// `nanoswarm --render LOGFILE --preset NAME --out FIG.png [--size WxH] [--vehicles 0,1]
// [--vehicle NAME] [--from S] [--to S]` draws a paper-style figure headless and exits (0; a bad
// file, preset, vehicle or time range, or a window without a sample of the preset's channels:
// a message and 1). A damaged log is drawn from what could be read, its recovery report on
// stderr.
#include <QImage>
#include <QList>
#include <QSize>
#include <QString>
#include <QStringList>
#include <optional>

QT_BEGIN_NAMESPACE
class QCommandLineParser;
QT_END_NAMESPACE

namespace ns::ui {

// Before the QApplication exists: --render runs on the offscreen platform unless
// QT_QPA_PLATFORM says otherwise, so it works without a display.
void prepareViewerCli(int argc, char** argv);
// Registers --render, --preset, --out, --size, --vehicles, --vehicle, --from, --to (before
// parser.process()).
void addViewerOptions(QCommandLineParser& parser);
// After parsing: the exit code when the command line asked for the viewer (runs its event loop
// for LOGFILE), nothing when the console should start as usual.
std::optional<int> runViewerCli(const QCommandLineParser& parser);

struct FigureRequest {
    QString log;
    QString preset = QStringLiteral("position");
    QSize size{1200, 800};
    QList<int> vehicles;        // empty (and no names): the first vehicle of the log
    QStringList vehicle_names;  // added to `vehicles` by name
    // The time window in the log's time axis [s]; unset: the log's start / end.
    std::optional<double> from_s;
    std::optional<double> to_s;
};
// --render's options as a request; empty with *error set for a value that is not one
// (--size, --vehicles, --from/--to not numbers, no --out). The log is not read here.
std::optional<FigureRequest> figureRequestFrom(const QCommandLineParser& parser, QString* out,
                                               QString* error);

// What the figure shows, read back from the drawn chart.
struct FigureInfo {
    double t0_s = 0.0;  // the time axis (the time window of an x–y track)
    double t1_s = 0.0;
    QList<int> vehicles;
    QString title;       // the chart's title ("Position — cf5")
    QStringList legend;  // the chart's legend entries, in order
    QString warning;     // the log's recovery report (a damaged file), empty when intact
};
// The figure as an image; null with *error set when the log, preset, vehicle or time range is
// bad (a window that is empty, reversed or outside the recording, or has no sample of the
// preset's channels: no blank figures).
QImage renderLogFigure(const FigureRequest& request, QString* error, FigureInfo* info = nullptr);

}  // namespace ns::ui
