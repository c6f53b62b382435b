"""grove:palminventory (ground -> canopy height -> pouring) and its graphical model."""

import dataclasses
import os

import numpy as np
import pytest
from grove import core, synthetic

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODEL3 = os.path.join(ROOT, "models", "palm_inventory.model3")


@pytest.fixture(scope="module")
def plantation(tmp_path_factory):
    """A 100 x 100 m generated plantation, ground classified (truth), with its trees."""
    d = tmp_path_factory.mktemp("plantation")
    scene = synthetic.make_plantation(synthetic.PlantationScene(size_x=100, size_y=100), seed=21)
    path = synthetic.write_scene_las(scene, str(d / "classified.laz"), classify_truth=True)
    raw = synthetic.write_scene_las(scene, str(d / "raw.laz"), classify_truth=False)
    return {"scene": scene, "classified": path, "raw": raw, "dir": d}


def _trees(path):
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(str(path), "t", "ogr")
    assert layer.isValid()
    feats = list(layer.getFeatures())
    xy = np.array([[f.geometry().asPoint().x(), f.geometry().asPoint().y()] for f in feats])
    return layer, feats, xy.reshape(-1, 2), np.array([f["height"] for f in feats])


def test_generated_plantation_accuracy(plantation, tmp_path, run_alg):
    from osgeo import gdal

    before = open(plantation["classified"], "rb").read()
    res = run_alg("grove:palminventory", {
        "INPUT": plantation["classified"], "OUTPUT_TREES": str(tmp_path / "palms.gpkg"),
        "OUTPUT_CROWNS": str(tmp_path / "crowns.gpkg"), "OUTPUT_CHM": str(tmp_path / "chm.tif")})
    assert open(plantation["classified"], "rb").read() == before
    assert res["GROUND_SOURCE"] == "classes"
    _, feats, xy, h = _trees(res["OUTPUT_TREES"])
    assert res["TREE_COUNT"] == len(feats)
    t = plantation["scene"].truth.trees
    m = core.match_trees(np.column_stack([t["x"], t["y"]]), xy, 2.0, t["height"], h)
    palms = t["species"] == "palm"
    assert (m.ref_match[palms] >= 0).mean() > 0.97        # palms found
    assert m.mapping_accuracy >= 0.92                     # all trees, broadleaf included
    assert m.commission <= 4        # seen 4 (3 without the blob markers)
    assert m.mean_dpos <= 0.7
    assert m.mean_abs_dh <= 0.6
    chm = gdal.Open(res["OUTPUT_CHM"])
    assert chm.GetGeoTransform()[1] == 0.25
    from qgis.core import QgsVectorLayer

    crowns = list(QgsVectorLayer(res["OUTPUT_CROWNS"], "c", "ogr").getFeatures())
    assert sorted(f["tree_id"] for f in crowns) == sorted(f["tree_id"] for f in feats)
    d = np.array([f["crown_diameter"] for f in feats])
    assert 4.0 < np.median(d[m.det_match >= 0]) < 11.0


def test_core_chain_steps_and_voxel_filter(plantation):
    s = plantation["scene"]
    steps = []
    res = core.palm_inventory(s.xyz - s.origin, s.labels, core.PalmInventoryParams(voxel_size=0.2),
                              origin=s.origin, on_step=steps.append)
    assert steps[0] == "Voxel filter" and steps[-1] == "Tree detection (pouring)"
    assert res.n_used < res.n_input and res.kept is not None
    assert np.all(np.diff(res.kept) > 0)
    res0 = core.palm_inventory(s.xyz - s.origin, s.labels, core.PalmInventoryParams(voxel_size=0),
                               origin=s.origin)
    assert res0.n_used == res0.n_input and res0.kept is None
    # thinning to 0.2 m voxels changes the inventory very little
    m = core.match_trees(np.column_stack([res0.trees.x, res0.trees.y]),
                         np.column_stack([res.trees.x, res.trees.y]), 1.0)
    assert m.mapping_accuracy > 0.95


def test_the_chain_in_two_steps_is_the_chain(plantation):
    """palm_trees(palm_canopy(...)) is palm_inventory, bit for bit (the tiles run it apart)."""
    from grove.core import trees

    s = plantation["scene"]
    xyz, none = s.xyz - s.origin, np.zeros(len(s.xyz), np.uint8)      # unclassified: the terrain check
    p = core.PalmInventoryParams()
    one = core.palm_inventory(xyz, none, p, origin=s.origin)
    canopy = trees.palm_canopy(xyz, none, p, origin=s.origin)
    assert canopy.terrain_check and canopy.checked is not None and canopy.ground_source == "csf"
    assert (canopy.n_input, canopy.n_used) == (one.n_input, one.n_used)
    two = trees.palm_trees(canopy, p)
    assert len(two.trees) == len(one.trees) > 20
    for name in ("x", "y", "height", "crown_area"):
        np.testing.assert_array_equal(getattr(two.trees, name), getattr(one.trees, name))
    np.testing.assert_array_equal(two.chm.chm, one.chm.chm)
    assert two.terrain_checked == one.terrain_checked and two.terrain_dropped == one.terrain_dropped
    # the estate's scale handed in (as to a tile) is the scale the tile would have found itself
    fixed = dataclasses.replace(p, pouring=dataclasses.replace(p.pouring, crown_scale=one.trees.crown_scale))
    three = trees.palm_trees(canopy, fixed)
    np.testing.assert_array_equal(three.trees.x, one.trees.x)


@pytest.mark.parametrize("method, source", [(None, "csf"), (1, "adaptive")])
def test_unclassified_cloud_computes_its_ground(plantation, tmp_path, run_alg, method, source):
    """Without ground points: the paper's cloth by default, the adaptive filter with GROUND_METHOD 1."""
    params = {"INPUT": plantation["raw"], "OUTPUT_TREES": str(tmp_path / "palms.gpkg")}
    if method is not None:
        params["GROUND_METHOD"] = method
    res = run_alg("grove:palminventory", params)
    assert res["GROUND_SOURCE"] == source
    _, _, xy, h = _trees(res["OUTPUT_TREES"])
    t = plantation["scene"].truth.trees
    m = core.match_trees(np.column_stack([t["x"], t["y"]]), xy, 2.0, np.asarray(t["height"], float), h)
    print(f"\n{source}: MA {m.mapping_accuracy:.3f}, |dh| {m.mean_abs_dh:.2f} m")
    assert m.mapping_accuracy >= 0.9
    assert m.mean_abs_dh <= 0.5


def test_with_a_trained_classifier(tmp_path, run_alg):
    train = synthetic.make_plantation(synthetic.PlantationScene(size_x=60, size_y=60, density=60), seed=11)
    model = core.classify.train_from_clouds([(train.xyz - train.origin, train.labels)], classes=(2, 3, 4, 5),
                                   scales=(0.5, 1.0, 2.0, 4.0), max_points_per_class=3000)
    model_path = core.save_model(model, str(tmp_path / "palms.json"))
    scene = synthetic.make_plantation(synthetic.PlantationScene(size_x=70, size_y=70, density=60), seed=12)
    src = synthetic.write_scene_las(scene, str(tmp_path / "raw.laz"))
    res = run_alg("grove:palminventory", {"INPUT": src, "MODEL": model_path,
                                           "OUTPUT_TREES": str(tmp_path / "palms.gpkg"),
                                           "OUTPUT_CHM": str(tmp_path / "chm.tif")})
    assert res["GROUND_SOURCE"] == "model"
    _, _, xy, _ = _trees(res["OUTPUT_TREES"])
    t = scene.truth.trees
    palms = t["species"] == "palm"
    m = core.match_trees(np.column_stack([t["x"], t["y"]])[palms], xy, 2.0)
    assert (m.ref_match >= 0).mean() > 0.9      # palms found
    from osgeo import gdal

    chm = gdal.Open(res["OUTPUT_CHM"]).ReadAsArray()
    assert chm.max() < t["height"].max() + 1.5   # no outlier spikes, no sunken DTM


def test_cancel_writes_nothing(plantation, tmp_path, run_alg, cancelling_feedback):
    from qgis.core import QgsProcessingException

    out = tmp_path / "palms.gpkg"
    chm = tmp_path / "chm.tif"
    with pytest.raises(QgsProcessingException, match="Cancel"):
        run_alg("grove:palminventory", {"INPUT": plantation["classified"], "OUTPUT_TREES": str(out),
                                         "OUTPUT_CHM": str(chm)}, feedback=cancelling_feedback(40))
    assert not out.exists() and not chm.exists()


def test_bare_ground_gives_empty_output_with_warning(tmp_path, run_alg):
    from qgis.core import QgsProcessingFeedback
    from test_chm import write_las

    rng = np.random.default_rng(0)
    xyz = np.column_stack([500000 + rng.uniform(0, 30, 20000), 5400000 + rng.uniform(0, 30, 20000),
                           100 + rng.normal(0, 0.02, 20000)])
    src = write_las(tmp_path / "bare.laz", xyz, np.full(len(xyz), 2, np.uint8))

    class Fb(QgsProcessingFeedback):
        warnings = []

        def pushWarning(self, text):  # noqa: N802
            self.warnings.append(text)

        def reportError(self, text, fatalError=False):  # noqa: N802
            self.warnings.append(text)

    fb = Fb()
    res = run_alg("grove:palminventory", {"INPUT": src, "OUTPUT_TREES": str(tmp_path / "p.gpkg")},
                  feedback=fb)
    assert res["TREE_COUNT"] == 0
    assert any("minimum height" in w for w in fb.warnings)
    assert not any("RESOLUTION is" in w for w in fb.warnings)
    _, feats, _, _ = _trees(res["OUTPUT_TREES"])
    assert feats == []
    # a CHM coarser than the defaults were chosen on is warned about (and still runs)
    fb.warnings.clear()
    res = run_alg("grove:palminventory", {"INPUT": src, "RESOLUTION": 0.5,
                                          "OUTPUT_TREES": str(tmp_path / "p2.gpkg")}, feedback=fb)
    assert res["TREE_COUNT"] == 0
    assert any("RESOLUTION is 0.5 m" in w and "0.25 m" in w for w in fb.warnings), fb.warnings


def test_geographic_cloud_is_refused(tmp_path, run_alg):
    from qgis.core import QgsProcessingException
    from test_chm import write_las

    rng = np.random.default_rng(0)
    xyz = np.column_stack([7 + rng.uniform(0, 1e-3, 500), 48 + rng.uniform(0, 1e-3, 500),
                           rng.uniform(100, 110, 500)])
    src = write_las(tmp_path / "geo.laz", xyz, np.full(500, 2, np.uint8), epsg=4326)
    with pytest.raises(QgsProcessingException, match="geographic"):
        run_alg("grove:palminventory", {"INPUT": src, "OUTPUT_TREES": str(tmp_path / "p.gpkg")})


def test_missing_model_file_is_refused(plantation, tmp_path, run_alg):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException):
        run_alg("grove:palminventory", {"INPUT": plantation["classified"],
                                         "MODEL": str(tmp_path / "nope.json"),
                                         "OUTPUT_TREES": str(tmp_path / "p.gpkg")})


def test_parameters_for_the_classification_issue(grove_processing):
    from qgis.core import QgsApplication

    alg = QgsApplication.processingRegistry().algorithmById("grove:palminventory")
    names = {p.name(): p for p in alg.parameterDefinitions()}
    for name in ("INPUT", "RESOLUTION", "SMOOTHING_SIZE", "MIN_HEIGHT", "VOXEL_SIZE", "MODEL",
                 "OUTPUT_TREES", "OUTPUT_CROWNS", "OUTPUT_CHM"):
        assert name in names, name
    assert names["RESOLUTION"].defaultValue() == 0.25
    assert names["MIN_HEIGHT"].defaultValue() == 3.5
    assert names["VOXEL_SIZE"].defaultValue() == 0.1
    assert names["SMOOTHING_SIZE"].defaultValue() == 0          # automatic: scaled to the crowns
    assert names["MODEL"].flags() & names["OUTPUT_CROWNS"].flags()  # both optional
    from qgis.core import QgsProcessingParameterDefinition

    for alg_id in ("grove:palminventory", "grove:palminventorytiles"):
        check = QgsApplication.processingRegistry().algorithmById(alg_id).parameterDefinition("TERRAIN_CHECK")
        assert check.defaultValue() is True, alg_id
        assert check.flags() & QgsProcessingParameterDefinition.FlagAdvanced, alg_id


def test_headless(plantation, tmp_path, qgis_process_json):
    proc, out = qgis_process_json("grove:palminventory", {
        "INPUT": plantation["classified"], "OUTPUT_TREES": str(tmp_path / "palms.gpkg"),
        "VOXEL_SIZE": 0.2})
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert out["results"]["TREE_COUNT"] > 100


# ---------------------------------------------------------------------------
# models/palm_inventory.model3
# ---------------------------------------------------------------------------

def test_model_file_loads(grove_processing):
    from qgis.core import QgsProcessingModelAlgorithm

    model = QgsProcessingModelAlgorithm()
    assert model.fromFile(MODEL3)
    children = {c.algorithmId() for c in model.childAlgorithms().values()}
    assert children == {"grove:voxelfilter", "grove:csfground", "grove:canopyheight",
                        "grove:pouringtrees"}
    dests = {p.name() for p in model.destinationParameterDefinitions()}
    assert {"Canopy height model:CHM", "Detect trees by pouring:Palms",
            "Detect trees by pouring:Crowns"} <= dests
    ok, errors = model.validate() if hasattr(model, "validate") else (True, [])
    assert ok, errors
    from grove.core.trees import PALM_PARAMS

    pour = model.childAlgorithm("Detect trees by pouring")
    src = pour.parameterSources()
    assert src["MERGE_DISTANCE"][0].staticValue() == PALM_PARAMS.merge_distance
    assert src["MARKER_SCALE"][0].staticValue() == PALM_PARAMS.marker_scale
    assert PALM_PARAMS.orphan_distance > 0 and PALM_PARAMS.min_top_distance > 0
    assert src["MIN_TOP_DISTANCE"][0].staticValue() == PALM_PARAMS.min_top_distance
    assert src["ORPHAN_DISTANCE"][0].staticValue() == PALM_PARAMS.orphan_distance
    assert src["ORPHAN_DROP"][0].staticValue() == PALM_PARAMS.orphan_drop
    assert src["SHAPE_MERGE"][0].staticValue() == PALM_PARAMS.shape_merge


def test_model_runs_headless(plantation, tmp_path, qgis_process_json):
    proc, out = qgis_process_json("grove:Palm inventory (model)", {
        "INPUT": plantation["raw"], "SMOOTHING_SIZE": 0, "MIN_HEIGHT": 3.5,
        "Detect trees by pouring:Palms": str(tmp_path / "palms.gpkg"),
        "Canopy height model:CHM": str(tmp_path / "chm.tif")})
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    _, feats, xy, _ = _trees(tmp_path / "palms.gpkg")
    t = plantation["scene"].truth.trees
    m = core.match_trees(np.column_stack([t["x"], t["y"]]), xy, 2.0)
    assert m.mapping_accuracy >= 0.9
