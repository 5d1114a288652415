# Deployment: sd_notify, host check, Debian package, systemd units, installed agents.
satyrr_add_gtest(systemd_notify_test SOURCES systemd_notify_test.cpp LIBS satyrr::agent
                 LABELS unit TIMEOUT 30)
satyrr_add_gtest(host_check_core_test SOURCES host_check_core_test.cpp LIBS satyrr::host_check_core
                 LABELS unit TIMEOUT 30)
