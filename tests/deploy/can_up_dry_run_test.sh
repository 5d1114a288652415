#!/bin/bash
# satyrr-can-up issues the ip commands that bring a CAN interface up at the configured
# bitrate, and refuses bad settings before touching anything.
#   can_up_dry_run_test.sh SATYRR_CAN_UP
source "$(dirname "$0")/lib.sh"
up="$1"
out=$(SATYRR_CAN_DRY_RUN=1 "$up" can0)
want="ip link set can0 down
ip link set can0 type can bitrate 1000000 restart-ms 100
ip link set can0 txqueuelen 128
ip link set can0 up"
[ "$out" = "$want" ] || fail "default bring-up: got
$out"
out=$(SATYRR_CAN_DRY_RUN=1 SATYRR_CAN_BITRATE=500000 SATYRR_CAN_RESTART_MS=0 SATYRR_CAN_TXQUEUELEN=1000 "$up" can1)
[[ "$out" == *"ip link set can1 type can bitrate 500000 restart-ms 0"* ]] || fail "configured bitrate not used: $out"
[[ "$out" == *"ip link set can1 txqueuelen 1000"* ]] || fail "configured txqueuelen not used: $out"
[ "$(SATYRR_CAN_DRY_RUN=1 "$up" --down can0)" = "ip link set can0 down" ] || fail "--down"
for bad in "SATYRR_CAN_BITRATE=1e6" "SATYRR_CAN_BITRATE=100" "SATYRR_CAN_TXQUEUELEN=-1"; do
  if env SATYRR_CAN_DRY_RUN=1 "$bad" "$up" can0 >/dev/null 2>&1; then fail "accepted $bad"; fi
done
if SATYRR_CAN_DRY_RUN=1 "$up" 'can0;reboot' >/dev/null 2>&1; then fail "accepted a bad interface name"; fi
if SATYRR_CAN_WAIT_S=0 "$up" satyrr_no_such_can >/dev/null 2>&1; then fail "brought up a missing interface"; fi
note "CAN bring-up commands as configured"
