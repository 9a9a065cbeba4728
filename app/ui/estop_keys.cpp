#include "app/ui/estop_keys.hpp"

#include <QCoreApplication>
#include <QEvent>
#include <QKeyEvent>

#include <utility>

namespace ns::ui {

EStopKeyFilter::EStopKeyFilter(std::function<void()> estop, QObject* parent)
    : QObject(parent), estop_(std::move(estop)) {
    if (auto* app = QCoreApplication::instance()) {
        app->installEventFilter(this);
    }
}

EStopKeyFilter::~EStopKeyFilter() {
    if (auto* app = QCoreApplication::instance()) {
        app->removeEventFilter(this);
    }
}

bool EStopKeyFilter::isEStopKey(const QKeyEvent& e) {
    return e.key() == Qt::Key_Space || e.key() == Qt::Key_Escape;
}

bool EStopKeyFilter::eventFilter(QObject* watched, QEvent* event) {
    const auto type = event->type();
    if (type != QEvent::ShortcutOverride && type != QEvent::KeyPress &&
        type != QEvent::KeyRelease) {
        return QObject::eventFilter(watched, event);
    }
    const auto& key = static_cast<const QKeyEvent&>(*event);
    if (!isEStopKey(key)) {
        return QObject::eventFilter(watched, event);
    }
    // Accepting the override tells Qt the key is taken here, so no shortcut and no default
    // button acts on it; the key press then comes through this filter, first of all receivers.
    event->accept();
    if (type == QEvent::KeyPress && !key.isAutoRepeat() && estop_) {
        estop_();
    }
    return true;
}

}  // namespace ns::ui
