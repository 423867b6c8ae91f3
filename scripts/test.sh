#!/usr/bin/env bash
# The README's test command: install what is missing, build, and run every test.
# Usage: scripts/test.sh           everything CI runs (.ci/run): the release suite, the headless build's
#                                  suite, the fuzz entries
#        scripts/test.sh PRESET    that preset's suite (release, headless, dev, asan, tsan), the fuzz entries
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
jobs="$(nproc 2>/dev/null || echo 2)"

# One preset's suite: configure, build, run its tests. Tests that render need an X server; xvfb-run gives
# them one when there is no display. The headless build's tests run with none (its test preset clears
# DISPLAY), as on a cluster node.
run_suite() {
  local preset="$1" runner=()
  bash scripts/build.sh "$preset"
  if [ "$preset" != headless ] && [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
    runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
  fi
  "${runner[@]}" ctest --preset "$preset" -j "$jobs" --timeout 900
}

run_suite "${1:-release}"

# The build with no window (ELASTON_GUI=OFF, build/headless: no VTK, OpenGL or X11), when no preset is
# named. It leaves out the engine's and stats' tests (the same programs as the release build's).
# ELASTON_SKIP_HEADLESS=1 leaves it out.
if [ $# -eq 0 ] && [ -z "${ELASTON_SKIP_HEADLESS:-}" ]; then
  run_suite headless
fi

# The fuzz targets of the input readers (tests/fuzz, docs/fuzzing.md): their own clang build in build/fuzz,
# each run for a bounded time (about 50 s). ELASTON_SKIP_FUZZ=1 leaves them out.
if [ -z "${ELASTON_SKIP_FUZZ:-}" ]; then
  cmake --preset fuzz
  cmake --build --preset fuzz -j "$jobs"
  ctest --test-dir build/fuzz -L fuzz -j "$jobs" --output-on-failure
fi
