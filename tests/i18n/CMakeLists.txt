# Translation completeness (docs/translations.md): lupdate over the current sources into temporary
# copies of translations/*.ts, then every string of every language must be translated; a lint for
# visible literals that bypass tr(); the checker's self-test. Fast (about a second).
find_package(Python3 COMPONENTS Interpreter)
find_package(Qt6 6.4 COMPONENTS LinguistTools)
file(GLOB NS_TS_FILES ${PROJECT_SOURCE_DIR}/translations/*.ts)
if(NS_TS_FILES AND Python3_Interpreter_FOUND AND TARGET Qt6::lupdate)
    set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.py)
    add_test(NAME i18n_complete
             COMMAND Python3::Interpreter ${_check} complete --root ${PROJECT_SOURCE_DIR}
                     --lupdate $<TARGET_FILE:Qt6::lupdate> --ts ${NS_TS_FILES})
    add_test(NAME i18n_wrapped COMMAND Python3::Interpreter ${_check} wrapped
                                       --root ${PROJECT_SOURCE_DIR})
    add_test(NAME i18n_checker_self_test COMMAND Python3::Interpreter ${_check} self-test)
    set_tests_properties(i18n_complete i18n_wrapped i18n_checker_self_test PROPERTIES LABELS i18n)
else()
    message(WARNING "nanoswarm: python3 or Qt's lupdate missing, so the translation tests are "
                    "not registered (scripts/install-deps.sh installs both).")
endif()
