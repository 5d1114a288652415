# Support for whole-system tests: child processes, temp folders.
add_library(satyrr_test_support STATIC src/process.cpp)
target_include_directories(satyrr_test_support PUBLIC include)
target_link_libraries(satyrr_test_support PRIVATE satyrr::warnings)
add_library(satyrr::test_support ALIAS satyrr_test_support)
