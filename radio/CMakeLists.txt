add_subdirectory(air)

# radio/: the ground side of every link (URIs, Crazyradio over libusb, emulated dongle, CRTP link,
# swarm scheduler, param/log clients). Plain C++ + libusb; no Qt.
file(GLOB NS_RADIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ns_radio STATIC ${NS_RADIO_SOURCES})
target_link_libraries(ns_radio PUBLIC ns_air ns_core PkgConfig::LIBUSB Threads::Threads)
nanoswarm_warnings(ns_radio)
