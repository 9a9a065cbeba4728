# libFuzzer targets for the CRTP decoders (fuzz_<port>.cpp). Clang only; each runs as a ctest
# test labelled `fuzz` for NANOSWARM_FUZZ_SECONDS, which the default test preset excludes.
# The decoder sources are compiled again here with the fuzzer's coverage instrumentation and
# sanitizers, so libFuzzer sees inside them. A fuzz target that needs firmware/ or radio/ code
# adds that library below.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES Clang)
    return()
endif()

set(NANOSWARM_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest")
set(_san -fsanitize=address,undefined -fno-sanitize-recover=undefined)

file(GLOB _crtp_srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/crtp/*.cpp)
add_library(ns_crtp_fuzz STATIC ${_crtp_srcs})
target_include_directories(ns_crtp_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ns_crtp_fuzz PUBLIC Eigen3::Eigen)
target_compile_definitions(ns_crtp_fuzz PUBLIC EIGEN_NO_MALLOC)
target_compile_options(ns_crtp_fuzz PRIVATE -fsanitize=fuzzer-no-link ${_san})
nanoswarm_core_flags(ns_crtp_fuzz)

# Targets over the project's libraries (docs/fuzzing.md): each needs one of them. They are only
# built when the library exists here (Qt Core, yaml-cpp, SQLite, SDL2 found).
set(_lib_fuzzers fuzz_services_estimator:ns_sim fuzz_sim_udp:ns_sim fuzz_sim_natnet_command:ns_sim
                 fuzz_sim_cli:ns_sim fuzz_toc_cache:ns_radio fuzz_roster:ns_station
                 fuzz_gain_profile:ns_station fuzz_calibration_store:ns_station
                 fuzz_flight_log:ns_recorder fuzz_gamepad_mapping:ns_gamepad)
set(_long_inputs fuzz_natnet fuzz_vrpn fuzz_radio_clients fuzz_services_estimator fuzz_sim_udp
                 fuzz_sim_natnet_command fuzz_sim_cli)
set(_file_inputs fuzz_toc_cache fuzz_roster fuzz_gain_profile fuzz_calibration_store
                 fuzz_flight_log fuzz_gamepad_mapping fuzz_trajectory_file)

# NANOSWARM_FUZZ_INSTRUMENT_LIBS: compile those libraries (and what they link) with the
# fuzzer's coverage instrumentation and the sanitizers too, so libFuzzer sees inside them. Only
# for a build directory of its own (build-fuzz): it makes every program there an ASan build.
option(NANOSWARM_FUZZ_INSTRUMENT_LIBS "Instrument the project libraries for the fuzz targets" OFF)
if(NANOSWARM_FUZZ_INSTRUMENT_LIBS)
    foreach(_lib ns_core ns_firmware ns_air ns_radio ns_sim ns_recorder ns_station ns_gamepad)
        if(TARGET ${_lib})
            target_compile_options(${_lib} PRIVATE -fsanitize=fuzzer-no-link ${_san})
        endif()
    endforeach()
endif()

# fuzz_sim_cli runs the program's main, which prints listings: stdout closed. The scripted
# targets are slow per input (a simulated vehicle), so libFuzzer would grow their inputs from a
# few bytes only very slowly: full-length scripts from the start (at most 256 bytes for the
# estimator, whose script runs up to 4 s of simulated time).
set(_extra_fuzz_sim_cli -close_fd_mask=1)
set(_extra_fuzz_services_estimator -len_control=0)
set(_extra_fuzz_sim_udp -len_control=0)
set(_extra_fuzz_flight_log -len_control=0)

file(GLOB _fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(_pair ${_lib_fuzzers})
    string(REPLACE ":" ";" _pair ${_pair})
    list(GET _pair 0 _name)
    list(GET _pair 1 _lib)
    set(_lib_of_${_name} ${_lib})
    if(NOT TARGET ${_lib})
        list(REMOVE_ITEM _fuzzers ${CMAKE_CURRENT_SOURCE_DIR}/${_name}.cpp)
    endif()
endforeach()
foreach(_src ${_fuzzers})
    get_filename_component(_name ${_src} NAME_WE)
    add_executable(${_name} ${_src})
    if(DEFINED _lib_of_${_name})
        # core/crtp comes with the library (ns_core): not ns_crtp_fuzz's copy as well.
        target_link_libraries(${_name} PRIVATE ${_lib_of_${_name}})
    else()
        target_link_libraries(${_name} PRIVATE ns_crtp_fuzz)
    endif()
    target_compile_options(${_name} PRIVATE -fsanitize=fuzzer ${_san})
    target_link_options(${_name} PRIVATE -fsanitize=fuzzer ${_san})
    nanoswarm_warnings(${_name})
    set(_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${_name})
    set(_artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    file(MAKE_DIRECTORY ${_corpus} ${_artifacts})
    # A CRTP packet is at most 32 bytes; NatNet frames, scripts and files need room for more.
    set(_max_len 64)
    if(_name STREQUAL "fuzz_services_estimator")
        set(_max_len 256)
    elseif(_name IN_LIST _long_inputs)
        set(_max_len 1024)
    elseif(_name IN_LIST _file_inputs)
        set(_max_len 4096)
    endif()
    # Seeds checked in beside the targets (tests/fuzz/corpus/<target>/) and the reproducers of
    # findings (tests/fuzz/regressions/<target>/) are read too; new inputs go to the build dir.
    set(_seeds)
    foreach(_dir corpus regressions)
        if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/${_name})
            list(APPEND _seeds ${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/${_name})
        endif()
    endforeach()
    add_test(NAME ${_name}
             COMMAND ${_name} -max_total_time=${NANOSWARM_FUZZ_SECONDS} -max_len=${_max_len} -print_final_stats=1
                     -timeout=20 ${_extra_${_name}} -artifact_prefix=${_artifacts}/${_name}- ${_corpus}
                     ${_seeds})
    math(EXPR _timeout "${NANOSWARM_FUZZ_SECONDS} + 120")
    set_tests_properties(${_name} PROPERTIES LABELS fuzz TIMEOUT ${_timeout})
endforeach()

# Decoders outside core/crtp: the station's NatNet and VRPN decoders (plain C++, no Qt) and the ground
# clients' reply handling behind radio::CrtpRouter, compiled here with the instrumentation.
if(TARGET fuzz_natnet)
    target_sources(fuzz_natnet PRIVATE ${PROJECT_SOURCE_DIR}/app/station/natnet_protocol.cpp
                                       ${PROJECT_SOURCE_DIR}/app/station/mocap_source.cpp)
endif()
if(TARGET fuzz_vrpn)
    target_sources(fuzz_vrpn PRIVATE ${PROJECT_SOURCE_DIR}/app/station/vrpn_protocol.cpp)
endif()
if(TARGET fuzz_trajectory_file)
    target_sources(fuzz_trajectory_file PRIVATE ${PROJECT_SOURCE_DIR}/app/station/trajectory_file.cpp
                                                ${PROJECT_SOURCE_DIR}/core/trajectory/poly4d.cpp)
endif()
if(TARGET fuzz_radio_clients)
    find_package(Threads REQUIRED)
    set(_radio_client_srcs crtp_router.cpp param_client.cpp log_client.cpp console_client.cpp
                           crtp_request.cpp toc_cache.cpp)
    list(TRANSFORM _radio_client_srcs PREPEND ${PROJECT_SOURCE_DIR}/radio/)
    target_sources(fuzz_radio_clients PRIVATE ${_radio_client_srcs})
    target_link_libraries(fuzz_radio_clients PRIVATE Threads::Threads)
endif()
if(TARGET fuzz_sim_cli)
    # The program's own main, renamed, so the target can call it with fuzzed arguments.
    set(_sim_main ${PROJECT_SOURCE_DIR}/app/sim/main_nanoswarm_sim.cpp)
    target_sources(fuzz_sim_cli PRIVATE ${_sim_main})
    set_source_files_properties(${_sim_main} PROPERTIES
                                COMPILE_DEFINITIONS main=nanoswarm_sim_main)
endif()
