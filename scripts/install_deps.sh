#!/usr/bin/env bash
# Installs exactly the Debian 12 packages the project builds against (run as root or via sudo).
set -euo pipefail
packages=(
  build-essential cmake ninja-build git time
  python3  # scripts/reproduce.sh formats its table with it
  libeigen3-dev liboctomap-dev libompl-dev libfcl-dev
  libbenchmark-dev libgtest-dev libgmock-dev
  libsdformat-dev libembree-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libassimp-dev  # <mesh> geometry: STL, OBJ, COLLADA (env/world/mesh_file.cpp)
  libtinyxml2-dev  # env/world/sdf_census.cpp reads SDF with the XML parser sdformat uses
  # env/core/pinned_libm.cpp: SLEEF's deterministic kernels in place of glibc's CPU-dispatched libm
  libsleef-dev
  # suite report --plots (scripts/plot_suite.py) and the GNU parallel suite example
  python3-matplotlib python3-numpy parallel
  # the Python module (bench/python/, docs/python.md)
  pybind11-dev python3-pybind11 python3-dev
  # scripts/fuzz.sh (the libFuzzer pass scripts/test.sh runs): clang 14 and its fuzzer runtime
  clang-14 libclang-rt-14-dev
  # a rebuild after a small change recompiles only what changed (CMakeLists.txt uses it if present)
  ccache
  # Debian's libompl-dev CMake config links these without depending on their -dev packages.
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  echo "install_deps: all ${#packages[@]} packages already installed"
  exit 0
fi
sudo_cmd=()
[[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
