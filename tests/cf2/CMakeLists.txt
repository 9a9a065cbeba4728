# Host side of the Crazyflie 2.x build (firmware/cf2): records the step and decoder vectors on the
# host, builds the cross project as an external project into <build>/cf2 and registers the ctest
# tests with label cf2. Included from the top-level CMakeLists.txt when NANOSWARM_BUILD_CF2 is ON.

find_program(NS_CF2_ARM_GXX arm-none-eabi-g++)
find_program(NS_CF2_QEMU qemu-system-arm)
find_program(NS_CF2_ARM_NM arm-none-eabi-nm)
find_package(Python3 COMPONENTS Interpreter)
if(NOT NS_CF2_ARM_GXX OR NOT NS_CF2_QEMU OR NOT Python3_Interpreter_FOUND)
    set(_missing "")
    foreach(_tool NS_CF2_ARM_GXX:arm-none-eabi-g++ NS_CF2_QEMU:qemu-system-arm)
        string(REPLACE ":" ";" _pair ${_tool})
        list(GET _pair 0 _var)
        list(GET _pair 1 _name)
        if(NOT ${_var})
            list(APPEND _missing ${_name})
        endif()
    endforeach()
    if(NOT Python3_Interpreter_FOUND)
        list(APPEND _missing python3)
    endif()
    message(STATUS "cf2: Cortex-M4F build and QEMU tests SKIPPED: ${_missing} not found "
                   "(scripts/install-deps.sh installs gcc-arm-none-eabi, libnewlib-arm-none-eabi, "
                   "libstdc++-arm-none-eabi-newlib and qemu-system-arm; or configure with "
                   "-DNANOSWARM_BUILD_CF2=OFF)")
    return()
endif()
message(STATUS "cf2: Cortex-M4F build into ${CMAKE_BINARY_DIR}/cf2 with ${NS_CF2_ARM_GXX}, "
               "tests in ${NS_CF2_QEMU}")

set(NS_CF2_SRC ${PROJECT_SOURCE_DIR}/firmware/cf2)
set(NS_CF2_BIN ${CMAKE_BINARY_DIR}/cf2)
set(NANOSWARM_CF2_JOBS 2 CACHE STRING "Parallel jobs of the nested cf2 cross build")

# --- host builds of the cf2 units ----------------------------------------------------------------
add_library(ns_cf2_host STATIC ${NS_CF2_SRC}/flight_steps.cpp ${NS_CF2_SRC}/crtp_vectors.cpp
            ${NS_CF2_SRC}/bitcraze/nanoswarm_oot.cpp)
target_link_libraries(ns_cf2_host PUBLIC ns_firmware)
nanoswarm_core_flags(ns_cf2_host)

# --- vectors recorded on the host --------------------------------------------------------------
add_executable(cf2_record_vectors record_vectors.cpp)
target_link_libraries(cf2_record_vectors PRIVATE ns_cf2_host ns_sim)
nanoswarm_warnings(cf2_record_vectors)

set(NS_CF2_VECTORS ${CMAKE_BINARY_DIR}/cf2-vectors/cf2_vectors.inc)
add_custom_command(
    OUTPUT ${NS_CF2_VECTORS}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/cf2-vectors
    COMMAND cf2_record_vectors ${NS_CF2_VECTORS}
    DEPENDS cf2_record_vectors
    COMMENT "cf2: recording step and CRTP vectors on the host"
    VERBATIM)
add_custom_target(cf2_vectors ALL DEPENDS ${NS_CF2_VECTORS})

# --- the cross build ---------------------------------------------------------------------------
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _eigen_inc 0 _eigen_inc)
include(ExternalProject)
ExternalProject_Add(cf2
    SOURCE_DIR ${NS_CF2_SRC}
    BINARY_DIR ${NS_CF2_BIN}
    CMAKE_GENERATOR Ninja
    CMAKE_ARGS
        -DCMAKE_TOOLCHAIN_FILE=${NS_CF2_SRC}/toolchain-arm-none-eabi.cmake
        -DCMAKE_BUILD_TYPE=Release
        -DNS_CF2_VECTORS=${NS_CF2_VECTORS}
        -DNS_EIGEN_INCLUDE_DIR=${_eigen_inc}
        -DPython3_EXECUTABLE=${Python3_EXECUTABLE}
    BUILD_COMMAND ${CMAKE_COMMAND} --build ${NS_CF2_BIN} -j ${NANOSWARM_CF2_JOBS}
    BUILD_ALWAYS ON
    INSTALL_COMMAND ""
    DEPENDS cf2_vectors
    BUILD_BYPRODUCTS ${NS_CF2_BIN}/cf2_flight.elf ${NS_CF2_BIN}/cf2_qemu_steps.elf
                     ${NS_CF2_BIN}/cf2_qemu_vehicle.elf ${NS_CF2_BIN}/cf2_report.json)

# --- bitcraze crazyflie-firmware out-of-tree controller ---------------------------------------
set(NANOSWARM_CRAZYFLIE_FIRMWARE "" CACHE PATH
    "A bitcraze/crazyflie-firmware checkout (with submodules) to build the out-of-tree controller against")
set(NS_CF2_OOT_ARGS
    -DNS_ROOT=${PROJECT_SOURCE_DIR}
    -DCF_FIRMWARE=${NANOSWARM_CRAZYFLIE_FIRMWARE}
    -DSTAGE=${CMAKE_BINARY_DIR}/cf2-bitcraze
    -DEIGEN_INCLUDE_DIR=${_eigen_inc}
    -DJOBS=${NANOSWARM_CF2_JOBS}
    -P ${NS_CF2_SRC}/bitcraze/build_oot.cmake)
if(NANOSWARM_CRAZYFLIE_FIRMWARE)
    message(STATUS "cf2: bitcraze out-of-tree controller against ${NANOSWARM_CRAZYFLIE_FIRMWARE} "
                   "(target cf2_bitcraze, test cf2_bitcraze_oot)")
    add_custom_target(cf2_bitcraze COMMAND ${CMAKE_COMMAND} ${NS_CF2_OOT_ARGS} USES_TERMINAL
                      COMMENT "cf2: building crazyflie-firmware with the nanoswarm controller")
else()
    message(STATUS "cf2: bitcraze out-of-tree controller build SKIPPED: set "
                   "-DNANOSWARM_CRAZYFLIE_FIRMWARE=/path/to/crazyflie-firmware to build it "
                   "(docs/cf2.md)")
endif()

# --- tests ---------------------------------------------------------------------------------------
if(NOT NANOSWARM_BUILD_TESTS)
    return()
endif()
# Host unit tests of the cf2 code (the out-of-tree controller flying the simulator).
file(GLOB _cf2_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(test_cf2 ${_cf2_tests})
target_link_libraries(test_cf2 PRIVATE ns_cf2_host ns_sim GTest::gtest GTest::gtest_main)
nanoswarm_warnings(test_cf2)
gtest_discover_tests(test_cf2 DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cf2)

set(_run_qemu ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu.py --qemu ${NS_CF2_QEMU})
set(_report ${Python3_EXECUTABLE} ${NS_CF2_SRC}/report.py)

# Steps and decoders on the target against the host; instruction counts per step.
add_test(NAME cf2_qemu_steps
         COMMAND ${_run_qemu} --elf ${NS_CF2_BIN}/cf2_qemu_steps.elf
                 --json-out ${NS_CF2_BIN}/qemu_steps.json
                 --require attitude_step_instr --require position_step_instr)
# The vehicle's tick loop on the target (smoke test, instruction count per tick).
add_test(NAME cf2_qemu_vehicle
         COMMAND ${_run_qemu} --elf ${NS_CF2_BIN}/cf2_qemu_vehicle.elf
                 --json-out ${NS_CF2_BIN}/qemu_vehicle.json --require vehicle_tick_instr_max)
# No image references the allocator; and the guard that enforces it does fail a malloc call.
add_test(NAME cf2_no_malloc
         COMMAND ${_report} check-heap --nm ${NS_CF2_ARM_NM} --cmake ${CMAKE_COMMAND}
                 --cf2-build ${NS_CF2_BIN}
                 --elf ${NS_CF2_BIN}/cf2_flight.elf --elf ${NS_CF2_BIN}/cf2_qemu_steps.elf
                 --elf ${NS_CF2_BIN}/cf2_qemu_vehicle.elf --probe-target cf2_heap_probe)
# Flash / RAM / stack budgets of the flight image (goal: 200 KB flash, 48 KB RAM).
add_test(NAME cf2_budget
         COMMAND ${_report} check-budget --json ${NS_CF2_BIN}/cf2_report.json
                 --flash-max-kb 200 --ram-max-kb 48)
# The recording run flies (vectors from a crashing run would prove little).
add_test(NAME cf2_host_recording_flies COMMAND cf2_record_vectors --check)
set_tests_properties(cf2_qemu_steps cf2_qemu_vehicle cf2_no_malloc cf2_budget
                     cf2_host_recording_flies PROPERTIES LABELS cf2 TIMEOUT 60)

if(NANOSWARM_CRAZYFLIE_FIRMWARE)
    add_test(NAME cf2_bitcraze_oot COMMAND ${CMAKE_COMMAND} ${NS_CF2_OOT_ARGS})
    set_tests_properties(cf2_bitcraze_oot PROPERTIES LABELS "cf2;bitcraze" TIMEOUT 1800)
endif()
