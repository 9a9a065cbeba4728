#include "app/station/station_connect.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "app/station/station_internal.hpp"
#include "core/calib/marker_calibration.hpp"
#include "core/crtp/hl_commander.hpp"
#include "core/crtp/setpoint_generic.hpp"
#include "core/math/quaternion.hpp"
#include "radio/uri.hpp"

namespace ns::station {

// --- connect
// --------------------------------------------------------------------------------------

CommandResult ConnectSequence::connect(const std::vector<std::string>& names) {
    std::vector<StationVehicle*> sel;
    if (auto r = ctx_.select(names, sel); !r.ok) {
        return r;
    }
    for (StationVehicle* v : sel) {
        if (v->progress.stage == ConnectStage::Idle || v->progress.stage == ConnectStage::Failed) {
            v->progress = ConnectProgress{};
            v->progress.stage = ConnectStage::Link;
            ctx_.event(v, stationMessage(MessageId::ConnectingTo, {v->spec.uri}));
            advance(*v);
        } else if (needsReconnect(*v)) {
            restart(*v, stationMessage(MessageId::ReconnectingTo, {v->spec.uri}));
        }
    }
    return {};
}

bool ConnectSequence::needsReconnect(const StationVehicle& v) const {
    if (v.link == ns::radio::LinkState::Lost) {
        return true;
    }
    // Connected and ready, but the vehicle says nothing: it rebooted or reset its logging while
    // the link looked fine (station_engine.hpp, report_stale_s).
    const double t = ctx_.seconds();
    const auto age = v.reportAge_s(t);
    return v.progress.ready() && !ctx_.config.status_variables.empty() && age &&
           *age > ctx_.config.report_stale_s;
}

void ConnectSequence::restart(StationVehicle& v, StationMessage why) {
    ctx_.event(&v, std::move(why));
    if (v.is_radio && ctx_.radio) {
        ctx_.radio->scheduler(v.ref.scheduler).reconnect(v.ref.id);
    }
    // What it said before is no guide to what it does after: only new samples count.
    v.fresh_after_s = ctx_.seconds();
    v.progress = ConnectProgress{};
    v.progress.stage = ConnectStage::Link;
    advance(v);
}

namespace {
// cflib's PowerSwitch.reboot_to_fw(): RESET_INIT, then RESET with 1 (boot the firmware), both to
// the nRF (FE) on port 15 channel 3 (crazyflie2-nrf-firmware; radio/air/nrf_radio_peer.hpp).
ns::crtp::Packet bootloaderPacket(std::initializer_list<uint8_t> bytes) {
    ns::crtp::Packet p;
    p.header = 0xFF;
    for (uint8_t b : bytes) {
        p.data[p.size++] = b;
    }
    return p;
}
// Long enough for the two packets to be acked even with a few retries; afterwards the station
// reconnects whatever became of them.
constexpr double kRebootSendTimeout_s = 1.0;
}  // namespace

CommandResult ConnectSequence::reboot(const std::vector<std::string>& names) {
    std::vector<StationVehicle*> sel;
    if (auto r = ctx_.select(names, sel); !r.ok) {
        return r;
    }
    std::vector<StationMessage> problems;
    for (StationVehicle* v : sel) {
        if (!v->is_radio || !ctx_.radio) {
            problems.push_back(stationMessage(MessageId::NotOnRadio, {v->spec.name}));
        } else if (v->link != ns::radio::LinkState::Connected) {
            problems.push_back(stationMessage(MessageId::NoLink, {v->spec.name}));
        } else if (flying(v->pilot.mode) || v->pilot.mode == PilotMode::TakingOff ||
                   v->pilot.mode == PilotMode::Touchdown) {
            problems.push_back(stationMessage(MessageId::LandItFirst, {v->spec.name},
                                              {modeMessage(v->pilot.mode)}));
        }
    }
    if (!problems.empty()) {
        return CommandResult::fail(stationMessage(MessageId::RebootRefused, {}, problems));
    }
    for (StationVehicle* v : sel) {
        ns::radio::Link& link = ctx_.radio->link(v->ref);
        link.send(bootloaderPacket({0xFE, 0xFF}), ns::radio::Priority::High);
        link.send(bootloaderPacket({0xFE, 0xF0, 0x01}), ns::radio::Priority::High);
        v->reboot_sent_s = ctx_.seconds();
        v->pilot = enterMode(v->pilot, PilotMode::Grounded, ctx_.seconds());
        v->streaming = false;
        v->plan = Trajectory();
        ctx_.event(v, stationMessage(MessageId::Rebooting));
    }
    return {};
}

void ConnectSequence::advanceReboot(StationVehicle& v) {
    if (!v.reboot_sent_s) {
        return;
    }
    const bool out = !ctx_.radio->link(v.ref).hasPending();
    if (!out && ctx_.seconds() - *v.reboot_sent_s < kRebootSendTimeout_s) {
        return;
    }
    v.reboot_sent_s.reset();
    // Its clock starts again from zero and its log blocks are gone: a new session.
    v.clock.reset();
    v.latest.clear();
    v.last_vehicle_time_ms = 0;
    restart(v, stationMessage(MessageId::RebootedConnecting));
}

CommandResult ConnectSequence::refreshTocs(const std::string& vehicle) {
    StationVehicle* v = ctx_.find(vehicle);
    if (v == nullptr || !v->params) {
        return CommandResult::fail(stationMessage(MessageId::NoSuchEnabledVehicle, {vehicle}));
    }
    if (v->progress.stage != ConnectStage::Ready && v->progress.stage != ConnectStage::Failed) {
        return CommandResult::fail(stationMessage(MessageId::StillConnecting, {vehicle}));
    }
    v->progress = ConnectProgress{};
    v->progress.stage = ConnectStage::Link;
    advance(*v);
    return {};
}

void ConnectSequence::advance(StationVehicle& v) {
    if (v.progress.stage != ConnectStage::Link) {
        return;
    }
    const ns::radio::LinkState s = v.connection->state();
    // A UDP link is "connecting" until the vehicle first answers: the TOC requests do that.
    const bool up =
        s == ns::radio::LinkState::Connected || (!v.is_radio && s != ns::radio::LinkState::Lost);
    if (up) {
        v.progress.link_up = true;
        startParamToc(v);
    }
}

void ConnectSequence::failConnect(StationVehicle& v, const std::string& why) {
    v.progress.stage = ConnectStage::Failed;
    v.progress.error = why;
    ctx_.event(&v, stationMessage(MessageId::ConnectFailed, {why}));
}

void ConnectSequence::startParamToc(StationVehicle& v) {
    v.progress.stage = ConnectStage::ParamToc;
    StationVehicle* raw = &v;
    const bool started = v.params->fetchToc(
        [this, raw](std::size_t got, std::size_t total) {
            ctx_.post([raw, got, total] {
                raw->progress.param_received = got;
                raw->progress.param_total = total;
            });
        },
        [this, raw](const ns::radio::TocFetcher::Result& r) {
            ctx_.post([this, raw, r] {
                if (raw->progress.stage != ConnectStage::ParamToc) {
                    return;
                }
                if (!r.ok) {
                    failConnect(*raw, "parameter TOC: " + r.error);
                    return;
                }
                raw->progress.param_from_cache = r.from_cache;
                raw->progress.param_total = r.toc ? r.toc->size() : 0;
                raw->progress.param_received = raw->progress.param_total;
                ctx_.event(raw, stationMessage(
                                    r.from_cache ? MessageId::ParamTocCached : MessageId::ParamToc,
                                    {std::to_string(raw->progress.param_total)}));
                configure(*raw);
            });
        });
    if (!started) {
        failConnect(v, "a parameter TOC fetch is already running");
    }
}

std::vector<ConnectSequence::ConfigWrite> ConnectSequence::configWrites(StationVehicle& v) const {
    std::vector<ConfigWrite> writes;
    const auto toc = v.params->toc();
    const auto has = [&](const std::string& n) { return toc && toc->find(n) != nullptr; };
    if (ctx_.config.apply_marker_calibration && v.spec.has_marker_calibration) {
        // The station applies q_bm to the poses: the vehicle must not apply it again.
        for (const char* n : {"calib.qbmRoll", "calib.qbmPitch", "calib.qbmYaw"}) {
            if (has(n)) {
                writes.push_back({n, 0.0, {}});
            }
        }
    }
    if (ctx_.config.write_mass && v.spec.has_mass && has("veh.mass")) {
        writes.push_back({"veh.mass", v.spec.mass_kg, {}});
    }
    // The roster's firmware_params (all < robot_type < robot, resolved by the roster), as
    // Crazyswarm2's server sets them once the parameter TOC is in.
    for (const FirmwareParamSetting& p : v.spec.firmware_params) {
        if (has(p.name)) {
            writes.push_back({p.name, p.value, p.origin});
        } else {
            v.progress.config_problems.push_back(p.name + " (" + p.origin +
                                                 "): not a parameter of this vehicle");
        }
    }
    return writes;
}

void ConnectSequence::configure(StationVehicle& v) {
    v.progress.stage = ConnectStage::Configure;
    v.progress.config_problems.clear();
    const std::vector<ConfigWrite> writes = configWrites(v);
    v.pending_writes = static_cast<int>(writes.size());
    if (writes.empty()) {
        finishConfigure(v);
        return;
    }
    StationVehicle* raw = &v;
    for (const ConfigWrite& w : writes) {
        const ns::radio::ParamClientStatus s =
            v.params->write(w.name, w.value, [this, raw, w](const ns::radio::ParamResult& r) {
                ctx_.post([this, raw, w, r] {
                    if (raw->progress.stage == ConnectStage::Configure) {
                        onConfigWritten(*raw, w,
                                        r.ok() ? std::string() : ns::radio::toString(r.status));
                    }
                });
            });
        if (s != ns::radio::ParamClientStatus::Ok) {
            onConfigWritten(v, w, ns::radio::toString(s));
            if (v.progress.stage != ConnectStage::Configure) {
                return;
            }
        }
    }
}

void ConnectSequence::onConfigWritten(StationVehicle& v, const ConfigWrite& w,
                                      const std::string& error) {
    if (!error.empty() && w.origin.empty()) {
        failConnect(v, "writing " + w.name + ": " + error);
        return;
    }
    if (!error.empty()) {
        v.progress.config_problems.push_back(w.name + " (" + w.origin + "): " + error);
    }
    if (--v.pending_writes == 0) {
        finishConfigure(v);
    }
}

void ConnectSequence::finishConfigure(StationVehicle& v) {
    const std::size_t asked = v.spec.firmware_params.size();
    if (!v.progress.config_problems.empty()) {
        ctx_.event(&v, stationMessage(MessageId::FirmwareParamsNotSet,
                                      {joinNames(v.progress.config_problems)}));
    } else if (asked > 0) {
        ctx_.event(&v, stationMessage(MessageId::FirmwareParamsSet, {std::to_string(asked)}));
    }
    startLogToc(v);
}

void ConnectSequence::startLogToc(StationVehicle& v) {
    v.progress.stage = ConnectStage::LogToc;
    StationVehicle* raw = &v;
    const bool started = v.logs->fetchToc(
        [this, raw](std::size_t got, std::size_t total) {
            ctx_.post([raw, got, total] {
                raw->progress.log_received = got;
                raw->progress.log_total = total;
            });
        },
        [this, raw](const ns::radio::TocFetcher::Result& r) {
            ctx_.post([this, raw, r] {
                if (raw->progress.stage != ConnectStage::LogToc) {
                    return;
                }
                if (!r.ok) {
                    failConnect(*raw, "log TOC: " + r.error);
                    return;
                }
                raw->progress.log_from_cache = r.from_cache;
                raw->progress.log_total = r.toc ? r.toc->size() : 0;
                raw->progress.log_received = raw->progress.log_total;
                ctx_.event(
                    raw, stationMessage(r.from_cache ? MessageId::LogTocCached : MessageId::LogToc,
                                        {std::to_string(raw->progress.log_total)}));
                startLogBlocks(*raw);
            });
        });
    if (!started) {
        failConnect(v, "a log TOC fetch is already running");
    }
}

void ConnectSequence::startLogBlocks(StationVehicle& v) {
    v.progress.stage = ConnectStage::LogBlocks;
    v.progress.blocks_started = 0;
    v.progress.blocks = 0;
    v.log_configs.clear();
    const auto toc = v.logs->toc();
    struct Group {
        std::vector<ns::radio::LogVariable> vars;
        uint16_t period_ms;
    };
    std::vector<Group> groups;
    std::vector<std::string> missing;
    for (const auto& [list, period] :
         {std::make_pair(&ctx_.config.status_variables, ctx_.config.status_period_ms),
          std::make_pair(&ctx_.config.telemetry_variables, ctx_.config.telemetry_period_ms)}) {
        Group g{{}, period};
        for (const std::string& n : *list) {
            if (toc && toc->find(n) != nullptr) {
                g.vars.push_back({n, std::nullopt});
            } else {
                missing.push_back(n);
            }
        }
        if (!g.vars.empty()) {
            groups.push_back(std::move(g));
        }
    }
    if (!missing.empty()) {
        ctx_.event(&v, stationMessage(MessageId::NotInLogToc, {joinNames(missing)}));
    }
    StationVehicle* raw = &v;
    // Reset first (as cflib does): blocks of an earlier session may still exist.
    v.logs->reset([this, raw, groups](const ns::radio::LogResult& r) {
        ctx_.post([this, raw, groups, r] {
            if (raw->progress.stage != ConnectStage::LogBlocks) {
                return;
            }
            if (!r.ok()) {
                failConnect(*raw, "log reset: " + r.detail);
                return;
            }
            if (groups.empty()) {
                raw->progress.stage = ConnectStage::Ready;
                ctx_.event(raw, stationMessage(MessageId::ConnectedNoTelemetry));
                return;
            }
            raw->progress.blocks = groups.size();
            for (const Group& g : groups) {
                auto id = std::make_shared<ns::radio::LogConfigId>(0);
                const ns::radio::LogStatus s = raw->logs->add(
                    g.vars, g.period_ms, *id,
                    [this, raw, id](const ns::radio::LogResult& ar) {
                        ctx_.post([this, raw, id, ar] { startLogBlock(*raw, *id, ar); });
                    },
                    packetsTo(*raw));
                if (s != ns::radio::LogStatus::Ok) {
                    failConnect(*raw, std::string("log block: ") + ns::radio::toString(s));
                    return;
                }
                raw->log_configs.push_back(*id);
            }
        });
    });
}

void ConnectSequence::startLogBlock(StationVehicle& v, ns::radio::LogConfigId id,
                                    const ns::radio::LogResult& added) {
    if (v.progress.stage != ConnectStage::LogBlocks) {
        return;
    }
    if (!added.ok()) {
        failConnect(v, "creating a log block: " + std::string(ns::radio::toString(added.status)) +
                           " " + added.detail);
        return;
    }
    StationVehicle* raw = &v;
    const ns::radio::LogStatus s = v.logs->start(id, [this, raw](const ns::radio::LogResult& sr) {
        ctx_.post([this, raw, sr] {
            if (raw->progress.stage != ConnectStage::LogBlocks) {
                return;
            }
            if (!sr.ok()) {
                failConnect(*raw, "starting a log block: " + sr.detail);
                return;
            }
            if (++raw->progress.blocks_started == raw->progress.blocks) {
                raw->progress.stage = ConnectStage::Ready;
                ctx_.event(raw, stationMessage(MessageId::Connected));
            }
        });
    });
    if (s != ns::radio::LogStatus::Ok) {
        failConnect(v, std::string("starting a log block: ") + ns::radio::toString(s));
    }
}

void ConnectSequence::onLinkUp(StationVehicle& v) {
    if (v.was_connected) {
        ctx_.event(&v, stationMessage(MessageId::LinkBack));
        // Packets queued in the vehicle's radio while the link was down arrive now: only what is
        // sampled from here on tells what the vehicle does.
        v.fresh_after_s = ctx_.seconds();
        v.back_at_s = v.fresh_after_s;
        // The vehicle reset its logging after the silence: start the blocks again.
        if (v.progress.stage == ConnectStage::Ready) {
            startLogBlocks(v);
        }
    }
    v.was_connected = true;
}

ns::radio::LogClient::SampleHandler ConnectSequence::packetsTo(StationVehicle& v) {
    StationVehicle* raw = &v;
    return [this, raw](const ns::radio::LogPacket& p) {
        const Nanos arrived = ctx_.now();
        ctx_.post([this, raw, p, arrived] { onLogPacket(*raw, p, arrived); });
    };
}

void ConnectSequence::onLogPacket(StationVehicle& v, const ns::radio::LogPacket& p, Nanos arrived) {
    // The clock map holds for as long as the vehicle's clock runs on: a link that drops and
    // comes back keeps it; a vehicle that rebooted (its time went back) gets a new one.
    if (v.clock.valid() && p.timestamp_ms + 1000 < v.last_vehicle_time_ms) {
        v.clock.reset();
        v.latest.clear();
        ctx_.event(&v, stationMessage(MessageId::ClockRestarted));
    }
    v.last_vehicle_time_ms = std::max(v.last_vehicle_time_ms, p.timestamp_ms);
    if (!v.clock.valid()) {
        v.last_vehicle_time_ms = p.timestamp_ms;
    }
    TelemetryHub::Batch batch;
    batch.reserve(p.samples.size());
    const double station_s = v.clock.toStation_s(p.timestamp_ms, arrived);
    for (const ns::radio::LogVariableSample& s : p.samples) {
        const double at =
            station_s +
            (static_cast<double>(s.timestamp_ms) - static_cast<double>(p.timestamp_ms)) * 1e-3;
        auto& slot = v.latest[s.name];
        if (at >= slot.station_s) {  // a late packet does not overwrite a newer value
            slot = {s.value, at};
        }
        batch.push_back({v.index, s.name, s.timestamp_ms, at, s.value});
    }
    ctx_.telemetry.publish(batch);
}

}  // namespace ns::station
