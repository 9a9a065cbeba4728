#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the scenario suite (every scenario of the
# paper's section 4 for every controller), printing its metrics table.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh --target nanoswarm-sim
exec ./build/firmware/sitl/nanoswarm-sim suite "$@"
