# Architecture checks (label unit), on the build's own link graph and on the sources:
#  - the pure cores reach neither yaml-cpp, Fast DDS nor the OS/real-time library
#    (satyrr::os: clocks, loop timer, SCHED_FIFO/mlockall, pthread), through any link, and
#    no file of a core or of anything it links includes their headers, nor the file and socket
#    headers (<fstream>, <filesystem>, <fcntl.h>, <unistd.h>, <sys/stat.h>, <sys/socket.h>,
#    <netinet/...>, <linux/can.h>, ...: files are the edges' and satyrr::robot_persistence's,
#    e.g. the e-stop latch store and the run marker; sockets are the io rooms');
#  - nothing in hmi_agent/ links or includes robot_agent/ code.
# The graph is written at generate time (file(GENERATE), after every directory is configured)
# with CMake's own LINK_LIBRARIES / INTERFACE_LINK_LIBRARIES of every target.
add_library(satyrr_architecture_check_lib STATIC architecture_check.cpp)
target_include_directories(satyrr_architecture_check_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(satyrr_architecture_check_lib PRIVATE satyrr::warnings)
add_executable(satyrr_architecture_check architecture_check_main.cpp)
target_link_libraries(satyrr_architecture_check PRIVATE satyrr_architecture_check_lib satyrr::warnings)

set(SATYRR_ARCHITECTURE_GRAPH ${CMAKE_CURRENT_BINARY_DIR}/link_graph.txt)

# Writes the graph file (global property SATYRR_ARCHITECTURE_GRAPH) for every target of the
# build and every imported target visible at the top level. Deferred to the end of the
# top-level directory, so targets (and links) defined after tests/ are in it too.
set_property(GLOBAL PROPERTY SATYRR_ARCHITECTURE_GRAPH ${SATYRR_ARCHITECTURE_GRAPH})
function(satyrr_write_architecture_graph)
  get_property(out GLOBAL PROPERTY SATYRR_ARCHITECTURE_GRAPH)
  set(targets "")
  set(imported "")
  set(dirs ${PROJECT_SOURCE_DIR})
  while(dirs)
    list(POP_FRONT dirs d)
    get_property(t DIRECTORY ${d} PROPERTY BUILDSYSTEM_TARGETS)
    get_property(i DIRECTORY ${d} PROPERTY IMPORTED_TARGETS)
    get_property(s DIRECTORY ${d} PROPERTY SUBDIRECTORIES)
    list(APPEND targets ${t})
    list(APPEND imported ${i})
    list(APPEND dirs ${s})
  endwhile()
  set(content "")
  set(aliases "")
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "UTILITY")
      continue()
    endif()
    get_target_property(dir ${t} SOURCE_DIR)
    string(APPEND content "target\t${t}\t${type}\ndir\t${t}\t${dir}\n")
    string(APPEND content "interface\t${t}\t$<TARGET_PROPERTY:${t},INTERFACE_LINK_LIBRARIES>\n")
    get_target_property(raw_links ${t} INTERFACE_LINK_LIBRARIES)
    if(NOT type STREQUAL "INTERFACE_LIBRARY")
      string(APPEND content "link\t${t}\t$<TARGET_PROPERTY:${t},LINK_LIBRARIES>\n")
      get_target_property(own_links ${t} LINK_LIBRARIES)
      list(APPEND raw_links ${own_links})
      get_target_property(sources ${t} SOURCES)
      set(abs "")
      foreach(src IN LISTS sources)
        if(NOT IS_ABSOLUTE "${src}")
          set(src "${dir}/${src}")
        endif()
        list(APPEND abs "${src}")
      endforeach()
      string(APPEND content "sources\t${t}\t${abs}\n")
    endif()
    get_target_property(includes ${t} INTERFACE_INCLUDE_DIRECTORIES)
    if(includes)
      string(APPEND content "includes\t${t}\t${includes}\n")
    endif()
    # ALIAS targets are in no directory's target list: find the ones used in links.
    foreach(dep IN LISTS raw_links)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      if(dep MATCHES "::" AND TARGET "${dep}")
        get_target_property(real "${dep}" ALIASED_TARGET)
        if(real)
          list(APPEND aliases "alias\t${dep}\t${real}\n")
        endif()
      endif()
    endforeach()
  endforeach()
  foreach(t IN LISTS imported)
    if(TARGET ${t})
      string(APPEND content "target\t${t}\tIMPORTED\n")
      string(APPEND content "interface\t${t}\t$<TARGET_PROPERTY:${t},INTERFACE_LINK_LIBRARIES>\n")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES aliases)
  list(JOIN aliases "" alias_text)
  file(GENERATE OUTPUT ${out} CONTENT "${content}${alias_text}")
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL satyrr_write_architecture_graph)

# The rules. Cores: the pure libraries (plain structs in and out, no I/O).
set(_cores satyrr_common satyrr_topics satyrr_link satyrr_peers satyrr_monitor_core satyrr_robot_control satyrr_robot_safety
           satyrr_robot_sim satyrr_robot_loop satyrr_robot_core satyrr_robot_devices satyrr_hmi_loop satyrr_hmi_devices
           satyrr_hmi_core satyrr_hmi_sim satyrr_bag_schema satyrr_experiment_core)
set(_forbidden_links yaml-cpp satyrr_config fastrtps fastcdr satyrr_idl satyrr_hello_idl satyrr_dds satyrr_agent
                     satyrr_agent_wire satyrr_os satyrr_robot_sim_mujoco mujoco::mujoco
                     Threads::Threads)
set(_forbidden_includes yaml-cpp/ fastdds/ mujoco/ fastrtps/ fastcdr/ satyrr_msgs/ satyrr_hello/ satyrr/dds/ satyrr/agent/ *_yaml.hpp
                        satyrr/common/config_reader.hpp satyrr/common/clock.hpp satyrr/common/loop_timer.hpp
                        satyrr/common/realtime.hpp satyrr/common/unique_fd.hpp
                        thread mutex condition_variable chrono ctime time.h pthread.h sched.h sys/mman.h
                        fstream filesystem fcntl.h unistd.h sys/stat.h dirent.h
                        sys/socket.h sys/un.h netinet/ arpa/ sys/ioctl.h poll.h termios.h linux/can.h net/if.h)
set(_rules "")
foreach(c IN LISTS _cores)
  list(APPEND _rules --core ${c})
endforeach()
foreach(l IN LISTS _forbidden_links)
  list(APPEND _rules --forbid-link ${l})
endforeach()
foreach(i IN LISTS _forbidden_includes)
  list(APPEND _rules --forbid-include ${i})
endforeach()

add_test(NAME cores_reach_no_yaml_dds_or_os_code_test
         COMMAND satyrr_architecture_check --graph ${SATYRR_ARCHITECTURE_GRAPH} ${_rules})
add_test(NAME hmi_agent_uses_no_robot_agent_code_test
         COMMAND satyrr_architecture_check --graph ${SATYRR_ARCHITECTURE_GRAPH}
                 --separate ${PROJECT_SOURCE_DIR}/hmi_agent ${PROJECT_SOURCE_DIR}/robot_agent)
set_tests_properties(cores_reach_no_yaml_dds_or_os_code_test hmi_agent_uses_no_robot_agent_code_test
                     PROPERTIES LABELS unit TIMEOUT 30)

# Positive control: the checker finds each kind of violation in a bad tree and none in a clean
# one, and the program exits non-zero on the bad one.
satyrr_add_gtest(architecture_check_test SOURCES architecture_check_test.cpp LIBS satyrr_architecture_check_lib
                 LABELS unit TIMEOUT 30)
target_compile_definitions(architecture_check_test PRIVATE
  SATYRR_ARCHITECTURE_CHECK="$<TARGET_FILE:satyrr_architecture_check>")
add_dependencies(architecture_check_test satyrr_architecture_check)
