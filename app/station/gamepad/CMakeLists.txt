# app/station/gamepad: SDL2 gamepads for manual flight (docs/gamepad.md). Headless: SDL's
# game-controller subsystem, the action mapping, ManualFlightController and the Qt Core models
# the GUI's axis monitor and mapping editor show. Without SDL2 the rest of the app still builds.
find_package(SDL2 QUIET)
if(NOT TARGET SDL2::SDL2)
    message(WARNING "nanoswarm: SDL2 not found, so ns_gamepad (gamepad manual flight) and "
                    "test_gamepad are not built. Install libsdl2-dev (scripts/install-deps.sh).")
    return()
endif()

file(GLOB NS_GAMEPAD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ns_gamepad STATIC ${NS_GAMEPAD_SOURCES})
target_link_libraries(ns_gamepad PUBLIC ns_core Qt6::Core yaml-cpp SDL2::SDL2)
set_target_properties(ns_gamepad PROPERTIES AUTOMOC ON)
nanoswarm_warnings(ns_gamepad)
# Q_SIGNALS / Q_EMIT: the GUI links this next to core/, which has members named emit.
target_compile_definitions(ns_gamepad PUBLIC QT_NO_KEYWORDS)
