// The roster editor: load → edit in the table → save → reload gives what was typed; a bad file
// names its line and field and leaves the editor as it was; bad cells are refused.
#include <gtest/gtest.h>

#include <QApplication>
#include <QSignalSpy>
#include <QTableView>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/station/roster.hpp"
#include "app/ui/roster_editor.hpp"
#include "app/ui/roster_table_model.hpp"
#include "console_fixture.hpp"
#include "core/math/quaternion.hpp"

using ns::ui::RosterEditor;
using ns::ui::RosterTableModel;

namespace {

struct TempFile {
    explicit TempFile(const std::string& name, const std::string& text = {}) {
        path = std::filesystem::temp_directory_path() /
               ("ns_roster_editor_" + std::to_string(::getpid()) + "_" + name);
        if (!text.empty()) {
            std::ofstream(path) << text;
        }
    }
    ~TempFile() {
        std::error_code ec;
        std::filesystem::remove(path, ec);
    }
    QString q() const { return QString::fromStdString(path.string()); }
    std::filesystem::path path;
};

const char* kGood = R"(crazyflies:
  - id: 1
    channel: 80
    initialPosition: [0.0, 0.0, 0.0]
  - id: 2
    channel: 80
    initialPosition: [0.5, 0.0, 0.0]
)";

bool edit(RosterTableModel& m, int row, int column, const QVariant& v) {
    return m.setData(m.index(row, column), v, Qt::EditRole);
}

}  // namespace

TEST(RosterEditor, EditSaveReloadGivesWhatWasTyped) {
    console::app();  // one QApplication for the whole suite
    TempFile in("in.yaml", kGood), out("out.yaml");
    RosterEditor editor;
    ASSERT_TRUE(editor.openFile(in.q())) << editor.errorText().toStdString();
    RosterTableModel& m = *editor.model();
    ASSERT_EQ(m.rowCount(), 2);

    EXPECT_TRUE(edit(m, 1, RosterTableModel::NameColumn, QStringLiteral("wing")));
    EXPECT_TRUE(
        edit(m, 1, RosterTableModel::UriColumn, QStringLiteral("radio://0/90/2M/E7E7E7E705")));
    EXPECT_TRUE(edit(m, 1, RosterTableModel::MocapIdColumn, QStringLiteral("17")));
    EXPECT_TRUE(edit(m, 1, RosterTableModel::XColumn, QStringLiteral("1.25")));
    EXPECT_TRUE(edit(m, 1, RosterTableModel::ZColumn, QStringLiteral("0.02")));
    EXPECT_TRUE(edit(m, 1, RosterTableModel::MarkerColumn, QStringLiteral("1.5, -2, 90")));
    EXPECT_TRUE(edit(m, 1, RosterTableModel::MassColumn, QStringLiteral("31.5")));
    EXPECT_TRUE(
        m.setData(m.index(0, RosterTableModel::EnabledColumn), Qt::Unchecked, Qt::CheckStateRole));
    const int added = m.addVehicle();
    EXPECT_EQ(added, 2);
    EXPECT_TRUE(m.modified());

    ASSERT_TRUE(editor.saveTo(out.q())) << editor.errorText().toStdString();
    EXPECT_FALSE(m.modified());
    const ns::station::Roster back = ns::station::loadRoster(out.path);
    ASSERT_EQ(back.vehicles.size(), 3u);
    EXPECT_FALSE(back.vehicles[0].enabled);
    const ns::station::VehicleSpec& w = back.vehicles[1];
    EXPECT_EQ(w.name, "wing");
    EXPECT_EQ(w.uri, "radio://0/90/2M/E7E7E7E705");
    EXPECT_EQ(w.mocap_id, 17);
    EXPECT_FLOAT_EQ(w.initial_position_m.x(), 1.25f);
    EXPECT_FLOAT_EQ(w.initial_position_m.z(), 0.02f);
    ASSERT_TRUE(w.has_marker_calibration);
    const ns::Vec3 rpy = ns::quatToEuler(w.q_bm);
    EXPECT_NEAR(ns::radToDeg(rpy.x()), 1.5f, 1e-3f);
    EXPECT_NEAR(ns::radToDeg(rpy.y()), -2.0f, 1e-3f);
    EXPECT_NEAR(ns::radToDeg(rpy.z()), 90.0f, 1e-3f);
    ASSERT_TRUE(w.has_mass);
    EXPECT_FLOAT_EQ(w.mass_kg, 0.0315f);
    // What the editor holds and what came back from the file are the same roster (q_bm up to
    // the loader's renormalisation).
    EXPECT_LT(w.q_bm.angularDistance(editor.roster().vehicles[1].q_bm), 1e-6f);
    EXPECT_EQ(ns::station::rosterToYaml(back),
              ns::station::rosterToYaml(ns::station::loadRoster(out.path)));

    // Reopening the saved file shows the same table.
    RosterEditor again;
    ASSERT_TRUE(again.openFile(out.q()));
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < RosterTableModel::ColumnCount; ++c) {
            EXPECT_EQ(again.model()->index(r, c).data(), m.index(r, c).data()) << r << "," << c;
        }
    }
}

TEST(RosterEditor, ABadFileNamesLineAndFieldAndKeepsTheEditor) {
    console::app();  // one QApplication for the whole suite
    TempFile good("good.yaml", kGood);
    TempFile bad("bad.yaml", R"(crazyflies:
  - id: 1
    channel: 80
    initialPosition: [0.0, 0.0, 0.0]
  - id: 2
    channel: 80
    initialPosition: [0.5, zero, 0.0]
)");
    RosterEditor editor;
    ASSERT_TRUE(editor.openFile(good.q()));
    EXPECT_FALSE(editor.openFile(bad.q()));
    const QString err = editor.errorText();
    EXPECT_NE(err.indexOf(QStringLiteral("Line 7")), -1) << err.toStdString();
    EXPECT_NE(err.indexOf(QStringLiteral("crazyflies[1].initialPosition[1]")), -1)
        << err.toStdString();
    EXPECT_EQ(editor.model()->rowCount(), 2);  // still the good file
    EXPECT_EQ(editor.currentPath(), good.q());

    EXPECT_FALSE(editor.openFile(QStringLiteral("/nonexistent/crazyflies.yaml")));
    EXPECT_NE(editor.errorText().indexOf(QStringLiteral("cannot open")), -1);
    TempFile broken("broken.yaml", "crazyflies: [ {id: 1\n");
    EXPECT_FALSE(editor.openFile(broken.q()));
    EXPECT_NE(editor.errorText().indexOf(QStringLiteral("Line")), -1)
        << editor.errorText().toStdString();
}

TEST(RosterEditor, BadCellsAreRefusedAndConflictsBlockSaving) {
    console::app();  // one QApplication for the whole suite
    TempFile good("good2.yaml", kGood), out("never.yaml");
    RosterEditor editor;
    ASSERT_TRUE(editor.openFile(good.q()));
    RosterTableModel& m = *editor.model();
    QSignalSpy rejected(&m, &RosterTableModel::editRejected);
    const std::string before = ns::station::rosterToYaml(m.roster());
    EXPECT_FALSE(edit(m, 0, RosterTableModel::UriColumn, QStringLiteral("radio://0/200/2M")));
    EXPECT_FALSE(edit(m, 0, RosterTableModel::MassColumn, QStringLiteral("9000")));
    EXPECT_FALSE(edit(m, 0, RosterTableModel::MarkerColumn, QStringLiteral("45, 0, 0")));
    EXPECT_FALSE(edit(m, 0, RosterTableModel::MocapIdColumn, QStringLiteral("-3")));
    EXPECT_FALSE(edit(m, 0, RosterTableModel::XColumn, QStringLiteral("left")));
    EXPECT_EQ(rejected.count(), 5);
    EXPECT_EQ(ns::station::rosterToYaml(m.roster()), before);
    EXPECT_FALSE(editor.errorText().isEmpty());

    // Two vehicles on one rigid body: refused at save, the cell at fault selected.
    ASSERT_TRUE(edit(m, 1, RosterTableModel::MocapIdColumn, QStringLiteral("1")));
    EXPECT_FALSE(editor.saveTo(out.q()));
    EXPECT_FALSE(std::filesystem::exists(out.path));
    EXPECT_NE(editor.errorText().indexOf(QStringLiteral("mocapId")), -1)
        << editor.errorText().toStdString();
    EXPECT_EQ(editor.table()->currentIndex().row(), 1);
    EXPECT_EQ(editor.table()->currentIndex().column(), RosterTableModel::MocapIdColumn);
    // The notice says plainly when an edit takes effect.
    EXPECT_NE(editor.noticeText().indexOf(QStringLiteral("next start")), -1);
}

TEST(RosterEditor, NamesAreCheckedAsTheLoaderChecksThem) {
    console::app();  // one QApplication for the whole suite
    TempFile good("good3.yaml", kGood), out("never3.yaml");
    RosterEditor editor;
    ASSERT_TRUE(editor.openFile(good.q()));
    RosterTableModel& m = *editor.model();
    // Each of these loaded before and made the table (and the window) as wide as the name.
    EXPECT_FALSE(edit(m, 0, RosterTableModel::NameColumn, QString(100000, QLatin1Char('a'))));
    EXPECT_FALSE(edit(m, 0, RosterTableModel::NameColumn, QStringLiteral("left wing")));
    EXPECT_FALSE(edit(m, 0, RosterTableModel::NameColumn, QStringLiteral("cf\u0007")));
    EXPECT_EQ(m.roster().vehicles[0].name, "cf1");
    EXPECT_TRUE(edit(m, 0, RosterTableModel::NameColumn, QStringLiteral("wing_1.a-b")));

    // A file with a misspelt key is refused with its line and the key it probably meant.
    TempFile typo("typo.yaml", std::string(kGood) + "    chanel: 90\n");
    EXPECT_FALSE(editor.openFile(typo.q()));
    EXPECT_NE(editor.errorText().indexOf(QStringLiteral("did you mean 'channel'")), -1)
        << editor.errorText().toStdString();
    EXPECT_NE(editor.errorText().indexOf(QStringLiteral("Line 8")), -1)
        << editor.errorText().toStdString();
}
