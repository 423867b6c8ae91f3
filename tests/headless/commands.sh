#!/usr/bin/env bash
# Usage: commands.sh ELASTON CONTACTS.csv WORKDIR
# The ELASTON_GUI=OFF program on a node with no display at all: keys, run, analyze and speed-study succeed
# and write their figures; run says the 3D image is left out because this build has no 3D view.
set -euo pipefail
elaston="$1" contacts="$2" work="$3"
unset DISPLAY WAYLAND_DISPLAY
rm -rf "$work"
mkdir -p "$work"
fail() {
  echo "FAIL: $*"
  exit 1
}
# Runs the program, its output in $work/$1.out and .err; fails with both shown on a non-zero exit.
step() {
  local name="$1"
  shift
  if ! "$elaston" "$@" >"$work/$name.out" 2>"$work/$name.err"; then
    cat "$work/$name.out" "$work/$name.err"
    fail "elaston $* exited non-zero"
  fi
}

step keys keys
grep -q 'material.kn' "$work/keys.out" || fail "elaston keys lists no material.kn"

step run run --preset quick --set sweep.samples=1 --out "$work/run"
for f in summary.csv fits.csv report.html figures/energy_linlin.png figures/energy_linlin.svg; do
  [ -s "$work/run/$f" ] || fail "elaston run wrote no $f"
done
[ ! -e "$work/run/figures/force_network.png" ] || fail "elaston run drew a 3D image in a build without one"
grep -q 'no 3D image (this build has no' "$work/run.err" ||
  fail "elaston run does not say that this build has no 3D view: $(cat "$work/run.err")"

step analyze analyze "$contacts" --kn 1e4 --bootstrap 10 --out "$work/analyze"
for f in fits.csv report.html figures/energy_linlin.png; do
  [ -s "$work/analyze/$f" ] || fail "elaston analyze wrote no $f"
done

step speed speed-study --preset quick --samples 1 --jobs 2 --out "$work/speed"
grep -q 'wrote .*speed_error.csv' "$work/speed.out" "$work/speed.err" || fail "speed-study wrote no speed_error.csv"
echo "OK: keys, run, analyze and speed-study with no display"
