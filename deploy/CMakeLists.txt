# deploy: host check program, install layout (binaries, /etc/satyrr configs, systemd units,
# CAN bring-up) and the Debian package (packaging/SatyrrPackaging.cmake, included last).
add_subdirectory(host_check)
