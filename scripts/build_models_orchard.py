#!/usr/bin/env python3
"""Build ``models/orchard_map.model3`` (and ``styles/occupancy.qml``) with the QGIS API.

The model is the orchard-map recipe as a graphical model of Grove
algorithms, editable in the QGIS modeler:

    grove:csfground (coarse) -> grove:heightfilter -> grove:csfground (fine)
        -> grove:occupancygrid

It gives the same map as the one-step algorithm ``grove:orchardmap`` (which
keeps the intermediate clouds in memory instead of writing them).

Run:  .venv/bin/python scripts/build_models_orchard.py   (regenerates both files)
"""

import os
import sys

from _model_util import start_qgis, write_model  # noqa: E402  (scripts/ is on sys.path)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODEL_PATH = os.path.join(ROOT, "models", "orchard_map.model3")
STYLE_PATH = os.path.join(ROOT, "styles", "occupancy.qml")

#: the model's name is both its toolbox name and its id: grove:Orchard map (model)
MODEL_NAME = "Orchard map (model)"
MODEL_GROUP = "Orchard maps"

MODEL_HELP = (
    "The orchard-map recipe of 'Deriving precise orchard maps for unmanned ground vehicles "
    "from UAV images' as a graphical model: a coarse cloth simulation (grove:csfground, "
    "2.0 m cloth), a height filter keeping the points between -0.2 m and 6 m above the "
    "coarse cloth (grove:heightfilter), a fine cloth simulation of the kept points (0.5 m "
    "cloth, 0.2 m threshold) and the 5 cm Beta-posterior occupancy grid "
    "(grove:occupancygrid). Open it in the modeler to change or extend the chain. The "
    "one-step algorithm grove:orchardmap computes the same map faster, without writing "
    "the intermediate clouds."
)




def build_model():
    """Return the ``QgsProcessingModelAlgorithm`` of the orchard-map chain."""
    from qgis.core import (
        QgsProcessingModelAlgorithm,
        QgsProcessingModelChildAlgorithm,
        QgsProcessingModelOutput,
        QgsProcessingModelParameter,
        QgsProcessingParameterEnum,
        QgsProcessingParameterFile,
        QgsProcessingParameterNumber,
    )
    from qgis.core import QgsProcessingModelChildParameterSource as Src
    from qgis.PyQt.QtCore import QPointF

    try:
        from qgis.core import Qgis
        double = Qgis.ProcessingNumberParameterType.Double
        file_behavior = Qgis.ProcessingFileParameterBehavior.File
    except AttributeError:  # QGIS < 3.36
        double = QgsProcessingParameterNumber.Double
        file_behavior = QgsProcessingParameterFile.File

    model = QgsProcessingModelAlgorithm(MODEL_NAME, MODEL_GROUP, "orchardmaps")
    model.setName(MODEL_NAME)
    model.setGroup(MODEL_GROUP)
    model.setHelpContent({"ALG_DESC": MODEL_HELP, "ALG_CREATOR": "Grove",
                          "ALG_HELP_CREATOR": "Grove"})

    y = 60.0

    def add_param(definition, x):
        nonlocal y
        mp = QgsProcessingModelParameter(definition.name())
        mp.setPosition(QPointF(x, y))
        model.addModelParameter(definition, mp)

    add_param(QgsProcessingParameterFile(
        "INPUT", "UAV point cloud", behavior=file_behavior,
        fileFilter="LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)"), 120)
    add_param(QgsProcessingParameterEnum(
        "COARSE_SCENE", "Scene (both passes)", options=["Steep slope", "Relief", "Flat"],
        defaultValue=1), 320)
    numbers = [
        ("COARSE_RESOLUTION", "Coarse cloth resolution (m)", 2.0),
        ("BELOW_TOLERANCE", "Tolerance below the coarse cloth (m)", 0.2),
        ("MAX_HEIGHT", "Maximum height above ground (m)", 6.0),
        ("FINE_RESOLUTION", "Fine cloth resolution (m)", 0.5),
        ("FINE_THRESHOLD", "Fine classification threshold (m)", 0.2),
        ("CELL_SIZE", "Cell size (m)", 0.05),
    ]
    for i, (name, label, default) in enumerate(numbers):
        add_param(QgsProcessingParameterNumber(name, label, type=double, defaultValue=default),
                  520 + 200 * i)
    add_param(QgsProcessingParameterEnum(
        "PRIOR", "Prior", options=["Data-driven (from the cloud)", "Uniform Beta(1, 1)"],
        defaultValue=0), 1720)

    def child(alg_id, child_id, description, sources, x, yy):
        c = QgsProcessingModelChildAlgorithm(alg_id)
        c.setChildId(child_id)
        c.setDescription(description)
        c.setPosition(QPointF(x, yy))
        for name, src in sources.items():
            c.addParameterSources(name, [src])
        return c

    def param(name, default):
        # an expression rather than a plain link, so that a model parameter left
        # unset (qgis_process, scripts) falls back to the recipe's default
        # instead of the child algorithm's own default
        return Src.fromExpression(f"coalesce(@{name}, {default!r})")

    coarse = child("grove:csfground", "coarse_csf", "Coarse cloth simulation", {
        "INPUT": Src.fromModelParameter("INPUT"),
        "SCENE": param("COARSE_SCENE", 1),
        "CLOTH_RESOLUTION": param("COARSE_RESOLUTION", 2.0),
        "CLASS_THRESHOLD": Src.fromStaticValue(0.5),
        "ITERATIONS": Src.fromStaticValue(500),
        "TIME_STEP": Src.fromStaticValue(0.65),
        "SLOPE_SMOOTHING": Src.fromStaticValue(False),
        "OUTPUT": Src.fromStaticValue("TEMPORARY_OUTPUT"),
    }, 320, 260)
    hfilter = child("grove:heightfilter", "height_filter", "Height filter", {
        "INPUT": Src.fromChildOutput("coarse_csf", "OUTPUT"),
        "MIN_HEIGHT": Src.fromExpression("-1.0 * coalesce(@BELOW_TOLERANCE, 0.2)"),
        "MAX_HEIGHT": param("MAX_HEIGHT", 6.0),
        "ACTION": Src.fromStaticValue(0),
        "OUTPUT": Src.fromStaticValue("TEMPORARY_OUTPUT"),
    }, 520, 400)
    fine = child("grove:csfground", "fine_csf", "Fine cloth simulation", {
        "INPUT": Src.fromChildOutput("height_filter", "OUTPUT"),
        "SCENE": param("COARSE_SCENE", 1),
        "CLOTH_RESOLUTION": param("FINE_RESOLUTION", 0.5),
        "CLASS_THRESHOLD": param("FINE_THRESHOLD", 0.2),
        "ITERATIONS": Src.fromStaticValue(500),
        "TIME_STEP": Src.fromStaticValue(0.65),
        "SLOPE_SMOOTHING": Src.fromStaticValue(False),
        "OUTPUT": Src.fromStaticValue("TEMPORARY_OUTPUT"),
    }, 720, 540)
    grid = child("grove:occupancygrid", "occupancy", "Occupancy grid (Beta posterior)", {
        "INPUT": Src.fromChildOutput("fine_csf", "OUTPUT"),
        "CELL_SIZE": param("CELL_SIZE", 0.05),
        "GROUND_CLASSES": Src.fromStaticValue("2"),
        "IGNORE_CLASSES": Src.fromStaticValue("7,18"),
        "PRIOR": param("PRIOR", 0),
        "ALPHA": Src.fromStaticValue(1.0),
        "BETA": Src.fromStaticValue(1.0),
        "FREE_THRESH": Src.fromStaticValue(0.196),
        "OCCUPIED_THRESH": Src.fromStaticValue(0.65),
    }, 920, 680)

    outputs = {}
    for out_name, desc, mandatory in (("OUTPUT", "Occupancy map", True),
                                      ("OUTPUT_COUNTS", "Counts (n, k, posterior std)", False),
                                      ("OUTPUT_ROS", "ROS map (map_server YAML)", False)):
        o = QgsProcessingModelOutput(desc, desc)
        o.setChildId("occupancy")
        o.setChildOutputName(out_name)
        o.setMandatory(mandatory)
        o.setPosition(QPointF(1120, 680 + 60 * len(outputs)))
        outputs[desc] = o
    grid.setModelOutputs(outputs)
    fine.setDependencies([])
    for c in (coarse, hfilter, fine, grid):
        model.addChildAlgorithm(c)
    return model


def build_style(path=STYLE_PATH):
    """Write the occupancy style: grey ramp white (0) to black (1), unknown (nodata) amber."""
    import tempfile

    import numpy as np
    from osgeo import gdal
    from qgis.core import QgsContrastEnhancement, QgsRasterLayer, QgsSingleBandGrayRenderer

    tmp = os.path.join(tempfile.mkdtemp(), "ramp.tif")
    ds = gdal.GetDriverByName("GTiff").Create(tmp, 4, 4, 1, gdal.GDT_Float32)
    ds.SetGeoTransform((0, 1, 0, 4, 0, -1))
    band = ds.GetRasterBand(1)
    band.SetNoDataValue(float("nan"))
    band.WriteArray(np.linspace(0, 1, 16, dtype=np.float32).reshape(4, 4))
    ds = None
    layer = QgsRasterLayer(tmp, "occupancy")
    renderer = QgsSingleBandGrayRenderer(layer.dataProvider(), 1)
    renderer.setGradient(QgsSingleBandGrayRenderer.WhiteToBlack)
    ce = QgsContrastEnhancement(layer.dataProvider().dataType(1))
    ce.setContrastEnhancementAlgorithm(QgsContrastEnhancement.StretchToMinimumMaximum)
    ce.setMinimumValue(0.0)
    ce.setMaximumValue(1.0)
    renderer.setContrastEnhancement(ce)
    from qgis.PyQt.QtGui import QColor

    renderer.setNodataColor(QColor("#f6d58e"))   # unknown cells: see build_styles.UNKNOWN
    layer.setRenderer(renderer)
    message, ok = layer.saveNamedStyle(path)
    if not ok:
        raise SystemExit(f"could not write {path}: {message}")
    return path


def main():
    app, plugin = start_qgis()
    os.makedirs(os.path.dirname(MODEL_PATH), exist_ok=True)
    print(f"wrote {write_model(build_model(), MODEL_PATH)}")
    if "--style" in sys.argv:
        print(f"wrote {build_style()}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
