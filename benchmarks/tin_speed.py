#!/usr/bin/env python3
"""Speed of the canopy height model's TIN ground against scipy's, in the same run.

Ground points scattered over a square (8 per m², a gently undulating surface), queries
on a grid of 0.25 m cells inside their hull (the DTM's footprint cells, 16 per m²):

- ``scipy``: ``Delaunay`` + ``LinearNDInterpolator(tri, z)(queries)``, the
  reference (what ``grove.core.trees.interpolate_ground`` used before);
- ``grove``: ``grove.core.trees.interpolate_ground(..., method='tin')`` (its own
  closed-form barycentric transforms, ``find_simplex`` in steps with cancel
  checks, the triangulation on a polled worker thread).

Both run in this process, alternating, the median of ``--repeat`` runs (3);
the values are compared (they agree to rounding).  Times include the
triangulation, which both do the same way (qhull).  The BLAS thread count is
whatever numpy's OpenBLAS uses here (scipy's transforms make one LAPACK call
per triangle, Grove's make none).

Usage::

    .venv/bin/python benchmarks/tin_speed.py [--sizes 60e3,240e3,1e6] [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np


def scene(n, seed=0):
    rng = np.random.default_rng(seed)
    side = float(np.sqrt(n / 8.0))                  # 8 ground points per m² (under a canopy)
    gx, gy = rng.uniform(0, side, n), rng.uniform(0, side, n)
    gz = 100 + 0.05 * gx + np.sin(gx / 7.0) + np.cos(gy / 5.0)
    cell = 0.25                                     # the CHM's default cell: 16 queries per m²
    m = int((side - 2) / cell)
    qy, qx = (np.mgrid[0:m, 0:m] + 0.5) * cell + 1.0
    return gx, gy, gz, qx.ravel(), qy.ravel()


def run_scipy(gx, gy, gz, qx, qy):
    from scipy.interpolate import LinearNDInterpolator
    from scipy.spatial import Delaunay

    tri = Delaunay(np.column_stack([gx, gy]))
    return LinearNDInterpolator(tri, gz, fill_value=np.nan)(qx, qy)


def run_grove(gx, gy, gz, qx, qy):
    from grove.core.trees import interpolate_ground

    return interpolate_ground(gx, gy, gz, qx, qy, "tin")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="60e3,240e3,1e6")
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args(argv)
    print("| ground points | query cells | scipy s | Grove s | Grove / scipy | max difference (m) |")
    print("|---:|---:|---:|---:|---:|---:|")
    for n in (int(float(s)) for s in a.sizes.split(",")):
        data = scene(n)
        times = {"scipy": [], "grove": []}
        diff = 0.0
        for _ in range(a.repeat):
            for name, fn in (("scipy", run_scipy), ("grove", run_grove)):
                t0 = time.perf_counter()
                out = fn(*data)
                times[name].append(time.perf_counter() - t0)
                if name == "scipy":
                    ref = out
                else:
                    ok = np.isfinite(ref)
                    diff = max(diff, float(np.max(np.abs(out[ok] - ref[ok]))))
        ts, tg = statistics.median(times["scipy"]), statistics.median(times["grove"])
        print(f"| {n:,} | {len(data[3]):,} | {ts:.2f} | {tg:.2f} | **{tg / ts:.2f}×** | {diff:.1e} |",
              flush=True)


if __name__ == "__main__":
    main()
