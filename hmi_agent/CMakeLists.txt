# Operator side. Pure cores and device backends live in subdirectories; the agent's main is thin.

add_executable(hmi_agent app/main.cpp app/hmi_agent.cpp app/hmi_config.cpp app/scripted_profile.cpp)
target_include_directories(hmi_agent PRIVATE app)
target_link_libraries(hmi_agent PRIVATE satyrr::agent satyrr::dds satyrr::idl satyrr::warnings)
# hmi_agent
add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(io)
