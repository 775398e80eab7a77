#!/usr/bin/env bash
# Reproduces agent/models/bevgpt-small.pt, the shipped default model, with bevsim's own
# commands (see RECIPE.md): pre-training on logs, then online fine-tuning in the simulator.
# Takes about an hour on 2 cores.
#
#   agent/models/make-default-model.sh [DATA_DIR]     (default DATA_DIR: /tmp/bevsim-data)
set -euo pipefail
cd "$(dirname "$0")/../.."
data=${1:-/tmp/bevsim-data}
bevsim=${BEVSIM:-./build/release/tools/bevsim}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}

# 1. Training and held-out families: random networks, different from the smoke suite and from the
#    evaluation family (seed 777).
tools/make-scenarios.sh family "$data/train" 7 16
tools/make-scenarios.sh family "$data/heldout" 8 3
# 2. Driving logs with every vehicle's route: each vehicle that stays 24 s or more is the ego of
#    its own scene.
rm -f "$data/train.db" "$data/heldout.db"
# A generated member whose scenario ego never enters fails to record (record says which and exits
# 2); the others are in the log, so the recipe goes on when the log holds scenes.
"$bevsim" record "$data/train/suite.yaml" --out "$data/train.db" --egos all -j 2 || [ -s "$data/train.db" ]
"$bevsim" record "$data/heldout/suite.yaml" --out "$data/heldout.db" --egos all -j 2 || [ -s "$data/heldout.db" ]
# 3. Pre-training with the paper's loss; the small preset reads the route channel.
"$bevsim" train --data "$data/train.db" --preset small --out "$data/small.pt" --steps 5000 --stride 4 \
  --val-every 250 --save-every 250 --log-every 25 --val-samples 32 --threads 1 --loader-threads 1 --seed 0
# 4. Online fine-tuning on the training family: closed-loop rollouts, the paper's prediction loss
#    and DAgger labels from idm, half of each batch from the logs.
"$bevsim" finetune --model "$data/small.pt" --suite "$data/train/suite.yaml" --data "$data/train.db" \
  --out "$data/finetuned.pt" --steps 300 --rollout-s 30 --updates 8 --eval-every 50 --save-every 10 --seed 0 \
  --export agent/models/bevgpt-small.pt
cp "$data/small.train.csv" agent/models/bevgpt-small.train.csv
cp "$data/finetuned.finetune.csv" agent/models/bevgpt-small.finetune.csv
# 5. Open-loop evaluation on the held-out family, against the baselines, on the same decisions
#    (RECIPE.md's table).
for policy in gpt:agent/models/bevgpt-small.pt cv idm; do
  "$bevsim" eval-open --policy "$policy" --data "$data/heldout.db" --split all --stride 20 \
    --max-samples 1500 --seed 0 --out "$data/eval-${policy%%:*}"
done
