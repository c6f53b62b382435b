"""The planting lattice (``grove.core.trees.lattice``): known grids, and none in a random stand."""

import math

import numpy as np
import pytest
from grove import core
from grove.core.trees.lattice import planting_lattice

CELL = 0.5


def _crowns(points, size, rng, radius=3.0):
    """Domed crowns (heights 8-12 m) at ``points`` (m) on a ``size`` m square, 0.5 m cells."""
    n = int(size / CELL)
    c = (np.arange(n) + 0.5) * CELL
    xx, yy = np.meshgrid(c, size - c)                   # row 0 is north
    chm = np.zeros((n, n))
    for x, y in points:
        d2 = (xx - x) ** 2 + (yy - y) ** 2
        chm = np.maximum(chm, rng.uniform(8, 12) * np.exp(-d2 / (2 * (radius / 2) ** 2)))
    return chm


def _grid_points(a, b, angle_deg, size, rng, jitter=0.3, shear=0.0):
    """A lattice with vectors ``(a, 0)`` and ``(shear, b)`` rotated by ``angle_deg``."""
    t = math.radians(angle_deg)
    R = np.array([[math.cos(t), -math.sin(t)], [math.sin(t), math.cos(t)]])
    k = int(2 * size / min(a, b)) + 2
    i, j = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1))
    p = np.column_stack([i.ravel() * a + j.ravel() * shear, j.ravel() * b]) @ R.T + size / 2
    p += rng.normal(0, jitter, p.shape)
    return p[(p[:, 0] > 1) & (p[:, 0] < size - 1) & (p[:, 1] > 1) & (p[:, 1] < size - 1)]


@pytest.mark.parametrize("a, b, shear, angle", [
    (8.5, 8.5 * math.sqrt(3) / 2, 4.25, 17.0),      # triangular, 8.5 m, rotated
    (7.0, 7.0, 0.0, 0.0),                            # square, 7 m
    (6.0, 9.0, 0.0, 35.0),                           # rows 9 m apart, 6 m along the row
])
def test_known_grids(a, b, shear, angle):
    rng = np.random.default_rng(3)
    size = 100.0
    chm = _crowns(_grid_points(a, b, angle, size, rng, shear=shear), size, rng)
    lat = planting_lattice([chm], CELL, 0.9 * math.sqrt(a * b), 3.5)
    assert lat is not None
    assert lat.spacing == pytest.approx(math.sqrt(a * b), rel=0.03)      # area per position
    d = sorted(lat.distances)
    assert d[0] == pytest.approx(min(a, math.hypot(shear, b)), abs=0.5)


def test_jittered_grid_and_hedgerows():
    rng = np.random.default_rng(11)
    tri = math.sqrt(8.5 * 8.5 * math.sqrt(3) / 2)
    pts = _grid_points(8.5, 8.5 * math.sqrt(3) / 2, 25.0, 100.0, rng, jitter=1.0, shear=4.25)
    lat = planting_lattice([_crowns(pts, 100.0, rng)], CELL, 7.0)       # planted 1 m off, sd
    assert lat.spacing == pytest.approx(tri, rel=0.04)
    # rows 8 m apart, trees 4 m apart in the row (crowns 4 m across)
    chm = _crowns(_grid_points(4.0, 8.0, 0.0, 100.0, rng), 100.0, rng, radius=2.0)
    lat = planting_lattice([chm], CELL, 4.0)
    assert lat.spacing == pytest.approx(math.sqrt(4.0 * 8.0), rel=0.03)
    assert sorted(lat.distances) == pytest.approx([4.0, 8.0], abs=0.3)
    # the row distance beyond the search range (2 first spacings): no grid, not a wrong one
    assert planting_lattice([chm], CELL, 3.0) is None
    # a hedgerow (trees 2.5 m apart, crowns merged along the row) and plain stripes are
    # ridges of the autocorrelation, not planting positions: no grid
    hedge = _crowns(_grid_points(2.5, 8.0, 0.0, 100.0, rng), 100.0, rng, radius=2.0)
    assert planting_lattice([hedge], CELL, 4.0) is None
    y = (np.arange(200) + 0.5) * CELL
    stripes = np.tile((8 + 2 * np.cos(2 * np.pi * y / 8.0))[:, None], (1, 200))
    stripes = stripes + rng.normal(0, 0.1, stripes.shape)
    assert all(planting_lattice([stripes], CELL, s0) is None for s0 in (4.0, 5.0, 6.0, 8.0))


def test_tiles_add_up_to_the_whole():
    rng = np.random.default_rng(4)
    chm = _crowns(_grid_points(7.0, 7.0, 0.0, 120.0, rng), 120.0, rng)
    whole = planting_lattice([chm], CELL, 6.5)
    parts = planting_lattice([chm[:120, :120], chm[120:, 120:], chm[:120, 120:]], CELL, 6.5)
    assert whole.spacing == pytest.approx(7.0, rel=0.03)
    assert parts.spacing == pytest.approx(7.0, rel=0.03)


def test_random_stand_has_no_lattice():
    rng = np.random.default_rng(5)
    size = 100.0
    pts = rng.uniform(1, size - 1, (int(size * size / 49), 2))     # as many trees as a 7 m grid
    chm = _crowns(pts, size, rng)
    assert planting_lattice([chm], CELL, 6.5) is None
    assert planting_lattice([np.zeros((40, 40))], CELL, 6.5) is None   # no canopy
    assert planting_lattice([chm], CELL, float("nan")) is None
    assert planting_lattice([np.full((50, 50), np.nan)], CELL, 6.5) is None   # all nodata
    assert planting_lattice([chm[:20, :20]], CELL, 6.5) is None             # smaller than a window
    assert planting_lattice([chm], CELL, 1e4) is None                       # a spacing off the map


def test_crown_scale_uses_the_grid_of_young_palms():
    # small crowns (2.4 m across) on an 8.5 m triangular grid: the count of maxima on the
    # canopy area says 1.5 m, the neighbour-distance floor 7.2 m; the grid says 7.9 m (the
    # area per position)
    rng = np.random.default_rng(6)
    size = 100.0
    pts = _grid_points(8.5, 8.5 * math.sqrt(3) / 2, 0.0, size, rng, shear=4.25)
    chm = _crowns(pts, size, rng, radius=1.2)
    g = core.GridSpec(0.0, size, CELL, chm.shape[1], chm.shape[0])
    with_grid = core.trees.pouring.estimate_crown_scale(chm, g, 3.5)
    without = core.trees.pouring.estimate_crown_scale(chm, g, 3.5, lattice=False)
    assert with_grid.lattice_spacing == pytest.approx(8.5 * math.sqrt(math.sqrt(3) / 2), rel=0.03)
    assert with_grid.first_spacing < 0.25 * with_grid.spacing
    assert without.spacing < 0.95 * with_grid.spacing
    assert with_grid.spacing == pytest.approx(with_grid.lattice_spacing)
    assert math.isnan(without.lattice_spacing)


def test_pouringtrees_reports_the_grid(tmp_path, run_alg, info_log):
    rng = np.random.default_rng(8)
    size = 80.0
    chm = _crowns(_grid_points(8.0, 8.0, 10.0, size, rng), size, rng, radius=3.5).astype(np.float32)
    g = core.GridSpec(500000.0, 5400000.0 + size, CELL, chm.shape[1], chm.shape[0])
    src = core.io.write_height_raster(str(tmp_path / "grid.tif"), chm, g, "EPSG:32632")
    log = info_log
    res = run_alg("grove:pouringtrees", {"INPUT": src, "SMOOTHING_SIZE": 0, "TOP_WINDOW": 0.25,
                                         "OUTPUT_TREES": str(tmp_path / "t.gpkg")}, feedback=log)
    grid = [line for line in log.lines if "planting grid" in line]
    assert len(grid) == 1, log.lines
    area = float(grid[0].split(": ")[1].split(" m²")[0])
    assert area == pytest.approx(64.0, rel=0.06)              # 8 m x 8 m per tree
    assert res["TREE_COUNT"] >= 0.9 * (size / 8.0) ** 2
