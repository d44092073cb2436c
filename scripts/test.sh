#!/usr/bin/env bash
# The whole test suite: set up (packages, data, build, the Python module), every test through ctest; then the same suite
# under ASan + UBSan (scripts/sanitize.sh) and a bounded fuzzing run of each parser (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --with-baselines --with-python --with-mpi
ctest --test-dir build --output-on-failure -j "$(nproc)"
scripts/sanitize.sh
scripts/fuzz.sh 60
