#!/usr/bin/env bash
# Installs the Debian 12 packages synvis builds and tests with, when any is missing.
set -euo pipefail
packages=(g++ cmake make pkg-config libegl-dev libgl-dev libgl1-mesa-dri libegl-mesa0 libosmesa6-dev
          libglfw3-dev libx11-dev libglx-dev libglm-dev nlohmann-json3-dev libtinyobjloader-dev libstb-dev
          libcli11-dev doctest-dev libembree-dev libmeshoptimizer-dev xvfb xauth gnuplot-nox
          python3 python3-jsonschema  # the schema tests (docs/schema)
          slurm-wlm munge  # the slurm test: a single-node Slurm on this machine
          clang libclang-rt-14-dev ninja-build)  # the last three: scripts/sanitize.sh (ASan, UBSan, libFuzzer)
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
