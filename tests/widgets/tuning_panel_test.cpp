// The tuning panel and the step-test page offscreen: editors take units and limits from the
// parameters, Apply sends only the edits to the chosen target, Revert restores (and writes
// back what was applied), profiles go in and out of the editors, step results are shown.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTableWidget>

#include <cmath>

#include "qt_test_app.hpp"
#include "widgets/tuning/step_plot.hpp"
#include "widgets/tuning/step_test_page.hpp"
#include "widgets/tuning/tuning_panel.hpp"

using namespace ns::widgets;

namespace {

std::vector<TuningParam> gains() {
    std::vector<TuningParam> out;
    for (const GainGroupSpec& g : paperGainLayout()) {
        for (const GainRowSpec& r : g.rows) {
            for (const QString& n : r.params) {
                TuningParam p;
                const int dot = static_cast<int>(n.indexOf(QLatin1Char('.')));
                p.group = n.left(dot);
                p.name = n.mid(dot + 1);
                p.type = QStringLiteral("float");
                p.unit = QStringLiteral("u");
                p.min = 0.0;
                p.max = n == QStringLiteral("veh.mass") ? 0.1 : 100.0;
                p.value = n == QStringLiteral("veh.mass") ? 0.033 : 10.0;
                p.default_value = p.value;
                out.push_back(p);
            }
        }
    }
    return out;
}

}  // namespace

TEST(TuningPanel, EveryPaperGainHasAnEditorWithTheParametersLimitsAndUnit) {
    test::testApp();
    TuningPanel panel;
    panel.setParams(gains());
    std::size_t n = 0;
    for (const auto& p : gains()) {
        QDoubleSpinBox* e = panel.editor(p.fullName());
        ASSERT_NE(e, nullptr) << p.fullName().toStdString();
        EXPECT_TRUE(e->isEnabled());
        EXPECT_DOUBLE_EQ(e->maximum(), p.max);
        EXPECT_EQ(e->suffix(), QStringLiteral(" u"));
        ++n;
    }
    EXPECT_EQ(n, 3u * 6u + 2u + 2u + 2u + 1u);  // six x/y/z gains, prefilter, Λ, thresholds, mass
    EXPECT_NE(panel.editor(QStringLiteral("attFilt.stiffness")), nullptr);
    EXPECT_NE(panel.editor(QStringLiteral("posFilt.lamMeas")), nullptr);
    EXPECT_NE(panel.editor(QStringLiteral("coll.thresh")), nullptr);
    // Beyond the limit: clamped by the editor.
    panel.setEditorValue(QStringLiteral("veh.mass"), 5.0);
    EXPECT_DOUBLE_EQ(*panel.editorValue(QStringLiteral("veh.mass")), 0.1);
}

TEST(TuningPanel, ApplySendsOnlyTheEditsAndRevertRestoresAndWritesBack) {
    test::testApp();
    TuningPanel panel;
    panel.setParams(gains());
    std::vector<std::pair<ApplyTarget, std::vector<ParamValue>>> applied;
    QObject::connect(
        &panel, &TuningPanel::applyRequested,
        [&](ApplyTarget t, const std::vector<ParamValue>& v) { applied.emplace_back(t, v); });

    // Revert without applying: editors back, nothing written.
    panel.editor(QStringLiteral("posCtl.kpX"))->setValue(12.0);
    EXPECT_EQ(panel.editedValues().size(), 1u);
    panel.revert();
    EXPECT_DOUBLE_EQ(*panel.editorValue(QStringLiteral("posCtl.kpX")), 10.0);
    EXPECT_TRUE(panel.editedValues().empty());
    EXPECT_TRUE(applied.empty());

    // Edit two, apply to the selection: exactly those two go out.
    panel.editor(QStringLiteral("posCtl.kpX"))->setValue(12.0);
    panel.editor(QStringLiteral("attCtl.kdY"))->setValue(3.5);
    panel.setTarget(ApplyTarget::Selection);
    panel.apply();
    ASSERT_EQ(applied.size(), 1u);
    EXPECT_EQ(applied[0].first, ApplyTarget::Selection);
    ASSERT_EQ(applied[0].second.size(), 2u);
    for (const ParamValue& v : applied[0].second) {
        EXPECT_TRUE((v.name == QStringLiteral("posCtl.kpX") && v.value == 12.0) ||
                    (v.name == QStringLiteral("attCtl.kdY") && v.value == 3.5))
            << v.name.toStdString();
    }
    // The vehicle confirms; nothing is edited any more.
    panel.updateValue(QStringLiteral("posCtl.kpX"), 12.0);
    panel.updateValue(QStringLiteral("attCtl.kdY"), 3.5);
    EXPECT_TRUE(panel.editedValues().empty());
    panel.apply();
    EXPECT_EQ(applied.size(), 1u);  // nothing to apply

    // Revert: back to the values before the edits, written to the same target.
    panel.setTarget(ApplyTarget::Vehicle);
    panel.revert();
    EXPECT_DOUBLE_EQ(*panel.editorValue(QStringLiteral("posCtl.kpX")), 10.0);
    EXPECT_DOUBLE_EQ(*panel.editorValue(QStringLiteral("attCtl.kdY")), 10.0);
    ASSERT_EQ(applied.size(), 2u);
    EXPECT_EQ(applied[1].first, ApplyTarget::Selection);
    ASSERT_EQ(applied[1].second.size(), 2u);
    for (const ParamValue& v : applied[1].second) {
        EXPECT_DOUBLE_EQ(v.value, 10.0) << v.name.toStdString();
    }
}

TEST(TuningPanel, ProfileValuesGoIntoTheEditorsAndSaveTakesThemAll) {
    test::testApp();
    TuningPanel panel;
    panel.setParams(gains());
    const auto set = panel.setEditorValues(
        {{QStringLiteral("posCtl.kdZ"), 7.0}, {QStringLiteral("not.here"), 1.0}});
    ASSERT_EQ(set.size(), 1u);
    EXPECT_DOUBLE_EQ(*panel.editorValue(QStringLiteral("posCtl.kdZ")), 7.0);
    std::vector<ParamValue> saved;
    QObject::connect(&panel, &TuningPanel::saveProfileRequested,
                     [&](const std::vector<ParamValue>& v) { saved = v; });
    for (QPushButton* b : panel.findChildren<QPushButton*>()) {
        if (b->text().startsWith(QStringLiteral("Save"))) {
            b->click();
        }
    }
    EXPECT_EQ(saved.size(), gains().size());
}

TEST(StepTestPage, RunRequestCarriesTheChoicesAndResultsAreShown) {
    test::testApp();
    StepTestPage page;
    page.resize(400, 500);
    page.show();
    EXPECT_FALSE(page.runButton()->isEnabled());  // no vehicle
    page.setVehicle(QStringLiteral("cf1"));
    EXPECT_TRUE(page.runButton()->isEnabled());
    QString axis;
    double amp = 0.0;
    QObject::connect(&page, &StepTestPage::runRequested,
                     [&](const QString& a, double m, double) { axis = a, amp = m; });
    page.setAxis(QStringLiteral("z"));
    page.setAmplitude_m(0.3);
    page.runButton()->click();
    EXPECT_EQ(axis, QStringLiteral("z"));
    EXPECT_DOUBLE_EQ(amp, 0.3);
    page.setRunning(true);
    EXPECT_FALSE(page.runButton()->isEnabled());

    StepTestView r;
    r.vehicle = QStringLiteral("cf1");
    r.axis = QStringLiteral("z");
    r.amplitude_m = 0.3;
    r.out = {true, {}, 0.42, 12.5, 1.1, 0.006, 0.081};
    r.back = {true, {}, 0.40, 10.0, std::nan(""), 0.006, 0.07};
    for (int i = 0; i < 300; ++i) {
        const double t = i * 0.02;
        r.setpoint.emplace_back(t, t < 3.0 ? 1.3 : 1.0);
        r.position.emplace_back(t, 1.0 + 0.3 * (1.0 - std::exp(-t / 0.2)));
    }
    page.setResult(r);
    EXPECT_TRUE(page.runButton()->isEnabled());
    EXPECT_EQ(page.results()->item(0, 0)->text(), QStringLiteral("0.42 s"));
    EXPECT_EQ(page.results()->item(1, 0)->text(), QStringLiteral("12.5 %"));
    EXPECT_TRUE(page.results()->item(2, 1)->text().startsWith(QStringLiteral("not settled")));
    EXPECT_EQ(page.results()->item(3, 0)->text(), QStringLiteral("8.1 cm"));
    EXPECT_FALSE(page.plot()->empty());
    EXPECT_GT(test::greyStdDev(page.plot()->grab().toImage()), 0.01);
}
