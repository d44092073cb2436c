#!/usr/bin/env bash
# Tiled run over MPI ranks (issue 9): a terrain strip many tile halos long (benchmarks/terrain.py), sampled
# uniformly by area and given Gaussian noise, denoised by `mpirun -np RANKS build/pcsd denoise … --tile-size`
# with configs/tiled.yaml. Prints each rank's wall time and peak resident memory, the run summary's tile
# figures, and the MSE of the input and the output against the mesh. --compare also runs the untiled
# single process (RANKS threads) and compares the two outputs byte for byte.
#   benchmarks/tiled.sh [--points 10000000] [--length 3500] [--width 40] [--sigma 2] [--ranks 2]
#                       [--tile-size 600] [--threads 1] [--compare] [--out out/tiled]
set -euo pipefail
cd "$(dirname "$0")/.."

points=10000000 length=3500 width=40 sigma=2 ranks=2 tile=600 threads=1 compare=0 out=out/tiled
while (($#)); do
  case "$1" in
    --points) points="$2"; shift 2 ;;
    --length) length="$2"; shift 2 ;;
    --width) width="$2"; shift 2 ;;
    --sigma) sigma="$2"; shift 2 ;;
    --ranks) ranks="$2"; shift 2 ;;
    --tile-size) tile="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --compare) compare=1; shift ;;
    --out) out="$2"; shift 2 ;;
    *) echo "tiled.sh: unknown option '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
done
[ -x /usr/bin/time ] || { echo "tiled.sh: needs GNU time (apt-get install time), for peak memory" >&2; exit 2; }
scripts/setup.sh --with-mpi >&2
pcsd=build/pcsd
mkdir -p "$out"
# Root may start ranks in containers; more ranks than cores only slows them down.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

name="$out/terrain_${length}x${width}"
mesh="$name.off" clean="${name}_$points.ply" noisy="${name}_${points}_s$sigma.ply"
[ -s "$mesh" ] || benchmarks/terrain.py "$mesh" --length "$length" --width "$width"
[ -s "$clean" ] || "$pcsd" sample "$mesh" -o "$clean" --count "$points" --seed 1 --quiet
[ -s "$noisy" ] || "$pcsd" noise "$clean" -o "$noisy" --sigma "$sigma" --seed 1 --quiet
config=(--config configs/tiled.yaml)

# Each rank runs under GNU time, which writes its own file (the rank from Open MPI's environment).
rm -f "$out"/time.rank.*
start=$(date +%s.%N)
mpirun -np "$ranks" bash -c 'exec /usr/bin/time -f "%e %M" -o "$0.${OMPI_COMM_WORLD_RANK:-0}" "$@"' "$out/time.rank" \
  "$pcsd" denoise "$noisy" -o "$out/tiled.ply" "${config[@]}" --threads "$threads" --tile-size "$tile" --json \
  >"$out/tiled.json"
wall=$(python3 -c "import time; print('%.1f' % (time.time() - $start))")
echo "mpirun -np $ranks, $points points, tiles of $tile: $wall s wall"
for f in "$out"/time.rank.*; do
  read -r w m <"$f"
  echo "  rank ${f##*.}: $w s, peak $((m / 1024)) MB"
done
python3 - "$out/tiled.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
for k in ("sigma", "spacing", "thin.spacing", "tiles", "tiles_this_rank", "tile.halo", "tile.points_processed",
          "mpi.points_sent", "time.mpi.scatter", "time.sigma_estimate", "time.tiles.prepare", "time.tiles.run", "time.mpi.gather", "time.total"):
    if k in d: print("  %-22s %s" % (k, d[k]))
PY
mse() { "$pcsd" eval --reference "$mesh" --input "$1" --threads "$ranks" --json | python3 -c 'import json,sys; print("%.4e" % json.load(sys.stdin)["mse"])'; }
echo "  MSE: input $(mse "$noisy"), output $(mse "$out/tiled.ply")"
if ((compare)); then
  /usr/bin/time -f "%e %M" -o "$out/time.one" "$pcsd" denoise "$noisy" -o "$out/one.ply" "${config[@]}" --threads "$ranks" --quiet
  read -r w m <"$out/time.one"
  same=differ
  cmp -s "$out/one.ply" "$out/tiled.ply" && same="are identical"
  echo "untiled, one process, $ranks threads: $w s, peak $((m / 1024)) MB; the outputs $same"
fi
