#pragma once
// Opens a controller plugin (include/nanoswarm/controller_plugin.h) with dlopen and resolves its
// symbols. Every way this can go wrong is a PluginError with one line that says which plugin and
// what: no such file, not loadable, a required symbol missing, the wrong ABI version.
//
// It also keeps a leash on the code it loads (docs/plugins.md, "The leash"): every call into a
// plugin is made inside a PluginCall, and while one is open
//   - a watchdog thread ends the process with a message and exit status 3 if the call has not
//     returned after PluginLimits::watchdog_s,
//   - exit() or quick_exit() from the plugin ends it with a message and exit status 3 (not the
//     plugin's status, which may be 0),
//   - abort() and the fatal signals print which plugin crashed in which call before the process
//     dies of the signal as it would have.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "nanoswarm/controller_plugin.h"

namespace ns::sim {

class PluginError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Time limits for plugin calls, from the environment (docs/plugins.md). Read once per process;
// a value that is not a positive number is a PluginError.
struct PluginLimits {
    double step_budget_s = 0.001;    // NANOSWARM_PLUGIN_STEP_BUDGET_MS: slower steps are counted
    double step_limit_s = 1.0;       // NANOSWARM_PLUGIN_STEP_LIMIT_MS: one slower step fails
    double slow_share_limit = 0.10;  // NANOSWARM_PLUGIN_SLOW_SHARE: more slow steps fail ...
    std::uint64_t slow_share_min_steps = 100;  // ... once this many steps have run
    double watchdog_s = 10.0;  // NANOSWARM_PLUGIN_WATCHDOG_S: a call that long ends it
};
const PluginLimits& pluginLimits();

class PluginLibrary;

// One call into a plugin (RAII): marks it as running for the watchdog and the exit and signal
// handlers, and measures how long it took. Calls do not nest and come from one thread at a time.
class PluginCall {
public:
    // phase: a string literal ("create", "step", ...); tick: 0 outside steps.
    PluginCall(const PluginLibrary& library, const char* phase, std::uint64_t tick = 0);
    ~PluginCall();
    PluginCall(const PluginCall&) = delete;
    PluginCall& operator=(const PluginCall&) = delete;
    // Seconds since the call began.
    double elapsed_s() const;

private:
    std::int64_t start_ns_;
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
    std::string describe() const { return describe_; }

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
    friend class PluginCall;
    void* handle_ = nullptr;
    std::string path_;
    std::string describe_;  // fixed at open: the signal handler reads its c_str()
};

// "plugin:PATH" → PATH; false if text does not start with "plugin:".
bool parsePluginSpec(const std::string& text, std::string& path);

}  // namespace ns::sim
