#!/usr/bin/env python3
"""Load a mesh's vertices, add noise, denoise, evaluate against the mesh and plot the residuals.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/denoise_mesh.py data/meshes/fandisk.off \
        --sigma 0.01 --output fandisk.png
"""
import argparse

import matplotlib

matplotlib.use("Agg")  # files, not windows: this also runs on a machine without a display
import matplotlib.pyplot as plt
import numpy as np

import pcsd

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("mesh", help=".off or .ply mesh; its vertices are the clean cloud")
parser.add_argument("--sigma", type=float, default=0.01, help="noise std as a fraction of the largest bounding-box side")
parser.add_argument("--config", default=None, help="YAML config (default: the built-in defaults, configs/default.yaml's)")
parser.add_argument("--seed", type=int, default=1, help="noise seed")
parser.add_argument("--output", default="denoised.png", help="the figure")
args = parser.parse_args()

vertices, faces = pcsd.read_mesh(args.mesh)
noisy = pcsd.noise(vertices, args.sigma, seed=args.seed, relative=True)
denoised, summary = pcsd.denoise(noisy, config=args.config)
before = pcsd.evaluate(noisy, vertices, faces, per_point=True)
after = pcsd.evaluate(denoised, vertices, faces, per_point=True)
print(f"{len(noisy)} points, sigma {summary['sigma']}, {summary['time.total']:.1f} s")
print(f"MSE    noisy {before['mse']:.4e}   denoised {after['mse']:.4e}   ({after['mse'] / before['mse']:.3f}x)")
print(f"MedSq  noisy {before['medsq']:.4e}   denoised {after['medsq']:.4e}")

# Both clouds coloured by their distance to the surface, on one colour scale.
fig = plt.figure(figsize=(11, 5))
top = np.sqrt(np.percentile(before["squared"], 99))
for k, (cloud, report, title) in enumerate([(noisy, before, "noisy"), (denoised, after, "denoised")]):
    ax = fig.add_subplot(1, 2, k + 1, projection="3d")
    d = np.sqrt(report["squared"])
    s = ax.scatter(cloud[:, 0], cloud[:, 1], cloud[:, 2], c=d, s=1, cmap="viridis", vmin=0, vmax=top)
    ax.set_title(f"{title}: MSE {report['mse']:.3e}")
    ax.set_box_aspect(np.ptp(cloud, axis=0))
    ax.set_axis_off()
fig.colorbar(s, ax=fig.axes, shrink=0.6, label="distance to the mesh")
fig.savefig(args.output, dpi=120)
print(f"figure: {args.output}")
