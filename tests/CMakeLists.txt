include(GoogleTest)

# One GoogleTest executable per mirrored folder; every *_test.cpp in it is part of the suite.
# The remaining arguments are libraries to link; `ENV VAR=value` sets the tests' environment.
function(nanoswarm_test_suite name dir)
    cmake_parse_arguments(PARSE_ARGV 2 _suite "" "" "ENV")
    file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
    if(NOT _srcs)
        return()
    endif()
    add_executable(${name} ${_srcs})
    target_link_libraries(${name} PRIVATE ${_suite_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
    nanoswarm_warnings(${name})
    set(_props LABELS ${dir})
    if(_suite_ENV)
        list(APPEND _props ENVIRONMENT "${_suite_ENV}")
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${_props})
endfunction()

nanoswarm_test_suite(test_core core ns_core)
nanoswarm_test_suite(test_firmware firmware ns_firmware)
nanoswarm_test_suite(test_sim sim ns_sim ns_radio)
nanoswarm_test_suite(test_scenarios scenarios ns_sim ns_radio)
if(TARGET test_scenarios AND TARGET nanoswarm-sim)
    # The CLI test runs the real program.
    target_compile_definitions(test_scenarios PRIVATE NANOSWARM_SIM_PATH="$<TARGET_FILE:nanoswarm-sim>")
    add_dependencies(test_scenarios nanoswarm-sim)
endif()
nanoswarm_test_suite(test_crtp crtp ns_core)
nanoswarm_test_suite(test_radio radio ns_radio ns_firmware)
if(TARGET ns_station)
    nanoswarm_test_suite(test_station station ns_station ns_sim Qt6::Core)
endif()
if(TARGET ns_recorder)
    # ns_station, ns_sim: the station recorder's test flies the lockstep rig of tests/station.
    nanoswarm_test_suite(test_recorder recorder ns_recorder ns_station ns_sim Qt6::Core
                         ENV QT_QPA_PLATFORM=offscreen)
    if(TARGET test_recorder AND TARGET ns_ui)
        # The console's recorder controls, offscreen.
        target_link_libraries(test_recorder PRIVATE ns_ui)
        target_compile_definitions(test_recorder PRIVATE NANOSWARM_HAVE_UI=1)
    endif()
    if(TARGET test_recorder AND TARGET nanoswarm-sim)
        # `nanoswarm-sim scenario --record` is tested through the real program.
        target_compile_definitions(test_recorder PRIVATE NANOSWARM_SIM_PATH="$<TARGET_FILE:nanoswarm-sim>")
        add_dependencies(test_recorder nanoswarm-sim)
    endif()
endif()
if(TARGET ns_gamepad)
    nanoswarm_test_suite(test_gamepad gamepad ns_gamepad)
endif()
if(TARGET ns_widgets)
    # ns_firmware: the preset tests check every plotted name against the firmware's log table.
    nanoswarm_test_suite(test_widgets widgets ns_widgets ns_firmware ENV QT_QPA_PLATFORM=offscreen)
endif()
if(TARGET ns_ui)
    # The operator console (main window over the built-in simulated swarm), offscreen.
    find_package(Qt6 6.4 COMPONENTS Test)
    if(Qt6Test_FOUND)
        nanoswarm_test_suite(test_app app ns_ui ns_sim Qt6::Test ENV QT_QPA_PLATFORM=offscreen)
        if(TARGET test_app AND TARGET nanoswarm)
            # The command-line test runs the real program (without a display, too).
            target_compile_definitions(test_app PRIVATE NANOSWARM_PATH="$<TARGET_FILE:nanoswarm>")
            add_dependencies(test_app nanoswarm)
        endif()
    endif()
    # Every visible string translated into every language of translations/.
    add_subdirectory(i18n)
endif()

# The folder rules of docs/design.md: every #include and library link, checked on the source tree
# (tests/design/check_dependencies.py); its self-test proves it catches each kind of breach.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    set(_check_deps ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/design/check_dependencies.py)
    add_test(NAME design.dependencies COMMAND ${_check_deps} --root ${PROJECT_SOURCE_DIR})
    add_test(NAME design.dependencies_selftest COMMAND ${_check_deps} --self-test)
    # No function over 80 lines or lambda over 50 unless docs/design.md says why
    # (tests/design/check_function_length.py).
    set(_check_len ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/design/check_function_length.py)
    add_test(NAME design.function_length COMMAND ${_check_len} --root ${PROJECT_SOURCE_DIR})
    add_test(NAME design.function_length_selftest COMMAND ${_check_len} --self-test)
    set_tests_properties(design.dependencies design.dependencies_selftest design.function_length
                         design.function_length_selftest PROPERTIES LABELS design)
    # The generator of the parameter and log tables (core/catalog, docs/parameters.md).
    add_test(NAME catalog.generator
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/core/catalog_generator_test.py)
    set_tests_properties(catalog.generator PROPERTIES LABELS core)
endif()

if(NANOSWARM_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/bench_*.cpp)
    foreach(_b ${_benches})
        get_filename_component(_n ${_b} NAME_WE)
        if(_n STREQUAL "bench_log_viewer")
            # A Qt program (the log viewer window over a log the recorder writes), not a Google
            # Benchmark; needs the console's ns_ui.
            if(TARGET ns_ui)
                add_executable(${_n} ${_b})
                target_link_libraries(${_n} PRIVATE ns_ui)
                nanoswarm_warnings(${_n})
            endif()
            continue()
        endif()
        if(_n STREQUAL "bench_live_plots")
            # A Qt program that prints CPU and frame rate, not a Google Benchmark; needs widgets/.
            # ns_sim: it replays simulated flights.
            if(TARGET ns_widgets)
                add_executable(${_n} ${_b})
                target_link_libraries(${_n} PRIVATE ns_widgets ns_sim Threads::Threads)
                target_compile_definitions(${_n} PRIVATE QT_NO_KEYWORDS)  # core/ has emit()
                nanoswarm_warnings(${_n})
            endif()
            continue()
        endif()
        add_executable(${_n} ${_b})
        target_link_libraries(${_n} PRIVATE ns_sim ns_radio benchmark::benchmark)
        nanoswarm_warnings(${_n})
    endforeach()
endif()
add_subdirectory(fuzz)
