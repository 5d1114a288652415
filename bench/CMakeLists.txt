# bench
add_subdirectory(link)
