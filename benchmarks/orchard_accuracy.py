#!/usr/bin/env python3
"""Accuracy matrix of the orchard map over the orchard scene family (validation seeds).

For every family member (``grove.synthetic.ORCHARD_FAMILY``), density and seed, the
scene ``make_orchard(orchard_family_member(member, seed, density), seed)`` is
mapped with ``grove.core.occupancy.orchard_map`` in four variants:

* ``refine`` on / off (off is the paper's recipe with the coarse cloth:
  the same numbers as Grove's graphical model chain; on: Grove's refinement
  with the plane detrend and the column rule at their defaults), and
* the neighbourhood prior off (``neighbourhood=0``, the paper's per-cell
  Beta posterior) / on (``neighbourhood=STRENGTH`` points),
* for reference, Grove's refinement as it was before (no detrend, column
  gap 0.5 m, no neighbourhood prior),
* the default: the refinement, the side rule and the neighbourhood prior over the
  adaptive ground (``ground_method='adaptive'``) instead of the coarse cloth, the
  fine cloth over the heights above that ground (``flatten``), and
* ``flat fine cloth``: the default before, the fine cloth over the elevations,

and scored against the generator's truth:

* positives = obstacle cells = cells any part of which a bush footprint
  covers (``OrchardTruth.bush_cells(grid, 'touched')``); tall grass, short
  grass and bare soil are driveable (negatives);
* scored cells = every observed cell (``n > 0``); unobserved cells are
  unknown and not scored (all variants share the same observed cells: the
  height filter does not depend on them);
* P / R at the balanced best threshold (``occupancy_best_threshold``:
  maximises min(P, R)) per scene, and at one fixed threshold per variant
  (``--tuning``: chosen on rows of the tuning seeds, the best worst case).

Printed: per member and density, the worst case (the seed with the lowest
min(P, R), with its P / R) and the median of min(P, R) over the seeds.
Defaults were chosen on seeds 0-3; report on others (default 100-104).

Usage::

    .venv/bin/python benchmarks/orchard_accuracy.py            # full matrix (about an hour)
    ... orchard_accuracy.py --members low_grassy --densities 600 --seeds 100,101  # a slice
    ... orchard_accuracy.py --seeds 0,1,2,3 --densities 600,1500,3000 --json tune.jsonl  # tuning
    ... orchard_accuracy.py --json val.jsonl --tuning tune.jsonl      # validation + fixed thresholds
"""

import argparse
import json
import os
import sys
import time
from dataclasses import replace

import numpy as np

STRENGTH = 1.0           # the neighbourhood prior's strength for the "on" variants (points)
VARIANTS = {             # name -> (OrchardMapParams overrides, neighbourhood strength; None = the default)
    "paper": (dict(refine=False, ground_method="csf"), 0.0),
    "paper + nb": (dict(refine=False, ground_method="csf"), STRENGTH),
    "refine": (dict(refine=True, ground_method="csf"), 0.0),
    "refine + nb": (dict(refine=True, ground_method="csf"), STRENGTH),
    "refine before": (dict(refine=True, detrend=False, column_gap=0.5, side_step=0.0,
                           ground_method="csf", flatten=False), 0.0),
    "no sides": (dict(side_step=0.0), STRENGTH),       # the default before the side rule
    "nb 1": (dict(), STRENGTH),            # the side rule with the former neighbourhood strength
    "default": (dict(), None),             # refine + sides + nb (its default strength), adaptive ground
    "flat fine cloth": (dict(flatten=False), None),   # the default before the fine cloth ran over heights
}
THRESHOLDS = np.round(np.arange(0.0, 1.0001, 0.005), 3)     # grid for the fixed-threshold choice


def _api():
    """The verbs this script uses, from their packages (one namespace)."""
    from types import SimpleNamespace

    from grove import synthetic
    from grove.core.evaluation import occupancy_best_threshold
    from grove.core.occupancy import OrchardMapParams, orchard_map

    return SimpleNamespace(ORCHARD_FAMILY=synthetic.ORCHARD_FAMILY,
                           orchard_family_member=synthetic.orchard_family_member,
                           make_orchard=synthetic.make_orchard, OrchardMapParams=OrchardMapParams,
                           orchard_map=orchard_map, occupancy_best_threshold=occupancy_best_threshold)


def score(core, values, truth):
    """Best-threshold P / R, and TP / FP counts at every grid threshold (for a fixed threshold)."""
    best = core.occupancy_best_threshold(values, truth)
    v = values.ravel()
    t = truth.ravel()
    ok = np.isfinite(v)
    pos = np.sort(v[ok & t])
    neg = np.sort(v[ok & ~t])
    tp = pos.size - np.searchsorted(pos, THRESHOLDS, side="left")
    fp = neg.size - np.searchsorted(neg, THRESHOLDS, side="left")
    return dict(thr=best["threshold"], P=best["precision"], R=best["recall"],
                tp=tp.tolist(), fp=fp.tolist(), pos=int(pos.size))


def _pr_at(row, i):
    tp, fp = row["tp"][i], row["fp"][i]
    return (tp / (tp + fp) if tp + fp else 1.0), tp / row["pos"]


def choose_fixed(rows, variants):
    """Per variant, the grid threshold with the best worst-case min(P, R) over ``rows`` (tuning seeds)."""
    out = {}
    for v in variants:
        sel = [r for r in rows if r["variant"] == v]
        if not sel:
            continue
        worst = [min(min(_pr_at(r, i)) for r in sel) for i in range(THRESHOLDS.size)]
        out[v] = float(THRESHOLDS[int(np.argmax(worst))])
    return out


def with_fixed(rows, fixed):
    """Rows with ``Pf``, ``Rf``: P / R at the variant's fixed threshold."""
    for r in rows:
        if r["variant"] in fixed:
            i = int(np.argmin(np.abs(THRESHOLDS - fixed[r["variant"]])))
            r["Pf"], r["Rf"] = _pr_at(r, i)
    return rows


def run_scene(core, member, seed, density, variants, extra=None, relief_factor=1.0):
    """Rows (dict per variant) of one scene (its terrain relief times ``relief_factor``)."""
    p = core.orchard_family_member(member, seed, density=density)
    if relief_factor != 1.0:
        p = replace(p, terrain_relief=p.terrain_relief * relief_factor)
    s = core.make_orchard(p, seed=seed)
    origin = np.floor(s.xyz.min(axis=0))
    rows = []
    maps = {}
    truth = None
    grid = None
    observed = None
    for name, (kw, strength) in variants.items():
        key = tuple(sorted(kw.items()))
        if key not in maps:
            params = core.OrchardMapParams(**dict(extra or {}, **kw))
            maps[key] = core.orchard_map(s.xyz - origin, origin, params).map
        m = maps[key] if strength is None else replace(maps[key], neighbourhood=strength)
        if truth is None or m.grid != grid:
            grid = m.grid
            truth = s.truth.bush_cells(grid, "touched")
        if observed is None:
            observed = m.n > 0
        same = bool(np.array_equal(observed, m.n > 0)) if m.n.shape == observed.shape else False
        r = score(core, m.mean(), truth)
        rows.append(dict(member=member, seed=seed, density=density, variant=name, points=len(s),
                         observed=int(m.observed), same_cells=same, **r))
    return rows


def table(rows, variants, members, densities, fixed=False):
    lines = []
    for d in densities:
        lines.append(f"\n### {d:g} points/m^2 ({d * 0.0025:.2f} points per 5 cm cell)\n")
        head = "| member | " + " | ".join(variants) + " |"
        lines.append(head)
        lines.append("|---" * (len(variants) + 1) + "|")
        worst_row = {v: [] for v in variants}
        for mem in members:
            cells = []
            for v in variants:
                sel = [r for r in rows if r["member"] == mem and r["density"] == d and r["variant"] == v]
                if not sel:
                    cells.append("-")
                    continue
                pk, rk = ("Pf", "Rf") if fixed else ("P", "R")
                mm = [min(r[pk], r[rk]) for r in sel]
                w = sel[int(np.argmin(mm))]
                worst_row[v].append(min(mm))
                cells.append(f"{min(mm):.3f} ({w[pk]:.3f}/{w[rk]:.3f}) med {np.median(mm):.3f}")
            lines.append(f"| {mem} | " + " | ".join(cells) + " |")
        lines.append("| **worst over the family** | " + " | ".join(
            f"**{min(worst_row[v]):.3f}**" if worst_row[v] else "-" for v in variants) + " |")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", default="100,101,102,103,104", help="validation seeds")
    ap.add_argument("--densities", default="400,600,1500,2000,3000")
    ap.add_argument("--members", default=None, help="comma separated (default: the whole family)")
    ap.add_argument("--variants", default=None,
                    help="comma separated names of VARIANTS (default: all)")
    ap.add_argument("--json", default=None, help="append raw rows to this JSON-lines file (resumes)")
    ap.add_argument("--relief-factor", type=float, default=1.0,
                    help="multiply every scene's terrain relief (a hillier copy of the family; 8 in "
                         "docs/accuracy.md)")
    ap.add_argument("--tuning", default=None,
                    help="JSON-lines rows of the tuning seeds (made with --json): fixed thresholds "
                         "are chosen on them and reported on --seeds")
    a = ap.parse_args(argv)
    core = _api()

    seeds = [int(x) for x in a.seeds.split(",") if x]
    densities = [float(x) for x in a.densities.split(",") if x]
    members = a.members.split(",") if a.members else list(core.ORCHARD_FAMILY)
    variants = ({k: VARIANTS[k] for k in a.variants.split(",")} if a.variants else VARIANTS)
    rows, done = [], set()
    if a.json and os.path.exists(a.json):
        with open(a.json) as fh:
            rows = [json.loads(line) for line in fh]
        done = {(r["member"], r["seed"], r["density"]) for r in rows}
    for seed in seeds:
        for d in densities:
            for mem in members:
                if (mem, seed, d) in done:
                    continue
                t0 = time.perf_counter()
                new = run_scene(core, mem, seed, d, variants, relief_factor=a.relief_factor)
                rows.extend(new)
                if a.json:
                    with open(a.json, "a") as fh:
                        for r in new:
                            fh.write(json.dumps(r) + "\n")
                print(f"  {mem} seed {seed} {d:g}/m^2: {time.perf_counter() - t0:.0f} s; "
                      + "; ".join(f"{r['variant']} {min(r['P'], r['R']):.3f}" for r in new),
                      file=sys.stderr, flush=True)
    rows = [r for r in rows if r["seed"] in seeds and r["density"] in densities and r["member"] in members]
    print(f"Seeds {a.seeds}. Worst min(P, R) over the seeds (P/R of that seed), and the median, at the "
          "best threshold per scene; positives = cells touched by a bush footprint, scored = observed "
          "cells.")
    print(table(rows, list(variants), members, densities))
    if a.tuning:
        with open(a.tuning) as fh:
            tune = [json.loads(line) for line in fh]
        fixed = choose_fixed(tune, list(variants))
        with_fixed(rows, fixed)
        print(f"\nAt one fixed threshold per variant, chosen on the {len(tune) // len(variants)} tuning "
              "scenes of " + a.tuning + " (best worst case): "
              + ", ".join(f"{k} {v:.3f}" for k, v in fixed.items()))
        print(table(rows, list(fixed), members, densities, fixed=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
