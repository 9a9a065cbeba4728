// A --roster session whose swarm is out of reach (no Crazyradio here): the simulator stands in
// under the roster's names, and File → Edit roster… edits the file, not the stand-ins (whose
// addresses are the simulator's). Saving keeps what the station does not use; the battery
// levels of the roster's robot type reach the swarm table.
#include <gtest/gtest.h>

#include <QAction>

#include <atomic>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "app/station/roster.hpp"
#include "app/ui/roster_editor.hpp"
#include "app/ui/roster_table_model.hpp"
#include "app/ui/tuning_dock.hpp"
#include "console_fixture.hpp"

namespace {

const char* const kLabFile = R"(fileversion: 3
robots:
  lab7:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E707
    initial_position: [0.0, 0.0, 0.0]
    type: cf21
    firmware_logging:
      enabled: true
  lab9:
    enabled: true
    uri: radio://0/80/2M/E7E7E7E709
    initial_position: [0.6, 0.0, 0.0]
    type: cf21
robot_types:
  cf21:
    big_quad: false
    battery:
      voltage_warning: 4.3
      voltage_critical: 3.0
all:
  firmware_params:
    posCtl:
      kpZ: 6.5
  broadcasts:
    num_repeats: 15
)";

std::string slurp(const std::filesystem::path& p) {
    std::ifstream f(p);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace

TEST(ConsoleRosterSession, EditRosterEditsTheFileNotTheSimulatedStandIns) {
    console::TempDir dir;
    const auto file = dir.path / "crazyflies.yaml";
    std::ofstream(file) << kLabFile;
    ns::ui::SessionOptions o = console::Console::options(2);
    o.roster = file;
    console::Console c(o);
    ASSERT_FALSE(c.session().problem().empty()) << "expected no Crazyradio on this machine";
    ASSERT_TRUE(c.session().simulated());
    EXPECT_EQ(c.session().rosterFile(), file);
    // The stand-ins fly under the lab's names, on the simulator's addresses.
    const auto& running = c.window->station().engine().config().roster;
    ASSERT_EQ(running.vehicles.size(), 2u);
    EXPECT_EQ(running.vehicles[0].name, "lab7");
    EXPECT_NE(running.vehicles[0].uri, "radio://0/80/2M/E7E7E7E707");

    auto* edit = c.window->findChild<QAction*>(QStringLiteral("editRosterAction"));
    ASSERT_NE(edit, nullptr);
    edit->trigger();
    auto* editor = c.window->findChild<ns::ui::RosterEditor*>(QStringLiteral("rosterEditor"));
    ASSERT_NE(editor, nullptr);
    EXPECT_EQ(editor->currentPath(), QString::fromStdString(file.string()));
    auto* m = editor->model();
    ASSERT_EQ(m->rowCount(), 2);
    EXPECT_EQ(m->index(0, ns::ui::RosterTableModel::UriColumn).data().toString(),
              QStringLiteral("radio://0/80/2M/E7E7E7E707"));
    // An edit and a save: the lab's addresses and every key the editor does not show survive.
    ASSERT_TRUE(m->setData(m->index(1, ns::ui::RosterTableModel::XColumn), QStringLiteral("0.8")));
    ASSERT_TRUE(editor->saveTo(QString::fromStdString(file.string())))
        << editor->errorText().toStdString();
    const std::string saved = slurp(file);
    for (const char* kept : {"fileversion: 3", "firmware_logging", "robot_types", "big_quad",
                             "voltage_warning: 4.3", "kpZ: 6.5", "num_repeats: 15",
                             "radio://0/80/2M/E7E7E7E707", "radio://0/80/2M/E7E7E7E709"}) {
        EXPECT_NE(saved.find(kept), std::string::npos) << kept << " lost:\n" << saved;
    }
    const ns::station::Roster back = ns::station::loadRoster(file);
    EXPECT_FLOAT_EQ(back.vehicles[1].initial_position_m.x(), 0.8f);
    editor->close();
}

TEST(ConsoleRosterSession, TheTypesBatteryLevelsDriveTheTableAndItsFirmwareParamsAreWritten) {
    console::TempDir dir;
    const auto file = dir.path / "crazyflies.yaml";
    std::ofstream(file) << kLabFile;
    ns::ui::SessionOptions o = console::Console::options(2);
    o.roster = file;
    console::Console c(o);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    auto* model = c.window->swarmTable()->swarmModel();
    // A full simulated pack (about 4.1 V) is under this type's 4.3 V warning level, and above
    // the table's own 3.3 V default: the warning can only come from the roster.
    ASSERT_TRUE(console::waitFor(
        [&] {
            c.window->refresh();
            const auto* v = model->vehicle(1);
            return v && !std::isnan(v->battery_V);
        },
        5000));
    const auto* v = model->vehicle(1);
    ASSERT_TRUE(v->battery_warning_V.has_value());
    EXPECT_FLOAT_EQ(*v->battery_warning_V, 4.3f);
    const QModelIndex battery = model->index(0, ns::widgets::SwarmTableModel::BatteryColumn);
    EXPECT_EQ(battery.data(Qt::BackgroundRole).value<QColor>(),
              ns::widgets::severityColor(ns::widgets::StatusSeverity::Warning));
    EXPECT_TRUE(battery.data().toString().contains(QStringLiteral(" V · ")))
        << battery.data().toString().toStdString();
    EXPECT_TRUE(ns::widgets::adviseStatus(*v, model->thresholds())
                    .text.contains(QStringLiteral("battery low")));
    // all.firmware_params reached the stand-in.
    // The reply comes on the station's thread.
    auto kpz = std::make_shared<std::atomic<double>>(0.0);
    auto got = std::make_shared<std::atomic<bool>>(false);
    c.window->station().invoke([kpz, got](ns::station::StationEngine& e) {
        return e.readParam("lab7", "posCtl.kpZ", [kpz, got](const ns::radio::ParamResult& p) {
            if (p.value) {
                kpz->store(p.value->toDouble());
                got->store(true);
            }
        });
    });
    ASSERT_TRUE(console::waitFor([&] { return got->load(); }, 5000));
    EXPECT_FLOAT_EQ(static_cast<float>(kpz->load()), 6.5f);
    // ... and the parameter browser says where the value comes from.
    auto* tuning = c.window->findChild<ns::ui::TuningController*>();
    ASSERT_NE(tuning, nullptr);
    c.window->selectNext();  // lab7
    auto* params = tuning->browser()->model();
    const QString name = QStringLiteral("posCtl.kpZ");
    ASSERT_TRUE(console::waitFor([&] { return params->param(name) != nullptr; }, 10000));
    EXPECT_EQ(params->indexOf(name, ns::widgets::ParamTreeModel::RosterColumn).data().toString(),
              QStringLiteral("6.5 (all)"));
    EXPECT_EQ(
        params->indexOf(QStringLiteral("posCtl.kpX"), ns::widgets::ParamTreeModel::RosterColumn)
            .data()
            .toString(),
        QString());
}
