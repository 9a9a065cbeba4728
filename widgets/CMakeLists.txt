# widgets/: reusable Qt Widgets views (live plots, swarm table, top view). They show what the
# station gives them and never talk to a radio. Host only; Qt 6.4 Widgets + Charts.
file(GLOB_RECURSE NS_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(ns_widgets STATIC ${NS_WIDGETS_SOURCES})
target_link_libraries(ns_widgets PUBLIC ns_core Qt6::Widgets Qt6::Charts)
set_target_properties(ns_widgets PROPERTIES AUTOMOC ON)
nanoswarm_warnings(ns_widgets)
# Q_EMIT / Q_SIGNALS / Q_SLOTS inside: core/ has members named emit.
target_compile_definitions(ns_widgets PRIVATE QT_NO_KEYWORDS)
