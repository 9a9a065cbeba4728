#include "app/station/station_context.hpp"

#include <set>

namespace ns::station {

StationVehicle* StationContext::find(const std::string& name) const {
    for (const auto& v : vehicles) {
        if (v->spec.name == name) {
            return v.get();
        }
    }
    return nullptr;
}

CommandResult StationContext::select(const std::vector<std::string>& names,
                                     std::vector<StationVehicle*>& out) const {
    out.clear();
    if (names.empty()) {
        for (const auto& v : vehicles) {
            if (v->spec.enabled) {
                out.push_back(v.get());
            }
        }
        if (out.empty()) {
            return CommandResult::fail(stationMessage(MessageId::NoEnabledVehicle));
        }
        return {};
    }
    std::set<std::string> seen;
    for (const std::string& n : names) {
        StationVehicle* v = find(n);
        if (v == nullptr) {
            return CommandResult::fail(stationMessage(MessageId::NoSuchVehicle, {n}));
        }
        if (!v->spec.enabled) {
            return CommandResult::fail(stationMessage(MessageId::VehicleDisabled, {n}));
        }
        if (seen.insert(n).second) {
            out.push_back(v);
        }
    }
    return {};
}

std::optional<ns::Vec3> StationContext::mocapPosition(const StationVehicle& v) const {
    const auto b = tracker.body(v.spec.mocap_id, now());
    if (!b || b->lost) {
        return std::nullopt;
    }
    return b->pose.position_m;
}

void StationContext::sendRequest(StationVehicle& v, const ns::crtp::Packet& p) const {
    if (v.is_radio) {
        radio->scheduler(v.ref.scheduler).sendRequest(v.ref.id, p, ns::radio::Priority::High);
    } else {
        v.connection->send(p, ns::radio::Priority::High);
    }
}

}  // namespace ns::station
