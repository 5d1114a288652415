# Support for whole-system tests: child processes, temp folders, threads' scheduling.
add_library(satyrr_test_support STATIC src/process.cpp src/thread_sched.cpp)
target_include_directories(satyrr_test_support PUBLIC include)
target_link_libraries(satyrr_test_support PRIVATE satyrr::warnings)
add_library(satyrr::test_support ALIAS satyrr_test_support)

# A test's own DDS participant: records RobotState / HmiState, publishes as a third party.
add_library(satyrr_test_dds STATIC src/dds_observer.cpp)
target_include_directories(satyrr_test_dds PUBLIC include)
target_link_libraries(satyrr_test_dds PUBLIC satyrr::dds satyrr::idl PRIVATE satyrr::warnings)
add_library(satyrr::test_dds ALIAS satyrr_test_dds)

# Allocation counter (satyrr/testing/alloc_counter.h): a shared library that interposes the
# C allocator and counts the calls made inside loop steps; LD_PRELOAD it into an agent, or
# link it into a test program.
add_library(satyrr_alloc_counter SHARED alloc_counter/alloc_counter.cpp)
target_include_directories(satyrr_alloc_counter PUBLIC include)
target_link_libraries(satyrr_alloc_counter PRIVATE ${CMAKE_DL_LIBS} satyrr::warnings)
add_library(satyrr::alloc_counter ALIAS satyrr_alloc_counter)
