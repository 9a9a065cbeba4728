#include "app/ui/window_layout.hpp"

#include <QMainWindow>
#include <QScreen>
#include <QSettings>

namespace ns::ui {
namespace {

constexpr QSize kPreferredSize(1280, 860);
constexpr QSize kSmallestDesktop(1024, 600);
// Title bar and borders of a decorated window; the available area does not include them.
constexpr QSize kFrame(16, 40);

const QString kGeometryKey = QStringLiteral("window/geometry");
const QString kStateKey = QStringLiteral("window/state");

}  // namespace

QSize defaultConsoleSize(const QScreen* screen) {
    return screen == nullptr ? kPreferredSize
                             : defaultConsoleSize(screen->availableGeometry().size());
}

QSize defaultConsoleSize(QSize available) {
    if (available.width() < kSmallestDesktop.width() ||
        available.height() < kSmallestDesktop.height()) {
        return kPreferredSize;
    }
    return kPreferredSize.boundedTo(available - kFrame);
}

void saveWindowLayout(const QMainWindow& window, QSettings& settings) {
    settings.setValue(kGeometryKey, window.saveGeometry());
    settings.setValue(kStateKey, window.saveState(kConsoleLayoutVersion));
}

bool restoreWindowLayout(QMainWindow& window, QSettings& settings) {
    const QByteArray state = settings.value(kStateKey).toByteArray();
    if (state.isEmpty() || !window.restoreState(state, kConsoleLayoutVersion)) {
        return false;
    }
    window.restoreGeometry(settings.value(kGeometryKey).toByteArray());
    return true;
}

}  // namespace ns::ui
