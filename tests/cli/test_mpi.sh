#!/usr/bin/env bash
# mpirun -np 2 and -np 3 (loopback) against the single-process output on a cloud of 5·10⁴ points: the same
# bytes, so every point is present once, finite and as in one untiled run; the other ranks are sent only a
# part of the cloud each; errors are one line from one rank.
# Usage: test_mpi.sh PCSD_BINARY DATA_DIR (pcsd built with PCSD_WITH_MPI)
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh" "$@"
# Root may start ranks in CI containers; more ranks than cores is fine for a correctness test.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# A strip 100 long and 5 wide (spacing 0.1) with σ = 0.03: many halos long, so tiles see a part of it.
python3 - "$T/strip.xyz" <<'PY'
import math, random, sys
random.seed(5)
with open(sys.argv[1], "w") as f:
    for _ in range(50000):
        x, y = random.uniform(0, 100), random.uniform(0, 5)
        z = 0.5 * math.sin(x / 4) + 0.3 * math.cos(1.2 * y)
        f.write("%.9f %.9f %.9f\n" % tuple(c + random.gauss(0, 0.03) for c in (x, y, z)))
PY
# configs/tiled.yaml with groups of two, small windows and one phase, to keep the test short (about 4 s a run).
conf=(--config "$(dirname "$0")/../../configs/tiled.yaml" --set similarity.window=16 --set similarity.preselect=4
      --set similarity.max_group=2 --set laplacian.eigenvectors=6 --set pipeline.phases=1)
"$PCSD" denoise "$T/strip.xyz" -o "$T/one.ply" "${conf[@]}" --threads 2 --quiet || fail "single-process run failed"
for np in 2 3; do
  mpirun -np $np "$PCSD" denoise "$T/strip.xyz" -o "$T/np$np.ply" "${conf[@]}" --threads 1 --tile-size 20 --json \
    >"$T/np$np.json" || fail "mpirun -np $np failed"
  cmp -s "$T/one.ply" "$T/np$np.ply" || fail "mpirun -np $np: output differs from the single-process run"
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['ranks'] == $np and d['tiles'] >= 5 and d['time.mpi.scatter'] >= 0 and d['time.tiles.run'] > 0 and 0 < d['mpi.points_sent'] < ($np - 1) * 50000, d" \
    "$T/np$np.json" || fail "mpirun -np $np: summary"
done
# --quiet: mpirun adds no lines of its own when a rank fails.
CASE="" expect 2 "--tile-size" "$T/x.ply" -- mpirun --quiet -np 2 "$PCSD" denoise "$T/strip.xyz" -o "$T/x.ply" "${conf[@]}"
CASE="" expect 3 "missing.ply" "$T/x.ply" -- mpirun --quiet -np 2 "$PCSD" denoise "$T/missing.ply" -o "$T/x.ply" "${conf[@]}" --tile-size 20
# A config that cannot run tiled fails in rank 0's plan, while the other ranks wait for their share.
CASE="" expect 2 "block > 0" "$T/x.ply" -- mpirun --quiet -np 2 "$PCSD" denoise "$T/strip.xyz" -o "$T/x.ply" --tile-size 20
finish mpi
