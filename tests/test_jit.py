"""The compiled kernels (numba) give the numpy code's results to the last bit.

``grove.core._compiled.jit.kernels()`` returns the numba kernels when numba can be
imported and ``GROVE_NO_JIT`` is not set; every stage that has a kernel
(rasterisation, gap filling, simulation, classification) is run both ways
here and compared with ``np.array_equal`` (not a tolerance).  The numpy
path is the one a QGIS without numba runs.
"""

import os

import numpy as np
import pytest
from grove import core, synthetic
from grove.core._compiled import jit as _jit
from grove.core.ground import clothsim as _clothsim
from grove.core.ground import csf as _csf

pytest.importorskip("numba", reason="numba is not installed: only the numpy path exists")

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "isprs")


def _both(monkeypatch, func):
    """``(numpy result, compiled result)`` of ``func()`` (kernels for any size of work)."""
    monkeypatch.setattr(_jit, "MIN_WORK", 0)
    monkeypatch.setenv("GROVE_NO_JIT", "1")
    assert _jit.kernels() is None
    plain = func()
    monkeypatch.delenv("GROVE_NO_JIT")
    assert _jit.kernels() is not None
    return plain, func()


def test_small_jobs_stay_on_numpy_unless_the_kernels_are_loaded(monkeypatch):
    monkeypatch.setitem(_jit._STATE, "mod", None)
    monkeypatch.setattr(_jit, "MIN_WORK", 1000)
    assert _jit.kernels(999) is None
    assert _jit.kernels(1000) is not None
    assert _jit.kernels(1) is not None          # loaded now: no reason to avoid them


def test_no_thread_safe_layer_means_numpy_with_the_reason(monkeypatch):
    from grove.core._compiled import io as _kernels

    def broken():
        raise ValueError("No threading layer could be loaded.")

    monkeypatch.setattr(_jit, "_STATE", {})
    monkeypatch.setattr(_kernels, "check_threads", broken)
    assert _jit.kernels() is None
    assert "No threading layer" in _jit.status() and _jit.status().startswith("numpy")
    xyz = np.random.default_rng(0).random((3000, 3)) * 50
    assert core.classify_ground(xyz, core.CSF(cloth_resolution=1.0)).ground.any()  # numpy path


def test_parallel_kernels_run_on_a_thread_safe_layer():
    import numba

    _jit.kernels()
    assert numba.threading_layer() in ("tbb", "omp")


def test_status_names_the_path(monkeypatch):
    _jit.kernels()
    assert _jit.status().startswith("numba ") and "compiled kernels" in _jit.status()
    assert core.kernel_status() == _jit.status()
    monkeypatch.setenv("GROVE_NO_JIT", "1")
    assert "GROVE_NO_JIT" in _jit.status()
    assert _jit.kernels() is None


@pytest.mark.parametrize("rigidness", [1, 2, 3])
@pytest.mark.parametrize("two_threads", [False, True, "epochs"])
def test_simulation_is_bitwise_the_pipelines(monkeypatch, rigidness, two_threads):
    """Random terrains with walls (hanging cloth) and flat parts (early stop).

    With ``two_threads`` every grid is split between two threads (one
    iteration apart, with a roll-back at the early stop, the rows chosen
    again every 32 iterations); with ``"epochs"`` every 5 iterations.
    """
    monkeypatch.setattr(_clothsim, "MIN_SPLIT_PARTICLES", 0 if two_threads else 10 ** 12)
    if two_threads == "epochs":
        monkeypatch.setattr(_clothsim, "EPOCH", 5)
    monkeypatch.setattr(_clothsim, "threads", lambda: 2)
    seed = {False: 0, True: 1, "epochs": 3}[two_threads]
    rng = np.random.default_rng(rigidness + 10 * seed)
    lo = _clothsim.MIN_SPLIT_ROWS if two_threads else 3
    for _trial in range(8):           # 8 random terrains x 2 limits x 9 cases = 144 cloths
        ny, nx = int(rng.integers(lo, lo + 60)), int(rng.integers(3, 60))
        hv = rng.normal(0, 1, (ny, nx)).cumsum(0) * 0.3 + (rng.random((ny, nx)) < 0.2) * 5
        args = (hv, float(hv.max()) + 0.05, _csf._NEIGHBOURS, (-0.2 * 0.65 ** 2) * 0.65 ** 2,
                _csf._SINGLE_MOVE[rigidness], _csf._DOUBLE_MOVE[rigidness])
        for iterations in (300, 15):      # early stop (30-90 iterations); the iteration limit
            a, b = _both(monkeypatch, lambda: _clothsim.SequentialCloth(*args).simulate(iterations))
            assert a[2] == b[2]
            assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])


@pytest.mark.parametrize("free_rows", ["first", "last", "middle"])
def test_two_threads_with_the_free_cloth_at_one_edge(monkeypatch, free_rows):
    """Only a band of rows can move: the split row stays inside the grid.

    The two threads' split follows the work, so a cloth free only in its
    last (or first) rows pushes it to the edge; the seam's rows must still
    exist (regression: ``split_row`` could return ``ny``).
    """
    monkeypatch.setattr(_clothsim, "MIN_SPLIT_PARTICLES", 0)
    monkeypatch.setattr(_clothsim, "EPOCH", 3)
    monkeypatch.setattr(_clothsim, "threads", lambda: 2)
    rng = np.random.default_rng(7)
    ny, nx = 26, 9
    hv = np.full((ny, nx), 10.0)            # pinned at the first contact ...
    band = {"first": slice(0, 2), "last": slice(ny - 3, ny), "middle": slice(12, 14)}[free_rows]
    hv[band] = rng.normal(0, 1, hv[band].shape)   # ... except this band, which falls on
    args = (hv, 10.05, _csf._NEIGHBOURS, (-0.2 * 0.65 ** 2) * 0.65 ** 2,
            _csf._SINGLE_MOVE[2], _csf._DOUBLE_MOVE[2])
    a, b = _both(monkeypatch, lambda: _clothsim.SequentialCloth(*args).simulate(60))
    assert a[1][band].any() or a[2] < 60       # the band did move
    assert a[2] == b[2]
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    rows = np.zeros((3, ny), dtype=np.int64)  # per row: free particles, first, last column
    rows[0, band], rows[2, band] = nx, nx - 1   # as at the start: the band all free
    assert 4 <= _jit.kernels().split_row(rows, nx, ny) <= ny - 2


def test_exact_inverse_only_where_the_product_equals_the_quotient():
    _jit.kernels()
    from grove.core._compiled import csf as kern
    rng = np.random.default_rng(3)
    v = np.concatenate([rng.normal(0, 1e3, 2000), [0.0, -0.0, 5e-324, 1e308]])
    for res in (0.5, 1.0, 2.0, 0.25, 4.0, 2.0 ** -20):
        inv = kern._exact_inverse(res)
        assert inv == 1.0 / res
        with np.errstate(over="ignore"):       # 1e308 / 2**-20 is inf both ways
            assert np.array_equal(v * inv, v / res)
    for res in (0.7, 1.5, 3.0, 2.0 ** -1070, 5e-324):
        assert kern._exact_inverse(res) == 0.0       # the kernels divide


def _sample(name):
    path = os.path.join(DATA, f"{name}-utm.laz")
    if not os.path.exists(path):
        pytest.skip(f"{path} is missing")
    return core.read_cloud(path).xyz()


@pytest.mark.parametrize("name,params", [
    ("samp21", core.CSF(cloth_resolution=2.0, rigidness=2)),
    ("samp41", core.CSF(cloth_resolution=1.0, rigidness=1, slope_smoothing=True)),
    ("samp11", core.CSF(cloth_resolution=1.0, rigidness=3)),
    # not a power of two: the kernels divide by the resolution instead of multiplying
    ("samp21", core.CSF(cloth_resolution=0.7, rigidness=2)),
])
def test_classify_ground_is_bitwise_the_numpy_one(monkeypatch, name, params):
    xyz = _sample(name)
    a, b = _both(monkeypatch, lambda: core.classify_ground(xyz, params))
    assert a.iterations_run == b.iterations_run
    assert np.array_equal(a.ground, b.ground)
    assert np.array_equal(a.height, b.height)
    assert np.array_equal(a.cloth.heights, b.cloth.heights)


def test_gap_filling_is_bitwise_the_numpy_one(monkeypatch):
    """Empty rows and columns send nodes to the breadth-first search (samp41 at 0.5 m)."""
    xyz = _sample("samp41")
    res = 0.5
    mn, mx = _csf._bounds(xyz)
    ox, oy, nx, ny = _csf._cloth_geometry(mn, mx, res)
    best = _csf._nearest_points(xyz, ox, oy, res, nx, ny, core.progress.as_monitor(), bounds=(mn, mx))
    near = np.full(nx * ny, np.nan)
    near[best >= 0] = -xyz[best[best >= 0], 2]
    near = near.reshape(ny, nx)
    a, b = _both(monkeypatch, lambda: _csf._fill_heights(near, nx, ny))
    assert a[1].sum() > 50          # the search ran and left its stale marks
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])


def test_orchard_is_bitwise_and_ties_go_to_the_first_point(monkeypatch):
    scene = synthetic.make_orchard(synthetic.OrchardScene(size_x=20, size_y=16, density=400), seed=4)
    xyz = np.concatenate([scene.xyz, scene.xyz[:5000]])     # exact duplicates: ties
    xyz[-5000:, 2] += 0.01
    params = core.CSF(cloth_resolution=0.5, rigidness=2, class_threshold=0.2)
    a, b = _both(monkeypatch, lambda: core.classify_ground(xyz, params))
    assert np.array_equal(a.height, b.height) and np.array_equal(a.ground, b.ground)
    res = params.cloth_resolution
    mn, mx = _csf._bounds(xyz)
    ox, oy, nx, ny = _csf._cloth_geometry(mn, mx, res)
    na, nb = _both(monkeypatch, lambda: _csf._nearest_points(
        xyz, ox, oy, res, nx, ny, core.progress.as_monitor(), bounds=(mn, mx)))
    assert np.array_equal(na, nb)
    assert (nb[nb >= 0] < len(scene.xyz)).all()    # a duplicate never beats its original


def test_compiled_simulation_reports_progress_and_stops_when_cancelled():
    rng = np.random.default_rng(0)
    n = 40000
    xyz = np.column_stack([rng.random(n) * 200, rng.random(n) * 200, rng.normal(0, 0.1, n)])
    roof = (np.abs(xyz[:, 0] - 100) < 30) & (np.abs(xyz[:, 1] - 100) < 30)
    xyz[roof, 2] += 20                  # a building: the cloth hangs for 125 iterations
    params = core.CSF(cloth_resolution=0.5, rigidness=3)
    seen = []
    core.classify_ground(xyz, params, progress=seen.append)
    assert _jit._STATE.get("mod") is not None        # 160k particles: the compiled kernel ran
    sim = [p for p in seen if 17 < p < 85]
    assert len(sim) >= 10 and sim == sorted(sim)      # steps of a few iterations, in order
    seen.clear()
    with pytest.raises(core.CancelledError):
        core.classify_ground(xyz, params, progress=seen.append,
                             is_cancelled=lambda: bool(seen) and seen[-1] > 20)
    assert max(seen) < 25                             # stopped within a few iterations


@pytest.mark.parametrize("ignored", [False, True])
def test_orchard_map_is_bitwise_the_numpy_one(monkeypatch, ignored):
    """Counts, masks and heights of the whole orchard-map chain, both ways."""
    scene = synthetic.make_orchard(synthetic.OrchardScene(size_x=24, size_y=20, density=1500), seed=6)
    origin = scene.xyz.min(axis=0)
    xyz = scene.xyz - origin
    ignore = None
    if ignored:                          # noise points: the compaction-in-place path
        ignore = np.zeros(len(xyz), dtype=bool)
        ignore[::97] = True

    def run():
        return core.orchard_map(xyz.copy(), origin, core.OrchardMapParams(), ignore=ignore,
                                keep_heights=True)

    a, b = _both(monkeypatch, run)
    assert a.map.outside == b.map.outside
    assert int(a.map.n.sum()) == int(a.counted.sum()) > 0.9 * len(xyz) * (0.98 if ignored else 1.0)
    assert np.array_equal(a.map.n, b.map.n) and np.array_equal(a.map.k, b.map.k)
    assert a.map.k.sum() > 0.1 * a.map.n.sum()       # a real orchard: many obstacle points
    for name in ("kept", "ground", "counted"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name
    # noise points outside the adaptive ground's surface have no height (NaN) both ways
    assert np.array_equal(a.height, b.height, equal_nan=True)
    assert (a.below, a.above) == (b.below, b.above)
    assert a.map.prior == b.map.prior
    assert a.low_vegetation == b.low_vegetation


def test_low_vegetation_is_the_numpy_one(monkeypatch):
    """The low-vegetation rule's cells and points both ways: float32 and float64 heights, NaN, outside points."""
    from grove.core import GridSpec
    from grove.core.occupancy.orchard import _low_vegetation

    rng = np.random.default_rng(8)
    g = GridSpec(0.0, 3.0, 0.05, 60, 60)
    n = 20000
    flat = rng.integers(0, g.width * g.height, n).astype(np.int32)
    inside = rng.random(n) > 0.03
    h64 = rng.uniform(0, 0.5, n)
    h64[rng.random(n) < 0.0004] = 1.0                # about half the 17 x 17 windows hold one
    h64[rng.random(n) < 0.01] = np.nan
    h64[:6] = 0.55                                   # exactly the height, and its float32 neighbour
    h64[6:12] = np.nextafter(np.float32(0.55), np.float32(0))
    flat[~inside] = rng.choice([-10 ** 9, 10 ** 9], int((~inside).sum()))   # never read
    for height in (h64, h64.astype(np.float32)):
        a, b = _both(monkeypatch, lambda: _low_vegetation(flat, inside, height, g, 0.55, 0.4))
        assert np.array_equal(a, b) and 0.05 < a.mean() < 0.95 and not a[~inside].any()


def test_obstacle_sides_are_the_numpy_ones(monkeypatch):
    """The side rule both ways (cells, tops, neighbours), points outside the grid left out."""
    from grove.core import GridSpec
    from grove.core.occupancy.orchard import _cell_tops, _obstacle_sides

    rng = np.random.default_rng(7)
    n = 50_000
    flat = rng.integers(0, 400, n).astype(np.int32)
    inside = rng.random(n) > 0.05
    base = rng.random(400)                              # a rough surface, cell by cell
    height = (base[flat] + rng.random(n) * 0.3).astype(np.float32)
    above = (height - rng.random(n) * 0.8).astype(np.float32)
    off = rng.random(n) < np.where(flat % 3 == 0, 0.8, 0.1)      # every third cell an obstacle
    grid = GridSpec(0.0, 1.0, 0.05, 20, 20)
    top = np.full(400, -np.inf, np.float32)
    np.maximum.at(top, flat[inside], height[inside])
    assert np.array_equal(_cell_tops(flat, inside, height, 400), top)     # the numpy path's tops
    a, b = _both(monkeypatch, lambda: _obstacle_sides(flat, inside, height, above, ~off, grid,
                                                       0.1, 0.15, 0.3))
    assert np.array_equal(a, b) and 0 < a.sum() < (~off).sum()
    # a larger grid with empty cells and its edges, int64 cells, and NaN heights
    big = GridSpec(0.0, 2.0, 0.05, 40, 40)
    flat64 = (flat.astype(np.int64) * 7) % 1600
    holes = height.copy()
    holes[::101] = np.nan
    a, b = _both(monkeypatch, lambda: _obstacle_sides(flat64, inside, holes, above, ~off, big,
                                                       0.1, 0.15, 0.3))
    assert np.array_equal(a, b) and a.sum() > 0 and not a[::101].any()
    # the hand-made case of test_occupancy, both ways
    hand = GridSpec(0.0, 0.15, 0.05, 5, 3)
    f = np.array([6, 6, 5, 5, 5, 0, 7, 7, 2, 9, 5])
    h = np.array([1.0, 0.9, 0.4, 0.1, 0.35, 0.95, 0.5, 0.6, 0.3, 0.3, 0.4], np.float32)
    ab = np.array([0.5, 0.4, 0.05, -0.25, 0.15, 0.1, 0.1, 0.3, -0.2, -0.2, 0.05], np.float32)
    g = ~np.array([1, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0], bool)
    ins = np.arange(11) != 10
    a, b = _both(monkeypatch, lambda: _obstacle_sides(f, ins, h, ab, g, hand, 0.1, 0.15, 0.3))
    assert a.tolist() == b.tolist() == [False, False, True, False, False, False, False, False,
                                        True, False, False]


def test_coordinates_are_bitwise_the_numpy_ones(monkeypatch):
    path = os.path.join(DATA, "samp11-utm.laz")
    if not os.path.exists(path):
        pytest.skip(f"{path} is missing")
    pc = core.read_cloud(path)
    for local in (True, False):
        a, b = _both(monkeypatch, lambda: pc.xyz(local=local))
        assert a.dtype == b.dtype == np.float64 and np.array_equal(a, b)


@pytest.mark.parametrize("version,point_format,ext", [("1.2", 3, ".las"), ("1.4", 7, ".laz"),
                                                      ("1.4", 6, ".las")])
def test_map_points_reading_is_the_numpy_one(monkeypatch, tmp_path, version, point_format, ext):
    """Coordinates, classes and withheld flags of every point format family (random bits)."""
    from lasfactory import make_las, terrain_cloud, write

    xyz, _ground = terrain_cloud(n=30000)
    las = make_las(xyz, version=version, point_format=point_format, extra=False, evlr=False)
    rng = np.random.default_rng(point_format)
    las.withheld = rng.random(len(xyz)) < 0.1
    las.classification = rng.integers(0, 32 if point_format < 6 else 256, len(xyz), dtype=np.uint8)
    las.synthetic = rng.random(len(xyz)) < 0.5      # neighbouring bits must not leak in
    path = str(tmp_path / f"cloud{ext}")
    write(las, path)
    a, b = _both(monkeypatch, lambda: core.io.read_points(path, chunk_size=7000))
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert np.array_equal(a[2], b[2]) and np.array_equal(a[3], b[3])
    assert np.array_equal(b[2], np.asarray(las.classification)) and b[3].any() and not b[3].all()
    assert np.array_equal(b[3], np.asarray(las.withheld, dtype=bool))
    # the coordinates of every chunk (LAZ chunks are decoded into three reused buffers)
    hdr = las.header
    for d, name in enumerate("XYZ"):
        want = np.asarray(las.points.array[name]) * hdr.scales[d] + (hdr.offsets[d] - b[1][d])
        assert np.array_equal(b[0][:, d], want), name


def test_bounds_are_numpys(monkeypatch):
    """The one-pass bounds kernel gives numpy's min/max, NaN and infinities included."""
    from grove.core._compiled.blocks import bbox

    rng = np.random.default_rng(4)
    xyz = rng.normal(0, 1000, (2_100_003, 3))
    xyz[123_456, 0] = -np.inf
    xyz[2_000_001, 2] = 1e300
    for nan_at in (None, (17, 1), (2_100_002, 2)):
        if nan_at is not None:
            xyz[nan_at] = np.nan
        a, b = _both(monkeypatch, lambda: bbox(xyz))
        want = (np.min(xyz, axis=0), np.max(xyz, axis=0))
        for got in (a, b):
            np.testing.assert_array_equal(got[0], want[0])
            np.testing.assert_array_equal(got[1], want[1])


def _voxel_clouds():
    """Clouds that stress the voxel filter's order of sums and its ties."""
    rng = np.random.default_rng(12)
    n = 60_000
    clumps = np.repeat(rng.uniform(0, 2, (150, 3)), 400, axis=0) + rng.normal(0, 0.01, (n, 3))
    clumps[::7] = clumps[1::7][: len(clumps[::7])]                   # exact duplicates: ties
    return [
        ("uniform", rng.uniform(0, 20, (n, 3)), 0.1, None),
        ("UTM, mm", np.round(rng.uniform(0, 40, (n, 3)), 3), 0.1, np.array([500000.0, 4.5e6, 30.0])),
        ("clumps of 400 (pairwise sums)", clumps, 0.1, None),
        ("on the boundaries", np.round(rng.uniform(0, 10, (n, 3)), 1), 0.1, None),
        ("quantised, symmetric ties", np.round(rng.uniform(0, 8, (n, 3)) / 0.025) * 0.025, 0.1,
         np.array([1000.3, 2000.7, 0.0])),
        ("one voxel of all points", rng.uniform(0, 1, (n, 3)), 5.0, None),
    ]


@pytest.mark.parametrize("case", range(6))
def test_voxel_filter_is_the_numpy_one(monkeypatch, case):
    """The kept points and the voxel indices are the numpy code's, ties and all."""
    from grove.core.classify import voxel_filter, voxel_indices

    name, xyz, size, origin = _voxel_clouds()[case]
    a, b = _both(monkeypatch, lambda: (voxel_filter(xyz, size, origin=origin),
                                       voxel_indices(xyz, size, origin)))
    assert np.array_equal(a[0], b[0]), name
    assert np.array_equal(a[1], b[1]), name
    assert 0 < len(b[0]) < len(xyz) and np.all(np.diff(b[0]) > 0)


def test_voxel_filter_refuses_non_finite_on_both_paths(monkeypatch):
    from grove.core.classify import voxel_filter
    from grove.core.errors import InputError

    xyz = np.random.default_rng(2).uniform(0, 5, (5000, 3))
    xyz[4321, 1] = np.nan
    for no_jit in ("1", ""):
        monkeypatch.setattr(_jit, "MIN_WORK", 0)
        monkeypatch.setenv("GROVE_NO_JIT", no_jit)
        with pytest.raises(InputError, match="not finite"):
            voxel_filter(xyz, 0.1)


def test_canopy_rasters_are_the_numpy_ones(monkeypatch):
    """The cells of the points and the highest point per cell (quantised as the numpy code
    does), on a grid the points overhang (clipped cells) and with equal heights."""
    from grove.core.io.raster import GridSpec
    from grove.core.trees import chm as _chm

    rng = np.random.default_rng(8)
    n = 200_000
    x = rng.uniform(499_990.0, 500_060.0, n)
    y = rng.uniform(4_499_990.0, 4_500_060.0, n)
    z = np.round(rng.gamma(2.0, 4.0, n) + 120.0, 2)          # cm steps: many equal heights
    x[:50] = 500_000.0 + 0.25 * np.arange(50)                  # on cell edges
    grid = GridSpec(500_000.0, 4_500_050.0, 0.25, 200, 200)
    a, b = _both(monkeypatch, lambda: (_chm._cell_index(x, y, grid), _chm.rasterize_max(x, y, z, grid)))
    assert np.array_equal(a[0], b[0])
    assert np.array_equal(a[1], b[1], equal_nan=True)
    assert b[1].dtype == np.float32
    tall = np.full(grid.width * grid.height, np.nan)
    np.fmax.at(tall, b[0], z)
    empty = np.isnan(tall)
    assert 0 < empty.sum() < 0.15 * empty.size
    assert np.array_equal(np.isnan(b[1].ravel()), empty)
    assert np.allclose(b[1].ravel()[~empty], tall[~empty], atol=1e-3)   # the highest, to 1 mm


@pytest.mark.parametrize("fields,scales", [("all", (0.001, 0.001, 0.01)),
                                           ("coordinates", (0.001, 0.001, 0.01)),
                                           ("coordinates", (0.001, 0.001, 0.001))])
def test_box_reads_are_the_numpy_ones(monkeypatch, tmp_path, fields, scales):
    """A tile's box read from three files (with one of other scales: converted; or all
    alike: one buffer): the same records, byte for byte, in the same order, and the same
    header bounds."""
    from grove.core.tiles import read_box, read_catalog
    from lasfactory import make_las, terrain_cloud

    for k, scale in enumerate(scales):
        xyz, _g = terrain_cloud(n=150_001, seed=k, x0=500_000.0 + 50 * k)
        make_las(xyz, point_format=7, scale=scale, seed=k).write(str(tmp_path / f"f{k}.laz"))
    cat = read_catalog(str(tmp_path))
    box = (500_030.0, 5_400_005.0, 500_120.0, 5_400_047.5)
    a, b = _both(monkeypatch, lambda: read_box(cat.files, box, fields, index_dir=str(tmp_path / "i")))
    raw = [c._las.points.array for c in (a, b)]
    assert raw[0].dtype == raw[1].dtype and 0 < len(raw[0]) < sum(f.point_count for f in cat.files)
    assert raw[0].tobytes() == raw[1].tobytes()
    assert np.array_equal(a._las.header.mins, b._las.header.mins)
    assert np.array_equal(a._las.header.maxs, b._las.header.maxs)
    x = np.asarray(b._las.x)
    assert b._las.header.mins[0] == x.min() and b._las.header.maxs[0] == x.max()
    assert x.min() >= box[0] and x.max() <= box[2]
