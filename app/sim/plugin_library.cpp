#include "app/sim/plugin_library.hpp"

#include <dlfcn.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <mutex>
#include <thread>

namespace ns::sim {
namespace {

void* symbol(void* handle, const char* name) {
    dlerror();
    return dlsym(handle, name);
}

// dlsym hands out void*; POSIX guarantees it converts to a function pointer.
template <typename Fn>
Fn function(void* handle, const char* name) {
    return reinterpret_cast<Fn>(symbol(handle, name));
}

std::string oneLine(std::string s) {
    for (char& c : s) {
        if (c == '\n' || c == '\r') {
            c = ' ';
        }
    }
    return s;
}

// ---- the leash: what the watchdog and the exit and signal handlers know about the open call.
// Plain atomics of pointers and integers, so a signal handler may read them.
struct ActiveCall {
    std::atomic<const char*> who{nullptr};  // PluginLibrary::describe_ while a call is open
    std::atomic<const char*> phase{nullptr};
    std::atomic<std::uint64_t> tick{0};
    std::atomic<std::int64_t> start_ns{0};
};
ActiveCall g_call;

constexpr int kPluginFailedStatus = 3;  // as for a plugin that fails in flight
constexpr int kFatalSignals[] = {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL};
struct sigaction g_previous[sizeof kFatalSignals / sizeof kFatalSignals[0]];

std::int64_t nowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// Async-signal-safe output (write(2) only).
void say(const char* s) {
    std::size_t n = std::strlen(s);
    while (n > 0) {
        const ssize_t w = ::write(STDERR_FILENO, s, n);
        if (w <= 0) {
            return;
        }
        s += w;
        n -= static_cast<std::size_t>(w);
    }
}

void sayNumber(std::uint64_t v) {
    char buf[24];
    char* p = buf + sizeof buf;
    *--p = '\0';
    do {
        *--p = static_cast<char>('0' + v % 10);
        v /= 10;
    } while (v != 0);
    say(p);
}

// "plugin 'X' <what> during step at tick N" (or "during create").
void sayCall(const char* who, std::initializer_list<const char*> what) {
    say("nanoswarm-sim: ");
    say(who);
    for (const char* w : what) {
        say(w);
    }
    say(" during ");
    const char* phase = g_call.phase.load();
    say(phase ? phase : "a call");
    const std::uint64_t tick = g_call.tick.load();
    if (tick != 0) {
        say(" at tick ");
        sayNumber(tick);
    }
}

// exit() or quick_exit() while a plugin call is open: the plugin ended the process. Its status
// (often 0) must not pass for a finished run.
void onExit() {
    const char* who = g_call.who.load();
    if (!who) {
        return;
    }
    sayCall(who, {" ended the process (exit or quick_exit)"});
    say("; the run did not finish (exit status 3, docs/plugins.md)\n");
    ::_exit(kPluginFailedStatus);
}

const char* signalName(int sig) {
    switch (sig) {
        case SIGABRT:
            return "SIGABRT, abort()";
        case SIGSEGV:
            return "SIGSEGV";
        case SIGBUS:
            return "SIGBUS";
        case SIGFPE:
            return "SIGFPE";
        case SIGILL:
            return "SIGILL";
        default:
            return "a fatal signal";
    }
}

// A fatal signal: name the plugin if one is running, then die of the signal as before (the
// previous action is restored; the signal raised here is delivered when the handler returns).
void onFatalSignal(int sig) {
    if (const char* who = g_call.who.load()) {
        sayCall(who, {" crashed (", signalName(sig), ")"});
        say("\n");
    }
    for (std::size_t i = 0; i < sizeof kFatalSignals / sizeof kFatalSignals[0]; ++i) {
        if (kFatalSignals[i] == sig) {
            ::sigaction(sig, &g_previous[i], nullptr);
        }
    }
    ::raise(sig);
}

// Ends the process when one call has been open for longer than the watchdog limit: a step that
// never returns must not hang a scenario, a comparison or a test run forever.
[[noreturn]] void watchdogLoop(double limit_s) {
    const auto limit_ns = static_cast<std::int64_t>(limit_s * 1e9);
    const auto period = std::chrono::milliseconds(
        std::clamp<long>(static_cast<long>(limit_s * 1e3 / 20.0), 1, 100));
    for (;;) {
        std::this_thread::sleep_for(period);
        const char* who = g_call.who.load();
        const std::int64_t start = g_call.start_ns.load();
        if (!who || nowNs() - start < limit_ns) {
            continue;
        }
        char after[96];
        std::snprintf(after, sizeof after, " has not returned after %.1f s", limit_s);
        sayCall(who, {after});
        say("; stopping the simulator (exit status 3, NANOSWARM_PLUGIN_WATCHDOG_S, "
            "docs/plugins.md)\n");
        ::_exit(kPluginFailedStatus);
    }
}

void installLeash() {
    static std::once_flag once;
    std::call_once(once, [] {
        std::atexit(onExit);
        std::at_quick_exit(onExit);
        for (std::size_t i = 0; i < sizeof kFatalSignals / sizeof kFatalSignals[0]; ++i) {
            struct sigaction sa {};
            sa.sa_handler = onFatalSignal;
            sigemptyset(&sa.sa_mask);
            ::sigaction(kFatalSignals[i], &sa, &g_previous[i]);
        }
        std::thread(watchdogLoop, pluginLimits().watchdog_s).detach();
    });
}

// A positive number from the environment, or the fallback when the variable is unset.
double limitFromEnv(const char* name, double fallback, double scale) {
    const char* text = std::getenv(name);
    if (!text || !*text) {
        return fallback;
    }
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0' || !std::isfinite(v) || v <= 0.0 || v * scale > 1e6) {
        throw PluginError(std::string("plugin: ") + name + "='" + text +
                          "' is not a positive number");
    }
    return v * scale;
}

PluginLimits readLimits() {
    PluginLimits l;
    l.step_budget_s = limitFromEnv("NANOSWARM_PLUGIN_STEP_BUDGET_MS", l.step_budget_s, 1e-3);
    l.step_limit_s = limitFromEnv("NANOSWARM_PLUGIN_STEP_LIMIT_MS", l.step_limit_s, 1e-3);
    l.slow_share_limit = limitFromEnv("NANOSWARM_PLUGIN_SLOW_SHARE", l.slow_share_limit, 1.0);
    l.watchdog_s = limitFromEnv("NANOSWARM_PLUGIN_WATCHDOG_S", l.watchdog_s, 1.0);
    if (l.slow_share_limit > 1.0) {
        throw PluginError("plugin: NANOSWARM_PLUGIN_SLOW_SHARE must be a fraction in (0, 1]");
    }
    return l;
}

}  // namespace

const PluginLimits& pluginLimits() {
    static const PluginLimits limits = readLimits();
    return limits;
}

PluginCall::PluginCall(const PluginLibrary& library, const char* phase, std::uint64_t tick)
    : start_ns_(nowNs()) {
    installLeash();
    g_call.phase.store(phase);
    g_call.tick.store(tick);
    g_call.start_ns.store(start_ns_);
    g_call.who.store(library.describe_.c_str());
}

PluginCall::~PluginCall() {
    g_call.who.store(nullptr);
}

double PluginCall::elapsed_s() const {
    return static_cast<double>(nowNs() - start_ns_) * 1e-9;
}

std::shared_ptr<const PluginLibrary> PluginLibrary::open(const std::string& path_in) {
    if (path_in.empty()) {
        throw PluginError("plugin: empty path (expected plugin:PATH.so)");
    }
    const std::string path = path_in.find('/') == std::string::npos ? "./" + path_in : path_in;
    std::shared_ptr<PluginLibrary> lib(new PluginLibrary());
    lib->path_ = path_in;
    lib->describe_ = "plugin '" + path_in + "'";
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        throw PluginError(lib->describe() + ": " + std::strerror(errno));
    }
    if (!S_ISREG(st.st_mode)) {
        throw PluginError(lib->describe() + ": not a regular file");
    }
    // RTLD_LOCAL: two plugins (or a plugin and the simulator) may define the same symbols.
    // Loading runs the library's static constructors: that is plugin code too.
    {
        const PluginCall call(*lib, "load");
        lib->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    }
    if (!lib->handle_) {
        const char* e = dlerror();
        throw PluginError(lib->describe() + ": cannot load: " + oneLine(e ? e : "unknown error"));
    }
    void* h = lib->handle_;
    const auto version = function<ns_plugin_abi_version_fn>(h, "ns_plugin_abi_version");
    if (!version) {
        throw PluginError(lib->describe() +
                          ": missing symbol ns_plugin_abi_version (not a nanoswarm controller "
                          "plugin?)");
    }
    std::uint32_t v = 0;
    {
        const PluginCall call(*lib, "ns_plugin_abi_version");
        v = version();
    }
    if (v != NS_PLUGIN_ABI_VERSION) {
        throw PluginError(lib->describe() + ": built for controller plugin ABI version " +
                          std::to_string(v) + ", nanoswarm-sim implements version " +
                          std::to_string(NS_PLUGIN_ABI_VERSION) +
                          " (rebuild it against this controller_plugin.h)");
    }
    const auto require = [&](const char* name) {
        void* p = symbol(h, name);
        if (!p) {
            throw PluginError(lib->describe() + ": missing symbol " + name);
        }
        return p;
    };
    lib->create = reinterpret_cast<ns_plugin_create_fn>(require("ns_plugin_create"));
    lib->step = reinterpret_cast<ns_plugin_step_fn>(require("ns_plugin_step"));
    lib->destroy = reinterpret_cast<ns_plugin_destroy_fn>(require("ns_plugin_destroy"));
    lib->last_error = function<ns_plugin_last_error_fn>(h, "ns_plugin_last_error");
    lib->telemetry_count = function<ns_plugin_telemetry_count_fn>(h, "ns_plugin_telemetry_count");
    lib->telemetry_name = function<ns_plugin_telemetry_name_fn>(h, "ns_plugin_telemetry_name");
    lib->telemetry_values =
        function<ns_plugin_telemetry_values_fn>(h, "ns_plugin_telemetry_values");
    const int telemetry = (lib->telemetry_count ? 1 : 0) + (lib->telemetry_name ? 1 : 0) +
                          (lib->telemetry_values ? 1 : 0);
    if (telemetry != 0 && telemetry != 3) {
        throw PluginError(lib->describe() +
                          ": telemetry needs all of ns_plugin_telemetry_count, "
                          "ns_plugin_telemetry_name and ns_plugin_telemetry_values");
    }
    return lib;
}

PluginLibrary::~PluginLibrary() {
    if (handle_) {
        const PluginCall call(*this, "unload");
        dlclose(handle_);
    }
}

bool parsePluginSpec(const std::string& text, std::string& path) {
    static const std::string prefix = "plugin:";
    if (text.compare(0, prefix.size(), prefix) != 0) {
        return false;
    }
    path = text.substr(prefix.size());
    return true;
}

}  // namespace ns::sim
