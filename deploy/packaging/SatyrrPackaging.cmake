# Debian package of the whole installation: `cpack --config build/CPackConfig.cmake`
# (or `cmake --build build --target package`) -> satyrr_<version>_<arch>.deb;
# on a robot or HMI computer `apt install ./satyrr_*.deb` is the whole installation.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME satyrr)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "SATYRR lab")
set(CPACK_PACKAGE_CONTACT "SATYRR lab <satyrr@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "SATYRR teleoperation middleware: robot and HMI agents over Fast DDS")
set(CPACK_PACKAGE_DESCRIPTION "robot_agent and hmi_agent as systemd services on two real-time
computers, the satyrr_host_check readiness check, the satyrr-pki DDS Security tool, CAN bring-up,
the recorder and bag tools (satyrr_record, satyrr_bag, satyrr_plot), the live web monitor
(satyrr_monitor, unit satyrr-monitor, not enabled), Fast DDS profiles and the
hardware and simulation configs under /etc/satyrr.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# The runtime libraries (libfastrtps2.9, libfastcdr1, libyaml-cpp0.7, libstdc++6, ...) come
# from dpkg-shlibdeps; the tools the scripts and units call are listed here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# openssl: satyrr-pki; libjs-dygraphs: satyrr_monitor's charts (/usr/share/javascript/dygraphs).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "iproute2, systemd, openssl, libjs-dygraphs")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-matplotlib")  # satyrr_plot
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "chrony | linuxptp, linux-image-rt-amd64, fastddstools")
set(CPACK_STRIP_FILES TRUE)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)

# Every file under /etc is a conffile: dpkg keeps the administrator's edits on upgrade.
set(_satyrr_conffiles
    /etc/satyrr/robot.yaml /etc/satyrr/robot_model.yaml /etc/satyrr/hmi.yaml /etc/satyrr/hmi_devices.yaml
    /etc/satyrr/pilots/pilot_a.yaml /etc/satyrr/pilots/pilot_b.yaml /etc/satyrr/can.conf
    /etc/satyrr/sim/robot.yaml /etc/satyrr/sim/hmi.yaml /etc/satyrr/sim/hmi_devices.yaml
    /etc/satyrr/dds/satyrr_profiles.xml /etc/satyrr/monitor.yaml /etc/satyrr/recorder.yaml /etc/satyrr/replay.yaml)
list(JOIN _satyrr_conffiles "\n" _satyrr_conffiles_text)
file(WRITE ${CMAKE_BINARY_DIR}/deploy/packaging/conffiles "${_satyrr_conffiles_text}\n")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${CMAKE_BINARY_DIR}/deploy/packaging/conffiles
    ${CMAKE_CURRENT_LIST_DIR}/postinst ${CMAKE_CURRENT_LIST_DIR}/prerm ${CMAKE_CURRENT_LIST_DIR}/postrm)
include(CPack)
