#!/bin/bash
# satyrr_host_check against fake /proc and /sys trees: exit 0 for a ready machine (PREEMPT_RT,
# throttling off, isolated CPUs, performance governor, chrony synchronised) and exit 1 for a
# machine that is not, naming each failed check. Live probes are off (--no-probes): they
# describe the real machine, not the fake one.
#   host_check_fake_machine_test.sh HOST_CHECK WORK_DIR
source "$(dirname "$0")/lib.sh"
check="$1"; work="$2"
rm -rf "$work"; mkdir -p "$work"

# fake_machine DIR VERSION REALTIME RT_RUNTIME ISOLATED GOVERNOR
fake_machine() {
  local d="$1"
  mkdir -p "$d/proc/sys/kernel" "$d/sys/kernel" "$d/sys/devices/system/cpu"
  echo "$2" > "$d/proc/sys/kernel/version"
  [ -z "$3" ] || echo "$3" > "$d/sys/kernel/realtime"
  echo "$4" > "$d/proc/sys/kernel/sched_rt_runtime_us"
  echo 1000000 > "$d/proc/sys/kernel/sched_rt_period_us"
  echo "$5" > "$d/sys/devices/system/cpu/isolated"
  for cpu in 0 1 2 3; do
    mkdir -p "$d/sys/devices/system/cpu/cpu$cpu/cpufreq"
    echo "$6" > "$d/sys/devices/system/cpu/cpu$cpu/cpufreq/scaling_governor"
  done
}
fake_machine "$work/ready" "#1 SMP PREEMPT_RT Debian 6.1.0-rt" 1 -1 3 performance
fake_machine "$work/not_ready" "#1 SMP Debian 6.1.0" "" 950000 "" powersave
cat > "$work/chrony_synced.txt" <<'TXT'
Reference ID    : 0A0A0001 (10.10.0.1)
Stratum         : 4
System time     : 0.000003100 seconds fast of NTP time
RMS offset      : 0.000004000 seconds
Leap status     : Normal
TXT
cat > "$work/chrony_unsynced.txt" <<'TXT'
Reference ID    : 00000000 ()
Stratum         : 0
System time     : 0.000000000 seconds fast of NTP time
Leap status     : Not synchronised
TXT

run() {  # run NAME EXPECTED_RC ARGS...
  local name="$1" want="$2"; shift 2
  set +e
  "$check" "$@" >"$work/$name.out" 2>&1
  local rc=$?
  set -e
  cat "$work/$name.out"
  [ $rc -eq "$want" ] || fail "$name: exit status $rc, expected $want"
}

run ready 0 --root "$work/ready" --no-probes --clock chrony --chrony-tracking-file "$work/chrony_synced.txt" \
  --require-preempt-rt --require-isolated-cpus
grep -q '^RESULT: READY (0 FAIL, 0 WARN)' "$work/ready.out" || fail "ready machine: not a clean READY"
grep -q '^PASS  kernel preemption  PREEMPT_RT' "$work/ready.out" || fail "ready machine: PREEMPT_RT not seen"
grep -q '^PASS  clock sync .*offset +3.1 us' "$work/ready.out" || fail "ready machine: clock offset not parsed"

run not_ready 1 --root "$work/not_ready" --no-probes --clock chrony --chrony-tracking-file "$work/chrony_unsynced.txt"
for line in '^FAIL  kernel preemption' '^WARN  rt throttling' '^WARN  isolated cpus' '^WARN  cpu governor .*cpu0:powersave' \
            '^FAIL  clock sync .*not synchronised' '^RESULT: NOT READY (2 FAIL, 3 WARN)'; do
  grep -q "$line" "$work/not_ready.out" || fail "not-ready machine: no line matching '$line'"
done

# Thresholds are configurable: an RT kernel is demanded, a missing clock daemon tolerated.
run dynamic 1 --root "$work/not_ready" --no-probes --clock none --require-preempt-rt
run bad_option 2 --no-such-option

# And on this real machine: live probes and a short jitter measurement; ready or not, the
# report must carry the measured figures (exit 2 would be a usage error).
set +e
"$check" --duration 0.5 --clock-sync-optional >"$work/live.out" 2>&1
rc=$?
set -e
cat "$work/live.out"
[ $rc -eq 0 ] || [ $rc -eq 1 ] || fail "live run: exit status $rc"
grep -Eq '^(PASS|WARN|FAIL)  timer jitter       p50 [0-9.]+ us, p99 [0-9.]+ us, max [0-9.]+ us over 500 wake-ups' "$work/live.out" \
  || fail "live run: no measured jitter line"
note "ready machine exits 0, not-ready machine exits 1, live report printed"
