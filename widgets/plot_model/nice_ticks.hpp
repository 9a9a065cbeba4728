#pragma once
// Axis ticks a reader can use: steps of 1, 2 or 5 × 10^k, the first tick on a multiple of the
// step, labels with just the decimals the step needs (7.5, 8.0, 8.5 — never 7.4975). The one
// tick generator of every plot: the live docks' time and value axes and the log viewer's.
#include <QString>
#include <QStringList>
#include <optional>

QT_BEGIN_NAMESPACE
class QValueAxis;
QT_END_NAMESPACE

namespace ns::widgets {

struct NiceTicks {
    double step = 1.0;    // 1, 2 or 5 × 10^k
    double anchor = 0.0;  // the first tick at or above the range's low end; a multiple of step
    int decimals = 0;     // of the labels: max(0, −k)
    int count = 0;        // ticks inside [lo, hi]
};

// The smallest 1, 2 or 5 × 10^k that is >= raw (1 for a raw that is not a positive number):
// a round unit to snap a range's ends to.
double niceStep(double raw);

// Ticks for [lo, hi] as close to target_ticks (clamped to 3…8) as the 1-2-5 steps allow, always
// 3…10 of them. Empty for an empty or non-finite range.
std::optional<NiceTicks> niceTicks(double lo, double hi, int target_ticks = 6);

// The label printf format ("%.2f") and the labels of the ticks inside [lo, hi] as QValueAxis
// draws them with that format.
QString niceTickFormat(const NiceTicks& ticks);
QStringList niceTickLabels(const NiceTicks& ticks);

// Sets the axis range with nice dynamic ticks (a degenerate range gets Qt's fixed ticks). A
// pan at the same zoom changes only the range, which Qt handles without a full chart layout.
void setNiceRange(QValueAxis* axis, double lo, double hi, int target_ticks = 6);

}  // namespace ns::widgets
