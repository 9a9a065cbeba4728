#include "widgets/gamepad/button_lights.hpp"

#include <QHelpEvent>
#include <QPainter>
#include <QToolTip>

namespace ns::widgets {

namespace {
constexpr int kCellW = 58;
constexpr int kCellH = 22;
}  // namespace

ButtonLights::ButtonLights(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

void ButtonLights::setButtons(const std::vector<ButtonLight>& buttons) {
    bool same = buttons.size() == buttons_.size();
    for (std::size_t i = 0; same && i < buttons.size(); ++i) {
        same = buttons[i].down == buttons_[i].down && buttons[i].name == buttons_[i].name &&
               buttons[i].action == buttons_[i].action;
    }
    if (same) {
        return;
    }
    const bool resized = buttons.size() != buttons_.size();
    buttons_ = buttons;
    if (resized) {
        updateGeometry();
    }
    update();
}

QSize ButtonLights::sizeHint() const {
    const int n = static_cast<int>(buttons_.size());
    const int rows = n == 0 ? 1 : (n + columns_ - 1) / columns_;
    return {columns_ * kCellW + 4, rows * kCellH + 4};
}

QRect ButtonLights::cellRect(int i) const {
    return {2 + (i % columns_) * kCellW, 2 + (i / columns_) * kCellH, kCellW - 3, kCellH - 3};
}

int ButtonLights::indexAt(const QPoint& p) const {
    for (int i = 0; i < static_cast<int>(buttons_.size()); ++i) {
        if (cellRect(i).contains(p)) {
            return i;
        }
    }
    return -1;
}

void ButtonLights::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, true);
    for (int i = 0; i < static_cast<int>(buttons_.size()); ++i) {
        const ButtonLight& b = buttons_[static_cast<std::size_t>(i)];
        const QRect r = cellRect(i);
        p.setPen(palette().mid().color());
        p.setBrush(b.down ? palette().highlight() : palette().base());
        p.drawRoundedRect(r, 4, 4);
        p.setPen(b.down ? palette().highlightedText().color() : palette().text().color());
        QFont f = font();
        f.setBold(!b.action.isEmpty());  // bound buttons stand out
        p.setFont(f);
        p.drawText(r, Qt::AlignCenter, b.name);
    }
}

bool ButtonLights::event(QEvent* e) {
    if (e->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(e);
        const int i = indexAt(help->pos());
        if (i >= 0) {
            const ButtonLight& b = buttons_[static_cast<std::size_t>(i)];
            QToolTip::showText(help->globalPos(),
                               b.action.isEmpty() ? tr("%1: not bound").arg(b.name)
                                                  : tr("%1: %2").arg(b.name, b.action),
                               this);
        } else {
            QToolTip::hideText();
            e->ignore();
        }
        return true;
    }
    return QWidget::event(e);
}

}  // namespace ns::widgets
