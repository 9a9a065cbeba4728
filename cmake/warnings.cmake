# Warning sets shared by every target. core/ additionally forbids silent float->double promotion
# because double is soft-float on the Cortex-M4F.
function(nanoswarm_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

function(nanoswarm_core_flags target)
    nanoswarm_warnings(${target})
    target_compile_options(${target} PRIVATE -Wdouble-promotion -fno-exceptions -fno-rtti)
endfunction()
