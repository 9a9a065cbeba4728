// A controller plugin that misbehaves on request, for tests/scenarios/plugin_leash_test.cpp
// (built only with the tests). It flies like the nanoswarm example; its own config keys make it
//   slow_ms=X slow_steps=N     sleep X ms in N steps from tick slow_from_tick (default 1000)
//   hang_at_tick=N             never return from step N
//   exit_in=create|step        call exit(exit_status) (default 0) in create or at tick 1000
//   quick_exit_in=step         call quick_exit(0) at tick 1000
//   abort_in=step              call abort() at tick 1000
//   telemetry_count=N          report N telemetry values (default 2: "a" and "b")
//   telemetry_names=dup|empty|null|bad|long   make the second name a duplicate, empty, NULL,
//                              one with a comma and a newline, or 100 characters long
#include <chrono>
#include <cstdlib>
#include <new>
#include <sstream>
#include <string>
#include <thread>

#include "../nanoswarm_controller.hpp"

namespace {

struct Options {
    double slow_ms = 0.0;
    long slow_steps = 0;
    unsigned long long slow_from_tick = 1000;
    unsigned long long hang_at_tick = 0;
    std::string exit_in, quick_exit_in, abort_in, telemetry_names;
    int exit_status = 0;
    std::size_t telemetry_count = 2;
};

struct Misbehaving {
    Misbehaving(const ns::fw::FlightParams& p, const Options& o) : ctl(p), m(o) {}
    ns_example::NanoswarmPlugin ctl;
    Options m;
    std::string long_name = std::string(100, 'x');
};

// Its own keys; false for a key the nanoswarm controller should get.
bool ownKey(Options& m, const std::string& key, const std::string& value) {
    if (key == "slow_ms") {
        m.slow_ms = std::strtod(value.c_str(), nullptr);
    } else if (key == "slow_steps") {
        m.slow_steps = std::strtol(value.c_str(), nullptr, 10);
    } else if (key == "slow_from_tick") {
        m.slow_from_tick = std::strtoull(value.c_str(), nullptr, 10);
    } else if (key == "hang_at_tick") {
        m.hang_at_tick = std::strtoull(value.c_str(), nullptr, 10);
    } else if (key == "exit_in") {
        m.exit_in = value;
    } else if (key == "exit_status") {
        m.exit_status = std::atoi(value.c_str());
    } else if (key == "quick_exit_in") {
        m.quick_exit_in = value;
    } else if (key == "abort_in") {
        m.abort_in = value;
    } else if (key == "telemetry_count") {
        m.telemetry_count = std::strtoull(value.c_str(), nullptr, 10);
    } else if (key == "telemetry_names") {
        m.telemetry_names = value;
    } else {
        return false;
    }
    return true;
}

}  // namespace

NS_PLUGIN_EXPORT uint32_t ns_plugin_abi_version(void) {
    return NS_PLUGIN_ABI_VERSION;
}

NS_PLUGIN_EXPORT void* ns_plugin_create(const char* config, const ns_vehicle_constants* vehicle,
                                        char* error, size_t error_size) {
    Options o;
    std::istringstream items(config ? config : "");
    std::string item, rest;
    while (items >> item) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || !ownKey(o, item.substr(0, eq), item.substr(eq + 1))) {
            rest += item + " ";
        }
    }
    if (o.exit_in == "create") {
        std::exit(o.exit_status);
    }
    ns::fw::FlightParams p;
    std::string why;
    if (!ns_example::nanoswarmParams(rest.c_str(), vehicle, p, why)) {
        ns_example::setError(error, error_size, why);
        return nullptr;
    }
    Misbehaving* m = new (std::nothrow) Misbehaving(p, o);
    return m;
}

NS_PLUGIN_EXPORT int ns_plugin_step(void* instance, const ns_plugin_input* in,
                                    ns_plugin_output* out) {
    Misbehaving& b = *static_cast<Misbehaving*>(instance);
    b.ctl.step(*in, *out);
    Options& m = b.m;
    if (m.hang_at_tick != 0 && in->tick == m.hang_at_tick) {
        for (;;) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    }
    if (in->tick == 1000) {
        if (m.exit_in == "step") {
            std::exit(m.exit_status);
        }
        if (m.quick_exit_in == "step") {
            std::quick_exit(0);
        }
        if (m.abort_in == "step") {
            std::abort();
        }
    }
    if (m.slow_steps > 0 && in->tick >= m.slow_from_tick) {
        --m.slow_steps;
        std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(m.slow_ms));
    }
    return 0;
}

NS_PLUGIN_EXPORT void ns_plugin_destroy(void* instance) {
    delete static_cast<Misbehaving*>(instance);
}

NS_PLUGIN_EXPORT size_t ns_plugin_telemetry_count(void* instance) {
    return static_cast<Misbehaving*>(instance)->m.telemetry_count;
}

NS_PLUGIN_EXPORT const char* ns_plugin_telemetry_name(void* instance, size_t index) {
    const Misbehaving& b = *static_cast<Misbehaving*>(instance);
    if (index == 0) {
        return "a";
    }
    if (index == 1) {
        const std::string& how = b.m.telemetry_names;
        if (how == "dup") {
            return "a";
        }
        if (how == "empty") {
            return "";
        }
        if (how == "null") {
            return nullptr;
        }
        if (how == "bad") {
            return "b,c\nd";
        }
        if (how == "long") {
            return b.long_name.c_str();
        }
        return "b";
    }
    return "more";  // index >= 2: all the same (the count cap comes first)
}

NS_PLUGIN_EXPORT void ns_plugin_telemetry_values(void* instance, double* values) {
    const Misbehaving& b = *static_cast<Misbehaving*>(instance);
    for (std::size_t i = 0; i < b.m.telemetry_count; ++i) {
        values[i] = static_cast<double>(i);
    }
}
