#pragma once
// The console's live plot docks (docs/station.md, "Live plots"): opening a preset or a plot of
// chosen log variables, where a new dock goes, the station's log blocks for the chosen variables,
// and the docks kept between runs.
//
// Placement: a new plot dock is tabbed with the plot docks already open (each gets the full
// width of the bottom row, so its legend reads in full), the first one goes below the table.
// Chosen variables: every open dock that plots log variables the presets' telemetry does not
// carry (PlotPanelSpec::log_rate_hz > 0) adds them to one extra log block per vehicle (owner
// "plots", app/station/station_calibration.cpp splits it into as many blocks as it needs), at
// the fastest rate any of them asked for; when the docks change, the block follows. A vehicle
// that is not connected yet is asked again every second.
// Saved: the open docks' specs (widgets/plot/plot_config.hpp) under "plots/docks", with the
// object names the window layout restores them by; not in --screenshot runs (app/main.cpp).
#include <QObject>
#include <QSet>
#include <QString>
#include <QStringList>
#include <future>
#include <map>
#include <set>
#include <string>

#include "widgets/plot/plot_dock.hpp"
#include "widgets/plot/plot_presets.hpp"

class QSettings;
class QTimer;

namespace ns::ui {

class MainWindow;
struct LogTocItem;

class PlotDocks : public QObject {
    Q_OBJECT
public:
    explicit PlotDocks(MainWindow& window);

    ns::widgets::PlotDock* openPreset(ns::widgets::PlotPreset preset, const QList<int>& vehicles);
    ns::widgets::PlotDock* openSpec(const ns::widgets::PlotPanelSpec& spec,
                                    const QString& object_name = {});
    // Plots of `variables` for `vehicles` (one per pair of units, widgets/plot/variable_plot.hpp),
    // logged at rate_hz; returns the first dock.
    ns::widgets::PlotDock* openVariables(const QStringList& variables, const QList<int>& vehicles,
                                         double rate_hz);
    // The log-configuration editor over the first target vehicle's log TOC; on OK, openVariables.
    void chooseVariables();
    QList<ns::widgets::PlotDock*> docks() const;
    void closeAll();

    // Log variables per vehicle name the open docks need beyond the presets' telemetry, and the
    // period asked for them; what the station was last asked for.
    std::map<std::string, std::set<std::string>> wantedVariables() const;
    const std::map<std::string, std::set<std::string>>& requestedVariables() const {
        return requested_;
    }

    void save(QSettings& settings) const;
    // false: nothing saved (the default docks stay).
    bool restore(QSettings& settings);

    // The vehicle's log TOC (station thread, waits up to 2 s); empty before it is connected.
    QList<LogTocItem> logToc(const std::string& vehicle) const;

private:
    void placeDock(ns::widgets::PlotDock* dock);
    void scheduleTelemetry();
    void applyTelemetry();
    QString vehicleName(int id) const;

    MainWindow& window_;
    QTimer* apply_timer_ = nullptr;
    std::map<std::string, std::set<std::string>> requested_;
    std::map<std::string, uint16_t> requested_period_ms_;
    int serial_ = 0;
};

}  // namespace ns::ui
