#!/usr/bin/env bash
# Timed headless run of the letter's study (the `paper` preset: 64 samples of ~1070 spheres) and of the
# speed-against-error study. Prints wall time, samples per second and the steps per pressure, so the
# 60 s target of the paper study (docs/performance.md) is measured the same way every time.
# Usage: bench/pipeline/paper_sweep.sh [BUILD_DIR] [JOBS] [OUT]   (defaults: build/release, nproc, a temp dir)
set -euo pipefail
build="${1:-build/release}"
jobs="${2:-$(nproc)}"
out="${3:-$(mktemp -d /tmp/elaston_paper_XXXX)}"
bin="$build/app/program/elaston"
echo "paper sweep: $bin, --jobs $jobs, into $out (machine: $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg))"
start=$(date +%s.%N)
"$bin" run --preset paper --jobs "$jobs" --out "$out" --quiet
end=$(date +%s.%N)
python3 - "$out" "$start" "$end" <<'PY'
import csv, sys, collections
out, start, end = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
rows = list(csv.DictReader(open(out + "/summary.csv")))
wall = end - start
busy = sum(float(r["wall_seconds"]) for r in rows)
print(f"{len(rows)} samples in {wall:.1f} s wall ({len(rows)/wall:.2f} samples/s); "
      f"summed sample time {busy:.1f} s; target: 64 samples in <= 60 s")
by = collections.defaultdict(list)
for r in rows:
    by[float(r["pressure"])].append(r)
print(f"{'p':>8} {'pR/Kn':>9} {'steps (mean)':>13} {'steps (max)':>12} {'s/sample':>9} {'converged':>9}")
for p in sorted(by):
    rs = by[p]
    steps = [int(r["steps"]) for r in rs]
    secs = [float(r["wall_seconds"]) for r in rs]
    conv = sum(r["converged"] == "1" for r in rs)
    print(f"{p:8.3g} {p*0.5/1e4:9.2e} {sum(steps)/len(steps):13.0f} {max(steps):12d} {sum(secs)/len(secs):9.2f} {conv:>6}/{len(rs)}")
PY
