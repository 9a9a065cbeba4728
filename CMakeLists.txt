cmake_minimum_required(VERSION 3.25)
project(nanoswarm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

option(NANOSWARM_BUILD_TESTS "Build GoogleTest suites" ON)
option(NANOSWARM_BUILD_BENCHMARKS "Build Google Benchmark programs (not tests)" ON)
option(NANOSWARM_BUILD_CF2
       "Cross-build the flight stack for the Crazyflie 2.x (Cortex-M4F) into build/cf2 and test it in QEMU (skipped if the ARM toolchain or QEMU is missing)"
       ON)

include(cmake/warnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
find_package(Threads REQUIRED)

add_subdirectory(core)
add_subdirectory(firmware)
add_subdirectory(radio)
# Host programs and libraries without Qt: the flight recorder and the simulator (nanoswarm-sim).
add_subdirectory(app/recorder)
add_subdirectory(app/sim)

# Reusable Qt views (live plots, swarm table, top view); without Qt Widgets/Charts they are skipped.
find_package(Qt6 6.4 COMPONENTS Widgets Charts)
if(Qt6Widgets_FOUND AND Qt6Charts_FOUND)
    add_subdirectory(widgets)
else()
    message(WARNING "nanoswarm: Qt 6.4+ Widgets and Charts not found, so widgets/ (ns_widgets), "
                    "test_widgets and bench_live_plots are not built. Install qt6-base-dev and "
                    "qt6-charts-dev (scripts/install-deps.sh).")
endif()

# The ground-station engine needs Qt 6 Core (and yaml-cpp); without Qt the rest still builds.
find_package(Qt6 6.4 COMPONENTS Core)
if(Qt6Core_FOUND)
    add_subdirectory(app)
else()
    message(WARNING "nanoswarm: Qt 6.4+ Core not found, so app/ (the ground station, ns_station) "
                    "and test_station are not built. Install qt6-base-dev and libyaml-cpp-dev "
                    "(scripts/install-deps.sh).")
endif()

if(NANOSWARM_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_subdirectory(tests)
endif()

# Example controller plugins (after tests/: the plugin tests get their paths from here).
add_subdirectory(examples)

# Crazyflie 2.x cross build and its QEMU tests (label cf2); docs/cf2.md.
if(NANOSWARM_BUILD_CF2)
    add_subdirectory(tests/cf2)
endif()
