#!/usr/bin/env bash
# Installs what is missing, builds everything, and runs every test (soak and benchmark labels are
# excluded by the ctest preset; run them with `ctest --test-dir build -L soak`).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh
exec ctest --preset default -j2
