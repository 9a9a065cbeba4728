#include "widgets/plot_model/number_format.hpp"

#include <algorithm>
#include <cmath>

namespace ns::widgets {
namespace {
constexpr int kMaxDecimals = 9;
// A readout resolves a thousandth of its scale: three digits that move, the rest steady.
constexpr double kSpanFraction = 1e-3;
constexpr int kSignificantWithoutSpan = 4;
}  // namespace

int decimalsFor(double resolution) {
    if (!(resolution > 0.0) || !std::isfinite(resolution)) {
        return 0;
    }
    const int d = static_cast<int>(std::ceil(-std::log10(resolution) - 1e-9));
    return std::clamp(d, 0, kMaxDecimals);
}

QString formatFixed(double value, int decimals) {
    if (!std::isfinite(value)) {
        return QString::number(value);  // "nan", "inf": a damaged sample should say so
    }
    const int d = std::clamp(decimals, 0, kMaxDecimals);
    const QString text = QString::number(value, 'f', d);
    // Whatever rounds to zero ("-0.000" included) prints as a plain zero.
    const bool zero = std::all_of(text.begin(), text.end(), [](QChar c) {
        return c == QLatin1Char('-') || c == QLatin1Char('0') || c == QLatin1Char('.');
    });
    return zero ? QStringLiteral("0") : text;
}

QString formatPlotValue(double value, double span) {
    if (span > 0.0 && std::isfinite(span)) {
        return formatFixed(value, decimalsFor(span * kSpanFraction));
    }
    if (!std::isfinite(value)) {
        return QString::number(value);
    }
    const double magnitude = std::abs(value);
    if (magnitude < 1e-9) {
        return QStringLiteral("0");
    }
    const int exponent = static_cast<int>(std::floor(std::log10(magnitude)));
    if (exponent < -kMaxDecimals + kSignificantWithoutSpan || exponent >= 9) {
        return QString::number(value, 'g', kSignificantWithoutSpan);
    }
    return formatFixed(value, kSignificantWithoutSpan - 1 - exponent);
}

QString axisTitleWithUnits(const QString& quantity, const QStringList& units) {
    if (units.isEmpty()) {
        return quantity;
    }
    const QString u = units.join(QStringLiteral(", "));
    return quantity.isEmpty() ? QStringLiteral("[%1]").arg(u)
                              : QStringLiteral("%1 [%2]").arg(quantity, u);
}

}  // namespace ns::widgets
