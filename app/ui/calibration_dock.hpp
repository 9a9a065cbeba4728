#pragma once
// Calibration in the console (docs/calibration.md): Tools → "Marker calibration (q_bm)…" and
// "Align mocap frame to gravity…" open a dock with the wizard for the selected vehicles (or all,
// with nothing selected). The procedure runs on the station thread (Station::invoke); a 10 Hz
// GUI timer ticks it there and shows its thread-safe progress, so the window never waits.
// With a roster file, an accepted calibration saves the roster (q_bm) and the frame correction
// beside it (<roster>.mocap-alignment.yaml), which is loaded again at start.
#include <QObject>

#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>

#include "app/station/calibration_procedure.hpp"
#include "app/station/station.hpp"
#include "widgets/calibration/calibration_wizard.hpp"

class QDockWidget;
class QTimer;

namespace ns::ui {

class MainWindow;

void installCalibration(MainWindow& window);

// One wizard wired to a station; usable without a MainWindow (tests).
class CalibrationController : public QObject {
    Q_OBJECT

public:
    using NamesFn = std::function<std::vector<std::string>()>;
    CalibrationController(ns::station::Station& station, ns::widgets::CalibrationKind kind,
                          NamesFn vehicles, ns::station::CalibrationOptions base,
                          QObject* parent = nullptr);
    ~CalibrationController() override;

    ns::widgets::CalibrationWizard* wizard() const { return wizard_; }
    void refreshVehicles();
    bool running() const { return proc_ != nullptr; }

private:
    void start();
    void poll();
    void acceptResult();
    void cancel();
    void release();

    ns::station::Station& station_;
    ns::widgets::CalibrationKind kind_;
    NamesFn vehicles_;
    ns::station::CalibrationOptions base_;
    ns::widgets::CalibrationWizard* wizard_;
    QTimer* timer_;
    std::shared_ptr<ns::station::CalibrationProcedure> proc_;
    std::optional<std::future<ns::station::CommandResult>> starting_;
    std::shared_ptr<std::shared_ptr<ns::station::CalibrationProcedure>> starting_proc_;
    struct Applied {
        std::mutex mutex;
        std::optional<ns::station::CommandResult> result;
    };
    std::shared_ptr<Applied> applied_;
    bool shown_result_ = false;
};

}  // namespace ns::ui
