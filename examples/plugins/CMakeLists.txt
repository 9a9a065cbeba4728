# Controller plugins for nanoswarm-sim (app/sim/include/nanoswarm/controller_plugin.h).
#
# A plugin is a shared library exporting the ns_plugin_* symbols. These link the flight stack
# (ns_firmware, ns_core) statically, so those are built position-independent; every symbol but
# the ns_plugin_* exports stays inside the plugin (hidden visibility, --exclude-libs), so the
# plugin's copy of the stack never mixes with the simulator's.
function(nanoswarm_controller_plugin target)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEFINITIONS" ${ARGN})
    add_library(${target} MODULE ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ns_firmware)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/app/sim/include)
    target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
    set_target_properties(${target} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                                               VISIBILITY_INLINES_HIDDEN ON)
    target_link_options(${target} PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
    nanoswarm_warnings(${target})
endfunction()

# The project's own nanoswarm controller through the ABI: libns_plugin_nanoswarm.so.
nanoswarm_controller_plugin(ns_plugin_nanoswarm SOURCES nanoswarm_plugin.cpp)

# Broken plugins, only for tests/scenarios/plugin_*_test.cpp.
if(NANOSWARM_BUILD_TESTS AND TARGET test_scenarios)
    nanoswarm_controller_plugin(ns_plugin_test_nan SOURCES test/broken_plugin.cpp)
    nanoswarm_controller_plugin(ns_plugin_test_abi SOURCES test/broken_plugin.cpp
                                DEFINITIONS NS_BROKEN_ABI)
    nanoswarm_controller_plugin(ns_plugin_test_nostep SOURCES test/broken_plugin.cpp
                                DEFINITIONS NS_BROKEN_NO_STEP)
    # Slow, hanging, exiting, aborting plugins and bad telemetry: tests/scenarios/plugin_leash_test.cpp.
    nanoswarm_controller_plugin(ns_plugin_test_misbehave SOURCES test/misbehaving_plugin.cpp)
    foreach(_p ns_plugin_test_nan ns_plugin_test_abi ns_plugin_test_nostep ns_plugin_test_misbehave)
        set_target_properties(${_p} PROPERTIES EXCLUDE_FROM_ALL ON)
    endforeach()
    add_dependencies(test_scenarios ns_plugin_nanoswarm ns_plugin_test_nan ns_plugin_test_abi
                     ns_plugin_test_nostep ns_plugin_test_misbehave)
    target_compile_definitions(
        test_scenarios
        PRIVATE NS_PLUGIN_NANOSWARM_PATH="$<TARGET_FILE:ns_plugin_nanoswarm>"
                NS_PLUGIN_TEST_NAN_PATH="$<TARGET_FILE:ns_plugin_test_nan>"
                NS_PLUGIN_TEST_ABI_PATH="$<TARGET_FILE:ns_plugin_test_abi>"
                NS_PLUGIN_TEST_NOSTEP_PATH="$<TARGET_FILE:ns_plugin_test_nostep>"
                NS_PLUGIN_TEST_MISBEHAVE_PATH="$<TARGET_FILE:ns_plugin_test_misbehave>")
endif()
