#!/usr/bin/python3
"""Figures of a `pcsd experiment` folder: MSE vs σ per method, ablation bars, residual renderings.

Usage: /usr/bin/python3 experiments/plots.py OUTPUT_DIR   (Debian's python3-matplotlib)
Reads OUTPUT_DIR/summary.csv and OUTPUT_DIR/outputs/*.txt (x y z error per point, written by the harness).
"""
import csv
import glob
import math
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm, Normalize  # noqa: E402


def read_summary(folder):
    with open(os.path.join(folder, "summary.csv"), newline="") as f:
        return list(csv.DictReader(f))


def mse_vs_sigma(folder, rows):
    cases = defaultdict(lambda: defaultdict(list))  # (model, kind) -> label -> [(sigma, mse, std)]
    # Only an experiment with parameter grids has tuned rows that differ from the defaults.
    tuned_any = any(r["variant"] not in ("default", "input", "ablation") for r in rows)
    for r in rows:
        if not r["mse"]:
            continue
        if r["method"] == "noisy":
            label = "noisy input"
        elif r["tuned"] == "1":
            label = r["method"]
        else:
            continue
        cases[(r["model"], r["kind"])][label].append((float(r["level"]), float(r["mse"]), float(r["mse_std"] or 0)))
    made = []
    for (model, kind), series in cases.items():
        levels = sorted({s for pts in series.values() for s, _, _ in pts})
        if len(levels) < 2:
            continue
        fig, ax = plt.subplots(figsize=(7, 5))
        for label, pts in sorted(series.items(), key=lambda kv: (kv[0] != "noisy input", kv[0])):
            pts.sort()
            xs, ys, es = zip(*pts)
            style = dict(linestyle="--", color="0.4") if label == "noisy input" else dict(marker="o")
            ax.errorbar(xs, ys, yerr=es, label=label, capsize=3, **style)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("noise level σ")
        ax.set_ylabel("MSE (eq. 11), mean over seeds")
        ax.set_title(f"{model}, {kind} noise: " + ("tuned methods" if tuned_any else "default configurations"))
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        name = os.path.join(folder, f"mse_vs_sigma_{model}_{kind}.png")
        fig.tight_layout()
        fig.savefig(name, dpi=120)
        plt.close(fig)
        made.append(name)
    return made


def ablations(folder, rows):
    cases = defaultdict(dict)  # (model, kind) -> (swap, level) -> mse
    for r in rows:
        if r["variant"] == "ablation" and r["mse"]:
            cases[(r["model"], r["kind"])][(r["method"], float(r["level"]))] = float(r["mse"])
    made = []
    for (model, kind), values in cases.items():
        levels = sorted({lv for _, lv in values})
        swaps = [s for s in dict.fromkeys(s for s, _ in values) if s != "base"]
        if not swaps:
            continue
        fig, ax = plt.subplots(figsize=(max(7, 0.6 * len(swaps) * len(levels)), 5))
        width = 0.8 / len(levels)
        for k, lv in enumerate(levels):
            base = values.get(("base", lv))
            ratios = [values.get((s, lv), math.nan) / base if base else math.nan for s in swaps]
            ax.bar([i + k * width for i in range(len(swaps))], ratios, width, label=f"σ = {lv}")
        ax.axhline(1.0, color="k", linewidth=1)
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(swaps))])
        ax.set_xticklabels(swaps, rotation=30, ha="right", fontsize=8)
        ax.set_ylabel("MSE / MSE of the base config")
        ax.set_title(f"{model}, {kind} noise: one stage swapped at a time")
        ax.legend(fontsize=8)
        fig.tight_layout()
        name = os.path.join(folder, f"ablations_{model}_{kind}.png")
        fig.savefig(name, dpi=120)
        plt.close(fig)
        made.append(name)
    return made


def load_points(path):
    xs, ys, zs, es = [], [], [], []
    with open(path) as f:
        for line in f:
            x, y, z, e = map(float, line.split())
            xs.append(x), ys.append(y), zs.append(z), es.append(e)
    return xs, ys, zs, es


def renderings(folder):
    groups = defaultdict(dict)  # (model, kind, level) -> method -> file
    for path in glob.glob(os.path.join(folder, "outputs", "*.txt")):
        model, kind, level, method = os.path.basename(path)[:-4].split("__")
        groups[(model, kind, level)][method] = path
    made = []
    for (model, kind, level), files in sorted(groups.items()):
        order = ["noisy"] + sorted(m for m in files if m != "noisy")
        data = {m: load_points(files[m]) for m in order if m in files}
        errors = [e for m in data for e in data[m][3]]
        has_truth = any(e > 0 for e in errors)
        n = len(data)
        cols = min(n, 4)
        rows_ = (n + cols - 1) // cols
        fig = plt.figure(figsize=(4.6 * cols + 1.2, 4.6 * rows_))
        fig.subplots_adjust(left=0.0, right=0.88, bottom=0.0, top=0.92, wspace=0.0, hspace=0.05)
        if has_truth:
            positive = sorted(e for e in errors if e > 0)
            lo = positive[len(positive) // 100] if positive else 1e-6
            hi = positive[-1] if positive else 1.0
            norm = LogNorm(vmin=max(lo, hi * 1e-4), vmax=hi)
        for i, m in enumerate(data):
            xs, ys, zs, es = data[m]
            ax = fig.add_subplot(rows_, cols, i + 1, projection="3d")
            colour = es if has_truth else zs
            size = min(6.0, max(0.5, 12000.0 / len(xs)))
            sc = ax.scatter(xs, ys, zs, c=[max(c, 1e-12) for c in colour] if has_truth else colour, s=size,
                            cmap="inferno" if has_truth else "viridis",
                            norm=norm if has_truth else Normalize(min(zs), max(zs)), linewidths=0)
            ax.set_title(m, fontsize=10)
            ax.set_axis_off()
            ax.view_init(elev=25, azim=-60)
            spans = [max(v) - min(v) for v in (xs, ys, zs)]
            for setter, v in ((ax.set_xlim, xs), (ax.set_ylim, ys), (ax.set_zlim, zs)):
                setter(min(v), max(v))
            ax.set_box_aspect([max(sp, 1e-9) for sp in spans], zoom=1.25)
        if has_truth:
            # An axis of its own: `ax=fig.axes` would shrink every panel and leave a blank band beside them.
            fig.colorbar(sc, cax=fig.add_axes([0.90, 0.2, 0.015, 0.6]), label="distance to the reference surface")
        fig.suptitle(f"{model}, {kind} noise, level {level}" + ("" if has_truth else " (no ground truth)"))
        kind_name = "residuals" if has_truth else "renderings"
        name = os.path.join(folder, f"{kind_name}_{model}_{kind}_{level}.png")
        fig.savefig(name, dpi=110)
        plt.close(fig)
        made.append(name)
    return made


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plots.py OUTPUT_DIR")
    folder = sys.argv[1]
    rows = read_summary(folder)
    made = mse_vs_sigma(folder, rows) + ablations(folder, rows) + renderings(folder)
    for name in made:
        print("wrote", name)


if __name__ == "__main__":
    main()
