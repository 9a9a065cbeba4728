#pragma once
// The hidden --screenshot mode (README pictures, smoke tests): wait for the swarm to connect
// and see its poses, take off everyone, wait `after_s`, save a PNG of the window and quit with
// 0 (saved) or 1.
#include <QString>

namespace ns::ui {

class MainWindow;
void scheduleScreenshot(MainWindow& window, const QString& file, double after_s);

}  // namespace ns::ui
