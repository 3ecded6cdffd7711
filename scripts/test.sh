#!/usr/bin/env bash
# Builds synvis and runs every test; the GLFW tests get an X server from xvfb-run. Then the sanitizer
# step (scripts/sanitize.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
(
  cd build
  if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
    exec xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure
  fi
  exec ctest --output-on-failure
)
# Then the same code under ASan and UBSan, and the fuzz targets (build-asan/; about 10 minutes here).
exec scripts/sanitize.sh
