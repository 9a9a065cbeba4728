// The roster parser (app/station/roster.cpp): any text either parses or throws RosterError (or
// another std::exception with a message); what parses and validates writes back to YAML that
// parses to the same vehicles.
#include "app/station/roster.hpp"
#include "fuzz_file_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    ns::station::Roster roster;
    try {
        roster = ns::station::parseRoster(ns::fuzz::text(data, size), "fuzz");
        ns::station::validateRoster(roster);
    } catch (const std::exception& e) {
        ns::fuzz::require(e.what() != nullptr);
        return 0;
    }
    const ns::station::Roster again =
        ns::station::parseRoster(ns::station::rosterToYaml(roster), "again");
    ns::fuzz::require(again.vehicles.size() == roster.vehicles.size());
    for (std::size_t i = 0; i < roster.vehicles.size(); ++i) {
        ns::fuzz::require(again.vehicles[i].name == roster.vehicles[i].name);
        ns::fuzz::require(again.vehicles[i].uri == roster.vehicles[i].uri);
        ns::fuzz::require(again.vehicles[i].enabled == roster.vehicles[i].enabled);
    }
    return 0;
}
