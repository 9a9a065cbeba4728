# radio/air/: the nRF24 air both ends share (ns_air): its vocabulary (settings, the raw air packet),
# its timing, the emulated medium and the vehicle-side radio peer. The simulator puts vehicles on it
# and the ground side's emulated dongle talks over it; the firmware depends on neither.
file(GLOB NS_AIR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ns_air STATIC ${NS_AIR_SOURCES})
target_link_libraries(ns_air PUBLIC ns_core Threads::Threads)
nanoswarm_warnings(ns_air)
