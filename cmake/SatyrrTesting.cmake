# satyrr_add_gtest(<name> SOURCES ... [LIBS ...] LABELS <unit|sim|loopback|socketcan|fault>
#                  [TIMEOUT s] [RESOURCE_LOCK ...] [ENVIRONMENT ...])
# One executable per call; gtest_discover_tests is avoided so every test carries exactly the
# labels and timeout given here.
find_package(GTest REQUIRED)

function(satyrr_add_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS;RESOURCE_LOCK;ENVIRONMENT;ARGS" ${ARGN})
  if(NOT T_LABELS)
    message(FATAL_ERROR "satyrr_add_gtest(${name}): LABELS is required")
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  add_executable(${name} ${T_SOURCES})
  # Every test may name topics by the topic table (satyrr::topics, header-only).
  target_link_libraries(${name} PRIVATE ${T_LIBS} satyrr::topics GTest::gtest GTest::gtest_main satyrr::warnings)
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
  if(T_RESOURCE_LOCK)
    set_tests_properties(${name} PROPERTIES RESOURCE_LOCK "${T_RESOURCE_LOCK}")
  endif()
  if(T_ENVIRONMENT)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${T_ENVIRONMENT}")
  endif()
endfunction()
