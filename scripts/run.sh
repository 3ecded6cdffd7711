#!/usr/bin/env bash
# Builds synvis and runs it on the built-in default scene; extra arguments go to `synvis run`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
exec build/synvis run "$@"
