#!/usr/bin/env bash
# The bad-input matrix: every malformed file, config and command-line value gets one error line naming
# what is wrong and where, the documented exit code (2 usage/config, 3 file) and no output file;
# degenerate but valid clouds are processed and come back finite, one point per input point, inside the
# input's bounding box. With MATRIX_TABLE=FILE the matrix is also written as a Markdown table.
# Usage: test_bad_inputs.sh PCSD_BINARY DATA_DIR
# PCSD_TEST_QUICK=1 (the sanitizer run) gives the collaborative method smaller groups on the valid clouds.
# shellcheck source=lib.sh
source "$(dirname "$0")/lib.sh" "$@"
[ -n "${MATRIX_TABLE:-}" ] && printf '| case | message | exit |\n|---|---|---|\n' >"$MATRIX_TABLE"

"$PCSD" noise "$DATA/meshes/elephant.off" -o "$T/n.ply" --sigma 0.01 --relative --seed 2 --quiet || fail "noise failed"
out="$T/out.ply"
quick=()
[ -n "${PCSD_TEST_QUICK:-}" ] && quick=(--set similarity.window=30 --set laplacian.eigenvectors=10 --set similarity.max_group=4)

# ---- files (exit 3) --------------------------------------------------------------------------------
python3 - "$T" <<'PY'
import math, os, random, struct, sys
T = sys.argv[1]
def write(name, data, mode="w"):
    with open(os.path.join(T, name), mode) as f: f.write(data)
def ascii_ply(header_lines, body):
    return "ply\nformat ascii 1.0\n" + "".join(l + "\n" for l in header_lines) + "end_header\n" + body
xyz3 = ["property float x", "property float y", "property float z"]
write("no_magic.ply", "plx\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n")
write("bad_format.ply", "ply\nformat text 1.0\nelement vertex 1\n" + "\n".join(xyz3) + "\nend_header\n0 0 0\n")
write("no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 1\n" + "\n".join(xyz3) + "\n0 0 0\n")
write("property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nelement vertex 1\nproperty float y\nproperty float z\nend_header\n0 0 0\n")
write("no_z.ply", ascii_ply(["element vertex 1", "property float x", "property float y"], "0 0\n"))
write("list_x.ply", ascii_ply(["element vertex 2", "property list uchar float x", "property float y", "property float z"],
                               "1 0 0 0\n1 1 1 1\n"))
write("short_ascii.ply", ascii_ply(["element vertex 5"] + xyz3, "0 0 0\n1 0 0\n0 1 0\n"))
write("inf_ascii.ply", ascii_ply(["element vertex 3"] + xyz3, "0 0 0\n1 inf 0\n0 1 0\n"))
pts = [(math.cos(i), math.sin(i), 0.01 * i) for i in range(200)]
def binary_ply(points, endian, count=None):
    fmt = "binary_little_endian" if endian == "<" else "binary_big_endian"
    head = "ply\nformat %s 1.0\nelement vertex %d\nproperty double x\nproperty double y\nproperty double z\nend_header\n" % (
        fmt, len(points) if count is None else count)
    return head.encode() + b"".join(struct.pack(endian + "3d", *p) for p in points)
write("nan_binary.ply", binary_ply(pts[:10] + [(float("nan"), 0, 0)] + pts[10:], "<"), "wb")
write("big_endian.ply", binary_ply(pts, ">"), "wb")
write("little_endian.ply", binary_ply(pts, "<"), "wb")
write("nan.xyz", "0 0 0\n1 nan 0\n")
write("garbage.xyz", "0 0 0\n1 2 x\n")
write("columns.xyz", "0 0 0\n1 2\n")
write("face_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")
write("cloud.stl", "solid x\nendsolid x\n")
PY
head -c 2000 "$T/n.ply" >"$T/trunc.ply"
mkdir "$T/dir.ply"
: >"$T/empty.xyz"

CASE="missing file" expect 3 "missing.ply: cannot open: No such file or directory" "$out" -- "$PCSD" denoise "$T/missing.ply" -o "$out"
CASE="empty file" expect 3 "empty.xyz: empty file" "$out" -- "$PCSD" denoise "$T/empty.xyz" -o "$out"
CASE="directory as input" expect 3 "dir.ply: is a directory" "$out" -- "$PCSD" denoise "$T/dir.ply" -o "$out"
CASE="unknown input extension" expect 3 "cloud.stl: unknown file extension '.stl'" "$out" -- "$PCSD" denoise "$T/cloud.stl" -o "$out"
CASE="unknown output extension" expect 3 "unknown file extension '.stl'" "$T/out.stl" -- "$PCSD" denoise "$T/n.ply" -o "$T/out.stl"
CASE="PLY: no 'ply' magic" expect 3 "no_magic.ply:1:" "$out" -- "$PCSD" denoise "$T/no_magic.ply" -o "$out"
CASE="PLY: unknown format" expect 3 "bad_format.ply:2:" "$out" -- "$PCSD" denoise "$T/bad_format.ply" -o "$out"
CASE="PLY: no end_header" expect 3 "no_end_header.ply" "$out" -- "$PCSD" denoise "$T/no_end_header.ply" -o "$out"
CASE="PLY: property before any element" expect 3 "property_first.ply:3:" "$out" -- "$PCSD" denoise "$T/property_first.ply" -o "$out"
CASE="PLY: vertex without z" expect 3 "no_z.ply" "$out" -- "$PCSD" denoise "$T/no_z.ply" -o "$out"
CASE="PLY: list property in the vertex element" expect 3 "list_x.ply:3: vertex coordinate 'x' is a list property" "$out" -- "$PCSD" denoise "$T/list_x.ply" -o "$out"
CASE="PLY: more vertices declared than the body has (ASCII)" expect 3 "short_ascii.ply" "$out" -- "$PCSD" denoise "$T/short_ascii.ply" -o "$out"
CASE="PLY: truncated binary body" expect 3 "trunc.ply:4: truncated binary body" "$out" -- "$PCSD" denoise "$T/trunc.ply" -o "$out"
CASE="PLY: NaN coordinate (binary)" expect 3 "nan_binary.ply: byte" "$out" -- "$PCSD" denoise "$T/nan_binary.ply" -o "$out"
CASE="PLY: Inf coordinate (ASCII)" expect 3 "inf_ascii.ply:" "$out" -- "$PCSD" denoise "$T/inf_ascii.ply" -o "$out"
CASE="XYZ: NaN coordinate" expect 3 "nan.xyz:2: non-finite coordinate (NaN or Inf)" "$out" -- "$PCSD" denoise "$T/nan.xyz" -o "$out"
CASE="XYZ: text garbage on a line" expect 3 "garbage.xyz:2: 'x' is not a number" "$out" -- "$PCSD" denoise "$T/garbage.xyz" -o "$out"
CASE="XYZ: a line with 2 numbers" expect 3 "columns.xyz:2: expected 3 numbers as on line 1, found 2 fields" "$out" -- "$PCSD" denoise "$T/columns.xyz" -o "$out"
CASE="OFF: face names a missing vertex" expect 3 "face_index.off:6: bad vertex index '7' (3 vertices)" - -- "$PCSD" eval --reference "$T/face_index.off" --input "$T/n.ply"
CASE="mesh without faces" expect 3 "has no faces" - -- "$PCSD" eval --reference "$T/n.ply" --input "$T/n.ply"
CASE="output folder missing" expect 3 "does not exist" "$T/nodir/out.ply" -- "$PCSD" denoise "$T/n.ply" -o "$T/nodir/out.ply"
CASE="--save-stages folder missing" expect 3 "does not exist" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --save-stages "$T/nodir/s"

# ---- configs and command-line values (exit 2) -------------------------------------------------------
printf 'mls: [1, 2\n' >"$T/bad.yaml"
printf 'mls:\n  radiuss: 3\n' >"$T/unknown.yaml"
printf 'patch:\n  radius: [1, 2]\n' >"$T/type.yaml"
printf 'laplacian: {type: cotan}\n' >"$T/unknown_type.yaml"
printf '\x00\x01\x02binary' >"$T/binary.yaml"
CASE="YAML that is not YAML" expect 2 "bad.yaml' line 2: not valid YAML" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/bad.yaml"
CASE="binary bytes as a config" expect 2 "binary.yaml" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/binary.yaml"
CASE="unknown key" expect 2 "mls.radiuss ($T/unknown.yaml:2): unknown key (did you mean 'radius'?)" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/unknown.yaml"
CASE="wrong type (file)" expect 2 "patch.radius ($T/type.yaml:2)" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/type.yaml"
CASE="wrong type (--set)" expect 2 "mls.k (--set): expected an integer, got 'abc'" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set mls.k=abc
CASE="negative radius" expect 2 "patch.radius (--set): must be > 0, got -1" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set patch.radius=-1
CASE="zero radius" expect 2 "mls.radius (--set): must be > 0, got 0" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set mls.radius=0
CASE="unknown type: (file)" expect 2 "unknown laplacian type 'cotan' (registered: belkin, knn_graph" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/unknown_type.yaml"
CASE="unknown type: (--set)" expect 2 "unknown denoiser type 'nope' (registered: bilateral," "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set pilot.type=nope
CASE="unknown method" expect 2 "unknown denoiser type 'nope'" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set method=nope
CASE="sigma not a number" expect 2 "noise.sigma" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set noise.sigma=loud
CASE="--set without =" expect 2 "expected key.path=value" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --set oops
CASE="missing config file" expect 2 "none.yaml': cannot open" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/none.yaml"
printf 'extends: %s\n' "$T" >"$T/extends_dir.yaml"
printf 'extends: /dev/zero\n' >"$T/extends_dev.yaml"
CASE="config extends a folder" expect 2 "config file '$T': not a regular file" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/extends_dir.yaml"
CASE="config extends /dev/zero" expect 2 "config file '/dev/zero': not a regular file" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T/extends_dev.yaml"
CASE="a folder as the config" expect 2 "not a regular file" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --config "$T"
CASE="--threads 0" expect 2 "--threads" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --threads 0
CASE="--threads many" expect 2 "--threads" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --threads many
CASE="--tile-size negative" expect 2 "--tile-size" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --tile-size -1
CASE="--tile-size too small" expect 2 "tile size: 1e-300 is too small" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --tile-size 1e-300 --config "$(dirname "$0")/../../configs/tiled.yaml"
CASE="--tile-size with a global seeding" expect 2 "sampling: tiled runs need" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --tile-size 1
CASE="--tile-size with --save-stages" expect 2 "--save-stages" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --tile-size 1 --save-stages "$T/st"
CASE="--tile-spill without --tile-size" expect 2 "--tile-spill: needs --tile-size" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --tile-spill "$T"
CASE="--tile-spill folder missing" expect 3 "tile spill folder" "$out" -- "$PCSD" denoise "$T/n.ply" -o "$out" --tile-size 1 --tile-spill "$T/no-such-folder" --config "$(dirname "$0")/../../configs/tiled.yaml"
CASE="noise --sigma -1" expect 2 "--sigma must be a positive number" "$out" -- "$PCSD" noise "$T/n.ply" -o "$out" --sigma -1
CASE="sample --count 0" expect 2 "--count must be 1 to 1e9 points, not 0" "$out" -- "$PCSD" sample "$DATA/meshes/fandisk.off" -o "$out" --count 0
CASE="sample --count -5" expect 2 "--count must be 1 to 1e9 points, not -5" "$out" -- "$PCSD" sample "$DATA/meshes/fandisk.off" -o "$out" --count -5
CASE="sample from a cloud" expect 3 "has no faces" "$out" -- "$PCSD" sample "$T/n.ply" -o "$out" --count 10
CASE="unknown command" expect 2 "unknown command 'frobnicate' (see pcsd --help)" - -- "$PCSD" frobnicate
CASE="no output given" expect 2 "see pcsd --help" - -- "$PCSD" denoise "$T/n.ply"

# ---- degenerate but valid clouds: processed (exit 0), finite, one point per input point, in the box ----
python3 - "$T" <<'PY'
import math, os, random, sys
T = sys.argv[1]
rng = random.Random(1)
def xyz(name, pts):
    with open(os.path.join(T, name), "w") as f:
        for p in pts: f.write("%.17g %.17g %.17g\n" % p)
xyz("one.xyz", [(1.0, 2.0, 3.0)])
xyz("two.xyz", [(1.0, 2.0, 3.0), (1.0, 2.0, 3.5)])
xyz("ten.xyz", [(rng.random(), rng.random(), 0.01 * rng.gauss(0, 1)) for _ in range(10)])
xyz("identical.xyz", [(1.0, 2.0, 3.0)] * 500)
t = [rng.random() for _ in range(500)]
xyz("collinear.xyz", [(s, 2 * s, 3 * s) for s in t])
xyz("collinear_noisy.xyz", [(s + rng.gauss(0, 1e-3), 2 * s + rng.gauss(0, 1e-3), 3 * s) for s in t])
plane = [(rng.random(), rng.random()) for _ in range(1500)]
xyz("planar.xyz", [(u, v, 0.0) for u, v in plane])
noisy_plane = [(u, v, rng.gauss(0, 0.005)) for u, v in plane]
xyz("duplicated.xyz", noisy_plane + noisy_plane[:500])
PY
# check_cloud IN OUT: OUT has as many points as IN, all finite, inside IN's box grown by 5% of its largest side.
check_cloud() {
  python3 - "$1" "$2" <<'PY'
import math, struct, sys
def read(path):
    data = open(path, "rb").read()
    if path.endswith(".xyz"):
        return [tuple(map(float, l.split()[:3])) for l in data.decode().splitlines() if l.strip()]
    end = data.index(b"end_header\n") + len(b"end_header\n")
    head = data[:end].decode().splitlines()
    n = int(next(l for l in head if l.startswith("element vertex")).split()[2])
    e = ">" if any("big_endian" in l for l in head) else "<"
    return [struct.unpack_from(e + "3d", data, end + 24 * i) for i in range(n)]
a, b = read(sys.argv[1]), read(sys.argv[2])
if len(a) != len(b): sys.exit("%d points in, %d out" % (len(a), len(b)))
if not all(math.isfinite(c) for p in b for c in p): sys.exit("non-finite output")
lo = [min(p[k] for p in a) for k in range(3)]; hi = [max(p[k] for p in a) for k in range(3)]
m = 0.05 * max(h - l for l, h in zip(lo, hi)) + 1e-9
if any(p[k] < lo[k] - m or p[k] > hi[k] + m for p in b for k in range(3)): sys.exit("output outside the input's box")
PY
}
valid() {  # valid CASE INPUT OUTPUT [options...]
  local name=$1 in=$2 o=$3
  shift 3
  timeout 300 "$PCSD" denoise "$in" -o "$o" --quiet "${quick[@]}" "$@" 2>"$T/stderr"
  local rc=$?
  if [ "$rc" != 0 ]; then fail "[$name] exit $rc: $(cat "$T/stderr")"; row "$name" "**failed**" "$rc"; return; fi
  local why
  why=$(check_cloud "$in" "$o" 2>&1) || { fail "[$name] $why"; row "$name" "**$why**" 0; return; }
  row "$name" "processed: finite, one point per input point, inside the box" 0
}
valid "1 point" "$T/one.xyz" "$T/one.out.xyz"
valid "2 points (fewer than any neighbourhood)" "$T/two.xyz" "$T/two.out.xyz"
valid "10 points (fewer than a patch needs)" "$T/ten.xyz" "$T/ten.out.xyz"
valid "500 identical points" "$T/identical.xyz" "$T/identical.out.xyz"
valid "collinear points" "$T/collinear.xyz" "$T/collinear.out.xyz"
valid "collinear points, 0.1% noise" "$T/collinear_noisy.xyz" "$T/collinear_noisy.out.xyz"
valid "a perfectly planar cloud" "$T/planar.xyz" "$T/planar.out.xyz"
valid "duplicated points (a third of a noisy plane twice)" "$T/duplicated.xyz" "$T/duplicated.out.xyz"
# Big-endian PLY is valid: the same cloud as the little-endian file, so the same output.
valid "PLY: big-endian body" "$T/big_endian.ply" "$T/be.out.ply" --method mls
"$PCSD" denoise "$T/little_endian.ply" -o "$T/le.out.ply" --method mls --quiet
cmp -s "$T/be.out.ply" "$T/le.out.ply" || fail "big-endian PLY gave another result than the same little-endian cloud"

# Survey coordinates: 10⁶ units from the origin gives the centred cloud's result, translated back; and 1%
# uniform outliers in the box. Both are made from the noisy elephant.
python3 - "$T" <<'PY'
import random, struct, sys
T = sys.argv[1]
data = open(T + "/n.ply", "rb").read()
end = data.index(b"end_header\n") + len(b"end_header\n")
n = int(next(l for l in data[:end].decode().splitlines() if l.startswith("element vertex")).split()[2])
pts = [struct.unpack_from("<3d", data, end + 24 * i) for i in range(n)]
def xyz(name, points):
    with open(T + "/" + name, "w") as f:
        for p in points: f.write("%.17g %.17g %.17g\n" % tuple(p))
off = (1e6, -2e6, 1e6)
xyz("far.xyz", [[c + o for c, o in zip(p, off)] for p in pts])
xyz("near.xyz", [[(c + o) - o for c, o in zip(p, off)] for p in pts])  # the same rounding, moved back
lo = [min(p[k] for p in pts) for k in range(3)]; hi = [max(p[k] for p in pts) for k in range(3)]
rng = random.Random(3)
xyz("outliers.xyz", pts + [[rng.uniform(lo[k], hi[k]) for k in range(3)] for _ in range(n // 100)])
xyz("inliers.xyz", pts)
PY
for m in mls pcsd; do
  "$PCSD" denoise "$T/far.xyz" -o "$T/far.$m.xyz" --method $m --quiet "${quick[@]}" || fail "[offset $m] denoise failed"
  "$PCSD" denoise "$T/near.xyz" -o "$T/near.$m.xyz" --method $m --quiet "${quick[@]}" || fail "[offset $m] denoise failed"
done
offset_check=$(python3 - "$T" "$DATA/meshes/elephant.off" <<'PY'
import sys
T = sys.argv[1]
def read(p): return [tuple(map(float, l.split())) for l in open(p) if l.strip()]
off = (1e6, -2e6, 1e6)
far = {m: [tuple(c - o for c, o in zip(p, off)) for p in read(T + "/far.%s.xyz" % m)] for m in ("mls", "pcsd")}
near = {m: read(T + "/near.%s.xyz" % m) for m in ("mls", "pcsd")}
# MLS is a direct method: the same points to the rounding of the translation (1e-10 here; size ~1).
d = max(max(abs(a - b) for a, b in zip(p, q)) for p, q in zip(far["mls"], near["mls"]))
print("%.1e" % d)
if d > 1e-7: sys.exit(1)
PY
) || fail "[offset] $offset_check"
# The collaborative method's ICP stopping rule, μ test and thresholds are discrete: a 1e-10 change of the
# input (the translation's rounding) changes some decisions, as any perturbation does, so its result is
# compared by accuracy: the same MSE within 5% (what any 1e-10 perturbation of the input moves it by).
mse() { "$PCSD" eval --reference "$2" --input "$1" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['mse'])"; }
python3 - "$T" <<'PY'
import sys
T = sys.argv[1]
off = (1e6, -2e6, 1e6)
with open(T + "/far.pcsd.back.xyz", "w") as f:
    for l in open(T + "/far.pcsd.xyz"):
        if l.strip(): f.write("%.17g %.17g %.17g\n" % tuple(float(c) - o for c, o in zip(l.split(), off)))
PY
far_mse=$(mse "$T/far.pcsd.back.xyz" "$DATA/meshes/elephant.off")
near_mse=$(mse "$T/near.pcsd.xyz" "$DATA/meshes/elephant.off")
python3 -c "import sys; sys.exit(0 if abs($far_mse / $near_mse - 1) < 0.05 else 1)" ||
  fail "[offset pcsd] MSE $far_mse 10⁶ units away, $near_mse at the origin"
row "cloud 10⁶ units from the origin" "$(printf 'processed: MLS within %s of the result at the origin; pcsd MSE %.4e against %.4e' "$offset_check" "$far_mse" "$near_mse")" 0

# The outliers: processed, and the inliers still come out better than they went in.
valid "1% uniform outliers" "$T/outliers.xyz" "$T/outliers.out.xyz"
head -n "$(wc -l <"$T/inliers.xyz")" "$T/outliers.out.xyz" >"$T/inliers.out.xyz"
in_mse=$(mse "$T/inliers.xyz" "$DATA/meshes/elephant.off")
out_mse=$(mse "$T/inliers.out.xyz" "$DATA/meshes/elephant.off")
python3 -c "import sys; sys.exit(0 if $out_mse < $in_mse else 1)" ||
  fail "[outliers] inlier MSE $out_mse after denoising, $in_mse before"

finish bad-input
