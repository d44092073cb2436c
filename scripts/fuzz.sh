#!/usr/bin/env bash
# Bounded libFuzzer runs of the PLY, XYZ and OFF readers and the config loader (tests/fuzz/), built with
# ASan + UBSan by scripts/sanitize.sh into build-asan/; coverage instrumentation is on the code that parses
# their input only (CMakeLists.txt says why). Each target starts from its seed corpus
# (tests/fuzz/corpus/<name>/, plus configs/ for the config loader) and runs SECONDS (default 60).
# A crash, leak, timeout or sanitizer report fails the script; the input is kept in build-asan/fuzz/.
#   scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
scripts/sanitize.sh --build-only
export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for t in ply xyz off config; do
  work=build-asan/fuzz/corpus-$t
  mkdir -p "$work"
  seeds=(tests/fuzz/corpus/$t)
  [ "$t" = config ] && seeds+=(configs configs/ablations)
  log=build-asan/fuzz/$t.log
  if build-asan/fuzz/fuzz_$t "$work" "${seeds[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=65536 -artifact_prefix=build-asan/fuzz/crash-$t- -print_final_stats=1 >"$log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "fuzz_$t: ${runs:-?} executions in ${seconds} s, no crash ($(ls "$work" | wc -l) corpus files)"
  else
    echo "fuzz_$t: FAILED, see $log:"
    grep -m5 -E "ERROR|SUMMARY|Test unit written|terminate|what\(\)" "$log" || tail -20 "$log"
    status=1
  fi
done
exit $status
