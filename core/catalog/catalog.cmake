# Generates the catalog tables (core/catalog/catalog.hpp) from the descriptions in this folder at
# build time. Used by core/CMakeLists.txt and by the cross build (firmware/cf2/CMakeLists.txt),
# which compiles core/ itself.
#   nanoswarm_catalog_headers(<output dir> <variable>)
# writes <output dir>/catalog/{param,log}_catalog_table.hpp and sets <variable> to their paths;
# add them to the sources of the library that compiles core/ and <output dir> to its include path.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(NS_CATALOG_DIR ${CMAKE_CURRENT_LIST_DIR})

function(nanoswarm_catalog_headers out_dir out_var)
    set(_script ${NS_CATALOG_DIR}/generate_catalog.py)
    set(_headers "")
    foreach(_pair "params:params.tsv:param_catalog_table.hpp" "log:log_vars.tsv:log_catalog_table.hpp")
        string(REPLACE ":" ";" _pair ${_pair})
        list(GET _pair 0 _kind)
        list(GET _pair 1 _source)
        list(GET _pair 2 _header)
        set(_out ${out_dir}/catalog/${_header})
        add_custom_command(
            OUTPUT ${_out}
            COMMAND ${Python3_EXECUTABLE} ${_script} ${_kind} ${NS_CATALOG_DIR}/${_source} ${_out}
            DEPENDS ${_script} ${NS_CATALOG_DIR}/${_source}
            COMMENT "catalog: generating ${_header} from core/catalog/${_source}"
            VERBATIM)
        list(APPEND _headers ${_out})
    endforeach()
    set(${out_var} ${_headers} PARENT_SCOPE)
endfunction()
