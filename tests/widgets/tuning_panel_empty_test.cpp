// With no vehicle (or before its values are read) the gain editors say so — "—", not a made-up
// 0.00 — and the per-axis rows have their x / y / z header.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QLabel>

#include "tests/widgets/qt_test_app.hpp"
#include "widgets/tuning/tuning_panel.hpp"

namespace ns::widgets {

TEST(TuningPanelEmpty, UnknownValuesShowADashAndTheAxesAreNamed) {
    test::testApp();
    TuningPanel panel;
    QDoubleSpinBox* kp = panel.editor(QStringLiteral("posCtl.kpX"));
    ASSERT_NE(kp, nullptr);
    EXPECT_EQ(kp->text(), QStringLiteral("—"));
    EXPECT_FALSE(kp->isEnabled());
    // A catalogue without values (not read yet): still a dash.
    TuningParam p;
    p.group = QStringLiteral("posCtl");
    p.name = QStringLiteral("kpX");
    p.min = 0.5;
    p.max = 100.0;
    p.default_value = 6.0;
    panel.setParams({p});
    EXPECT_EQ(kp->text(), QStringLiteral("—"));
    // The vehicle's value arrives: it is shown.
    panel.updateValue(QStringLiteral("posCtl.kpX"), 7.5);
    EXPECT_TRUE(kp->text().startsWith(QStringLiteral("7.5"))) << kp->text().toStdString();
    EXPECT_TRUE(kp->isEnabled());
    int axes = 0;
    for (const QLabel* l : panel.findChildren<QLabel*>()) {
        axes += l->text() == QStringLiteral("x") || l->text() == QStringLiteral("y") ||
                l->text() == QStringLiteral("z");
    }
    EXPECT_EQ(axes, 6);  // Attitude and Position have per-axis gains
}

}  // namespace ns::widgets
