#include "app/ui/sim_faults_menu.hpp"

#include <QAction>
#include <QCoreApplication>
#include <QMenu>
#include <QStatusBar>

#include "app/sim/serve_engine.hpp"
#include "app/ui/console_session.hpp"
#include "app/ui/main_window.hpp"

namespace ns::ui {
namespace {

// The selection, or every vehicle when nothing is selected (as the other swarm commands).
std::vector<std::size_t> targetIndices(MainWindow& window) {
    std::vector<std::size_t> out;
    for (int id : window.targetIds()) {
        out.push_back(
            static_cast<std::size_t>(id - 1));  // widget ids are index + 1 (status_view.hpp)
    }
    return out;
}

void addFault(MainWindow& window, QMenu* menu, const QString& label,
              void (*apply)(ns::sim::ServeEngine&, std::size_t), const QString& done) {
    QAction* a = menu->addAction(label);
    QObject::connect(a, &QAction::triggered, &window, [&window, apply, done] {
        ns::sim::ServeEngine* sim = window.session().simulator();
        if (sim == nullptr) {
            return;
        }
        const auto targets = targetIndices(window);
        for (std::size_t i : targets) {
            apply(*sim, i);
        }
        window.statusBar()->showMessage(done.arg(targets.size()), 6000);
    });
}

}  // namespace

void installSimFaultsMenu(MainWindow& window) {
    if (window.session().simulator() == nullptr) {
        return;
    }
    QMenu* menu = window.toolsMenu()->addMenu(
        QCoreApplication::translate("ns::ui::SimFaultsMenu", "&Simulation"));
    menu->setObjectName("simFaultsMenu");
    addFault(
        window, menu,
        QCoreApplication::translate("ns::ui::SimFaultsMenu", "&Hide from the cameras for 0.5 s"),
        [](ns::sim::ServeEngine& sim, std::size_t i) { sim.occlude(i, kSimOcclusion_s); },
        QCoreApplication::translate("ns::ui::SimFaultsMenu",
                                    "Simulation: %1 vehicle(s) hidden from the cameras for 0.5 s"));
    addFault(
        window, menu, QCoreApplication::translate("ns::ui::SimFaultsMenu", "&Cut the radio link"),
        [](ns::sim::ServeEngine& sim, std::size_t i) { sim.setRadioCut(i, true); },
        QCoreApplication::translate("ns::ui::SimFaultsMenu",
                                    "Simulation: radio link of %1 vehicle(s) cut"));
    addFault(
        window, menu,
        QCoreApplication::translate("ns::ui::SimFaultsMenu", "&Restore the radio link"),
        [](ns::sim::ServeEngine& sim, std::size_t i) { sim.setRadioCut(i, false); },
        QCoreApplication::translate("ns::ui::SimFaultsMenu",
                                    "Simulation: radio link of %1 vehicle(s) restored"));
}

}  // namespace ns::ui
