"""Tree detection on the generated forest family (grove.synthetic.forests): Grove against lmf.

Every member of :data:`grove.synthetic.forests.FOREST_FAMILY` over seeds (default 200-204, the
validation seeds: the markers were tuned on 0-9, and 100-104 were looked at while choosing them)
and CHM cells (default 0.25, 0.5 and 1 m), matched within 2 m
against the visible tree tops in the scored window (the scene less a 2 m rim):

- ``grove:pouringtrees`` with its defaults (blob markers since session 15), without the markers
  (the defaults before), and ``MARKER_SCALE`` 0.25 (the first step of session 15);
- the lidR-style ``lmf(ws = 3)`` on the raw CHM and with a 1 px Gaussian (``lidr_lmf``).

Prints a markdown table per cell size: per member the worst and the median mapping accuracy over
the seeds, and the family's worst and median over all its scenes.  Usage::

    .venv/bin/python benchmarks/forest_family.py [--seeds 200-204] [--cells 0.25,0.5,1]
"""

import argparse
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.dirname(os.path.dirname(HERE)))   # the plugins folder: `import grove`

import lidr_lmf  # noqa: E402


def _seeds(text):
    if "-" in text:
        a, b = text.split("-")
        return list(range(int(a), int(b) + 1))
    return [int(v) for v in text.split(",")]


def methods():
    from grove import core

    plain = core.PouringParams(marker_scale=0.0, orphan_distance=0.0)
    out = {"Grove defaults": lambda c, g: core.detect_trees(c, g, core.PouringParams()),
           "Grove without markers (before)": lambda c, g: core.detect_trees(c, g, plain),
           "Grove, MARKER_SCALE 0.25": lambda c, g: core.detect_trees(
               c, g, core.PouringParams(marker_scale=0.25))}
    for v in ("lmf3_raw", "lmf3_g1"):
        out[v] = (lambda v: lambda c, g: lidr_lmf.run_variant(v, c, g)[0])(v)
    return out


def run(seeds, cells, log=print):
    from grove import core
    from grove.synthetic.forests import FOREST_FAMILY, forest_member

    rows = []
    meth = methods()
    for cell in cells:
        for member in FOREST_FAMILY:
            for seed in seeds:
                s = forest_member(member, seed, cell=cell)
                for name, f in meth.items():
                    det = f(s.chm, s.grid)
                    xy = det if isinstance(det, np.ndarray) else np.column_stack([det.x, det.y])
                    xy = xy[s.scored(xy)]           # the trees of the scene's rim are not scored
                    m = core.match_trees(s.tops, xy, 2.0)
                    rows.append(dict(cell=cell, member=member, seed=seed, method=name,
                                     ma=m.mapping_accuracy, recall=m.detected / max(m.n_reference, 1),
                                     n_ref=m.n_reference, n_det=m.n_detected))
                log(f"{cell} m {member} seed {seed}: " + ", ".join(
                    f"{r['method']} {r['ma']:.3f}" for r in rows[-len(meth):]))
    return rows


def table(rows):
    out = []
    names = list(dict.fromkeys(r["method"] for r in rows))
    for cell in sorted({r["cell"] for r in rows}):
        out += [f"\n### CHM cells of {cell} m: mapping accuracy, worst / median over the seeds\n",
                "| member | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
        members = list(dict.fromkeys(r["member"] for r in rows))
        worst = {n: 1.0 for n in names}
        for m in members:
            cells = []
            for n in names:
                v = [r["ma"] for r in rows if r["cell"] == cell and r["member"] == m and r["method"] == n]
                worst[n] = min(worst[n], min(v))
                cells.append(f"{min(v):.3f} / {np.median(v):.3f}")
            out.append(f"| {m} | " + " | ".join(cells) + " |")
        out.append("| **family worst** | " + " | ".join(f"**{worst[n]:.3f}**" for n in names) + " |")
        med = [np.median([r["ma"] for r in rows if r["cell"] == cell and r["method"] == n]) for n in names]
        out.append("| median of all scenes | " + " | ".join(f"{v:.3f}" for v in med) + " |")
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", default="200-204")
    ap.add_argument("--cells", default="0.25,0.5,1")
    args = ap.parse_args(argv)
    rows = run(_seeds(args.seeds), [float(c) for c in args.cells.split(",")],
               log=lambda s: print(s, file=sys.stderr, flush=True))
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
