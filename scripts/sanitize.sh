#!/usr/bin/env bash
# The sanitizer step of CI (issue 13): synvis built with clang and -fsanitize=address,undefined into
# build-asan/, its unit and GL tests run under ASan/UBSan/LSan, and each libFuzzer target run for a
# bounded time on a copy of its seed corpus (fuzz/corpus stays as committed).
#
# What runs, and what is left out and why (docs/guide/testing.md, "Fuzzing and sanitizers"):
#   - the unit tier (no GL) with ASan, UBSan and LeakSanitizer: no suppression is needed there;
#   - the GL suites named below (every context provider that works here: egl, egl-device, egl-pbuffer,
#     osmesa, glx, glfw under Xvfb) and the cli suite (it runs `synvis info`, which opens every provider) with ASan
#     and UBSan but leak checking off: Mesa (llvmpipe, OSMesa) and glvnd leave allocations at exit, and
#     many sit in driver modules unloaded before LeakSanitizer looks, so their stacks name no module
#     and no suppression can target them (tests/sanitizers/lsan.supp lists the ones it can name). GL
#     objects are checked by the device's ledger instead (the growth suite, normal build);
#   - growth is left out: it bounds resident memory, which ASan's shadow and quarantine swamp; it
#     runs in the normal build;
#   - the package tests (ctest -L package) are left out: they rebuild the example with the host
#     compiler and no sanitizer.
# Mesa and the other system libraries are not instrumented: ASan checks synvis's accesses to their
# memory, not their own.
#
# Environment: SYNVIS_FUZZ_SECONDS (default 60) per fuzz target; SYNVIS_SANITIZE_JOBS (default nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=build-asan
fuzz_seconds=${SYNVIS_FUZZ_SECONDS:-60}
jobs=${SYNVIS_SANITIZE_JOBS:-$(nproc)}
sanitizers="-fsanitize=address,undefined -fno-omit-frame-pointer"
start=$(date +%s)

# -O1: the tests' CPU ground truth (pixel-centre coverage, Embree) is too slow at -O0 under ASan, and
# -O1 builds faster than -O2; line tables alone are enough for symbolized stacks.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  "-DCMAKE_C_FLAGS=$sanitizers" "-DCMAKE_CXX_FLAGS=$sanitizers" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only" \
  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" "-DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=address,undefined" \
  -DSYNVIS_BUILD_FUZZERS=ON -DSYNVIS_BUILD_EXAMPLES=OFF -DSYNVIS_INSTALL=OFF >/dev/null
cmake --build "$build" -j"$jobs" --target synvis_tests synvis_cli fuzz_scene fuzz_obj fuzz_image
built=$(date +%s)

supp="$root/tests/sanitizers"
# detect_leaks: LSan at every exit. UBSan findings are errors (halt_on_error) with a stack.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"

cd "$build"
ctest_run() {
  if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
    xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure "$@"
  else
    ctest --output-on-failure "$@"
  fi
}
ctest_run -j"$jobs" -L unit -E '^cli$'
# The GL suites that reach every line of the library's GL path between them (each back end and
# context against the truth, the library's contract and misuse, hazy and shadows, the GL 2.1 and
# 1.5 paths, the capability mask; batched frames through the `synvis run` children of legacy-gl21
# and capability-mask, which batch by default; levels of detail and apparent contrast, lod-gl and
# detection-gl; reversed float depth and its read-backs, depth-gl; multisampled textures and the
# pass that unpacks their samples, samples-gl); the rest (frame-gl, reductions-gl,
# legacy-gl21-large, bench-gl, cli-gl, raycast-gl, demo) run the same code again with other sizes
# and front ends, and would more than double the step's time (frame-gl alone: 50 s here, 290 s
# under ASan).
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest_run -j"$jobs" \
  -R '^(backends|library-gl|contexts-gl|hazy-gl|legacy-gl21|legacy-gl15|capability-mask|lod-gl|detection-gl|depth-gl|samples-gl)$'
ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" ctest_run -R '^cli$'
tested=$(date +%s)

# Each target on a scratch copy of its corpus: what it adds is thrown away, the repo's seeds stay.
work="$root/$build/fuzz-work"
rm -rf "$work"
for target in scene obj image; do
  mkdir -p "$work/$target/artifacts"
  cp -r "$root/fuzz/corpus/$target" "$work/$target/corpus"
  echo "fuzz_$target: ${fuzz_seconds} s"
  if ! fuzz/fuzz_$target -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$work/$target/artifacts/" "$work/$target/corpus" >"$work/$target/log.txt" 2>&1; then
    tail -n 60 "$work/$target/log.txt"
    # A finding whose innermost frame is a third-party parser (tinyobjloader, stb) is reported, not
    # fatal: new ones turn up in any run, and each becomes a guard and a regression input (which
    # ctest's fuzz-regressions suite replays, fatally). One in synvis's own code fails the step.
    top=$(grep -m1 -E '^ *#0 ' "$work/$target/log.txt" || true)
    if [ -n "$top" ] && ! echo "$top" | grep -q -E "$root/(core|backends|legacy|fuzz)/"; then
      echo "fuzz_$target: NEW FINDING inside a third-party parser ($top); the input is in" \
           "$work/$target/artifacts/: guard it and add it to fuzz/corpus/$target as regression-*.*" >&2
      continue
    fi
    echo "fuzz_$target found a crash, timeout or leak: the input is in $work/$target/artifacts/;" \
         "fix it, add it to fuzz/corpus/$target as regression-*.* and to tests/test_fuzz_regressions.cpp" >&2
    exit 1
  fi
  grep -E "^Done|stat::number_of_executed_units" "$work/$target/log.txt" | head -2
done
done_at=$(date +%s)
echo "sanitize.sh: build $((built - start)) s, tests $((tested - built)) s, fuzzing $((done_at - tested)) s," \
     "total $((done_at - start)) s"
