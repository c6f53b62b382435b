#!/usr/bin/env python3
"""Regenerate the tree workflow's graphical model and layer styles.

Writes, with the QGIS Python API (so the files are exactly what QGIS reads):

- ``models/palm_inventory.model3``: Voxel-grid subsampling (0.1 m) ->
  Classify ground (CSF) -> Canopy height model -> Detect trees by pouring,
  with the palm defaults;
- ``models/palm_inventory_classified.model3``: Voxel-grid subsampling ->
  Classify points by multi-scale dimensionality (a model of
  grove:trainmultiscale, small ground clusters removed) -> Canopy height
  model from the palm class (5) over the classified ground (2) -> Detect
  trees by pouring: ``grove:palminventory`` with a MODEL;
- ``styles/chm.qml`` (height ramp), ``styles/tree_tops.qml`` (tops: circles as wide
  as the crown diameter, in metres), ``styles/crowns.qml`` (outlines) and
  ``styles/accuracy_status.qml`` (detected / omission / commission).

Run with the project's Python: ``.venv/bin/python scripts/build_models_trees.py``.
"""

import os
import sys
import tempfile

from _model_util import ModelBuilder, start_qgis, write_model  # noqa: E402  (scripts/ is on sys.path)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = os.path.join(ROOT, "models")
STYLES = os.path.join(ROOT, "styles")

#: CHM colour ramp: (height m, colour, label)
CHM_RAMP = [(0.0, "#f7f4e9", "0 m"), (1.0, "#e4efb4", "1 m"), (3.5, "#a8d98a", "3.5 m"),
            (7.0, "#5fb866", "7 m"), (11.0, "#2b8c4a", "11 m"), (15.0, "#0f5f32", "15 m"),
            (20.0, "#033b1f", "20 m"), (30.0, "#011a0d", "30 m")]
STATUS = [("detected", "#1a9641", "Detected (matched)", "circle"),
          ("omission", "#d7191c", "Omission (reference not found)", "circle"),
          ("commission", "#2c7bb6", "Commission (false detection)", "cross2")]




def _enum(scoped_name, member, legacy_owner, legacy_name):
    """A QGIS enum value for 3.22 (legacy name) and QGIS 4 (scoped ``Qgis`` enum)."""
    from qgis.core import Qgis

    enum = getattr(Qgis, scoped_name, None)
    if enum is not None and hasattr(enum, member):
        return getattr(enum, member)
    return getattr(legacy_owner, legacy_name)


#: Grove's class codes used with a classifier (grove.core.classes.GROUND / PALM_CLASS)
GROUND_CLASS = 2
PALM_CLASS = 5

PARAM_HELP = {
    "INPUT": "UAV point cloud (.las/.laz) in a projected CRS (metres).",
    "VOXEL_SIZE": (
        "Voxel edge (m, default 0.1 as in the paper): the cloud is first thinned to one real "
        "point per voxel (Voxel-grid subsampling), for an even density and faster steps. It "
        "must be positive; the thinned cloud goes to a temporary file."),
    "SMOOTHING_SIZE": (
        "Gaussian window in metres (sigma = window / 6); 0 (default) = automatic, sigma = 0.12 "
        "times the crown spacing estimated from the canopy height model, as in 'Palm inventory "
        "from a UAV point cloud'; 5 m (20 px at 0.25 m) was the paper's palm setting."),
    "MIN_HEIGHT": "Lowest tree top and crown cell (m).",
    "Detect trees by pouring:Palms": (
        "Palm tops (points) with tree_id, height (m), crown_area (m²), crown_diameter (m) and "
        "rays_corrected."),
    "Detect trees by pouring:Crowns": "Crown outlines (polygons) with the same attributes.",
    "Canopy height model:CHM": "Canopy height above the terrain (GeoTIFF, 0.25 m cells).",
}


def _new_model(name, help_content):
    from qgis.core import QgsProcessingModelAlgorithm

    model = QgsProcessingModelAlgorithm(name, "Trees", "trees")
    model.setHelpContent(dict(help_content, ALG_CREATOR="Grove"))
    return model


def _common_params(b, with_model):
    from grove.algorithms import _compat
    from qgis.core import QgsProcessingParameterFile, QgsProcessingParameterNumber

    b.param(QgsProcessingParameterFile(
        "INPUT", "Input point cloud", behavior=_compat.FILE_BEHAVIOR_FILE,
        fileFilter="LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)"))
    if with_model:
        b.param(QgsProcessingParameterFile(
            "MODEL", "Trained point classifier (.json)", behavior=_compat.FILE_BEHAVIOR_FILE,
            fileFilter="Grove model (*.json)"))
    b.param(QgsProcessingParameterNumber(
        "VOXEL_SIZE", "Voxel size (m)", type=_compat.NUMBER_DOUBLE, defaultValue=0.1))
    from grove.core.trees import PALM_PARAMS

    b.param(QgsProcessingParameterNumber(
        "SMOOTHING_SIZE", "Gaussian smoothing window (m; 0 = automatic)", type=_compat.NUMBER_DOUBLE,
        defaultValue=PALM_PARAMS.smoothing_window, minValue=0.0))
    b.param(QgsProcessingParameterNumber(
        "MIN_HEIGHT", "Minimum tree height (m)", type=_compat.NUMBER_DOUBLE, defaultValue=3.5))


def _voxel_child(b):
    from qgis.core import QgsProcessingModelChildParameterSource as Src

    b.child("grove:voxelfilter", "Voxel filter", 420.0, 80.0, {
        "INPUT": Src.fromModelParameter("INPUT"),
        "VOXEL_SIZE": Src.fromModelParameter("VOXEL_SIZE"),
    })


def _chm_and_pouring_children(b, source_child, dsm_classes, y0):
    from grove.algorithms._params import POURING_PARAMS, pouring_defaults
    from grove.core.trees import PALM_PARAMS
    from grove.core.trees.pouring import format_smoothing_choices
    from qgis.core import QgsProcessingModelChildParameterSource as Src

    # every pouring parameter at the palm value: the model mirrors grove:palminventory
    PALM_DEFAULTS = pouring_defaults(PALM_PARAMS)

    b.child("grove:canopyheight", "Canopy height model", 420.0, y0, {
        "INPUT": Src.fromChildOutput(source_child, "OUTPUT"),
        "RESOLUTION": Src.fromStaticValue(0.25),
        "GROUND_CLASSES": Src.fromStaticValue(str(GROUND_CLASS)),
        "EXCLUDE_CLASSES": Src.fromStaticValue("7,18"),
        "DSM_CLASSES": Src.fromStaticValue(dsm_classes),
        "DTM_METHOD": Src.fromStaticValue(0),
    }, {"CHM": ("OUTPUT_CHM", "Canopy height model")})
    pouring = {name: Src.fromStaticValue(PALM_DEFAULTS[name])
               for name, _label, _default, _min, _adv, _field in POURING_PARAMS}
    pouring.update({
        "INPUT": Src.fromChildOutput("Canopy height model", "OUTPUT_CHM"),
        "BAND": Src.fromStaticValue(1),
        "SMOOTHING_SIZE": Src.fromModelParameter("SMOOTHING_SIZE"),
        "MIN_HEIGHT": Src.fromModelParameter("MIN_HEIGHT"),
        "RAY_CORRECTION": Src.fromStaticValue(PALM_PARAMS.ray_correction),
        "SMOOTHING_CHOICES": Src.fromStaticValue(format_smoothing_choices(PALM_PARAMS.smoothing_choices)),
    })
    b.child("grove:pouringtrees", "Detect trees by pouring", 420.0, y0 + 150.0, pouring,
            {"Palms": ("OUTPUT_TREES", "Palms"), "Crowns": ("OUTPUT_CROWNS", "Crowns")})


def build_model(path):
    """``palm_inventory.model3``: voxel filter -> CSF -> CHM -> pouring."""
    from qgis.core import QgsProcessingModelChildParameterSource as Src

    model = _new_model("Palm inventory (model)", dict(PARAM_HELP, ALG_DESC=(
        "The palm inventory as a graphical model, to open and adapt in the modeler: "
        "Voxel-grid subsampling (0.1 m, as in the paper) -> Classify ground (cloth "
        "simulation, 2 m, class threshold 0.3 m) -> Canopy height model (0.25 m, TIN) -> "
        "Detect trees by pouring with the palm values of 'Palm inventory from a UAV point "
        "cloud' (smoothing and windows scaled to the crown spacing estimated from the canopy "
        "height model, round-union merging, blob markers; the positions on the canopy height "
        "model, not on canopy plus terrain as in the algorithm). Unlike "
        "'Palm inventory from a UAV point cloud' it always reclassifies the ground and "
        "writes the thinned and the classified cloud to temporary files. With a trained "
        "point classifier use 'Palm inventory with a trained classifier (model)'.")))
    b = ModelBuilder(model)
    _common_params(b, with_model=False)
    _voxel_child(b)
    b.child("grove:csfground", "Classify ground", 420.0, 230.0, {
        "INPUT": Src.fromChildOutput("Voxel filter", "OUTPUT"),
        "SCENE": Src.fromStaticValue(1),
        "CLOTH_RESOLUTION": Src.fromStaticValue(2.0),
        "CLASS_THRESHOLD": Src.fromStaticValue(0.3),
        "ITERATIONS": Src.fromStaticValue(500),
        "TIME_STEP": Src.fromStaticValue(0.65),
        "SLOPE_SMOOTHING": Src.fromStaticValue(False),
    })
    _chm_and_pouring_children(b, "Classify ground", "", 380.0)
    return write_model(model, path)


def build_classified_model(path):
    """``palm_inventory_classified.model3``: voxel filter -> classifier -> CHM of the
    palm class -> pouring (grove:palminventory with MODEL)."""
    from qgis.core import QgsProcessingModelChildParameterSource as Src

    model = _new_model("Palm inventory with a trained classifier (model)", dict(
        PARAM_HELP,
        ALG_DESC=(
            "The palm inventory with a trained point classifier as a graphical model, to "
            "open and adapt in the modeler; the steps of 'Palm inventory from a UAV point "
            "cloud' with a Model: Voxel-grid subsampling (0.1 m, as in the paper) -> "
            "Classify points by multi-scale dimensionality (every point becomes ground 2, "
            "low vegetation 3, other vegetation 4 or palm 5; ground clusters smaller than "
            "0.5 m are handed to the next best class) -> Canopy height model (0.25 m, TIN) "
            "with the classified ground (class 2) as terrain and only the palm class (5) as "
            "surface, so undergrowth and broadleaf trees stay at height 0 -> Detect trees "
            "by pouring with the palm values of 'Palm inventory from a UAV point cloud' "
            "(smoothing and windows scaled to the crown spacing estimated from the canopy "
            "height model, round-union merging, blob markers). The thinned and the "
            "classified clouds go to temporary files. Unlike the algorithm, the model does "
            "not drop 'ground' points lying more than 1.5 m above the lowest ground nearby "
            "(misclassified crown points), so a poor classifier can lift the terrain "
            "locally: check the classified cloud with 'Voxel filter and classify (model)' "
            "when heights look too low."),
        MODEL=(
            "The multi-scale classifier (.json, a random forest also needs its .npz beside "
            "it) from 'Train multi-scale point classifier' (grove:trainmultiscale), trained "
            "with Grove's codes: ground 2 and palm 5 (other classes, e.g. 3 low and 4 other "
            "vegetation, are left out of the canopy). Train it on clouds thinned with the "
            "same voxel size."),
    ))
    b = ModelBuilder(model)
    _common_params(b, with_model=True)
    _voxel_child(b)
    b.child("grove:classifymultiscale", "Classify points", 420.0, 230.0, {
        "INPUT": Src.fromChildOutput("Voxel filter", "OUTPUT"),
        "MODEL": Src.fromModelParameter("MODEL"),
        "SMOOTHING": Src.fromStaticValue(1.0),
        "CLEAN_CLASS": Src.fromStaticValue(GROUND_CLASS),
        "MIN_CLUSTER_EXTENT": Src.fromStaticValue(0.5),
        "CLUSTER_DISTANCE": Src.fromStaticValue(0.0),
        "CORE_SPACING": Src.fromStaticValue(0.0),
    })
    _chm_and_pouring_children(b, "Classify points", str(PALM_CLASS), 380.0)
    return write_model(model, path)


def _save_style(layer, path):
    tmp = path + ".tmp.qml"
    msg, ok = layer.saveNamedStyle(tmp)
    if not ok:
        raise SystemExit(f"Could not write the style {path}: {msg}")
    os.replace(tmp, path)


def build_chm_style(path):
    import numpy as np
    from grove import core
    from qgis.core import (
        QgsColorRampShader,
        QgsRasterLayer,
        QgsRasterShader,
        QgsSingleBandPseudoColorRenderer,
    )
    from qgis.PyQt.QtGui import QColor

    with tempfile.TemporaryDirectory() as d:
        tif = os.path.join(d, "chm.tif")
        core.write_geotiff(tif, [np.zeros((4, 4), np.float32)], core.GridSpec(0, 4, 1, 4, 4),
                           "EPSG:32632", nodata=-9999.0)
        layer = QgsRasterLayer(tif, "chm")
        ramp = QgsColorRampShader(CHM_RAMP[0][0], CHM_RAMP[-1][0])
        ramp.setColorRampType(_enum("ShaderInterpolationMethod", "Linear", QgsColorRampShader,
                                    "Interpolated"))
        ramp.setColorRampItemList([QgsColorRampShader.ColorRampItem(v, QColor(c), lab)
                                   for v, c, lab in CHM_RAMP])
        shader = QgsRasterShader()
        shader.setRasterShaderFunction(ramp)
        renderer = QgsSingleBandPseudoColorRenderer(layer.dataProvider(), 1, shader)
        renderer.setClassificationMin(CHM_RAMP[0][0])
        renderer.setClassificationMax(CHM_RAMP[-1][0])
        layer.setRenderer(renderer)
        _save_style(layer, path)


def _memory_layer(kind, fields):
    from qgis.core import QgsVectorLayer

    spec = "&".join(f"field={n}:{t}" for n, t in fields)
    return QgsVectorLayer(f"{kind}?crs=EPSG:32632&{spec}", "tmp", "memory")


def build_tops_style(path):
    from qgis.core import (
        QgsMarkerSymbol,
        QgsProperty,
        QgsSimpleMarkerSymbolLayer,
        QgsSingleSymbolRenderer,
        QgsSymbolLayer,
        QgsUnitTypes,
    )
    from qgis.PyQt.QtGui import QColor

    layer = _memory_layer("Point", [("tree_id", "integer"), ("height", "double"),
                                    ("crown_area", "double"), ("crown_diameter", "double")])
    symbol = QgsMarkerSymbol()
    symbol.deleteSymbolLayer(0)
    ring = QgsSimpleMarkerSymbolLayer()
    ring.setShape(_enum("MarkerShape", "Circle", QgsSimpleMarkerSymbolLayer, "Circle"))
    ring.setColor(QColor(230, 85, 13, 70))
    ring.setStrokeColor(QColor("#a63603"))
    ring.setStrokeWidth(0.3)
    # the circle is the crown: its diameter (a marker's size) is the crown diameter,
    # an attribute in metres, drawn in metres on the map whatever the CRS's units
    ring.setSizeUnit(_enum("RenderUnit", "MetersInMapUnits", QgsUnitTypes, "RenderMetersInMapUnits"))
    ring.setSize(6.0)
    size_key = QgsSymbolLayer.Property.Size if hasattr(getattr(QgsSymbolLayer, "Property", None), "Size") \
        else QgsSymbolLayer.PropertySize
    ring.setDataDefinedProperty(size_key, QgsProperty.fromExpression('coalesce("crown_diameter", 6)'))
    symbol.appendSymbolLayer(ring)
    dot = QgsSimpleMarkerSymbolLayer()
    dot.setColor(QColor("#e6550d"))
    dot.setStrokeColor(QColor("#ffffff"))
    dot.setStrokeWidth(0.3)
    dot.setSize(2.2)
    symbol.appendSymbolLayer(dot)
    layer.setRenderer(QgsSingleSymbolRenderer(symbol))
    _save_style(layer, path)


def build_crowns_style(path):
    from qgis.core import (
        QgsFillSymbol,
        QgsSimpleLineSymbolLayer,
        QgsSingleSymbolRenderer,
    )
    from qgis.PyQt.QtGui import QColor

    layer = _memory_layer("Polygon", [("tree_id", "integer"), ("height", "double"),
                                      ("crown_area", "double"), ("crown_diameter", "double")])
    symbol = QgsFillSymbol()
    symbol.deleteSymbolLayer(0)
    for colour, width in (("#1b1b1b", 0.7), ("#ffffff", 0.3)):
        line = QgsSimpleLineSymbolLayer(QColor(colour), width)
        symbol.appendSymbolLayer(line)
    layer.setRenderer(QgsSingleSymbolRenderer(symbol))
    _save_style(layer, path)


def build_status_style(path):
    from qgis.core import (
        QgsCategorizedSymbolRenderer,
        QgsMarkerSymbol,
        QgsRendererCategory,
    )

    layer = _memory_layer("Point", [("source", "string"), ("status", "string")])
    cats = []
    for value, colour, label, shape in STATUS:
        sym = QgsMarkerSymbol.createSimple({
            "name": shape, "color": colour, "outline_color": "#ffffff" if shape == "circle" else colour,
            "outline_width": "0.3" if shape == "circle" else "0.6", "size": "3.0" if shape == "circle" else "3.4"})
        cats.append(QgsRendererCategory(value, sym, label))
    layer.setRenderer(QgsCategorizedSymbolRenderer("status", cats))
    _save_style(layer, path)


def main():
    app, plugin = start_qgis()
    os.makedirs(MODELS, exist_ok=True)
    os.makedirs(STYLES, exist_ok=True)
    print(build_model(os.path.join(MODELS, "palm_inventory.model3")))
    print(build_classified_model(os.path.join(MODELS, "palm_inventory_classified.model3")))
    for name, fn in (("chm.qml", build_chm_style), ("tree_tops.qml", build_tops_style),
                     ("crowns.qml", build_crowns_style), ("accuracy_status.qml", build_status_style)):
        path = os.path.join(STYLES, name)
        fn(path)
        print(path)
    plugin.unload()
    return 0


if __name__ == "__main__":
    sys.exit(main())
