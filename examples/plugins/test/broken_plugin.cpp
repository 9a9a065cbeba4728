// Deliberately broken controller plugins for tests/scenarios/plugin_*_test.cpp, built only with
// the tests. One source, three libraries:
//   (default)           flies like the nanoswarm example, then after fail_after_s (default 1)
//                       in the Flying state fails as `fail` says: 0 NaN in a motor thrust,
//                       1 +inf torque, 2 ns_plugin_step returns -1 (with ns_plugin_last_error)
//   NS_BROKEN_ABI       reports ABI version NS_PLUGIN_ABI_VERSION + 1
//   NS_BROKEN_NO_STEP   exports no ns_plugin_step
#include <cmath>
#include <limits>
#include <new>
#include <sstream>
#include <string>

#include "../nanoswarm_controller.hpp"

namespace {

struct Broken {
    explicit Broken(const ns::fw::FlightParams& p) : ctl(p) {}
    ns_example::NanoswarmPlugin ctl;
    double fail_after_s = 1.0;
    int fail = 0;
    double flying_s = 0.0;
};

}  // namespace

NS_PLUGIN_EXPORT uint32_t ns_plugin_abi_version(void) {
#ifdef NS_BROKEN_ABI
    return NS_PLUGIN_ABI_VERSION + 1u;
#else
    return NS_PLUGIN_ABI_VERSION;
#endif
}

NS_PLUGIN_EXPORT void* ns_plugin_create(const char* config, const ns_vehicle_constants* vehicle,
                                        char* error, size_t error_size) {
    // Its own keys first; the rest goes to the nanoswarm controller.
    std::istringstream items(config ? config : "");
    std::string item, rest;
    double fail_after_s = 1.0;
    int fail = 0;
    while (items >> item) {
        if (item.rfind("fail_after_s=", 0) == 0) {
            fail_after_s = std::strtod(item.c_str() + 13, nullptr);
        } else if (item.rfind("fail=", 0) == 0) {
            fail = std::atoi(item.c_str() + 5);
        } else {
            rest += item + " ";
        }
    }
    ns::fw::FlightParams p;
    std::string why;
    if (!ns_example::nanoswarmParams(rest.c_str(), vehicle, p, why)) {
        ns_example::setError(error, error_size, why);
        return nullptr;
    }
    Broken* b = new (std::nothrow) Broken(p);
    if (b) {
        b->fail_after_s = fail_after_s;
        b->fail = fail;
    }
    return b;
}

#ifndef NS_BROKEN_NO_STEP
NS_PLUGIN_EXPORT int ns_plugin_step(void* instance, const ns_plugin_input* in,
                                    ns_plugin_output* out) {
    Broken& b = *static_cast<Broken*>(instance);
    b.ctl.step(*in, *out);
    if (in->flight.state == NS_FLIGHT_FLYING) {
        b.flying_s += 0.001;
    }
    if (b.flying_s <= b.fail_after_s) {
        return 0;
    }
    switch (b.fail) {
        case 1:
            out->mode = NS_OUTPUT_THRUST_TORQUE;
            out->collective_thrust_N = 0.3;
            out->torque_Nm[1] = std::numeric_limits<double>::infinity();
            return 0;
        case 2:
            return -1;
        default:
            out->motor_thrust_N[2] = std::nan("");
            return 0;
    }
}
#endif

NS_PLUGIN_EXPORT const char* ns_plugin_last_error(void*) {
    return "integrator blew up (on purpose)";
}

NS_PLUGIN_EXPORT void ns_plugin_destroy(void* instance) {
    delete static_cast<Broken*>(instance);
}
