# app/: the application. ns_station is the headless ground-station engine (app/station/): swarm
# model, mocap inputs, trajectories, the Station engine on its own thread. Qt 6 Core only (no
# Gui, no Widgets) and yaml-cpp for the Crazyswarm-style swarm file.
find_package(yaml-cpp REQUIRED)

file(GLOB NS_STATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/station/*.cpp)
add_library(ns_station STATIC ${NS_STATION_SOURCES})
target_link_libraries(ns_station PUBLIC ns_radio ns_core Qt6::Core yaml-cpp Threads::Threads)
set_target_properties(ns_station PROPERTIES AUTOMOC ON)
nanoswarm_warnings(ns_station)
