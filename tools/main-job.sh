#!/usr/bin/env bash
# Installs the dependencies, builds bevsim, and runs the main job on the bundled defaults:
# a closed-loop run of the smoke suite with the shipped GPT model (agent/models/bevgpt-small.pt),
# results in results/. BEVSIM_POLICY overrides the policy (expert, cv, idm, gpt:<model.pt>).
# This is the README's first set-up command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
cmake --preset release
cmake --build --preset release -j "$(nproc 2>/dev/null || echo 2)" --target bevsim
policy=${BEVSIM_POLICY:-gpt:agent/models/bevgpt-small.pt}
./build/release/tools/bevsim run scenarios/suites/smoke.yaml --policy "$policy" --out results
