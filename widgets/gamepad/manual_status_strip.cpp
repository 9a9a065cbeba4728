#include "widgets/gamepad/manual_status_strip.hpp"

#include <QGridLayout>

namespace ns::widgets {

namespace {

QString modeStyle(StripSeverity s) {
    switch (s) {
        case StripSeverity::Idle:
            return QStringLiteral("QLabel { padding: 2px 8px; border-radius: 3px; }");
        case StripSeverity::Active:
            return QStringLiteral(
                "QLabel { padding: 2px 8px; border-radius: 3px; background: #2e7d32; color: "
                "white; font-weight: bold; }");
        case StripSeverity::Warning:
            return QStringLiteral(
                "QLabel { padding: 2px 8px; border-radius: 3px; background: #f9a825; color: "
                "black; font-weight: bold; }");
        case StripSeverity::Danger:
            return QStringLiteral(
                "QLabel { padding: 2px 8px; border-radius: 3px; background: #c62828; color: "
                "white; font-weight: bold; }");
    }
    return {};
}

}  // namespace

ManualStatusStrip::ManualStatusStrip(QWidget* parent) : QFrame(parent) {
    setFrameShape(QFrame::StyledPanel);
    auto* grid = new QGridLayout(this);
    grid->setContentsMargins(6, 4, 6, 4);
    auto* flies = new QLabel(tr("Gamepad flies"), this);
    target_ = new QLabel(this);
    QFont big = target_->font();
    big.setPointSizeF(big.pointSizeF() * 2.0);
    big.setBold(true);
    target_->setFont(big);
    target_->setAccessibleName(tr("Gamepad target vehicle"));
    mode_ = new QLabel(this);
    gamepad_ = new QLabel(this);
    warning_ = new QLabel(this);
    warning_->setWordWrap(true);
    warning_->setStyleSheet(QStringLiteral("QLabel { color: #b71c1c; font-weight: bold; }"));
    warning_->hide();
    grid->addWidget(flies, 0, 0);
    grid->addWidget(target_, 1, 0, 1, 1);
    grid->addWidget(mode_, 1, 1, Qt::AlignLeft | Qt::AlignVCenter);
    grid->addWidget(gamepad_, 0, 1, Qt::AlignLeft);
    grid->addWidget(warning_, 2, 0, 1, 2);
    grid->setColumnStretch(1, 1);
    setTarget(QString());
    setMode(tr("manual off"), StripSeverity::Idle);
}

void ManualStatusStrip::setTarget(const QString& vehicle) {
    target_->setText(vehicle.isEmpty() ? tr("no vehicle") : vehicle);
}

void ManualStatusStrip::setMode(const QString& text, StripSeverity severity) {
    severity_ = severity;
    mode_->setText(text);
    mode_->setStyleSheet(modeStyle(severity));
}

void ManualStatusStrip::setWarning(const QString& text) {
    warning_->setText(text);
    warning_->setVisible(!text.isEmpty());
}

void ManualStatusStrip::setGamepad(const QString& text) {
    gamepad_->setText(text);
}

}  // namespace ns::widgets
