#!/bin/bash
# The packaged agent units are hardened (issue 14): `systemd-analyze security --offline=yes`
# rates each at or below the threshold (exit status non-zero above it), and the directives the
# design names are there. Before the hardening both units scored 9.2 UNSAFE; with it 1.9 OK.
# THRESHOLD is systemd's integer scale, tenths of the printed level (0..100): 20 = 2.0.
#   systemd_units_exposure_test.sh PKG_DIR THRESHOLD
source "$(dirname "$0")/lib.sh"
root="$1/root"; threshold="$2"
if ! command -v systemd-analyze >/dev/null; then
  echo "SKIP: systemd-analyze not installed (deploy/install-deps.sh installs package systemd)"
  exit 77
fi
units="$root/usr/lib/systemd/system"
for name in satyrr-robot-agent satyrr-hmi-agent; do
  unit="$units/$name.service"
  expect_file "$unit"
  set +e
  out=$(systemd-analyze security --offline=yes --threshold="$threshold" "$unit" 2>&1)
  rc=$?
  set -e
  level=$(echo "$out" | sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p')
  note "$name: exposure $level (threshold $threshold/10)"
  [ -n "$level" ] || { echo "$out"; fail "$name: no exposure level in the output of systemd-analyze security"; }
  [ $rc -eq 0 ] || { echo "$out" | grep '✗'; fail "$name: exposure $level above $threshold"; }
  for key in NoNewPrivileges=yes ProtectSystem=strict "ReadWritePaths=/var/lib/satyrr /run/satyrr" ProtectHome=yes \
             PrivateTmp=yes "RestrictAddressFamilies=AF_UNIX AF_INET AF_INET6 AF_CAN AF_NETLINK" \
             "CapabilityBoundingSet=" UMask=0077 LimitRTPRIO=99 LimitMEMLOCK=infinity User=satyrr; do
    grep -qx "$key" "$unit" || fail "$name lacks $key"
  done
  # SCHED_FIFO must stay possible (RLIMIT_RTPRIO, no capability): RestrictRealtime would forbid it.
  if grep -q '^RestrictRealtime=yes' "$unit"; then fail "$name: RestrictRealtime=yes forbids the SCHED_FIFO loop"; fi
done
# The monitor (issue 17): no real-time rights, no device, nothing writable, at or below the
# same threshold.
unit="$units/satyrr-monitor.service"
expect_file "$unit"
set +e
out=$(systemd-analyze security --offline=yes --threshold="$threshold" "$unit" 2>&1)
rc=$?
set -e
level=$(echo "$out" | sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p')
note "satyrr-monitor: exposure $level (threshold $threshold/10)"
[ -n "$level" ] || { echo "$out"; fail "satyrr-monitor: no exposure level in the output of systemd-analyze security"; }
[ $rc -eq 0 ] || { echo "$out" | grep '✗'; fail "satyrr-monitor: exposure $level above $threshold"; }
for key in NoNewPrivileges=yes ProtectSystem=strict ProtectHome=yes PrivateTmp=yes PrivateDevices=yes \
           "RestrictAddressFamilies=AF_UNIX AF_INET AF_INET6 AF_NETLINK" "CapabilityBoundingSet=" UMask=0077 \
           RestrictRealtime=yes User=satyrr; do
  grep -qx "$key" "$unit" || fail "satyrr-monitor lacks $key"
done
if grep -q '^ReadWritePaths=' "$unit"; then fail "satyrr-monitor needs no writable path"; fi
