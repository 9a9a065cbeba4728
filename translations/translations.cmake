# Slovak and German translations of the console (docs/translations.md). Included from
# app/CMakeLists.txt once ns_ui exists: lrelease builds translations/nanoswarm_<lang>.ts into
# :/i18n/nanoswarm_<lang>.qm inside ns_ui, and `ninja ns_ui_lupdate` (or update_translations)
# rewrites the .ts files from every tr() in app/ and widgets/.
find_package(Qt6 6.4 COMPONENTS LinguistTools)
if(Qt6LinguistTools_FOUND)
    set(NS_TRANSLATION_LANGUAGES sk de)
    set(NS_TS_FILES)
    foreach(_lang ${NS_TRANSLATION_LANGUAGES})
        list(APPEND NS_TS_FILES ${PROJECT_SOURCE_DIR}/translations/nanoswarm_${_lang}.ts)
    endforeach()
    # Every source of ns_ui, ns_widgets, ns_station, ns_gamepad and the nanoswarm program.
    file(GLOB_RECURSE NS_TRANSLATED_SOURCES CONFIGURE_DEPENDS
         ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.hpp
         ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.hpp)
    # No line numbers in the .ts (stable diffs); strings that left the code are dropped.
    set(NS_LUPDATE_OPTIONS -locations none -no-obsolete -source-language en)
    # The include path lets lupdate resolve the classes (and so the namespaced contexts).
    qt_add_translations(ns_ui TS_FILES ${NS_TS_FILES} SOURCES ${NS_TRANSLATED_SOURCES}
                        INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}
                        LUPDATE_OPTIONS ${NS_LUPDATE_OPTIONS} RESOURCE_PREFIX /i18n)
else()
    message(WARNING "nanoswarm: Qt 6 LinguistTools not found, so the console is English only "
                    "and the translation test is not registered. Install qt6-l10n-tools and "
                    "qt6-tools-dev (scripts/install-deps.sh).")
endif()
