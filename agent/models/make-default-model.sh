#!/usr/bin/env bash
# Reproduces agent/models/bevgpt-small.pt, the shipped default model, with bevsim's own
# commands (see RECIPE.md). Takes about 40 minutes on 2 cores.
#
#   agent/models/make-default-model.sh [DATA_DIR]     (default DATA_DIR: /tmp/bevsim-data)
set -euo pipefail
cd "$(dirname "$0")/../.."
data=${1:-/tmp/bevsim-data}
bevsim=${BEVSIM:-./build/release/tools/bevsim}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}

# 1. Training and held-out families: random networks, different from the smoke suite.
tools/make-scenarios.sh family "$data/train" 7 16
tools/make-scenarios.sh family "$data/heldout" 8 3
# 2. Driving logs: every vehicle that stays 24 s or more is the ego of its own scene.
rm -f "$data/train.db" "$data/heldout.db"
# A generated member whose scenario ego never enters fails to record (record says which and exits
# 2); the others are in the log, so the recipe goes on when the log holds scenes.
"$bevsim" record "$data/train/suite.yaml" --out "$data/train.db" --egos all || [ -s "$data/train.db" ]
"$bevsim" record "$data/heldout/suite.yaml" --out "$data/heldout.db" --egos all || [ -s "$data/heldout.db" ]
# 3. Pre-training with the paper's loss.
"$bevsim" train --data "$data/train.db" --preset small --out "$data/small.pt" --steps 3000 --stride 4 \
  --val-every 250 --save-every 250 --log-every 25 --val-samples 32 --threads 1 --loader-threads 1 --seed 0 \
  --export agent/models/bevgpt-small.pt
cp "$data/small.train.csv" agent/models/bevgpt-small.train.csv
# 4. Open-loop evaluation on the held-out family, against the baselines, on the same decisions
#    (RECIPE.md's table).
for policy in gpt:agent/models/bevgpt-small.pt cv idm; do
  "$bevsim" eval-open --policy "$policy" --data "$data/heldout.db" --split all --stride 20 \
    --max-samples 1500 --seed 0 --out "$data/eval-${policy%%:*}"
done
