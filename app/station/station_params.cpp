// The engine's parameter side for the tuning views: the catalogue (TOC + firmware table +
// values), read-all, checked writes and the value-update fan-out.
#include <utility>

#include "app/station/station_engine.hpp"
#include "app/station/station_internal.hpp"

namespace ns::station {

std::optional<ParamCatalog> StationEngine::paramCatalog(const std::string& vehicle) {
    Vehicle* v = find(vehicle);
    if (v == nullptr || !v->params) {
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

CommandResult StationEngine::readAllParams(const std::string& vehicle,
                                           std::function<void(std::size_t, std::size_t)> progress,
                                           std::function<void(std::size_t failed)> done) {
    Vehicle* v = find(vehicle);
    if (v == nullptr || !v->params) {
        return CommandResult::fail(vehicle + ": no such (enabled) vehicle");
    }
    // Callbacks arrive on the radio's thread: hop to the engine's.
    const ns::radio::ParamStatus s = v->params->readAll(
        [this, progress](std::size_t got, std::size_t total) {
            if (progress) {
                post([progress, got, total] { progress(got, total); });
            }
        },
        [this, done](std::size_t failed) {
            if (done) {
                post([done, failed] { done(failed); });
            }
        });
    if (s != ns::radio::ParamStatus::Ok) {
        return CommandResult::fail(vehicle + ": reading the parameters: " + ns::radio::toString(s));
    }
    return {};
}

CommandResult StationEngine::writeParam(const std::string& vehicle, const std::string& param,
                                        double value, ParamDone done) {
    const auto catalog = paramCatalog(vehicle);
    if (!catalog) {
        return CommandResult::fail(vehicle + ": no parameter table yet (not connected?)");
    }
    if (const auto why = catalog->checkWrite(param, value)) {
        return CommandResult::fail(vehicle + ": " + *why);
    }
    return setParam(vehicle, param, value, std::move(done));
}

void StationEngine::setParamUpdateHandler(ParamUpdateHandler handler) {
    onParamUpdate_ = std::move(handler);
    for (auto& v : vehicles_) {
        if (!v->params) {
            continue;
        }
        const std::string name = v->spec.name;
        v->params->setUpdateHandler(
            [this, name](const std::string& param, const ns::radio::ParamNumber& value) {
                const double x = value.toDouble();
                post([this, name, param, x] {
                    if (onParamUpdate_) {
                        onParamUpdate_(name, param, x);
                    }
                });
            });
    }
}

}  // namespace ns::station
