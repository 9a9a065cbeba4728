#include "app/ui/quit_guard.hpp"

#include <QApplication>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <QTimer>
#include <memory>

#include "app/ui/main_window.hpp"

namespace ns::ui {

QuitGuard::QuitGuard(MainWindow& window) : QObject(&window), window_(window) {}

int QuitGuard::airborne() const {
    int n = 0;
    for (const auto& s : window_.station().status()) {
        n += ns::station::inTheAir(s) ? 1 : 0;
    }
    return n;
}

bool QuitGuard::mayClose() {
    if (!enabled_ || cleared_) {
        return true;
    }
    if (question_ || landing_) {
        return false;  // already asked, or landing before the close
    }
    const int n = airborne();
    if (n == 0) {
        return true;
    }
    ask(n);
    return false;
}

void QuitGuard::ask(int airborne) {
    // English has no plural forms of its own here (no English catalogue): one vehicle apart.
    const QString text = airborne == 1 ? tr("1 vehicle is airborne.")
                                       : tr("%n vehicles are airborne.", nullptr, airborne);
    auto* box = new QMessageBox(QMessageBox::Warning, tr("Quit nanoswarm"), text,
                                QMessageBox::NoButton, &window_);
    box->setObjectName(QStringLiteral("quitGuard"));
    box->setInformativeText(
        tr("Land all and quit when they are down, E-STOP them and quit, or keep flying."));
    box->setAttribute(Qt::WA_DeleteOnClose);
    QPushButton* land = box->addButton(tr("Land all"), QMessageBox::AcceptRole);
    QPushButton* stop = box->addButton(tr("E-STOP"), QMessageBox::DestructiveRole);
    QPushButton* cancel = box->addButton(QMessageBox::Cancel);
    land->setObjectName(QStringLiteral("quitLandAll"));
    stop->setObjectName(QStringLiteral("quitEStop"));
    cancel->setObjectName(QStringLiteral("quitCancel"));
    box->setDefaultButton(cancel);  // Enter keeps the swarm flying; Space/Esc are the E-STOP
    connect(box, &QMessageBox::buttonClicked, this, [this, land, stop](QAbstractButton* b) {
        question_ = nullptr;  // answered: the next close asks again (the box goes later)
        if (b == stop) {
            window_.emergencyStopAll();
            closeNow();
        } else if (b == land) {
            landThenClose();
        }
    });
    question_ = box;
    box->open();
}

void QuitGuard::landThenClose() {
    window_.landAll();
    window_.showStatus(tr("Landing every vehicle; nanoswarm quits when they are down."), 0);
    auto* timer = new QTimer(this);
    auto clock = std::make_shared<QElapsedTimer>();
    clock->start();
    timer->setInterval(200);
    connect(timer, &QTimer::timeout, this, [this, timer, clock] {
        if (airborne() == 0 || clock->elapsed() >= kLandTimeout_ms) {
            timer->stop();
            timer->deleteLater();
            closeNow();
        }
    });
    landing_ = timer;
    timer->start();
}

void QuitGuard::closeNow() {
    cleared_ = true;
    window_.close();
    QApplication::quit();  // log viewers the console opened close with it
}

}  // namespace ns::ui
