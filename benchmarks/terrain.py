#!/usr/bin/env python3
"""A terrain strip as an OFF mesh, for tiled runs (benchmarks/tiled.sh): a height field over
[0, LENGTH] x [0, WIDTH] on a grid of STEP, with rolling hills, a ridge line with a crease on top
(|sin|) and cliff-like terraces (a steep tanh step), so that tiles see both smooth and sharp surface.
A strip many tile halos long is the case tiling is for; a whole object at 1% noise is under one halo.
  benchmarks/terrain.py OUTPUT.off [--length 3500] [--width 40] [--step 1]
"""
import argparse
import math

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("output")
parser.add_argument("--length", type=float, default=3500.0)
parser.add_argument("--width", type=float, default=40.0)
parser.add_argument("--step", type=float, default=1.0)
a = parser.parse_args()
if not (a.length > 0 and a.width > 0 and 0 < a.step <= min(a.length, a.width)):
    parser.error("--length and --width must be positive and --step between 0 and both")


def height(x, y):
    hills = 12.0 * math.sin(2 * math.pi * x / 97.0) * math.cos(2 * math.pi * y / 53.0) + 6.0 * math.sin(2 * math.pi * x / 31.0 + 1.3)
    ridge = 8.0 * abs(math.sin(2 * math.pi * (x + 0.3 * y) / 211.0))
    terrace = 10.0 * math.tanh((math.sin(2 * math.pi * x / 149.0) - 0.2) * 8.0)
    return hills + ridge + terrace


nx, ny = int(round(a.length / a.step)) + 1, int(round(a.width / a.step)) + 1
with open(a.output, "w") as f:
    f.write("OFF\n%d %d 0\n" % (nx * ny, 2 * (nx - 1) * (ny - 1)))
    for i in range(nx):
        x = a.length * i / (nx - 1)
        for j in range(ny):
            y = a.width * j / (ny - 1)
            f.write("%.6f %.6f %.6f\n" % (x, y, height(x, y)))
    for i in range(nx - 1):
        for j in range(ny - 1):
            v = i * ny + j
            f.write("3 %d %d %d\n3 %d %d %d\n" % (v, v + ny, v + ny + 1, v, v + ny + 1, v + 1))
