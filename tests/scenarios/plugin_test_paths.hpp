#pragma once
// Paths of the example and test controller plugins (examples/plugins/CMakeLists.txt).
#if !defined(NS_PLUGIN_NANOSWARM_PATH) || !defined(NS_PLUGIN_TEST_NAN_PATH) || \
    !defined(NS_PLUGIN_TEST_ABI_PATH) || !defined(NS_PLUGIN_TEST_NOSTEP_PATH)
#error "the plugin paths come from examples/plugins/CMakeLists.txt"
#endif
