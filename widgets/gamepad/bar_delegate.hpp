#pragma once
// Paints a number from a model role as a bar: centred at zero for a signed value in [−1, 1],
// from the left edge for [0, 1]; the cell's text is drawn over it. For live stick monitors, where
// a bar is read at a glance and a number is not.
#include <QStyledItemDelegate>

namespace ns::widgets {

class BarDelegate : public QStyledItemDelegate {
    Q_OBJECT
public:
    // `value_role`: where the number is; a cell without one is painted as usual.
    explicit BarDelegate(int value_role, QObject* parent = nullptr);

    void paint(QPainter* painter, const QStyleOptionViewItem& option,
               const QModelIndex& index) const override;
    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override;

private:
    int role_;
};

}  // namespace ns::widgets
