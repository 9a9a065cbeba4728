# firmware/sitl/: the simulated Crazyflie (host only, double precision allowed) and nanoswarm-sim.
file(GLOB NS_SITL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER NS_SITL_SOURCES EXCLUDE REGEX ".*/main_.*\\.cpp$")
add_library(ns_sitl STATIC ${NS_SITL_SOURCES})
# serve: vehicles as radio peers on the emulated air (radio/), reachable in-process.
target_link_libraries(ns_sitl PUBLIC ns_firmware ns_radio)
nanoswarm_warnings(ns_sitl)
# Controller plugins: dlopen, and the ABI header (include/nanoswarm/controller_plugin.h).
target_link_libraries(ns_sitl PUBLIC ${CMAKE_DL_LIBS})
target_include_directories(ns_sitl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main_nanoswarm_sim.cpp)
    add_executable(nanoswarm-sim main_nanoswarm_sim.cpp)
    target_link_libraries(nanoswarm-sim PRIVATE ns_sitl)
    nanoswarm_warnings(nanoswarm-sim)
endif()
