#!/usr/bin/python3
"""Per-point errors by distance to a mesh's creases: where a denoiser loses accuracy near sharp features.

Usage: /usr/bin/python3 experiments/crease_errors.py MESH.off PERPOINT... [--angle 30]
  PERPOINT: `pcsd eval --reference MESH.off --input CLOUD --per-point PERPOINT` (x y z distance per line),
  e.g. of each stage written by `pcsd denoise --save-stages`.

A crease is a mesh edge whose dihedral angle exceeds --angle degrees, or a boundary edge. Each point is
bucketed by its distance to the nearest crease in median edge lengths. For each bucket the script prints
the median squared error (MedSq, as eq. 11's MSE but the median), and the mean and the spread of the error
signed by the side of the surface the point is on, flipped near concave creases: a rounded crease, convex or
concave, leaves a negative mean; a spread with a mean near zero is residual noise.
"""
import argparse

import numpy as np

BUCKETS = [0, 1, 2, 3, 5, 8, np.inf]


def read_off(path):
    """Vertices and triangles of an OFF or COFF file (colours after the coordinates are ignored)."""
    try:
        return parse_off(path)
    except (ValueError, IndexError) as e:
        raise SystemExit(f"{path}: malformed OFF file ({e})")


def parse_off(path):
    lines = [ln.split("#")[0].split() for ln in open(path)]
    lines = [ln for ln in lines if ln]
    if not lines or lines[0][0] not in ("OFF", "COFF"):
        raise SystemExit(f"{path}: not an OFF file (it does not start with OFF or COFF)")
    head = lines[0][1:] if len(lines[0]) > 1 else lines[1]
    start = 1 if len(lines[0]) > 1 else 2
    nv, nf = int(head[0]), int(head[1])
    if len(lines) < start + nv + nf:
        raise ValueError(f"the header promises {nv} vertices and {nf} faces, the file holds {len(lines) - start} lines")
    verts = np.array([ln[:3] for ln in lines[start:start + nv]], float)
    faces = []
    for ln in lines[start + nv:start + nv + nf]:
        k = int(ln[0])
        poly = [int(x) for x in ln[1:1 + k]]
        if len(poly) != k or k < 3 or not all(0 <= v < nv for v in poly):
            raise ValueError(f"face '{' '.join(ln)}' is not a polygon on the {nv} vertices")
        faces += [[poly[0], poly[i], poly[i + 1]] for i in range(1, k - 1)]  # fan-triangulate polygons
    if not faces:
        raise ValueError("no faces")
    return verts, np.array(faces)


def creases(verts, faces, angle):
    """Segments (A, B) of the crease and boundary edges, each one's convexity (+1 convex or boundary,
    −1 concave), the median edge length and the unit face normals."""
    normals = np.cross(verts[faces[:, 1]] - verts[faces[:, 0]], verts[faces[:, 2]] - verts[faces[:, 0]])
    normals /= np.maximum(np.linalg.norm(normals, axis=1), 1e-300)[:, None]
    edge_faces = {}
    for f, tri in enumerate(faces):
        for a, b in ((0, 1), (1, 2), (2, 0)):
            edge_faces.setdefault(tuple(sorted((tri[a], tri[b]))), []).append(f)
    cos_max = np.cos(np.radians(angle))
    sharp, convexity = [], []
    for e, fs in edge_faces.items():
        if len(fs) == 2 and normals[fs[0]] @ normals[fs[1]] >= cos_max:
            continue
        sharp.append(e)
        if len(fs) != 2:
            convexity.append(1.0)
            continue
        # Convex: the second face's far vertex lies below the first face's plane.
        far = [v for v in faces[fs[1]] if v not in e][0]
        convexity.append(-1.0 if (verts[far] - verts[e[0]]) @ normals[fs[0]] > 0 else 1.0)
    edges = np.array(list(edge_faces))
    spacing = np.median(np.linalg.norm(verts[edges[:, 0]] - verts[edges[:, 1]], axis=1))
    sharp = np.array(sharp, int).reshape(-1, 2)
    return verts[sharp[:, 0]], verts[sharp[:, 1]], np.array(convexity), spacing, normals


def vertex_rings(n_verts, faces):
    """The faces around each vertex, padded by repeating one of them: n_verts × the largest valence."""
    ring = [[] for _ in range(n_verts)]
    for f, tri in enumerate(faces):
        for v in tri:
            ring[v].append(f)
    width = max(len(r) for r in ring)
    return np.array([r + [r[0] if r else 0] * (width - len(r)) for r in ring])


def signs(p, nearest, rings, verts, faces, face_normals):
    """Which side of the surface each point is on: the side of the plane of its nearest face, searched among
    the faces around its nearest vertex (exact point-triangle distances)."""
    cand = rings[nearest]                                           # points × width face indices
    a, b, c = (verts[faces[cand, j]] for j in range(3))
    n = face_normals[cand]
    s = ((p[:, None, :] - a) * n).sum(2)                            # signed plane distances
    q = p[:, None, :] - s[..., None] * n                            # projections onto the planes
    inside = np.ones(s.shape, bool)
    edge2 = np.full(s.shape, np.inf)                                # in-plane distance² to the boundary
    for u, v in ((a, b), (b, c), (c, a)):
        uv = v - u
        inside &= (np.cross(uv, q - u) * n).sum(2) >= 0.0           # q left of every directed edge
        t = np.clip(((q - u) * uv).sum(2) / np.maximum((uv ** 2).sum(2), 1e-300), 0.0, 1.0)
        edge2 = np.minimum(edge2, (((u + t[..., None] * uv) - q) ** 2).sum(2))
    dist2 = s ** 2 + np.where(inside, 0.0, edge2)
    best = dist2.argmin(1)
    return np.sign(s[np.arange(len(p)), best])


def chunked_min(points, fn, columns):
    """Row-wise min and argmin of fn(points chunk) (chunk × columns), a few million entries at a time."""
    out = np.empty(len(points)), np.empty(len(points), int)
    chunk = max(1, 2_000_000 // max(columns, 1))
    for s in range(0, len(points), chunk):
        d = fn(points[s:s + chunk, None, :])
        out[0][s:s + chunk], out[1][s:s + chunk] = d.min(1), d.argmin(1)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("mesh")
    ap.add_argument("perpoint", nargs="+")
    ap.add_argument("--angle", type=float, default=30.0, help="dihedral angle of a crease, degrees")
    args = ap.parse_args()
    verts, faces = read_off(args.mesh)
    a, b, convexity, spacing, face_normals = creases(verts, faces, args.angle)
    if len(a) == 0:
        raise SystemExit(f"{args.mesh}: no edge is sharper than {args.angle}° and none is a boundary")
    rings = vertex_rings(len(verts), faces)
    ab = b - a
    ab2 = np.maximum((ab ** 2).sum(1), 1e-300)

    def to_segments(x):
        t = np.clip(((x - a) * ab).sum(2) / ab2, 0.0, 1.0)
        return (((a + t[..., None] * ab) - x) ** 2).sum(2)

    print(f"{args.mesh}: {len(a)} crease or boundary edges (> {args.angle:g}°), median edge length {spacing:.4g}")
    for path in args.perpoint:
        try:
            data = np.loadtxt(path, ndmin=2)
        except ValueError as e:
            raise SystemExit(f"{path}: not a per-point file ({e})")
        if data.shape[1] != 4:
            raise SystemExit(f"{path}: expected 'x y z distance' per line, got {data.shape[1]} columns")
        p, dist = data[:, :3], data[:, 3]
        crease_d2, crease = chunked_min(p, to_segments, len(a))
        crease_d = np.sqrt(crease_d2) / spacing
        _, nearest = chunked_min(p, lambda x: ((verts[None, :, :] - x) ** 2).sum(2), len(verts))
        # Outside the surface near a convex crease, inside near a concave one: both away from a rounded
        # crease, so a rounding bias has one sign whatever the crease.
        signed = signs(p, nearest, rings, verts, faces, face_normals) * convexity[crease] * dist
        print(f"{path}: {len(p)} points, MedSq {np.median(dist ** 2):.3e}, MSE {np.mean(dist ** 2):.3e}")
        print("  crease distance   points     MedSq   signed mean   spread   (signed: + outside a convex crease, inside a concave one)")
        for lo, hi in zip(BUCKETS[:-1], BUCKETS[1:]):
            m = (crease_d >= lo) & (crease_d < hi)
            if not m.any():
                continue
            label = f"[{lo:g}, {hi:g})" if np.isfinite(hi) else f"≥ {lo:g}"
            print(f"  {label:>15}  {m.sum():7d}  {np.median(dist[m] ** 2):.2e}  {signed[m].mean():+.2e}  {signed[m].std():.2e}")


if __name__ == "__main__":
    try:
        main()
    except OSError as e:  # a missing or unreadable file
        raise SystemExit(f"crease_errors.py: {e}")
