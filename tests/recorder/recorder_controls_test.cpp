// The console's recorder controls (offscreen): the Record button records through a running
// Station, the indicator shows it, and the controls survive the station going first (the main
// window destroys its session before its child widgets).
#ifdef NANOSWARM_HAVE_UI
#include "app/ui/recorder_controls.hpp"

#include <gtest/gtest.h>

#include <QApplication>
#include <QMainWindow>
#include <chrono>
#include <thread>

#include "tests/recorder/log_db.hpp"

namespace {

QApplication& app() {
    static int argc = 1;
    static char name[] = "test_recorder";
    static char* argv[] = {name, nullptr};
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    static QApplication* a = new QApplication(argc, argv);
    return *a;
}

void spin(int ms) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
    while (std::chrono::steady_clock::now() < end) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

}  // namespace

TEST(RecorderControls, RecordButtonRecordsAndTheIndicatorShowsIt) {
    app();
    rectest::TempDir dir;
    ns::station::Station st{ns::station::StationConfig{}};
    st.start();
    QMainWindow window;
    ns::station::RecorderConfig rc;
    rc.folder = dir.path();
    rc.auto_record = false;
    rc.commit_interval_s = 0.1;
    auto* c = new ns::ui::RecorderControls(st, &window, rc);
    EXPECT_FALSE(c->autoBox()->isChecked());
    c->autoBox()->setChecked(true);
    EXPECT_TRUE(c->recorder().autoRecord());
    c->autoBox()->setChecked(false);

    c->recordButton()->click();
    ASSERT_TRUE(c->recorder().info().recording) << c->recorder().info().error;
    spin(1200);
    c->refresh();  // the 4 Hz timer may have last run just before the first second
    const auto file = c->recorder().info().file;
    EXPECT_TRUE(c->indicator()->text().contains(QStringLiteral("REC")));
    EXPECT_TRUE(c->indicator()->text().contains(
        QString::fromStdString(std::filesystem::path(file).filename().string())));
    EXPECT_TRUE(c->indicator()->text().contains(QStringLiteral("0:00:01")))
        << c->indicator()->text().toStdString();
    EXPECT_TRUE(c->recordButton()->isChecked());

    c->recordButton()->click();
    EXPECT_FALSE(c->recorder().info().recording);
    c->recorder().waitClosed();
    c->refresh();
    EXPECT_FALSE(c->recordButton()->isChecked());
    EXPECT_FALSE(c->indicator()->text().contains(QStringLiteral("REC")));
    rectest::LogDb db(file);
    const double end = std::stod(db.scalar("SELECT value FROM meta WHERE key='end_t_s'"));
    EXPECT_GT(end, 1.0);
    EXPECT_EQ(db.scalar("SELECT group_concat(text) FROM events WHERE kind='note'"),
              "recording started,recording stopped");
    EXPECT_EQ(c->exportAction()->isEnabled(), true);
    st.stop();
}

TEST(RecorderControls, StationDestroyedFirstWhileRecording) {
    app();
    rectest::TempDir dir;
    auto st = std::make_unique<ns::station::Station>(ns::station::StationConfig{});
    st->start();
    auto window = std::make_unique<QMainWindow>();
    ns::station::RecorderConfig rc;
    rc.folder = dir.path();
    auto* c = new ns::ui::RecorderControls(*st, window.get(), rc);
    ASSERT_TRUE(c->recorder().start());
    spin(300);
    const auto file = c->recorder().info().file;
    st->stop();
    st.reset();      // what ~MainWindow does with its session
    window.reset();  // then its children: the controls close the file without the engine
    rectest::LogDb db(file);
    EXPECT_EQ(db.scalar("SELECT count(*) FROM meta WHERE key='end_t_s'"), "1");
}

#endif
