# deploy: host check program, install layout (binaries, /etc/satyrr configs, systemd units,
# CAN bring-up) and the Debian package (packaging/SatyrrPackaging.cmake, included last).
#   cmake --install build --prefix /usr         the layout the package has
#   DESTDIR=/scratch cmake --install build      the same below a scratch root
# Configs go to the absolute /etc/satyrr (the agents' default -c path) whatever the prefix.
add_subdirectory(host_check)

include(GNUInstallDirs)
set(SATYRR_INSTALL_CONFDIR "/etc/satyrr" CACHE PATH "Where the configs are installed (absolute)")
set(SATYRR_INSTALL_UNITDIR "lib/systemd/system" CACHE STRING "systemd system units, below the prefix")
set(SATYRR_INSTALL_LIBEXECDIR "${CMAKE_INSTALL_LIBEXECDIR}/satyrr")
set(SATYRR_INSTALL_DOCDIR "${CMAKE_INSTALL_DATAROOTDIR}/doc/satyrr")

install(TARGETS robot_agent hmi_agent satyrr_host_check RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS can/satyrr-can-up DESTINATION ${SATYRR_INSTALL_LIBEXECDIR})
# The DDS Security PKI tool (run on the provisioning machine; DEPLOYMENT.md).
install(PROGRAMS security/satyrr-pki DESTINATION ${CMAKE_INSTALL_BINDIR})
# The topic table it reads (idl/topics.tsv: every topic, its protection and its roles).
install(FILES ${PROJECT_SOURCE_DIR}/idl/topics.tsv DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/satyrr)
# Recording (recorder/, README "Recording"): the recorder, the bag tool and the plot script
# (which finds satyrr_bag beside itself).
install(TARGETS satyrr_record satyrr_bag RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS ${PROJECT_BINARY_DIR}/recorder/tools/satyrr_plot DESTINATION ${CMAKE_INSTALL_BINDIR})
# The live web monitor (monitor/; its charts use Debian's libjs-dygraphs, a package dependency)
# and its unit satyrr-monitor.service (not enabled by the package).
install(TARGETS satyrr_monitor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Configs (conffiles in the package): hardware defaults, simulation profile, DDS profiles.
install(FILES packaging/etc/robot.yaml packaging/etc/hmi.yaml packaging/etc/hmi_devices.yaml can/can.conf
              config/robot_model.yaml packaging/etc/monitor.yaml packaging/etc/recorder.yaml packaging/etc/replay.yaml
        DESTINATION ${SATYRR_INSTALL_CONFDIR})
install(FILES config/pilots/pilot_a.yaml config/pilots/pilot_b.yaml DESTINATION ${SATYRR_INSTALL_CONFDIR}/pilots)
install(FILES config/sim/robot.yaml config/sim/hmi.yaml config/hmi_devices.yaml DESTINATION ${SATYRR_INSTALL_CONFDIR}/sim)
install(FILES dds/satyrr_profiles.xml DESTINATION ${SATYRR_INSTALL_CONFDIR}/dds)

# systemd units: their paths follow the prefix used at install time (cpack: /usr), so they
# are filled in by the install step itself rather than at configure time.
foreach(unit satyrr-robot-agent.service satyrr-hmi-agent.service satyrr-monitor.service satyrr-can@.service)
  install(CODE "
    set(BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
    set(LIBEXECDIR \"\${CMAKE_INSTALL_PREFIX}/${SATYRR_INSTALL_LIBEXECDIR}\")
    set(DOCDIR \"\${CMAKE_INSTALL_PREFIX}/${SATYRR_INSTALL_DOCDIR}\")
    set(dest \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${SATYRR_INSTALL_UNITDIR}/${unit}\")
    message(STATUS \"Installing: \${dest}\")
    configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/systemd/${unit}.in\" \"\${dest}\" @ONLY)
    file(CHMOD \"\${dest}\" PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)")
endforeach()
install(FILES packaging/satyrr.sysusers DESTINATION lib/sysusers.d RENAME satyrr.conf)
install(FILES DEPLOYMENT.md DESTINATION ${SATYRR_INSTALL_DOCDIR})
install(FILES systemd/cpu-affinity.conf DESTINATION ${SATYRR_INSTALL_DOCDIR}/examples)
