#include "app/station/station.hpp"

#include <QMetaObject>
#include <QTimer>

namespace ns::station {

Station::Station(StationConfig config, QObject* parent)
    : QObject(parent), engine_(std::make_unique<StationEngine>(std::move(config))) {
    qRegisterMetaType<TelemetryBatchPtr>("ns::station::TelemetryBatchPtr");
    qRegisterMetaType<StationEvent>("ns::station::StationEvent");
    thread_.setObjectName("station");
    engine_->setEventHandler([this](const StationEvent& e) {
        Q_EMIT eventRaised(QString::fromStdString(e.vehicle), QString::fromStdString(e.text));
        Q_EMIT stationEvent(e);
    });
    engine_->telemetry().subscribe([this](const TelemetryHub::Batch& b) {
        Q_EMIT telemetryBatch(std::make_shared<const TelemetryHub::Batch>(b));
    });
}

Station::~Station() {
    stop();
}

void Station::start() {
    if (running_.exchange(true)) {
        return;
    }
    worker_ = new QObject;
    auto* timer = new QTimer(worker_);  // moves with its parent
    worker_->moveToThread(&thread_);
    timer->setTimerType(Qt::PreciseTimer);
    const int period_ms =
        std::max(1, static_cast<int>(1000.0 / engine_->config().setpoint_rate_hz + 0.5));
    timer->setInterval(period_ms);
    QObject::connect(timer, &QTimer::timeout, worker_, [this] { onTick(); });
    QObject::connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
    engine_->setWakeHandler([this] {
        // Coalesce: one queued drain at a time, however much the radio posts.
        if (!drain_queued_.exchange(true)) {
            QMetaObject::invokeMethod(
                worker_,
                [this] {
                    drain_queued_ = false;
                    engine_->drainPosted();
                },
                Qt::QueuedConnection);
        }
    });
    thread_.start();
    QMetaObject::invokeMethod(
        timer, [timer] { timer->start(); }, Qt::QueuedConnection);
}

void Station::stop() {
    if (!running_.exchange(false)) {
        return;
    }
    engine_->setWakeHandler({});
    thread_.quit();
    thread_.wait();
    worker_ = nullptr;  // deleted by the finished -> deleteLater connection
    // Whatever was posted but not run is run now on this thread: no callback is lost.
    engine_->drainPosted();
}

void Station::queue(std::function<void()> work) {
    if (!running_ || worker_ == nullptr) {
        // Not running: the engine's thread is the caller's.
        work();
        return;
    }
    QMetaObject::invokeMethod(worker_, std::move(work), Qt::QueuedConnection);
}

void Station::onTick() {
    engine_->tick();
    ++ticks_;
    const auto st = engine_->status();
    last_stage_.resize(st.size(), ConnectStage::Idle);
    for (std::size_t i = 0; i < st.size(); ++i) {
        if (st[i].connect.stage != last_stage_[i]) {
            last_stage_[i] = st[i].connect.stage;
            Q_EMIT connectProgress(QString::fromStdString(st[i].name),
                                   QString::fromStdString(st[i].connect.describe()));
        }
    }
    Q_EMIT statusUpdated();
}

std::future<CommandResult> Station::connectVehicles(std::vector<std::string> names) {
    return invoke([names](StationEngine& e) { return e.connect(names); });
}

std::future<CommandResult> Station::takeoff(std::vector<std::string> names, float height_m,
                                            std::optional<double> duration_s) {
    return invoke([=](StationEngine& e) { return e.takeoff(names, height_m, duration_s); });
}

std::future<CommandResult> Station::land(std::vector<std::string> names) {
    return invoke([names](StationEngine& e) { return e.land(names); });
}

std::future<CommandResult> Station::goTo(std::vector<GoToTarget> targets,
                                         std::optional<double> duration_s) {
    return invoke([=](StationEngine& e) { return e.goTo(targets, duration_s); });
}

std::future<CommandResult> Station::formation(std::vector<std::string> names, FormationSpec spec,
                                              std::optional<double> duration_s) {
    return invoke([=](StationEngine& e) { return e.formation(names, spec, duration_s); });
}

std::future<CommandResult> Station::hover(std::vector<std::string> names) {
    return invoke([names](StationEngine& e) { return e.hover(names); });
}

std::future<CommandResult> Station::reboot(std::vector<std::string> names) {
    return invoke([names](StationEngine& e) { return e.reboot(names); });
}

std::future<CommandResult> Station::emergencyStop(std::vector<std::string> names) {
    return invoke([names](StationEngine& e) { return e.emergencyStop(names); });
}

std::future<CommandResult> Station::startManual(std::string name) {
    return invoke([name](StationEngine& e) { return e.startManual(name); });
}

std::future<CommandResult> Station::stopManual() {
    return invoke([](StationEngine& e) { return e.stopManual(); });
}

void Station::setSticks(const ns::Sticks& sticks) {
    engine_->setSticks(sticks);
}

std::future<CommandResult> Station::uploadTrajectory(std::vector<std::string> names) {
    return invoke([this, names](StationEngine& e) {
        return e.uploadTrajectory(
            names,
            [this](const std::string& vehicle, double fraction) {
                Q_EMIT trajectoryUploadProgress(QString::fromStdString(vehicle), fraction);
            },
            [this](const std::string& vehicle, const CommandResult& r) {
                Q_EMIT trajectoryUploadFinished(QString::fromStdString(vehicle), r.ok,
                                                QString::fromStdString(r.message));
            });
    });
}

std::future<CommandResult> Station::startTrajectory(std::vector<std::string> names,
                                                    TrajectoryFlightOptions how) {
    return invoke([=](StationEngine& e) { return e.startTrajectory(names, how); });
}

namespace {

std::future<ns::radio::ParamResult> paramCall(
    Station& s, const std::function<CommandResult(StationEngine&, StationEngine::ParamDone)>& call,
    const std::string& param) {
    auto promise = std::make_shared<std::promise<ns::radio::ParamResult>>();
    std::future<ns::radio::ParamResult> fut = promise->get_future();
    s.invoke([call, promise, param](StationEngine& e) {
        const CommandResult r =
            call(e, [promise](const ns::radio::ParamResult& p) { promise->set_value(p); });
        if (!r.ok) {
            ns::radio::ParamResult p;
            p.status = ns::radio::ParamClientStatus::UnknownName;
            p.name = param;
            promise->set_value(p);
        }
        return 0;
    });
    return fut;
}

}  // namespace

std::future<ns::radio::ParamResult> Station::setParam(std::string vehicle, std::string param,
                                                      double value) {
    return paramCall(
        *this,
        [vehicle, param, value](StationEngine& e, StationEngine::ParamDone done) {
            return e.setParam(vehicle, param, value, std::move(done));
        },
        param);
}

std::future<ns::radio::ParamResult> Station::readParam(std::string vehicle, std::string param) {
    return paramCall(
        *this,
        [vehicle, param](StationEngine& e, StationEngine::ParamDone done) {
            return e.readParam(vehicle, param, std::move(done));
        },
        param);
}

}  // namespace ns::station
