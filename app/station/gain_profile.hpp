#pragma once
// Gain profiles: a named set of parameter values in a small YAML file, so a tuning that flies
// well can be kept, shared and applied to other vehicles.
//
//   format: nanoswarm-gain-profile
//   version: 1
//   name: stiff position loop
//   description: free text
//   params:
//     posCtl.kpX: 8
//     attFilt.stiffness: 900
//
// Loading checks every entry against a parameter catalogue (a vehicle's, or the firmware table):
// unknown names, values that are not numbers, non-integers for integer parameters, values outside
// the limits and read-only parameters are reported with their line and left out; the rest loads.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/station/param_catalog.hpp"

namespace ns::station {

struct GainProfile {
    std::string name;
    std::string description;
    std::vector<std::pair<std::string, double>> values;  // "group.name" → value, in file order
};

struct GainProfileIssue {
    std::string param;  // "group.name" (or the key as written)
    int line = 0;       // 1-based; 0 if unknown
    std::string message;
};

struct GainProfileLoad {
    GainProfile profile;                   // the entries that passed
    std::vector<GainProfileIssue> issues;  // the ones that did not
    bool ok() const { return issues.empty(); }
    std::string describeIssues() const;  // one line per issue
};

// The file cannot be read, is not YAML, or is not a gain profile at all (message says which).
class GainProfileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

std::string gainProfileToYaml(const GainProfile& profile);
// Throws GainProfileError when the file cannot be written.
void saveGainProfile(const GainProfile& profile, const std::filesystem::path& path);

GainProfileLoad gainProfileFromYaml(const std::string& text, const ParamCatalog& catalog);
// Throws GainProfileError (see above); bad entries are issues, not exceptions.
GainProfileLoad loadGainProfile(const std::filesystem::path& path, const ParamCatalog& catalog);

}  // namespace ns::station
