#pragma once
// Gain tuning in the console: the "Parameters" dock (the parameter browser) and the "Tuning"
// dock (the paper's gains with apply/revert/profiles, and the step test) for the vehicle the
// operator selected, wired to the station. All station work is queued to the station thread
// and its answers come back to the GUI thread as queued calls: the window never waits.
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/station/station.hpp"
#include "widgets/tuning/param_browser.hpp"
#include "widgets/tuning/step_test_page.hpp"
#include "widgets/tuning/tuning_panel.hpp"

class QTabWidget;

namespace ns::ui {

class MainWindow;

// Docks "Parameters" and "Tuning" into the window; follows its selection.
void installTuning(MainWindow& window);

// The same without a MainWindow (tests, other hosts): the views and their wiring to a station.
class TuningController : public QObject {
    Q_OBJECT

public:
    using Selection = std::function<std::vector<std::string>()>;
    TuningController(ns::station::Station& station, Selection selection, QObject* parent = nullptr);
    ~TuningController() override;

    ns::widgets::ParamBrowser* browser() const { return browser_; }
    QTabWidget* tuningTabs() const { return tabs_; }
    ns::widgets::TuningPanel* panel() const { return panel_; }
    ns::widgets::StepTestPage* stepPage() const { return step_; }
    const QString& vehicle() const { return vehicle_; }

    // Converters (public for tests).
    static std::vector<ns::widgets::TuningParam> toTuningParams(const ns::station::ParamCatalog& c);
    static ns::widgets::StepTestView toView(const ns::station::StepTestResult& r);
    // The roster's firmware_params for `vehicle` into the rows they set (the browser's Roster
    // column).
    void markRosterSettings(std::vector<ns::widgets::TuningParam>& params,
                            const QString& vehicle) const;

public Q_SLOTS:
    void onSelectionChanged();  // shows the first selected vehicle
    void reload();              // fetches the shown vehicle's catalogue again
    void readAll();

Q_SIGNALS:
    void catalogueLoaded(const QString& vehicle, int params);
    void stepTestFinished(const QString& vehicle);

private:
    void showCatalogue(const QString& vehicle, const std::optional<ns::station::ParamCatalog>& c);
    void write(const QString& name, double value);
    void applyGains(ns::widgets::ApplyTarget target,
                    const std::vector<ns::widgets::ParamValue>& values);
    void saveProfile(const std::vector<ns::widgets::ParamValue>& values);
    void loadProfile();
    void runStep(const QString& axis, double amplitude_m, double hold_s);
    void onParamUpdate(const QString& vehicle, const QString& name, double value);
    // Station callbacks may outlive the controller: they reach it only through this.
    struct GuiGuard {
        std::mutex mutex;
        QObject* target = nullptr;
    };
    // Runs `f` on the GUI thread later (from any thread), unless the controller is gone.
    static void postTo(const std::shared_ptr<GuiGuard>& g, std::function<void()> f);
    std::shared_ptr<GuiGuard> guard_ = std::make_shared<GuiGuard>();

    ns::station::Station& station_;
    Selection selection_;
    QString vehicle_;
    std::optional<ns::station::ParamCatalog> catalogue_;
    ns::widgets::ParamBrowser* browser_;
    QTabWidget* tabs_;
    ns::widgets::TuningPanel* panel_;
    ns::widgets::StepTestPage* step_;
};

}  // namespace ns::ui
