"""grove:orchardmap and the orchard-map model: accuracy, outputs, model, cancel, bad input, real data."""

import os
import time

import lasfactory
import numpy as np
import pytest

MODEL_ID = "grove:Orchard map (model)"
MODEL_OUT = "occupancy:Occupancy map"
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@pytest.fixture(scope="module")
def accuracy_scene():
    """A generated orchard of 36 m x 36 m at 2000 points/m^2, in memory: the generator's defaults.

    Tall grass (up to 0.4 m) covers a fifth of the field; bush walls are seen at
    30 % of the nadir density (oblique views), down to the ground.
    """
    from grove import synthetic

    return synthetic.make_orchard(synthetic.OrchardScene(size_x=36, size_y=36, density=2000), seed=3)


def _official_recipe_map(scene, grid):
    """The recipe scripted with the official CSF (paper's rule, naive prior) on ``grid``, or None."""
    try:
        import CSF  # noqa: F401
    except ImportError:
        return None
    import paper_recipe  # scripts/paper_recipe.py
    from grove import core

    keep, off = paper_recipe.official_offground(scene.xyz)
    ref = core.occupancy_grid(scene.xyz[keep, 0], scene.xyz[keep, 1], off, 0.05, grid=grid)
    return paper_recipe.naive_prior_mean(ref)


@pytest.fixture(scope="module")
def small_scene(tmp_path_factory):
    """A 14 m x 14 m orchard written to LAZ, and its truth."""
    from grove import synthetic

    folder = tmp_path_factory.mktemp("orchard")
    scene = synthetic.make_orchard(synthetic.OrchardScene(size_x=14, size_y=14, density=800), seed=5)
    path = str(folder / "orchard.laz")
    synthetic.write_scene_las(scene, path)
    return path, scene


def test_accuracy_on_generated_orchard(accuracy_scene):
    """Best threshold: precision and recall >= 0.97 over every observed cell; beats the official recipe.

    The truth is the bush footprints rasterised by the *touched* rule (a cell
    any part of which a bush covers is not driveable, see docs/occupancy.md).
    """
    from grove import core

    s = accuracy_scene
    assert 0.15 < s.truth.tall_grass_mask(s.xyz[:, 0], s.xyz[:, 1]).mean() < 0.5   # tall grass present
    origin = np.floor(s.xyz.min(axis=0))
    res = core.orchard_map(s.xyz - origin, origin, core.OrchardMapParams(), crs=s.crs)
    m = res.map
    truth = s.truth.bush_cells(m.grid)
    e = m.mean()
    best = core.evaluation.occupancy_best_threshold(e, truth)
    print(f"\nGrove orchard map: threshold {best['threshold']:.4f}, precision {best['precision']:.4f}, "
          f"recall {best['recall']:.4f} over {best['cells']} observed cells; coverage {m.coverage:.3f}")
    assert best["cells"] == m.observed > 0.9 * m.cells
    assert best["precision"] >= 0.97
    assert best["recall"] >= 0.97
    # ... and at the paper's published threshold too, not only at a tuned one
    paper = core.evaluation.occupancy_best_threshold(e, truth, threshold=0.4013)
    assert paper["precision"] >= 0.97 and paper["recall"] >= 0.97, paper
    ref = _official_recipe_map(s, m.grid)
    if ref is not None:
        rb = core.evaluation.occupancy_best_threshold(ref, truth)
        print(f"official CSF recipe (naive prior): precision {rb['precision']:.4f}, "
              f"recall {rb['recall']:.4f}, F1 {rb['f1']:.4f}; Grove F1 {best['f1']:.4f}")
        assert best["f1"] >= rb["f1"]
    # the data-driven prior really is the hand formula on these counts
    c = np.count_nonzero(m.n)
    assert m.prior.alpha == pytest.approx(np.count_nonzero(m.k) / c)
    assert m.prior.beta == pytest.approx(np.count_nonzero(m.n > m.k) / c)


def test_orchardmap_outputs(small_scene, tmp_path, run_alg):
    import laspy
    from grove import core
    from osgeo import gdal

    src, scene = small_scene
    out, cloud, counts, ros = (str(tmp_path / f) for f in ("map.tif", "cloud.laz", "counts.tif", "map.yaml"))
    res = run_alg("grove:orchardmap", {"INPUT": src, "OUTPUT": out, "OUTPUT_CLOUD": cloud,
                                       "OUTPUT_COUNTS": counts, "OUTPUT_ROS": ros})
    n_in = len(scene)
    # the map
    ds = gdal.Open(out)
    gt = ds.GetGeoTransform()
    assert gt[1] == 0.05 and abs(gt[0] / 0.05 - round(gt[0] / 0.05)) < 1e-6
    assert "32632" in ds.GetProjection()
    occ = ds.GetRasterBand(1).ReadAsArray()
    assert np.nanmin(occ) > 0 and np.nanmax(occ) < 1 and np.isnan(occ).any()
    # counts agree with the cloud written
    c = gdal.Open(counts)
    n, k = c.GetRasterBand(1).ReadAsArray(), c.GetRasterBand(2).ReadAsArray()
    assert n.sum() == res["KEPT_COUNT"] and k.sum() == res["OFFGROUND_COUNT"]
    las = laspy.read(cloud)
    src_las = laspy.read(src)
    assert len(las.points) == res["KEPT_COUNT"]
    assert res["REMOVED_COUNT"] == n_in - len(las.points)     # every point is kept or removed
    # most of the generator's outliers (in the air, below the terrain) are among the removed points
    outliers = np.isin(scene.labels, (7, 18)).sum()
    assert outliers > 0 and np.isin(np.asarray(las.TruthClass), (7, 18)).sum() <= 0.3 * outliers
    assert set(np.unique(las.classification)) <= {1, 2}
    assert np.count_nonzero(las.classification == 2) == res["GROUND_COUNT"]
    hag = np.asarray(las.HeightAboveGround)
    cls = np.asarray(las.classification)
    # two-cloth rule: mostly above the fine cloth too; the others are wall feet (column rule)
    assert np.mean(hag[cls == 1] >= 0.2) > 0.8
    assert np.mean(np.abs(hag[cls == 2]) < 0.2) > 0.95
    assert hag.max() <= 6.0 + 0.5 and hag.min() >= -0.2 - 0.5
    # the kept points are the input's own points with every attribute unchanged
    def key(p):   # one opaque 24-byte key per point: its integer X, Y, Z
        xyz = np.column_stack([np.asarray(p.X), np.asarray(p.Y), np.asarray(p.Z)]).astype(np.int64)
        return np.ascontiguousarray(xyz).view(np.dtype((np.void, 24))).ravel()

    src_key = key(src_las)
    order = np.argsort(src_key)
    pos = order[np.searchsorted(src_key[order], key(las))]
    assert np.all(src_key[pos] == key(las))
    for name in ("red", "green", "blue", "gps_time", "intensity", "TruthClass"):
        if name in src_las.point_format.dimension_names:
            np.testing.assert_array_equal(np.asarray(las[name]), np.asarray(src_las[name])[pos], err_msg=name)
    # ROS map beside the YAML
    assert os.path.exists(str(tmp_path / "map.pgm"))
    # the numbers describe this map
    assert res["CELLS"] == occ.size
    assert res["COVERAGE"] == pytest.approx(np.isfinite(occ).mean())
    assert core.occupancy.data_driven_prior(n, k).alpha == pytest.approx(res["ALPHA_USED"])


def test_model_loads_and_matches_orchardmap(small_scene, tmp_path, qgis_process_json):
    """The graphical model loads, runs through qgis_process and gives grove:orchardmap's map.

    The model is the paper's chain, so it is compared with grove:orchardmap without
    Grove's refinement (REFINE=false) and with the coarse cloth (GROUND_METHOD=0).
    """
    from grove import core
    from qgis.core import QgsProcessingModelAlgorithm

    model = QgsProcessingModelAlgorithm()
    assert model.fromFile(os.path.join(ROOT, "models", "orchard_map.model3"))
    assert model.name() == "Orchard map (model)" and model.group() == "Orchard maps"
    assert [c.algorithmId() for c in sorted(model.childAlgorithms().values(), key=lambda c: c.position().y())] \
        == ["grove:csfground", "grove:heightfilter", "grove:csfground", "grove:occupancygrid"]
    assert {p.name() for p in model.parameterDefinitions()} >= {
        "INPUT", "COARSE_SCENE", "COARSE_RESOLUTION", "BELOW_TOLERANCE", "MAX_HEIGHT",
        "FINE_RESOLUTION", "FINE_THRESHOLD", "CELL_SIZE", "PRIOR"}

    src, _scene = small_scene
    a, b = tmp_path / "alg.tif", tmp_path / "model.tif"
    proc, parsed = qgis_process_json("grove:orchardmap", {"INPUT": src, "OUTPUT": a, "REFINE": "false",
                                                            "GROUND_METHOD": 0})
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    proc, parsed = qgis_process_json(MODEL_ID, {"INPUT": src, MODEL_OUT: b})
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert b.exists(), "the model's output parameter is missing (provider loaded the model too early?)"
    ea, gta, _ = core.read_raster(str(a))
    eb, gtb, _ = core.read_raster(str(b))
    assert gta == gtb and ea.shape == eb.shape
    same = (np.isnan(ea) & np.isnan(eb)) | (np.abs(ea - eb) < 1e-6)
    assert same.mean() > 0.999


def test_cancel_stops_promptly(small_scene, tmp_path, run_alg, cancelling_feedback):
    from qgis.core import QgsProcessingException

    src, _ = small_scene
    outdir = tmp_path / "out"
    outdir.mkdir()
    fb = cancelling_feedback(20)
    t0 = time.perf_counter()
    with pytest.raises(QgsProcessingException, match="Cancel"):
        run_alg("grove:orchardmap", {"INPUT": src, "OUTPUT": str(outdir / "map.tif"),
                                     "OUTPUT_CLOUD": str(outdir / "cloud.laz"),
                                     "OUTPUT_ROS": str(outdir / "map.yaml")}, feedback=fb)
    assert time.perf_counter() - t0 < 30
    assert os.listdir(outdir) == []


def _noise_cloud(tmp_path):
    xyz, _ = lasfactory.terrain_cloud(800, seed=4)
    las = lasfactory.make_las(xyz, "1.4", 6, evlr=False)
    las.classification = np.full(800, 7, np.uint8)
    path = str(tmp_path / "noise.laz")
    las.write(path)
    return path


def _geographic_cloud(tmp_path):
    import laspy

    xyz = np.column_stack([np.random.default_rng(1).uniform(9.0, 9.001, 500),
                           np.random.default_rng(2).uniform(48.0, 48.001, 500), np.full(500, 300.0)])
    las = lasfactory.make_las(xyz, "1.4", 6, evlr=False, crs=False, scale=1e-7)
    from osgeo import osr
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(4326)
    las.header.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(srs.ExportToWkt()))
    las.header.global_encoding.wkt = True
    path = str(tmp_path / "geo.laz")
    las.write(path)
    return path


BAD = [
    ("everything noise", {"INPUT": "@noise"}, "left out"),
    ("geographic", {"INPUT": "@geo"}, "geographic CRS"),
    ("cell zero", {"CELL_SIZE": 0}, "cell size must be greater than 0"),
    ("cell tiny", {"CELL_SIZE": 1e-5}, "cells at"),
    ("max below min", {"MAX_HEIGHT": -1}, "must be above the lower bound"),
    ("obstacle height", {"MIN_OBSTACLE_HEIGHT": 7}, "set MIN_OBSTACLE_HEIGHT below MAX_HEIGHT"),
    ("band under the obstacle height", {"MAX_HEIGHT": 0.5}, "(0.55 m) must lie below the maximum height (0.5 m)"),
    ("alpha", {"PRIOR": 2, "ALPHA": -1, "BETA": 1}, "alpha must be greater than 0"),
    ("thresholds", {"FREE_THRESH": 0.9, "OCCUPIED_THRESH": 0.5}, "free threshold"),
    ("yaml folder", {"OUTPUT_ROS": "@missing"}, "does not exist"),
    ("cloud equals input", {"OUTPUT_CLOUD": "@input"}, "is the input file"),
]


@pytest.mark.parametrize("label,params,message", BAD, ids=[b[0] for b in BAD])
def test_bad_input(small_scene, tmp_path, run_alg, label, params, message):
    from qgis.core import QgsProcessingException

    src, _ = small_scene
    outdir = tmp_path / "out"
    outdir.mkdir()
    full = {"INPUT": src, "OUTPUT": str(outdir / "map.tif"), "OUTPUT_ROS": str(outdir / "map.yaml")}
    subst = {"@missing": str(tmp_path / "nowhere" / "map.yaml"), "@input": src}
    for k, v in params.items():
        if v == "@noise":
            v = _noise_cloud(tmp_path)
        elif v == "@geo":
            v = _geographic_cloud(tmp_path)
        full[k] = subst.get(v, v) if isinstance(v, str) else v
    with pytest.raises(QgsProcessingException) as err:
        run_alg("grove:orchardmap", full)
    assert message in str(err.value) and "Traceback" not in str(err.value)
    assert os.listdir(outdir) == []


@pytest.mark.shared
def test_real_data_autzen_feet(shared_data, tmp_path, run_alg):
    """Autzen (Lambert, international feet): georeferenced, cell converted from metres to feet."""
    from osgeo import gdal, osr

    src = os.path.join(shared_data, "misc", "autzen_trim.laz")
    out = str(tmp_path / "autzen.tif")
    res = run_alg("grove:orchardmap", {"INPUT": src, "OUTPUT": out, "CELL_SIZE": 1.0})
    ds = gdal.Open(out)
    gt = ds.GetGeoTransform()
    assert gt[1] == pytest.approx(1.0 / 0.3048)                  # 1 m in feet
    srs = osr.SpatialReference(wkt=ds.GetProjection())
    assert srs.GetLinearUnits() == pytest.approx(0.3048) and "Lambert" in ds.GetProjection()
    import laspy
    hdr = laspy.open(src).header
    assert gt[0] <= hdr.mins[0] < gt[0] + gt[1] and gt[3] >= hdr.maxs[1] > gt[3] - gt[1]
    assert res["COVERAGE"] > 0.4 and res["KEPT_COUNT"] > 0.5 * hdr.point_count


@pytest.mark.shared
@pytest.mark.parametrize("sample", ["samp21", "samp31"])
def test_real_data_isprs(shared_data, tmp_path, run_alg, sample):
    """ISPRS samples (UTM 32N, with gross low outliers in samp31): georeferenced and robust.

    samp31 has 57 points some 80 m below the terrain; without the gross-outlier gate
    they pin both cloths down and the height filter keeps almost nothing.
    """
    import laspy
    from osgeo import gdal

    src = os.path.join(shared_data, "isprs", f"{sample}-utm.laz")
    out = str(tmp_path / "map.tif")
    res = run_alg("grove:orchardmap", {"INPUT": src, "OUTPUT": out, "CELL_SIZE": 1.0,
                                       "COARSE_SCENE": 0})
    n = laspy.open(src).header.point_count
    ds = gdal.Open(out)
    assert "32632" in ds.GetProjection() and ds.GetGeoTransform()[1] == 1.0
    assert 0 < res["ALPHA_USED"] < 1 and 0 < res["BETA_USED"] <= 1
    assert res["KEPT_COUNT"] > 0.6 * n
    assert res["GROUND_COUNT"] > 0.3 * res["KEPT_COUNT"] and res["OFFGROUND_COUNT"] > 0
