#include "app/station/param_catalog.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>

#include "core/catalog/catalog.hpp"
#include "core/crtp/param.hpp"
#include "radio/toc_cache.hpp"

namespace ns::station {

namespace pt = ns::crtp::param_type;

const char* paramTypeName(uint8_t tocType) {
    switch (ns::crtp::paramValueType(tocType)) {
        case pt::kInt8:
            return "int8";
        case pt::kInt16:
            return "int16";
        case pt::kInt32:
            return "int32";
        case pt::kInt64:
            return "int64";
        case pt::kFp16:
            return "fp16";
        case pt::kFloat:
            return "float";
        case pt::kDouble:
            return "double";
        case pt::kUint8:
            return "uint8";
        case pt::kUint16:
            return "uint16";
        case pt::kUint32:
            return "uint32";
        case pt::kUint64:
            return "uint64";
        default:
            return "?";
    }
}

void paramTypeRange(uint8_t tocType, double& min, double& max) {
    switch (ns::crtp::paramValueType(tocType)) {
        case pt::kInt8:
            min = -128.0, max = 127.0;
            return;
        case pt::kInt16:
            min = -32768.0, max = 32767.0;
            return;
        case pt::kInt32:
            min = -2147483648.0, max = 2147483647.0;
            return;
        case pt::kInt64:
            min = -9.2e18, max = 9.2e18;
            return;
        case pt::kUint8:
            min = 0.0, max = 255.0;
            return;
        case pt::kUint16:
            min = 0.0, max = 65535.0;
            return;
        case pt::kUint32:
            min = 0.0, max = 4294967295.0;
            return;
        case pt::kUint64:
            min = 0.0, max = 1.8e19;
            return;
        case pt::kFp16:
            min = -65504.0, max = 65504.0;
            return;
        default:
            min = -static_cast<double>(FLT_MAX), max = static_cast<double>(FLT_MAX);
            return;
    }
}

namespace {

bool integerType(uint8_t tocType) {
    const uint8_t v = ns::crtp::paramValueType(tocType);
    return v != pt::kFloat && v != pt::kFp16 && v != pt::kDouble;
}

// The TOC type byte the firmware's param service gives a described type.
uint8_t wireType(const ns::catalog::ParamSpec& d) {
    uint8_t t = pt::kFloat;
    switch (d.type) {
        case ns::catalog::ValueType::Float:
            t = pt::kFloat;
            break;
        case ns::catalog::ValueType::Uint8:
        case ns::catalog::ValueType::Bool:
            t = pt::kUint8;
            break;
        case ns::catalog::ValueType::Int32:
            t = pt::kInt32;
            break;
    }
    return d.read_only ? static_cast<uint8_t>(t | pt::kReadOnly) : t;
}

void describe(CatalogParam& e, const ns::catalog::ParamSpec* d) {
    e.type_name = paramTypeName(e.toc_type);
    e.integer = integerType(e.toc_type);
    paramTypeRange(e.toc_type, e.min, e.max);
    if (d == nullptr) {
        return;
    }
    e.in_firmware_table = true;
    e.unit = d->unit;
    // The described limits are what the firmware accepts; they can only narrow the wire type's.
    e.min = std::max(e.min, static_cast<double>(d->min));
    e.max = std::min(e.max, static_cast<double>(d->max));
    e.integer = e.integer || d->type != ns::catalog::ValueType::Float;
    e.read_only = e.read_only || d->read_only;
    e.default_value = static_cast<double>(d->default_value);
}

}  // namespace

ParamCatalog ParamCatalog::fromToc(const ns::radio::Toc& toc) {
    ParamCatalog c;
    c.entries_.reserve(toc.size());
    for (const ns::radio::TocEntry& t : toc.entries()) {
        CatalogParam e;
        e.group = t.group;
        e.name = t.name;
        e.id = t.id;
        e.toc_type = t.type;
        e.read_only = ns::crtp::paramReadOnly(t.type);
        describe(e, ns::catalog::findParamSpec(t.fullName().c_str()));
        c.entries_.push_back(std::move(e));
    }
    c.index();
    return c;
}

ParamCatalog ParamCatalog::fromFirmwareTable() {
    ParamCatalog c;
    for (std::size_t i = 0; i < ns::catalog::kParamSpecCount; ++i) {
        const ns::catalog::ParamSpec& d = ns::catalog::kParamSpecs[i];
        CatalogParam e;
        e.group = d.group;
        e.name = d.name;
        e.id = static_cast<uint16_t>(i);
        e.toc_type = wireType(d);
        e.read_only = d.read_only;
        describe(e, &d);
        c.entries_.push_back(std::move(e));
    }
    c.index();
    return c;
}

void ParamCatalog::index() {
    by_name_.clear();
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        by_name_.emplace(entries_[i].fullName(), i);
    }
}

const CatalogParam* ParamCatalog::find(std::string_view fullName) const {
    const auto it = by_name_.find(fullName);
    return it == by_name_.end() ? nullptr : &entries_[it->second];
}

bool ParamCatalog::setValue(std::string_view fullName, double value) {
    const auto it = by_name_.find(fullName);
    if (it == by_name_.end()) {
        return false;
    }
    entries_[it->second].value = value;
    return true;
}

std::size_t ParamCatalog::valuesKnown() const {
    std::size_t n = 0;
    for (const CatalogParam& e : entries_) {
        n += e.value.has_value() ? 1 : 0;
    }
    return n;
}

std::optional<std::string> ParamCatalog::checkWrite(std::string_view fullName, double value) const {
    const CatalogParam* e = find(fullName);
    const std::string name(fullName);
    if (e == nullptr) {
        return name + ": no such parameter";
    }
    if (e->read_only) {
        return name + ": read-only";
    }
    if (!std::isfinite(value)) {
        return name + ": not a number";
    }
    if (e->integer && value != std::floor(value)) {
        return name + ": must be an integer (" + e->type_name + ")";
    }
    if (value < e->min || value > e->max) {
        char buf[160];
        std::snprintf(buf, sizeof buf, ": %g is outside [%g, %g]%s%s", value, e->min, e->max,
                      e->unit.empty() ? "" : " ", e->unit.c_str());
        return name + buf;
    }
    return std::nullopt;
}

}  // namespace ns::station
