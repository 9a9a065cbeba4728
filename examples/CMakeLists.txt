# examples/: things built on nanoswarm's public interfaces (docs/plugins.md) and the style
# guide's compiled example (docs/style.md).
add_subdirectory(plugins)
add_subdirectory(style)
