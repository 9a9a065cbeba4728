#pragma once
// The manual-flight strip: which vehicle the gamepad flies, in large type so nobody flies the
// wrong one, the mode in words and colour, and a warning line (stick not centred, gamepad
// lost) that is hidden when there is nothing to say. Plain text in.
#include <QFrame>
#include <QLabel>

namespace ns::widgets {

enum class StripSeverity { Idle, Active, Warning, Danger };

class ManualStatusStrip : public QFrame {
    Q_OBJECT
public:
    explicit ManualStatusStrip(QWidget* parent = nullptr);

    void setTarget(const QString& vehicle);  // empty: no vehicle
    void setMode(const QString& text, StripSeverity severity);
    void setWarning(const QString& text);  // empty hides the line
    void setGamepad(const QString& text);

    QString targetText() const { return target_->text(); }
    QString modeText() const { return mode_->text(); }
    QString warningText() const { return warning_->isHidden() ? QString() : warning_->text(); }
    StripSeverity severity() const { return severity_; }

private:
    QLabel* target_ = nullptr;
    QLabel* mode_ = nullptr;
    QLabel* gamepad_ = nullptr;
    QLabel* warning_ = nullptr;
    StripSeverity severity_ = StripSeverity::Idle;
};

}  // namespace ns::widgets
