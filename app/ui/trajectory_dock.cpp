#include "app/ui/trajectory_dock.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <chrono>

#include "app/ui/engine_messages.hpp"
#include "app/ui/main_window.hpp"
#include "widgets/top_view/top_view.hpp"

namespace ns::ui {

namespace {

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

template <class T>
bool ready(const std::future<T>& f) {
    return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

QDoubleSpinBox* spin(double lo, double hi, double value, double step, const QString& suffix) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo, hi);
    s->setValue(value);
    s->setSingleStep(step);
    s->setDecimals(2);
    s->setSuffix(suffix);
    return s;
}

constexpr double kPreviewStep_s = 0.1;

}  // namespace

TrajectoryPanel::TrajectoryPanel(ns::station::Station& station, Selection selection,
                                 ns::widgets::TopView* top, QWidget* parent)
    : QWidget(parent), station_(station), selection_(std::move(selection)), top_(top) {
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(buildSource());
    layout->addWidget(buildGenerator());
    layout->addWidget(buildOptions());
    layout->addWidget(buildCheck());
    layout->addWidget(buildUpload());
    status_ = new QLabel;
    status_->setWordWrap(true);
    layout->addWidget(status_);
    layout->addStretch(1);
    connect(&station_, &ns::station::Station::trajectoryUploadProgress, this,
            &TrajectoryPanel::onProgress);
    connect(&station_, &ns::station::Station::trajectoryUploadFinished, this,
            &TrajectoryPanel::onUploaded);
    auto* timer = new QTimer(this);
    connect(timer, &QTimer::timeout, this, &TrajectoryPanel::collect);
    timer->start(50);
    showHeld(std::nullopt);
}

QWidget* TrajectoryPanel::buildSource() {
    auto* box = new QGroupBox(tr("Trajectory"));
    auto* l = new QHBoxLayout(box);
    source_ = new QLabel(tr("none loaded"));
    source_->setWordWrap(true);
    open_ = new QPushButton(tr("Open file…"));
    unload_ = new QPushButton(tr("Unload"));
    l->addWidget(source_, 1);
    l->addWidget(open_);
    l->addWidget(unload_);
    connect(open_, &QPushButton::clicked, this, &TrajectoryPanel::openFile);
    connect(unload_, &QPushButton::clicked, this, &TrajectoryPanel::unload);
    return box;
}

QWidget* TrajectoryPanel::buildGenerator() {
    auto* box = new QGroupBox(tr("Generate"));
    auto* f = new QFormLayout(box);
    shape_ = new QComboBox;
    shape_->addItem(tr("Figure-8"), static_cast<int>(ns::station::TrajectoryShape::Figure8));
    shape_->addItem(tr("Circle"), static_cast<int>(ns::station::TrajectoryShape::Circle));
    size_ = spin(0.2, 10.0, 1.0, 0.1, tr(" m"));
    speed_ = spin(0.05, 2.0, 0.5, 0.05, tr(" m/s"));
    height_ = spin(0.2, 3.0, 0.6, 0.1, tr(" m"));
    generate_ = new QPushButton(tr("Generate"));
    f->addRow(tr("Shape"), shape_);
    f->addRow(tr("Size"), size_);
    f->addRow(tr("Peak speed"), speed_);
    f->addRow(tr("Height"), height_);
    f->addRow(generate_);
    connect(generate_, &QPushButton::clicked, this, &TrajectoryPanel::generate);
    return box;
}

QWidget* TrajectoryPanel::buildOptions() {
    auto* box = new QGroupBox(tr("How it is flown"));
    auto* f = new QFormLayout(box);
    time_scale_ = spin(0.25, 10.0, 1.0, 0.25, QString());
    time_scale_->setToolTip(tr("Above 1 slower, below 1 faster"));
    relative_ = new QCheckBox(tr("Relative (from where each vehicle hovers)"));
    relative_->setChecked(true);
    reversed_ = new QCheckBox(tr("Reversed"));
    f->addRow(tr("Time scale"), time_scale_);
    f->addRow(relative_);
    f->addRow(reversed_);
    for (auto* c : {relative_, reversed_}) {
        connect(c, &QCheckBox::toggled, this, &TrajectoryPanel::checkSelection);
    }
    connect(time_scale_, &QDoubleSpinBox::valueChanged, this, &TrajectoryPanel::checkSelection);
    return box;
}

QWidget* TrajectoryPanel::buildCheck() {
    auto* box = new QGroupBox(tr("Check"));
    auto* l = new QVBoxLayout(box);
    check_ = new QPushButton(tr("Check the selection"));
    summary_ = new QLabel;
    summary_->setWordWrap(true);
    table_ = new QTableWidget(0, 2);
    table_->setHorizontalHeaderLabels({tr("Vehicle"), tr("Result")});
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    l->addWidget(check_);
    l->addWidget(summary_);
    l->addWidget(table_);
    connect(check_, &QPushButton::clicked, this, &TrajectoryPanel::checkSelection);
    return box;
}

QWidget* TrajectoryPanel::buildUpload() {
    auto* box = new QGroupBox(tr("Upload and start"));
    auto* l = new QVBoxLayout(box);
    upload_ = new QPushButton(tr("Upload to the selection"));
    bars_ = new QVBoxLayout;
    upload_errors_ = new QLabel;
    upload_errors_->setWordWrap(true);
    upload_errors_->setStyleSheet(QStringLiteral("color: #b00000;"));
    auto* starts = new QHBoxLayout;
    start_ = new QPushButton(tr("Start the selection"));
    start_all_ = new QPushButton(tr("Start all (broadcast)"));
    starts->addWidget(start_);
    starts->addWidget(start_all_);
    l->addWidget(upload_);
    l->addLayout(bars_);
    l->addWidget(upload_errors_);
    l->addLayout(starts);
    connect(upload_, &QPushButton::clicked, this, &TrajectoryPanel::uploadSelection);
    connect(start_, &QPushButton::clicked, this, &TrajectoryPanel::startSelection);
    connect(start_all_, &QPushButton::clicked, this, &TrajectoryPanel::startAll);
    return box;
}

QString TrajectoryPanel::sourceText() const {
    return source_->text();
}

QString TrajectoryPanel::summaryText() const {
    return summary_->text();
}

QString TrajectoryPanel::statusText() const {
    return status_->text();
}

QProgressBar* TrajectoryPanel::progressBar(const QString& vehicle) const {
    const auto it = bar_of_.find(vehicle);
    return it == bar_of_.end() ? nullptr : it->second;
}

ns::station::TrajectoryFlightOptions TrajectoryPanel::options() const {
    ns::station::TrajectoryFlightOptions how;
    how.time_scale = time_scale_->value();
    how.relative = relative_->isChecked();
    how.reversed = reversed_->isChecked();
    return how;
}

// --- commands ------------------------------------------------------------------------------------

void TrajectoryPanel::openFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a trajectory"), QString(),
                                                      tr("Trajectories (*.csv);;All files (*)"));
    if (!path.isEmpty()) {
        loadFile(path);
    }
}

void TrajectoryPanel::loadFile(const QString& path) {
    const std::string p = path.toStdString();
    run(station_.invoke([p](ns::station::StationEngine& e) { return e.loadTrajectory(p); }),
        tr("Open"), true);
}

void TrajectoryPanel::generate() {
    ns::station::TrajectoryGenerateSpec g;
    g.shape = static_cast<ns::station::TrajectoryShape>(shape_->currentData().toInt());
    g.size_m = size_->value();
    g.peak_speed_m_s = speed_->value();
    g.height_m = height_->value();
    run(station_.invoke([g](ns::station::StationEngine& e) { return e.generateTrajectory(g); }),
        tr("Generate"), true);
}

void TrajectoryPanel::unload() {
    run(station_.invoke([](ns::station::StationEngine& e) {
        e.unloadTrajectory();
        return ns::station::CommandResult{};
    }),
        tr("Unload"), true);
}

void TrajectoryPanel::uploadSelection() {
    const std::vector<std::string> names = selection_ ? selection_() : std::vector<std::string>{};
    upload_errors_->clear();
    run(station_.uploadTrajectory(names), tr("Upload"), false);
}

void TrajectoryPanel::startSelection() {
    start(selection_ ? selection_() : std::vector<std::string>{});
}

void TrajectoryPanel::startAll() {
    start({});
}

void TrajectoryPanel::start(const std::vector<std::string>& names) {
    run(station_.startTrajectory(names, options()), tr("Start"), false);
}

void TrajectoryPanel::onSelectionChanged() {
    checkSelection();
}

void TrajectoryPanel::checkSelection() {
    if (checking_) {
        return;  // the answer comes; a newer selection is checked after it
    }
    const std::vector<std::string> names = selection_ ? selection_() : std::vector<std::string>{};
    const ns::station::TrajectoryFlightOptions how = options();
    checking_ = station_.invoke(
        [names, how](ns::station::StationEngine& e) { return e.checkTrajectory(names, how); });
}

void TrajectoryPanel::run(std::future<ns::station::CommandResult> f, const QString& what,
                          bool recheck) {
    pending_.push_back({std::move(f), what, recheck});
}

// --- answers -------------------------------------------------------------------------------------

void TrajectoryPanel::collect() {
    for (auto it = pending_.begin(); it != pending_.end();) {
        if (!ready(it->result)) {
            ++it;
            continue;
        }
        const ns::station::CommandResult r = it->result.get();
        status_->setText(r.ok ? tr("%1: done").arg(it->what)
                              : tr("%1 refused: %2").arg(it->what, engineText(r)));
        if (it->recheck && !fetching_) {
            fetching_ =
                station_.invoke([](ns::station::StationEngine& e) { return e.heldTrajectory(); });
        }
        it = pending_.erase(it);
    }
    if (fetching_ && ready(*fetching_)) {
        auto held = fetching_->get();
        fetching_.reset();
        showHeld(held);
        checkSelection();
    }
    if (checking_ && ready(*checking_)) {
        const ns::station::TrajectoryCheckReport report = checking_->get();
        checking_.reset();
        showCheck(report);
        showPreview(report);
    }
}

void TrajectoryPanel::showHeld(const std::optional<ns::station::HeldTrajectory>& held) {
    held_ = held;
    if (!held) {
        source_->setText(tr("none loaded"));
    } else {
        source_->setText(tr("%1: %2 pieces, %3 s")
                             .arg(q(held->source))
                             .arg(held->trajectory.pieces.size())
                             .arg(held->summary.duration_s, 0, 'f', 1));
    }
    for (auto* b : {unload_, check_, upload_, start_, start_all_}) {
        b->setEnabled(held.has_value());
    }
}

void TrajectoryPanel::showCheck(const ns::station::TrajectoryCheckReport& report) {
    summary_->setText(held_ ? q(report.summary) : QString());
    table_->setRowCount(held_ ? static_cast<int>(report.vehicles.size()) : 0);
    if (!held_) {
        return;
    }
    for (std::size_t i = 0; i < report.vehicles.size(); ++i) {
        const auto& v = report.vehicles[i];
        const int row = static_cast<int>(i);
        table_->setItem(row, 0, new QTableWidgetItem(q(v.vehicle)));
        auto* result = new QTableWidgetItem(v.ok ? tr("pass") : tr("fail: %1").arg(q(v.reason)));
        result->setForeground(v.ok ? QColor(0, 120, 0) : QColor(176, 0, 0));
        result->setToolTip(result->text());
        table_->setItem(row, 1, result);
    }
}

void TrajectoryPanel::showPreview(const ns::station::TrajectoryCheckReport& report) {
    if (top_ == nullptr) {
        return;
    }
    if (!held_) {
        top_->clearPreview();
        return;
    }
    const ns::station::PolyTrajectory flown = ns::station::asFlown(held_->trajectory, options());
    QList<ns::widgets::TopViewPath> paths;
    for (const auto& v : report.vehicles) {
        ns::widgets::TopViewPath path;
        for (double t = 0.0;; t = std::min(flown.duration_s(), t + kPreviewStep_s)) {
            const ns::Vec3 p = flown.sample(t).p + v.offset_m;
            path.points_m << QPointF(p.x(), p.y());
            if (t >= flown.duration_s()) {
                break;
            }
        }
        paths << path;
    }
    top_->setPreviewPaths(paths);
}

void TrajectoryPanel::onProgress(const QString& vehicle, double fraction) {
    QProgressBar*& bar = bar_of_[vehicle];
    if (bar == nullptr) {
        bar = new QProgressBar;
        bar->setRange(0, 1000);
        bar->setFormat(tr("%1: %p%").arg(vehicle));
        bars_->addWidget(bar);
    }
    bar->setValue(static_cast<int>(fraction * 1000.0 + 0.5));
}

void TrajectoryPanel::onUploaded(const QString& vehicle, bool ok, const QString& message) {
    onProgress(vehicle,
               ok ? 1.0 : (progressBar(vehicle) ? progressBar(vehicle)->value() / 1e3 : 0));
    if (!ok) {
        const QString line = tr("%1: %2").arg(vehicle, message);
        upload_errors_->setText(upload_errors_->text().isEmpty()
                                    ? line
                                    : upload_errors_->text() + QLatin1Char('\n') + line);
    }
}

// --- the main window -----------------------------------------------------------------------------

void installTrajectoryDock(MainWindow& window) {
    auto* panel = new TrajectoryPanel(
        window.station(), [&window] { return window.selectedVehicleNames(); }, window.topView());
    auto* dock = new QDockWidget(TrajectoryPanel::tr("Trajectory"), &window);
    dock->setObjectName(QStringLiteral("trajectory"));
    // The panel is taller than a laptop's screen allows a side dock (its minimum set the whole
    // window's: 823 px at 1366 × 768); it scrolls instead.
    auto* scroll = new QScrollArea(dock);
    scroll->setWidget(panel);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    dock->setWidget(scroll);
    window.addDock(dock);
    QObject::connect(&window, &MainWindow::selectionChanged, panel,
                     &TrajectoryPanel::onSelectionChanged);
}

}  // namespace ns::ui
