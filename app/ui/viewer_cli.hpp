#pragma once
// The log viewer's command line: `nanoswarm LOGFILE` opens only the viewer (no live swarm), and
// `nanoswarm --render LOGFILE --preset NAME --out FIG.png [--size WxH] [--vehicles 0,1]` draws
// a paper-style figure headless and exits (0; a bad file or preset: a message and 1).
#include <QImage>
#include <QList>
#include <QSize>
#include <QString>
#include <optional>

QT_BEGIN_NAMESPACE
class QCommandLineParser;
QT_END_NAMESPACE

namespace nsui {

// Before the QApplication exists: --render runs on the offscreen platform unless
// QT_QPA_PLATFORM says otherwise, so it works without a display.
void prepareViewerCli(int argc, char** argv);
// Registers --render, --preset, --out, --size, --vehicles (before parser.process()).
void addViewerOptions(QCommandLineParser& parser);
// After parsing: the exit code when the command line asked for the viewer (runs its event loop
// for LOGFILE), nothing when the console should start as usual.
std::optional<int> runViewerCli(const QCommandLineParser& parser);

struct FigureRequest {
    QString log;
    QString preset = QStringLiteral("position");
    QSize size{1200, 800};
    QList<int> vehicles;  // empty: the first vehicle of the log
};
// The figure as an image; null with *error set when the log or preset is bad.
QImage renderLogFigure(const FigureRequest& request, QString* error);

}  // namespace nsui
