// The calibration wizard's page flow offscreen: instructions (Start needs vehicles) → progress →
// result (Accept only with something valid) → finished; Cancel and failures.
#include "widgets/calibration/calibration_wizard.hpp"

#include <gtest/gtest.h>

#include <QPushButton>
#include <QTableWidget>

#include "tests/widgets/qt_test_app.hpp"

namespace ns::widgets {
namespace {

using Page = CalibrationWizard::Page;

CalibrationResultData result(bool vehicle_ok, bool frame_ok) {
    CalibrationResultData r;
    r.vehicles.push_back({QStringLiteral("cf1"), vehicle_ok, 2.01, 2.01, 0.62, 0.031,
                          vehicle_ok ? QString() : QStringLiteral("too little motion")});
    r.vehicles.push_back({QStringLiteral("cf2"), true, 1.98, 0.10, 0.58, 0.029, {}});
    r.frame = {true,
               frame_ok,
               0.503,
               0.02,
               0.004,
               0.99,
               frame_ok ? QString() : QStringLiteral("one heading")};
    if (!vehicle_ok) {
        r.vehicles.pop_back();
    }
    return r;
}

TEST(CalibrationWizard, WalksFromInstructionsThroughProgressToTheResultAndAccept) {
    test::testApp();
    CalibrationWizard w(CalibrationKind::Marker);
    w.resize(500, 400);
    w.show();
    int start = 0, accept = 0, close = 0;
    QObject::connect(&w, &CalibrationWizard::startRequested, [&] { ++start; });
    QObject::connect(&w, &CalibrationWizard::acceptRequested, [&] { ++accept; });
    QObject::connect(&w, &CalibrationWizard::closeRequested, [&] { ++close; });
    EXPECT_EQ(w.page(), Page::Instructions);
    EXPECT_FALSE(w.startButton()->isEnabled());  // nothing selected
    w.setVehicles({QStringLiteral("cf1"), QStringLiteral("cf2")});
    ASSERT_TRUE(w.startButton()->isEnabled());
    w.startButton()->click();
    EXPECT_EQ(start, 1);

    CalibrationProgressData p;
    p.phase = CalibrationPhase::Motion;
    p.overall = 0.5;
    p.live_residual_deg = 0.61;
    p.imu_samples = 1200;
    w.showProgress(p);
    EXPECT_EQ(w.page(), Page::Progress);
    EXPECT_TRUE(w.cancelButton()->isEnabled());
    EXPECT_EQ(w.phaseText(), CalibrationWizard::phaseName(CalibrationPhase::Motion));
    EXPECT_TRUE(w.residualText().contains(QStringLiteral("0.61")))
        << w.residualText().toStdString();

    w.showResult(result(true, true));
    EXPECT_EQ(w.page(), Page::Result);
    ASSERT_EQ(w.resultTable()->rowCount(), 2);
    EXPECT_EQ(w.resultTable()->item(0, 0)->text(), QStringLiteral("cf1"));
    EXPECT_TRUE(w.resultTable()->item(0, 3)->text().contains(QStringLiteral("0.62")));
    EXPECT_TRUE(w.resultTable()->item(0, 4)->text().contains(QStringLiteral("0.031")));
    ASSERT_TRUE(w.acceptButton()->isEnabled());
    w.acceptButton()->click();
    EXPECT_EQ(accept, 1);

    w.showFinished(true, {});
    EXPECT_EQ(w.page(), Page::Finished);
    EXPECT_FALSE(w.cancelButton()->isEnabled());
    w.closeButton()->click();
    EXPECT_EQ(close, 1);
    w.restart();
    EXPECT_EQ(w.page(), Page::Instructions);
}

TEST(CalibrationWizard, NothingValidMeansNoAcceptAndTheReasonIsShown) {
    test::testApp();
    CalibrationWizard w(CalibrationKind::Marker);
    w.showResult(result(false, false));
    EXPECT_FALSE(w.acceptButton()->isEnabled());
    EXPECT_TRUE(w.resultTable()->item(0, 5)->text().contains(QStringLiteral("too little motion")));
    int cancel = 0;
    QObject::connect(&w, &CalibrationWizard::cancelRequested, [&] { ++cancel; });
    ASSERT_TRUE(w.cancelButton()->isEnabled());
    w.cancelButton()->click();
    EXPECT_EQ(cancel, 1);
}

TEST(CalibrationWizard, AFailureEndsOnTheFinishedPageWithTheReason) {
    test::testApp();
    CalibrationWizard w(CalibrationKind::FrameAlignment);
    w.setVehicles({QStringLiteral("cf1")});
    w.showProgress({});
    w.showFailed(QStringLiteral("cf1: link lost"));
    EXPECT_EQ(w.page(), Page::Finished);
    EXPECT_TRUE(w.finishedText().contains(QStringLiteral("link lost")));
    // The frame-only wizard has no per-vehicle table on its result page.
    w.showResult(result(true, true));
    EXPECT_TRUE(w.resultTable()->isHidden());
    EXPECT_TRUE(w.acceptButton()->isEnabled());
}

}  // namespace
}  // namespace ns::widgets
