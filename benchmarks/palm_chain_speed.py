#!/usr/bin/env python3
"""The palm chain's compiled voxel filter and canopy rasters against their numpy code.

A generated plantation (``grove.synthetic``, ``--points`` points at
``--density`` points/m², one LAZ file, LAS 1.4 format 7) is

- read whole and with ``coordinates_only`` (as ``grove:palminventory`` reads);
- filtered at 0.1 m in memory (``voxel_filter``);
- rasterised to its highest point per 0.25 m cell (``rasterize_max``);
- run through ``palm_inventory_cloud``;

each with the compiled kernels of the voxel filter and the canopy rasters
(``grove.core._compiled.voxel``, ``.raster``) and with their numpy code
(every other stage compiled on both sides).  Each measurement runs in its
own subprocess after a warm-up run in that process; the two sides alternate
``--repeat`` times and the medians are compared.  Both sides keep the same
points, cells and trees (checked).

Usage::

    .venv/bin/python benchmarks/palm_chain_speed.py                  # 5M points, 3 rounds
    .venv/bin/python benchmarks/palm_chain_speed.py --points 2e7 --repeat 5

Results: a Markdown table on stdout and ``<folder>/palm_chain_speed.json``.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "benchmarks"))

CHILD = r"""
import json, resource, sys, time
import numpy as np
from grove import core
from grove.core import trees
from grove.core.classify import voxel as V
from grove.core.trees import chm as C
path, what, numpy_side = {path!r}, {what!r}, {numpy_side!r}
if numpy_side:                                 # these stages' numpy code; the rest compiled
    V.kernels = C.kernels = lambda *a, **k: None
cloud = core.read_cloud(path, coordinates_only=True)
def run():
    t = time.perf_counter()
    if what == "read":
        c = core.read_cloud(path, coordinates_only=not numpy_side)
        digest = [int(c.n), float(c.xyz(local=False)[:, 2].sum())]
    elif what == "raster":
        from grove.core.io.raster import snapped_grid
        xyz = cloud.xyz(local=False)
        lo, hi = xyz.min(axis=0), xyz.max(axis=0)
        g = snapped_grid(float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]), 0.25)
        t = time.perf_counter()
        r = C.rasterize_max(xyz[:, 0], xyz[:, 1], xyz[:, 2], g)
        digest = [float(np.nansum(r)), int(np.isnan(r).sum())]
    elif what == "voxel":
        out = V.voxel_filter(cloud.xyz(), 0.1, origin=cloud.origin)
        digest = [int(len(out)), int(out[::997].sum())]
    else:
        det = trees.palm_inventory_cloud(cloud, trees.PalmInventoryParams()).trees
        digest = [int(det.x.size), float(np.round(det.x.sum(), 6))]
    return time.perf_counter() - t, digest
run()                                          # warm-up: compiles or loads the kernels
seconds, digest = run()
print(json.dumps({{"seconds": seconds, "digest": digest, "n": int(cloud.n),
                  "maxrss": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024}}))
"""


def child(path, what, numpy_side):
    code = CHILD.format(path=path, what=what, numpy_side=numpy_side)
    env = dict(os.environ, PYTHONPATH=os.path.dirname(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    if proc.returncode:
        raise RuntimeError(proc.stderr[-3000:])
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--points", type=float, default=5e6)
    ap.add_argument("--density", type=float, default=200.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--folder", default="/tmp/grove-voxel-speed")    # the estate is kept there
    args = ap.parse_args()
    from tiles_scale import generate

    info = generate(args.folder, args.points, 1, args.density, 11, "palm")
    path = os.path.join(args.folder, "estate_000.laz")
    rows, out = [], {"points": info["points"], "density": args.density}
    labels = {"read": "read the LAZ file (numpy side: whole; compiled side: coordinates only)",
              "voxel": "voxel filter 0.1 m, in memory", "raster": "highest point per 0.25 m cell",
              "palm": "palm_inventory_cloud (whole chain, read not included)"}
    for what in labels:
        runs = {"compiled": [], "numpy": []}
        digests = set()
        for _ in range(args.repeat):
            for side in ("numpy", "compiled"):
                r = child(path, what, side == "numpy")
                runs[side].append(r)
                digests.add(json.dumps(r["digest"]))
        med = {k: statistics.median(x["seconds"] for x in v) for k, v in runs.items()}
        peak = {k: max(x["maxrss"] for x in v) / 1024 ** 3 for k, v in runs.items()}
        out[what] = {"runs": runs, "median": med, "same_result": len(digests) == 1}
        rows.append((labels[what], f"{med['numpy']:.2f} s", f"{med['compiled']:.2f} s",
                     f"**{med['compiled'] / med['numpy']:.2f}×**",
                     f"{peak['numpy']:.2f} / {peak['compiled']:.2f} GiB",
                     "yes" if len(digests) == 1 else "NO"))
    print(f"\n{info['points']:,} points ({args.density:.0f} points/m², generated plantation), "
          f"medians of {args.repeat} alternating runs\n")
    print("| what | numpy | compiled | time ratio | peak (numpy / compiled) "
          "| same result |\n|---|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    with open(os.path.join(args.folder, "palm_chain_speed.json"), "w") as fh:
        json.dump(out, fh, indent=1)


if __name__ == "__main__":
    main()
