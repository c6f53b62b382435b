"""models/palm_inventory.model3 (voxel filter -> CSF -> CHM -> pouring) and
models/palm_inventory_classified.model3 (voxel filter -> multi-scale classifier ->
CHM of the palm class -> pouring), built by scripts/build_models_trees.py."""

import os

import numpy as np
import palmfactory
import pytest
from grove import core, synthetic

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PALM_MODEL3 = os.path.join(ROOT, "models", "palm_inventory.model3")
CLASSIFIED_MODEL3 = os.path.join(ROOT, "models", "palm_inventory_classified.model3")
CLASSIFIED_ID = "grove:Palm inventory with a trained classifier (model)"
DENSITY = 60.0


def _load(path):
    from qgis.core import QgsProcessingModelAlgorithm

    model = QgsProcessingModelAlgorithm()
    assert model.fromFile(path), path
    ok, errors = model.validate() if hasattr(model, "validate") else (True, [])
    assert ok, errors
    return model


def _source(model, child, param):
    return model.childAlgorithm(child).parameterSources()[param][0]


def _assert_help(model):
    help_ = model.helpContent()
    assert help_.get("ALG_DESC")
    missing = [p.name() for p in model.parameterDefinitions() if not help_.get(p.name())]
    assert not missing, missing


def _assert_palm_pouring(model):
    from grove.algorithms._params import pouring_defaults
    from grove.core.trees import PALM_PARAMS

    PALM_DEFAULTS = pouring_defaults(PALM_PARAMS)

    from grove.algorithms._params import POURING_NAMES

    src = _source(model, "Detect trees by pouring", "INPUT")
    assert (src.outputChildId(), src.outputName()) == ("Canopy height model", "OUTPUT_CHM")
    # every pouring parameter at the palm value of grove:palminventory (PALM_PARAMS)
    for name in POURING_NAMES:
        if name in ("SMOOTHING_SIZE", "MIN_HEIGHT"):
            continue
        assert _source(model, "Detect trees by pouring", name).staticValue() == PALM_DEFAULTS[name], name
    # and the smoothing choice, a list parameter outside POURING_NAMES
    from grove.core.trees.pouring import parse_smoothing_choices

    choices = _source(model, "Detect trees by pouring", "SMOOTHING_CHOICES").staticValue()
    assert parse_smoothing_choices(choices) == PALM_PARAMS.smoothing_choices
    assert _source(model, "Detect trees by pouring", "RAY_CORRECTION").staticValue() \
        == PALM_PARAMS.ray_correction
    for name in ("SMOOTHING_SIZE", "MIN_HEIGHT"):      # model parameters with the palm defaults
        assert _source(model, "Detect trees by pouring", name).parameterName() == name
        assert model.parameterDefinition(name).defaultValue() == PALM_DEFAULTS[name]
    assert PALM_DEFAULTS["SMOOTHING_SIZE"] == 0                 # automatic
    assert PALM_DEFAULTS["MARKER_SCALE"] > 0 and PALM_DEFAULTS["SHAPE_MERGE"] > 0
    dests = {p.name() for p in model.destinationParameterDefinitions()}
    assert {"Canopy height model:CHM", "Detect trees by pouring:Palms",
            "Detect trees by pouring:Crowns"} <= dests


def test_palm_inventory_model_starts_with_voxel_filter(grove_processing):
    model = _load(PALM_MODEL3)
    children = {c.algorithmId() for c in model.childAlgorithms().values()}
    assert children == {"grove:voxelfilter", "grove:csfground", "grove:canopyheight",
                        "grove:pouringtrees"}
    assert model.parameterDefinition("VOXEL_SIZE").defaultValue() == 0.1
    assert _source(model, "Voxel filter", "INPUT").parameterName() == "INPUT"
    assert _source(model, "Voxel filter", "VOXEL_SIZE").parameterName() == "VOXEL_SIZE"
    src = _source(model, "Classify ground", "INPUT")
    assert (src.outputChildId(), src.outputName()) == ("Voxel filter", "OUTPUT")
    src = _source(model, "Canopy height model", "INPUT")
    assert (src.outputChildId(), src.outputName()) == ("Classify ground", "OUTPUT")
    assert _source(model, "Canopy height model", "DSM_CLASSES").staticValue() == ""
    _assert_palm_pouring(model)
    _assert_help(model)


def test_classified_model_mirrors_palminventory(grove_processing):
    from qgis.core import QgsApplication

    model = _load(CLASSIFIED_MODEL3)
    assert model.name() == "Palm inventory with a trained classifier (model)"
    children = {c.algorithmId() for c in model.childAlgorithms().values()}
    assert children == {"grove:voxelfilter", "grove:classifymultiscale", "grove:canopyheight",
                        "grove:pouringtrees"}
    assert {p.name() for p in model.parameterDefinitions()} >= {
        "INPUT", "MODEL", "VOXEL_SIZE", "SMOOTHING_SIZE", "MIN_HEIGHT"}
    assert not model.parameterDefinition("MODEL").flags() & 8   # not optional
    assert model.parameterDefinition("VOXEL_SIZE").defaultValue() == 0.1
    src = _source(model, "Classify points", "INPUT")
    assert (src.outputChildId(), src.outputName()) == ("Voxel filter", "OUTPUT")
    assert _source(model, "Classify points", "MODEL").parameterName() == "MODEL"
    assert _source(model, "Classify points", "CLEAN_CLASS").staticValue() == core.classes.GROUND
    assert _source(model, "Classify points", "MIN_CLUSTER_EXTENT").staticValue() == 0.5
    src = _source(model, "Canopy height model", "INPUT")
    assert (src.outputChildId(), src.outputName()) == ("Classify points", "OUTPUT")
    chm = {k: _source(model, "Canopy height model", k).staticValue()
           for k in ("GROUND_CLASSES", "DSM_CLASSES", "EXCLUDE_CLASSES", "RESOLUTION")}
    assert chm == {"GROUND_CLASSES": str(core.classes.GROUND), "DSM_CLASSES": str(core.classes.PALM),
                   "EXCLUDE_CLASSES": "7,18", "RESOLUTION": 0.25}
    _assert_palm_pouring(model)
    _assert_help(model)
    assert QgsApplication.processingRegistry().algorithmById(CLASSIFIED_ID) is not None


@pytest.fixture(scope="module")
def palm_classifier(tmp_path_factory):
    """A random forest trained on one generated plantation, thinned as the model does."""
    folder = tmp_path_factory.mktemp("palm_models")
    return palmfactory.train_palm_model(folder / "palms.json", (61,))


def test_classified_model_runs_headless(palm_classifier, tmp_path, qgis_process_json):
    from osgeo import gdal

    scene = synthetic.make_plantation(synthetic.PlantationScene(size_x=70, size_y=70, density=DENSITY),
                                 seed=62)
    # no classes in the file: ground and palms come from the classifier alone
    src = synthetic.write_scene_las(scene, str(tmp_path / "plantation.laz"), classify_truth=False)
    t = scene.truth.trees
    palms = t["species"] == "palm"
    assert palms.sum() >= 40 and (~palms).sum() >= 8      # broadleaf trees to be fooled by
    palms_out, chm_out = tmp_path / "palms.gpkg", tmp_path / "chm.tif"
    proc, res = qgis_process_json(CLASSIFIED_MODEL3, {
        "INPUT": src, "MODEL": palm_classifier, "VOXEL_SIZE": 0.1,
        "Detect trees by pouring:Palms": palms_out, "Canopy height model:CHM": chm_out},
        timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert res["results"]["Detect trees by pouring:Palms"] == str(palms_out)
    tops = palmfactory.read_points(palms_out)
    n_palms = int(palms.sum())
    m = core.match_trees(np.c_[t["x"][palms], t["y"][palms]], tops, 2.0)
    broadleaf = core.match_trees(np.c_[t["x"][~palms], t["y"][~palms]], tops, 2.0)
    print(f"\n{len(tops)} tops: {m.detected} of {n_palms} palms, commission {m.commission}, "
          f"{broadleaf.detected} of {(~palms).sum()} broadleaf trees detected")
    # (seen with the palm values of PALM_PARAMS: 72 tops, 58 of 58 palms; grove:palminventory
    # with the same classifier: 67 tops, 58 palms, 2 of 14 broadleaf trees -- the model lacks
    # its filter of "ground" high above the local ground, see the model's help.  The former
    # fixed 20 px smoothing gave 65 / 61 tops: on a surface of the palm class only, the
    # automatic palm values split a few large crowns (the extra tops are 17-34 m^2 crowns).)
    assert m.detected >= 0.95 * n_palms                   # the palms are found
    assert abs(len(tops) - n_palms) <= 0.25 * n_palms     # and about as many tops as palms
    assert broadleaf.detected < (~palms).sum() / 2        # broadleaf trees mostly not
    # the surface is the palm class only: the broadleaf crowns are (almost) bare
    ds = gdal.Open(str(chm_out))
    x0, dx, _, y0, _, dy = ds.GetGeoTransform()
    band = ds.GetRasterBand(1).ReadAsArray()
    col = ((t["x"] - x0) / dx).astype(int)
    row = ((t["y"] - y0) / dy).astype(int)
    inside = (row >= 0) & (row < band.shape[0]) & (col >= 0) & (col < band.shape[1])
    at_top = np.where(inside, band[np.clip(row, 0, band.shape[0] - 1),
                                   np.clip(col, 0, band.shape[1] - 1)], np.nan)
    assert np.nanmedian(at_top[~palms]) < 1.0
    assert np.nanmedian(at_top[palms]) > 3.5
