#include "app/ui/tuning_dock.hpp"

#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QMetaObject>
#include <QStringList>
#include <QTabWidget>

#include <cmath>
#include <memory>

#include "app/station/gain_profile.hpp"
#include "app/ui/engine_messages.hpp"
#include "app/ui/main_window.hpp"

namespace ns::ui {

namespace {

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

ns::widgets::StepScores toScores(const ns::station::StepMetrics& m) {
    ns::widgets::StepScores s;
    s.valid = m.valid;
    s.error = q(m.error);
    s.rise_time_s = m.rise_time_s;
    s.overshoot_pct = m.overshoot_pct;
    s.settling_time_s = m.settling_time_s;
    s.settle_band_m = m.settle_band_m;
    s.rmse_m = m.rmse_m;
    return s;
}

}  // namespace

TuningController::TuningController(ns::station::Station& station, Selection selection,
                                   QObject* parent)
    : QObject(parent),
      station_(station),
      selection_(std::move(selection)),
      browser_(new ns::widgets::ParamBrowser),
      tabs_(new QTabWidget),
      panel_(new ns::widgets::TuningPanel),
      step_(new ns::widgets::StepTestPage) {
    guard_->target = this;
    const auto g = guard_;
    tabs_->addTab(panel_, tr("Gains"));
    tabs_->addTab(step_, tr("Step test"));

    connect(browser_, &ns::widgets::ParamBrowser::writeRequested, this, &TuningController::write);
    connect(browser_, &ns::widgets::ParamBrowser::readAllRequested, this,
            &TuningController::readAll);
    connect(panel_, &ns::widgets::TuningPanel::applyRequested, this, &TuningController::applyGains);
    connect(panel_, &ns::widgets::TuningPanel::saveProfileRequested, this,
            &TuningController::saveProfile);
    connect(panel_, &ns::widgets::TuningPanel::loadProfileRequested, this,
            &TuningController::loadProfile);
    connect(step_, &ns::widgets::StepTestPage::runRequested, this, &TuningController::runStep);
    connect(step_, &ns::widgets::StepTestPage::cancelRequested, this, [this, g] {
        station_.invoke([](ns::station::StationEngine& e) { return e.cancelStepTest(); });
    });
    // A vehicle that finished connecting has its TOC now.
    connect(&station_, &ns::station::Station::connectProgress, this,
            [this, g](const QString& vehicle, const QString&) {
                if (vehicle == vehicle_ && !catalogue_) {
                    reload();
                }
            });
    station_.invoke([this, g](ns::station::StationEngine& e) {
        e.setParamUpdateHandler(
            [this, g](const std::string& vehicle, const std::string& param, double value) {
                const QString v = q(vehicle), p = q(param);
                postTo(g, [this, g, v, p, value] { onParamUpdate(v, p, value); });
            });
        return 0;
    });
    onSelectionChanged();
}

TuningController::~TuningController() {
    std::lock_guard lock(guard_->mutex);
    guard_->target = nullptr;
}

void TuningController::postTo(const std::shared_ptr<GuiGuard>& g, std::function<void()> f) {
    // Under the lock: a controller being destroyed waits, and its posted calls die with it.
    std::lock_guard lock(g->mutex);
    if (g->target != nullptr) {
        QMetaObject::invokeMethod(g->target, std::move(f), Qt::QueuedConnection);
    }
}

std::vector<ns::widgets::TuningParam> TuningController::toTuningParams(
    const ns::station::ParamCatalog& c) {
    std::vector<ns::widgets::TuningParam> out;
    out.reserve(c.size());
    for (const ns::station::CatalogParam& e : c.entries()) {
        ns::widgets::TuningParam p;
        p.group = q(e.group);
        p.name = q(e.name);
        p.type = q(e.type_name);
        p.unit = q(e.unit);
        p.read_only = e.read_only;
        p.integer = e.integer;
        p.min = e.min;
        p.max = e.max;
        p.value = e.value;
        p.default_value = e.default_value;
        out.push_back(p);
    }
    return out;
}

void TuningController::markRosterSettings(std::vector<ns::widgets::TuningParam>& params,
                                          const QString& vehicle) const {
    const ns::station::VehicleSpec* spec =
        station_.engine().config().roster.find(vehicle.toStdString());
    if (spec == nullptr) {
        return;
    }
    for (ns::widgets::TuningParam& p : params) {
        if (const auto* s = spec->firmwareParam(p.fullName().toStdString())) {
            p.roster_value = s->value;
            p.roster_origin = q(s->origin);
        }
    }
}

ns::widgets::StepTestView TuningController::toView(const ns::station::StepTestResult& r) {
    ns::widgets::StepTestView v;
    v.vehicle = q(r.request.vehicle);
    v.axis = QString::fromLatin1(ns::station::toString(r.request.axis));
    v.amplitude_m = r.request.amplitude_m;
    v.error = q(r.error);
    v.out = toScores(r.out);
    v.back = toScores(r.back);
    for (const auto& s : r.position) {
        v.position.emplace_back(s.t_s, s.value_m);
    }
    for (const auto& s : r.setpoint) {
        v.setpoint.emplace_back(s.t_s, s.value_m);
    }
    return v;
}

void TuningController::onSelectionChanged() {
    const std::vector<std::string> sel = selection_ ? selection_() : std::vector<std::string>{};
    const QString v = sel.empty() ? QString() : q(sel.front());
    if (v == vehicle_ && catalogue_) {
        return;
    }
    vehicle_ = v;
    catalogue_.reset();
    browser_->setVehicle(v);
    panel_->setVehicle(v);
    step_->setVehicle(v);
    browser_->setParams({});
    panel_->setParams({});
    reload();
}

void TuningController::reload() {
    const auto g = guard_;
    if (vehicle_.isEmpty()) {
        return;
    }
    const std::string name = vehicle_.toStdString();
    station_.invoke([this, g, name](ns::station::StationEngine& e) {
        auto c = e.paramCatalog(name);
        postTo(g, [this, g, name, c = std::move(c)] { showCatalogue(q(name), c); });
        return 0;
    });
}

void TuningController::showCatalogue(const QString& vehicle,
                                     const std::optional<ns::station::ParamCatalog>& c) {
    if (vehicle != vehicle_) {
        return;  // the selection moved on meanwhile
    }
    if (!c) {
        browser_->setStatusText(tr("%1: no parameter table yet (connect it first)").arg(vehicle));
        return;
    }
    catalogue_ = c;
    auto params = toTuningParams(*c);
    markRosterSettings(params, vehicle);
    browser_->setParams(params);
    panel_->setParams(params);
    browser_->setStatusText(
        tr("%1: %2 parameters, %3 values known").arg(vehicle).arg(c->size()).arg(c->valuesKnown()));
    Q_EMIT catalogueLoaded(vehicle, static_cast<int>(c->size()));
    if (c->valuesKnown() == 0) {
        readAll();
    }
}

void TuningController::readAll() {
    const auto g = guard_;
    if (vehicle_.isEmpty()) {
        return;
    }
    const std::string name = vehicle_.toStdString();
    station_.invoke([this, g, name](ns::station::StationEngine& e) {
        const auto r = e.readAllParams(
            name,
            [this, g, name](std::size_t got, std::size_t total) {
                if (got % 20 == 0 || got == total) {
                    postTo(g, [this, g, name, got, total] {
                        if (q(name) == vehicle_) {
                            browser_->setStatusText(tr("%1: reading parameters %2/%3")
                                                        .arg(q(name))
                                                        .arg(got)
                                                        .arg(total));
                        }
                    });
                }
            },
            [this, g, name](std::size_t failed) {
                postTo(g, [this, g, name, failed] {
                    if (q(name) != vehicle_) {
                        return;
                    }
                    if (failed > 0) {
                        browser_->setStatusText(
                            tr("%1: %2 parameter(s) could not be read").arg(q(name)).arg(failed));
                    }
                    reload();
                });
            });
        if (!r.ok) {
            postTo(g, [this, g, m = engineText(r)] { browser_->setStatusText(m); });
        }
        return 0;
    });
}

void TuningController::onParamUpdate(const QString& vehicle, const QString& name, double value) {
    if (vehicle != vehicle_) {
        return;
    }
    if (catalogue_) {
        catalogue_->setValue(name.toStdString(), value);
    }
    browser_->updateValue(name, value);
    panel_->updateValue(name, value);
}

void TuningController::write(const QString& name, double value) {
    const auto g = guard_;
    if (vehicle_.isEmpty()) {
        return;
    }
    const std::string v = vehicle_.toStdString(), n = name.toStdString();
    station_.invoke([this, g, v, n, value](ns::station::StationEngine& e) {
        const auto r = e.writeParam(v, n, value, [this, g, v, n](const ns::radio::ParamResult& p) {
            postTo(g, [this, g, v, n, p] {
                if (q(v) != vehicle_) {
                    return;
                }
                if (p.ok() && p.value) {
                    onParamUpdate(q(v), q(n), p.value->toDouble());
                    browser_->setStatusText(tr("%1: %2 = %3 (confirmed)")
                                                .arg(q(v), q(n))
                                                .arg(p.value->toDouble(), 0, 'g', 7));
                } else {
                    browser_->writeFailed(q(n),
                                          tr("%1: %2: write failed (%3)")
                                              .arg(q(v), q(n), q(ns::radio::toString(p.status))));
                }
            });
        });
        if (!r.ok) {
            postTo(g, [this, g, n, m = engineText(r)] { browser_->writeFailed(q(n), m); });
        }
        return 0;
    });
}

void TuningController::applyGains(ns::widgets::ApplyTarget target,
                                  const std::vector<ns::widgets::ParamValue>& values) {
    const auto g = guard_;
    std::vector<std::string> vehicles;
    switch (target) {
        case ns::widgets::ApplyTarget::Vehicle:
            if (!vehicle_.isEmpty()) {
                vehicles.push_back(vehicle_.toStdString());
            }
            break;
        case ns::widgets::ApplyTarget::Selection:
            vehicles = selection_ ? selection_() : std::vector<std::string>{};
            break;
        case ns::widgets::ApplyTarget::All:
            vehicles = station_.engine().vehicleNames();
            break;
    }
    if (vehicles.empty() || values.empty()) {
        panel_->setStatusText(tr("No vehicle to apply the gains to."));
        return;
    }
    std::vector<std::pair<std::string, double>> writes;
    for (const auto& v : values) {
        writes.emplace_back(v.name.toStdString(), v.value);
    }
    // One tally for the whole apply; the panel reports when every reply is in.
    struct Tally {
        std::size_t expected = 0, ok = 0, failed = 0;
        QStringList problems;
    };
    auto tally = std::make_shared<Tally>();
    tally->expected = vehicles.size() * writes.size();
    const auto report = [this, g, tally] {
        if (tally->ok + tally->failed < tally->expected) {
            return;
        }
        if (tally->failed == 0) {
            panel_->setStatusText(tr("Applied: %1 write(s) confirmed.").arg(tally->ok));
        } else {
            panel_->setStatusText(tr("%1 of %2 write(s) failed: %3")
                                      .arg(tally->failed)
                                      .arg(tally->expected)
                                      .arg(tally->problems.join(QStringLiteral("; "))));
        }
    };
    station_.invoke([this, g, vehicles, writes, tally, report](ns::station::StationEngine& e) {
        for (const std::string& v : vehicles) {
            for (const auto& [n, x] : writes) {
                const std::string name = n;
                const auto r = e.writeParam(
                    v, name, x, [this, g, v, name, tally, report](const ns::radio::ParamResult& p) {
                        postTo(g, [this, g, v, name, p, tally, report] {
                            if (p.ok()) {
                                ++tally->ok;
                            } else {
                                ++tally->failed;
                                tally->problems
                                    << tr("%1: %2: %3")
                                           .arg(q(v), q(name), q(ns::radio::toString(p.status)));
                            }
                            report();
                        });
                    });
                if (!r.ok) {
                    postTo(g, [g, tally, report, m = engineText(r)] {
                        ++tally->failed;
                        tally->problems << m;
                        report();
                    });
                }
            }
        }
        return 0;
    });
}

void TuningController::saveProfile(const std::vector<ns::widgets::ParamValue>& values) {
    const QString path = QFileDialog::getSaveFileName(panel_, tr("Save gain profile"), QString(),
                                                      tr("Gain profiles (*.yaml *.yml)"));
    if (path.isEmpty()) {
        return;
    }
    ns::station::GainProfile p;
    p.name = QFileInfo(path).completeBaseName().toStdString();
    p.description = vehicle_.isEmpty() ? std::string() : "from " + vehicle_.toStdString();
    for (const auto& v : values) {
        p.values.emplace_back(v.name.toStdString(), v.value);
    }
    try {
        ns::station::saveGainProfile(p, path.toStdString());
        panel_->setStatusText(tr("Saved %1 gain(s) to %2").arg(values.size()).arg(path));
    } catch (const ns::station::GainProfileError& e) {
        QMessageBox::warning(panel_, tr("Save gain profile"), q(e.what()));
    }
}

void TuningController::loadProfile() {
    const QString path = QFileDialog::getOpenFileName(panel_, tr("Load gain profile"), QString(),
                                                      tr("Gain profiles (*.yaml *.yml)"));
    if (path.isEmpty()) {
        return;
    }
    const ns::station::ParamCatalog table =
        catalogue_ ? *catalogue_ : ns::station::ParamCatalog::fromFirmwareTable();
    try {
        const ns::station::GainProfileLoad l =
            ns::station::loadGainProfile(path.toStdString(), table);
        std::vector<ns::widgets::ParamValue> values;
        for (const auto& [n, v] : l.profile.values) {
            values.push_back({q(n), v});
        }
        const auto shown = panel_->setEditorValues(values);
        panel_->setStatusText(tr("Loaded %1 of %2 value(s) into the editors; Apply writes them.")
                                  .arg(shown.size())
                                  .arg(l.profile.values.size() + l.issues.size()));
        if (!l.ok()) {
            QMessageBox::warning(panel_, tr("Load gain profile"),
                                 tr("Some entries were left out:\n%1").arg(q(l.describeIssues())));
        }
    } catch (const ns::station::GainProfileError& e) {
        QMessageBox::warning(panel_, tr("Load gain profile"), q(e.what()));
    }
}

void TuningController::runStep(const QString& axis, double amplitude_m, double hold_s) {
    const auto g = guard_;
    if (vehicle_.isEmpty()) {
        return;
    }
    ns::station::StepTestRequest r;
    r.vehicle = vehicle_.toStdString();
    r.axis = axis == QStringLiteral("y")   ? ns::station::StepAxis::Y
             : axis == QStringLiteral("z") ? ns::station::StepAxis::Z
                                           : ns::station::StepAxis::X;
    r.amplitude_m = amplitude_m;
    r.hold_s = hold_s;
    step_->setRunning(true);
    station_.invoke([this, g, r](ns::station::StationEngine& e) {
        const auto c = e.stepTest(r, [this, g](const ns::station::StepTestResult& res) {
            postTo(g, [this, g, v = toView(res)] {
                step_->setResult(v);
                Q_EMIT stepTestFinished(v.vehicle);
            });
        });
        if (!c.ok) {
            postTo(g, [this, g, r, m = q(c.message)] {
                ns::station::StepTestResult res;
                res.request = r;
                res.error = m.toStdString();
                res.out.error = res.back.error = "refused";
                step_->setResult(toView(res));
                Q_EMIT stepTestFinished(q(r.vehicle));
            });
        }
        return 0;
    });
}

void installTuning(MainWindow& window) {
    auto* c = new TuningController(
        window.station(), [&window] { return window.selectedVehicleNames(); }, &window);
    auto* params = new QDockWidget(QObject::tr("Parameters"), &window);
    params->setObjectName(QStringLiteral("ParametersDock"));
    params->setWidget(c->browser());
    auto* tuning = new QDockWidget(QObject::tr("Tuning"), &window);
    tuning->setObjectName(QStringLiteral("TuningDock"));
    tuning->setWidget(c->tuningTabs());
    window.addDock(params, Qt::RightDockWidgetArea);
    window.addDock(tuning, Qt::RightDockWidgetArea);
    QObject::connect(&window, &MainWindow::selectionChanged, c,
                     &TuningController::onSelectionChanged);
}

}  // namespace ns::ui
