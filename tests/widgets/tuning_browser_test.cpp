// The parameter browser offscreen: the tree by group, the filter, in-place edits that become
// write requests (and refusals outside the limits), values shown once the vehicle confirms.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTreeView>

#include "qt_test_app.hpp"
#include "widgets/tuning/param_browser.hpp"

using ns::widgets::ParamBrowser;
using ns::widgets::ParamTreeModel;
using ns::widgets::TuningParam;

namespace {

TuningParam param(const char* g, const char* n, double v, double lo, double hi,
                  bool integer = false, bool ro = false) {
    TuningParam p;
    p.group = QString::fromLatin1(g);
    p.name = QString::fromLatin1(n);
    p.type = integer ? QStringLiteral("uint8") : QStringLiteral("float");
    p.unit = integer ? QString() : QStringLiteral("1/s2");
    p.integer = integer;
    p.read_only = ro;
    p.min = lo;
    p.max = hi;
    p.value = v;
    p.default_value = v;
    return p;
}

std::vector<TuningParam> sample() {
    return {param("posCtl", "kpX", 6, 0, 100),
            param("posCtl", "kpY", 6, 0, 100),
            param("posCtl", "kdX", 5, 0, 50),
            param("attCtl", "kpX", 225, 0, 2000),
            param("ctrl", "type", 0, 0, 2, true),
            param("sys", "tickHz", 1000, 1000, 1000, false, true)};
}

}  // namespace

TEST(TuningBrowser, TreeByGroupAndTheFilterMatchesGroupAndName) {
    ns::widgets::test::testApp();
    ParamBrowser b;
    b.setParams(sample());
    b.resize(600, 400);
    b.show();
    EXPECT_EQ(b.model()->rowCount(), 4);  // posCtl, attCtl, ctrl, sys
    EXPECT_EQ(b.visibleParamCount(), 6);
    b.setFilterText(QStringLiteral("posctl"));
    EXPECT_EQ(b.proxy()->rowCount(), 1);
    EXPECT_EQ(b.visibleParamCount(), 3);
    b.setFilterText(QStringLiteral("kpX"));
    EXPECT_EQ(b.proxy()->rowCount(), 2);  // posCtl.kpX and attCtl.kpX
    EXPECT_EQ(b.visibleParamCount(), 2);
    b.setFilterText(QStringLiteral("ctl.kd"));
    EXPECT_EQ(b.visibleParamCount(), 1);
    b.setFilterText(QStringLiteral("nothing"));
    EXPECT_EQ(b.visibleParamCount(), 0);
    b.filterEdit()->clear();
    EXPECT_EQ(b.visibleParamCount(), 6);

    const QModelIndex ro =
        b.model()->indexOf(QStringLiteral("sys.tickHz"), ParamTreeModel::ValueColumn);
    EXPECT_FALSE(b.model()->flags(ro) & Qt::ItemIsEditable);
    EXPECT_EQ(b.model()
                  ->indexOf(QStringLiteral("sys.tickHz"), ParamTreeModel::AccessColumn)
                  .data()
                  .toString(),
              QStringLiteral("read-only"));
    EXPECT_EQ(b.model()
                  ->indexOf(QStringLiteral("posCtl.kpX"), ParamTreeModel::UnitColumn)
                  .data()
                  .toString(),
              QStringLiteral("1/s2"));
    EXPECT_EQ(b.model()
                  ->indexOf(QStringLiteral("posCtl.kpX"), ParamTreeModel::DefaultColumn)
                  .data()
                  .toString(),
              QStringLiteral("6"));
}

TEST(TuningBrowser, InPlaceEditEmitsTheWriteAndShowsTheConfirmedValue) {
    ns::widgets::test::testApp();
    ParamBrowser b;
    b.setParams(sample());
    b.resize(600, 400);
    b.show();
    std::vector<std::pair<QString, double>> writes;
    QObject::connect(&b, &ParamBrowser::writeRequested,
                     [&](const QString& n, double v) { writes.emplace_back(n, v); });

    // Through the view's editor, as a user would: the spin box carries the limits.
    b.setFilterText(QStringLiteral("posCtl.kpX"));
    const QModelIndex src =
        b.model()->indexOf(QStringLiteral("posCtl.kpX"), ParamTreeModel::ValueColumn);
    const QModelIndex idx = b.proxy()->mapFromSource(src);
    ASSERT_TRUE(idx.isValid());
    b.view()->setCurrentIndex(idx);
    b.view()->edit(idx);
    auto* editor = b.view()->findChild<QDoubleSpinBox*>();
    ASSERT_NE(editor, nullptr);
    EXPECT_DOUBLE_EQ(editor->minimum(), 0.0);
    EXPECT_DOUBLE_EQ(editor->maximum(), 100.0);
    EXPECT_DOUBLE_EQ(editor->value(), 6.0);
    editor->setValue(7.5);
    Q_EMIT b.view()->itemDelegateForColumn(ParamTreeModel::ValueColumn)->commitData(editor);
    ASSERT_EQ(writes.size(), 1u);
    EXPECT_EQ(writes[0].first, QStringLiteral("posCtl.kpX"));
    EXPECT_DOUBLE_EQ(writes[0].second, 7.5);
    // Shown value is still the vehicle's until it confirms; the row is pending.
    EXPECT_EQ(src.data().toString(), QStringLiteral("6"));
    EXPECT_TRUE(src.data(ParamTreeModel::PendingRole).toBool());
    EXPECT_TRUE(b.updateValue(QStringLiteral("posCtl.kpX"), 7.5));
    EXPECT_EQ(src.data().toString(), QStringLiteral("7.5"));
    EXPECT_FALSE(src.data(ParamTreeModel::PendingRole).toBool());

    // Outside the limits, a fraction for an integer, read-only: no write, a reason instead.
    writes.clear();
    EXPECT_FALSE(b.model()->setData(src, 250.0));
    EXPECT_NE(b.statusText().indexOf(QStringLiteral("outside")), -1)
        << b.statusText().toStdString();
    const QModelIndex type =
        b.model()->indexOf(QStringLiteral("ctrl.type"), ParamTreeModel::ValueColumn);
    EXPECT_FALSE(b.model()->setData(type, 1.5));
    EXPECT_TRUE(b.model()->setData(type, 2.0));
    EXPECT_FALSE(b.model()->setData(
        b.model()->indexOf(QStringLiteral("sys.tickHz"), ParamTreeModel::ValueColumn), 1000.0));
    ASSERT_EQ(writes.size(), 1u);
    EXPECT_EQ(writes[0].first, QStringLiteral("ctrl.type"));
    EXPECT_DOUBLE_EQ(writes[0].second, 2.0);
    b.writeFailed(QStringLiteral("ctrl.type"), QStringLiteral("timeout"));
    EXPECT_FALSE(type.data(ParamTreeModel::PendingRole).toBool());
    EXPECT_EQ(type.data().toString(), QStringLiteral("0"));
}
