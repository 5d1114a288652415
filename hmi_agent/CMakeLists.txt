# hmi_agent
add_subdirectory(core)
