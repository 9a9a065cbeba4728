#pragma once
// One vehicle's parameters as the tuning views show them: the vehicle's TOC (group, name, type,
// read-only, as the firmware that flies reports it) merged with the one description the
// firmware's parameter table is built from (core/catalog/catalog.hpp: unit, limits, default),
// and the last value the vehicle told us. Parameters the description does not have (service
// parameters, a newer firmware) keep the limits of their wire type and have no default. A write
// is checked here before it goes to the radio.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ns::radio {
class Toc;
}

namespace ns::station {

struct CatalogParam {
    std::string group;
    std::string name;
    uint16_t id = 0;
    uint8_t toc_type = 0;   // the TOC's type byte (flags included)
    std::string type_name;  // "float", "uint8", … (the wire type)
    bool read_only = false;
    bool integer = false;  // integer wire type, or an integer type in the firmware table
    bool in_firmware_table = false;
    std::string unit;  // "" when the table does not know it
    double min = 0.0;
    double max = 0.0;
    std::optional<double> default_value;
    std::optional<double> value;  // last known (read, confirmed write, or the vehicle's push)

    std::string fullName() const { return group + "." + name; }
};

class ParamCatalog {
public:
    ParamCatalog() = default;
    // The vehicle's TOC, described by the description where it has the parameter.
    static ParamCatalog fromToc(const ns::radio::Toc& toc);
    // The description alone (every parameter Float/Uint8/… as it types it, ids in TOC order),
    // for a profile check without a vehicle and for the views before a TOC has arrived.
    static ParamCatalog fromFirmwareTable();

    const std::vector<CatalogParam>& entries() const { return entries_; }
    std::size_t size() const { return entries_.size(); }
    bool empty() const { return entries_.empty(); }
    const CatalogParam* find(std::string_view fullName) const;
    // False if the name is unknown.
    bool setValue(std::string_view fullName, double value);
    std::size_t valuesKnown() const;

    // Why `value` may not be written to `fullName` (unknown, read-only, not an integer, outside
    // the limits); nullopt if it may.
    std::optional<std::string> checkWrite(std::string_view fullName, double value) const;

private:
    void index();
    std::vector<CatalogParam> entries_;
    std::map<std::string, std::size_t, std::less<>> by_name_;
};

// "float", "uint8", …; "?" for an unknown type byte.
const char* paramTypeName(uint8_t tocType);
// Limits of the wire type (floats: ±FLT_MAX).
void paramTypeRange(uint8_t tocType, double& min, double& max);

}  // namespace ns::station
