#pragma once
// Opens a controller plugin (include/nanoswarm/controller_plugin.h) with dlopen and resolves its
// symbols. Every way this can go wrong is a PluginError with one line that says which plugin and
// what: no such file, not loadable, a required symbol missing, the wrong ABI version.
#include <memory>
#include <stdexcept>
#include <string>

#include "nanoswarm/controller_plugin.h"

namespace ns::sitl {

class PluginError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class PluginLibrary {
public:
    // A path without a '/' is taken relative to the working directory (not searched for like a
    // system library). Throws PluginError.
    static std::shared_ptr<const PluginLibrary> open(const std::string& path);
    ~PluginLibrary();
    PluginLibrary(const PluginLibrary&) = delete;
    PluginLibrary& operator=(const PluginLibrary&) = delete;

    const std::string& path() const { return path_; }
    // "plugin 'PATH'": how messages name it.
    std::string describe() const { return "plugin '" + path_ + "'"; }

    // Required.
    ns_plugin_create_fn create = nullptr;
    ns_plugin_step_fn step = nullptr;
    ns_plugin_destroy_fn destroy = nullptr;
    // Optional (nullptr when not exported; the telemetry trio is all or nothing).
    ns_plugin_last_error_fn last_error = nullptr;
    ns_plugin_telemetry_count_fn telemetry_count = nullptr;
    ns_plugin_telemetry_name_fn telemetry_name = nullptr;
    ns_plugin_telemetry_values_fn telemetry_values = nullptr;

private:
    PluginLibrary() = default;
    void* handle_ = nullptr;
    std::string path_;
};

// "plugin:PATH" → PATH; false if text does not start with "plugin:".
bool parsePluginSpec(const std::string& text, std::string& path);

}  // namespace ns::sitl
