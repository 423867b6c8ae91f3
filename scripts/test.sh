#!/usr/bin/env bash
# The README's test command: install what is missing, build, and run every test.
# Usage: scripts/test.sh [preset] (release by default; dev, asan and tsan also work).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
preset="${1:-release}"
bash scripts/build.sh "$preset"
jobs="$(nproc 2>/dev/null || echo 2)"
# Tests that render need an X server; xvfb-run gives them one when there is no display.
runner=()
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
fi
"${runner[@]}" ctest --preset "$preset" -j "$jobs" --timeout 900

# The fuzz targets of the input readers (tests/fuzz, docs/fuzzing.md): their own clang build in build/fuzz,
# each run for a bounded time (about 50 s). ELASTON_SKIP_FUZZ=1 leaves them out.
if [ -z "${ELASTON_SKIP_FUZZ:-}" ]; then
  cmake --preset fuzz
  cmake --build --preset fuzz -j "$jobs"
  ctest --test-dir build/fuzz -L fuzz -j "$jobs" --output-on-failure
fi
