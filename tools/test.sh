#!/usr/bin/env bash
# Installs the dependencies, builds the release preset and runs the whole test suite.
# This is the README's test command and what CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset release
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs" --timeout 900
