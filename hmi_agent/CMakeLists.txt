# hmi_agent
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(io)
