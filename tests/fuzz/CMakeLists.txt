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
    add_test(NAME ${_name}
             COMMAND ${_name} -max_total_time=${NANOSWARM_FUZZ_SECONDS} -max_len=64 -print_final_stats=1
                     -artifact_prefix=${_artifacts}/${_name}- ${_corpus})
    math(EXPR _timeout "${NANOSWARM_FUZZ_SECONDS} + 120")
    set_tests_properties(${_name} PROPERTIES LABELS fuzz TIMEOUT ${_timeout})
endforeach()
