#include "widgets/gamepad/bar_delegate.hpp"

#include <QPainter>

#include <algorithm>

namespace ns::widgets {

BarDelegate::BarDelegate(int value_role, QObject* parent)
    : QStyledItemDelegate(parent), role_(value_role) {}

void BarDelegate::paint(QPainter* painter, const QStyleOptionViewItem& option,
                        const QModelIndex& index) const {
    const QVariant v = index.data(role_);
    if (!v.isValid()) {
        QStyledItemDelegate::paint(painter, option, index);
        return;
    }
    const double value = std::clamp(v.toDouble(), -1.0, 1.0);
    const QRectF cell = QRectF(option.rect).adjusted(2, 3, -2, -3);
    painter->save();
    painter->setRenderHint(QPainter::Antialiasing, false);
    painter->fillRect(cell, option.palette.alternateBase());
    // Signed values grow from the middle, so the centre (where a stick must be to engage) is
    // always at the same place.
    const double mid = cell.left() + cell.width() / 2.0;
    QRectF bar;
    if (value >= 0.0) {
        bar = QRectF(mid, cell.top(), value * cell.width() / 2.0, cell.height());
    } else {
        bar = QRectF(mid + value * cell.width() / 2.0, cell.top(), -value * cell.width() / 2.0,
                     cell.height());
    }
    painter->fillRect(bar, option.palette.highlight());
    painter->setPen(option.palette.mid().color());
    painter->drawLine(QPointF(mid, cell.top()), QPointF(mid, cell.bottom()));
    painter->setPen(option.palette.text().color());
    painter->drawText(cell, Qt::AlignCenter, index.data(Qt::DisplayRole).toString());
    painter->restore();
}

QSize BarDelegate::sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const {
    QSize s = QStyledItemDelegate::sizeHint(option, index);
    s.setWidth(std::max(s.width(), 90));
    return s;
}

}  // namespace ns::widgets
