add_executable(satyrr_record satyrr_record.cpp)
target_link_libraries(satyrr_record PRIVATE satyrr::recorder_dds satyrr::agent CLI11::CLI11 satyrr::warnings)

add_executable(satyrr_bag satyrr_bag.cpp)
target_link_libraries(satyrr_bag PRIVATE satyrr::bag_analysis satyrr::replay CLI11::CLI11 satyrr::warnings)

# satyrr_plot: one python3 script (matplotlib), run from the build tree or installed.
configure_file(satyrr_plot.py ${CMAKE_CURRENT_BINARY_DIR}/satyrr_plot COPYONLY)
# satyrr_plot finds satyrr_bag beside itself (build tree: both in this folder).
