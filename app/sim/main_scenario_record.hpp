#pragma once
// `nanoswarm-sim scenario NAME --record FILE`: the scenario's flight into the same flight log as
// the station's (docs/log-format.md), through the same writer (app/recorder). Included
// by the program only: the ns_sim library does not link the recorder, the scenario hands each
// tick to an observer (ScenarioOptions::observer) and this turns it into samples and events.
//
// Time is simulation time. Per tick (1 kHz) it logs:
//   telemetry  every firmware log variable, every `telemetryEvery` ticks (100 Hz)
//   truth      the simulator's ground truth in I_V (truth.x/y/z, vx/vy/vz, q*), same rate
//   mocap      every pose delivered to the vehicle (mocap.x/y/z, qw/qx/qy/qz)
//   setpoint   the streamed setpoint whenever the ground station sends one (100 Hz)
//   events     flight-state changes (mode; takeoff; estop), landing and collision detections
//   params     every firmware parameter at the start and whenever one changes
//
// Nothing recorded is lost, nothing else is overwritten (docs/recorder.md): the log is written
// to a temporary file next to FILE and moved into place at the scenario's first tick (the
// command was valid, the plugin loaded); an existing FILE that is not a flight log is refused
// unless replaceAny (--force); the writer commits every 0.5 s of wall time and whenever 0.4 s of
// simulated time is uncommitted (the simulation waits for it), so a crash mid-run loses at
// most the last 0.5 s of simulated time.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/recorder/log_reader.hpp"
#include "app/recorder/log_writer.hpp"
#include "app/sim/scenario.hpp"
#include "app/sim/scenario_harness.hpp"
#include "core/flight/state_machine.hpp"
#include "firmware/params.hpp"
#include "firmware/telemetry.hpp"

namespace ns::sim {

class ScenarioRecorder {
public:
    // The most simulated time that may be uncommitted (the simulation waits for the disk beyond
    // it): a crash loses at most 0.4 s plus one sample period (10 ms).
    static constexpr double kMaxUncommittedSim_s = 0.4;

    // Throws std::invalid_argument with a one-line reason if `path` may not be replaced (it is
    // not a flight log and !replaceAny, or a folder) or the temporary file cannot be made.
    ScenarioRecorder(const std::string& path, const ScenarioOptions& o, bool replaceAny = false,
                     int telemetryEvery = 10)
        : every_(telemetryEvery > 0 ? telemetryEvery : 1),
          target_(path),
          temp_(path + "." + std::to_string(::getpid()) + ".part") {
        checkTarget(path, replaceAny);
        rec::WriterOptions wo;
        wo.application = "nanoswarm-sim";
        wo.source = "sim";
        wo.max_uncommitted_log_s = kMaxUncommittedSim_s;
        std::string err;
        writer_ = rec::LogWriter::create(temp_, wo, &err);
        if (!writer_) {
            removeTemp();
            throw std::invalid_argument(err);
        }
        writer_->setMeta("scenario", o.name);
        writer_->setMeta("seed", std::to_string(o.seed));
        writer_->setMeta("controller", o.plugin_path.empty() ? fw::controllerName(o.controller)
                                                             : "plugin:" + o.plugin_path);
        std::string sets;
        for (const std::string& a : o.assignments) {
            sets += (sets.empty() ? "" : " ") + a;
        }
        writer_->setMeta("assignments", sets);
        vehicle_ = writer_->addVehicle({"sim", "sim://0", 1});
        using K = rec::ChannelKind;
        for (std::size_t i = 0; i < fw::logVarCount(); ++i) {
            const fw::LogVarDescriptor& d = fw::logVar(i);
            tel_.push_back(ch(rec::telemetryChannelName(std::string(d.group) + "." + d.name),
                              d.unit, K::Telemetry));
        }
        for (const char* n : {"x", "y", "z"}) {
            mocap_.push_back(ch(std::string("mocap.") + n, "m", K::Mocap));
        }
        for (const char* n : {"qw", "qx", "qy", "qz"}) {
            mocap_.push_back(ch(std::string("mocap.") + n, "", K::Mocap));
        }
        const char* spNames[] = {"x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az", "yaw"};
        const char* spUnits[] = {"m",   "m",     "m",     "m/s",   "m/s",
                                 "m/s", "m/s^2", "m/s^2", "m/s^2", "rad"};
        for (int i = 0; i < 10; ++i) {
            sp_.push_back(ch(std::string("setpoint.") + spNames[i], spUnits[i], K::Setpoint));
        }
        const char* trNames[] = {"x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz"};
        const char* trUnits[] = {"m", "m", "m", "m/s", "m/s", "m/s", "", "", "", ""};
        for (int i = 0; i < 10; ++i) {
            truth_.push_back(ch(std::string("truth.") + trNames[i], trUnits[i], K::Truth));
        }
        params_.assign(fw::paramCount(), NAN);
    }

    // A run that never started (a bad --set, a missing plugin) leaves no file and FILE as it was.
    ~ScenarioRecorder() {
        if (!moved_) {
            writer_.reset();
            removeTemp();
        }
    }
    ScenarioRecorder(const ScenarioRecorder&) = delete;
    ScenarioRecorder& operator=(const ScenarioRecorder&) = delete;

    void onTick(const Harness& h) {
        if (!moved_) {
            // The first tick: the scenario has started, the log replaces FILE now.
            std::string err;
            if (!writer_->moveTo(target_, &err)) {
                throw std::runtime_error(err);
            }
            moved_ = true;
        }
        const double t = h.time_s();
        const fw::Vehicle& v = h.vehicle();
        if (h.ticks() % static_cast<std::uint64_t>(every_) == 0) {
            const fw::TelemetryFrame& f = v.telemetry();
            batch_.clear();
            for (std::size_t i = 0; i < tel_.size(); ++i) {
                batch_.push_back({tel_[i], t, *fw::logVarPointer(f, fw::logVar(i))});
            }
            const TruthState s = h.world().truth();
            const double tv[] = {s.position_v_m.x(),   s.position_v_m.y(),
                                 s.position_v_m.z(),   s.velocity_v_m_s.x(),
                                 s.velocity_v_m_s.y(), s.velocity_v_m_s.z(),
                                 s.q_bv.w(),           s.q_bv.x(),
                                 s.q_bv.y(),           s.q_bv.z()};
            for (std::size_t i = 0; i < truth_.size(); ++i) {
                batch_.push_back({truth_[i], t, tv[i]});
            }
            writer_->samples(batch_);
            logParams(t, v.params());
        }
        if (h.posesDelivered() != poses_) {
            poses_ = h.posesDelivered();
            const PoseMeasurement& p = h.lastPose();
            const float pv[] = {p.position_m.x(),  p.position_m.y(),  p.position_m.z(),
                                p.attitude_mv.w(), p.attitude_mv.x(), p.attitude_mv.y(),
                                p.attitude_mv.z()};
            const std::size_t n = p.has_attitude ? 7 : 3;
            for (std::size_t i = 0; i < n; ++i) {
                writer_->sample(mocap_[i], t, pv[i]);
            }
        }
        // The harness sends the streamed setpoint every 10th tick.
        if (h.streamed() && h.ticks() % 10 == 0) {
            const Setpoint& sp = *h.streamed();
            const float sv[] = {sp.position_m.x(),   sp.position_m.y(),   sp.position_m.z(),
                                sp.velocity_m_s.x(), sp.velocity_m_s.y(), sp.velocity_m_s.z(),
                                sp.accel_m_s2.x(),   sp.accel_m_s2.y(),   sp.accel_m_s2.z(),
                                sp.yaw_rad};
            for (std::size_t i = 0; i < sp_.size(); ++i) {
                writer_->sample(sp_[i], t, sv[i]);
            }
        }
        const FlightState st = v.state();
        if (!state_ || *state_ != st) {
            writer_->event(t, vehicle_, "mode", flightStateName(st));
            if (st == FlightState::TakingOff) {
                writer_->event(t, vehicle_, "takeoff", "");
            } else if (st == FlightState::Emergency) {
                writer_->event(t, vehicle_, "estop", "");
            }
            state_ = st;
        }
        for (; landings_ < h.landings().size(); ++landings_) {
            const LandingRecord& l = h.landings()[landings_];
            writer_->event(l.time_s, vehicle_, "landing",
                           l.after_contact ? "landing detected" : "landing detected (no contact)");
        }
        for (; collisions_ < h.collisions().size(); ++collisions_) {
            const CollisionEventRecord& c = h.collisions()[collisions_];
            char text[96];
            std::snprintf(text, sizeof text, "collision detected, direction [%.2f %.2f %.2f]",
                          c.direction.x(), c.direction.y(), c.direction.z());
            writer_->event(c.time_s, vehicle_, "collision", text);
        }
        if (h.poseLostEvents() > pose_lost_) {
            pose_lost_ = h.poseLostEvents();
            writer_->event(t, vehicle_, "note", "pose lost");
        }
    }

    // Stores the result line in the meta table and closes the file. Throws std::runtime_error if
    // the writer failed on the way (disk full, ...): what was committed stays readable.
    void finish(const ScenarioResult& r) {
        writer_->setMeta("result_json", r.json);
        writer_->close(r.metrics.duration_s);
        if (!writer_->ok()) {
            throw std::runtime_error(writer_->error());
        }
    }

private:
    static void checkTarget(const std::string& path, bool replaceAny) {
        std::error_code ec;
        const auto st = std::filesystem::symlink_status(path, ec);
        if (!std::filesystem::exists(st)) {
            return;
        }
        if (std::filesystem::is_directory(std::filesystem::status(path, ec))) {
            throw std::invalid_argument("cannot create flight log '" + path + "': is a directory");
        }
        if (!replaceAny && !rec::isFlightLog(path)) {
            throw std::invalid_argument("--record: '" + path +
                                        "' exists and is not a flight log; not replacing it "
                                        "(--force replaces it)");
        }
    }
    void removeTemp() const {
        std::error_code ec;
        for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
            std::filesystem::remove(temp_ + suffix, ec);
        }
    }
    int ch(const std::string& name, const char* unit, rec::ChannelKind kind) {
        return writer_->channel(vehicle_, name, unit, kind);
    }
    void logParams(double t, const fw::FlightParams& p) {
        for (std::size_t i = 0; i < params_.size(); ++i) {
            const fw::ParamDescriptor& d = fw::paramAt(i);
            const float value = fw::getParam(p, d);
            if (!(value == params_[i])) {
                params_[i] = value;
                writer_->param(t, vehicle_, std::string(d.group) + "." + d.name, value);
            }
        }
    }

    int every_;
    std::string target_, temp_;
    bool moved_ = false;
    std::unique_ptr<rec::LogWriter> writer_;
    int vehicle_ = 0;
    std::vector<int> tel_, mocap_, sp_, truth_;
    std::vector<rec::LogWriter::Sample> batch_;
    std::vector<float> params_;
    std::uint64_t poses_ = 0;
    std::optional<FlightState> state_;
    std::size_t landings_ = 0, collisions_ = 0;
    int pose_lost_ = 0;
};

}  // namespace ns::sim
