#!/usr/bin/env python3
"""Speed and memory of the adaptive ground filter against the official CSF, in the same run.

Generated UAV orchards (``grove.synthetic.make_orchard``, 2500 points/m²), each
implementation in its own fresh process on the same saved cloud:

- ``official``: the official CSF library (PyPI ``cloth-simulation-filter``), Relief
  2 m (``setPointCloud`` + ``do_filtering``), the reference;
- ``csf``: Grove's cloth with the same parameters (compiled kernels);
- ``adaptive``: Grove's adaptive filter (``AdaptiveGround()`` defaults, compiled);
- ``adaptive-numpy``: the same with ``GROVE_NO_JIT=1`` (the numpy reference path).

Times cover the computation only (kernels and libraries loaded first), the median
of 5 runs (3 from 10M points); memory is the peak RSS above the RSS after loading the
cloud.  The ratios are against the official library measured in the same run.

Usage::

    .venv/bin/python benchmarks/ground_speed.py [--sizes 1e6,5e6] [--markdown]
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "out")
sys.path.insert(0, HERE)

import csf_vs_reference as ref  # noqa: E402  (the official library's runner and the cloud maker)

WORKER = r"""
import json, resource, sys, time
import numpy as np
sys.path.insert(0, {here!r})
import csf_vs_reference as b
import CSF, grove.core as core
which, npy, repeat = sys.argv[1], sys.argv[2], int(sys.argv[3])
if which != "official":
    b.warm_up()
    if which.startswith("adaptive"):               # load the adaptive kernels too
        from grove.core._compiled import jit as _jit
        saved, _jit.MIN_WORK = _jit.MIN_WORK, 0     # a small cloud takes the compiled path too
        rng = np.random.default_rng(0)
        small = np.column_stack([rng.random(5000) * 30, rng.random(5000) * 30, rng.random(5000)])
        core.classify_ground(small, core.AdaptiveGround())
        _jit.MIN_WORK = saved
xyz = np.load(npy)
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
times = []
for _ in range(repeat):
    if which == "official":
        mask, s = b.run_official(xyz, 2.0, 2, 0.5, False)
    elif which == "csf":
        mask, s = b.run_grove(xyz, 2.0, 2, 0.5, False)
    else:
        t0 = time.perf_counter()
        mask = core.classify_ground(xyz, core.AdaptiveGround(), height_dtype=np.float32).ground
        s = time.perf_counter() - t0
    times.append(s)
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps(dict(seconds=float(np.median(times)), spread=[min(times), max(times)],
                      extra=peak - base, ground=float(np.mean(mask)))))
"""

SIDES = ("official", "csf", "adaptive", "adaptive-numpy")


def measure(which, npy, repeat):
    env = dict(os.environ)
    if which == "adaptive-numpy":
        env["GROVE_NO_JIT"] = "1"
    cp = subprocess.run([sys.executable, "-c", WORKER.format(here=HERE), which, npy, str(repeat)],
                        capture_output=True, text=True, env=env)
    if cp.returncode != 0:
        raise RuntimeError(f"{which} failed: {cp.stderr[-2000:]}")
    return json.loads(cp.stdout.strip().splitlines()[-1])


def table(sizes, folder):
    rows = []
    for n in sizes:
        npy = os.path.join(folder, f"orchard_{int(n)}.npy")
        got = ref.make_cloud(n, npy)
        repeat = 5 if got < 10_000_000 else 3
        r = dict(points=got)
        for side in SIDES:                     # alternate nothing: one fresh process each
            r[side] = measure(side, npy, repeat)
            print(f"{got:,} points {side}: {r[side]['seconds']:.2f} s, "
                  f"+{r[side]['extra'] / 2**20:.0f} MiB", file=sys.stderr, flush=True)
        rows.append(r)
        os.remove(npy)
    return rows


def print_rows(rows, markdown):
    if markdown:
        print("| points | official CSF s (MiB) | Grove CSF s (MiB) | Grove adaptive s (MiB) "
              "| adaptive, numpy s (MiB) | adaptive / official | adaptive / Grove CSF |")
        print("|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        cells = [f"{r[s]['seconds']:.2f} ({r[s]['extra'] / 2**20:.0f})" for s in SIDES]
        a, o, c = r["adaptive"]["seconds"], r["official"]["seconds"], r["csf"]["seconds"]
        if markdown:
            print(f"| {r['points']:,} | " + " | ".join(cells) + f" | {a / o:.2f}× | {a / c:.2f}× |")
        else:
            print(f"{r['points']:,}: " + ", ".join(f"{s} {c_}" for s, c_ in zip(SIDES, cells))
                  + f"; adaptive/official {a / o:.2f}x, adaptive/Grove CSF {a / c:.2f}x")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="1e6,5e6")
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args(argv)
    sizes = [float(s) for s in a.sizes.split(",")]
    os.makedirs(OUT, exist_ok=True)
    folder = tempfile.mkdtemp(prefix="ground-speed-", dir=OUT)
    try:
        rows = table(sizes, folder)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    with open(os.path.join(OUT, "ground_speed.json"), "w") as fh:
        json.dump(rows, fh, indent=1)
    print_rows(rows, a.markdown)


if __name__ == "__main__":
    main()
