# bench
add_subdirectory(hmi)
