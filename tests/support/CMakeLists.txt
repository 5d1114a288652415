# Support for whole-system tests: child processes, temp folders.
add_library(satyrr_test_support STATIC src/process.cpp)
target_include_directories(satyrr_test_support PUBLIC include)
target_link_libraries(satyrr_test_support PRIVATE satyrr::warnings)
add_library(satyrr::test_support ALIAS satyrr_test_support)

# A test's own DDS participant: records RobotState / HmiState, publishes as a third party.
add_library(satyrr_test_dds STATIC src/dds_observer.cpp)
target_include_directories(satyrr_test_dds PUBLIC include)
target_link_libraries(satyrr_test_dds PUBLIC satyrr::dds satyrr::idl PRIVATE satyrr::warnings)
add_library(satyrr::test_dds ALIAS satyrr_test_dds)
