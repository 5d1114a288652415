# satyrr::dds — Fast DDS participant from XML profiles, YAML overrides, arrival listeners,
# per-topic counts of undecodable samples, DDS Security (the builtin plugins' properties,
# certificate validity via libcrypto). Generic over the generated types: no IDL here.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(satyrr_dds STATIC src/dds_config.cpp src/log_thread.cpp src/participant.cpp src/security_config.cpp
                              src/certificate_validity.cpp)
target_include_directories(satyrr_dds PUBLIC include)
target_link_libraries(satyrr_dds PUBLIC satyrr::common satyrr::config satyrr::topics fastrtps fastcdr PRIVATE OpenSSL::Crypto satyrr::warnings)
add_library(satyrr::dds ALIAS satyrr_dds)
