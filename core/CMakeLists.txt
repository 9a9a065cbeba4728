# core/: shared flight math and wire formats. Eigen only; no Qt, heap, exceptions, RTTI or double.
file(GLOB_RECURSE NS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The parameter and log tables, generated from core/catalog/*.tsv (docs/parameters.md).
include(${CMAKE_CURRENT_SOURCE_DIR}/catalog/catalog.cmake)
nanoswarm_catalog_headers(${CMAKE_CURRENT_BINARY_DIR}/generated NS_CATALOG_HEADERS)
add_library(ns_core STATIC ${NS_CORE_SOURCES} ${NS_CATALOG_HEADERS})
set_target_properties(ns_core PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into plugins
target_include_directories(ns_core PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ns_core PUBLIC Eigen3::Eigen)
target_compile_definitions(ns_core PUBLIC EIGEN_NO_MALLOC)
nanoswarm_core_flags(ns_core)
