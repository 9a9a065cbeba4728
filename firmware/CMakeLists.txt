# firmware/: the onboard flight stack assembled from core/. Same restrictions as core/.
file(GLOB NS_FIRMWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/services/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/stabilizer/*.cpp)
add_library(ns_firmware STATIC ${NS_FIRMWARE_SOURCES})
set_target_properties(ns_firmware PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into plugins
target_link_libraries(ns_firmware PUBLIC ns_core)
nanoswarm_core_flags(ns_firmware)

