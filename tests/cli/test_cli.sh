#!/usr/bin/env bash
# CLI contract, the success paths: outputs, summaries, stages, thread-count independence, sampling, configs.
# The error paths are in test_bad_inputs.sh.
# Usage: test_cli.sh PCSD_BINARY DATA_DIR
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh" "$@"

"$PCSD" noise "$DATA/meshes/fandisk.off" -o "$T/n.ply" --sigma 0.01 --seed 1 --quiet || fail "noise failed"
out="$T/out.ply"

# Success path (MLS on fandisk: fast; the collaborative method is checked on a small cloud below).
mls="--config $(dirname "$0")/../../configs/mls.yaml"
"$PCSD" denoise "$T/n.ply" -o "$out" $mls --quiet 2>"$T/stderr" || fail "denoise failed: $(cat "$T/stderr")"
[ -s "$T/stderr" ] && fail "--quiet printed: $(cat "$T/stderr")"
"$PCSD" eval --reference "$DATA/meshes/fandisk.off" --input "$out" >"$T/eval.txt" || fail "eval failed"
grep -q '^points  *6475$' "$T/eval.txt" || fail "eval does not report 6475 points: $(cat "$T/eval.txt")"
grep -q '^mse ' "$T/eval.txt" || fail "eval lacks mse"
"$PCSD" eval --reference "$DATA/meshes/fandisk.off" --input "$out" --per-point "$T/d.txt" >/dev/null || fail "eval --per-point"
[ "$(awk 'NF == 4' "$T/d.txt" | wc -l)" = 6475 ] || fail "eval --per-point did not write 6475 'x y z d' lines"
expect 3 "does not exist" - -- "$PCSD" eval --reference "$DATA/meshes/fandisk.off" --input "$out" --per-point "$T/nodir/d.txt"
"$PCSD" eval --reference "$DATA/meshes/fandisk.off" --input "$out" --json --align | grep -q '"aligned": true' || fail "eval --json --align"
"$PCSD" denoise "$T/n.ply" -o "$T/j.ply" $mls --json >"$T/summary.json" 2>/dev/null || fail "denoise --json"
grep -q '"points": 6475' "$T/summary.json" || fail "summary JSON lacks points"
# The collaborative method end to end, and the same bytes for any thread count.
"$PCSD" noise "$DATA/meshes/elephant.off" -o "$T/e.ply" --sigma 0.01 --relative --seed 2 --quiet
small="--set similarity.window=30 --set laplacian.eigenvectors=20"
"$PCSD" denoise "$T/e.ply" -o "$T/t1.ply" $small --threads 1 --quiet || fail "pcsd denoise (1 thread) failed"
"$PCSD" denoise "$T/e.ply" -o "$T/t2.ply" $small --threads 2 --json --save-stages "$T/s" >"$T/pcsd.json" ||
  fail "pcsd denoise (2 threads) failed"
cmp -s "$T/t1.ply" "$T/t2.ply" || fail "output differs between --threads 1 and 2"
"$PCSD" denoise "$T/e.ply" -o "$T/t3.ply" $small --threads 2 --quiet || fail "pcsd denoise (2 threads, again) failed"
cmp -s "$T/t2.ply" "$T/t3.ply" || fail "output differs between two runs with --threads 2"
grep -q '"points_restored": 0' "$T/pcsd.json" || fail "the run summary lacks points_restored = 0"
# Progress: on a terminal's stderr (script(1) provides one), never with --quiet, never into a file.
if command -v script >/dev/null; then
  script -qfec "'$PCSD' denoise '$T/e.ply' -o '$T/tty.ply' $small" "$T/tty.log" >/dev/null || fail "denoise on a terminal failed"
  grep -q 'phase 2 groups: [0-9]* of [0-9]*' "$T/tty.log" || fail "no progress line on a terminal: $(head -c 300 "$T/tty.log")"
  cmp -s "$T/t2.ply" "$T/tty.ply" || fail "showing progress changed the output"
  script -qfec "'$PCSD' denoise '$T/e.ply' -o '$T/tty.ply' $small --quiet" "$T/tty.log" >/dev/null
  grep -q 'groups' "$T/tty.log" && fail "--quiet on a terminal showed progress"
fi
"$PCSD" denoise "$T/e.ply" -o "$T/f.ply" $small 2>"$T/summary.txt"
grep -q 'groups: ' "$T/summary.txt" && fail "progress was written into a file"
grep -q 'points_restored' "$T/summary.txt" || fail "the text summary lacks points_restored"
# --save-stages: the phase-I snapshot is exactly what a one-phase run returns.
"$PCSD" denoise "$T/e.ply" -o "$T/p1.ply" $small --set pipeline.phases=1 --quiet || fail "pcsd denoise (phases=1) failed"
[ -s "$T/s.pilot.ply" ] || fail "--save-stages wrote no pilot"
cmp -s "$T/s.phase1.ply" "$T/p1.ply" || fail "--save-stages phase1 differs from a phases=1 run"
grep -q '"phase2.groups"' "$T/pcsd.json" || fail "the run summary lacks phase II"
# sample: area-uniform points on the mesh, the requested count, the same for the same seed.
"$PCSD" sample "$DATA/meshes/fandisk.off" -o "$T/s1.ply" --count 500 --seed 4 --quiet || fail "sample failed"
"$PCSD" sample "$DATA/meshes/fandisk.off" -o "$T/s2.ply" --count 500 --seed 4 --quiet
cmp -s "$T/s1.ply" "$T/s2.ply" || fail "sample is not reproducible for a seed"
"$PCSD" eval --reference "$DATA/meshes/fandisk.off" --input "$T/s1.ply" --json >"$T/s.json" || fail "eval of a sample failed"
grep -q '"points": 500' "$T/s.json" || fail "sample did not write 500 points"
python3 -c "import json,sys; sys.exit(0 if json.load(open('$T/s.json'))['mse'] < 1e-20 else 1)" || fail "sampled points are not on the mesh"
"$PCSD" config show --set mls.radius=2.5 | grep -q 'radius: 2.5' || fail "config show does not reflect --set"
# configs/default.yaml is the built-in default, spelled out: the two must not drift apart.
"$PCSD" config show >"$T/builtin.yaml" && "$PCSD" config show --config "$(dirname "$0")/../../configs/default.yaml" >"$T/default.yaml" &&
  cmp -s "$T/builtin.yaml" "$T/default.yaml" || fail "configs/default.yaml differs from the built-in defaults: $(diff "$T/builtin.yaml" "$T/default.yaml" | head -4)"
for c in "$(dirname "$0")"/../../configs/*.yaml; do
  "$PCSD" config show --config "$c" >/dev/null || fail "$c does not load"
done

finish CLI
