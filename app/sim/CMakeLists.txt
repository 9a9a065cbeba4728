# app/sim/: the simulator (host only, double precision allowed): the world, scenarios, serve,
# compare, the plugin loader, and the nanoswarm-sim program. It flies the real firmware, puts the
# vehicles on the emulated air (radio/air/) and records with the recorder (app/recorder/).
file(GLOB NS_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER NS_SIM_SOURCES EXCLUDE REGEX ".*/main_.*\\.cpp$")
add_library(ns_sim STATIC ${NS_SIM_SOURCES})
# serve: vehicles as radio peers on the emulated air, reachable in-process.
target_link_libraries(ns_sim PUBLIC ns_firmware ns_air)
nanoswarm_warnings(ns_sim)
# Controller plugins: dlopen, and the ABI header (include/nanoswarm/controller_plugin.h).
target_link_libraries(ns_sim PUBLIC ${CMAKE_DL_LIBS})
target_include_directories(ns_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

# The program records scenarios (--record) with the recorder; the ns_sim library stays free of it.
add_executable(nanoswarm-sim main_nanoswarm_sim.cpp)
target_link_libraries(nanoswarm-sim PRIVATE ns_sim ns_recorder)
target_compile_definitions(nanoswarm-sim PRIVATE NANOSWARM_HAVE_RECORDER=1)
nanoswarm_warnings(nanoswarm-sim)
