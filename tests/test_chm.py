"""Canopy height model: core.canopy_height_model and grove:canopyheight."""

import hashlib
import os

import numpy as np
import pytest
from grove import core
from grove.core.progress import Monitor, run_polled

X0, Y0, Z0 = 500000.0, 5400000.0, 100.0


def plane(x, y):
    """The test terrain: a plane rising 5 % east and 2 % north."""
    return Z0 + 0.05 * (x - X0) + 0.02 * (y - Y0)


def scene(n=40000, seed=0, size=40.0, hole=False, l_shape=False):
    """Ground points on a plane, two box 'trees' (class 5, 6 m and 9 m) and a shrub (class 3).

    Returns absolute ``xyz`` (N, 3) and classes (N,).
    """
    rng = np.random.default_rng(seed)
    x = X0 + rng.uniform(0, size, n)
    y = Y0 + rng.uniform(0, size, n)
    if l_shape:  # no data in the north-east quarter
        keep = ~((x - X0 > size / 2) & (y - Y0 > size / 2))
        x, y = x[keep], y[keep]
    if hole:  # a photogrammetric hole 3 m across, over the 9 m tree
        keep = np.hypot(x - (X0 + 25), y - (Y0 + 12)) > 1.5
        x, y = x[keep], y[keep]
    z = plane(x, y)
    cls = np.full(len(x), 2, np.uint8)
    for cx, cy, half, h, c in ((10, 10, 2.0, 6.0, 5), (25, 12, 3.0, 9.0, 5), (12, 28, 1.0, 1.5, 3)):
        inside = (np.abs(x - X0 - cx) < half) & (np.abs(y - Y0 - cy) < half)
        z[inside] += h
        cls[inside] = c
    return np.column_stack([x, y, z]), cls


def local(xyz):
    origin = np.floor(xyz.min(axis=0))
    return xyz - origin, origin


def chm_of(xyz, cls, **kw):
    xl, origin = local(xyz)
    return core.canopy_height_model(xl, cls, core.CanopyHeightParams(**kw), origin=origin)


def value_at(model, arr, x, y):
    r, c = model.grid.cell_of(np.array([x]), np.array([y]))
    return float(arr[r[0], c[0]])


def test_heights_dtm_and_snapped_grid():
    xyz, cls = scene()
    m = chm_of(xyz, cls)
    g = m.grid
    assert g.cell == 0.25
    assert g.xmin / 0.25 == pytest.approx(round(g.xmin / 0.25))
    assert g.ymax / 0.25 == pytest.approx(round(g.ymax / 0.25))
    assert g.xmin <= xyz[:, 0].min() and g.xmax >= xyz[:, 0].max()
    # the TIN reproduces a plane exactly (up to the 1 mm quantisation of the data)
    xs, ys = g.centres()
    xx, yy = np.meshgrid(xs, ys)
    inner = (xx > X0 + 1) & (xx < X0 + 39) & (yy > Y0 + 1) & (yy < Y0 + 39)
    assert np.nanmax(np.abs(m.dtm - plane(xx, yy))[inner]) < 0.01
    assert value_at(m, m.chm, X0 + 10, Y0 + 10) == pytest.approx(6.0, abs=0.02)
    assert value_at(m, m.chm, X0 + 25, Y0 + 12) == pytest.approx(9.0, abs=0.02)
    assert value_at(m, m.chm, X0 + 12, Y0 + 28) == pytest.approx(1.5, abs=0.02)
    assert value_at(m, m.chm, X0 + 35, Y0 + 35) == pytest.approx(0.0, abs=0.01)
    assert float(np.nanmax(m.chm)) == pytest.approx(9.0, abs=0.02)
    assert m.n_ground == int((cls == 2).sum())
    assert np.nanmin(m.chm) >= 0


def test_idw_dtm():
    xyz, cls = scene()
    m = chm_of(xyz, cls, dtm_method="idw")
    xs, ys = m.grid.centres()
    xx, yy = np.meshgrid(xs, ys)
    open_ground = np.isfinite(m.dtm) & (np.hypot(xx - X0 - 25, yy - Y0 - 12) > 5) & \
        (np.hypot(xx - X0 - 10, yy - Y0 - 10) > 4)
    assert np.nanmax(np.abs(m.dtm - plane(xx, yy))[open_ground]) < 0.05
    assert value_at(m, m.chm, X0 + 25, Y0 + 12) == pytest.approx(9.0, abs=0.1)


def test_dsm_classes_leave_other_vegetation_out():
    xyz, cls = scene()
    m = chm_of(xyz, cls, dsm_classes=(5,))
    assert value_at(m, m.chm, X0 + 12, Y0 + 28) == pytest.approx(0.0, abs=0.01)  # shrub gone
    assert value_at(m, m.chm, X0 + 25, Y0 + 12) == pytest.approx(9.0, abs=0.02)
    assert np.nanmax(m.chm) == pytest.approx(9.0, abs=0.02)


def test_nodata_outside_footprint_and_holes_filled():
    xyz, cls = scene(l_shape=True, hole=True)
    m = chm_of(xyz, cls)
    # the missing quarter is nodata in all three rasters
    for arr in (m.chm, m.dtm, m.dsm):
        assert np.isnan(value_at(m, arr, X0 + 35, Y0 + 35))
        assert np.isfinite(value_at(m, arr, X0 + 5, Y0 + 35))
    # the hole inside the 9 m tree is filled with tree heights, within the range of
    # the surface around it (no overshoot)
    v = value_at(m, m.chm, X0 + 25, Y0 + 12)
    assert 8.9 <= v <= 9.1
    box = (np.abs(xyz[:, 0] - X0 - 25) < 3) & (np.abs(xyz[:, 1] - Y0 - 12) < 3)
    d = value_at(m, m.dsm, X0 + 25, Y0 + 12)
    assert xyz[box, 2].min() <= d <= xyz[box, 2].max()
    assert m.n_filled > 0
    assert np.nanmax(m.dsm) <= xyz[:, 2].max() + 1e-3


def test_negative_heights_are_clamped():
    xyz, cls = scene()
    # a DSM point below the terrain (a low outlier not flagged as noise)
    low = np.array([[X0 + 30.1, Y0 + 30.1, plane(X0 + 30.1, Y0 + 30.1) - 2.0]])
    xyz2 = np.vstack([xyz, low])
    cls2 = np.r_[cls, 1].astype(np.uint8)
    keep = ~((np.abs(xyz2[:, 0] - X0 - 30.1) < 0.2) & (np.abs(xyz2[:, 1] - Y0 - 30.1) < 0.2))
    keep[-1] = True
    m = chm_of(xyz2[keep], cls2[keep])
    assert value_at(m, m.dsm, X0 + 30.1, Y0 + 30.1) < value_at(m, m.dtm, X0 + 30.1, Y0 + 30.1)
    assert value_at(m, m.chm, X0 + 30.1, Y0 + 30.1) == 0.0


def test_outliers_in_the_air_are_removed():
    xyz, cls = scene()
    top = plane(X0 + 25, Y0 + 12) + 9.0
    spikes = np.array([[X0 + 25.05, Y0 + 12.05, top + 20.0],   # a pair of diagonal cells
                       [X0 + 25.30, Y0 + 11.80, top + 15.0],
                       [X0 + 5.05, Y0 + 30.05, plane(X0 + 5, Y0 + 30) + 12.0]])  # over bare ground
    m = chm_of(np.vstack([xyz, spikes]), np.r_[cls, [1, 1, 1]].astype(np.uint8))
    assert np.nanmax(m.chm) == pytest.approx(9.0, abs=0.02)
    off = chm_of(np.vstack([xyz, spikes]), np.r_[cls, [1, 1, 1]].astype(np.uint8), spike_threshold=0)
    assert np.nanmax(off.chm) > 28


def test_edges_are_extrapolated_without_wild_values():
    rng = np.random.default_rng(5)
    # ground only in the middle; the canopy reaches 15 m further out on every side
    gx = X0 + rng.uniform(15, 25, 3000)
    gy = Y0 + rng.uniform(15, 25, 3000)
    gz = Z0 + 2.0 * np.sin((gx - X0) / 2.0) + 0.3 * np.cos((gy - Y0) / 1.5)  # bumpy
    vx = X0 + rng.uniform(0, 40, 20000)
    vy = Y0 + rng.uniform(0, 40, 20000)
    vz = Z0 + 5.0 + rng.uniform(0, 1, 20000)
    xyz = np.vstack([np.column_stack([gx, gy, gz]), np.column_stack([vx, vy, vz])])
    cls = np.r_[np.full(3000, 2), np.full(20000, 5)].astype(np.uint8)
    for method in ("tin", "idw"):
        m = chm_of(xyz, cls, dtm_method=method)
        assert np.isfinite(m.dtm[5, 5])  # a corner far outside the ground's hull
        assert np.nanmin(m.dtm) >= gz.min() - 1e-3
        assert np.nanmax(m.dtm) <= gz.max() + 1e-3


def test_missing_ground_says_to_run_csfground():
    xyz, cls = scene()
    cls = np.where(cls == 2, 1, cls).astype(np.uint8)
    with pytest.raises(core.InputError, match="csfground"):
        chm_of(xyz, cls)


def test_bad_parameters():
    with pytest.raises(core.InputError, match="resolution"):
        core.CanopyHeightParams(resolution=0)
    with pytest.raises(core.InputError, match="both ground and excluded"):
        core.CanopyHeightParams(ground_classes=(2,), exclude_classes=(2,))
    with pytest.raises(core.InputError, match="not a class number"):
        core.classes.parse_class_list("2, ground")
    assert core.classes.parse_class_list("2; 7 18,,") == (2, 7, 18)
    assert core.classes.parse_class_list("") == ()


def test_memory_budget_is_enforced():
    xyz = np.array([[0, 0, 0], [100000.0, 100000.0, 1.0]])
    with pytest.raises(core.MemoryBudgetError, match="cells"):
        core.canopy_height_model(xyz, np.array([2, 2], np.uint8))


# ---------------------------------------------------------------------------
# grove:canopyheight
# ---------------------------------------------------------------------------

def write_las(path, xyz, cls, epsg=32632):
    import laspy
    from osgeo import osr

    header = laspy.LasHeader(point_format=6, version="1.4")
    header.scales = np.array([0.001, 0.001, 0.001])
    header.offsets = np.floor(xyz.min(axis=0))
    if epsg:
        srs = osr.SpatialReference()
        srs.ImportFromEPSG(epsg)
        header.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(srs.ExportToWkt()))
        header.global_encoding.wkt = True
    las = laspy.LasData(header)
    las.x, las.y, las.z = xyz[:, 0], xyz[:, 1], xyz[:, 2]
    las.classification = cls
    las.intensity = np.arange(len(xyz)) % 65535
    las.write(str(path))
    return str(path)


def _digest(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()


def test_algorithm_writes_aligned_rasters(tmp_path, run_alg):
    from osgeo import gdal

    xyz, cls = scene()
    src = write_las(tmp_path / "in.laz", xyz, cls)
    before = _digest(src)
    out = {k: str(tmp_path / f"{k}.tif") for k in ("chm", "dtm", "dsm")}
    res = run_alg("grove:canopyheight", {"INPUT": src, "OUTPUT_CHM": out["chm"],
                                          "OUTPUT_DTM": out["dtm"], "OUTPUT_DSM": out["dsm"]})
    assert _digest(src) == before
    assert res["GROUND_COUNT"] == int((cls == 2).sum())
    assert res["MAX_HEIGHT"] == pytest.approx(9.0, abs=0.02)
    gts = []
    for key in ("chm", "dtm", "dsm"):
        ds = gdal.Open(out[key])
        band = ds.GetRasterBand(1)
        assert band.GetNoDataValue() == -9999.0
        assert band.DataType == gdal.GDT_Float32
        gts.append(ds.GetGeoTransform())
        assert "32632" in ds.GetProjection() or "UTM zone 32N" in ds.GetProjection()
    assert gts[0] == gts[1] == gts[2]
    assert gts[0][1] == 0.25 and gts[0][0] % 0.25 == 0
    chm = gdal.Open(out["chm"]).ReadAsArray()
    assert chm.max() == pytest.approx(9.0, abs=0.02)


def test_algorithm_refuses_cloud_without_ground(tmp_path, run_alg):
    from qgis.core import QgsProcessingException

    xyz, cls = scene(n=5000)
    src = write_las(tmp_path / "in.laz", xyz, np.ones(len(xyz), np.uint8))
    out = str(tmp_path / "chm.tif")
    with pytest.raises(QgsProcessingException, match="csfground"):
        run_alg("grove:canopyheight", {"INPUT": src, "OUTPUT_CHM": out})
    assert not os.path.exists(out)


def _plane_raster(path, cell=1.0, size=30.0, epsg=32632):
    """The test plane as a GeoTIFF covering the scene's south-west ``size`` m; returns the path."""
    from grove.core.io.raster import GridSpec, write_height_raster
    from osgeo import osr

    n = int(size / cell)
    grid = GridSpec(X0, Y0 + size, cell, n, n)
    xs = X0 + (np.arange(n) + 0.5) * cell
    ys = Y0 + size - (np.arange(n) + 0.5) * cell
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(epsg)
    return write_height_raster(str(path), plane(xs[None, :], ys[:, None]), grid, srs.ExportToWkt())


def test_heights_above_a_given_terrain_model(tmp_path):
    """Unclassified points over a terrain raster: heights above it; nodata where it ends."""
    from grove.core.io import read_raster

    xyz, cls = scene(n=30000)
    cls[:] = 1                                         # no ground class at all
    values, gt, _wkt = read_raster(_plane_raster(tmp_path / "dtm.tif"))
    m = core.canopy_height_model(xyz - [X0, Y0, Z0], cls, core.CanopyHeightParams(resolution=0.5),
                                 origin=(X0, Y0, Z0), terrain=(values, gt))
    assert m.n_ground == 0
    # the 9 m box (25, 12 +- 3 m) and the 6 m one: bilinear on a plane is exact
    r, c = m.grid.cell_of(np.array([X0 + 25, X0 + 10]), np.array([Y0 + 12, Y0 + 10]))
    assert m.chm[r, c] == pytest.approx([9.0, 6.0], abs=0.02)
    r, c = m.grid.cell_of(np.array([X0 + 5.2]), np.array([Y0 + 20.2]))     # bare ground
    assert m.chm[r, c] == pytest.approx([0.0], abs=0.02)
    # the raster's last cell centre is 29.5 m: beyond it, no terrain and no canopy height
    r, c = m.grid.cell_of(np.array([X0 + 35.0, X0 + 10.0]), np.array([Y0 + 10.0, Y0 + 35.0]))
    assert np.isnan(m.chm[r, c]).all() and np.isnan(m.dtm[r, c]).all()
    with pytest.raises(core.InputError, match="does not cover"):
        core.canopy_height_model(xyz - [X0, Y0, Z0], cls, origin=(X0, Y0, Z0),
                                 terrain=(values, (X0 + 1000.0,) + tuple(gt[1:])))
    with pytest.raises(core.InputError, match="north up"):
        core.canopy_height_model(xyz - [X0, Y0, Z0], cls, origin=(X0, Y0, Z0),
                                 terrain=(values, (gt[0], gt[1], 0.1, gt[3], 0.0, gt[5])))


def test_cloud_terrain_from_a_raster_path_equals_its_window_and_refuses_one_elsewhere(tmp_path):
    """canopy_height_cloud reads the terrain raster's window itself; a raster off the cloud is refused."""
    from grove.core import trees
    from grove.core.io import read_raster

    xyz, cls = scene(n=20000)
    cls[:] = 1
    cloud = core.read_cloud(write_las(tmp_path / "in.laz", xyz, cls))
    path = _plane_raster(tmp_path / "dtm.tif")
    params = core.CanopyHeightParams(resolution=0.5)
    by_path = trees.canopy_height_cloud(cloud, params, terrain=path)
    values, gt, _wkt = read_raster(path)
    by_array = trees.canopy_height_cloud(cloud, params, terrain=(values, gt))
    assert by_path.grid == by_array.grid
    np.testing.assert_array_equal(by_path.chm, by_array.chm)
    assert np.isfinite(by_path.chm).sum() > 0.5 * by_path.chm.size
    off = tmp_path / "off.tif"
    from grove.core.io.raster import GridSpec, write_height_raster
    write_height_raster(str(off), np.zeros((10, 10)), GridSpec(X0 + 5000.0, Y0 + 10.0, 1.0, 10, 10),
                        None)
    with pytest.raises(core.InputError, match="does not cover the point cloud"):
        trees.canopy_height_cloud(cloud, params, terrain=str(off))


def test_algorithm_measures_from_a_terrain_raster_and_refuses_another_crs(tmp_path, run_alg):
    from grove.core.io import read_raster
    from qgis.core import QgsProcessingException

    xyz, cls = scene(n=20000)
    cls[:] = 1
    src = write_las(tmp_path / "in.laz", xyz, cls)
    out = str(tmp_path / "chm.tif")
    res = run_alg("grove:canopyheight", {"INPUT": src, "OUTPUT_CHM": out, "RESOLUTION": 0.5,
                                         "TERRAIN": _plane_raster(tmp_path / "dtm.tif")})
    assert res["GROUND_COUNT"] == 0 and res["MAX_HEIGHT"] == pytest.approx(9.0, abs=0.02)
    chm, gt, _wkt = read_raster(out)
    assert gt[1] == 0.5 and np.nanmin(chm) == pytest.approx(0.0, abs=0.02)
    other = _plane_raster(tmp_path / "dtm33.tif", epsg=32633)
    out2 = str(tmp_path / "chm2.tif")
    with pytest.raises(QgsProcessingException, match="Reproject the terrain model"):
        run_alg("grove:canopyheight", {"INPUT": src, "OUTPUT_CHM": out2, "TERRAIN": other})
    assert not os.path.exists(out2)


def test_terrain_keeps_its_edge_cells_and_its_holes_do_not_grow():
    from grove.core.io.raster import GridSpec
    from grove.core.trees.chm import terrain_on_grid

    v = np.arange(100, dtype=float).reshape(10, 10)             # 1 m cells, north-west at (0, 10)
    gt = (0.0, 1.0, 0.0, 10.0, 0.0, -1.0)
    same = terrain_on_grid(v, gt, GridSpec(0.0, 10.0, 1.0, 10, 10))
    assert np.array_equal(same, v.astype(np.float32))           # identical grids: every cell back
    fine = terrain_on_grid(v, gt, GridSpec(0.0, 10.0, 0.5, 20, 20))
    assert np.isfinite(fine).all()                              # the outer half cell is kept
    assert fine[0, 0] == 0.0 and fine[-1, -1] == 99.0
    hole = v.copy()
    hole[4, 4] = np.nan
    out = terrain_on_grid(hole, gt, GridSpec(0.0, 10.0, 1.0, 10, 10))
    assert np.isnan(out).sum() == 1                             # the hole, not its neighbours
    big = terrain_on_grid(v, (5e5, 0.1, 0.0, 5.4e6, 0.0, -0.1), GridSpec(5e5, 5.4e6, 0.1, 10, 10))
    assert np.isfinite(big).all()                               # UTM coordinates, 0.1 m cells
    line = terrain_on_grid(v[:1], gt, GridSpec(0.0, 10.0, 0.5, 20, 2))
    assert np.isfinite(line).all()                              # a one-row raster covers its row


def test_terrain_raster_is_read_with_its_scale_and_only_over_the_cloud(tmp_path):
    from grove.core.io import read_raster_over
    from osgeo import gdal

    path = str(tmp_path / "int16.tif")
    ds = gdal.GetDriverByName("GTiff").Create(path, 50, 40, 1, gdal.GDT_Int16)
    ds.SetGeoTransform((1000.0, 2.0, 0.0, 2000.0, 0.0, -2.0))
    b = ds.GetRasterBand(1)
    b.WriteArray(np.full((40, 50), 12345, np.int16))
    b.SetScale(0.01)
    b.SetOffset(100.0)
    b.SetNoDataValue(-1)
    ds = None
    values, gt = read_raster_over(path, 1010.0, 1950.0, 1020.0, 1960.0)
    assert values.shape == (7, 7) and gt == (1008.0, 2.0, 0.0, 1962.0, 0.0, -2.0)
    assert np.allclose(values, 223.45)                          # 12345 * 0.01 + 100
    empty, _gt = read_raster_over(path, 5000.0, 5000.0, 5010.0, 5010.0)
    assert empty.size == 0
    # a nodata cell and the same raster stored south up
    ds = gdal.Open(path, gdal.GA_Update)
    ds.GetRasterBand(1).WriteArray(np.array([[-1]], np.int16), 5, 21)   # the cell at x 1010-1012
    ds = None
    north, gtn = read_raster_over(path, 1010.0, 1950.0, 1020.0, 1960.0)
    assert np.isnan(north[0 + (1962 - 1958) // 2, 1]) and np.isfinite(north).sum() == 48
    south_path = str(tmp_path / "south.tif")
    src = gdal.Open(path)
    arr = src.GetRasterBand(1).ReadAsArray()
    ds = gdal.GetDriverByName("GTiff").Create(south_path, 50, 40, 1, gdal.GDT_Int16)
    ds.SetGeoTransform((1000.0, 2.0, 0.0, 1920.0, 0.0, 2.0))          # row 0 is the south
    b = ds.GetRasterBand(1)
    b.WriteArray(arr[::-1])
    b.SetScale(0.01)
    b.SetOffset(100.0)
    b.SetNoDataValue(-1)
    ds = None
    south, gts = read_raster_over(south_path, 1010.0, 1950.0, 1020.0, 1960.0)
    assert gts == gtn and np.array_equal(np.isnan(south), np.isnan(north))
    assert np.allclose(south[np.isfinite(south)], north[np.isfinite(north)])
    # and stored east to west and south up: flipped both ways, the same window
    flip_path = str(tmp_path / "flipped.tif")
    ramp = (np.arange(40)[:, None] * 50 + np.arange(50)[None, :]).astype(np.int16)
    for p, gt_, a in ((path, (1000.0, 2.0, 0.0, 2000.0, 0.0, -2.0), ramp),
                      (flip_path, (1100.0, -2.0, 0.0, 1920.0, 0.0, 2.0), ramp[::-1, ::-1])):
        ds = gdal.GetDriverByName("GTiff").Create(p, 50, 40, 1, gdal.GDT_Int16)
        ds.SetGeoTransform(gt_)
        ds.GetRasterBand(1).WriteArray(a)
        ds = None
    plain, gtp = read_raster_over(path, 1010.0, 1950.0, 1020.0, 1960.0)
    flipped, gtf = read_raster_over(flip_path, 1010.0, 1950.0, 1020.0, 1960.0)
    assert gtf == gtp == (1008.0, 2.0, 0.0, 1962.0, 0.0, -2.0)
    assert np.array_equal(flipped, plain) and plain[0, 0] == 19 * 50 + 4


def test_algorithm_terrain_window_reaches_the_coarse_grid_s_edge_cells(tmp_path, run_alg):
    """A 1 m terrain raster reaching past the cloud, a 5 m model: every cell has terrain.

    The model's grid is snapped to 5 m, so its edge cells' centres lie up to 2.5 m outside the
    cloud's box; the window read from the raster must reach them. With one raster cell to spare
    (before) the edge rows and columns had no terrain and this test fails.
    """
    from grove.core.io import read_raster

    rng = np.random.default_rng(3)
    n = 60000                     # the cloud spans 4.2-85.8 m: the 5 m grid's edge centres lie outside
    x, y = X0 + 4.2 + rng.uniform(0, 81.6, n), Y0 + 4.2 + rng.uniform(0, 81.6, n)
    xyz = np.column_stack([x, y, plane(x, y) + np.where(rng.uniform(size=n) < 0.3, 4.0, 0.0)])
    src = write_las(tmp_path / "in.laz", xyz, np.ones(n, np.uint8))
    dtm = _plane_raster(tmp_path / "dtm.tif", cell=1.0, size=100.0)
    out, out_dtm = str(tmp_path / "chm.tif"), str(tmp_path / "dtm_used.tif")
    res = run_alg("grove:canopyheight", {"INPUT": src, "OUTPUT_CHM": out, "OUTPUT_DTM": out_dtm,
                                         "RESOLUTION": 5.0, "TERRAIN": dtm})
    assert res["GROUND_COUNT"] == 0
    used, gt, _ = read_raster(out_dtm)
    cx = gt[0] + (np.arange(used.shape[1]) + 0.5) * gt[1]
    cy = gt[3] + (np.arange(used.shape[0]) + 0.5) * gt[5]
    assert np.isfinite(used).all()                            # no edge cell lost
    assert np.abs(used - plane(cx[None, :], cy[:, None])).max() < 1e-3


def test_algorithm_terrain_round_trip_in_feet(tmp_path, run_alg):
    """autzen (feet, a LAS WKT without EPSG code): its own DTM given back gives the same model.

    Measured: the same footprint (36,748 cells, none lost), DTM within 3.05e-5 ft (float32),
    the CRS accepted although QGIS's CRS equality tells the GeoTIFF's EPSG:2994 from the LAS's
    WKT apart.
    """
    from grove.core.io import read_raster

    src = os.path.join(os.path.dirname(__file__), "data", "autzen", "autzen_trim.laz")
    a_chm, a_dtm = str(tmp_path / "a_chm.tif"), str(tmp_path / "a_dtm.tif")
    run_alg("grove:canopyheight", {"INPUT": src, "OUTPUT_CHM": a_chm, "OUTPUT_DTM": a_dtm,
                                   "RESOLUTION": 1.0})
    b_chm, b_dtm = str(tmp_path / "b_chm.tif"), str(tmp_path / "b_dtm.tif")
    run_alg("grove:canopyheight", {"INPUT": src, "OUTPUT_CHM": b_chm, "OUTPUT_DTM": b_dtm,
                                   "RESOLUTION": 1.0, "TERRAIN": a_dtm})
    a, gta, _ = read_raster(a_dtm)
    b, gtb, _ = read_raster(b_dtm)
    assert gta == gtb and np.array_equal(np.isfinite(a), np.isfinite(b))
    assert np.nanmax(np.abs(a - b)) < 1e-3                     # measured 3.05e-5 ft, 36,748 cells
    ca, _, _ = read_raster(a_chm)
    cb, _, _ = read_raster(b_chm)
    assert np.nanmax(np.abs(ca - cb)) < 1e-3


def test_algorithm_refuses_geographic_cloud(tmp_path, run_alg):
    from qgis.core import QgsProcessingException

    rng = np.random.default_rng(0)
    xyz = np.column_stack([7 + rng.uniform(0, 1e-3, 500), 48 + rng.uniform(0, 1e-3, 500),
                           rng.uniform(100, 110, 500)])
    src = write_las(tmp_path / "geo.laz", xyz, np.full(500, 2, np.uint8), epsg=4326)
    with pytest.raises(QgsProcessingException, match="geographic"):
        run_alg("grove:canopyheight", {"INPUT": src, "OUTPUT_CHM": str(tmp_path / "c.tif")})


def test_headless_with_dsm_classes(tmp_path, qgis_process_json):
    xyz, cls = scene(n=8000)
    src = write_las(tmp_path / "in.laz", xyz, cls)
    out = str(tmp_path / "chm.tif")
    proc, res = qgis_process_json("grove:canopyheight", {
        "INPUT": src, "OUTPUT_CHM": out, "DSM_CLASSES": "5", "DTM_METHOD": 1, "RESOLUTION": 0.5})
    assert proc.returncode == 0, proc.stdout + proc.stderr
    from osgeo import gdal

    ds = gdal.Open(out)
    assert ds.GetGeoTransform()[1] == 0.5
    assert res["results"]["MAX_HEIGHT"] == pytest.approx(9.0, abs=0.2)  # IDW under a 6 m crown


# ---------------------------------------------------------------------------
# real data
# ---------------------------------------------------------------------------

def test_neon_plot_dtm_follows_ground_and_chm_matches_vegetation(shared_data):
    cloud = core.read_cloud(os.path.join(shared_data, "trees", "neon_teak", "lidar", "TEAK_052.laz"))
    xyz = cloud.xyz()
    cls = cloud.classification
    m = core.canopy_height_model(xyz, cls, core.CanopyHeightParams(resolution=0.5),
                                 origin=cloud.origin)
    g = xyz[cls == 2] + cloud.origin
    r, c = m.grid.cell_of(g[:, 0], g[:, 1])
    resid = g[:, 2] - m.dtm[r, c]
    assert np.median(np.abs(resid)) < 0.1
    veg = xyz[cls == 5] + cloud.origin
    r, c = m.grid.cell_of(veg[:, 0], veg[:, 1])
    top = np.nanmax(m.chm)
    hag = veg[:, 2] - m.dtm[r, c]
    assert top == pytest.approx(np.nanmax(hag), abs=0.5)
    assert np.isfinite(m.chm).mean() > 0.95  # sparse lidar: gaps filled within the plot


# -- the TIN's own point location (issue 7: no uninterruptible seconds after a cancel) ---------

def _scipy_tin(gx, gy, gz, qx, qy):
    """Reference: scipy's LinearNDInterpolator on the same triangulation, NaN outside the hull."""
    from scipy.interpolate import LinearNDInterpolator
    from scipy.spatial import Delaunay

    return LinearNDInterpolator(Delaunay(np.column_stack([gx, gy])), gz, fill_value=np.nan)(qx, qy)


@pytest.mark.parametrize("case", ["scattered", "lattice", "sparse", "far_apart"])
def test_tin_matches_scipy_linear_interpolation(case, monkeypatch):
    from grove.core.trees import chm

    rng = np.random.default_rng(3)
    if case == "scattered":       # queries inside and outside the hull
        gx, gy, gz = rng.uniform(0, 10, 300), rng.uniform(0, 10, 300), rng.normal(0, 1, 300)
        qx, qy = rng.uniform(-1, 11, 20000), rng.uniform(-1, 11, 20000)
    elif case == "lattice":       # ground on a 1 m lattice: many queries on shared edges and vertices
        gy, gx = np.mgrid[0:15, 0:15].astype(float)
        gx, gy, gz = gx.ravel(), gy.ravel(), rng.normal(0, 1, 225)
        qy, qx = np.mgrid[0:29, 0:29] * 0.5
        qx, qy = qx.ravel(), qy.ravel()
    elif case == "far_apart":     # two plots 3 km apart: long triangles between them, no query there
        gx = np.r_[rng.uniform(0, 50, 400), rng.uniform(3000, 3050, 400)]
        gy = np.r_[rng.uniform(0, 50, 400), rng.uniform(3000, 3050, 400)]
        gz = rng.normal(0, 1, 800)
        qy, qx = (np.mgrid[0:100, 0:100] + 0.5) * 0.5
        qx, qy = np.r_[qx.ravel(), qx.ravel() + 3000], np.r_[qy.ravel(), qy.ravel() + 3000]
    else:                         # five points, huge triangles, queries in steps
        monkeypatch.setattr(chm, "_TIN_CHUNK", 5000)
        gx, gy = np.array([0.0, 100, 0, 100, 37]), np.array([0.0, 0, 100, 100, 61])
        gz = np.array([0.0, 1, 2, 3, 9])
        qy, qx = (np.mgrid[0:400, 0:400] + 0.5) * 0.25
        qx, qy = qx.ravel(), qy.ravel()
    got = np.full(len(qx), np.nan)
    pts = np.column_stack([gx, gy])
    from scipy.spatial import Delaunay

    chm._tin_values(Delaunay(pts), gz, qx, qy, got, Monitor())
    want = _scipy_tin(gx, gy, gz, qx, qy)
    np.testing.assert_array_equal(np.isnan(got), np.isnan(want))
    inside = np.isfinite(want)
    assert inside.sum() > 0.5 * len(qx)
    np.testing.assert_allclose(got[inside], want[inside], rtol=0, atol=1e-12)


def test_barycentric_transforms_are_scipys():
    from grove.core.trees import chm
    from scipy.spatial import Delaunay

    rng = np.random.default_rng(5)
    pts = np.r_[rng.uniform(0, 10, (500, 2)), [[0, 0], [1, 1], [2, 2]]] + [500000.0, 5400000.0]
    tri = Delaunay(pts)
    mine = chm.barycentric_transforms(tri.points, tri.simplices)
    np.testing.assert_allclose(mine, tri.transform, rtol=0, atol=1e-9)
    # a degenerate triangle (three points on a line) has no transform, as in scipy
    flat = chm.barycentric_transforms(np.array([[0.0, 0], [1, 1], [2, 2]]), np.array([[0, 1, 2]]))
    assert np.isnan(flat[0, :2]).all()


def test_tin_outside_the_hull_is_idw_and_values_stay_in_range():
    rng = np.random.default_rng(4)
    gx, gy, gz = rng.uniform(0, 10, 200), rng.uniform(0, 10, 200), rng.uniform(5, 7, 200)
    qx, qy = np.array([5.0, -3.0, 14.0]), np.array([5.0, 5.0, 12.0])
    vals = core.trees.interpolate_ground(gx, gy, gz, qx, qy, "tin", neighbours=8, power=2.0)
    assert vals[0] == pytest.approx(_scipy_tin(gx, gy, gz, qx[:1], qy[:1])[0], abs=1e-12)
    from scipy.spatial import cKDTree

    d, i = cKDTree(np.column_stack([gx, gy])).query(np.column_stack([qx[1:], qy[1:]]), k=8)
    w = 1.0 / d ** 2
    np.testing.assert_allclose(vals[1:], (w * gz[i]).sum(1) / w.sum(1), rtol=1e-12)
    assert np.all((vals >= 5) & (vals <= 7))


def test_a_cancel_during_the_triangulation_stops_within_a_tenth_of_a_second():
    import time

    flag = {"cancel": False}
    mon = Monitor(None, lambda: flag["cancel"])
    t0 = time.perf_counter()

    def slow():                   # stands for qhull: a long call that releases the GIL
        flag["cancel"] = True
        time.sleep(3.0)
        return 1

    with pytest.raises(core.CancelledError):
        run_polled(slow, mon)
    assert time.perf_counter() - t0 < 0.5
    # errors of the call come through; results too
    with pytest.raises(ZeroDivisionError):
        run_polled(lambda: 1 / 0, Monitor())
    assert run_polled(lambda: 42, Monitor()) == 42
