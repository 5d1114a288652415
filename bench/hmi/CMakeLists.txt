add_executable(satyrr_hmi_step_bench hmi_step_bench.cpp)
target_link_libraries(satyrr_hmi_step_bench PRIVATE satyrr::hmi_sim satyrr::hmi_core_config satyrr::os satyrr::warnings)
target_compile_definitions(satyrr_hmi_step_bench PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
