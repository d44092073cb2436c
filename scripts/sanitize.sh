#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang, in build-asan/, which also
# holds the libFuzzer targets of scripts/fuzz.sh). The optional PCL/CGAL baselines are not built there:
# their libraries are not instrumented. Any sanitizer report fails the test that triggered it.
# Reduced for time (instrumented code runs 10-30x slower: clang inlines little of Eigen under ASan):
# tests/cli/test_cli.sh (success paths, which the plain build covers) is left out; with PCSD_TEST_QUICK
# the bad-input matrix gives the collaborative method smaller groups on its valid clouds, the
# noise-estimate data test takes one noise seed instead of three, the truncated-noise estimate test one
# cloud of its three, the sparse-region, tiled and σ-check-switch tests smaller clouds, and the σ check's
# tests skip their repeats on one thread and, in the subset case, at the true σ. Every Catch2 case and
# every bad input still runs.
#   scripts/sanitize.sh [ctest arguments, e.g. -E pattern]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --with-sanitizers >&2
options=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DPCSD_SANITIZE=ON -DPCSD_FUZZ=ON
         -DPCSD_BUILD_BENCHMARKS=OFF)
command -v ccache >/dev/null && options+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
[ -f build-asan/CMakeCache.txt ] || cmake -S . -B build-asan -G Ninja "${options[@]}" >/dev/null
cmake --build build-asan
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
[ "${1:-}" = --build-only ] && exit 0
PCSD_TEST_QUICK=1 ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -E '^cli$' "$@"
