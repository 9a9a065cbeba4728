// The console's first size fits the screen (a 1366 × 768 laptop had the bottom of the 1280 × 860
// window off screen), and the operator's dock layout comes back in the next run.
#include <gtest/gtest.h>

#include <QDockWidget>
#include <QLabel>
#include <QMainWindow>
#include <QSettings>
#include <QTemporaryDir>
#include <memory>

#include "app/ui/window_layout.hpp"
#include "console_fixture.hpp"

namespace {

using ns::ui::defaultConsoleSize;

TEST(WindowLayout, TheFirstSizeFitsTheScreen) {
    const QSize laptop = defaultConsoleSize(QSize(1366, 768 - 32));  // less a 32 px panel
    EXPECT_LE(laptop.height(), 768 - 32);
    EXPECT_LE(laptop.width(), 1366);
    EXPECT_GE(laptop.height(), 600);
    EXPECT_EQ(defaultConsoleSize(QSize(1920, 1080)), QSize(1280, 860));
    // The offscreen test platform's 800 × 600 is no desktop: the size the widget tests know.
    EXPECT_EQ(defaultConsoleSize(QSize(800, 600)), QSize(1280, 860));
    EXPECT_EQ(defaultConsoleSize(static_cast<const QScreen*>(nullptr)), QSize(1280, 860));
}

std::unique_ptr<QMainWindow> windowWithDocks() {
    console::app();
    auto w = std::make_unique<QMainWindow>();
    w->setCentralWidget(new QLabel(QStringLiteral("centre")));
    for (const char* name : {"gamepad", "parameters"}) {
        auto* d = new QDockWidget(QString::fromLatin1(name), w.get());
        d->setObjectName(QString::fromLatin1(name));
        d->setWidget(new QLabel(QString::fromLatin1(name)));
        w->addDockWidget(Qt::RightDockWidgetArea, d);
    }
    return w;
}

QDockWidget* dock(QMainWindow& w, const char* name) {
    return w.findChild<QDockWidget*>(QString::fromLatin1(name));
}

TEST(WindowLayout, TheArrangedDocksComeBackInTheNextRun) {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("nanoswarm.conf")), QSettings::IniFormat);
    {
        auto first = windowWithDocks();
        EXPECT_FALSE(ns::ui::restoreWindowLayout(*first, settings)) << "nothing saved yet";
        first->addDockWidget(Qt::LeftDockWidgetArea, dock(*first, "parameters"));
        dock(*first, "gamepad")->hide();
        ns::ui::saveWindowLayout(*first, settings);
    }
    auto next = windowWithDocks();
    ASSERT_TRUE(ns::ui::restoreWindowLayout(*next, settings));
    EXPECT_EQ(next->dockWidgetArea(dock(*next, "parameters")), Qt::LeftDockWidgetArea);
    EXPECT_TRUE(dock(*next, "gamepad")->isHidden());
}

TEST(WindowLayout, ALayoutOfAnotherVersionIsNotRestored) {
    QTemporaryDir dir;
    QSettings settings(dir.filePath(QStringLiteral("nanoswarm.conf")), QSettings::IniFormat);
    auto old = windowWithDocks();
    old->addDockWidget(Qt::LeftDockWidgetArea, dock(*old, "parameters"));
    settings.setValue(QStringLiteral("window/state"),
                      old->saveState(ns::ui::kConsoleLayoutVersion + 1));
    auto next = windowWithDocks();
    EXPECT_FALSE(ns::ui::restoreWindowLayout(*next, settings));
    EXPECT_EQ(next->dockWidgetArea(dock(*next, "parameters")), Qt::RightDockWidgetArea);
}

}  // namespace
