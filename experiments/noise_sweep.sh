#!/usr/bin/env bash
# Noise sweep of one config over models and relative noise levels: noise → denoise → eval, one table row
# per (model, level). Usage: experiments/noise_sweep.sh [CONFIG] [MODEL.off ...]
# Levels are fractions of each model's largest bounding-box side (fandisk: 0.005 = σ 0.005).
set -euo pipefail
cd "$(dirname "$0")/.."
config=${1:-configs/default.yaml}
shift || true
models=("$@")
[ ${#models[@]} -gt 0 ] || models=(data/meshes/fandisk.off data/meshes/bunny00.off data/meshes/mech-holes-shark.off data/meshes/elephant.off)
levels=(0.005 0.01 0.02)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mse() { build/pcsd eval --reference "$1" --input "$2" --json | python3 -c 'import json,sys; print("%.3e" % json.load(sys.stdin)["mse"])'; }
printf '%-24s %-7s %-11s %-11s %s\n' model level noisy_mse denoised_mse ratio
for m in "${models[@]}"; do
  for s in "${levels[@]}"; do
    build/pcsd noise "$m" -o "$out/n.ply" --sigma "$s" --relative --seed 1 --quiet
    build/pcsd denoise "$out/n.ply" -o "$out/d.ply" --config "$config" --quiet
    a=$(mse "$m" "$out/n.ply")
    b=$(mse "$m" "$out/d.ply")
    printf '%-24s %-7s %-11s %-11s %.2f\n' "$(basename "$m" .off)" "$s" "$a" "$b" "$(python3 -c "print($a/$b)")"
  done
done
