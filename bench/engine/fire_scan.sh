#!/usr/bin/env bash
# Does any FIRE or wall parameter shorten the low-pressure relaxation (the target: 1 s at p R / Kn = 1e-5,
# docs/performance.md)? Runs the same lattices
# (the paper preset: thinned HCP, L = 10, keep 0.8, ~1060 spheres, frictionless, dtFactor 0.1) straight to one pressure
# with one parameter changed at a time, through `elaston run --set`, and prints the steps, seconds and
# final state of each variant beside the defaults. Steps are deterministic; seconds are noisy.
# Usage: bench/engine/fire_scan.sh [BUILD_DIR] [PRESSURE] [SAMPLES] [JOBS]
#   defaults: build/release, 2 (p R / Kn = 1e-4 at Kn = 1e4, d = 1), 4 samples, nproc jobs
# Variants: the list below, or FIRE_SCAN_VARIANTS="key=value key=value,key=value ..." (space-separated
# variants, each a comma-separated list of --set assignments; "defaults" for none).
set -euo pipefail
build="${1:-build/release}"
pressure="${2:-2}"
samples="${3:-4}"
jobs="${4:-$(nproc)}"
bin="$build/app/program/elaston"
variants=${FIRE_SCAN_VARIANTS:-"defaults relaxation.fireAlpha0=0.05 relaxation.fireAlpha0=0.25
  relaxation.fireNMin=2 relaxation.fireNMin=20 relaxation.fireFAlpha=0.95 relaxation.fireFDec=0.8
  relaxation.fireDtMaxFactor=2 walls.massFactor=0.2 walls.massFactor=5 integration.dtFactor=0.15"}
work=$(mktemp -d /tmp/elaston_fire_scan_XXXX)
echo "FIRE scan: $bin, p = $pressure (p R/Kn = $(python3 -c "print(f'{$pressure*0.5/1e4:.0e}')")), $samples samples," \
  "--jobs $jobs, into $work (machine: $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg))"
k=0
for v in $variants; do
  args=(--set sample.keep=0.8 --set "sweep.pressures=[$pressure]" --set "sweep.samples=$samples"
    --set integration.exactEnergyBooks=true --set tolerances.maxSteps=600000)
  if [[ "$v" != defaults ]]; then
    IFS=',' read -ra sets <<<"$v"
    for s in "${sets[@]}"; do args+=(--set "$s"); done
  fi
  "$bin" run "${args[@]}" --out "$work/v$k" --jobs "$jobs" --quiet >/dev/null 2>&1 || {
    echo "variant $v failed: rerun by hand: $bin run ${args[*]} --out $work/v$k"
    exit 1
  }
  echo "$v" >"$work/v$k/variant"
  k=$((k + 1))
done
python3 - "$work" "$k" "$pressure" <<'PY'
import csv, sys, statistics as st
work, n, p = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
print(f"{'variant':34} {'steps (per sample)':40} {'mean':>8} {'s mean':>7} {'conv':>5} {'phi':>7} {'z':>6} {'E*':>6}")
for k in range(n):
    d = f"{work}/v{k}"
    v = open(d + "/variant").read().strip()
    rows = sorted(csv.DictReader(open(d + "/summary.csv")), key=lambda r: r["id"])
    steps = [int(r["steps"]) for r in rows]
    secs = [float(r["wall_seconds"]) for r in rows]
    conv = sum(r["converged"] == "1" for r in rows)
    phi = st.mean(float(r["packing_fraction"]) for r in rows)
    z = st.mean(float(r["coordination"]) for r in rows)
    es = st.mean(float(r["mean_energy"]) * 1e4 / p**2 for r in rows)
    print(f"{v:34} {' '.join(str(s) for s in steps):40} {st.mean(steps):8.0f} {st.mean(secs):7.2f} "
          f"{conv:>2}/{len(rows)} {phi:7.4f} {z:6.3f} {es:6.3f}")
print("E* = <E> Kn / p^2 (sphere-sphere elastons); the defaults' row is the reference; the sample-to-sample")
print("spread of one variant's steps is the scale against which a change means anything.")
PY
