#pragma once
// A dockable plot: a QDockWidget around one PlotPanel, so the main window can open as many as
// the operator wants and arrange, float or close them.
#include <QDockWidget>

#include "widgets/plot/plot_panel.hpp"

namespace ns::widgets {

class PlotDock : public QDockWidget {
    Q_OBJECT
public:
    PlotDock(TelemetryModel* model, UnitLookup units, const PlotPanelSpec& spec,
             QWidget* parent = nullptr);
    PlotPanel* panel() const { return panel_; }

private:
    PlotPanel* panel_;
};

}  // namespace ns::widgets
