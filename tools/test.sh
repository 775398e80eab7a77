#!/usr/bin/env bash
# Installs the dependencies, builds and runs the whole test suite. This is the README's test
# command and what CI runs (.ci/run).
#
#   tools/test.sh            both stages below, release first (what CI runs)
#   tools/test.sh release    the release preset: every test, the end-to-end CLI tests included
#   tools/test.sh asan       the asan preset (clang, ASan + UBSan, no libtorch): the unit tests
#                            (not tests/tools/*, whose SUMO-heavy end-to-end runs stay on the
#                            release build) and a BEVSIM_FUZZ_SECONDS (20) run of each fuzz target
set -euo pipefail
cd "$(dirname "$0")/.."
stage=${1:-all}
case "$stage" in all | release | asan) ;; *) echo "usage: tools/test.sh [all|release|asan]" >&2; exit 2 ;; esac
bash tools/install-deps.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
jobs=$(nproc 2>/dev/null || echo 2)
timed() {
  local start=$SECONDS
  "$@"
  echo "test.sh: \`$*\` took $((SECONDS - start)) s"
}
if [ "$stage" = release ] || [ "$stage" = all ]; then
  timed cmake --preset release
  timed cmake --build --preset release -j "$jobs"
  timed ctest --preset release -j "$jobs" --timeout 900
fi
if [ "$stage" = asan ] || [ "$stage" = all ]; then
  timed cmake --preset asan
  timed cmake --build --preset asan -j "$jobs"
  timed ctest --preset asan -j "$jobs"
fi
