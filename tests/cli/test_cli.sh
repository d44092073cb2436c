#!/usr/bin/env bash
# CLI contract: exit codes, one-line errors, no output file on failure, end-to-end success path.
# Usage: test_cli.sh PCSD_BINARY DATA_DIR
set -u
PCSD=$1
DATA=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE PATTERN OUTPUT -- command...: exit code CODE, exactly one stderr line containing PATTERN,
# and OUTPUT (if not "-") absent afterwards.
expect() {
  local code=$1 pattern=$2 output=$3
  shift 4
  "$@" >"$T/stdout" 2>"$T/stderr"
  local rc=$?
  local lines
  lines=$(wc -l <"$T/stderr")
  [ "$rc" = "$code" ] || fail "[$*] exit $rc, expected $code; stderr: $(cat "$T/stderr")"
  [ "$lines" = 1 ] || fail "[$*] $lines stderr lines, expected 1: $(cat "$T/stderr")"
  grep -qF -- "$pattern" "$T/stderr" || fail "[$*] stderr lacks '$pattern': $(cat "$T/stderr")"
  if [ "$output" != - ] && [ -e "$output" ]; then fail "[$*] left an output file $output"; fi
  ls "$T" | grep -q '\.tmp\.' && fail "[$*] left a temporary file"
}

"$PCSD" noise "$DATA/meshes/fandisk.off" -o "$T/n.ply" --sigma 0.01 --seed 1 --quiet || fail "noise failed"
out="$T/out.ply"

# Config errors: exit 2.
printf 'mls:\n  radiuss: 3\n' >"$T/unknown.yaml"
expect 2 "mls.radiuss ($T/unknown.yaml:2): unknown key" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/unknown.yaml"
expect 2 "unknown denoiser type 'nope' (registered: bilateral," "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set pilot.type=nope
expect 2 "unknown denoiser type 'nope'" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set method=nope
printf 'mls: [1, 2\n' >"$T/bad.yaml"
expect 2 "not valid YAML" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/bad.yaml"
expect 2 "mls.k (--set): expected an integer, got 'abc'" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set mls.k=abc
expect 2 "mls.radius (--set): must be > 0, got -1" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set mls.radius=-1
expect 2 "mls.radius (--set): must be > 0, got 0" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set mls.radius=0
expect 2 "noise.sigma" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set noise.sigma=loud
expect 2 "expected key.path=value" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set oops
expect 2 "cannot open" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/none.yaml"
expect 2 "--threads" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --threads 0
expect 2 "--threads" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --threads many
expect 2 "--sigma must be a positive number" "$out" -- "$PCSD" noise "$T/n.ply" -o "$out" --sigma -1
expect 2 "--count must be 1 to 1e9 points, not 0" "$out" -- "$PCSD" sample "$DATA/meshes/fandisk.off" -o "$out" --count 0
expect 2 "--count must be 1 to 1e9 points, not -5" "$out" -- "$PCSD" sample "$DATA/meshes/fandisk.off" -o "$out" --count -5
expect 3 "has no faces" "$out" -- "$PCSD" sample "$T/n.ply" -o "$out" --count 10
expect 2 "see pcsd --help" - -- "$PCSD" frobnicate
expect 2 "see pcsd --help" - -- "$PCSD" denoise "$T/n.ply"

# Input/output errors: exit 3.
expect 3 "$T/missing.ply: cannot open" "$out" -- "$PCSD" denoise "$T/missing.ply" -o "$out"
head -c 2000 "$T/n.ply" >"$T/trunc.ply"
expect 3 "truncated binary body" "$out" -- "$PCSD" denoise "$T/trunc.ply" -o "$out"
expect 3 "does not exist" "$T/nodir/out.ply" -- "$PCSD" denoise "$T/n.ply" -o "$T/nodir/out.ply"
expect 3 "does not exist" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --save-stages "$T/nodir/s"
expect 3 "unknown file extension '.stl'" "$T/out.stl" -- "$PCSD" denoise "$T/n.ply" -o "$T/out.stl"
mkdir "$T/dir.ply"
expect 3 "is a directory" "$out" -- "$PCSD" denoise "$T/dir.ply" -o "$out"
: >"$T/empty.xyz"
expect 3 "empty file" "$out" -- "$PCSD" denoise "$T/empty.xyz" -o "$out"
printf '0 0 0\n1 2 x\n' >"$T/garbage.xyz"
expect 3 "garbage.xyz:2: 'x' is not a number" "$out" -- "$PCSD" denoise "$T/garbage.xyz" -o "$out"
expect 3 "has no faces" - -- "$PCSD" eval --reference "$T/n.ply" --input "$T/n.ply"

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

if [ "$failures" -gt 0 ]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
