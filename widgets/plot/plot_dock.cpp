#include "widgets/plot/plot_dock.hpp"

#include <atomic>

namespace ns::widgets {

PlotDock::PlotDock(TelemetryModel* model, UnitLookup units, const PlotPanelSpec& spec,
                   QWidget* parent)
    : QDockWidget(spec.title, parent), panel_(new PlotPanel(model, std::move(units), this)) {
    // QMainWindow::saveState() needs a unique object name per dock.
    static std::atomic<int> serial{0};
    setObjectName(QStringLiteral("PlotDock%1").arg(++serial));
    panel_->setTitleVisible(false);  // the dock's title bar already says it
    panel_->setSpec(spec);
    setWidget(panel_);
    setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                QDockWidget::DockWidgetFloatable);
}

}  // namespace ns::widgets
