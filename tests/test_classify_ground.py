"""grove:classifyground and grove.core.ground.AdaptiveGround (issue 15).

- ISPRS filter-test samples (tests/data/isprs, CC BY 4.0), the defaults: every
  sample's total error is below the best single CSF parameter set's, and the
  mean is at most 5 %;
- hand-made scenes: a box on a slope, low outliers, orientation, float32,
  numba = numpy to the last bit, bad input, progress and cancel;
- the algorithm: every attribute, VLR and the CRS kept (LAS 1.2 and 1.4 with
  extra bytes), determinism (identical bytes), bad input refused with nothing
  written, the DTM.
"""

import glob
import os

import lasfactory
import numpy as np
import pytest
from grove import core
from grove.core.ground import adaptive as ag

HERE = os.path.dirname(os.path.abspath(__file__))
ISPRS = os.path.join(HERE, "data", "isprs")
#: total error (%) of the best single CSF parameter set (Steep 1.0 m + slope smoothing),
#: measured with Grove's CSF = the official library (docs/bench_csf.md)
CSF_BEST = {"samp11": 31.92, "samp12": 4.23, "samp21": 5.55, "samp31": 7.89,
            "samp41": 16.74, "samp51": 17.02, "samp61": 11.76, "samp71": 13.40}


def scene(n=20000, seed=0, slope=0.1):
    """A sloped plane with a 6 m high box and 20 low outliers (3 m down)."""
    rng = np.random.default_rng(seed)
    xy = rng.random((n, 2)) * 60
    z = slope * xy[:, 0] + 0.02 * rng.standard_normal(n)
    box = (np.abs(xy[:, 0] - 30) < 6) & (np.abs(xy[:, 1] - 30) < 6)
    z[box] += 6.0
    near = np.flatnonzero(~box & (np.abs(xy[:, 0] % 12 - 6) < 0.3) & (np.abs(xy[:, 1] % 12 - 6) < 0.3))
    site = (xy[near, 0] // 12) * 10 + xy[near, 1] // 12
    low = near[np.unique(site, return_index=True)[1]][:20]
    z[low] -= 3.0
    return np.column_stack([xy, z]), box, low


# -- ISPRS ------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def isprs_errors():
    out = {}
    for path in sorted(glob.glob(os.path.join(ISPRS, "samp*-utm.laz"))):
        cloud = core.read_cloud(path)
        ref = cloud.classification == 2
        res = core.classify_ground(cloud.xyz(), core.AdaptiveGround(), origin=cloud.origin)
        out[os.path.basename(path)[:6]] = (100.0 * np.mean(res.ground != ref),
                                           100.0 * np.mean(~res.ground[ref]),
                                           100.0 * np.mean(res.ground[~ref]))
    return out


def test_isprs_total_error_with_the_defaults(isprs_errors):
    assert sorted(isprs_errors) == sorted(CSF_BEST)
    for name, (total, _type1, _type2) in isprs_errors.items():
        assert total < CSF_BEST[name], (name, total)
    mean = np.mean([v[0] for v in isprs_errors.values()])
    assert mean <= 5.0, mean
    # the numbers of docs/accuracy.md (defaults chosen on these 8: see its leave-one-out table);
    # 3.42 before the edge planes were fitted next to the edges
    assert mean == pytest.approx(3.35, abs=0.02)


# -- the core verb on hand-made scenes ---------------------------------------------------------


def test_box_on_slope_and_low_outliers():
    xyz, box, low = scene()
    r = core.classify_ground(xyz, core.AdaptiveGround())
    plain = ~box
    plain[low] = False
    assert r.ground[plain].mean() > 0.99
    assert not r.ground[box].any()
    assert not r.ground[low].any()
    xs = np.linspace(26, 34, 9)                     # the terrain under the box: the plane
    est = r.surface.height_at(xs, np.full_like(xs, 30.0))
    assert np.abs(est - 0.1 * xs).max() < 0.1


def test_rolling_ground_is_followed_to_the_edges():
    """Two waves (amplitudes 3 and 2.5 m; 10.6 m from the lowest to the highest ground) across
    a 36 m square, rows of 1.2 m bushes: ground to the edge.

    Measured: ground points called ground 0.968 within 2 m of the edges and 1.0 farther in
    (|height| p99 0.69 / 0.22 / 0.08 m at 0-2 / 2-4 / 4+ m from the edge); with the edge
    planes fitted 12-37 m in from the edge (before: cells 8-24 on this 25-cell grid), 0.43 /
    0.49 / 0.84 at 0-2 / 2-4 / 4+ m and up to 4.4 m off.
    """
    rng = np.random.default_rng(4)
    n = 36 * 36 * 20
    xy = rng.uniform(0, 36, (n, 2))
    terrain = 3.0 * np.sin(2 * np.pi * xy[:, 0] / 60.0 + 0.4) + 2.5 * np.cos(2 * np.pi * xy[:, 1] / 45.0)
    bush = (np.mod(xy[:, 0], 3.5) < 1.0) & (rng.uniform(size=n) < 0.7)
    z = terrain + rng.normal(0, 0.02, n)
    z[bush] += 1.2 * rng.uniform(0.6, 1.0, bush.sum())
    r = core.classify_ground(np.column_stack([xy, z]), core.AdaptiveGround())
    g = ~bush
    edge = np.minimum.reduce([xy[:, 0], xy[:, 1], 36 - xy[:, 0], 36 - xy[:, 1]])
    near, inner = g & (edge < 2), g & (edge >= 4)
    assert r.ground[near].mean() >= 0.95 and r.ground[inner].mean() >= 0.999
    assert np.percentile(np.abs(r.height[inner]), 99) < 0.1
    assert not r.ground[bush].any()


def test_numba_and_numpy_give_the_same_result_to_the_last_bit(monkeypatch):
    pytest.importorskip("numba")
    from grove.core._compiled import jit

    xyz, _, _ = scene(seed=1)
    monkeypatch.setattr(jit, "MIN_WORK", 1)
    a = core.classify_ground(xyz, core.AdaptiveGround())
    monkeypatch.setenv("GROVE_NO_JIT", "1")
    b = core.classify_ground(xyz, core.AdaptiveGround())
    assert a.backend == "numba" and b.backend == "numpy"
    assert np.array_equal(a.ground, b.ground)
    assert np.array_equal(a.height, b.height)
    assert np.array_equal(a.surface.heights, b.surface.heights)


def test_height_matches_surface_and_orientation():
    xyz, _, _ = scene(seed=2, slope=0.0)
    xyz[:, 2] += 0.2 * xyz[:, 1]          # rises to the north
    r = ag.classify_ground_adaptive(xyz)
    h = xyz[:, 2] - r.surface.height_at(xyz[:, 0], xyz[:, 1])
    np.testing.assert_allclose(h, r.height, atol=1e-9)
    hs = r.surface.heights
    assert hs[-1].mean() > hs[0].mean() + 10      # row 0 is south
    assert np.isnan(r.surface.height_at(-100.0, 0.0))


def test_float32_heights():
    xyz, _, _ = scene(seed=3)
    a = ag.classify_ground_adaptive(xyz)
    b = ag.classify_ground_adaptive(xyz, height_dtype=np.float32)
    assert b.height.dtype == np.float32
    assert np.array_equal(a.ground, b.ground)
    np.testing.assert_allclose(a.height, b.height, atol=1e-4)


@pytest.mark.parametrize("bad, match", [
    (np.zeros((0, 3)), "empty"),
    (np.zeros((1, 3)), "only 1 point"),
    (np.zeros((5, 2)), "shape"),
    (np.array([["a", "b", "c"]] * 4), "numbers"),
])
def test_bad_arrays(bad, match):
    with pytest.raises(core.InputError, match=match):
        ag.classify_ground_adaptive(bad)


def test_nan_coordinates_one_cell_and_huge_grids():
    xyz, _, _ = scene(n=1000)
    xyz[17, 1] = np.nan
    xyz[40, 2] = np.inf
    with pytest.raises(core.InputError, match="2 points have .* first is point 17"):
        ag.classify_ground_adaptive(xyz)
    with pytest.raises(core.InputError, match="one 1.5 m cell"):
        ag.classify_ground_adaptive(np.array([[0.1, 0.1, 0.0], [0.2, 0.2, 1.0], [0.3, 0.1, 0.5]]))
    with pytest.raises(core.MemoryBudgetError, match="larger cell"):
        ag.classify_ground_adaptive(np.array([[0, 0, 0], [1e6, 1e6, 0], [5, 5, 1.0]], float))


def test_parameters_are_validated():
    with pytest.raises(core.InputError, match="cell size"):
        core.AdaptiveGround(cell=0)
    with pytest.raises(core.InputError, match="quantile"):
        core.AdaptiveGround(quantile=0.7)
    with pytest.raises(core.InputError, match="window"):
        core.AdaptiveGround(window=0.5, cell=1.0)
    with pytest.raises(core.InputError, match="memory budget"):
        core.AdaptiveGround(memory_budget=-1)
    with pytest.raises(core.InputError, match="CSF.*AdaptiveGround"):
        core.classify_ground(np.zeros((10, 3)), {"cell": 1})


def test_progress_and_cancel():
    xyz, _, _ = scene(n=5000)
    seen = []
    ag.classify_ground_adaptive(xyz, progress=seen.append)
    assert seen[0] == 0.0 and seen[-1] == 100.0
    assert all(b >= a for a, b in zip(seen, seen[1:]))
    with pytest.raises(core.CancelledError):
        ag.classify_ground_adaptive(xyz, is_cancelled=lambda: True)


# -- the algorithm -------------------------------------------------------------------------------


@pytest.mark.parametrize("version,fmt", [("1.2", 3), ("1.4", 7)])
def test_algorithm_keeps_every_attribute_and_is_deterministic(tmp_path, run_alg, version, fmt):
    import laspy

    xyz, truth = lasfactory.terrain_cloud(6000, seed=fmt)
    src = lasfactory.write(lasfactory.make_las(xyz, version, fmt), tmp_path / f"in{fmt}.laz")
    before = open(src, "rb").read()
    outs = []
    for k in range(2):
        out = str(tmp_path / f"out{k}.laz")
        res = run_alg("grove:classifyground", {"INPUT": src, "OUTPUT": out,
                                               "OUTPUT_DTM": str(tmp_path / f"dtm{k}.tif")})
        outs.append(open(out, "rb").read())
    assert outs[0] == outs[1]                               # identical bytes
    assert open(src, "rb").read() == before                 # input untouched
    a, b = laspy.read(src), laspy.read(out)
    assert len(b.points) == len(a.points) and b.header.point_format.id == fmt
    for name in a.point_format.dimension_names:
        if name not in ("classification", "HeightAboveGround"):
            np.testing.assert_array_equal(np.asarray(b[name]), np.asarray(a[name]), err_msg=name)
    assert [v.record_id for v in b.header.vlrs if v.record_id != 4] == \
        [v.record_id for v in a.header.vlrs if v.record_id != 4]
    cls = np.asarray(b.classification)
    assert (res["GROUND_COUNT"], res["OFFGROUND_COUNT"]) == ((cls == 2).sum(), (cls == 1).sum())
    assert np.mean((cls == 2) == truth) > 0.97
    hag = np.asarray(b["HeightAboveGround"])
    assert np.all(np.abs(hag[cls == 2]) < 0.5 + 1.25 * 1.0 + 1e-3)     # threshold + slope term
    values, gt, _ = core.io.read_raster(res["OUTPUT_DTM"])
    assert gt[1] == 1.5 and np.isfinite(values).all()


def test_algorithm_refuses_bad_input_and_writes_nothing(tmp_path, run_alg):
    from qgis.core import QgsProcessingException

    empty = lasfactory.write(lasfactory.make_las(np.zeros((0, 3)), "1.4", 6), tmp_path / "empty.laz")
    xyz, _ = lasfactory.terrain_cloud(2000)
    las = lasfactory.make_las(xyz, "1.4", 6)
    las.classification = np.full(len(xyz), 7, np.uint8)
    noise = lasfactory.write(las, tmp_path / "noise.laz")
    out = str(tmp_path / "out.laz")
    for src, match in ((empty, "has no points"), (noise, "noise"), (str(tmp_path / "nope.laz"), "does not exist")):
        with pytest.raises(QgsProcessingException, match=match):
            run_alg("grove:classifyground", {"INPUT": src, "OUTPUT": out})
    with pytest.raises(QgsProcessingException, match="cell size"):
        run_alg("grove:classifyground", {"INPUT": noise, "OUTPUT": out, "CELL_SIZE": 0})
    assert not os.path.exists(out)
    assert not [f for f in os.listdir(tmp_path) if f.startswith(".grove-")]
