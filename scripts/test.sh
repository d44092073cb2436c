#!/usr/bin/env bash
# The whole test suite: set up (packages, data, build), then every test through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --with-baselines
ctest --test-dir build --output-on-failure -j "$(nproc)"
