#include "widgets/log_viewer/log_time_model.hpp"

#include <algorithm>

namespace ns::widgets {

LogTimeModel::LogTimeModel(QObject* parent) : QObject(parent) {}

void LogTimeModel::setFullRange(double t0_s, double t1_s) {
    full0_ = t0_s;
    full1_ = std::max(t1_s, t0_s + kMinSpan_s);
    showAll();
}

void LogTimeModel::setView(double t0_s, double t1_s) {
    if (t1_s < t0_s) {
        std::swap(t0_s, t1_s);
    }
    const double full = full1_ - full0_;
    double span = std::clamp(t1_s - t0_s, kMinSpan_s, full * 1.1);
    // Keep the window over the data (5 % margin), shifting rather than shrinking it.
    const double lo = full0_ - 0.05 * full;
    const double hi = full1_ + 0.05 * full;
    double a = t0_s;
    if (a < lo) {
        a = lo;
    }
    if (a + span > hi) {
        a = std::max(lo, hi - span);
        span = std::min(span, hi - a);
    }
    if (a == view0_ && a + span == view1_) {
        return;
    }
    view0_ = a;
    view1_ = a + span;
    Q_EMIT viewChanged(view0_, view1_);
}

void LogTimeModel::zoom(double factor, double anchor_s) {
    const double w = std::clamp((anchor_s - view0_) / viewSpan(), 0.0, 1.0);
    const double span = viewSpan() * factor;
    const double a = anchor_s - w * span;
    setView(a, a + span);
}

void LogTimeModel::pan(double fraction) {
    const double d = fraction * viewSpan();
    setView(view0_ + d, view1_ + d);
}

void LogTimeModel::showAll() {
    setView(full0_, full1_);
}

void LogTimeModel::setCursor(double t_s) {
    cursor_ = t_s;
    has_cursor_ = true;
    Q_EMIT cursorChanged(t_s);
}

void LogTimeModel::clearCursor() {
    has_cursor_ = false;
    Q_EMIT cursorChanged(cursor_);
}

}  // namespace ns::widgets
