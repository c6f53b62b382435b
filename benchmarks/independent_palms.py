#!/usr/bin/env python3
"""The palm inventory on scenes of a second, independent generator (``benchmarks/independent``).

``independent/palmgen.py`` was written for an independent check of Grove, without reading
Grove's own generator (``grove.synthetic``): palms of 20-36 separate fronds in phyllotaxis, each
a bending rachis with hanging leaflets, on triangular or square grids, young and adult stems,
lidar-like and photogrammetry-like sensors.  Two scene lists, fixed seeds:

* ``probe`` (``independent/probe_scenes.py``, 36 scenes): the first probe.  It found the
  young palms' fault (the crown spacing of their fronds) and every scene was looked at while
  fixing it, so it is not validation.
* ``val`` (``independent/val_scenes.py``, seeds 501-518): 12 young, 3 mixed-age, 3 adult
  plantations, made after the fix's first rule was written and seen while refining it.

Each scene is generated in memory, mapped with ``grove.core.palm_inventory`` and its defaults
(the true ground classes), and scored within 2 m against the stems whose canopy top reaches
the default minimum height (3.5 m), 5 m inside the scene's edge.  Beside it: a lidR-style
``lmf(ws = 5)`` on a 1 px Gaussian of the same CHM (``lidr_lmf``, ``hmin`` 2 m).  Usage::

    .venv/bin/python benchmarks/independent_palms.py [--set val|probe] [--names v501,...]
"""

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "independent"))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(os.path.dirname(HERE)))   # the plugins folder: `import grove`

import lidr_lmf  # noqa: E402

EDGE, MIN_HEIGHT, RADIUS = 5.0, 3.5, 2.0


def scenes(which):
    import probe_scenes
    import val_scenes

    if which == "probe":
        return [(name, p) for name, p, _mode in probe_scenes.specs()]
    return [(name, p) for name, p, _mode, _kind in val_scenes.specs()]


def score_scene(name, p):
    from grove import core
    from palmgen import generate

    xyz, cls, truth = generate(p)
    # as read back from the scene's LAS file: millimetre steps from the scene's origin, and
    # the cloud shifted to its lowest corner (the canopy model's grid snaps to map multiples)
    o0 = np.asarray(p.origin, np.float64)
    xyz = np.round(np.asarray(xyz, np.float64) / 0.001) * 0.001 + o0
    lo = xyz.min(axis=0)
    res = core.palm_inventory(xyz - lo, np.asarray(cls, np.uint8), core.PalmInventoryParams(),
                              origin=tuple(lo))
    size = p.size

    def inner(xy):
        return ((xy[:, 0] >= o0[0] + EDGE) & (xy[:, 0] <= o0[0] + size - EDGE)
                & (xy[:, 1] >= o0[1] + EDGE) & (xy[:, 1] <= o0[1] + size - EDGE))

    ref = np.column_stack([truth["x"], truth["y"]]) + o0[:2]
    ref = ref[inner(ref) & (np.asarray(truth["h_chm"]) >= MIN_HEIGHT)]
    t = res.trees
    det = np.column_stack([t.x, t.y])
    m = core.match_trees(ref, det[inner(det)], RADIUS)
    lxy, _h = lidr_lmf.run_variant("lmf5_g1", res.chm.chm, res.chm.grid)
    lm = core.match_trees(ref, lxy[inner(lxy)], RADIUS)
    return dict(name=name, ma=m.mapping_accuracy, dpos=m.mean_dpos, n_ref=m.n_reference,
                om=m.n_reference - m.detected, com=m.n_detected - m.detected,
                spacing=t.crown_scale.spacing, lmf=lm.mapping_accuracy)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", choices=("val", "probe"), default="val")
    ap.add_argument("--names", default="", help="comma separated name prefixes (default: all)")
    a = ap.parse_args(argv)
    want = [s for s in a.names.split(",") if s]
    rows = []
    print("| scene | Grove MA | position error (m) | palms | omissions | commissions | crown spacing (m) "
          "| lmf(ws = 5), 1 px Gaussian |\n|---|---|---|---|---|---|---|---|")
    for name, p in scenes(a.set):
        if want and not any(name.startswith(w) for w in want):
            continue
        r = score_scene(name, p)
        rows.append(r)
        print(f"| {name} | {r['ma']:.3f} | {r['dpos']:.2f} | {r['n_ref']} | {r['om']} | {r['com']} | "
              f"{r['spacing']:.2f} | {r['lmf']:.3f} |", flush=True)
    if rows:
        ma = [r["ma"] for r in rows]
        print(f"\nworst {min(ma):.3f}, median {np.median(ma):.3f} over {len(rows)} scenes; lmf worst "
              f"{min(r['lmf'] for r in rows):.3f}, median {np.median([r['lmf'] for r in rows]):.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
