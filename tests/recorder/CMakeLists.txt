# Recording (recorder/): bags, the IDL decoder, CSV export, the plot script (unit), and the
# recorder, bag tool and replay with both agents as processes (loopback, domains 175-184).
satyrr_add_gtest(idl_schema_test SOURCES idl_schema_test.cpp LIBS satyrr::bag_schema LABELS unit)
satyrr_add_gtest(bag_writer_test SOURCES bag_writer_test.cpp LIBS satyrr::recorder satyrr::test_support LABELS unit)
satyrr_add_gtest(csv_export_round_trip_test SOURCES csv_export_round_trip_test.cpp
                 LIBS satyrr::bag_analysis satyrr::recorder_dds satyrr::test_support LABELS unit)
# The agents' feed of their own recording (RecordTap) with the allocation counter linked in.
satyrr_add_gtest(record_tap_test SOURCES record_tap_test.cpp
                 LIBS satyrr::recorder satyrr::recorder_dds satyrr::alloc_counter satyrr::test_support LABELS unit)
satyrr_add_gtest(replay_plan_test SOURCES replay_plan_test.cpp LIBS satyrr::replay LABELS unit)
satyrr_add_gtest(recording_config_test SOURCES recording_config_test.cpp LIBS satyrr::agent LABELS unit)
# Runs recorder/tools/satyrr_plot (python3-matplotlib) on a bag made here.
satyrr_add_gtest(satyrr_plot_writes_pngs_test SOURCES satyrr_plot_writes_pngs_test.cpp
                 LIBS satyrr::recorder_dds satyrr::test_support LABELS unit TIMEOUT 180)
target_compile_definitions(satyrr_plot_writes_pngs_test PRIVATE
  SATYRR_PLOT="${PROJECT_BINARY_DIR}/recorder/tools/satyrr_plot" SATYRR_BAG="$<TARGET_FILE:satyrr_bag>")
add_dependencies(satyrr_plot_writes_pngs_test satyrr_bag)

# Process tests: the recorder and the bag tool beside both agents.
function(satyrr_recording_test name domain_id)
  cmake_parse_arguments(A "" "TIMEOUT" "SOURCES" ${ARGN})
  satyrr_add_gtest(${name} SOURCES ${A_SOURCES} LIBS satyrr::test_support satyrr::bag_analysis yaml-cpp
                   LABELS loopback TIMEOUT ${A_TIMEOUT})
  target_compile_definitions(${name} PRIVATE
    SATYRR_TEST_DOMAIN_ID=${domain_id}
    SATYRR_ROBOT_AGENT="$<TARGET_FILE:robot_agent>"
    SATYRR_HMI_AGENT="$<TARGET_FILE:hmi_agent>"
    SATYRR_RECORD="$<TARGET_FILE:satyrr_record>"
    SATYRR_BAG="$<TARGET_FILE:satyrr_bag>"
    SATYRR_CONFIG_DIR="${PROJECT_SOURCE_DIR}/deploy/config"
    SATYRR_PROFILES_FILE="${PROJECT_SOURCE_DIR}/deploy/dds/satyrr_profiles.xml")
  add_dependencies(${name} robot_agent hmi_agent satyrr_record satyrr_bag)
endfunction()
satyrr_recording_test(recording_of_loopback_teleoperation_test 175 SOURCES recording_of_loopback_teleoperation_test.cpp
                      TIMEOUT 120)
satyrr_recording_test(recorder_kill_9_leaves_readable_bag_test 176 SOURCES recorder_kill_9_leaves_readable_bag_test.cpp
                      TIMEOUT 90)
# Domains 177 (recorded drive) and 178 (the replay into a fresh robot).
satyrr_recording_test(replay_reproduces_recorded_drive_test 177 SOURCES replay_reproduces_recorded_drive_test.cpp
                      TIMEOUT 180)
# Mounts a tmpfs in its own mount namespace: root, like the fault tests.
satyrr_recording_test(recorder_disk_full_stops_recording_test 179 SOURCES recorder_disk_full_stops_recording_test.cpp
                      TIMEOUT 90)
satyrr_recording_test(agents_record_when_enabled_test 180 SOURCES agents_record_when_enabled_test.cpp TIMEOUT 90)
