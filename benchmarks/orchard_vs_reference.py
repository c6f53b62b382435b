#!/usr/bin/env python3
"""grove:orchardmap against the same recipe scripted with the official CSF library.

End to end, both measured in the same run on the same generated orchards:

* **Grove**: ``scripts/qgis_process run grove:orchardmap`` (QGIS start-up,
  LAZ reading, two cloth simulations, height filter, 5 cm occupancy grid,
  GeoTIFF writing);
* **reference**: the recipe scripted with the official CSF library
  (PyPI ``cloth-simulation-filter``), laspy, numpy and rasterio, in a
  subprocess: coarse CSF (relief, 2.0 m) -> signed heights above the
  exported cloth (bilinear, as CSF classifies) -> keep -0.2 m .. 6 m ->
  fine CSF (0.5 m, 0.2 m) -> counts with ``np.bincount`` -> posterior mean
  under the *naive* prior (alpha, beta = the mean off-ground and ground
  counts per observed cell) -> rasterio GeoTIFF.

Reported: wall time, peak memory (max RSS of the process tree, from
``wait4``), and precision / recall at the best threshold of both maps
against the generator's bush footprints over every observed cell.

Usage::

    .venv/bin/python benchmarks/orchard_vs_reference.py             # 5M and 35M points
    .venv/bin/python benchmarks/orchard_vs_reference.py --sizes 5    # quick
    .venv/bin/python benchmarks/orchard_vs_reference.py --big        # + 100M (Grove only)
    .venv/bin/python benchmarks/orchard_vs_reference.py --rule-off   # + Grove without the low-vegetation rule

Check ``free -g`` first: the 35M reference needs about 5 GiB, the 100M Grove
run about 10 GiB.  Scenes are cached in ``benchmarks/out/``.
"""

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "scripts"))
import paper_recipe  # noqa: E402  (scripts/paper_recipe.py: the official CSF recipe)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "benchmarks", "out")
QGIS_PROCESS = os.path.join(ROOT, "scripts", "qgis_process")
DENSITY = 2000.0
SEED = 11


# ---------------------------------------------------------------------------
# the reference recipe (runs in a subprocess: --reference IN OUT)
# ---------------------------------------------------------------------------


def reference_recipe(inp, out, cell=0.05):
    """The orchard-map recipe with the official CSF, numpy and rasterio. Returns timings."""
    import CSF
    import laspy
    import rasterio
    from rasterio.crs import CRS
    from rasterio.transform import from_origin

    t = {"start": time.perf_counter()}
    las = laspy.read(inp)
    origin = np.floor(np.array(las.header.mins))
    xyz = np.column_stack([np.asarray(las.x) - origin[0], np.asarray(las.y) - origin[1],
                           np.asarray(las.z) - origin[2]])
    wkt = None
    for vlr in las.header.vlrs:
        if vlr.record_id == 2112:
            wkt = vlr.string
    del las
    t["read"] = time.perf_counter()
    grid, gx, gy, step = paper_recipe.official_cloth(xyz, 2.0, 2)
    h = xyz[:, 2] - paper_recipe.bilinear(grid, gx, gy, step, xyz[:, 0], xyz[:, 1])
    keep = (h >= -0.2) & (h <= 6.0)
    kept = xyz[keep]
    del xyz, h
    t["coarse"] = time.perf_counter()
    csf = CSF.CSF()
    csf.params.cloth_resolution = 0.5
    csf.params.rigidness = 2
    csf.params.class_threshold = 0.2
    csf.params.bSloopSmooth = False
    csf.setPointCloud(kept)
    ground, off_idx = CSF.VecInt(), CSF.VecInt()
    csf.do_filtering(ground, off_idx, False)
    off = np.zeros(len(kept), dtype=bool)
    off[np.asarray(off_idx, dtype=np.int64)] = True
    del csf, ground, off_idx
    t["fine"] = time.perf_counter()
    x = kept[:, 0] + origin[0]
    y = kept[:, 1] + origin[1]
    x0 = math.floor(x.min() / cell) * cell
    y1 = math.ceil(y.max() / cell) * cell
    w = int(math.floor((x.max() - x0) / cell)) + 1
    hgt = int(math.floor((y1 - y.min()) / cell)) + 1
    col = np.clip(np.floor((x - x0) / cell).astype(np.int64), 0, w - 1)
    row = np.clip(np.floor((y1 - y) / cell).astype(np.int64), 0, hgt - 1)
    flat = row * w + col
    n = np.bincount(flat, minlength=w * hgt).reshape(hgt, w)
    k = np.bincount(flat[off], minlength=w * hgt).reshape(hgt, w)
    obs = n > 0
    alpha = k[obs].mean()              # naive prior: the mean counts per observed cell
    beta = (n - k)[obs].mean()
    e = ((alpha + k) / (alpha + beta + n)).astype(np.float32)
    e[~obs] = np.nan
    with rasterio.open(out, "w", driver="GTiff", width=w, height=hgt, count=1, dtype="float32",
                       crs=CRS.from_wkt(wkt) if wkt else None, nodata=float("nan"),
                       transform=from_origin(x0, y1, cell, cell), compress="deflate",
                       tiled=True) as dst:
        dst.write(e, 1)
    t["grid"] = time.perf_counter()
    keys = ["start", "read", "coarse", "fine", "grid"]
    return {b: t[b] - t[a] for a, b in zip(keys, keys[1:])}


# ---------------------------------------------------------------------------
# the benchmark driver
# ---------------------------------------------------------------------------

def _run_measured(args, log=None):
    """Run a command; return (wall seconds, peak RSS GiB of its process tree, stdout)."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.perf_counter() - t0
    if proc.returncode != 0:
        sys.stderr.write(out[-3000:])
        raise SystemExit(f"command failed: {' '.join(args[:4])} ... (exit {proc.returncode})")
    return wall, usage.ru_maxrss / 1024 ** 2, out


def _scene(millions, side_visibility=0.3):
    """The generated orchard of about ``millions`` million points (cached) and its truth."""
    from grove import synthetic

    side = math.sqrt(millions * 1e6 / DENSITY)
    params = synthetic.OrchardScene(size_x=side, size_y=side, density=DENSITY, tall_grass_fraction=0.25,
                               side_visibility=side_visibility)
    os.makedirs(OUT, exist_ok=True)
    path = os.path.join(OUT, f"orchard_{millions:g}M_sv{side_visibility:g}.laz")
    if not os.path.exists(path):
        t0 = time.perf_counter()
        print(f"  generating {path} ({side:.0f} m x {side:.0f} m) ...", flush=True)
        truth = synthetic.write_orchard_tiled(params, SEED, path)
        print(f"  generated in {time.perf_counter() - t0:.0f} s", flush=True)
    else:
        from grove.synthetic.scenes import _OrchardModel, _seed_of
        truth = _OrchardModel(params, _seed_of(SEED)).truth
    return path, truth


def _accuracy(tif, truth):
    """P / R at the balanced threshold against the bush footprints, touched and centre rules."""
    from grove import core

    occ, gt, _ = core.read_raster(tif)
    grid = core.GridSpec(gt[0], gt[3], gt[1], occ.shape[1], occ.shape[0])
    out = {}
    for rule in ("touched", "centre"):
        best = core.evaluation.occupancy_best_threshold(occ, truth.bush_cells(grid, rule))
        sfx = "" if rule == "touched" else "_centre"
        out.update({"threshold" + sfx: best["threshold"], "precision" + sfx: best["precision"],
                    "recall" + sfx: best["recall"], "cells": best["cells"]})
    return out


def bench(millions, with_reference=True, side_visibility=0.3, repeat=1, rule_off=False):
    """Grove and the reference on one scene, alternately ``repeat`` times (medians reported).

    With ``rule_off`` each round also runs Grove with ``MIN_OBSTACLE_HEIGHT=0`` (the
    low-vegetation rule off): the rule's cost as the ratio of the two medians.
    """
    path, truth = _scene(millions, side_visibility)
    import laspy
    with laspy.open(path) as r:
        npts = r.header.point_count
    row = {"points": npts, "file": path}
    grove_tif = os.path.join(OUT, f"grove_{millions:g}M.tif")
    ref_tif = os.path.join(OUT, f"reference_{millions:g}M.tif")
    g_walls, g_rss, r_walls, r_rss, steps = [], [], [], [], None
    off_walls = []
    for _rep in range(max(1, repeat)):
        wall, rss, out = _run_measured([QGIS_PROCESS, "--json", "run", "grove:orchardmap", "--",
                                        f"INPUT={path}", f"OUTPUT={grove_tif}"])
        g_walls.append(wall)
        g_rss.append(rss)
        print(f"  Grove     {wall:7.1f} s  {rss:5.2f} GiB", flush=True)
        if rule_off:
            wall, rss, out = _run_measured([QGIS_PROCESS, "--json", "run", "grove:orchardmap", "--",
                                            f"INPUT={path}", f"OUTPUT={grove_tif[:-4]}_rule_off.tif",
                                            "MIN_OBSTACLE_HEIGHT=0"])
            off_walls.append(wall)
            print(f"  Grove, low-vegetation rule off {wall:7.1f} s  {rss:5.2f} GiB", flush=True)
        if with_reference:
            wall, rss, out = _run_measured([sys.executable, os.path.abspath(__file__), "--reference",
                                            path, ref_tif])
            steps = json.loads(out[out.rfind("{"):])
            r_walls.append(wall)
            r_rss.append(rss)
            print(f"  reference {wall:7.1f} s  {rss:5.2f} GiB  steps "
                  + ", ".join(f"{k} {v:.1f}" for k, v in steps.items()), flush=True)
    row["grove"] = {"wall": statistics.median(g_walls), "walls": g_walls, "rss_gib": max(g_rss)}
    row["grove"].update(_accuracy(grove_tif, truth))
    print(f"  Grove     median {row['grove']['wall']:.1f} s  P {row['grove']['precision']:.4f} "
          f"R {row['grove']['recall']:.4f} (centre rule {row['grove']['precision_centre']:.4f} / "
          f"{row['grove']['recall_centre']:.4f})", flush=True)
    if off_walls:
        row["grove_rule_off"] = {"wall": statistics.median(off_walls), "walls": off_walls}
        print(f"  Grove with / without the low-vegetation rule (medians): "
              f"{row['grove']['wall'] / row['grove_rule_off']['wall']:.3f}x", flush=True)
    if with_reference:
        row["reference"] = {"wall": statistics.median(r_walls), "walls": r_walls,
                            "rss_gib": max(r_rss), "steps": steps}
        row["reference"].update(_accuracy(ref_tif, truth))
        print(f"  reference median {row['reference']['wall']:.1f} s  P {row['reference']['precision']:.4f} "
              f"R {row['reference']['recall']:.4f} (centre rule {row['reference']['precision_centre']:.4f} / "
              f"{row['reference']['recall_centre']:.4f})", flush=True)
        row["time_ratio"] = row["grove"]["wall"] / row["reference"]["wall"]
        print(f"  Grove / reference wall time (medians): {row['time_ratio']:.2f}x", flush=True)
    return row


def accuracy_ablation(seeds=(3, 4, 6, 7, 8, 9), size=36.0, side_visibility=0.3):
    """P / R at the balanced threshold: reference vs Grove variants on generated orchards.

    Both truth rules (``touched``: any part of the cell in a footprint;
    ``centre``: the cell centre in a footprint), and P / R at the paper's
    fixed threshold 0.4013 (touched rule).
    """
    import contextlib

    from grove import core, synthetic

    variants = ["reference (official CSF, paper rule, naive prior)",
                "Grove CSF, paper rule, naive prior",
                "Grove CSF, paper rule, data-driven prior",
                "Grove refinement without the column rule, data-driven prior",
                "Grove refinement, naive prior",
                "Grove (default): refinement + column rule, data-driven prior",
                "(ceiling: counts of the true labels)"]
    rules = ("touched", "centre", "touched@0.4013")
    table = {(v, r): [] for v in variants for r in rules}
    for seed in seeds:
        p = synthetic.OrchardScene(size_x=size, size_y=size, density=DENSITY, tall_grass_fraction=0.25,
                              side_visibility=side_visibility)
        s = synthetic.make_orchard(p, seed=seed)
        origin = np.floor(s.xyz.min(axis=0))
        maps = {}
        two = core.orchard_map(s.xyz - origin, origin, core.OrchardMapParams()).map
        grid = two.grid
        with contextlib.redirect_stdout(sys.stderr):
            keep, off = paper_recipe.official_offground(s.xyz)
        ref = core.occupancy_grid(s.xyz[keep, 0], s.xyz[keep, 1], off, 0.05, grid=grid)
        maps[variants[0]] = paper_recipe.naive_prior_mean(ref)
        paper = core.orchard_map(s.xyz - origin, origin, core.OrchardMapParams(refine=False, ground_method="csf")).map
        maps[variants[1]] = paper_recipe.naive_prior_mean(paper)
        maps[variants[2]] = paper.mean()
        maps[variants[3]] = core.orchard_map(s.xyz - origin, origin,
                                             core.OrchardMapParams(column_gap=0)).map.mean()
        maps[variants[4]] = paper_recipe.naive_prior_mean(two)
        maps[variants[5]] = two.mean()
        maps[variants[6]] = core.occupancy_grid(s.xyz[:, 0], s.xyz[:, 1], s.labels == 5, 0.05,
                                                grid=grid).mean()
        truths = {"touched": s.truth.bush_cells(grid, "touched"), "centre": s.truth.bush_cells(grid, "centre")}
        for name, e in maps.items():
            assert e.shape == grid.shape, name
            for r in rules:
                t = truths[r.split("@")[0]]
                b = core.evaluation.occupancy_best_threshold(e, t, threshold=0.4013 if "@" in r else None)
                table[(name, r)].append((b["precision"], b["recall"]))
        print(f"  seed {seed}: " + "; ".join(
            f"{v[:28]} P {table[(v, 'touched')][-1][0]:.4f} R {table[(v, 'touched')][-1][1]:.4f}"
            for v in variants), flush=True)
    for r in rules:
        print(f"\n| variant (side visibility {side_visibility}, truth: {r}) | mean P | mean R | worst min(P, R) |")
        print("|---|---|---|---|")
        for v in variants:
            a = np.array(table[(v, r)])
            print(f"| {v} | {a[:, 0].mean():.4f} | {a[:, 1].mean():.4f} | {a.min(axis=1).min():.4f} |")
    return table


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", default="5,35", help="million points, comma separated")
    ap.add_argument("--big", action="store_true", help="also a 100M-point Grove run")
    ap.add_argument("--accuracy", action="store_true",
                    help="accuracy ablation on several generated 36 m orchards instead")
    ap.add_argument("--side-visibility", type=float, default=0.3)
    ap.add_argument("--repeat", type=int, default=1,
                    help="runs of each side, alternating; the medians are compared")
    ap.add_argument("--rule-off", action="store_true",
                    help="also time Grove with the low-vegetation rule off (MIN_OBSTACLE_HEIGHT=0)")
    ap.add_argument("--reference", nargs=2, metavar=("IN", "OUT"), help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.accuracy:
        accuracy_ablation(side_visibility=a.side_visibility)
        return 0
    if a.reference:
        import contextlib
        with contextlib.redirect_stdout(sys.stderr):
            steps = reference_recipe(*a.reference)
        print(json.dumps(steps))
        return 0
    results = []
    sizes = [float(s) for s in a.sizes.split(",") if s]
    for m in sizes:
        print(f"\n== {m:g}M points ==", flush=True)
        results.append(bench(m, side_visibility=a.side_visibility, repeat=a.repeat,
                             rule_off=a.rule_off))
    if a.big:
        print("\n== 100M points (Grove only) ==", flush=True)
        results.append(bench(100, with_reference=False, side_visibility=a.side_visibility))
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, "orchard_results.json"), "w") as fh:
        json.dump(results, fh, indent=1)
    print("\n| points | Grove s | Grove GiB | Grove P / R | reference s | reference GiB | reference P / R | time ratio |")
    print("|---|---|---|---|---|---|---|---|")
    for r in results:
        g = r["grove"]
        ref = r.get("reference")
        refcols = (f"{ref['wall']:.1f} | {ref['rss_gib']:.2f} | {ref['precision']:.3f} / {ref['recall']:.3f} | "
                   f"{r['time_ratio']:.2f}x") if ref else "- | - | - | -"
        print(f"| {r['points'] / 1e6:.1f}M | {g['wall']:.1f} | {g['rss_gib']:.2f} | "
              f"{g['precision']:.3f} / {g['recall']:.3f} | {refcols} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
