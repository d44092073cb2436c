#!/usr/bin/env bash
# The main job: set up, add σ = 0.01 Gaussian noise to CGAL's fandisk (noise seed 1), denoise it with
# configs/default.yaml, and print the error figures of the noisy and the denoised cloud.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >&2
mkdir -p out/demo
build/pcsd noise data/meshes/fandisk.off -o out/demo/fandisk-noisy.ply --sigma 0.01 --seed 1 --quiet
build/pcsd denoise out/demo/fandisk-noisy.ply -o out/demo/fandisk-denoised.ply --config configs/default.yaml
echo "== noisy (fandisk, sigma = 0.01)"
build/pcsd eval --reference data/meshes/fandisk.off --input out/demo/fandisk-noisy.ply
echo "== denoised (configs/default.yaml)"
build/pcsd eval --reference data/meshes/fandisk.off --input out/demo/fandisk-denoised.ply
