# The allocation counter of tests/support (satyrr/testing/alloc_counter.h) and its positive
# controls: linked into a test, and preloaded into a program that runs a real LoopThread.
satyrr_add_gtest(alloc_counter_test SOURCES alloc_counter_test.cpp
                 LIBS satyrr::alloc_counter satyrr::agent LABELS unit TIMEOUT 30)

add_executable(alloc_counter_probe alloc_counter_probe_main.cpp)
target_link_libraries(alloc_counter_probe PRIVATE satyrr::agent satyrr::warnings)

satyrr_add_gtest(alloc_counter_preload_test SOURCES alloc_counter_preload_test.cpp
                 LIBS satyrr::test_support yaml-cpp LABELS unit TIMEOUT 60)
target_compile_definitions(alloc_counter_preload_test PRIVATE
  SATYRR_ALLOC_COUNTER_LIB="$<TARGET_FILE:satyrr_alloc_counter>"
  SATYRR_ALLOC_COUNTER_PROBE="$<TARGET_FILE:alloc_counter_probe>")
add_dependencies(alloc_counter_preload_test satyrr_alloc_counter alloc_counter_probe)
