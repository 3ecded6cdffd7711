#!/usr/bin/env bash
# Builds the `synvis` command line (only that) and runs it on the built-in default scene; extra
# arguments go to `synvis run` (a scene file, --algorithm, --json, ...).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh cli
exec build/synvis run "$@"
