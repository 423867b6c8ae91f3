#!/usr/bin/env bash
# How much the engine's speed depends on where the linker puts its code. Links one small driver (the
# letter's sample, 1072 spheres, FIRE to equilibrium at p R/Kn = 1e-3: 17,800 steps, the same trajectory
# every time) against the built engine library once per code offset (a padding function of 0, 16, 32,
# ... bytes ahead of the library's code), runs each twice and prints the faster time per offset, then
# the spread. A kernel that branches on data can lose 1.4x at some offsets (session 5: the pair loop's
# `?:` compiled to a branch on "touching", 1.4x slower at 3 of 74 offsets tried; now a bit mask).
# Usage: bench/engine/code_layout.sh [BUILD_DIR] [OFFSETS]   (defaults: build/release, 48 offsets)
set -euo pipefail
build="${1:-build/release}"
count="${2:-48}"
src="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$src/../.." && pwd)"
lib="$build/engine/libelaston_engine.a"
[ -f "$lib" ] || { echo "no engine library at $lib: build first (cmake --build $build)"; exit 2; }
tmp="$(mktemp -d /tmp/elaston_layout_XXXX)"
trap 'rm -rf "$tmp"' EXIT
echo "code layout: $lib, $count offsets x 2 runs (machine: $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg))"
for ((k = 0; k < count; ++k)); do
  pad=$((16 * k))
  cat >"$tmp/d.cpp" <<CPP
#include <cstdio>
#include "letter_scene.h"
__attribute__((used, noinline)) void layoutPad() { asm volatile(".fill $pad,1,0x90"); }
int main() {
  using namespace elaston;
  SimulationConfig c;
  c.walls.setHydrostatic(1e-3 * c.material.kn / 0.5);
  Simulation sim(bench::letterSample(1000, 1), c, 1);
  const RunResult r = sim.relax();
  std::printf("%lld %.4f\n", static_cast<long long>(r.steps), r.wallSeconds);
}
CPP
  g++ -O3 -march=x86-64-v2 -ffp-contract=off -std=c++20 -DNDEBUG -I "$root/engine/include" -I "$src" \
    "$tmp/d.cpp" -o "$tmp/d" "$lib"
  a=$("$tmp/d"); b=$("$tmp/d")
  echo "$pad ${a%% *} $(printf '%s\n%s\n' "${a##* }" "${b##* }" | sort -g | head -1)"
done | python3 -c '
import sys, statistics
rows = [l.split() for l in sys.stdin if l.strip()]
steps = {r[1] for r in rows}
t = [float(r[2]) for r in rows]
med = statistics.median(t)
slow = [(int(r[0]), float(r[2])) for r in rows if float(r[2]) > 1.1 * med]
print(f"steps {sorted(steps)} (one trajectory: {len(steps) == 1})")
print(f"seconds over {len(t)} offsets: min {min(t):.3f} median {med:.3f} max {max(t):.3f} (max/min {max(t)/min(t):.2f})")
print(f"offsets more than 10% slower than the median: {len(slow)} {slow}")
'
