#pragma once
// Numbers a reader can use on plots and readouts: no floating-point noise ("-2.77556e-17",
// "-4.06e-44", "-0"). A value is printed with the decimals its context needs — an axis's span, a
// series' range — and anything smaller than half of the last printed digit is zero, printed "0"
// without a sign.
#include <QString>
#include <QStringList>

namespace ns::widgets {

// Decimals that resolve `resolution` (the smallest difference worth showing): 0 for ≥ 1, 2 for
// 0.01 … 0.099, at most 9.
int decimalsFor(double resolution);
// `value` with `decimals` decimals; a value that rounds to zero is "0" (never "-0", "-0.00").
QString formatFixed(double value, int decimals);
// `value` on a scale that spans `span` (an axis range, a series' min..max): resolved to a
// thousandth of the span. Without a usable span: 4 significant digits, tiny values as 0.
QString formatPlotValue(double value, double span);

// An axis title: "attitude [deg]", "force [N, m]"; a quantity without units stands alone, units
// without a quantity are "[N]".
QString axisTitleWithUnits(const QString& quantity, const QStringList& units);

}  // namespace ns::widgets
