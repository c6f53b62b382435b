#!/usr/bin/env python3
"""Grove's cloth simulation (grove.core.classify_ground) vs the official CSF library.

Two parts, each measured in the same run as the reference:

``--isprs``
    Label agreement with the official library (PyPI ``cloth-simulation-filter``,
    ``setPointCloud`` + ``do_filtering``) on the ISPRS filter-test samples in
    ``tests/data/isprs`` for several parameter sets, the official library's
    agreement with itself (it runs its constraint loop on OpenMP threads and
    is not deterministic), and the total error of both against the ISPRS
    reference labels (class 2 = ground).

``--sizes 1e6,5e6,35e6``
    Generated UAV orchards (``grove.synthetic.make_orchard``, 2500 points/m²):
    wall time of the computation only (official: ``setPointCloud`` +
    ``do_filtering``; Grove: ``classify_ground``), peak memory above the
    loaded cloud (each run in its own process: max RSS minus the RSS after
    loading the points), and label agreement.  Sizes whose runs would not
    fit in the free memory are skipped.

The functions (:func:`run_official`, :func:`run_grove`, :func:`measure`,
:func:`isprs_table`, :func:`size_table`) are meant to be reused, for example
by an end-to-end benchmark.

Usage::

    .venv/bin/python benchmarks/csf_vs_reference.py --isprs --sizes 1e6,5e6,35e6 [--markdown]
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import paper_recipe  # noqa: E402  (scripts/paper_recipe.py: quiet_stdout for the official CSF)

OUT = os.path.join(HERE, "out")
ISPRS = os.path.join(ROOT, "tests", "data", "isprs")

#: (label, cloth_resolution, rigidness, class_threshold, slope_smoothing)
PARAM_SETS = (
    ("Relief 2.0 m", 2.0, 2, 0.5, False),
    ("Steep 1.0 m + smoothing", 1.0, 1, 0.5, True),
    ("Flat 1.0 m", 1.0, 3, 0.5, False),
    ("Flat 0.5 m + smoothing", 0.5, 3, 0.5, True),
)


# -- the two implementations ------------------------------------------------------


def run_official(xyz: np.ndarray, res, rigidness, threshold, smoothing, time_step=0.65,
                 iterations=500):
    """Ground mask from the official library and the seconds it computed.

    The time covers ``setPointCloud`` + ``do_filtering``; turning its index
    vector into a mask (slow SWIG iteration) is not counted.
    """
    import CSF

    c = CSF.CSF()
    c.params.bSloopSmooth = bool(smoothing)
    c.params.cloth_resolution = float(res)
    c.params.rigidness = int(rigidness)
    c.params.time_step = float(time_step)
    c.params.class_threshold = float(threshold)
    c.params.interations = int(iterations)
    with paper_recipe.quiet_stdout():             # the library prints progress
        t0 = time.perf_counter()
        c.setPointCloud(np.ascontiguousarray(xyz, dtype=np.float64))
        ground, off = CSF.VecInt(), CSF.VecInt()
        c.do_filtering(ground, off, False)
        seconds = time.perf_counter() - t0
    mask = np.zeros(len(xyz), dtype=bool)
    mask[np.fromiter(ground, dtype=np.int64, count=len(ground))] = True
    return mask, seconds


#: seconds this process spent loading Grove's compiled kernels (numba), once
LOAD_SECONDS = None


def warm_up():
    """Load Grove's compiled kernels once per process, as ``import CSF`` loads the library.

    Importing numba and loading the cached kernels takes about 0.5 s, once
    per process; it is timed here and reported apart (``LOAD_SECONDS``).
    Returns the path Grove's kernels run on.
    """
    global LOAD_SECONDS
    import grove.core as core
    from grove.core._compiled import jit as _jit

    if LOAD_SECONDS is None:
        t0 = time.perf_counter()
        if _jit.kernels() is not None:
            saved, _jit.MIN_WORK = _jit.MIN_WORK, 0
            try:
                rng = np.random.default_rng(0)
                xyz = np.column_stack([rng.random(2000) * 20, rng.random(2000) * 20, rng.random(2000)])
                core.classify_ground(xyz, core.CSF(cloth_resolution=1.0, iterations=3),
                                     height_dtype=np.float32)
                core.classify_ground(xyz, core.CSF(cloth_resolution=1.0, iterations=3,
                                                   slope_smoothing=True), height_dtype=np.float32)
                from grove.core._compiled.blocks import bbox
                bbox(np.zeros((1 << 17, 3)))       # the bounds kernel (larger clouds only)
            finally:
                _jit.MIN_WORK = saved
        LOAD_SECONDS = time.perf_counter() - t0
    return _jit.status()


def run_grove(xyz: np.ndarray, res, rigidness, threshold, smoothing, time_step=0.65,
              iterations=500):
    """Ground mask from grove.core.classify_ground and the seconds it took (kernels loaded).

    The time includes the height above the cloth of every point, stored as
    float32 as ``grove:csfground`` does (the library computes no heights).
    """
    import grove.core as core

    warm_up()
    p = core.CSF(cloth_resolution=res, rigidness=rigidness, class_threshold=threshold,
                 slope_smoothing=smoothing, time_step=time_step, iterations=iterations)
    t0 = time.perf_counter()
    r = core.classify_ground(xyz, p, height_dtype=np.float32)
    return r.ground, time.perf_counter() - t0


SINGLE = r"""
import json, sys
import numpy as np
sys.path.insert(0, {here!r})
import csf_vs_reference as b
xyz = np.load(sys.argv[1])
res, rig, thr, sm = float(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5]), sys.argv[6] == "1"
mask, seconds = b.run_official(xyz, res, rig, thr, sm)
np.save(sys.argv[2], mask)
print(json.dumps(dict(seconds=seconds)))
"""


def run_official_single_thread(xyz, res, rigidness, threshold, smoothing):
    """The official library on one OpenMP thread (its sequential, deterministic algorithm)."""
    with tempfile.TemporaryDirectory() as tmp:
        src, dst = os.path.join(tmp, "xyz.npy"), os.path.join(tmp, "mask.npy")
        np.save(src, xyz)
        env = dict(os.environ, OMP_NUM_THREADS="1")
        cp = subprocess.run([sys.executable, "-c", SINGLE.format(here=HERE), src, dst, str(res),
                             str(rigidness), str(threshold), "1" if smoothing else "0"],
                            capture_output=True, text=True, env=env)
        if cp.returncode != 0:
            raise RuntimeError(cp.stderr[-2000:])
        return np.load(dst), json.loads(cp.stdout.strip().splitlines()[-1])["seconds"]


# -- ISPRS agreement -----------------------------------------------------------------


def load_isprs(path):
    """(xyz relative to the floored minimum, reference ground mask) of a sample."""
    import laspy

    las = laspy.read(path)
    xyz = np.column_stack([np.asarray(las.x), np.asarray(las.y), np.asarray(las.z)])
    xyz -= np.floor(xyz.min(axis=0))
    return xyz, np.asarray(las.classification) == 2


#: runs per side and ISPRS sample (the time is their median; the library's
#: first two runs also give its self-agreement)
REPEAT = 3


def isprs_table(param_sets=PARAM_SETS, folder=ISPRS):
    """One row per (sample, parameter set): agreement and total errors in percent.

    Grove's runs must give the same labels every time (it is deterministic).
    """
    rows = []
    for path in sorted(glob.glob(os.path.join(folder, "*.laz"))):
        xyz, ref = load_isprs(path)
        for label, res, rig, thr, sm in param_sets:
            # each side's time: the median of REPEAT runs in this process
            offs = [run_official(xyz, res, rig, thr, sm) for _ in range(REPEAT)]
            off1, off2 = offs[0][0], offs[1][0]
            t_off = float(np.median([t for _, t in offs]))
            single, t_single = run_official_single_thread(xyz, res, rig, thr, sm)
            grv = [run_grove(xyz, res, rig, thr, sm) for _ in range(REPEAT)]
            ours = grv[0][0]
            if not all(np.array_equal(ours, g) for g, _ in grv):
                raise RuntimeError(f"Grove gave different labels in two runs ({path}, {label})")
            t_ours = float(np.median([t for _, t in grv]))
            rows.append(dict(
                sample=os.path.basename(path).split("-")[0], params=label, n=len(xyz),
                agree_single=100 * np.mean(ours == single), t_official_single=t_single,
                agree=100 * np.mean(ours == off1), agree2=100 * np.mean(ours == off2),
                self_agree=100 * np.mean(off1 == off2),
                err_official=100 * np.mean(off1 != ref), err_grove=100 * np.mean(ours != ref),
                t_official=t_off, t_grove=t_ours))
            print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
    return rows


def print_isprs(rows, markdown):
    if markdown:
        print("| sample | parameters | points | agreement % with the single-threaded library "
              "| agreement % (2 runs on 2 threads) | library self-agreement % (2 threads) "
              "| total error library % | total error Grove % | library s (2 threads / 1) | Grove s |")
        print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|")
        for r in rows:
            print(f"| {r['sample']} | {r['params']} | {r['n']:,} | {r['agree_single']:.2f} "
                  f"| {r['agree']:.2f} / {r['agree2']:.2f} "
                  f"| {r['self_agree']:.2f} | {r['err_official']:.2f} | {r['err_grove']:.2f} "
                  f"| {r['t_official']:.2f} / {r['t_official_single']:.2f} | {r['t_grove']:.2f} |")
    else:
        for r in rows:
            print(f"{r['sample']:7s} {r['params']:26s} agree {r['agree']:6.2f} {r['agree2']:6.2f} "
                  f"self {r['self_agree']:6.2f} err off {r['err_official']:6.2f} grove {r['err_grove']:6.2f} "
                  f"t {r['t_official']:.2f}/{r['t_grove']:.2f}")
    by = {}
    for r in rows:
        by.setdefault(r["params"], []).append(r)
    print()
    for label, rs in by.items():
        n = sum(r["n"] for r in rs)
        agg = lambda k: sum(r[k] * r["n"] for r in rs) / n  # noqa: E731
        print(f"{'- ' if markdown else ''}{label}: agreement with the single-threaded library "
              f"min {min(r['agree_single'] for r in rs):.2f} %, all points {agg('agree_single'):.2f} %; "
              f"with the 2-thread library min {min(r['agree'] for r in rs):.2f} %, "
              f"all points {agg('agree'):.2f} %; official self-agreement min "
              f"{min(r['self_agree'] for r in rs):.2f} %; total error over all points "
              f"official {agg('err_official'):.2f} % vs Grove {agg('err_grove'):.2f} %; "
              f"time official {sum(r['t_official'] for r in rs):.2f} s (1 thread "
              f"{sum(r['t_official_single'] for r in rs):.2f} s) vs Grove "
              f"{sum(r['t_grove'] for r in rs):.2f} s")


# -- generated orchards -----------------------------------------------------------------


WORKER = r"""
import json, resource, sys, time
import numpy as np
sys.path.insert(0, {here!r})
import csf_vs_reference as b
import CSF, grove.core                     # imports first: their memory is not the run's
if sys.argv[1] == "grove":
    b.warm_up()                            # numba and the cached kernels, as import CSF
xyz = np.load(sys.argv[2])
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
res, rig, thr, sm = float(sys.argv[4]), int(sys.argv[5]), float(sys.argv[6]), sys.argv[7] == "1"
run = b.run_official if sys.argv[1] == "official" else b.run_grove
times = []
for _ in range(int(sys.argv[8])):          # small clouds: the median of a few runs
    mask, seconds = run(xyz, res, rig, thr, sm)
    times.append(seconds)
seconds = float(np.median(times))
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
np.save(sys.argv[3], mask)
print(json.dumps(dict(seconds=seconds, peak=peak, base=base, load=b.LOAD_SECONDS)))
"""


def measure(which, npy, params, out_mask):
    """Run one implementation in a fresh process: seconds, peak and baseline RSS (bytes)."""
    res, rig, thr, sm = params
    code = WORKER.format(here=HERE)
    n = int(np.load(npy, mmap_mode="r").shape[0])
    repeat = 5 if n < 10_000_000 else 3      # medians: single runs vary with fresh memory
    cp = subprocess.run([sys.executable, "-c", code, which, npy, out_mask, str(res), str(rig),
                         str(thr), "1" if sm else "0", str(repeat)], capture_output=True, text=True)
    if cp.returncode != 0:
        raise RuntimeError(f"{which} failed: {cp.stderr[-2000:]}")
    return json.loads(cp.stdout.strip().splitlines()[-1])


def make_cloud(n, path, seed=1):
    """Generate an orchard of about ``n`` points (2500/m²) and save its local xyz."""
    code = (
        "import sys, numpy as np\n"
        "import grove.synthetic as synthetic\n"
        f"n = {float(n)}; side = (n / 2500.0) ** 0.5\n"
        "s = synthetic.make_orchard(synthetic.OrchardScene(size_x=side, size_y=side, density=2500), "
        f"seed={seed}, max_points=None)\n"
        "xyz = s.xyz - np.floor(s.xyz.min(axis=0))\n"
        f"np.save({path!r}, xyz)\n"
        "print(len(xyz))\n")
    cp = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    if cp.returncode != 0:
        raise RuntimeError(cp.stderr[-2000:])
    return int(cp.stdout.strip().splitlines()[-1])


def free_bytes():
    with open("/proc/meminfo") as fh:
        info = {line.split(":")[0]: int(line.split()[1]) * 1024 for line in fh}
    return info.get("MemAvailable", info.get("MemFree", 0))


def size_table(sizes, params=(2.0, 2, 0.5, False), folder=None):
    """Rows of time / memory / agreement for generated orchards of the given sizes."""
    made = folder is None
    folder = folder or tempfile.mkdtemp(prefix="csf-bench-", dir=OUT if os.path.isdir(OUT) else None)
    try:
        return _size_rows(sizes, params, folder)
    finally:
        if made:
            shutil.rmtree(folder, ignore_errors=True)


def _size_rows(sizes, params, folder):
    rows = []
    for n in sizes:
        need = n * 24 * 3 + n * 120      # cloud, a copy in each run, the official's own copy
        if free_bytes() < need + 2 * 1024 ** 3:
            print(f"skipping {n:.0e} points: {free_bytes() / 2**30:.1f} GiB free, about "
                  f"{need / 2**30:.1f} GiB needed", file=sys.stderr)
            continue
        npy = os.path.join(folder, f"orchard_{int(n)}.npy")
        count = make_cloud(n, npy)
        m_off = os.path.join(folder, "off.npy")
        m_grv = os.path.join(folder, "grove.npy")
        off = measure("official", npy, params, m_off)
        grv = measure("grove", npy, params, m_grv)
        agree = 100 * np.mean(np.load(m_off) == np.load(m_grv))
        rows.append(dict(n=count, params=params, official=off, grove=grv, agree=agree))
        print(json.dumps(rows[-1]), file=sys.stderr, flush=True)
        for p in (npy, m_off, m_grv):
            os.unlink(p)
    return rows


def print_sizes(rows, markdown):
    mib = 1024 ** 2
    if markdown:
        print("| points | parameters | official s | Grove s | speed-up | Grove s with kernel load "
              "| official extra MiB | Grove extra MiB | agreement % |")
        print("|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        o, g = r["official"], r["grove"]
        res, rig, thr, sm = r["params"]
        label = f"{res} m, rigidness {rig}, thr {thr}{', smoothing' if sm else ''}"
        cells = (f"{r['n']:,}", label, f"{o['seconds']:.2f}", f"{g['seconds']:.2f}",
                 f"{o['seconds'] / g['seconds']:.1f}x", f"{g['seconds'] + (g.get('load') or 0):.2f}",
                 f"{(o['peak'] - o['base']) / mib:,.0f}",
                 f"{(g['peak'] - g['base']) / mib:,.0f}", f"{r['agree']:.2f}")
        if markdown:
            print("| " + " | ".join(cells) + " |")
        else:
            print("  ".join(cells))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", default="", help="comma list of point counts, e.g. 1e6,5e6,35e6")
    ap.add_argument("--isprs", action="store_true", help="agreement on the ISPRS samples")
    ap.add_argument("--resolutions", default="2.0,0.5",
                    help="cloth resolutions for --sizes (rigidness 2, threshold 0.5)")
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args(argv)
    os.makedirs(OUT, exist_ok=True)
    print(f"machine: {os.cpu_count()} cores, {free_bytes() / 2**30:.1f} GiB free; "
          f"numpy {np.__version__}")
    if args.isprs:
        print_isprs(isprs_table(), args.markdown)
    if args.sizes:
        sizes = [int(float(s)) for s in args.sizes.split(",") if s]
        rows = []
        for res in (float(r) for r in args.resolutions.split(",") if r):
            rows += size_table(sizes, (res, 2, 0.5, False))
        print_sizes(rows, args.markdown)


if __name__ == "__main__":
    main()
