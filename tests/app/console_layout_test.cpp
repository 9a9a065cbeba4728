// The console at 1366 × 768 (a laptop): the swarm table's State and What-to-do cells are never
// cut, no column hides behind a scrollbar, and the optional columns it has no room for are in
// every row's tooltip. Selecting All highlights every row and says who the commands go to.
#include <gtest/gtest.h>

#include <QFontMetrics>
#include <QHeaderView>
#include <QScrollBar>
#include <QStyle>

#include "app/ui/window_layout.hpp"
#include "console_fixture.hpp"

namespace {

using Col = ns::widgets::SwarmTableModel::Column;

// The room a cell's text needs not to be elided: the text and the item view's text margins
// (QCommonStyle lays item text out PM_FocusFrameHMargin + 1 in from each side).
int widthFor(const QWidget& w, const QString& text) {
    const int margin = w.style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, &w) + 1;
    return QFontMetrics(w.font()).horizontalAdvance(text) + 2 * margin;
}

void expectNothingCut(ns::widgets::SwarmTable& table, const char* when) {
    SCOPED_TRACE(when);
    auto* m = table.swarmModel();
    for (Col c : {Col::VehicleColumn, Col::StateColumn, Col::AdviceColumn, Col::BatteryColumn,
                  Col::LinkColumn}) {
        ASSERT_FALSE(table.isColumnHidden(c)) << c;
        for (int r = 0; r < m->rowCount(); ++r) {
            const QString text = m->index(r, c).data().toString();
            EXPECT_GE(table.columnWidth(c), widthFor(table, text))
                << "column " << c << " row " << r << ": '" << text.toStdString() << "' cut at "
                << table.columnWidth(c) << " px";
        }
    }
    EXPECT_LE(table.horizontalHeader()->length(), table.viewport()->width() + 1);
    // (Qt's stretched last section may round to one pixel past the viewport: no column hides
    // in one pixel.)
    EXPECT_LE(table.horizontalScrollBar()->maximum(), 1);
    // A hidden column's value is in the row's tooltip.
    for (int c = Col::BatteryColumn; c < Col::ColumnCount; ++c) {
        if (table.isColumnHidden(c)) {
            const QString tip = m->index(0, Col::StateColumn).data(Qt::ToolTipRole).toString();
            EXPECT_TRUE(tip.contains(m->headerData(c, Qt::Horizontal).toString())) << c;
        }
    }
}

// The table refits on resizes and new texts; its minimum width reaches the splitter through
// the event loop.
void settle(ns::widgets::SwarmTable& table) {
    for (int i = 0; i < 3; ++i) {
        table.fitColumns();
        QTest::qWait(60);
    }
}

}  // namespace

TEST(ConsoleLayout, At1366x768TheSwarmTablesEssentialColumnsAreNeverCut) {
    // Four vehicles: the texts are what is measured, and eight real-time simulated vehicles do
    // not connect reliably on a loaded 2-core build machine.
    console::Console c(4);
    c.window->resize(ns::ui::defaultConsoleSize(QSize(1366, 768 - 32)));
    ASSERT_TRUE(c.waitReady()) << c.describe();
    QTest::qWait(400);
    auto& table = *c.window->swarmTable();
    settle(table);
    expectNothingCut(table, "on the ground");
    c.window->takeoffTargets();
    ASSERT_TRUE(c.waitFlying(0.5f)) << c.describe();
    QTest::qWait(400);
    settle(table);
    expectNothingCut(table, "flying");
    // Wider, the optional columns come back.
    c.window->resize(1920, 1050);
    settle(table);
    EXPECT_FALSE(table.isColumnHidden(Col::MocapAgeColumn));
    c.window->landAll();
}

TEST(ConsoleLayout, AllSelectsEveryRowAndTheTargetsAreNamed) {
    console::Console c(3);
    EXPECT_EQ(c.window->targetText(), QStringLiteral("Commands go to: all 3"));
    c.window->selectNext();
    c.window->selectNext();
    EXPECT_EQ(c.window->targetText(), QStringLiteral("Commands go to: cf2 (1 of 3)"));
    EXPECT_EQ(c.window->targetNames(), std::vector<std::string>{"cf2"});
    c.window->selectAll();
    EXPECT_EQ(c.window->swarmTable()->selectedVehicleIds(), (QList<int>{1, 2, 3}));
    EXPECT_EQ(c.window->targetText(), QStringLiteral("Commands go to: all 3"));
    EXPECT_TRUE(c.window->targetNames().empty()) << "all: the swarm's broadcasts";
    EXPECT_EQ(c.window->targetIds().size(), 3u);
}
