"""Unit tests of grove.core's cloth simulation filter (core/_csf.py)."""

import dataclasses
import time
import tracemalloc

import numpy as np
import pytest
from grove import core
from grove.core.ground import csf as _csf


def _ground_and_boxes(n=30_000, size=60.0, seed=0):
    """Gently sloping ground with two 3 m boxes; returns xyz, is_object."""
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0, size, n), rng.uniform(0, size, n)
    z = 0.02 * x + 0.01 * y + rng.normal(0, 0.02, n)
    box = ((np.abs(x - 20) < 4) & (np.abs(y - 30) < 4)) | ((np.abs(x - 45) < 3) & (np.abs(y - 12) < 5))
    z[box] += 3.0
    return np.column_stack([x, y, z]), box


def _slope(n=40_000, size=200.0, seed=0):
    rng = np.random.default_rng(seed)
    x, y = rng.uniform(0, size, n), rng.uniform(0, size, n)
    z = 0.15 * x + 2 * np.sin(y / 15) + rng.normal(0, 0.05, n)
    return np.column_stack([x, y, z])


# -- results ------------------------------------------------------------------------------


def test_ground_and_objects_are_separated():
    xyz, box = _ground_and_boxes()
    r = core.classify_ground(xyz, core.CSF(cloth_resolution=1.0))
    assert r.ground.shape == (len(xyz),) and r.ground.dtype == bool
    assert r.height.shape == (len(xyz),) and r.height.dtype == np.float64
    assert r.ground[~box].mean() > 0.999
    assert not r.ground[box].any()
    assert np.abs(r.height[~box]).max() < 0.2
    assert np.median(r.height[box]) == pytest.approx(3.0, abs=0.1)
    assert 1 <= r.iterations_run < 500


def test_height_is_z_minus_the_interpolated_cloth():
    xyz, _ = _ground_and_boxes(n=5000)
    r = core.classify_ground(xyz, core.CSF(cloth_resolution=1.5))
    np.testing.assert_array_equal(r.height, xyz[:, 2] - r.cloth.height_at(xyz[:, 0], xyz[:, 1]))
    thr = core.CSF().class_threshold
    np.testing.assert_array_equal(r.ground, np.abs(r.height) < thr)


def test_cloth_surface_orientation_and_geometry():
    """Row 0 of the cloth is the minimum y; (x0, y0) is the minimum-x, minimum-y node."""
    rng = np.random.default_rng(1)
    n = 20_000
    x, y = rng.uniform(10, 70, n), rng.uniform(-5, 45, n)
    z = np.where(y > 20, 0.3, 0.0) + rng.normal(0, 0.01, n)   # the north half is 0.3 m higher
    xyz = np.column_stack([x, y, z])
    res = 1.0
    r = core.classify_ground(xyz, core.CSF(cloth_resolution=res, rigidness=3, class_threshold=0.1))
    c = r.cloth
    assert c.resolution == res
    assert c.x0 == xyz[:, 0].min() - 2 * res and c.y0 == xyz[:, 1].min() - 2 * res
    ny = int(np.floor(np.ptp(xyz[:, 1]) / res)) + 4
    nx = int(np.floor(np.ptp(xyz[:, 0]) / res)) + 4
    assert c.heights.shape == c.shape == (ny, nx)
    assert c.heights.dtype == np.float64
    south = c.heights[3:15, 3:-3]
    north = c.heights[-15:-3, 3:-3]
    assert south.mean() == pytest.approx(0.0, abs=0.03)
    assert north.mean() == pytest.approx(0.3, abs=0.03)
    # node (i, j) is at (x0 + i r, y0 + j r)
    j, i = 7, 11
    assert c.height_at(c.x0 + i * res, c.y0 + j * res) == pytest.approx(c.heights[j, i], abs=1e-12)
    assert r.ground.mean() > 0.85          # all but the points the cloth bridges at the step


def test_a_tile_lays_its_cloth_on_the_estates_lattice():
    """``lattice``: the corner moves down onto the estate's nodes and the cloth starts at its height."""
    xyz, _box = _ground_and_boxes(n=20_000)
    res = 1.0
    csf = core.CSF(cloth_resolution=res)
    whole = _csf.simulate_cloth(xyz, csf)
    lo = xyz.min(axis=0)
    tile = xyz[(xyz[:, 0] > 17.3) & (xyz[:, 1] > 9.6)]
    own = _csf.simulate_cloth(tile, csf)
    assert own.x0 == tile[:, 0].min() - 2 * res                   # the official cloth: its own corner
    laid = _csf.simulate_cloth(tile, csf, lattice=lo)
    # on the whole cloud's lattice, less than one cell below the tile's own corner
    for got, mine, base in ((laid.x0, own.x0, whole.x0), (laid.y0, own.y0, whole.y0)):
        assert (got - base) / res == pytest.approx(round((got - base) / res), abs=1e-9)
        assert mine - res < got <= mine
    # shared nodes away from the tile's edge: closer to the whole cloud's cloth than the own cloth
    ny, nx = laid.inverted.shape
    px, py = np.meshgrid(laid.x0 + res * np.arange(8, nx - 8), laid.y0 + res * np.arange(8, ny - 8))
    a = -laid.inverted[8:-8, 8:-8]
    b = whole.surface().height_at(px, py)
    c = own.surface().height_at(px, py)
    # measured: mean 4e-5 m, max 0.008 m on the lattice; mean 0.024 m, max 0.11 m off it
    assert np.abs(a - b).mean() < 1e-3 and np.abs(a - b).max() < 0.02
    assert np.abs(c - b).mean() > 0.01
    # a start far below (a gross outlier in the estate's header) is not taken: x, y only
    deep = _csf.simulate_cloth(tile, csf, lattice=(lo[0], lo[1], tile[:, 2].min() - 500))
    flat = _csf.simulate_cloth(tile, csf, lattice=lo[:2])
    np.testing.assert_array_equal(deep.inverted, flat.inverted)
    with pytest.raises(core.InputError, match="lattice must be finite"):
        _csf.simulate_cloth(tile, csf, lattice=(np.nan, 0.0))


def test_height_at_is_bilinear_and_nan_outside():
    ny, nx, res = 5, 7, 0.5
    jj, ii = np.mgrid[0:ny, 0:nx]
    heights = 1.0 + 2.0 * ii * res + 3.0 * jj * res          # a plane: bilinear is exact
    c = core.ClothSurface(x0=10.0, y0=-2.0, resolution=res, heights=heights)
    rng = np.random.default_rng(0)
    x = rng.uniform(10.0, 10.0 + (nx - 1) * res, 500)
    y = rng.uniform(-2.0, -2.0 + (ny - 1) * res, 500)
    np.testing.assert_allclose(c.height_at(x, y), 1 + 2 * (x - 10) + 3 * (y + 2), atol=1e-12)
    # at the nodes, including the far edges
    np.testing.assert_allclose(c.height_at(10 + ii * res, -2 + jj * res), heights, atol=1e-12)
    # a saddle cell: the value in the middle is the mean of the four corners
    h = np.array([[0.0, 1.0], [2.0, 7.0]])
    s = core.ClothSurface(0.0, 0.0, 1.0, h)
    assert s.height_at(0.5, 0.5) == pytest.approx(2.5)
    assert s.height_at(0.25, 0.0) == pytest.approx(0.25)
    assert s.height_at(0.0, 0.75) == pytest.approx(1.5)
    out = c.height_at([9.99, 10.0 + nx * res, 11.0, np.nan], [-1.0, -1.0, 5.0, -1.0])
    assert np.isnan(out).all()
    assert np.ndim(c.height_at(10.2, -1.9)) == 0


# -- parameters -------------------------------------------------------------------------------


def test_default_parameters_and_scenes():
    p = core.CSF()
    assert (p.cloth_resolution, p.rigidness, p.time_step, p.class_threshold, p.iterations,
            p.slope_smoothing, p.memory_budget) == (2.0, 2, 0.65, 0.5, 500, False, 4 * 1024 ** 3)
    assert [core.CSF.from_scene(s).rigidness for s in (0, 1, 2)] == [1, 2, 3]
    q = core.CSF.from_scene(0, cloth_resolution=0.5, slope_smoothing=True)
    assert (q.rigidness, q.cloth_resolution, q.slope_smoothing) == (1, 0.5, True)
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.rigidness = 3


@pytest.mark.parametrize("kw, words", [
    (dict(cloth_resolution=0), "cloth resolution"),
    (dict(cloth_resolution=-1.0), "cloth resolution"),
    (dict(cloth_resolution=float("nan")), "cloth resolution"),
    (dict(cloth_resolution="fine"), "not a number"),
    (dict(rigidness=0), "rigidness"),
    (dict(rigidness=4), "rigidness"),
    (dict(rigidness=2.5), "whole number"),
    (dict(rigidness=True), "whole number"),
    (dict(time_step=0.0), "time step"),
    (dict(time_step=-0.65), "time step"),
    (dict(class_threshold=0.0), "threshold"),
    (dict(class_threshold=-0.5), "threshold"),
    (dict(iterations=0), "iterations"),
    (dict(iterations=10.5), "whole number"),
    (dict(memory_budget=0), "memory budget"),
    (dict(slope_smoothing="yes"), "slope_smoothing"),
])
def test_bad_parameters_raise_input_error(kw, words):
    with pytest.raises(core.InputError, match=words):
        core.CSF(**kw)


def test_bad_scenes():
    with pytest.raises(core.InputError, match="steep slope"):
        core.CSF.from_scene(3)
    with pytest.raises(core.InputError, match="either a scene or a rigidness"):
        core.CSF.from_scene(1, rigidness=2)


# -- inputs -----------------------------------------------------------------------------------------


@pytest.mark.parametrize("xyz, words", [
    (np.empty((0, 3)), "empty"),
    (np.array([[0.0, 0.0, 0.0]]), "only 1 point"),
    (np.array([[0.0, 0.0, 0.0], [1.0, 1.0, 0.0]]), "at least 3 points"),
    (np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [np.nan, 1.0, 0.0], [3.0, 1.0, 0.0]]), "not a finite"),
    (np.array([[0.0, 0.0, 0.0], [1.0, 2.0, np.inf], [2.0, 1.0, 0.0]]), "point 1"),
    (np.array([[5.0, 7.0, 0.0], [5.0, 7.0, 1.0], [5.0, 7.0, 2.0], [5.0, 7.0, 3.0]]), "vertical line"),
    (np.zeros((10, 2)), "shape"),
    (np.array([["a", "b", "c"]] * 4), "numbers"),
])
def test_bad_inputs_raise_input_error(xyz, words):
    with pytest.raises(core.InputError, match=words):
        core.classify_ground(xyz)


def test_wrong_parameter_object():
    with pytest.raises(core.InputError, match="must be CSF"):
        core.classify_ground(np.random.default_rng(0).random((10, 3)), {"cloth_resolution": 1})


def test_input_is_not_modified_and_float32_is_accepted():
    xyz, _ = _ground_and_boxes(n=3000)
    before = xyz.copy()
    r64 = core.classify_ground(xyz, core.CSF(cloth_resolution=2.0))
    np.testing.assert_array_equal(xyz, before)
    r32 = core.classify_ground(xyz.astype(np.float32), core.CSF(cloth_resolution=2.0))
    assert r32.ground.shape == r64.ground.shape
    assert np.mean(r32.ground == r64.ground) > 0.99


def test_a_line_of_points_in_x_works():
    """Zero extent in one axis only is fine: the cloth is then 4 particles wide."""
    x = np.linspace(0, 50, 2000)
    xyz = np.column_stack([x, np.zeros_like(x), 0.01 * x])
    r = core.classify_ground(xyz, core.CSF(cloth_resolution=1.0))
    assert r.cloth.heights.shape == (4, 54)
    assert r.ground.all()


# -- memory -----------------------------------------------------------------------------------------------


def test_huge_cloth_is_refused_before_allocating():
    xyz = np.array([[0.0, 0.0, 0.0], [20_000.0, 20_000.0, 5.0], [10_000.0, 3_000.0, 1.0]])
    est = core.ground.estimate_cloth_memory(xyz.min(0), xyz.max(0), 0.01)
    assert est > 4e12 * 100          # 4e12 particles, hundreds of bytes each
    tracemalloc.start()
    t0 = time.perf_counter()
    with pytest.raises(core.MemoryBudgetError) as info:
        core.classify_ground(xyz, core.CSF(cloth_resolution=0.01))
    elapsed = time.perf_counter() - t0
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert elapsed < 1.0 and peak < 10 * 1024 ** 2
    msg = str(info.value)
    assert "4,000,0" in msg and "particles" in msg and "GiB" in msg        # 4,000,0xx,... particles
    assert "larger cloth resolution" in msg and "tiles" in msg
    assert isinstance(info.value, MemoryError)


def test_memory_estimate_and_budget():
    mn, mx = (0.0, 0.0, 0.0), (100.0, 50.0, 3.0)
    est = core.ground.estimate_cloth_memory(mn, mx, 1.0)
    assert est == (100 + 4) * (50 + 4) * core.ground.csf.BYTES_PER_PARTICLE + _csf._FIXED_OVERHEAD
    assert core.ground.estimate_cloth_memory(mn, mx, 0.5) > est
    xyz, _ = _ground_and_boxes(n=2000)
    with pytest.raises(core.MemoryBudgetError, match="more than the memory budget"):
        core.classify_ground(xyz, core.CSF(cloth_resolution=0.05, memory_budget=64 * 1024 ** 2))
    with pytest.raises(core.InputError):
        core.ground.estimate_cloth_memory(mn, mx, 0)


def test_the_estimate_covers_the_measured_peak(monkeypatch):
    """Peak traced memory of a run (minus the 9 bytes/point outputs) is within the estimate.

    Measured on the numpy path, the larger one (the compiled kernels keep no
    stage layout, coefficient tables or checkpoints).
    """
    monkeypatch.setenv("GROVE_NO_JIT", "1")
    rng = np.random.default_rng(3)
    n = 20_000
    xyz = np.column_stack([rng.uniform(0, 300, n), rng.uniform(0, 200, n), rng.normal(0, 0.1, n)])
    res = 0.5
    tracemalloc.start()
    core.classify_ground(xyz, core.CSF(cloth_resolution=res, iterations=5))
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    est = core.ground.estimate_cloth_memory(xyz.min(0), xyz.max(0), res)
    particles = (est - _csf._FIXED_OVERHEAD) / core.ground.csf.BYTES_PER_PARTICLE
    assert particles > 200_000
    assert peak - 9 * n < est
    assert peak > 0.4 * (est - _csf._FIXED_OVERHEAD)   # the estimate is not wildly high


# -- progress, cancellation, determinism ------------------------------------------------------------


def test_progress_is_monotonic_and_complete():
    xyz, _ = _ground_and_boxes(n=5000)
    seen = []
    core.classify_ground(xyz, core.CSF(cloth_resolution=1.0), progress=seen.append)
    assert seen and seen[-1] == 100.0
    assert all(b >= a for a, b in zip(seen, seen[1:]))


def test_cancel_during_the_simulation_stops_quickly():
    xyz = _slope()
    progress = []
    state = {"calls": 0, "since": None}

    def is_cancelled():
        # start cancelling 2 polls into the simulation (which starts at 17 %; the numpy
        # pipeline polls every few stages, the compiled kernel every ~2M particle updates)
        if progress and progress[-1] > 17.5:
            state["calls"] += 1
            if state["calls"] >= 2 and state["since"] is None:
                state["since"] = time.perf_counter()
        return state["since"] is not None

    with pytest.raises(core.CancelledError):
        core.classify_ground(xyz, core.CSF(cloth_resolution=0.5, rigidness=3),
                             progress=progress.append, is_cancelled=is_cancelled)
    latency = time.perf_counter() - state["since"]
    assert latency < 1.0
    assert progress[-1] < 85.0            # stopped inside the simulation


@pytest.mark.parametrize("after", [0, 1, 3])
def test_cancel_after_n_calls(after):
    xyz, _ = _ground_and_boxes(n=400_000, size=200.0)
    calls = {"n": 0, "since": None}

    def is_cancelled():
        calls["n"] += 1
        if calls["n"] > after and calls["since"] is None:
            calls["since"] = time.perf_counter()
        return calls["since"] is not None

    with pytest.raises(core.CancelledError):
        core.classify_ground(xyz, core.CSF(cloth_resolution=1.0), is_cancelled=is_cancelled)
    assert time.perf_counter() - calls["since"] < 1.0


def test_two_runs_are_identical_and_independent_of_threads(monkeypatch):
    xyz = _slope(n=60_000)
    p = core.CSF(cloth_resolution=1.0, rigidness=1, slope_smoothing=True)
    a = core.classify_ground(xyz, p)
    b = core.classify_ground(xyz, p)
    monkeypatch.setattr(_csf, "_threads", lambda: 1)
    monkeypatch.setattr(_csf, "_CHUNK", 1 << 12)
    c = core.classify_ground(xyz, p)
    for r in (b, c):
        np.testing.assert_array_equal(a.ground, r.ground)
        np.testing.assert_array_equal(a.height, r.height)
        np.testing.assert_array_equal(a.cloth.heights, r.cloth.heights)
        assert a.iterations_run == r.iterations_run


def test_iterations_limit():
    xyz = _slope(n=5000)
    r = core.classify_ground(xyz, core.CSF(iterations=1))
    assert r.iterations_run == 1


def test_slope_smoothing_pins_the_cloth_on_slopes():
    xyz = _slope()
    plain = core.classify_ground(xyz, core.CSF(cloth_resolution=2.0, rigidness=3))
    smooth = core.classify_ground(xyz, core.CSF(cloth_resolution=2.0, rigidness=3,
                                                slope_smoothing=True))
    assert plain.ground.mean() < 0.5                # the stiff cloth hangs above the slope
    assert smooth.ground.mean() > 0.95              # smoothing lays it on the terrain
    assert smooth.iterations_run == plain.iterations_run


# -- the library's details --------------------------------------------------------------------------


def test_nearest_point_ties_go_to_the_first_point():
    # the minimum is (0, 0), so with 1 m cloth node (2, 2) is at (0, 0)
    corners = [[0.0, 3.0, 0.0], [3.0, 0.0, 0.0]]
    a, b, centre = [0.25, 0.0, 1.0], [0.0, 0.25, 2.0], [0.0, 0.0, 5.0]
    for pts, winner in (([a, b], 2), ([b, a], 2), ([a, b, centre], 4)):
        xyz = np.array(corners + pts)
        ox, oy, nx, ny = _csf._cloth_geometry(xyz.min(0), xyz.max(0), 1.0)
        assert (ox, oy) == (-2.0, -2.0)
        best = _csf._nearest_points(xyz, ox, oy, 1.0, nx, ny, core.Monitor())
        assert best[2 * nx + 2] == winner


def test_gap_filling_follows_the_library():
    """Row +x, row -x, column -y, column +y, then the neighbour search."""
    nan = np.nan
    nearest = np.array([[nan, nan, nan, nan, nan],
                        [nan, nan, 2.0, nan, 3.0],
                        [nan, nan, nan, nan, nan],
                        [nan, 5.0, nan, nan, nan]])
    hv, visited = _csf._fill_heights(nearest, 5, 4)
    expected = np.array([[2.0, 5.0, 2.0, 2.0, 3.0],     # row 0: column +y; (0,0), (0,3) searched
                         [2.0, 2.0, 2.0, 3.0, 3.0],     # row towards +x
                         [5.0, 5.0, 2.0, 2.0, 3.0],     # column -y, +y; (2,0), (2,3) searched
                         [5.0, 5.0, 5.0, 5.0, 5.0]])    # row +x, then -x
    np.testing.assert_array_equal(hv, expected)
    # the searching node stays marked, unless a later search queues it again
    assert set(zip(*np.nonzero(visited))) == {(2, 0), (2, 3)}
