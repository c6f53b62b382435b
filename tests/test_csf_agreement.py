"""Agreement of grove.core.classify_ground with the official CSF library.

The reference is the official library (PyPI ``cloth-simulation-filter``,
module ``CSF``) run in a subprocess with ``OMP_NUM_THREADS=1``: its
constraint loop is an OpenMP loop with a data race, so with several threads
its result changes from run to run; with one thread it is the sequential
algorithm and deterministic (``benchmarks/csf_vs_reference.py`` reports the
multi-threaded library, including its agreement with itself).

- The deterministic stages are compared exactly: terrain heights of the
  cloth particles (rasterisation and gap filling, including the library's
  neighbour-search quirks) and the classification of a given cloth.
- The simulated cloth itself is compared with the library's exported one:
  Grove re-schedules the library's sequential constraint sweep without
  changing its result (``core/_clothsim.py``), so every particle height
  agrees to the 8 decimals of the export.
- The classification as a whole is compared on the ISPRS filter-test
  samples (``tests/data/isprs``, CC BY 4.0, see ``tests/data/README.md``):
  at least 99.9 % of the labels agree on every sample (measured: 100 %), and
  the total error against the ISPRS reference is the library's.
"""

import glob
import json
import os
import subprocess
import sys

import numpy as np
import pytest
from grove import core, synthetic
from grove.core.ground import csf as _csf

pytest.importorskip("CSF")
laspy = pytest.importorskip("laspy")

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "isprs")
SAMPLES = sorted(glob.glob(os.path.join(DATA, "*.laz")))

#: name -> (cloth_resolution, rigidness, class_threshold, slope_smoothing)
PARAMS = {
    "relief-2m": (2.0, 2, 0.5, False),
    "steep-1m-smoothing": (1.0, 1, 0.5, True),
}
#: measured minimum agreement per sample (%) with a margin, and over all points
MIN_AGREEMENT = {"relief-2m": (99.9, 99.95), "steep-1m-smoothing": (99.9, 99.95)}
#: Grove's total error over all points may exceed the library's by at most (points)
MAX_EXTRA_ERROR = {"relief-2m": 0.05, "steep-1m-smoothing": 0.05}

OFFICIAL = r"""
import json, os, sys
import numpy as np
import CSF
jobs = json.loads(sys.argv[1])
out = {}
for key, job in jobs.items():
    xyz = np.load(job["xyz"])
    c = CSF.CSF()
    c.params.bSloopSmooth = bool(job["smooth"])
    c.params.cloth_resolution = float(job["res"])
    c.params.rigidness = int(job["rig"])
    c.params.time_step = 0.65
    c.params.class_threshold = float(job["thr"])
    c.params.interations = int(job.get("iterations", 500))
    c.setPointCloud(xyz)
    g, ng = CSF.VecInt(), CSF.VecInt()
    cwd = os.getcwd()
    os.chdir(job["dir"])
    try:
        c.do_filtering(g, ng, bool(job.get("export", False)))
    finally:
        os.chdir(cwd)
    mask = np.zeros(len(xyz), dtype=bool)
    mask[np.fromiter(g, dtype=np.int64, count=len(g))] = True
    np.save(job["out"], mask)
"""


def _load(path):
    las = laspy.read(path)
    xyz = np.column_stack([np.asarray(las.x), np.asarray(las.y), np.asarray(las.z)])
    xyz -= np.floor(xyz.min(axis=0))
    return xyz, np.asarray(las.classification) == 2


def _run_official(jobs):
    """Run the official library (one thread) on the jobs, in a subprocess."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    cp = subprocess.run([sys.executable, "-c", OFFICIAL, json.dumps(jobs)], env=env,
                        capture_output=True, text=True, timeout=600)
    assert cp.returncode == 0, cp.stderr[-3000:]
    return {k: np.load(j["out"]) for k, j in jobs.items()}


@pytest.fixture(scope="module")
def isprs(tmp_path_factory):
    """Samples, their reference labels and the official library's labels."""
    if not SAMPLES:
        pytest.skip(f"no ISPRS samples in {DATA}")
    folder = tmp_path_factory.mktemp("isprs")
    samples, jobs = {}, {}
    for path in SAMPLES:
        name = os.path.basename(path).split("-")[0]
        xyz, ref = _load(path)
        npy = str(folder / f"{name}.npy")
        np.save(npy, xyz)
        samples[name] = (xyz, ref, npy)
        for pname, (res, rig, thr, sm) in PARAMS.items():
            job = dict(xyz=npy, res=res, rig=rig, thr=thr, smooth=sm, dir=str(folder),
                       out=str(folder / f"{name}-{pname}.npy"))
            if (name, res, rig, thr, sm) in EXPORTED:
                # the simulation test's run: the same job with its cloth exported, in a folder
                # of its own (the library writes cloth_nodes.txt into the working directory)
                job.update(export=True, dir=str(tmp_path_factory.mktemp(f"{name}-{pname}")))
            jobs[f"{name}/{pname}"] = job
    official = _run_official(jobs)
    cloths = {key: (np.loadtxt(os.path.join(job["dir"], "cloth_nodes.txt")), official[key])
              for key, job in jobs.items() if job.get("export")}
    return samples, official, cloths


#: (sample, res, rig, thr, slope smoothing) of the simulation test that are jobs of the
#: fixture as well (relief-2m on samp61): their cloth is exported there, not computed twice
EXPORTED = {("samp61", 2.0, 2, 0.5, False)}


def _official_cloth(xyz_npy, folder, res, rig, thr, iterations=500):
    """The library's exported cloth, (ny, nx) real heights, and its labels."""
    out = str(folder / "labels.npy")
    labels = _run_official({"c": dict(xyz=xyz_npy, res=res, rig=rig, thr=thr, smooth=False,
                                      dir=str(folder), out=out, export=True,
                                      iterations=iterations)})["c"]
    nodes = np.loadtxt(str(folder / "cloth_nodes.txt"))
    return nodes, labels


def _terrain(xyz, res):
    mn, mx = _csf._bounds(xyz)
    ox, oy, nx, ny = _csf._cloth_geometry(mn, mx, res)
    best = _csf._nearest_points(xyz, ox, oy, res, nx, ny, core.Monitor())
    nearest = np.full(nx * ny, np.nan)
    nearest[best >= 0] = -xyz[best[best >= 0], 2]
    hv, _ = _csf._fill_heights(nearest.reshape(ny, nx), nx, ny)
    return (ox, oy, nx, ny), hv


# -- the deterministic stages, exactly ------------------------------------------------------


@pytest.mark.parametrize("name, res", [("samp11", 1.0), ("samp41", 0.5), ("samp61", 1.0)])
def test_terrain_heights_match_the_library(isprs, tmp_path, name, res):
    """Rasterisation and gap filling give the library's particle heights.

    With rigidness 0 the library's constraints do nothing, so every particle
    falls until it is pinned at its terrain height: the exported cloth *is*
    the library's terrain.  samp41 at 0.5 m has large areas whose whole row
    and column are empty (the neighbour search, with its visit-flag quirks,
    fills over a thousand particles).
    """
    samples = isprs[0]
    xyz, _, npy = samples[name]
    (ox, oy, nx, ny), hv = _terrain(xyz, res)
    # every particle is pinned after at most 90 iterations (measured: 70 leave samp11, 109 m of
    # relief, and the others partly unpinned); the library's further iterations (each costs the
    # same) change nothing: 180, twice that
    nodes, _ = _official_cloth(npy, tmp_path, res, 0, 0.5, iterations=180)
    assert nodes.shape == (nx * ny, 3)
    np.testing.assert_allclose(nodes[:, 0].reshape(ny, nx)[0], ox + np.arange(nx) * res, atol=1e-6)
    np.testing.assert_allclose(nodes[:, 1].reshape(ny, nx)[:, 0], oy + np.arange(ny) * res, atol=1e-6)
    # the file has 8 decimals
    np.testing.assert_allclose(-nodes[:, 2].reshape(ny, nx), hv, rtol=0, atol=1e-7)


@pytest.mark.parametrize("name", ["samp12", "samp51"])
def test_classifying_the_library_cloth_gives_its_labels(isprs, tmp_path, name):
    samples = isprs[0]
    xyz, _, npy = samples[name]
    res, thr = 1.0, 0.5
    nodes, labels = _official_cloth(npy, tmp_path, res, 3, thr)
    (ox, oy, nx, ny), _ = _terrain(xyz, res)
    inverted = -nodes[:, 2].reshape(ny, nx)
    ground, height = _csf._classify(xyz, inverted, ox, oy, res, thr, core.Monitor())
    differ = ground != labels
    # only points within the 8-decimal rounding of the exported cloth may differ
    assert np.all(np.abs(np.abs(height[differ]) - thr) < 1e-7)
    assert differ.mean() < 1e-4


@pytest.mark.parametrize("name, res, rig", [("samp11", 1.0, 1), ("samp61", 2.0, 2),
                                           ("samp31", 1.0, 3)])
def test_simulated_cloth_matches_the_library(isprs, tmp_path, name, res, rig):
    """The hanging cloth (buildings, slopes) is the library's, particle by particle."""
    samples, _, cloths = isprs
    xyz, _, npy = samples[name]
    if (name, res, rig, 0.5, False) in EXPORTED:
        pname = next(k for k, v in PARAMS.items() if v == (res, rig, 0.5, False))
        nodes, labels = cloths[f"{name}/{pname}"]
    else:
        nodes, labels = _official_cloth(npy, tmp_path, res, rig, 0.5)
    result = core.classify_ground(xyz, core.CSF(cloth_resolution=res, rigidness=rig))
    ny, nx = result.cloth.shape
    official = nodes[:, 2].reshape(ny, nx)
    # the export has 8 decimals
    np.testing.assert_allclose(result.cloth.heights, official, rtol=0, atol=1e-7)
    assert np.count_nonzero(result.ground != labels) <= 1e-4 * len(xyz)


# -- the whole classification ----------------------------------------------------------------


@pytest.mark.parametrize("pname", list(PARAMS))
def test_agreement_and_error_on_isprs(isprs, pname):
    samples, official, _ = isprs
    res, rig, thr, sm = PARAMS[pname]
    p = core.CSF(cloth_resolution=res, rigidness=rig, class_threshold=thr, slope_smoothing=sm)
    per_sample = {}
    n_all = agree_all = err_grove = err_official = 0
    for name, (xyz, ref, _) in samples.items():
        off = official[f"{name}/{pname}"]
        ours = core.classify_ground(xyz, p).ground
        agree = np.count_nonzero(ours == off)
        per_sample[name] = 100.0 * agree / len(xyz)
        n_all += len(xyz)
        agree_all += agree
        err_grove += np.count_nonzero(ours != ref)
        err_official += np.count_nonzero(off != ref)
    min_sample, min_all = MIN_AGREEMENT[pname]
    report = ", ".join(f"{k} {v:.2f}" for k, v in per_sample.items())
    assert min(per_sample.values()) >= min_sample, report
    assert 100.0 * agree_all / n_all >= min_all, report
    extra = 100.0 * (err_grove - err_official) / n_all
    assert extra <= MAX_EXTRA_ERROR[pname], (
        f"total error Grove {100 * err_grove / n_all:.2f} % vs official "
        f"{100 * err_official / n_all:.2f} %")


@pytest.mark.parametrize("scene, params", [
    (dict(), (2.0, 2, 0.5, False)),                               # the coarse orchard-map pass
    (dict(), (0.5, 2, 0.2, True)),                                # the fine pass
    (dict(terrain_relief=2.0), (1.0, 3, 0.3, False)),
])
def test_agreement_on_generated_orchards(tmp_path, scene, params):
    s = synthetic.make_orchard(synthetic.OrchardScene(size_x=60, size_y=50, density=150, **scene), seed=4)
    xyz = s.xyz - np.floor(s.xyz.min(axis=0))
    npy = str(tmp_path / "orchard.npy")
    np.save(npy, xyz)
    res, rig, thr, sm = params
    off = _run_official({"o": dict(xyz=npy, res=res, rig=rig, thr=thr, smooth=sm,
                                   dir=str(tmp_path), out=str(tmp_path / "o.npy"))})["o"]
    ours = core.classify_ground(xyz, core.CSF(cloth_resolution=res, rigidness=rig,
                                              class_threshold=thr, slope_smoothing=sm)).ground
    assert np.mean(ours == off) >= 0.99
