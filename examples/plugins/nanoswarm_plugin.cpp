// The nanoswarm controller (nanoswarm_controller.hpp) exported through the controller plugin ABI.
#include <new>
#include <string>

#include "nanoswarm_controller.hpp"

NS_PLUGIN_EXPORT uint32_t ns_plugin_abi_version(void) {
    return NS_PLUGIN_ABI_VERSION;
}

NS_PLUGIN_EXPORT void* ns_plugin_create(const char* config, const ns_vehicle_constants* vehicle,
                                        char* error, size_t error_size) {
    ns::fw::FlightParams p;
    std::string why;
    if (!ns_example::nanoswarmParams(config, vehicle, p, why)) {
        ns_example::setError(error, error_size, why);
        return nullptr;
    }
    ns_example::NanoswarmPlugin* c = new (std::nothrow) ns_example::NanoswarmPlugin(p);
    if (!c) {
        ns_example::setError(error, error_size, "out of memory");
    }
    return c;
}

NS_PLUGIN_EXPORT int ns_plugin_step(void* instance, const ns_plugin_input* in,
                                    ns_plugin_output* out) {
    static_cast<ns_example::NanoswarmPlugin*>(instance)->step(*in, *out);
    return 0;
}

NS_PLUGIN_EXPORT void ns_plugin_destroy(void* instance) {
    delete static_cast<ns_example::NanoswarmPlugin*>(instance);
}

NS_PLUGIN_EXPORT size_t ns_plugin_telemetry_count(void*) {
    return ns_example::NanoswarmPlugin::kTelemetry;
}

NS_PLUGIN_EXPORT const char* ns_plugin_telemetry_name(void* instance, size_t index) {
    return static_cast<ns_example::NanoswarmPlugin*>(instance)->telemetry(index).name;
}

NS_PLUGIN_EXPORT void ns_plugin_telemetry_values(void* instance, double* values) {
    const auto* c = static_cast<const ns_example::NanoswarmPlugin*>(instance);
    for (std::size_t i = 0; i < ns_example::NanoswarmPlugin::kTelemetry; ++i) {
        values[i] = c->telemetry(i).value;
    }
}
