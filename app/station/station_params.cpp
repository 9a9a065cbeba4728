// The engine's parameter side for the tuning views: the catalogue (TOC + firmware table +
// values), read-all, checked writes and the value-update fan-out.
#include <utility>

#include "app/station/station_params.hpp"

namespace ns::station {

StationVehicle* StationParamService::withParams(const std::string& vehicle) {
    StationVehicle* v = ctx_.find(vehicle);
    return v != nullptr && v->params ? v : nullptr;
}

CommandResult StationParamService::setParam(const std::string& vehicle, const std::string& param,
                                            double value, StationEngine::ParamDone done) {
    StationVehicle* v = withParams(vehicle);
    if (v == nullptr) {
        return CommandResult::fail(stationMessage(MessageId::NoSuchEnabledVehicle, {vehicle}));
    }
    const ns::radio::ParamClientStatus s =
        v->params->write(param, value, [this, done, vehicle](const ns::radio::ParamResult& r) {
            if (r.ok() && r.value) {
                taps_.param(vehicle, r.name, r.value->toDouble());
            }
            if (done) {
                ctx_.post([done, r] { done(r); });
            }
        });
    if (s != ns::radio::ParamClientStatus::Ok) {
        return CommandResult::fail(
            stationMessage(MessageId::ParamProblem, {vehicle, param, ns::radio::toString(s)}));
    }
    return {};
}

CommandResult StationParamService::readParam(const std::string& vehicle, const std::string& param,
                                             StationEngine::ParamDone done) {
    StationVehicle* v = withParams(vehicle);
    if (v == nullptr) {
        return CommandResult::fail(stationMessage(MessageId::NoSuchEnabledVehicle, {vehicle}));
    }
    const ns::radio::ParamClientStatus s =
        v->params->read(param, [this, done](const ns::radio::ParamResult& r) {
            if (done) {
                ctx_.post([done, r] { done(r); });
            }
        });
    if (s != ns::radio::ParamClientStatus::Ok) {
        return CommandResult::fail(
            stationMessage(MessageId::ParamProblem, {vehicle, param, ns::radio::toString(s)}));
    }
    return {};
}

std::optional<ParamCatalog> StationParamService::paramCatalog(const std::string& vehicle) {
    StationVehicle* v = withParams(vehicle);
    if (v == nullptr) {
        return std::nullopt;
    }
    const auto toc = v->params->toc();
    if (!toc) {
        return std::nullopt;
    }
    ParamCatalog c = ParamCatalog::fromToc(*toc);
    for (const ns::radio::TocEntry& e : toc->entries()) {
        if (const auto value = v->params->value(e.fullName())) {
            c.setValue(e.fullName(), value->toDouble());
        }
    }
    return c;
}

CommandResult StationParamService::readAllParams(
    const std::string& vehicle, std::function<void(std::size_t, std::size_t)> progress,
    std::function<void(std::size_t failed)> done) {
    StationVehicle* v = withParams(vehicle);
    if (v == nullptr) {
        return CommandResult::fail(stationMessage(MessageId::NoSuchEnabledVehicle, {vehicle}));
    }
    // Callbacks arrive on the radio's thread: hop to the engine's.
    const ns::radio::ParamClientStatus s = v->params->readAll(
        [this, progress](std::size_t got, std::size_t total) {
            if (progress) {
                ctx_.post([progress, got, total] { progress(got, total); });
            }
        },
        [this, done](std::size_t failed) {
            if (done) {
                ctx_.post([done, failed] { done(failed); });
            }
        });
    if (s != ns::radio::ParamClientStatus::Ok) {
        return CommandResult::fail(
            stationMessage(MessageId::ReadingParamsFailed, {vehicle, ns::radio::toString(s)}));
    }
    return {};
}

CommandResult StationParamService::writeParam(const std::string& vehicle, const std::string& param,
                                              double value, StationEngine::ParamDone done) {
    const auto catalog = paramCatalog(vehicle);
    if (!catalog) {
        return CommandResult::fail(stationMessage(MessageId::NoParamTable, {vehicle}));
    }
    if (const auto why = catalog->checkWrite(param, value)) {
        return CommandResult::fail(stationMessage(MessageId::VehicleReason, {vehicle},
                                                  {stationMessage(MessageId::Verbatim, {*why})}));
    }
    return setParam(vehicle, param, value, std::move(done));
}

void StationParamService::setParamUpdateHandler(StationEngine::ParamUpdateHandler handler) {
    on_param_update_ = std::move(handler);
    for (auto& v : ctx_.vehicles) {
        if (!v->params) {
            continue;
        }
        const std::string name = v->spec.name;
        v->params->setUpdateHandler(
            [this, name](const std::string& param, const ns::radio::ParamNumber& value) {
                const double x = value.toDouble();
                ctx_.post([this, name, param, x] {
                    if (on_param_update_) {
                        on_param_update_(name, param, x);
                    }
                });
            });
    }
}

}  // namespace ns::station
