#!/bin/bash
# The paper's experiment 1 in simulation (experiment/, satyrr_experiment): pilot A, the 8
# combinations of input (HMI, joystick) x mapping (velocity, acceleration) x course
# (straight line, 3-cone weave), each until RUNS successful runs; writes DIR/report.md with
# the results table, the paper's figures beside it and the plots (paths.png, single_run.png,
# ct.png from satyrr_plot --experiment), plus results.csv, runs.csv and per-run traces.
#   deploy/run-experiment.sh [DIR] [RUNS]     (default /tmp/satyrr-experiment-XXXXXX, 10)
#   PRESET=paper-exp2 deploy/run-experiment.sh DIR    experiment 2 instead
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-$(mktemp -d /tmp/satyrr-experiment-XXXXXX)}
runs=${2:-10}
preset=${PRESET:-paper-exp1}
deploy/build.sh
build/experiment/satyrr_experiment --preset "$preset" --runs "$runs" --out "$out" --oscillation
build/recorder/tools/satyrr_plot --experiment "$out"
echo "satyrr experiment: $out/report.md"
