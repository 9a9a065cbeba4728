#!/usr/bin/env bash
# The main job: installs what is missing, builds, prints the scenario suite's metrics table (the
# paper's flight tests for every controller, a few seconds), then opens the nanoswarm console
# flying its built-in simulated swarm of 4 vehicles (when a display is available).
# Extra arguments go to the GUI, e.g. `./scripts/run.sh --sim 8` or `--roster crazyflies.yaml`.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh --target nanoswarm-sim nanoswarm
./build/app/sim/nanoswarm-sim suite
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
    echo "run: no display; start the console with: xvfb-run -a ./build/app/nanoswarm" >&2
    exit 0
fi
exec ./build/app/nanoswarm "$@"
