#!/usr/bin/env python3
"""Accuracy matrix of tree detection: the plantation family and the real plots.

The protocol of docs/accuracy.md:

* **Plantation family** (``grove.synthetic.PLANTATION_FAMILY``, 16 members) at every
  family density (``FAMILY_DENSITIES``: 30, 60, 150, 400 and 1000 points/m²) over the
  VALIDATION seeds (119-121 since session 20; the defaults were chosen on 1-9 and 104-118).
  Each scene (72 m x 72 m)
  goes through ``grove.core.palm_inventory``'s chain with the truth's ground classes
  (voxel 0.1 m, CHM 0.25 m); the CHM is then detected with

  - ``default``: ``PALM_PARAMS`` (``grove:palminventory``), the terrain given for the
    positions as the algorithm does;
  - ``no_gap_tops``: ``PALM_PARAMS`` without the gap tops (``gap_distance`` 0, the
    defaults before session 20);
  - ``fixed``: ``FIXED_PALM_PARAMS``, the palm defaults before the crown scale (20 px);
  - the lidR-style baselines of ``lidr_lmf.VARIANTS`` (``lmf(ws = 3)`` on the raw CHM
    and on 1-2 px Gaussian CHMs, ``ws = 5``, ``ws = 0.07 h + 3``).

  Scored with ``grove.core.match_trees`` (optimal one-to-one within 2 m) against every
  tree of the truth (palms and broadleaf trees): mapping accuracy (MA), mean position
  error and mean |dh|.
* **Real plots** in ``../shared/data/trees``: the NEON TEAK plots (crown-box centres),
  lidR's MixedConifer (the highest point of each ``treeID``; GPL data: read, never
  copied), the UAS PNW clips (field/analyst tops; recall only, the clips cut the
  neighbours).  CHM: ``grove.core.canopy_height_model`` (0.25 m) of the classified
  cloud; UAS: the clips minus their plot DTM.  Grove: ``PouringParams()``
  (``grove:pouringtrees``).

Output: markdown tables on stdout and ``benchmarks/out/accuracy/*.json``.  Scenes and
real CHMs are cached in ``benchmarks/out/accuracy/cache`` (the first full run builds
240 scenes: about 40 minutes on two cores; later runs take minutes).

Usage::

    .venv/bin/python benchmarks/accuracy_matrix.py               # family + real plots
    .venv/bin/python benchmarks/accuracy_matrix.py --real        # real plots only
    .venv/bin/python benchmarks/accuracy_matrix.py --real --cells 1,2,4   # at 0.25, 0.5 and 1 m cells
    .venv/bin/python benchmarks/accuracy_matrix.py --quick       # 3 members, 2 densities, 1 seed
"""

import argparse
import csv
import json
import math
import os
import sys
import time
from dataclasses import replace

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, ".build", "plugins"))

import lidr_lmf  # noqa: E402

OUT = os.path.join(HERE, "out", "accuracy")
CACHE = os.path.join(OUT, "cache")
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "data", "trees"))

#: Seeds on which the palm defaults were chosen, and the ones reported.
TUNING_SEEDS = (1, 2, 3, 4, 5, 6, 7, 8, 9, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115,
                116, 117, 118)
VALIDATION_SEEDS = (119, 120, 121)   # since session 20 (104-118 are tuning)
#: Seeds that have been used once since (session 20): 122-123 for the whole unclassified chain,
#: 124-126 for the gap tops' final form (docs/accuracy.md).  A next change needs 127 or more.
USED_SEEDS = (122, 123, 124, 125, 126)
#: Real plots used to choose the generic defaults; the others are validation.
REAL_TUNING = ("TEAK_043", "TEAK_044", "TEAK_045", "TEAK_046", "UAS_10", "UAS_16", "UAS_21",
               "UAS_22")
SCENE_SIZE = 72.0
RADIUS = 2.0


def _grid(a):
    from grove import core

    return core.GridSpec(float(a[0]), float(a[1]), float(a[2]), int(a[3]), int(a[4]))


def _grid_array(g):
    return np.array([g.xmin, g.ymax, g.cell, g.width, g.height])


def member_scene(member, seed, density):
    """Cached chain CHM, true terrain and reference trees of one family scene."""
    from grove import core
    from grove.synthetic import scenes as syn

    path = os.path.join(CACHE, f"{member}_{int(density)}_{seed}.npz")
    if os.path.exists(path):
        d = dict(np.load(path))
        d["grid"] = _grid(d["grid"])
        return d
    p = syn.plantation_member(member, seed, density=density, size=SCENE_SIZE)
    scene = syn.make_plantation(p, seed=seed)
    cls = np.where(scene.labels == 2, 2, 1).astype(np.uint8)
    res = core.palm_inventory(scene.xyz - scene.origin, cls, core.PalmInventoryParams(),
                              origin=scene.origin)
    g = res.chm.grid
    rows, cols = np.mgrid[0:g.height, 0:g.width]
    xs = g.xmin + (cols + 0.5) * g.cell
    ys = g.ymax - (rows + 0.5) * g.cell
    dtm = scene.truth.ground_z(xs.ravel(), ys.ravel()).reshape(g.shape).astype(np.float32)
    t = scene.truth.trees
    d = dict(chm=res.chm.chm.astype(np.float32), dtm=dtm, grid=_grid_array(g),
             ref=np.column_stack([t["x"], t["y"]]), ref_h=np.asarray(t["height"], float))
    os.makedirs(CACHE, exist_ok=True)
    np.savez_compressed(path, **d)
    d["grid"] = g
    return d


def _score(ref, ref_h, xy, h):
    from grove import core

    m = core.match_trees(ref, xy, RADIUS, ref_h, h)
    return dict(ma=m.mapping_accuracy, dpos=m.mean_dpos, dh=m.mean_abs_dh, n_ref=m.n_reference,
                n_det=m.n_detected, pairs=m.detected)


def family(seeds, members, densities, log):
    from grove.core.trees import pouring as P

    methods = {
        "default": lambda c, g, t: P.detect_trees(c, g, P.PALM_PARAMS, dtm=t),
        # the defaults before session 20: no gap tops
        "no_gap_tops": lambda c, g, t: P.detect_trees(c, g, replace(P.PALM_PARAMS, gap_distance=0.0),
                                                      dtm=t),
        "fixed": lambda c, g, t: P.detect_trees(c, g, P.FIXED_PALM_PARAMS),
    }
    rows = []
    for dn in densities:
        for m in members:
            for s in seeds:
                t0 = time.perf_counter()
                d = member_scene(m, s, dn)
                for name, f in methods.items():
                    r = f(d["chm"], d["grid"], d["dtm"])
                    rows.append(dict(member=m, density=dn, seed=s, method=name,
                                     **_score(d["ref"], d["ref_h"], np.column_stack([r.x, r.y]),
                                              r.height)))
                for v in lidr_lmf.VARIANTS:
                    xy, h = lidr_lmf.run_variant(v, d["chm"], d["grid"])
                    rows.append(dict(member=m, density=dn, seed=s, method=v,
                                     **_score(d["ref"], d["ref_h"], xy, h)))
                log(f"{m} {dn:g}/m² seed {s}: default MA "
                    f"{rows[-len(lidr_lmf.VARIANTS) - len(methods)]['ma']:.3f} "
                    f"({time.perf_counter() - t0:.1f} s)")
    return rows


def family_table(rows, members, densities):
    out = ["| member | default: worst MA (per density " + "/".join(f"{d:g}" for d in densities)
           + ") | default: median | default: worst position error / abs dh (m) "
           "| without gap tops (before session 20): worst MA | before (20 px): worst MA "
           "| best lidR-style lmf: worst MA |", "|---|---|---|---|---|---|---|"]
    worst = {}
    for m in members:
        sel = [r for r in rows if r["member"] == m]
        if not sel:
            continue
        dflt = [r for r in sel if r["method"] == "default"]
        per = "/".join(f"{min(r['ma'] for r in dflt if r['density'] == d):.3f}" for d in densities)
        fixed = min(r["ma"] for r in sel if r["method"] == "fixed")
        one = min(r["ma"] for r in sel if r["method"] == "no_gap_tops")
        best = max(lidr_lmf.VARIANTS, key=lambda v: min(r["ma"] for r in sel if r["method"] == v))
        lmf = min(r["ma"] for r in sel if r["method"] == best)
        w = min(r["ma"] for r in dflt)
        worst[m] = w
        out.append(f"| {m} | {w:.3f} ({per}) | {np.median([r['ma'] for r in dflt]):.3f} | "
                   f"{np.nanmax([r['dpos'] for r in dflt]):.2f} / {np.nanmax([r['dh'] for r in dflt]):.2f} | "
                   f"{one:.3f} | {fixed:.3f} | {lmf:.3f} ({best}) |")
    if worst:
        m = min(worst, key=worst.get)
        allf = [r["ma"] for r in rows if r["method"] == "fixed"]
        one = [r["ma"] for r in rows if r["method"] == "no_gap_tops"]
        out.append(f"| **worst over the family** | **{worst[m]:.3f}** ({m}) | "
                   f"{np.median([r['ma'] for r in rows if r['method'] == 'default']):.3f} | | "
                   f"{min(one):.3f} | {min(allf):.3f} | |")
    return "\n".join(out)


# ---------------------------------------------------------------------------
# real plots
# ---------------------------------------------------------------------------

def _chm_of(cloud):
    from grove import core

    m = core.canopy_height_model(cloud.xyz(), cloud.classification, core.CanopyHeightParams(),
                                 origin=cloud.origin)
    return m.chm, m.grid


def neon_plots():
    from grove import core

    refs = {}
    with open(os.path.join(SHARED, "neon_teak", "crown_boxes_utm.csv")) as fh:
        for row in csv.DictReader(fh):
            refs.setdefault(row["plot"], []).append((float(row["cx"]), float(row["cy"])))
    for plot in sorted(refs):
        lp = os.path.join(SHARED, "neon_teak", "lidar", f"{plot}.laz")
        if not os.path.exists(lp):
            continue
        cp = os.path.join(CACHE, f"real_{plot}.npz")
        if not os.path.exists(cp):
            chm, g = _chm_of(core.read_cloud(lp))
            os.makedirs(CACHE, exist_ok=True)
            np.savez_compressed(cp, chm=chm, grid=_grid_array(g))
        d = np.load(cp)
        yield plot, d["chm"], _grid(d["grid"]), np.array(refs[plot]), None


def mixed_conifer():
    from grove import core

    path = os.path.join(SHARED, "MixedConifer.laz")
    if not os.path.exists(path):
        return
    cloud = core.read_cloud(path)                 # GPL: read each time, nothing stored
    tid = np.asarray(cloud.las["treeID"])
    xyz = cloud.xyz(local=False)
    ok = np.isfinite(tid)
    order = np.lexsort((xyz[ok, 2], tid[ok]))
    ts = tid[ok][order]
    last = np.r_[ts[1:] != ts[:-1], True]
    tops = xyz[ok][order][last]
    chm, g = _chm_of(cloud)
    yield "MixedConifer", chm, g, tops[:, :2], tops[:, 2]


def uas_pnw():
    from grove import core
    from scipy import ndimage

    base = os.path.join(SHARED, "uas_pnw")
    if not os.path.isdir(base):
        return
    rows = list(csv.DictReader(open(os.path.join(base, "TreeData.csv"))))
    clips = sorted(os.listdir(os.path.join(base, "clips")))
    for plot in sorted({int(c.split("_")[1]) for c in clips}):
        sel = [r for r in rows if int(r["Plot_Number"]) == plot
               and f"Plot_{plot}_Tree_{r['Tag_Num']}.laz" in clips]
        cp = os.path.join(CACHE, f"real_uas_{plot}.npz")
        if not os.path.exists(cp):
            xyz = np.concatenate([core.read_cloud(os.path.join(base, "clips", c)).xyz(local=False)
                                  for c in clips if int(c.split("_")[1]) == plot])
            dtm, (x0, y0, cell0) = _read_dtm(os.path.join(base, f"Plot_{plot}_ground.tif"))
            col = np.floor((xyz[:, 0] - x0) / cell0).astype(int)
            row = np.floor((y0 - xyz[:, 1]) / cell0).astype(int)
            ok = (row >= 0) & (row < dtm.shape[0]) & (col >= 0) & (col < dtm.shape[1])
            xyz = xyz[ok]
            xyz[:, 2] -= dtm[row[ok], col[ok]]
            cell = 0.25
            gx, gy = math.floor(xyz[:, 0].min()), math.ceil(xyz[:, 1].max())
            g = core.GridSpec(float(gx), float(gy), cell,
                              int(math.ceil((xyz[:, 0].max() - gx) / cell)) + 1,
                              int(math.ceil((gy - xyz[:, 1].min()) / cell)) + 1)
            chm = core.trees.rasterize_max(xyz[:, 0], xyz[:, 1], xyz[:, 2], g)
            occ = np.isfinite(chm)
            chm = core.trees.fill_gaps(chm, ndimage.binary_dilation(occ, iterations=3) & ~occ)
            os.makedirs(CACHE, exist_ok=True)
            np.savez_compressed(cp, chm=np.maximum(chm, 0).astype(np.float32), grid=_grid_array(g))
        d = np.load(cp)
        ref = np.array([(float(r["aveTopX"]), float(r["aveTopY"])) for r in sel])
        ref_h = np.array([float(r["aveHeight"]) for r in sel])
        yield f"UAS_{plot}", d["chm"], _grid(d["grid"]), ref, ref_h


def _read_dtm(path):
    import rasterio

    with rasterio.open(path) as src:
        a = src.read(1).astype(np.float64)
        tr, nod = src.transform, src.nodata
    if nod is not None:
        a[a == nod] = np.nan
    return a, (tr.c, tr.f, tr.a)


def coarsen(chm, g, factor):
    """A CHM of ``factor`` times larger cells: the highest of each block (a CHM built at that cell)."""
    from grove import core

    if factor == 1:
        return chm, g
    h, w = (n // factor * factor for n in chm.shape)
    c = np.where(np.isfinite(chm), chm, -np.inf)[:h, :w]
    c = c.reshape(h // factor, factor, w // factor, factor).max(axis=(1, 3))
    c = np.where(np.isfinite(c), c, np.nan).astype(np.float32)
    return c, core.GridSpec(g.xmin, g.ymax, g.cell * factor, w // factor, h // factor)


def real_plots():
    """``{group: [(name, chm, grid, ref, ref_h), ...]}`` of the real plots (read once per run)."""
    groups = {"NEON (tuning: TEAK_043-046)": [], "NEON (validation: the other 5)": [],
              "MixedConifer (validation)": [], "UAS PNW (tuning; recall)": []}
    for p in neon_plots():
        groups["NEON (tuning: TEAK_043-046)" if p[0] in REAL_TUNING
               else "NEON (validation: the other 5)"].append(p)
    groups["MixedConifer (validation)"] = list(mixed_conifer())
    groups["UAS PNW (tuning; recall)"] = list(uas_pnw())
    return groups


def real(log, factor=1, groups=None):
    from grove import core

    groups = real_plots() if groups is None else groups
    plain = core.PouringParams(marker_scale=0.0, orphan_distance=0.0)
    methods = {"Grove (pouringtrees defaults)": lambda c, g: _xyh(core.detect_trees(c, g, core.PouringParams())),
               # the defaults before the blob markers (session 15)
               "Grove without blob markers (before)": lambda c, g: _xyh(core.detect_trees(c, g, plain)),
               # the default before 0.1.0: a window of 11 pixels, whatever the cell size, no markers
               "Grove, 11 px window, no markers (before)": lambda c, g: _xyh(core.detect_trees(
                   c, g, replace(plain, smoothing_window=11 * g.cell))),
               # the first step of session 15 (docs/accuracy.md)
               "Grove, first step (MARKER_SCALE 0.25)": lambda c, g: _xyh(core.detect_trees(
                   c, g, core.PouringParams(marker_scale=0.25)))}
    for v in lidr_lmf.VARIANTS:
        methods[v] = (lambda v: lambda c, g: lidr_lmf.run_variant(v, c, g))(v)
    res = []
    for gname, plots in groups.items():
        if not plots:
            log(f"{gname}: no data in {SHARED}")
            continue
        coarse = [coarsen(chm, g, factor) for _name, chm, g, _ref, _h in plots]
        for mname, f in methods.items():
            tot = np.zeros(3)
            for (c, g), (_name, _chm, _g, ref, ref_h) in zip(coarse, plots):
                xy, h = f(c, g)
                s = _score(ref, ref_h, xy, h)
                tot += (s["n_ref"], s["n_det"], s["pairs"])
            d = tot[0] + tot[1] - tot[2]
            res.append(dict(group=gname, method=mname, ma=tot[2] / d if d else float("nan"),
                            recall=tot[2] / tot[0] if tot[0] else float("nan"),
                            precision=tot[2] / tot[1] if tot[1] else float("nan"),
                            n_ref=int(tot[0]), n_det=int(tot[1])))
            log(f"{gname} {mname}: MA {res[-1]['ma']:.3f} recall {res[-1]['recall']:.3f}")
    return res


def _xyh(det):
    return np.column_stack([det.x, det.y]), det.height


def real_table(res):
    out = ["| data | method | MA | recall | precision | references | detections |",
           "|---|---|---|---|---|---|---|"]
    for r in res:
        out.append(f"| {r['group']} | {r['method']} | {r['ma']:.3f} | {r['recall']:.3f} | "
                   f"{r['precision']:.3f} | {r['n_ref']} | {r['n_det']} |")
    return "\n".join(out)


def main(argv=None):
    from grove.synthetic import FAMILY_DENSITIES, PLANTATION_FAMILY

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--real", action="store_true", help="real plots only")
    ap.add_argument("--family", action="store_true", help="the plantation family only")
    ap.add_argument("--quick", action="store_true", help="3 members, 2 densities, 1 seed")
    ap.add_argument("--seeds", default="", help="family seeds, e.g. 113,114,115 (default: the "
                    "validation seeds 119-121)")
    ap.add_argument("--densities", default="", help="family densities, e.g. 30,60,150,400 "
                    "(default: all five)")
    ap.add_argument("--cells", default="1", help="real plots: CHM cells as multiples of 0.25 m, "
                    "e.g. 1,2,4 for 0.25, 0.5 and 1 m (the highest of each block)")
    args = ap.parse_args(argv)
    os.makedirs(OUT, exist_ok=True)

    def log(msg):
        print(msg, file=sys.stderr, flush=True)

    assert not set(TUNING_SEEDS) & set(VALIDATION_SEEDS)
    if not args.real:
        members = ["spear", "touching", "mixed"] if args.quick else list(PLANTATION_FAMILY)
        densities = (30.0, 150.0) if args.quick else tuple(FAMILY_DENSITIES)
        seeds = VALIDATION_SEEDS[:1] if args.quick else VALIDATION_SEEDS
        if args.seeds:
            seeds = tuple(int(s) for s in args.seeds.split(","))
        if args.densities:
            densities = tuple(float(s) for s in args.densities.split(","))
        rows = family(seeds, members, densities, log)
        json.dump(rows, open(os.path.join(OUT, "family.json"), "w"), indent=1)
        print(f"## Plantation family, validation seeds {', '.join(map(str, seeds))}\n")
        print(family_table(rows, members, densities) + "\n")
    if not args.family:
        groups = real_plots()
        for factor in (int(x) for x in args.cells.split(",")):
            res = real(log, factor, groups)
            tag = "" if factor == 1 else f"_x{factor}"
            json.dump(res, open(os.path.join(OUT, f"real{tag}.json"), "w"), indent=1)
            print(f"## Real plots, CHM cells of {0.25 * factor:g} m\n")
            print(real_table(res) + "\n")


if __name__ == "__main__":
    main()
