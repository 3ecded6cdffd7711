#!/usr/bin/env bash
# Installs the Debian 12 packages synvis needs, when any is missing.
#   scripts/install_deps.sh run    what the library and the `synvis` command line build with
#   scripts/install_deps.sh test   that, and what the tests, the demo and CI's sanitizer step add
# (the default is test). Nothing is installed when everything is there already.
set -euo pipefail
what=${1:-test}
run_packages=(g++ cmake make pkg-config libegl-dev libgl-dev libgl1-mesa-dri libegl-mesa0 libosmesa6-dev
              libglfw3-dev libx11-dev libglx-dev libglm-dev nlohmann-json3-dev libtinyobjloader-dev libstb-dev
              libcli11-dev libembree-dev libmeshoptimizer-dev)
test_packages=(doctest-dev xvfb xauth gnuplot-nox
               python3 python3-jsonschema  # the schema tests (docs/schema)
               slurm-wlm munge             # the slurm test: a single-node Slurm on this machine
               pybind11-dev python3-dev python3-numpy python3-setuptools python3-wheel python3-venv python3-pip
               python3-pytest python3-matplotlib python3-distributed  # the Python module, its tests and examples
               clang libclang-rt-14-dev ninja-build)  # scripts/sanitize.sh (ASan, UBSan, libFuzzer)
case "$what" in
  run) packages=("${run_packages[@]}") ;;
  test) packages=("${run_packages[@]}" "${test_packages[@]}") ;;
  *) echo "usage: scripts/install_deps.sh [run|test]" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "synvis: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
