# ROS 2 conformance of the wire (issue 25 item 4): the ROS 2 interface package
# ros2/satyrr_v<major>_msgs read by rosidl's own parsers and built by colcon (README "ROS 2
# interface package").
set(wire_package_dir ${PROJECT_SOURCE_DIR}/ros2/${SATYRR_WIRE_PACKAGE})
set(wire_msgs)
foreach(stem IN LISTS SATYRR_WIRE_MSGS)
  list(APPEND wire_msgs ${SATYRR_WIRE_MSG_DIR}/${stem}.msg)
endforeach()

# rosidl_adapter's .msg parser, rosidl translate --to idl and rosidl_parser's IDL parser over
# every .msg (what rosidl_generate_interfaces runs); mutated fixtures must be refused.
file(GLOB rosidl_rejects CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/rosidl_rejects/msg/*.msg)
add_test(NAME rosidl_parse_test
         COMMAND ${SATYRR_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/rosidl_parse_check.py
                 ${SATYRR_WIRE_PACKAGE} ${CMAKE_CURRENT_BINARY_DIR}/rosidl_parse ${wire_msgs}
                 --reject ${rosidl_rejects})
set_tests_properties(rosidl_parse_test PROPERTIES LABELS unit TIMEOUT 60)

# colcon builds the package (Debian's ament and rosidl) and a package that uses it (~1 min:
# label deploy). Skipped (77) only when colcon is not installed.
add_test(NAME colcon_build_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/colcon_build_test.sh ${wire_package_dir}
                 ${CMAKE_CURRENT_SOURCE_DIR}/colcon_consumer ${CMAKE_CURRENT_BINARY_DIR}/colcon_ws)
set_tests_properties(colcon_build_test PROPERTIES LABELS deploy TIMEOUT 400 SKIP_RETURN_CODE 77)
