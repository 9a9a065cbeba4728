#include "firmware/sitl/plugin_library.hpp"

#include <dlfcn.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace ns::sitl {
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

}  // namespace

std::shared_ptr<const PluginLibrary> PluginLibrary::open(const std::string& path_in) {
    if (path_in.empty()) {
        throw PluginError("plugin: empty path (expected plugin:PATH.so)");
    }
    const std::string path = path_in.find('/') == std::string::npos ? "./" + path_in : path_in;
    std::shared_ptr<PluginLibrary> lib(new PluginLibrary());
    lib->path_ = path_in;
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        throw PluginError(lib->describe() + ": " + std::strerror(errno));
    }
    if (!S_ISREG(st.st_mode)) {
        throw PluginError(lib->describe() + ": not a regular file");
    }
    // RTLD_LOCAL: two plugins (or a plugin and the simulator) may define the same symbols.
    lib->handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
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
    const std::uint32_t v = version();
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

}  // namespace ns::sitl
