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

file(GLOB _fuzzers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(_src ${_fuzzers})
    get_filename_component(_name ${_src} NAME_WE)
    add_executable(${_name} ${_src})
    target_link_libraries(${_name} PRIVATE ns_crtp_fuzz)
    target_compile_options(${_name} PRIVATE -fsanitize=fuzzer ${_san})
    target_link_options(${_name} PRIVATE -fsanitize=fuzzer ${_san})
    nanoswarm_warnings(${_name})
    set(_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${_name})
    set(_artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    file(MAKE_DIRECTORY ${_corpus} ${_artifacts})
    # A CRTP packet is at most 32 bytes; NatNet frames and client scripts need room for more.
    set(_max_len 64)
    if(_name STREQUAL "fuzz_natnet" OR _name STREQUAL "fuzz_radio_clients")
        set(_max_len 1024)
    endif()
    add_test(NAME ${_name}
             COMMAND ${_name} -max_total_time=${NANOSWARM_FUZZ_SECONDS} -max_len=${_max_len} -print_final_stats=1
                     -artifact_prefix=${_artifacts}/${_name}- ${_corpus})
    math(EXPR _timeout "${NANOSWARM_FUZZ_SECONDS} + 120")
    set_tests_properties(${_name} PROPERTIES LABELS fuzz TIMEOUT ${_timeout})
endforeach()

# Decoders outside core/crtp: the station's NatNet decoder (plain C++, no Qt) and the ground
# clients' reply handling behind radio::CrtpRouter, compiled here with the instrumentation.
if(TARGET fuzz_natnet)
    target_sources(fuzz_natnet PRIVATE ${PROJECT_SOURCE_DIR}/app/station/natnet_protocol.cpp
                                       ${PROJECT_SOURCE_DIR}/app/station/mocap_source.cpp)
endif()
if(TARGET fuzz_radio_clients)
    find_package(Threads REQUIRED)
    set(_radio_client_srcs crtp_router.cpp param_client.cpp log_client.cpp console_client.cpp
                           crtp_request.cpp toc_cache.cpp)
    list(TRANSFORM _radio_client_srcs PREPEND ${PROJECT_SOURCE_DIR}/radio/)
    target_sources(fuzz_radio_clients PRIVATE ${_radio_client_srcs})
    target_link_libraries(fuzz_radio_clients PRIVATE Threads::Threads)
endif()
