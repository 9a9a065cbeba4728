# app/recorder/: the flight recorder (ns_recorder) — the SQLite flight log (docs/log-format.md)
# written and read without Qt, so that both the GUI station and `nanoswarm-sim scenario --record`
# use the same code. It depends on nothing else of the project.
find_package(SQLite3 REQUIRED)

file(GLOB NS_RECORDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ns_recorder STATIC ${NS_RECORDER_SOURCES})
target_link_libraries(ns_recorder PUBLIC SQLite::SQLite3 Threads::Threads)
target_include_directories(ns_recorder PUBLIC ${PROJECT_SOURCE_DIR})
nanoswarm_warnings(ns_recorder)
