#include "widgets/plot_model/palette.hpp"

#include <iterator>

namespace ns::widgets {

QColor seriesColor(int index) {
    static const QColor kColors[] = {
        QColor(31, 119, 180),  QColor(214, 39, 40),  QColor(44, 160, 44),   QColor(255, 127, 14),
        QColor(148, 103, 189), QColor(140, 86, 75),  QColor(227, 119, 194), QColor(127, 127, 127),
        QColor(188, 189, 34),  QColor(23, 190, 207),
    };
    const int n = static_cast<int>(std::size(kColors));
    return kColors[((index % n) + n) % n];
}

QColor vehicleColor(int vehicle_index, bool desired) {
    static const int kHues[] = {210, 0, 120, 30, 280, 180, 330, 60};
    const int n = static_cast<int>(std::size(kHues));
    const int hue = kHues[((vehicle_index % n) + n) % n];
    const int value = desired ? 255 : 200;
    const int saturation = desired ? 110 : 255;
    return QColor::fromHsv(hue, saturation, value);
}

QColor componentColor(int vehicle_index, int component, bool desired, int hue_step) {
    const QColor c = vehicleColor(vehicle_index, desired);
    return QColor::fromHsv((c.hsvHue() + hue_step * component) % 360, c.hsvSaturation(), c.value());
}

}  // namespace ns::widgets
