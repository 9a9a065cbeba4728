#pragma once
// The one description of the vehicle's parameters and log variables, shared by the flight stack
// (firmware/params.cpp and firmware/telemetry.cpp bind each entry to its storage) and the ground
// station (units, limits, defaults for the tuning views, the recorder and the plots), so the
// station needs no part of the firmware. The tables are generated at build time from
// core/catalog/params.tsv and core/catalog/log_vars.tsv (docs/parameters.md); their order is the
// CRTP TOC order.
#include <cstddef>

#include "catalog/log_catalog_table.hpp"    // kLogVarSpecs, generated
#include "catalog/param_catalog_table.hpp"  // kParamSpecs, generated
#include "core/catalog/spec.hpp"

namespace ns::catalog {

inline constexpr std::size_t kParamSpecCount = sizeof(kParamSpecs) / sizeof(kParamSpecs[0]);
inline constexpr std::size_t kLogVarSpecCount = sizeof(kLogVarSpecs) / sizeof(kLogVarSpecs[0]);

// True if `full_name` is "<group>.<name>". Usable in constant expressions, so the firmware can
// check its storage bindings against the description at compile time.
constexpr bool isFullName(const char* group, const char* name, const char* full_name) {
    for (; *group != '\0'; ++group, ++full_name) {
        if (*group != *full_name) {
            return false;
        }
    }
    if (*full_name != '.') {
        return false;
    }
    ++full_name;
    for (; *name != '\0'; ++name, ++full_name) {
        if (*name != *full_name) {
            return false;
        }
    }
    return *full_name == '\0';
}

// "group.name"; nullptr if the description has no such entry.
const ParamSpec* findParamSpec(const char* full_name);
const LogVarSpec* findLogVarSpec(const char* full_name);

}  // namespace ns::catalog
