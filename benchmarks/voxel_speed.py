#!/usr/bin/env python3
"""The voxel filter's compiled kernels against its numpy code, alone and in the palm chain.

A generated plantation (``grove.synthetic``, ``--points`` points at
``--density`` points/m², one LAZ file) is filtered at 0.1 m in memory
(``voxel_filter``) and run through ``palm_inventory_cloud``, each with the
voxel filter's compiled kernels and with its numpy code (every other stage
compiled in both).  Each measurement runs in its own subprocess after a
warm-up run in that process; the two sides alternate ``--repeat`` times
and the medians are compared.  Both sides keep the same points and find
the same trees (checked).

Usage::

    .venv/bin/python benchmarks/voxel_speed.py                  # 5M points, 3 rounds
    .venv/bin/python benchmarks/voxel_speed.py --points 2e7 --repeat 5

Results: a Markdown table on stdout and ``<folder>/voxel_speed.json``.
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
path, what, numpy_voxel = {path!r}, {what!r}, {numpy_voxel!r}
if numpy_voxel:
    V.kernels = lambda *a, **k: None          # the voxel filter's numpy code; the rest compiled
cloud = core.read_cloud(path)
def run():
    t = time.perf_counter()
    if what == "voxel":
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


def child(path, what, numpy_voxel):
    code = CHILD.format(path=path, what=what, numpy_voxel=numpy_voxel)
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
    ap.add_argument("--folder", default="/tmp/grove-voxel-speed")
    args = ap.parse_args()
    from tiles_scale import generate

    info = generate(args.folder, args.points, 1, args.density, 11, "palm")
    path = os.path.join(args.folder, "estate_000.laz")
    rows, out = [], {"points": info["points"], "density": args.density}
    for what in ("voxel", "palm"):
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
        label = "voxel filter 0.1 m, in memory" if what == "voxel" else "palm_inventory_cloud (whole chain)"
        rows.append((label, f"{med['numpy']:.2f} s", f"{med['compiled']:.2f} s",
                     f"**{med['compiled'] / med['numpy']:.2f}×**",
                     f"{peak['numpy']:.2f} / {peak['compiled']:.2f} GiB",
                     "yes" if len(digests) == 1 else "NO"))
    print(f"\n{info['points']:,} points ({args.density:.0f} points/m², generated plantation), "
          f"medians of {args.repeat} alternating runs\n")
    print("| what | numpy voxel filter | compiled voxel filter | time ratio | peak (numpy / compiled) "
          "| same result |\n|---|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")
    with open(os.path.join(args.folder, "voxel_speed.json"), "w") as fh:
        json.dump(out, fh, indent=1)


if __name__ == "__main__":
    main()
