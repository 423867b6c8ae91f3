#!/usr/bin/env bash
# The README's run command: install what is missing, build, and run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
# Until the pipeline and the GUI exist (issues 4 and 5), the main job is the engine demo: the letter's
# sample (L = 10, keep = 0.8) squeezed hydrostatically and relaxed to static equilibrium.
exec ./build/release/app/elaston_demo "$@"
