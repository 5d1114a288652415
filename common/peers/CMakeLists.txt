# satyrr::peers — the peers an agent has seen on the hello topic (role, protocol, software
# version, compatible or not). Pure: no DDS, no clocks, no threads; the agents' hello
# exchange (common/agent) feeds it from the DDS listener and guards it.
add_library(satyrr_peers STATIC src/peer_table.cpp)
target_include_directories(satyrr_peers PUBLIC include)
target_link_libraries(satyrr_peers PRIVATE satyrr::warnings)
add_library(satyrr::peers ALIAS satyrr_peers)
