satyrr_add_gtest(common_unit_tests
  SOURCES config_reader_test.cpp field_check_test.cpp histogram_test.cpp latest_slot_test.cpp loop_timer_test.cpp
          unique_fd_test.cpp passivity_port_test.cpp
  LIBS satyrr::common satyrr::config satyrr::os
  LABELS unit
  TIMEOUT 30)

# The topic table: its rows, their QoS profiles and types, no topic-name literal elsewhere.
satyrr_add_gtest(topic_table_test SOURCES topic_table_test.cpp LIBS satyrr::topics satyrr::idl satyrr::hello_idl
                 LABELS unit TIMEOUT 30)
target_compile_definitions(topic_table_test PRIVATE SATYRR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Its own process: Fast DDS's log thread is a process-wide singleton.
satyrr_add_gtest(dds_setup_thread_test SOURCES dds_setup_thread_test.cpp LIBS satyrr::agent LABELS unit TIMEOUT 30)

# The agents' 80-column status line (pure).
satyrr_add_gtest(status_line_test SOURCES status_line_test.cpp LIBS satyrr::agent LABELS unit TIMEOUT 30)
# The peer's LinkStats as the status line and the summary show them.
satyrr_add_gtest(peer_link_view_test SOURCES peer_link_view_test.cpp LIBS satyrr::agent_wire LABELS unit TIMEOUT 30)
