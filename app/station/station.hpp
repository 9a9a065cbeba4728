#pragma once
// The station engine on its own thread: a QThread with an event loop, a timer ticking the engine
// at its setpoint rate (50 Hz), commands queued to it from any thread, and Qt signals out —
// status after every tick, station events (log lines), connect progress and telemetry batches.
// A GUI holds a Station and never touches the radio; a dead link cannot freeze a window.
//
// Commands return a std::future that is ready once the engine ran the command (a refusal is
// CommandResult{false, why}); parameter writes/reads are ready once the vehicle answered.
// core/ has members named `emit` (the flight state machine), which Qt's `emit` keyword macro
// would break: ns_station and everything linking it build with QT_NO_KEYWORDS (Q_SIGNALS /
// Q_EMIT), and the engine's headers come before any Qt header here anyway.
#include "app/station/station_engine.hpp"

#include <QObject>
#include <QString>
#include <QThread>

#include <atomic>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ns::station {

using TelemetryBatchPtr = std::shared_ptr<const TelemetryHub::Batch>;

class Station : public QObject {
    Q_OBJECT

public:
    // Builds the engine on the caller's thread (so a bad roster or a missing dongle throws
    // here); start() runs it.
    explicit Station(StationConfig config, QObject* parent = nullptr);
    ~Station() override;
    Station(const Station&) = delete;
    Station& operator=(const Station&) = delete;

    void start();
    void stop();  // idempotent; also done by the destructor
    bool running() const { return running_; }

    std::future<CommandResult> connectVehicles(std::vector<std::string> names = {});
    std::future<CommandResult> takeoff(std::vector<std::string> names, float height_m,
                                       std::optional<double> duration_s = std::nullopt);
    std::future<CommandResult> land(std::vector<std::string> names = {});
    std::future<CommandResult> goTo(std::vector<GoToTarget> targets,
                                    std::optional<double> duration_s = std::nullopt);
    std::future<CommandResult> formation(std::vector<std::string> names, FormationSpec spec,
                                         std::optional<double> duration_s = std::nullopt);
    std::future<CommandResult> hover(std::vector<std::string> names = {});
    std::future<CommandResult> emergencyStop(std::vector<std::string> names = {});
    std::future<CommandResult> reboot(std::vector<std::string> names = {});
    std::future<CommandResult> startManual(std::string name);
    std::future<CommandResult> stopManual();
    void setSticks(const ns::Sticks& sticks);  // immediate, any thread
    // StationEngine::uploadTrajectory with its per-vehicle progress and outcome as the signals
    // trajectoryUploadProgress / trajectoryUploadFinished.
    std::future<CommandResult> uploadTrajectory(std::vector<std::string> names = {});
    std::future<CommandResult> startTrajectory(std::vector<std::string> names,
                                               TrajectoryFlightOptions how);
    std::future<ns::radio::ParamResult> setParam(std::string vehicle, std::string param,
                                                 double value);
    std::future<ns::radio::ParamResult> readParam(std::string vehicle, std::string param);

    // Any work on the station thread, with the engine.
    template <class F>
    auto invoke(F f) -> std::future<decltype(f(std::declval<StationEngine&>()))> {
        using R = decltype(f(std::declval<StationEngine&>()));
        auto task = std::make_shared<std::packaged_task<R()>>(
            [this, f = std::move(f)]() mutable { return f(*engine_); });
        std::future<R> fut = task->get_future();
        queue([task] { (*task)(); });
        return fut;
    }

    std::vector<VehicleStatus> status() const { return engine_->status(); }
    // Thread-safe members (status, telemetry hub, mocap input, now()) from any thread.
    StationEngine& engine() { return *engine_; }
    // Before start(): frames of `source` go to the engine (the source is not owned; start it).
    void attachMocap(MocapSource& source) { engine_->attachMocap(source); }
    uint64_t ticks() const { return ticks_; }

Q_SIGNALS:
    void statusUpdated();
    void eventRaised(const QString& vehicle, const QString& text);
    // The same event whole: its kind, time and message id (the console's event log).
    void stationEvent(const ns::station::StationEvent& event);
    void connectProgress(const QString& vehicle, const QString& stage);
    void telemetryBatch(ns::station::TelemetryBatchPtr batch);
    void trajectoryUploadProgress(const QString& vehicle, double fraction);  // 0..1
    void trajectoryUploadFinished(const QString& vehicle, bool ok, const QString& message);

private:
    void queue(std::function<void()> work);
    void onTick();

    std::unique_ptr<StationEngine> engine_;
    QThread thread_;
    QObject* worker_ = nullptr;  // lives on thread_
    std::atomic<bool> running_{false};
    std::atomic<bool> drain_queued_{false};
    std::atomic<uint64_t> ticks_{0};
    std::vector<ConnectStage> last_stage_;
};

}  // namespace ns::station

Q_DECLARE_METATYPE(ns::station::TelemetryBatchPtr)
Q_DECLARE_METATYPE(ns::station::StationEvent)
