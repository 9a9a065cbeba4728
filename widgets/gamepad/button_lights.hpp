#pragma once
// A grid of small lights, one per gamepad button, lit while the button is down; the tooltip says
// which action it is bound to. Plain data in, no gamepad library.
#include <QString>
#include <QWidget>
#include <vector>

namespace ns::widgets {

struct ButtonLight {
    QString name;    // "a", "dpup", ...
    QString action;  // what it does, empty if nothing
    bool down = false;
};

class ButtonLights : public QWidget {
    Q_OBJECT
public:
    explicit ButtonLights(QWidget* parent = nullptr);

    void setButtons(const std::vector<ButtonLight>& buttons);  // repaints only on a change
    const std::vector<ButtonLight>& buttons() const { return buttons_; }
    int columns() const { return columns_; }

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override { return sizeHint(); }

protected:
    void paintEvent(QPaintEvent* e) override;
    bool event(QEvent* e) override;  // tooltips per light

private:
    QRect cellRect(int i) const;
    int indexAt(const QPoint& p) const;

    std::vector<ButtonLight> buttons_;
    int columns_ = 7;
};

}  // namespace ns::widgets
