#!/usr/bin/env bash
# Installs every Debian 12 package bevsim needs to build, test and run, and only those.
# Skips what is already installed. Run as root (or with sudo) on a fresh machine.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build git
  # the `asan` preset (tools/test.sh): clang, and compiler-rt for its ASan, UBSan and libFuzzer
  # runtimes (libFuzzer itself is libclang_rt.fuzzer, in libclang-rt-14-dev)
  clang libclang-rt-14-dev
  # SUMO (libsumo/libtraci, netgenerate, randomTrips) and Python for SUMO's tools
  sumo sumo-tools python3
  # libraries
  libeigen3-dev libopencv-dev libbox2d-dev libsqlite3-dev libyaml-cpp-dev nlohmann-json3-dev
  libcli11-dev libtorch-dev
  # libtorch runs >10x slower on reference BLAS
  libopenblas0-pthread
  # `mpirun -np N bevsim regress` (the release preset builds with BEVSIM_WITH_MPI=ON)
  libopenmpi-dev openmpi-bin
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the report test loads the HTML in a real headless browser
  chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
