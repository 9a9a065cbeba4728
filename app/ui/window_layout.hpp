#pragma once
// The console window's size and dock layout: a first size that fits the screen it opens on (a
// 1366 × 768 laptop included), and the layout the operator arranged, kept between runs with
// QMainWindow::saveState / restoreState in the application's settings.
#include <QSize>

class QMainWindow;
class QScreen;
class QSettings;

namespace ns::ui {

// 1280 × 860 where the screen's available area has room for it with the window frame; on a
// smaller desktop screen (from 1024 × 600), that area less the frame. Without a screen, or on a
// smaller one (the offscreen test platform is 800 × 600), the 1280 × 860 the widget tests see.
QSize defaultConsoleSize(const QScreen* screen);
QSize defaultConsoleSize(QSize available);

// Geometry and dock state under "window/…" (saveState's version: kConsoleLayoutVersion, so a
// layout from an older console with other docks is not restored).
void saveWindowLayout(const QMainWindow& window, QSettings& settings);
// false: nothing saved, or a layout of another version (the window keeps its default layout).
bool restoreWindowLayout(QMainWindow& window, QSettings& settings);

inline constexpr int kConsoleLayoutVersion = 1;

}  // namespace ns::ui
