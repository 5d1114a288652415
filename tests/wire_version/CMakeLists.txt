# Issue 13, the versioned wire protocol: the peer table and the counting decoder (unit), and
# agents of two protocol majors on one domain (loopback; needs SATYRR_BUILD_WIRE_TEST_FLAVOUR).
satyrr_add_gtest(peer_table_unit_tests SOURCES peer_table_test.cpp LIBS satyrr::peers LABELS unit TIMEOUT 30)
satyrr_add_gtest(counting_pub_sub_type_unit_tests SOURCES counting_pub_sub_type_test.cpp
                 LIBS satyrr::dds satyrr::idl satyrr::hello_idl LABELS unit TIMEOUT 30)

if(SATYRR_BUILD_WIRE_TEST_FLAVOUR)
  satyrr_wire_suffix(${SATYRR_WIRE_TEST_MAJOR} new)
  satyrr_agent_test(wire_version_test 145 SOURCES wire_version_test.cpp LABELS loopback TIMEOUT 200)
  target_compile_definitions(wire_version_test PRIVATE
    SATYRR_WIRE_MAJOR=${SATYRR_WIRE_MAJOR} SATYRR_WIRE_MINOR=${SATYRR_WIRE_MINOR} SATYRR_WIRE_TEST_MAJOR=${SATYRR_WIRE_TEST_MAJOR}
    SATYRR_ROBOT_AGENT_NEW="$<TARGET_FILE:robot_agent${new}>" SATYRR_HMI_AGENT_NEW="$<TARGET_FILE:hmi_agent${new}>")
  add_dependencies(wire_version_test robot_agent${new} hmi_agent${new})
  # Both agents' real-time loops, three runs of them: alone, not beside another process test.
  set_tests_properties(wire_version_test PROPERTIES RUN_SERIAL TRUE)
endif()
