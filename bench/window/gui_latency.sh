#!/usr/bin/env bash
# Timed run of the workbench's responsiveness (issue 5: "no frame over 100 ms in the GUI thread while 1e4
# spheres are simulated"). Runs the gui.workbench latency case RUNS times under Xvfb: a 21-cell lattice
# (10,123 spheres) relaxing with the view, the live charts and the fits all on, while a 10 ms timer in
# the GUI thread records every gap of the event loop for 10 s. Prints each run's largest gap and 99th
# percentile and the worst over the runs against the target.
# Usage: bench/window/gui_latency.sh [BUILD_DIR] [RUNS]   (defaults: build/release, 3)
set -euo pipefail
build="${1:-build/release}"
runs="${2:-3}"
bin="$build/tests/gui/test_workbench"
[[ -x "$bin" ]] || { echo "no $bin: build the tests first" >&2; exit 1; }
echo "GUI latency: $bin, $runs runs (machine: $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg))"
worst=0
for ((i = 1; i <= runs; ++i)); do
  line=$(xvfb-run -a -s "-screen 0 1600x1000x24" "$bin" --gtest_filter='*EventLoopStaysResponsive*' 2>&1 |
    grep '\[ latency \]') || { echo "run $i: the latency case did not report" >&2; exit 1; }
  echo "run $i: ${line#*\] }"
  gap=$(sed -E 's/.*gap max ([0-9]+) ms.*/\1/' <<<"$line")
  ((gap > worst)) && worst=$gap
done
verdict=$([[ $worst -le 100 ]] && echo "met" || echo "NOT met")
echo "largest GUI event-loop gap over $runs runs: $worst ms (target: at most 100 ms): $verdict"
