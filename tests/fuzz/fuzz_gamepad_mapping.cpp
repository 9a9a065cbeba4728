// Gamepad mapping files (app/station/gamepad/action_mapping.cpp): any text gives a mapping or
// an error message; a mapping that loads writes back to YAML that loads to the same mapping.
#include "app/station/gamepad/action_mapping.hpp"
#include "fuzz_file_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    std::string error;
    const auto mapping = ns::station::ActionMapping::fromYaml(ns::fuzz::text(data, size), &error);
    if (!mapping) {
        ns::fuzz::require(!error.empty());
        return 0;
    }
    (void)mapping->validate();
    (void)mapping->conflicts();
    std::string again_error;
    const auto again = ns::station::ActionMapping::fromYaml(mapping->toYaml(), &again_error);
    ns::fuzz::require(again.has_value());
    ns::fuzz::require(*again == *mapping);
    return 0;
}
