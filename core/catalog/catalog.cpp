#include "core/catalog/catalog.hpp"

namespace ns::catalog {

const ParamSpec* findParamSpec(const char* full_name) {
    for (const ParamSpec& s : kParamSpecs) {
        if (isFullName(s.group, s.name, full_name)) {
            return &s;
        }
    }
    return nullptr;
}

const LogVarSpec* findLogVarSpec(const char* full_name) {
    for (const LogVarSpec& s : kLogVarSpecs) {
        if (isFullName(s.group, s.name, full_name)) {
            return &s;
        }
    }
    return nullptr;
}

}  // namespace ns::catalog
