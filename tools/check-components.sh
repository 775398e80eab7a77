#!/usr/bin/env bash
# Checks the component rules of docs/DESIGN.md ("Components and their rules") on a source tree:
# which component may include which, and which foreign library each may include. Prints one line
# per violation (file:line: what and why) and exits 1 if there is any, 0 otherwise.
# Usage: tools/check-components.sh [ROOT]   (ROOT defaults to the repository of this script)
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$root"

# component folder -> the project folders its files may include (besides its own).
declare -A allowed=(
  [planner]=""
  [sim/world]=""
  [sim/sumo]="sim/world"
  [sim/bev]="sim/world"
  [sim/score]="sim/world"
  [sim/log]="sim/world"
  [sim/loop]="sim/world sim/sumo sim/score planner"
  [agent]="planner sim/world sim/sumo sim/bev sim/score sim/log sim/loop"
  [tools]="planner sim/world sim/sumo sim/bev sim/score sim/log sim/loop agent"
)
# foreign header prefix -> the only components that may include it.
declare -A foreign=(
  ["libsumo/"]="sim/sumo"
  ["box2d/"]="sim/score"
  ["sqlite3.h"]="sim/log"
  ["torch/"]="agent"
  ["ATen/"]="agent"
  ["c10/"]="agent"
  ["opencv2/"]="sim/bev tools"
  ["yaml-cpp/"]="sim/world agent tools"
  ["mpi.h"]="tools"
)
# The project's top-level folders that an include can name (a component is the longest match).
components=(planner sim/world sim/sumo sim/bev sim/score sim/log sim/loop agent tools)

component_of() {  # path -> its component, or "" when none
  local best=""
  for c in "${components[@]}"; do
    [[ $1 == "$c"/* && ${#c} -gt ${#best} ]] && best=$c
  done
  echo "$best"
}

in_list() {  # word list...
  local w=$1; shift
  for x in "$@"; do [[ $x == "$w" ]] && return 0; done
  return 1
}

violations=0
report() { echo "$1"; violations=$((violations + 1)); }

# Every source file of the product (tests/ and build outputs are not components).
while IFS= read -r file; do
  own=$(component_of "$file")
  [[ -z $own ]] && { report "$file: not inside any component (${components[*]})"; continue; }
  # shellcheck disable=SC2206
  may=($own ${allowed[$own]})
  while IFS=: read -r line text; do
    if [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([^\"]+)\" ]]; then
      target=${BASH_REMATCH[1]}
      if [[ $target == tests/* ]]; then
        report "$file:$line: product code includes test support \"$target\""
        continue
      fi
      dep=$(component_of "$target")
      [[ -z $dep ]] && continue  # a header outside the components (none today)
      in_list "$dep" "${may[@]}" ||
        report "$file:$line: $own may not include $dep (\"$target\"); $own may include: ${may[*]}"
    elif [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\<([^\>]+)\> ]]; then
      target=${BASH_REMATCH[1]}
      for prefix in "${!foreign[@]}"; do
        if [[ $target == "$prefix"* ]]; then
          # shellcheck disable=SC2206
          owners=(${foreign[$prefix]})
          in_list "$own" "${owners[@]}" ||
            report "$file:$line: $own may not include <$target>; only ${owners[*]} may"
        fi
      done
    fi
  done < <(grep -n '^[[:space:]]*#[[:space:]]*include' "$file" || true)
done < <(find planner sim agent tools -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)

if ((violations > 0)); then
  echo "check-components: $violations violation(s) of the component rules (docs/DESIGN.md)" >&2
  exit 1
fi
echo "check-components: every include follows the component rules"
