#!/usr/bin/env bash
# Regenerates docs/results.md and docs/figures/ from the shipped experiments (configs/experiments/).
# Long: several hours on 2 cores. Experiments resume where they stopped (out/experiments/<name>/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --with-baselines >&2
for e in table1_fandisk ablations noise_sweep generalisation tuned_baselines outliers real_scans; do
  build/pcsd experiment "configs/experiments/$e.yaml" -o "out/experiments/$e"
done
/usr/bin/python3 scripts/assemble_results.py out/experiments docs
