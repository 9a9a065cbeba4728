#include "app/ui/plot_docks.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QMessageBox>
#include <QSettings>
#include <QTimer>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/ui/log_config_dialog.hpp"
#include "app/ui/main_window.hpp"
#include "app/ui/plot_variables.hpp"
#include "app/ui/status_view.hpp"
#include "widgets/plot/plot_config.hpp"
#include "widgets/plot/variable_plot.hpp"

namespace ns::ui {
namespace {

constexpr int kRetry_ms = 1000;
const QString kDocksKey = QStringLiteral("plots/docks");
const std::string kPlotsOwner = "plots";

uint16_t periodFor(double rate_hz) {
    return static_cast<uint16_t>(std::clamp(std::lround(1000.0 / rate_hz), 10L, 1000L));
}

}  // namespace

PlotDocks::PlotDocks(MainWindow& window) : QObject(&window), window_(window) {
    apply_timer_ = new QTimer(this);
    apply_timer_->setInterval(kRetry_ms);
    connect(apply_timer_, &QTimer::timeout, this, &PlotDocks::applyTelemetry);
}

QString PlotDocks::vehicleName(int id) const {
    const auto names = window_.station().engine().vehicleNames();
    return id >= 1 && static_cast<std::size_t>(id) <= names.size()
               ? QString::fromStdString(names[static_cast<std::size_t>(id - 1)])
               : QString();
}

ns::widgets::PlotDock* PlotDocks::openPreset(ns::widgets::PlotPreset preset,
                                             const QList<int>& vehicles) {
    return openSpec(
        ns::widgets::plotPreset(preset, vehicles, [this](int id) { return vehicleName(id); }));
}

ns::widgets::PlotDock* PlotDocks::openSpec(const ns::widgets::PlotPanelSpec& given,
                                           const QString& object_name) {
    ns::widgets::PlotPanelSpec spec = given;
    // Legends and titles by the roster's names: the widget id is only the row (index + 1).
    spec.vehicle_names = [this](int id) { return vehicleName(id); };
    auto* dock = new ns::widgets::PlotDock(window_.telemetry(), firmwareUnit, spec, &window_);
    dock->setAttribute(Qt::WA_DeleteOnClose);
    // Stable names: QMainWindow::restoreState() puts each restored dock back by its name.
    if (object_name.startsWith(QLatin1String("plot"))) {
        serial_ = std::max(serial_, object_name.mid(4).toInt());
    }
    dock->setObjectName(object_name.isEmpty() ? QStringLiteral("plot%1").arg(++serial_)
                                              : object_name);
    placeDock(dock);
    connect(dock, &QObject::destroyed, this, &PlotDocks::scheduleTelemetry);
    scheduleTelemetry();
    return dock;
}

ns::widgets::PlotDock* PlotDocks::openVariables(const QStringList& variables,
                                                const QList<int>& vehicles, double rate_hz) {
    ns::widgets::PlotDock* first = nullptr;
    const auto names = [this](int id) { return vehicleName(id); };
    for (const auto& spec :
         ns::widgets::variablePlots(variables, vehicles, firmwareUnit, names, rate_hz)) {
        auto* dock = openSpec(spec);
        first = first != nullptr ? first : dock;
    }
    return first;
}

void PlotDocks::placeDock(ns::widgets::PlotDock* dock) {
    QList<ns::widgets::PlotDock*> open = docks();
    open.removeAll(dock);
    window_.addDockWidget(Qt::BottomDockWidgetArea, dock);
    if (!open.isEmpty()) {
        // Side by side in the bottom row each dock got a slice of the width and its legend was
        // cut to "cf…": tabbed, every plot has the whole row.
        window_.tabifyDockWidget(open.back(), dock);
        QTimer::singleShot(0, dock, [dock] { dock->raise(); });
    }
}

QList<ns::widgets::PlotDock*> PlotDocks::docks() const {
    return window_.findChildren<ns::widgets::PlotDock*>(QString(), Qt::FindDirectChildrenOnly);
}

void PlotDocks::closeAll() {
    for (auto* d : docks()) {
        window_.removeDockWidget(d);
        delete d;
    }
    scheduleTelemetry();
}

std::map<std::string, std::set<std::string>> PlotDocks::wantedVariables() const {
    std::set<std::string> preset;
    for (const auto& v : presetTelemetryVariables()) {
        preset.insert(v);
    }
    std::map<std::string, std::set<std::string>> out;
    for (const auto* d : docks()) {
        const auto& spec = d->panel()->spec();
        if (spec.log_rate_hz <= 0.0) {
            continue;
        }
        for (const auto& t : spec.traces) {
            const std::string v = t.variable.toStdString();
            const QString name = vehicleName(t.vehicle);
            if (!name.isEmpty() && preset.count(v) == 0) {
                out[name.toStdString()].insert(v);
            }
        }
    }
    return out;
}

void PlotDocks::scheduleTelemetry() {
    // After the event that changed the docks (a destroyed dock is still listed during it).
    QTimer::singleShot(0, this, &PlotDocks::applyTelemetry);
}

void PlotDocks::applyTelemetry() {
    const auto wanted = wantedVariables();
    double rate_hz = 0.0;
    for (const auto* d : docks()) {
        rate_hz = std::max(rate_hz, d->panel()->spec().log_rate_hz);
    }
    const uint16_t period_ms = rate_hz > 0.0 ? periodFor(rate_hz) : 0;
    std::set<std::string> vehicles;
    for (const auto& [v, vars] : wanted) {
        vehicles.insert(v);
    }
    for (const auto& [v, vars] : requested_) {
        vehicles.insert(v);
    }
    bool pending = false;
    for (const std::string& v : vehicles) {
        const auto w = wanted.find(v);
        const std::set<std::string> vars = w == wanted.end() ? std::set<std::string>() : w->second;
        const auto r = requested_.find(v);
        if (r != requested_.end() && r->second == vars && requested_period_ms_[v] == period_ms) {
            continue;
        }
        const std::vector<std::string> list(vars.begin(), vars.end());
        auto result = window_.station().invoke([v, list, period_ms](ns::station::StationEngine& e) {
            if (list.empty()) {
                e.stopExtraTelemetry({v}, kPlotsOwner);
                return ns::station::CommandResult{};
            }
            return e.startExtraTelemetry({v}, list, period_ms, {}, kPlotsOwner);
        });
        // The station's thread answers within a tick; a vehicle not connected yet is refused
        // and asked again by the timer.
        const bool ok = result.wait_for(std::chrono::seconds(1)) == std::future_status::ready &&
                        result.get().ok;
        if (ok) {
            requested_[v] = vars;
            requested_period_ms_[v] = period_ms;
            if (vars.empty()) {
                requested_.erase(v);
            }
        } else {
            pending = true;
        }
    }
    if (pending) {
        apply_timer_->start();
    } else {
        apply_timer_->stop();
    }
}

QList<LogTocItem> PlotDocks::logToc(const std::string& vehicle) const {
    auto toc = window_.station().invoke(
        [vehicle](ns::station::StationEngine& e) { return e.logToc(vehicle); });
    QList<LogTocItem> out;
    if (toc.wait_for(std::chrono::seconds(2)) != std::future_status::ready) {
        return out;
    }
    for (const auto& item : toc.get()) {
        out.append({QString::fromStdString(item.name), item.type});
    }
    return out;
}

void PlotDocks::chooseVariables() {
    const std::vector<int> targets = window_.targetIds();
    const auto names = window_.station().engine().vehicleNames();
    QList<LogTocItem> toc;
    for (int id : targets) {
        toc = logToc(vehicleName(id).toStdString());
        if (!toc.isEmpty()) {
            break;
        }
    }
    if (toc.isEmpty()) {
        QMessageBox::information(&window_, tr("Plot log variables"),
                                 tr("No vehicle has sent its log TOC yet: connect one first."));
        return;
    }
    QList<QPair<int, QString>> vehicles;
    for (std::size_t i = 0; i < names.size(); ++i) {
        vehicles.append({vehicleId(i), QString::fromStdString(names[i])});
    }
    QList<int> checked(targets.begin(), targets.end());
    LogConfigDialog dialog(toc, vehicles, checked, &window_);
    if (dialog.exec() != QDialog::Accepted) {
        return;
    }
    const LogConfigChoice c = dialog.choice();
    if (c.variables.isEmpty() || c.vehicles.isEmpty()) {
        return;
    }
    openVariables(c.variables, c.vehicles, c.rate_hz);
}

void PlotDocks::save(QSettings& settings) const {
    QJsonArray list;
    for (const auto* d : docks()) {
        QJsonObject o = ns::widgets::plotPanelSpecToJson(d->panel()->spec());
        o[QStringLiteral("object_name")] = d->objectName();
        list.append(o);
    }
    settings.setValue(kDocksKey,
                      QString::fromUtf8(QJsonDocument(list).toJson(QJsonDocument::Compact)));
}

bool PlotDocks::restore(QSettings& settings) {
    if (!settings.contains(kDocksKey)) {
        return false;
    }
    const QJsonDocument doc =
        QJsonDocument::fromJson(settings.value(kDocksKey).toString().toUtf8());
    if (!doc.isArray()) {
        return false;
    }
    closeAll();
    for (const auto& v : doc.array()) {
        const QJsonObject o = v.toObject();
        if (const auto spec = ns::widgets::plotPanelSpecFromJson(o)) {
            openSpec(*spec, o.value(QStringLiteral("object_name")).toString());
        }
    }
    return true;
}

}  // namespace ns::ui
