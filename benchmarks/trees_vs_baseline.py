#!/usr/bin/env python3
"""Tree detection: Grove (pouring + ray correction) against a lidR-style baseline.

Everything measured in the same run, on the same canopy height models
(``grove.core.canopy_height_model``, 0.25 m):

* **Grove**: ``grove.core.detect_trees`` with the defaults of the algorithm a
  user would run: :data:`grove.core.PALM_PARAMS` (``grove:palminventory``)
  on plantations, :class:`grove.core.PouringParams` (``grove:pouringtrees``)
  on the forest plots;
* **baseline**: lidR-style local maxima (``locate_trees(chm, lmf(ws = 3))``):
  cells that are the highest in a circular window 3 m across, on the CHM
  smoothed with the *same* Gaussian as Grove (a plateau counts once, at its
  centre), at least ``MIN_HEIGHT`` (3.5 m) high.  The baseline is also run
  with the Gaussian that suits it best on each data set (``LMF best``) so
  that the comparison does not hinge on one smoothing.

Data:

1. generated plantations like the demo's (``grove.synthetic.make_plantation``,
   200 x 200 m, 8.5 m triangular grid with gaps, palms 4-18 m, crowns 6-11 m,
   undergrowth and a broadleaf patch), the whole ``palm_inventory`` chain,
   references = every tree of the truth (palms and broadleaf trees);
2. the NEON TEAK plots (crown-box centres as references);
3. lidR's MixedConifer (the highest point of each ``treeID`` as reference);
4. speed and memory: a 4000 x 4000 CHM (100 ha at 0.25 m) of 15 000 crowns,
   ``detect_trees`` in a subprocess (peak RSS from ``wait4``) against the
   baseline's time on the same CHM.

Matching: ``grove.core.match_trees`` (optimal one-to-one), radius 2 m.

Usage::

    .venv/bin/python benchmarks/trees_vs_baseline.py            # everything (about 5 min)
    .venv/bin/python benchmarks/trees_vs_baseline.py --quick    # 2 plantations of 100 m, no speed
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "data", "trees"))
RADIUS = 2.0


# ---------------------------------------------------------------------------
# baseline
# ---------------------------------------------------------------------------

def lmf(chm, grid, smoothing_size, ws=3.0, hmin=3.5):
    """lidR-style local maxima filter on the Gaussian-smoothed CHM: (n, 2) positions."""
    from grove import core
    from scipy import ndimage

    s = core.trees.smooth_chm(chm, smoothing_size)
    r = ws / 2.0 / grid.cell
    k = int(math.ceil(r))
    yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
    v = np.where(np.isfinite(s), s, -np.inf)
    mx = ndimage.maximum_filter(v, footprint=np.hypot(yy, xx) <= r, mode="constant", cval=-np.inf)
    lab, n = ndimage.label((v == mx) & (v >= hmin), np.ones((3, 3)))
    if n == 0:
        return np.zeros((0, 2)), np.zeros(0)
    idx = np.arange(1, n + 1)
    rc = np.array(ndimage.center_of_mass(np.ones_like(v), lab, idx)).reshape(-1, 2)
    h = np.asarray(ndimage.maximum(np.nan_to_num(chm, nan=-np.inf), lab, idx), float)
    xy = np.column_stack([grid.xmin + (rc[:, 1] + 0.5) * grid.cell,
                          grid.ymax - (rc[:, 0] + 0.5) * grid.cell])
    return xy, h


def _ma(tot):
    return tot[2] / (tot[0] + tot[1] - tot[2]) if (tot[0] + tot[1] - tot[2]) else float("nan")


# ---------------------------------------------------------------------------
# 1. generated plantations
# ---------------------------------------------------------------------------

def plantations(seeds, size):
    from grove import core, synthetic

    rows = []
    use_csf = True
    for seed in seeds:
        scene = synthetic.make_plantation(synthetic.PlantationScene(size_x=size, size_y=size), seed=seed)
        t = scene.truth.trees
        ref = np.column_stack([t["x"], t["y"]])
        # as from photogrammetry: no classes (CSF), or the truth ground if CSF is missing
        cls = np.zeros(len(scene), np.uint8) if use_csf else \
            np.where(scene.labels == 2, 2, 1).astype(np.uint8)
        t0 = time.perf_counter()
        res = core.palm_inventory(scene.xyz - scene.origin, cls, core.PalmInventoryParams(),
                                  origin=scene.origin)
        t_grove = time.perf_counter() - t0
        det = res.trees
        m = core.match_trees(ref, np.column_stack([det.x, det.y]), RADIUS, t["height"], det.height)
        palms = t["species"] == "palm"
        pairs = m.pairs
        d_err = det.crown_diameter[pairs[:, 1]] - t["crown_diameter"][pairs[:, 0]]
        row = {"seed": seed, "points": len(scene), "trees": len(ref), "palms": int(palms.sum()),
               "ground": res.ground_source, "grove_ma": m.mapping_accuracy,
               "grove_om": m.omission, "grove_com": m.commission,
               "palms_found": float((m.ref_match[palms] >= 0).mean()),
               "broadleaf_found": float((m.ref_match[~palms] >= 0).mean()),
               "dpos": m.mean_dpos, "dh": m.mean_dh, "abs_dh": m.mean_abs_dh,
               "crown_d_bias": float(d_err.mean()), "crown_d_mae": float(np.abs(d_err).mean()),
               "time_s": t_grove}
        chm = res.chm
        t0 = time.perf_counter()
        bxy, bh = lmf(chm.chm, chm.grid, core.PALM_PARAMS.smoothing_window / chm.grid.cell)
        row["lmf_time_s"] = time.perf_counter() - t0
        b = core.match_trees(ref, bxy, RADIUS, t["height"], bh)
        row.update(lmf_ma=b.mapping_accuracy, lmf_om=b.omission, lmf_com=b.commission,
                   lmf_dpos=b.mean_dpos, lmf_abs_dh=b.mean_abs_dh)
        best = max((core.match_trees(ref, lmf(chm.chm, chm.grid, s)[0], RADIUS).mapping_accuracy, s)
                   for s in (6, 10, 14, 20, 26, 32))
        row["lmf_best_ma"], row["lmf_best_size"] = best
        # crown diameters without the ray correction
        off = core.detect_trees(chm.chm, chm.grid, core.PouringParams(
            **{**core.PALM_PARAMS.__dict__, "ray_correction": False}))
        mo = core.match_trees(ref, np.column_stack([off.x, off.y]), RADIUS)
        e0 = off.crown_diameter[mo.pairs[:, 1]] - t["crown_diameter"][mo.pairs[:, 0]]
        row["crown_d_mae_norays"] = float(np.abs(e0).mean())
        row["rays_corrected"] = float(det.corrected.mean())
        rows.append(row)
        print(f"  plantation seed {seed}: Grove MA {row['grove_ma']:.3f} (palms found "
              f"{row['palms_found']:.3f}, broadleaf {row['broadleaf_found']:.3f}), dpos "
              f"{row['dpos']:.2f} m, |dh| {row['abs_dh']:.2f} m; LMF MA {row['lmf_ma']:.3f} "
              f"(best {row['lmf_best_ma']:.3f} at {row['lmf_best_size']} px)", flush=True)
        del scene, res
    return rows


# ---------------------------------------------------------------------------
# 2. and 3. real data
# ---------------------------------------------------------------------------

def _neon():
    from grove import core

    refs, boxes = {}, {}
    with open(os.path.join(SHARED, "neon_teak", "crown_boxes_utm.csv")) as fh:
        for row in csv.DictReader(fh):
            refs.setdefault(row["plot"], []).append((float(row["cx"]), float(row["cy"])))
            boxes.setdefault(row["plot"], []).append(
                0.5 * (float(row["xmax"]) - float(row["xmin"]) + float(row["ymax"]) - float(row["ymin"])))
    for plot in sorted(refs):
        path = os.path.join(SHARED, "neon_teak", "lidar", f"{plot}.laz")
        if os.path.exists(path):
            yield plot, core.read_cloud(path), np.array(refs[plot]), None, np.array(boxes[plot])


def _mixed():
    from grove import core

    cloud = core.read_cloud(os.path.join(SHARED, "MixedConifer.laz"))
    tid = np.asarray(cloud.las["treeID"])
    xyz = cloud.xyz(local=False)
    ok = tid < 1e300
    order = np.lexsort((xyz[ok, 2], tid[ok]))
    ts = tid[ok][order]
    last = np.r_[ts[1:] != ts[:-1], True]
    tops = xyz[ok][order][last]
    yield "MixedConifer", cloud, tops[:, :2], tops[:, 2], None


def real_data():
    from grove import core

    if not os.path.isdir(SHARED):
        print(f"  real data skipped: {SHARED} is missing")
        return {}
    p = core.PouringParams()
    p_off = core.PouringParams(ray_correction=False)
    out = {}
    for label, source in (("NEON TEAK (9 plots)", _neon), ("MixedConifer", _mixed)):
        tot = {k: np.zeros(3) for k in ("grove", "lmf")}
        best = {s: np.zeros(3) for s in (3, 6, 10, 14, 20)}
        dpos, err_on, err_off, heights = [], [], [], []
        t_grove = t_lmf = 0.0
        corrected = []
        for name, cloud, ref, ref_h, box_d in source():
            m = core.canopy_height_model(cloud.xyz(), cloud.classification,
                                         core.CanopyHeightParams(), origin=cloud.origin)
            t0 = time.perf_counter()
            det = core.detect_trees(m.chm, m.grid, p)
            t_grove += time.perf_counter() - t0
            corrected.append(det.corrected.mean())
            r = core.match_trees(ref, np.column_stack([det.x, det.y]), RADIUS, ref_h, det.height)
            tot["grove"] += (r.n_reference, r.n_detected, r.detected)
            dpos += list(r.distance)
            if ref_h is not None:
                heights += list(r.dh)
            t0 = time.perf_counter()
            bxy, bh = lmf(m.chm, m.grid, p.smoothing_window / m.grid.cell)
            t_lmf += time.perf_counter() - t0
            b = core.match_trees(ref, bxy, RADIUS)
            tot["lmf"] += (b.n_reference, b.n_detected, b.detected)
            for s in best:
                bb = core.match_trees(ref, lmf(m.chm, m.grid, s)[0], RADIUS)
                best[s] += (bb.n_reference, bb.n_detected, bb.detected)
            if box_d is not None:
                off = core.detect_trees(m.chm, m.grid, p_off)
                ro = core.match_trees(ref, np.column_stack([off.x, off.y]), RADIUS)
                err_on += list(det.crown_diameter[r.pairs[:, 1]] - box_d[r.pairs[:, 0]])
                err_off += list(off.crown_diameter[ro.pairs[:, 1]] - box_d[ro.pairs[:, 0]])
        bs = max(best, key=lambda s: _ma(best[s]))
        row = {"references": int(tot["grove"][0]),
               "grove_detected": int(tot["grove"][1]), "grove_pairs": int(tot["grove"][2]),
               "grove_ma": _ma(tot["grove"]), "lmf_detected": int(tot["lmf"][1]),
               "lmf_pairs": int(tot["lmf"][2]), "lmf_ma": _ma(tot["lmf"]),
               "lmf_best_ma": _ma(best[bs]), "lmf_best_size": bs,
               "grove_dpos": float(np.mean(dpos)) if dpos else float("nan"),
               "grove_dh": float(np.nanmean(heights)) if heights else float("nan"),
               "rays_corrected": float(np.mean(corrected)),
               "grove_time_s": t_grove, "lmf_time_s": t_lmf}
        if err_on:
            row["crown_d_bias"] = float(np.mean(err_on))
            row["crown_d_mae"] = float(np.mean(np.abs(err_on)))
            row["crown_d_bias_norays"] = float(np.mean(err_off))
            row["crown_d_mae_norays"] = float(np.mean(np.abs(err_off)))
        out[label] = row
        print(f"  {label}: Grove MA {row['grove_ma']:.3f} ({row['grove_pairs']}/{row['references']} "
              f"refs, {row['grove_detected']} detections); LMF (same smoothing) MA {row['lmf_ma']:.3f}"
              f" ({row['lmf_pairs']}, {row['lmf_detected']}); LMF best {row['lmf_best_ma']:.3f} at "
              f"{bs} px", flush=True)
    return out


# ---------------------------------------------------------------------------
# 4. speed and memory
# ---------------------------------------------------------------------------

def make_chm(n=4000, cell=0.25, spacing=8.5, seed=0):
    """A 100 ha CHM of palm-like crowns on a triangular grid (float32)."""
    from grove import core

    rng = np.random.default_rng(seed)
    side = n * cell
    rows = np.arange(spacing / 2, side, spacing * math.sqrt(3) / 2)
    xs = np.concatenate([np.arange(spacing / 2 + (spacing / 2) * (j % 2), side, spacing)
                         for j in range(len(rows))])
    ys = np.concatenate([np.full(len(np.arange(spacing / 2 + (spacing / 2) * (j % 2), side, spacing)), y)
                         for j, y in enumerate(rows)])
    keep = rng.random(len(xs)) > 0.07
    xs, ys = xs[keep] + rng.normal(0, 0.3, keep.sum()), ys[keep] + rng.normal(0, 0.3, keep.sum())
    h = rng.uniform(4, 18, len(xs))
    r = rng.uniform(3, 5.5, len(xs))
    chm = np.zeros((n, n), np.float32)
    k = int(6 / cell)
    oy, ox = np.mgrid[-k:k + 1, -k:k + 1]
    for x, y, hh, rr in zip(xs, ys, h, r):  # benchmark data only
        c, rw = int(x / cell), int((side - y) / cell)
        rr_i, cc_i = rw + oy, c + ox
        ok = (rr_i >= 0) & (rr_i < n) & (cc_i >= 0) & (cc_i < n)
        d = np.hypot((cc_i + 0.5) * cell - x, (side - (rr_i + 0.5) * cell) - y)
        z = (hh * np.sqrt(np.clip(1 - (d / rr) ** 2, 0, None))).astype(np.float32)
        sub = chm[rr_i[ok], cc_i[ok]]
        chm[rr_i[ok], cc_i[ok]] = np.maximum(sub, z[ok])
    chm += rng.normal(0, 0.05, chm.shape).astype(np.float32)
    return chm, core.GridSpec(500000.0, 5400000.0 + side, cell, n, n), len(xs)


def _hwm_mb():
    """Peak resident memory of this process (VmHWM, MB; not inherited across exec)."""
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _speed_child(which, path):
    from grove import core

    data = np.load(path)
    chm = data["chm"]
    grid = core.GridSpec(*[float(v) for v in data["grid"][:3]], int(data["grid"][3]), int(data["grid"][4]))
    base = _hwm_mb()
    t0 = time.perf_counter()
    params = {"palm": core.PALM_PARAMS, "generic": core.PouringParams(),
              # the generic defaults before the blob markers (session 15)
              "generic_plain": core.PouringParams(marker_scale=0.0, orphan_distance=0.0)}
    if which == "lmf":
        n = len(lmf(chm, grid, core.PALM_PARAMS.smoothing_window / grid.cell)[0])
    else:
        n = len(core.detect_trees(chm, grid, params[which]))
    dt = time.perf_counter() - t0
    peak = _hwm_mb()
    print(json.dumps({"trees": n, "time_s": dt, "peak_mb": peak, "input_mb": base}))


def speed(repeat=1):
    """Each method in its own process, ``repeat`` alternating rounds; the median time per method."""
    import tempfile

    chm, grid, n = make_chm()
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "chm.npz")
        np.savez(path, chm=chm, grid=np.array([grid.xmin, grid.ymax, grid.cell, grid.width, grid.height]))
        out = {"cells": grid.width * grid.height, "crowns": n}
        runs = {}
        for _ in range(repeat):
            for which in ("palm", "generic", "generic_plain", "lmf"):
                proc = subprocess.run([sys.executable, __file__, "--speed-child", which, path],
                                      capture_output=True, text=True, check=True)
                r = json.loads(proc.stdout.strip().splitlines()[-1])
                runs.setdefault(which, []).append(r)
                print(f"  {which}: {r['trees']} trees in {r['time_s']:.1f} s, peak RSS "
                      f"{r['peak_mb']:.0f} MB (of which {r['input_mb']:.0f} MB before)", flush=True)
        for which, rs in runs.items():
            out[which] = dict(rs[0], time_s=float(np.median([r["time_s"] for r in rs])),
                              times_s=[r["time_s"] for r in rs], peak_mb=max(r["peak_mb"] for r in rs))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--json", help="also write the results to this JSON file")
    ap.add_argument("--speed-only", action="store_true", help="section 4 only")
    ap.add_argument("--repeat", type=int, default=1, help="section 4: alternating rounds (median)")
    ap.add_argument("--speed-child", nargs=2, help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.speed_child:
        _speed_child(*args.speed_child)
        return 0
    results = {}
    if args.speed_only:
        results["speed"] = s = speed(args.repeat)
        print(f"  median ratios to LMF: palm {s['palm']['time_s'] / s['lmf']['time_s']:.2f}, generic "
              f"{s['generic']['time_s'] / s['lmf']['time_s']:.2f}, generic without markers "
              f"{s['generic_plain']['time_s'] / s['lmf']['time_s']:.2f}")
        if args.json:
            with open(args.json, "w") as fh:
                json.dump(results, fh, indent=1, default=float)
        return 0
    print("1. Generated plantations (palm inventory chain)")
    results["plantations"] = plantations((0, 1) if args.quick else (0, 1, 2, 3),
                                         100.0 if args.quick else 200.0)
    rows = results["plantations"]
    agg = {k: float(np.mean([r[k] for r in rows])) for k in
           ("grove_ma", "lmf_ma", "lmf_best_ma", "palms_found", "broadleaf_found", "dpos", "dh",
            "abs_dh", "crown_d_bias", "crown_d_mae", "crown_d_mae_norays", "time_s", "lmf_time_s")}
    results["plantations_mean"] = agg
    print(f"  mean: Grove MA {agg['grove_ma']:.3f}, dpos {agg['dpos']:.2f} m, |dh| {agg['abs_dh']:.2f} m;"
          f" LMF MA {agg['lmf_ma']:.3f} (best smoothing {agg['lmf_best_ma']:.3f})")
    print("2-3. Real data (canopyheight + pouringtrees defaults)")
    results["real"] = real_data()
    if not args.quick:
        print("4. Speed and memory: 100 ha CHM at 0.25 m")
        results["speed"] = speed(args.repeat)
        s = results["speed"]
        print(f"  ratio Grove (palm) / LMF time: {s['palm']['time_s'] / s['lmf']['time_s']:.2f}")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(results, fh, indent=1, default=float)
    return 0


if __name__ == "__main__":
    sys.exit(main())
