#!/usr/bin/env python3
"""The orchard map on scenes of a second, independent generator (``benchmarks/independent``).

``independent/orchardgen.py`` was written for an independent check of Grove, without reading
Grove's own generator: vineyards with posts, hedgerows, berry bushes and young trees with
stakes, weeds 0.35-0.8 m tall in some alleys (spread through their height, or with smooth
tops), slopes, relief and a headland track, 600-3000 points/m².  Its 15 scenes
(``independent/orchard_scenes.py``, fixed seeds) are generated into
``benchmarks/out/independent_orchards/`` (about 1.2 GB; kept for reruns) and mapped with:

* ``grove.core.occupancy.orchard_map`` with its defaults;
* the paper's recipe scripted with the official CSF library (``scripts/paper_recipe.py``:
  the two cloths, the height band, the paper's off-ground rule, per-cell counts and the
  naive data prior).

Scored on the truth's 5 cm grid: a cell is an obstacle when any 1 cm part of it lies in a
plant, trunk, post or stake (weeds and grass are driveable), over the cells with points;
min(P, R) at the threshold that maximises it, and P / R at the paper's 0.4013.

``--validation`` runs the same 15 configurations with their seeds plus 1000, written to
``benchmarks/out/independent_orchards_val/``: the 15 scenes above were looked at while the
low-vegetation rule (``OrchardMapParams.min_obstacle_height``) was chosen, these were not
(docs/accuracy.md).  Usage::

    .venv/bin/python benchmarks/independent_orchards.py [--names s01,s02] [--validation]
"""

import argparse
import os
import sys
from dataclasses import replace

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(HERE, "independent"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
sys.path.insert(0, os.path.dirname(ROOT))                  # the plugins folder: `import grove`

OUT = os.path.join(HERE, "out", "independent_orchards")
OUT_VALIDATION = os.path.join(HERE, "out", "independent_orchards_val")
VALIDATION_SEED_OFFSET = 1000
PAPER_T = 0.4013
CELL = 0.05


def _truth5(cat1):
    ny, nx = cat1.shape[0] // 5, cat1.shape[1] // 5
    return (cat1[:ny * 5, :nx * 5].reshape(ny, 5, nx, 5) > 0).any(axis=(1, 3))   # row 0 = south


def _on_truth_grid(values, n, grid, x0, y0, shape):
    """A map (row 0 = north) on the truth's grid (row 0 = south, origin x0, y0)."""
    ny, nx = shape
    out_v = np.full(shape, np.nan)
    out_n = np.zeros(shape, np.int64)
    c0 = int(round((grid.xmin - x0) / CELL))
    top = int(round((grid.ymax - y0) / CELL))
    rows = top - 1 - np.arange(values.shape[0])
    cols = c0 + np.arange(values.shape[1])
    ok_r = (rows >= 0) & (rows < ny)
    ok_c = (cols >= 0) & (cols < nx)
    sub = np.ix_(rows[ok_r], cols[ok_c])
    out_v[sub] = values[np.ix_(ok_r, ok_c)]
    out_n[sub] = n[np.ix_(ok_r, ok_c)]
    return out_v, out_n


def _score(values, n, obstacle):
    ok = (n > 0) & np.isfinite(values)
    e, y = values[ok], obstacle[ok]
    order = np.argsort(-e, kind="stable")
    e, y = e[order], y[order]
    tp = np.cumsum(y)
    k = np.arange(1, len(e) + 1)
    last = np.r_[e[1:] != e[:-1], True]                   # only at the end of a group of ties
    p, r = tp / k, tp / max(int(y.sum()), 1)
    best = int(np.argmax(np.where(last, np.minimum(p, r), -1.0)))
    pred = e >= PAPER_T
    tp4 = int((pred & y).sum())
    return dict(best=float(min(p[best], r[best])), t=float(e[best]),
                p40=tp4 / max(int(pred.sum()), 1), r40=tp4 / max(int(y.sum()), 1))


def run_scene(p, out=OUT):
    import laspy
    from grove.core.occupancy import OrchardMapParams, orchard_map
    from orchardgen import generate
    from paper_recipe import official_offground

    d = os.path.join(out, p.name)
    if not os.path.exists(os.path.join(d, "truth.npz")):
        generate(p, d)
    las = laspy.read(os.path.join(d, "scene.las"))
    xyz = np.column_stack([las.x, las.y, las.z]).astype(np.float64)
    tr = np.load(os.path.join(d, "truth.npz"))
    x0, y0 = (float(v) for v in tr["origin"][:2])
    obstacle = _truth5(tr["cat1"])
    origin = np.floor(xyz.min(axis=0))
    m = orchard_map(xyz - origin, origin, OrchardMapParams()).map
    grove_v, grove_n = _on_truth_grid(np.asarray(m.mean(), np.float64), np.asarray(m.n), m.grid,
                                      x0, y0, obstacle.shape)
    keep, off = official_offground(xyz, cell=CELL, rigidness=2)
    kx = xyz[keep]
    i = np.floor((kx[:, 0] - x0) / CELL + 1e-9).astype(np.int64)
    j = np.floor((kx[:, 1] - y0) / CELL + 1e-9).astype(np.int64)
    ny, nx = obstacle.shape
    ok = (i >= 0) & (i < nx) & (j >= 0) & (j < ny)
    idx = j[ok] * nx + i[ok]
    n5 = np.bincount(idx, minlength=nx * ny).reshape(ny, nx)
    k5 = np.bincount(idx, weights=off[ok], minlength=nx * ny).reshape(ny, nx)
    seen = n5 > 0
    a, b = k5[seen].mean(), (n5 - k5)[seen].mean()         # the naive data prior
    paper = np.where(seen, (a + k5) / (a + b + n5), np.nan)
    return _score(grove_v, grove_n, obstacle), _score(paper, n5, obstacle)


def main(argv=None):
    from orchard_scenes import SCENES

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--names", default="", help="comma separated name prefixes (default: all)")
    ap.add_argument("--validation", action="store_true",
                    help="the same configurations with new seeds (seed + 1000)")
    a = ap.parse_args(argv)
    scenes, out = SCENES, OUT
    if a.validation:
        scenes = [replace(p, seed=p.seed + VALIDATION_SEED_OFFSET) for p in SCENES]
        out = OUT_VALIDATION
    want = [s for s in a.names.split(",") if s]
    print("| scene | Grove min(P, R) | threshold | P / R at 0.4013 | paper recipe min(P, R) | "
          "paper P / R at 0.4013 |\n|---|---|---|---|---|---|")
    g_all, p_all = [], []
    for p in scenes:
        if want and not any(p.name.startswith(w) for w in want):
            continue
        g, pr = run_scene(p, out)
        g_all.append(g["best"])
        p_all.append(pr["best"])
        print(f"| {p.name} | {g['best']:.3f} | {g['t']:.3f} | {g['p40']:.3f} / {g['r40']:.3f} | "
              f"{pr['best']:.3f} | {pr['p40']:.3f} / {pr['r40']:.3f} |", flush=True)
    if g_all:
        print(f"\nGrove worst {min(g_all):.3f}, median {np.median(g_all):.3f}; paper recipe worst "
              f"{min(p_all):.3f}, median {np.median(p_all):.3f} over {len(g_all)} scenes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
