#!/bin/bash
# The package holds exactly the expected files, marks every /etc file as a conffile, depends
# on the runtime libraries, and its units point at binaries the package itself installs.
#   package_contents_test.sh PKG_DIR EXPECTED_FILES
source "$(dirname "$0")/lib.sh"
pkg="$1/satyrr.deb"; root="$1/root"; expected="$2"
expect_file "$pkg"

actual=$(dpkg-deb -c "$pkg" | awk '$1 !~ /^d/ {print $NF}' | sed 's|^\./|/|' | sort)
want=$(grep -v '^#' "$expected" | sed '/^$/d' | sort)
if [ "$actual" != "$want" ]; then
  diff <(echo "$want") <(echo "$actual") >&2 || true
  fail "package file list differs from $expected (< expected, > actual)"
fi
note "file list: $(echo "$actual" | wc -l) files as expected"

conffiles=$(dpkg-deb -I "$pkg" conffiles | sort)
etc_files=$(echo "$actual" | grep '^/etc/' | sort)
[ "$conffiles" = "$etc_files" ] || fail "conffiles ($conffiles) are not exactly the /etc files ($etc_files)"

depends=$(dpkg-deb -f "$pkg" Depends)
for lib in libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libstdc++6 iproute2 libjs-dygraphs libsqlite3-0; do
  [[ "$depends" == *"$lib"* ]] || fail "Depends lacks $lib: $depends"
done
note "Depends: $depends"

for script in postinst prerm postrm; do
  dpkg-deb -I "$pkg" "$script" > "$1/$script" || fail "no $script"
  sh -n "$1/$script" || fail "$script has a shell syntax error"
done
# An upgrade never restarts a running agent (a robot agent restarted by the package would stop a
# balancing robot and start again without the operator): no restart in any maintainer script.
for script in postinst prerm postrm; do
  if grep -vE '^\s*(#|echo|")' "$1/$script" | grep -qE 'systemctl[^|;]*(restart|reload-or-restart|try-restart)|deb-systemd-invoke[^|;]*restart'; then
    fail "$script restarts a unit"
  fi
done
note "maintainer scripts restart no unit"

for unit in "$root"/usr/lib/systemd/system/*.service; do
  grep -E '^Exec(Start|Stop)=' "$unit" | sed -E 's/^Exec[A-Za-z]+=//; s/ .*//' | while read -r exe; do
    [ -x "$root$exe" ] || fail "$(basename "$unit") runs $exe, which the package does not install"
  done
done
grep -q '^ExecStart=/usr/bin/robot_agent -c /etc/satyrr/robot.yaml' "$root/usr/lib/systemd/system/satyrr-robot-agent.service" \
  || fail "robot unit does not start /usr/bin/robot_agent with /etc/satyrr/robot.yaml"
file "$root/usr/bin/robot_agent" | grep -q ELF || fail "robot_agent is not an ELF binary"
note "units point at packaged binaries"

# The monitor: its binary, its config and its unit, which the package does not enable (no
# [Install] symlink shipped, no enable in any maintainer script), reading what it serves from
# the dygraphs dependency's path.
monitor_unit="$root/usr/lib/systemd/system/satyrr-monitor.service"
grep -q '^ExecStart=/usr/bin/satyrr_monitor -c /etc/satyrr/monitor.yaml$' "$monitor_unit" \
  || fail "monitor unit does not start /usr/bin/satyrr_monitor with /etc/satyrr/monitor.yaml"
file "$root/usr/bin/satyrr_monitor" | grep -q ELF || fail "satyrr_monitor is not an ELF binary"
grep -q '^  dygraphs_dir: /usr/share/javascript/dygraphs' "$root/etc/satyrr/monitor.yaml" \
  || fail "/etc/satyrr/monitor.yaml does not read dygraphs from libjs-dygraphs' path"
grep -q '^  enabled: true' "$root/etc/satyrr/monitor.yaml" || fail "/etc/satyrr/monitor.yaml runs without DDS Security"
if dpkg-deb -c "$pkg" | grep -q 'wants/satyrr-monitor'; then fail "the package enables satyrr-monitor"; fi
for script in postinst prerm postrm; do
  if grep -vE '^\s*(#|echo|")' "$1/$script" | grep -qE '(systemctl|deb-systemd-helper)[^|;]*enable[^|;]*satyrr-monitor'; then
    fail "$script enables satyrr-monitor"
  fi
done
note "monitor packaged: binary, config, unit (not enabled)"
