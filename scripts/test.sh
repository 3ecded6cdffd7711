#!/usr/bin/env bash
# Builds synvis with its tests and runs them, as many at a time as there are cores (ctest -j); the
# GLFW and demo tests get an X server from xvfb-run. Extra arguments go to ctest (-L unit, -R NAME).
# CI's sanitizer and fuzz step is scripts/sanitize.sh, run after this by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh all
cd build
ctest_args=(--output-on-failure -j"$(nproc)" "$@")
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  exec xvfb-run -a -s "-screen 0 1280x1024x24" ctest "${ctest_args[@]}"
fi
exec ctest "${ctest_args[@]}"
