#!/usr/bin/env bash
# experiments/crease_errors.py on hand-made errors: the buckets, MedSq and the crease-oriented sign (a point
# outside a convex crease and one on the open side of a concave crease read the opposite way), and a bad file.
# Usage: test_crease_errors.sh PCSD_BINARY DATA_DIR
source "$(dirname "$0")/lib.sh" "$@"
SCRIPT="$(dirname "$0")/../../experiments/crease_errors.py"
/usr/bin/python3 -c "import numpy" 2>/dev/null || { echo "skipped: /usr/bin/python3 has no numpy"; exit 77; }

# Cube of side 2: 12 convex creases, median edge length 2. Two points outside the top face, one inside it,
# one outside the crease x = z = 1 (nearest to no face's interior).
printf '0.3 -0.2 1.1 0.1\n-0.2 0.3 1.1 0.1\n0.3 0.2 0.9 0.1\n1.05 0.0 1.05 0.0707107\n' >"$T/cube.txt"
/usr/bin/python3 "$SCRIPT" "$DATA/meshes/cube.off" "$T/cube.txt" >"$T/out" 2>&1 || fail "cube: exit code $?"
grep -q "12 crease or boundary edges" "$T/out" || fail "cube: crease count: $(head -1 "$T/out")"
grep -Eq '\[0, 1\) +4 +1\.00e-02 +\+4\.27e-02 +8\.32e-02' "$T/out" || fail "cube: bucket: $(cat "$T/out")"

# Outside the face x = 1 but nearer the plane of the top face, which it does not project into.
printf '1.3 0 0.98 0.3\n' >"$T/side.txt"
/usr/bin/python3 "$SCRIPT" "$DATA/meshes/cube.off" "$T/side.txt" >"$T/out" 2>&1 || fail "side: exit code $?"
grep -Eq '\[0, 1\) +1 +9\.00e-02 +\+3\.00e-01 ' "$T/out" || fail "side: bucket: $(cat "$T/out")"

# A floor (z = 0, normal +z) meeting a wall (x = 0, normal +x) in a concave fold: a point 0.1 above the
# floor near the fold is on the positive side, which a concave crease flips to negative.
cat >"$T/fold.off" <<'MESH'
OFF
6 4 0
0 0 0
4 0 0
4 4 0
0 4 0
0 0 4
0 4 4
3 0 1 2
3 0 2 3
3 0 3 5
3 0 5 4
MESH
printf '0.2 2 0.1 0.1\n' >"$T/fold.txt"
/usr/bin/python3 "$SCRIPT" "$T/fold.off" "$T/fold.txt" >"$T/out" 2>&1 || fail "fold: exit code $?"
grep -q "7 crease or boundary edges" "$T/out" || fail "fold: crease count: $(head -1 "$T/out")"
grep -Eq '\[0, 1\) +1 +1\.00e-02 +-1\.00e-01 ' "$T/out" || fail "fold: bucket: $(cat "$T/out")"

# A cloud instead of a per-point file: one error line, non-zero exit.
printf '0 0 1\n' >"$T/cloud.xyz"
if /usr/bin/python3 "$SCRIPT" "$DATA/meshes/cube.off" "$T/cloud.xyz" >"$T/out" 2>"$T/err"; then
  fail "a 3-column file was accepted"
fi
grep -q "expected 'x y z distance'" "$T/err" || fail "bad file: $(cat "$T/err")"
# A face naming a vertex the mesh does not have: one error line, non-zero exit.
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' >"$T/badface.off"
if /usr/bin/python3 "$SCRIPT" "$T/badface.off" "$T/cube.txt" >"$T/out" 2>"$T/err"; then
  fail "a face on a missing vertex was accepted"
fi
[ "$(wc -l <"$T/err")" = 1 ] && grep -q "badface.off: malformed OFF file (face '3 0 1 7'" "$T/err" ||
  fail "bad mesh: $(cat "$T/err")"
finish crease_errors
