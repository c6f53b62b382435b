#!/usr/bin/env python3
"""Cost of the palm inventory's smoothing choice (``SMOOTHING_CHOICES``) and gap tops, in one run.

Plantations of the family (``grove.synthetic.plantation_member``, seed 300: neither a tuning
nor a validation seed), 72 m scenes (``--size``) with the truth's ground classes (``--unclassified``:
without, so that the chain also runs the cloth and the terrain check), through
``grove.core.palm_inventory``:

- ``one``: ``smoothing_choices=()``, the reference (the smoothing at 0.12 crown spacings
  alone, what the chain did before session 19);
- ``choice``: the defaults (0.12 and 0.09-0.11 tried, the best covering one kept).

Since session 20 each candidate scale finds only its tops; the crowns are drawn once, for the
scale kept.  ``one`` keeps the gap tops (``GAP_DISTANCE``) of the defaults, and the detection
alone is also timed without them (``gap_distance`` 0), the defaults before session 20.

Both run in this process, alternating, the median of ``--repeat`` runs (3) of each, after a
warm-up that compiles the kernels.  Reported per scene: the whole chain's times, their ratio,
the detection's own share (``detect_trees`` alone on the chain's canopy model, both ways),
the scale chosen and both mapping accuracies (2 m, every tree).

Usage::

    .venv/bin/python benchmarks/smoothing_choice.py [--members touching,mixed,spear_visible]
        [--density 150] [--repeat 3] [--size 72] [--unclassified]
"""

from __future__ import annotations

import argparse
import statistics
import time
from dataclasses import replace

import numpy as np
from _palm_runs import family_scene, scene_options


def main(argv=None):
    from grove import core

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    scene_options(ap, "touching,mixed,spear_visible", 150.0)
    ap.add_argument("--size", type=float, default=72.0, help="side of the square scene (m)")
    ap.add_argument("--unclassified", action="store_true",
                    help="no ground classes: the chain runs the cloth and the terrain check too")
    a = ap.parse_args(argv)
    one = replace(core.PALM_PARAMS, smoothing_choices=())
    variants = {"one": core.PalmInventoryParams(pouring=one), "choice": core.PalmInventoryParams()}
    no_gaps = replace(core.PALM_PARAMS, gap_distance=0.0)
    print("| member | points | one scale s | with the choice s | choice / one | detection alone: "
          "one s / choice s | detection alone without gap tops s (gap tops / without) | scale chosen "
          "| MA one / choice | gap tops added |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    warm = True
    for member in a.members.split(","):
        scene, xyz, cls = family_scene(member, a.density, a.size, classified=not a.unclassified)
        t = scene.truth.trees
        ref = np.c_[t["x"], t["y"]]
        if warm:
            for p in variants.values():
                core.palm_inventory(xyz, cls, p, origin=scene.origin)
            warm = False
        times = {k: [] for k in variants}
        det = {k: [] for k in list(variants) + ["no_gaps"]}
        ma, res = {}, {}
        for _ in range(a.repeat):
            for name, p in variants.items():
                t0 = time.perf_counter()
                r = core.palm_inventory(xyz, cls, p, origin=scene.origin)
                times[name].append(time.perf_counter() - t0)
                res[name] = r
                ma[name] = core.match_trees(ref, np.c_[r.trees.x, r.trees.y], 2.0).mapping_accuracy
            chm = res["one"].chm
            for name, p in list(variants.items()) + [("no_gaps", None)]:
                t0 = time.perf_counter()
                core.detect_trees(chm.chm, chm.grid, no_gaps if p is None else p.pouring, dtm=chm.dtm)
                det[name].append(time.perf_counter() - t0)
        to, tc = statistics.median(times["one"]), statistics.median(times["choice"])
        do, dc = statistics.median(det["one"]), statistics.median(det["choice"])
        dn = statistics.median(det["no_gaps"])
        k = res["choice"].trees.crown_scale.smoothing_scale
        print(f"| {member} | {len(scene):,} | {to:.2f} | {tc:.2f} | **{tc / to:.2f}×** | "
              f"{do:.2f} / {dc:.2f} (**{dc / do:.1f}×**) | {dn:.2f} (**{dc / dn:.2f}×**) | {k:g} | "
              f"{ma['one']:.3f} / {ma['choice']:.3f} | {res['choice'].trees.n_gaps} |", flush=True)


if __name__ == "__main__":
    main()
