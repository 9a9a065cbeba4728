# examples/: things built on nanoswarm's public interfaces (docs/plugins.md).
add_subdirectory(plugins)
