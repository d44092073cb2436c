#!/usr/bin/env bash
# Scale benchmark (issue 7): pcsd's default config against the CGAL/PCL baselines, side by side in one
# script so that the ratios compare runs on the same machine under the same load.
#   benchmarks/scale.sh [--sizes "6475 100000 1000000"] [--model data/meshes/elephant.off] [--threads 2]
#                       [--methods "pcsd cgal_bilateral pcl_mls mls"] [--out out/bench]
# Size 6475 is fandisk's own vertices; other sizes are area-uniform samplings of --model. Every input gets
# Gaussian noise of 1% of its largest bounding-box side (seed 1). Prints one row per (size, method): wall
# time, peak resident memory, MSE against the mesh; then pcsd's ratios to cgal_bilateral, its growth from
# the second size to the third, and its 1- against 2-thread time (with a byte comparison of the outputs)
# on the second size. cgal_bilateral runs as the issue states it: k = 60, one iteration.
set -euo pipefail
cd "$(dirname "$0")/.."

sizes="6475 100000 1000000"
model=data/meshes/elephant.off
threads=2
methods="pcsd cgal_bilateral pcl_mls mls"
out=out/bench
while (($#)); do
  case "$1" in
    --sizes) sizes="$2"; shift 2 ;;
    --model) model="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --methods) methods="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) echo "scale.sh: unknown option '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
done
[ -x /usr/bin/time ] || { echo "scale.sh: needs GNU time (apt-get install time), for peak memory" >&2; exit 2; }
scripts/setup.sh --with-baselines >&2
pcsd=build/pcsd
mkdir -p "$out"

declare -A args=(
  [pcsd]="--config configs/default.yaml"
  [cgal_bilateral]="--method cgal_bilateral --set cgal_bilateral.k=60 --set cgal_bilateral.iterations=1"
  [pcl_mls]="--method pcl_mls"
  [mls]="--config configs/mls.yaml"
)
declare -A wall mem
table="$out/scale.tsv"
printf 'points\tmethod\tthreads\twall_s\tpeak_MB\tmse\n' >"$table"

# run NAME INPUT MESH SIZE THREADS OUTPUT: one timed denoise, evaluated against MESH, appended to the table.
run() {
  local name=$1 input=$2 mesh=$3 size=$4 t=$5 output=$6
  # shellcheck disable=SC2086  # the argument strings are word lists
  if ! /usr/bin/time -f '%e %M' -o "$out/time.txt" "$pcsd" denoise "$input" -o "$output" ${args[$name]} \
      --threads "$t" --quiet 2>"$out/err.txt"; then
    echo "scale.sh: $name on $size points failed: $(tail -1 "$out/err.txt")" >&2
    return 0
  fi
  local w m mse
  read -r w m <"$out/time.txt"
  mse=$("$pcsd" eval --reference "$mesh" --input "$output" --json | python3 -c 'import json,sys; print("%.4e" % json.load(sys.stdin)["mse"])')
  wall[$name,$size,$t]=$w
  mem[$name,$size,$t]=$((m / 1024))
  printf '%s\t%s\t%s\t%s\t%s\t%s\n' "$size" "$name" "$t" "$w" "$((m / 1024))" "$mse" | tee -a "$table"
}

available=$("$pcsd" methods | awk '/^  [a-z_]+ /{print $1}')
printf 'points\tmethod\tthreads\twall_s\tpeak_MB\tmse\n'
for size in $sizes; do
  if [ "$size" = 6475 ]; then
    mesh=data/meshes/fandisk.off
    clean=$mesh
  else
    mesh=$model
    clean="$out/clean_$size.ply"
    [ -s "$clean" ] || "$pcsd" sample "$mesh" -o "$clean" --count "$size" --seed 1 --quiet
  fi
  noisy="$out/noisy_$size.ply"
  [ -s "$noisy" ] || "$pcsd" noise "$clean" -o "$noisy" --sigma 0.01 --relative --seed 1 --quiet
  for name in $methods; do
    case "$name" in pcsd | mls) ;; *) grep -qx "$name" <<<"$available" || { echo "scale.sh: $name not built, skipped" >&2; continue; } ;; esac
    run "$name" "$noisy" "$mesh" "$size" "$threads" "$out/${name}_$size.ply"
  done
done

set -- $sizes
echo
echo "ratios (pcsd / cgal_bilateral wall time):"
for size in $sizes; do
  a=${wall[pcsd,$size,$threads]:-} b=${wall[cgal_bilateral,$size,$threads]:-}
  [ -n "$a" ] && [ -n "$b" ] && python3 -c "print('  %8s points: %.1fx  (pcsd %.1f s, cgal_bilateral %.1f s)' % ('$size', $a / $b, $a, $b))"
done
if (($# >= 3)); then
  a=${wall[pcsd,$2,$threads]:-} b=${wall[pcsd,$3,$threads]:-}
  [ -n "$a" ] && [ -n "$b" ] && python3 -c "print('growth: t(%s) / t(%s) = %.1f' % ('$3', '$2', $b / $a))"
fi
if (($# >= 2)) && [ "$threads" -ge 2 ] && [[ " $methods " == *" pcsd "* ]]; then
  size=$2
  mesh=$model
  [ "$size" = 6475 ] && mesh=data/meshes/fandisk.off
  run pcsd "$out/noisy_$size.ply" "$mesh" "$size" 1 "$out/pcsd_${size}_t1.ply" >/dev/null
  a=${wall[pcsd,$size,1]:-} b=${wall[pcsd,$size,$threads]:-}
  same=different
  cmp -s "$out/pcsd_${size}_t1.ply" "$out/pcsd_$size.ply" && same=identical
  [ -n "$a" ] && [ -n "$b" ] &&
    python3 -c "print('threads on %s points: 1 thread %.1f s, %d threads %.1f s: %.2fx; outputs $same' % ('$size', $a, $threads, $b, $a / $b))"
fi
echo "table: $table"
