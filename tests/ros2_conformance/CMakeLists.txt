# ROS 2 conformance of the wire (issue 25 item 4): the ROS 2 interface package
# ros2/satyrr_v<major>_msgs read by rosidl's own parsers, built by colcon, and the agents'
# bytes decoded by Foxglove's ROS 2 readers (README "ROS 2 interface package").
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

# Foxglove's readers over the agents' samples. Node and npm (Debian's nodejs and npm, or any
# node >= 18 already installed: deploy/install-deps.sh) are required; the packages are
# installed by npm ci from the committed lock file into the build tree, by a CTest fixture
# (so a build never needs the registry; a test run without it fails, saying so).
find_program(SATYRR_NODE node)
find_program(SATYRR_NPM npm)
if(NOT SATYRR_NODE OR NOT SATYRR_NPM)
  message(FATAL_ERROR "tests/ros2_conformance: node and npm are required (deploy/install-deps.sh "
                      "installs Debian's nodejs and npm when they are missing)")
endif()
set(foxglove_dir ${CMAKE_CURRENT_BINARY_DIR}/foxglove)
add_test(NAME ros2_conformance_npm_ci
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/npm_ci.sh ${SATYRR_NPM} ${CMAKE_CURRENT_SOURCE_DIR}/foxglove
                 ${foxglove_dir})
set_tests_properties(ros2_conformance_npm_ci PROPERTIES LABELS loopback TIMEOUT 300
                     FIXTURES_SETUP ros2_conformance_node_modules)

# The C++ side: JSON of the fastddsgen types, generated from the .msg files.
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
add_custom_command(
  OUTPUT ${gen_dir}/wire_json.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${SATYRR_SYSTEM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/gen_wire_json.py ${SATYRR_WIRE_PACKAGE}
          ${gen_dir}/wire_json.hpp ${wire_msgs}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_wire_json.py ${wire_msgs}
  COMMENT "gen_wire_json: JSON of the wire types for ros2_wire_decode_test"
  VERBATIM)
add_custom_target(ros2_conformance_wire_json DEPENDS ${gen_dir}/wire_json.hpp)

# Both agents as processes (tests/loopback's satyrr_agent_test), domain 191.
satyrr_agent_test(ros2_wire_decode_test 191 SOURCES ros2_wire_decode_test.cpp
                  LIBS satyrr::test_dds satyrr::recorder_dds LABELS loopback TIMEOUT 180)
add_dependencies(ros2_wire_decode_test ros2_conformance_wire_json)
target_include_directories(ros2_wire_decode_test PRIVATE ${gen_dir} ${CMAKE_CURRENT_SOURCE_DIR}
                                                         ${PROJECT_SOURCE_DIR}/tests/loopback)
target_compile_definitions(ros2_wire_decode_test PRIVATE
  SATYRR_NODE="${SATYRR_NODE}"
  SATYRR_NODE_MODULES="${foxglove_dir}/node_modules"
  SATYRR_DECODE_CHECK="${CMAKE_CURRENT_SOURCE_DIR}/foxglove/decode_check.js"
  SATYRR_WIRE_MSG_DIR="${SATYRR_WIRE_MSG_DIR}"
  SATYRR_WIRE_PACKAGE="${SATYRR_WIRE_PACKAGE}")
set_tests_properties(ros2_wire_decode_test PROPERTIES FIXTURES_REQUIRED ros2_conformance_node_modules)
