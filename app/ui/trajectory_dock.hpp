#pragma once
// The "Trajectory" dock: the station's uploaded-trajectory commands (docs/trajectories.md, "In the
// station") for the operator's selection — open a Crazyswarm CSV or generate a figure-8 / circle,
// check it for the vehicles that would fly it, upload it with a progress bar per vehicle, start it
// for the selection or for all (one broadcast per channel) with time scale, relative and reversed.
// The xy path each selected vehicle would fly is previewed in the top view while a trajectory is
// held. Station work is queued to the station thread and its answers picked up by a timer, so the
// window never waits. Space and Esc stay the e-stop while a field of the dock has the focus.
#include <QWidget>

#include <functional>
#include <future>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/station/station.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QVBoxLayout;

namespace ns::widgets {
class TopView;
}

namespace ns::ui {

class MainWindow;

// Docks "Trajectory" into the window, previewing in its top view and following its selection.
void installTrajectoryDock(MainWindow& window);

class TrajectoryPanel : public QWidget {
    Q_OBJECT

public:
    using Selection = std::function<std::vector<std::string>()>;  // empty: every vehicle
    // `top` (may be null) shows the preview.
    TrajectoryPanel(ns::station::Station& station, Selection selection,
                    ns::widgets::TopView* top = nullptr, QWidget* parent = nullptr);

    // What Space / Esc do while a field of the panel has the focus (the window's e-stop).

    // For tests and the menu.
    QPushButton* generateButton() const { return generate_; }
    QPushButton* unloadButton() const { return unload_; }
    QPushButton* checkButton() const { return check_; }
    QPushButton* uploadButton() const { return upload_; }
    QPushButton* startButton() const { return start_; }
    QPushButton* startAllButton() const { return start_all_; }
    QComboBox* shapeBox() const { return shape_; }
    QDoubleSpinBox* sizeBox() const { return size_; }
    QDoubleSpinBox* speedBox() const { return speed_; }
    QDoubleSpinBox* heightBox() const { return height_; }
    QDoubleSpinBox* timeScaleBox() const { return time_scale_; }
    QCheckBox* relativeBox() const { return relative_; }
    QCheckBox* reversedBox() const { return reversed_; }
    QTableWidget* checkTable() const { return table_; }
    QString sourceText() const;
    QString summaryText() const;
    QString statusText() const;
    // The bar of a vehicle's upload; null before its first upload.
    QProgressBar* progressBar(const QString& vehicle) const;

public Q_SLOTS:
    void openFile();  // asks for a file
    void loadFile(const QString& path);
    void generate();
    void unload();
    void checkSelection();
    void uploadSelection();
    void startSelection();
    void startAll();
    void onSelectionChanged();  // a new preview and check

private:
    QWidget* buildSource();
    QWidget* buildGenerator();
    QWidget* buildOptions();
    QWidget* buildCheck();
    QWidget* buildUpload();
    ns::station::TrajectoryFlightOptions options() const;
    void run(std::future<ns::station::CommandResult> f, const QString& what, bool recheck);
    void collect();
    void showHeld(const std::optional<ns::station::HeldTrajectory>& held);
    void showCheck(const ns::station::TrajectoryCheckReport& report);
    void showPreview(const ns::station::TrajectoryCheckReport& report);
    void onProgress(const QString& vehicle, double fraction);
    void onUploaded(const QString& vehicle, bool ok, const QString& message);
    void start(const std::vector<std::string>& names);

    struct Pending {
        std::future<ns::station::CommandResult> result;
        QString what;
        bool recheck = false;
    };

    ns::station::Station& station_;
    Selection selection_;
    ns::widgets::TopView* top_;
    std::optional<ns::station::HeldTrajectory> held_;
    std::vector<Pending> pending_;
    std::optional<std::future<ns::station::TrajectoryCheckReport>> checking_;
    std::optional<std::future<std::optional<ns::station::HeldTrajectory>>> fetching_;

    QLabel* source_ = nullptr;
    QPushButton* open_ = nullptr;
    QPushButton* unload_ = nullptr;
    QComboBox* shape_ = nullptr;
    QDoubleSpinBox* size_ = nullptr;
    QDoubleSpinBox* speed_ = nullptr;
    QDoubleSpinBox* height_ = nullptr;
    QPushButton* generate_ = nullptr;
    QDoubleSpinBox* time_scale_ = nullptr;
    QCheckBox* relative_ = nullptr;
    QCheckBox* reversed_ = nullptr;
    QPushButton* check_ = nullptr;
    QLabel* summary_ = nullptr;
    QTableWidget* table_ = nullptr;
    QPushButton* upload_ = nullptr;
    QVBoxLayout* bars_ = nullptr;
    std::map<QString, QProgressBar*> bar_of_;
    QLabel* upload_errors_ = nullptr;
    QPushButton* start_ = nullptr;
    QPushButton* start_all_ = nullptr;
    QLabel* status_ = nullptr;
};

}  // namespace ns::ui
