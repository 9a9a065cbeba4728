#include "widgets/plot_model/nice_ticks.hpp"

#include <QValueAxis>
#include <algorithm>
#include <array>
#include <cmath>

namespace ns::widgets {
namespace {

// A tick exactly on a range end counts as inside despite rounding in lo/step.
constexpr double kEdgeTolerance = 1e-9;

struct Candidate {
    double step = 0.0;
    int exponent = 0;
    double k0 = 0.0;  // first and last tick index inside the range
    double k1 = 0.0;
    int count() const { return static_cast<int>(k1 - k0) + 1; }
};

Candidate candidate(double lo, double hi, int mantissa, int exponent) {
    Candidate c;
    c.exponent = exponent;
    c.step = mantissa * std::pow(10.0, exponent);
    c.k0 = std::ceil(lo / c.step - kEdgeTolerance);
    c.k1 = std::floor(hi / c.step + kEdgeTolerance);
    return c;
}

}  // namespace

double niceStep(double raw) {
    if (!(raw > 0.0) || !std::isfinite(raw)) {
        return 1.0;
    }
    const double p = std::pow(10.0, std::floor(std::log10(raw)));
    const double m = raw / p;
    if (m <= 1.0) {
        return p;
    }
    if (m <= 2.0) {
        return 2.0 * p;
    }
    if (m <= 5.0) {
        return 5.0 * p;
    }
    return 10.0 * p;
}

std::optional<NiceTicks> niceTicks(double lo, double hi, int target_ticks) {
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo) || !std::isfinite(hi - lo)) {
        return std::nullopt;
    }
    const int target = std::clamp(target_ticks, 3, 8);
    const int e0 = static_cast<int>(std::floor(std::log10((hi - lo) / target)));
    std::optional<Candidate> best;
    // The 1-2-5 steps around span/target; neighbours differ by at most 2.5×, so one of them
    // puts 3…8 ticks in any range.
    for (int e = e0 - 1; e <= e0 + 1; ++e) {
        for (int m : std::array{1, 2, 5}) {
            const Candidate c = candidate(lo, hi, m, e);
            if (c.count() < 3 || c.count() > 10) {
                continue;
            }
            const int miss = std::abs(c.count() - target);
            // Ties go to the larger step (fewer, roomier labels): steps are visited ascending.
            if (!best || miss <= std::abs(best->count() - target)) {
                best = c;
            }
        }
    }
    if (!best) {
        return std::nullopt;  // only when lo/hi are so large that step multiples lose precision
    }
    NiceTicks t;
    t.step = best->step;
    t.anchor = best->k0 * best->step;
    t.decimals = std::max(0, -best->exponent);
    t.count = best->count();
    return t;
}

QString niceTickFormat(const NiceTicks& ticks) {
    return QStringLiteral("%.%1f").arg(ticks.decimals);
}

QStringList niceTickLabels(const NiceTicks& ticks) {
    QStringList out;
    const QByteArray format = niceTickFormat(ticks).toLatin1();
    for (int i = 0; i < ticks.count; ++i) {
        out << QString::asprintf(format.constData(), ticks.anchor + i * ticks.step);
    }
    return out;
}

namespace {
void setTicks(QValueAxis* axis, const NiceTicks& t) {
    // Each of these setters makes Qt lay the whole chart out again, while a new range alone
    // only moves the ticks: so only what changed is set, and the anchor is zero (a multiple of
    // every step) rather than the first tick, which would change at nearly every pan step.
    // Qt finds the first tick from the anchor and adds the step from there; a zero reached from
    // below would land at −1e-17 and print "-0.0". A nudge of 1e-9 of a step upwards keeps it
    // positive and changes no label (they round to 10^−decimals ≥ step/10).
    const double anchor = 1e-9 * t.step;
    if (axis->tickAnchor() != anchor) {
        axis->setTickAnchor(anchor);
    }
    if (axis->tickInterval() != t.step) {
        axis->setTickInterval(t.step);
    }
    const QString format = niceTickFormat(t);
    if (axis->labelFormat() != format) {
        axis->setLabelFormat(format);
    }
    if (axis->tickType() != QValueAxis::TicksDynamic) {
        axis->setTickType(QValueAxis::TicksDynamic);
    }
}
}  // namespace

void setNiceRange(QValueAxis* axis, double lo, double hi, int target_ticks) {
    const auto t = niceTicks(lo, hi, target_ticks);
    if (!t) {
        if (axis->tickType() != QValueAxis::TicksFixed) {
            axis->setTickType(QValueAxis::TicksFixed);
        }
        axis->setRange(lo, hi);
        return;
    }
    // Qt lays the ticks out inside setRange: an hour's range with the last second's 0.1 s step
    // would lay out 36000 labels once. So a coarser step goes in before the range, a finer one
    // after it.
    if (axis->tickType() != QValueAxis::TicksDynamic || t->step > axis->tickInterval()) {
        setTicks(axis, *t);
        axis->setRange(lo, hi);
    } else {
        axis->setRange(lo, hi);
        setTicks(axis, *t);
    }
}

}  // namespace ns::widgets
