// The tuning docks in the console over the built-in simulated swarm (offscreen, real time): the
// selected vehicle's parameters appear, an in-place edit is written and the vehicle's confirmed
// value is what the browser shows, and the step test runs from its page with scores in the
// table.
#include <gtest/gtest.h>

#include <QDockWidget>
#include <QPushButton>
#include <QTableWidget>

#include "app/ui/tuning_dock.hpp"
#include "console_fixture.hpp"

using console::Console;
using console::waitFor;

TEST(TuningDock, EditsAreConfirmedByTheVehicleAndTheStepTestRuns) {
    Console c(1);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    QStringList docks;
    for (auto* d : c.window->findChildren<QDockWidget*>()) {
        docks << d->windowTitle();
    }
    EXPECT_TRUE(docks.contains(QStringLiteral("Parameters"))) << docks.join(',').toStdString();
    EXPECT_TRUE(docks.contains(QStringLiteral("Tuning")));
    auto* t = c.window->findChild<ns::ui::TuningController*>();
    ASSERT_NE(t, nullptr);

    c.window->selectNext();  // cf1 (selectAll means "no selection: everybody")
    auto* model = t->browser()->model();
    const QString kp = QStringLiteral("posCtl.kpX");
    ASSERT_TRUE(waitFor(
        [&] { return model->param(kp) != nullptr && model->param(kp)->value.has_value(); }, 20000))
        << "shown: '" << t->vehicle().toStdString() << "', selected "
        << c.window->selectedVehicleNames().size()
        << ", status: " << t->browser()->statusText().toStdString();
    EXPECT_EQ(t->vehicle(), QStringLiteral("cf1"));
    const double before = *model->param(kp)->value;

    const double want = before + 0.5;
    ASSERT_TRUE(model->setData(model->indexOf(kp, ns::widgets::ParamTreeModel::ValueColumn), want));
    ASSERT_TRUE(waitFor([&] { return *model->param(kp)->value == want; }, 5000));
    auto check = c.window->station().readParam("cf1", "posCtl.kpX");
    ASSERT_EQ(check.wait_for(std::chrono::seconds(5)), std::future_status::ready);
    const auto r = check.get();
    ASSERT_TRUE(r.ok());
    EXPECT_DOUBLE_EQ(r.value->toDouble(), want);
    // The panel follows the confirmed value.
    EXPECT_DOUBLE_EQ(*t->panel()->editorValue(kp), want);

    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.8f)) << c.describe();
    QTest::qWait(1500);
    bool finished = false;
    QObject::connect(t, &ns::ui::TuningController::stepTestFinished, [&] { finished = true; });
    t->stepPage()->runButton()->click();
    ASSERT_TRUE(waitFor([&] { return finished; }, 15000)) << c.describe();
    const QString rise = t->stepPage()->results()->item(0, 0)->text();
    EXPECT_TRUE(rise.endsWith(QStringLiteral(" s")))
        << rise.toStdString() << " / " << t->stepPage()->statusText().toStdString();
}
