#!/usr/bin/env bash
# The component check must fail on a tree that breaks a rule: copies the sources, plants one
# violation of each kind in the copy, and expects tools/check-components.sh to reject each one
# and name the file.
set -euo pipefail
root=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

plant() {  # file line-to-append expected-fragment
  rm -rf "$scratch/tree" && mkdir -p "$scratch/tree"
  cp -r "$root"/planner "$root"/sim "$root"/agent "$root"/tools "$scratch/tree/"
  echo "$2" >> "$scratch/tree/$1"
  if out=$(bash "$root/tools/check-components.sh" "$scratch/tree" 2>&1); then
    echo "FAIL: '$2' in $1 was accepted"; exit 1
  fi
  grep -qF "$3" <<<"$out" || { echo "FAIL: no '$3' in: $out"; exit 1; }
  echo "ok: $1 + '$2' rejected: $(grep -F "$3" <<<"$out" | head -1)"
}

# The untouched copy passes (so a failure below is the planted line's doing).
rm -rf "$scratch/tree" && mkdir -p "$scratch/tree"
cp -r "$root"/planner "$root"/sim "$root"/agent "$root"/tools "$scratch/tree/"
bash "$root/tools/check-components.sh" "$scratch/tree" >/dev/null

plant sim/bev/rasterizer.cpp '#include "sim/score/scorer.hpp"' "sim/bev may not include sim/score"
plant sim/world/world.cpp '#include "sim/sumo/sumo_world.hpp"' "sim/world may not include sim/sumo"
plant planner/planner.cpp '#include "sim/world/world.hpp"' "planner may not include sim/world"
plant sim/loop/runner.cpp '#include <libsumo/libsumo.h>' "sim/loop may not include <libsumo/libsumo.h>"
plant sim/bev/rasterizer.cpp '#include <box2d/box2d.h>' "sim/bev may not include <box2d/box2d.h>"
plant tools/common.cpp '#include <torch/torch.h>' "tools may not include <torch/torch.h>"
plant sim/score/metrics.cpp '#include <sqlite3.h>' "sim/score may not include <sqlite3.h>"
plant sim/world/io.cpp '#include "agent/gpt.hpp"' "sim/world may not include agent"
plant agent/dataset.cpp '#include "tests/support/demo_intersection.hpp"' "product code includes test support"
