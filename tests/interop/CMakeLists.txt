# Interoperability with a DDS client no one here wrote: a CycloneDDS C program whose types
# idlc (Debian's cyclonedds-tools) generates from the project's own idl/ files, against the
# real robot_agent. Facts about type names and data representation: README.md here.
enable_language(C)
find_package(CycloneDDS 0.10 REQUIRED)

# The same IDL files the agents are built from (idl/CMakeLists.txt's list), never a copy.
get_directory_property(idl_names DIRECTORY ${PROJECT_SOURCE_DIR}/idl DEFINITION idl_names)
set(interop_idl_files)
foreach(stem IN LISTS idl_names)
  list(APPEND interop_idl_files ${PROJECT_SOURCE_DIR}/idl/${stem}.idl)
endforeach()
idlc_generate(TARGET satyrr_cyclone_idl FILES ${interop_idl_files} INCLUDES ${PROJECT_SOURCE_DIR}/idl)

# Generated C compiled once, without our -Werror (like the fastddsgen code).
add_library(satyrr_cyclone_msgs STATIC)
target_link_libraries(satyrr_cyclone_msgs PRIVATE satyrr_cyclone_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(satyrr_cyclone_msgs SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

# Samples with every field set (wire layout test, bench/wire).
add_library(satyrr_wire_samples INTERFACE)
target_include_directories(satyrr_wire_samples INTERFACE include)
target_link_libraries(satyrr_wire_samples INTERFACE satyrr::idl)

# Both generators agree on the type names and the bytes; the plain-CDR sizes are pinned.
satyrr_add_gtest(wire_layout_test SOURCES wire_layout_test.cpp
                 LIBS satyrr::idl satyrr_cyclone_msgs satyrr_wire_samples LABELS unit)

add_executable(satyrr_cyclone_client cyclone_client/main.c cyclone_client/drive_plan.c cyclone_client/qos.c)
target_link_libraries(satyrr_cyclone_client PRIVATE satyrr_cyclone_msgs Threads::Threads m satyrr::warnings)
set_target_properties(satyrr_cyclone_client PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

# The real robot_agent and the client as processes (satyrr_agent_test: tests/loopback).
satyrr_agent_test(cyclone_client_drives_robot_test 130 SOURCES cyclone_client_drives_robot_test.cpp
                  LABELS loopback TIMEOUT 200)
target_compile_definitions(cyclone_client_drives_robot_test PRIVATE
  SATYRR_CYCLONE_CLIENT="$<TARGET_FILE:satyrr_cyclone_client>")
add_dependencies(cyclone_client_drives_robot_test satyrr_cyclone_client)
# Rates of a real-time stream are measured here: run alone, not beside another process test.
set_tests_properties(cyclone_client_drives_robot_test PROPERTIES RUN_SERIAL TRUE)

# Every IDL type is explicitly @final and idlc has nothing to warn about.
find_program(SATYRR_IDLC idlc REQUIRED)
add_test(NAME idl_types_are_final_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/idl_types_are_final_test.sh ${SATYRR_IDLC} ${PROJECT_SOURCE_DIR}/idl
                 ${CMAKE_CURRENT_BINARY_DIR}/idl_final_check)
set_tests_properties(idl_types_are_final_test PROPERTIES LABELS unit TIMEOUT 30)
