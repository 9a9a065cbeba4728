#pragma once
// Shared by the fuzz targets over files (docs/fuzzing.md): a scratch directory per process, and
// writing the input to a file there so the code under test opens it as a user's file.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace ns::fuzz {

// A directory of this process's own under the temp dir, removed at exit.
inline const std::filesystem::path& scratchDir() {
    static const std::filesystem::path dir = [] {
        std::filesystem::path d = std::filesystem::temp_directory_path() /
                                  ("nanoswarm_fuzz_" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(scratchDir(), ec);
        });
        return d;
    }();
    return dir;
}

inline std::filesystem::path writeInput(std::string_view name, const uint8_t* data,
                                        std::size_t size) {
    const std::filesystem::path p = scratchDir() / std::string(name);
    std::ofstream f(p, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return p;
}

inline std::string text(const uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

inline void require(bool condition) {
    if (!condition) {
        std::abort();
    }
}

}  // namespace ns::fuzz
