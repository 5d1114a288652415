# Serialised size and codec time of TeleopCommand and RobotState: Fast DDS's generated
# PubSubTypes and CycloneDDS's idlc-generated ops (types from tests/interop, built from idl/).
add_executable(wire_codec_bench wire_codec_bench.cpp)
target_link_libraries(wire_codec_bench PRIVATE satyrr::idl satyrr_cyclone_msgs satyrr_wire_samples satyrr::common satyrr::os
                      satyrr::warnings)
