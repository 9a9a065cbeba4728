// Gain profiles (app/station/gain_profile.cpp) against the firmware's parameter table: any text
// gives entries and issues, or a GainProfileError; every accepted value is finite and a
// parameter of the table; what was accepted writes back to YAML that loads without issues.
#include <cmath>

#include "app/station/gain_profile.hpp"
#include "app/station/param_catalog.hpp"
#include "fuzz_file_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    static const ns::station::ParamCatalog catalog = ns::station::ParamCatalog::fromFirmwareTable();
    ns::station::GainProfileLoad load;
    try {
        load = ns::station::gainProfileFromYaml(ns::fuzz::text(data, size), catalog);
    } catch (const ns::station::GainProfileError& e) {
        ns::fuzz::require(e.what() != nullptr);
        return 0;
    }
    (void)load.describeIssues();
    for (const auto& [name, value] : load.profile.values) {
        ns::fuzz::require(std::isfinite(value));
        ns::fuzz::require(catalog.find(name) != nullptr);
    }
    const ns::station::GainProfileLoad again =
        ns::station::gainProfileFromYaml(ns::station::gainProfileToYaml(load.profile), catalog);
    ns::fuzz::require(again.ok());
    ns::fuzz::require(again.profile.values.size() == load.profile.values.size());
    return 0;
}
