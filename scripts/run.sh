#!/usr/bin/env bash
# The README's run command: install what is missing, build, and run the main job: the workbench window
# when a display is there, else the default headless study (the letter's set-up, `paper` preset) written
# to ./elaston-study (run again to resume; the report is elaston-study/report.html).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
bin=./build/release/app/program/elaston
if [ -n "${DISPLAY:-}" ] && [ $# -eq 0 ]; then
  exec "$bin"
fi
if [ $# -gt 0 ]; then
  exec "$bin" "$@"
fi
exec "$bin" run --preset paper --out elaston-study
