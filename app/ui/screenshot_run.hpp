#pragma once
// The hidden --screenshot mode (README pictures, smoke tests): wait for the swarm to connect
// and see its poses, take off everyone, wait `after_s`, save a PNG of the window and quit with
// 0 (saved) or 1.
//
// With `plot` (--screenshot-plot) the docs' plot pictures come out the same every time: the
// default plot dock is replaced by the preset named by its --render key ("attitude", "torque",
// "position", "force", "track") or by a plot of the comma-separated log variables
// ("gyro.x,gyro.y,motor.f1", logged at 50 Hz through the log-configuration path), for the
// first vehicle; and the swarm flies to the circle formation halfway through the wait, so the
// traces move.
#include <QString>

namespace ns::ui {

class MainWindow;
void scheduleScreenshot(MainWindow& window, const QString& file, double after_s,
                        const QString& plot = {});
// Opens the plot that `plot` names (see above); false for a preset key or variable list that
// names nothing.
bool openScreenshotPlot(MainWindow& window, const QString& plot);

}  // namespace ns::ui
