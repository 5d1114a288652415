# Developer tools (not packaged).
add_subdirectory(config_example)
