#!/usr/bin/env bash
# Configures and builds synvis into build/, installing the packages it needs first.
#   scripts/build.sh cli   the library and the `synvis` command line only (what scripts/run.sh runs)
#   scripts/build.sh all   everything: the tests, the demo and the examples too (the default)
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
case "$what" in
  cli)
    scripts/install_deps.sh run
    # The tests and examples stay configured if an earlier `all` build made them; only the CLI is built.
    cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      $( [ -f build/CMakeCache.txt ] || echo "-DSYNVIS_BUILD_TESTS=OFF -DSYNVIS_BUILD_EXAMPLES=OFF -DSYNVIS_BUILD_DEMO=OFF" ) >/dev/null
    cmake --build build -j"$(nproc)" --target synvis_cli
    ;;
  all)
    scripts/install_deps.sh test
    cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSYNVIS_BUILD_TESTS=ON -DSYNVIS_BUILD_EXAMPLES=ON -DSYNVIS_BUILD_DEMO=ON >/dev/null
    cmake --build build -j"$(nproc)"
    ;;
  *) echo "usage: scripts/build.sh [cli|all]" >&2; exit 2 ;;
esac
