#!/usr/bin/env python3
"""Cost and effect of the palm inventory's terrain check, against the cloth alone, in one run.

Unclassified plantations of the family (``grove.synthetic.plantation_member``, seed 300:
neither a tuning nor a validation seed), 72 m scenes, through
``grove.core.palm_inventory`` with the defaults:

- ``cloth``: ``PalmInventoryParams(terrain_check=False)``, the reference (the paper's
  cloth alone, what the chain did before);
- ``checked``: ``PalmInventoryParams()`` (the heights on the cloth's terrain checked with
  the adaptive filter).

Both run in this process, alternating, the median of ``--repeat`` runs (3) of each, after a
warm-up that compiles the kernels.  Reported per scene: the times and their ratio, and the
mean |dh| of the matched trees (2 m) against the truth for both.

Usage::

    .venv/bin/python benchmarks/terrain_check.py [--members steep,touching,undergrowth]
        [--density 60] [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np
from _palm_runs import family_scene, scene_options


def main(argv=None):
    from grove import core

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    scene_options(ap, "steep,touching,undergrowth", 60.0)
    a = ap.parse_args(argv)
    variants = {"cloth": core.PalmInventoryParams(terrain_check=False),
                "checked": core.PalmInventoryParams()}
    print("| member | points | cloth s | checked s | checked / cloth | cloth mean \\|dh\\| | "
          "checked mean \\|dh\\| |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    warm = True
    for member in a.members.split(","):
        scene, xyz, cls = family_scene(member, a.density)
        t = scene.truth.trees
        ref, ref_h = np.c_[t["x"], t["y"]], np.asarray(t["height"], float)
        if warm:
            for p in variants.values():
                core.palm_inventory(xyz, cls, p, origin=scene.origin)
            warm = False
        times = {k: [] for k in variants}
        dh = {}
        for _ in range(a.repeat):
            for name, p in variants.items():
                t0 = time.perf_counter()
                r = core.palm_inventory(xyz, cls, p, origin=scene.origin)
                times[name].append(time.perf_counter() - t0)
                dh[name] = core.match_trees(ref, np.c_[r.trees.x, r.trees.y], 2.0, ref_h,
                                            r.trees.height).mean_abs_dh
        tc, tk = statistics.median(times["cloth"]), statistics.median(times["checked"])
        print(f"| {member} | {len(scene):,} | {tc:.2f} | {tk:.2f} | **{tk / tc:.2f}×** | "
              f"{dh['cloth']:.2f} m | {dh['checked']:.2f} m |", flush=True)


if __name__ == "__main__":
    main()
