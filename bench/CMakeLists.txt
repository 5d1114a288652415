# bench
add_subdirectory(control)
