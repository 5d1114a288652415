#!/bin/bash
# The packaged unit files pass `systemd-analyze verify` with no complaint about them.
# verify checks that Exec binaries exist, so the units are checked with their /usr paths
# pointing into the scratch root the package was unpacked into.
#   systemd_units_verify_test.sh PKG_DIR
source "$(dirname "$0")/lib.sh"
root="$1/root"
if ! command -v systemd-analyze >/dev/null; then
  echo "SKIP: systemd-analyze not installed (deploy/install-deps.sh installs package systemd)"
  exit 77
fi
work="$1/units-verify"; rm -rf "$work"; mkdir -p "$work"
units=()
for unit in "$root"/usr/lib/systemd/system/*.service; do
  sed -E "s#^(Exec[A-Za-z]+=)/usr/#\1$root/usr/#" "$unit" > "$work/$(basename "$unit")"
  units+=("$work/$(basename "$unit")")
done
[ ${#units[@]} -eq 4 ] || fail "expected 4 units, found ${#units[@]}"
set +e
out=$(cd "$work" && SYSTEMD_LOG_LEVEL=warning systemd-analyze verify "${units[@]}" 2>&1)
rc=$?
set -e
echo "$out"
[ $rc -eq 0 ] || fail "systemd-analyze verify exited $rc"
# verify exits 0 on ignored lines ("Failed to parse ..., ignoring"): any word about our units fails.
if echo "$out" | grep -q 'satyrr'; then fail "systemd-analyze verify complained about the units"; fi
for key in Type=notify WatchdogSec= LimitRTPRIO= LimitMEMLOCK=infinity LimitRTTIME= Restart=on-failure \
           After=network-online.target; do
  grep -q "^$key" "$root/usr/lib/systemd/system/satyrr-robot-agent.service" || fail "robot unit lacks $key"
  grep -q "^$key" "$root/usr/lib/systemd/system/satyrr-hmi-agent.service" || fail "hmi unit lacks $key"
done
grep -q '^After=.*satyrr-can@can0.service' "$root/usr/lib/systemd/system/satyrr-robot-agent.service" \
  || fail "robot unit is not ordered after the CAN interface"
if command -v systemd-sysusers >/dev/null; then
  systemd-sysusers --dry-run --root="$work" "$root/usr/lib/sysusers.d/satyrr.conf" >"$work/sysusers.log" 2>&1 \
    || { cat "$work/sysusers.log"; fail "sysusers file rejected"; }
fi
note "units verified: ${units[*]##*/}"
