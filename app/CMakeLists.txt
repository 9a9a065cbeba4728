# app/: the application. ns_station is the headless ground-station engine (app/station/): swarm
# model, mocap inputs, trajectories, the Station engine on its own thread. Qt 6 Core only (no
# Gui, no Widgets) and yaml-cpp for the Crazyswarm-style swarm file.
find_package(yaml-cpp REQUIRED)

file(GLOB NS_STATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/station/*.cpp)
add_library(ns_station STATIC ${NS_STATION_SOURCES})
# Units, limits and defaults of parameters and log variables come from the description in
# core/catalog (docs/parameters.md), not from the firmware.
target_link_libraries(ns_station PUBLIC ns_recorder ns_radio ns_core Qt6::Core yaml-cpp
                      Threads::Threads)
set_target_properties(ns_station PROPERTIES AUTOMOC ON)
# core/ has members named `emit`; Qt's keyword macros would break them. Everything that uses the
# station (and so Qt and core/ together) gets Q_SIGNALS / Q_EMIT instead.
target_compile_definitions(ns_station PUBLIC QT_NO_KEYWORDS)
nanoswarm_warnings(ns_station)

# Gamepad manual flight (SDL2); skipped with a warning when SDL2 is missing.
add_subdirectory(station/gamepad)

# The operator console (app/main.cpp + app/ui/): main window, the built-in simulated swarm.
# Needs widgets/ (Qt Widgets + Charts) and the simulator; skipped without them.
if(TARGET ns_widgets AND TARGET ns_sim)
    file(GLOB NS_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp
         ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.hpp)
    add_library(ns_ui STATIC ${NS_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/nanoswarm.qrc)
    # ns_sim only for app/ui/console_session.cpp, which embeds a simulated swarm when no hardware
    # is configured.
    target_link_libraries(ns_ui PUBLIC ns_widgets ns_station ns_radio Qt6::Widgets PRIVATE ns_sim)
    set_target_properties(ns_ui PROPERTIES AUTOMOC ON AUTORCC ON)
    # Q_SIGNALS / Q_EMIT: core/ has members named emit.
    target_compile_definitions(ns_ui PUBLIC QT_NO_KEYWORDS)
    # `nanoswarm --version` (app/ui/console_cli.cpp).
    target_compile_definitions(ns_ui PRIVATE NANOSWARM_VERSION="${PROJECT_VERSION}")
    nanoswarm_warnings(ns_ui)
    if(TARGET ns_gamepad)
        target_link_libraries(ns_ui PUBLIC ns_gamepad)
        target_compile_definitions(ns_ui PUBLIC NANOSWARM_HAVE_GAMEPAD=1)
    endif()
    add_executable(nanoswarm ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
    target_link_libraries(nanoswarm PRIVATE ns_ui)
    nanoswarm_warnings(nanoswarm)
    # Slovak and German, built into ns_ui as :/i18n/nanoswarm_<lang>.qm.
    include(${PROJECT_SOURCE_DIR}/translations/translations.cmake)
endif()
