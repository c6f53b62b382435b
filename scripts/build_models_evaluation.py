#!/usr/bin/env python3
"""Build ``models/orchard_evaluation.model3`` with the QGIS API.

The model chains the orchard map and its evaluation, editable in the
QGIS modeler:

    grove:orchardmap (UAV point cloud -> occupancy map)
        -> grove:thresholdevaluation (occupancy map vs labelled areas -> report)

Every parameter of grove:orchardmap that the model does not expose is set
to its default, read from the algorithm itself when the model is built.

Run:  .venv/bin/python scripts/build_models_evaluation.py   (regenerates the file)
"""

import os
import sys

from _model_util import start_qgis, write_model  # noqa: E402  (scripts/ is on sys.path)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODEL_PATH = os.path.join(ROOT, "models", "orchard_evaluation.model3")

#: the model's name is both its toolbox name and its id: grove:Orchard map and evaluation (model)
MODEL_NAME = "Orchard map and evaluation (model)"
MODEL_GROUP = "Evaluation"

MODEL_HELP = (
    "Makes the orchard map of a UAV point cloud (grove:orchardmap: two cloth simulations "
    "and the 5 cm Beta-posterior occupancy grid) and evaluates it against your labelled "
    "driveable and obstacle polygons (grove:thresholdevaluation): the threshold chosen "
    "by the criterion, precision, recall, F1 and ROC AUC in a self-contained HTML report, "
    "and optionally the thresholded obstacle map. Label clear areas only and leave the "
    "edges of bushes out. Open the model in the modeler to change the map's other "
    "parameters; they are set to the defaults of grove:orchardmap."
)

#: orchard-map parameters the model exposes: name -> (label, default)
EXPOSED = {
    "COARSE_SCENE": "Scene (both cloth passes)",
    "FINE_THRESHOLD": "Fine classification threshold (m)",
    "CELL_SIZE": "Cell size (m)",
}




def build_model():
    """Return the ``QgsProcessingModelAlgorithm`` chaining the orchard map and its evaluation."""
    from qgis.core import (
        QgsApplication,
        QgsProcessingDestinationParameter,
        QgsProcessingModelAlgorithm,
        QgsProcessingModelChildAlgorithm,
        QgsProcessingModelOutput,
        QgsProcessingModelParameter,
        QgsProcessingParameterEnum,
        QgsProcessingParameterFeatureSource,
        QgsProcessingParameterField,
        QgsProcessingParameterFile,
        QgsProcessingParameterNumber,
        QgsProcessingParameterString,
    )
    from qgis.core import QgsProcessingModelChildParameterSource as Src
    from qgis.PyQt.QtCore import QPointF

    try:
        from qgis.core import Qgis
        double = Qgis.ProcessingNumberParameterType.Double
        file_behavior = Qgis.ProcessingFileParameterBehavior.File
        polygon = Qgis.ProcessingSourceType.VectorPolygon
        any_field = Qgis.ProcessingFieldParameterDataType.Any
    except AttributeError:  # QGIS < 3.36
        from qgis.core import QgsProcessing

        double = QgsProcessingParameterNumber.Double
        file_behavior = QgsProcessingParameterFile.File
        polygon = QgsProcessing.TypeVectorPolygon
        any_field = QgsProcessingParameterField.Any

    registry = QgsApplication.processingRegistry()
    orchard = registry.algorithmById("grove:orchardmap")
    evaluation = registry.algorithmById("grove:thresholdevaluation")
    if orchard is None or evaluation is None:
        raise SystemExit("grove:orchardmap and grove:thresholdevaluation must be loadable")

    model = QgsProcessingModelAlgorithm(MODEL_NAME, MODEL_GROUP, "evaluation")
    model.setName(MODEL_NAME)
    model.setGroup(MODEL_GROUP)
    model.setHelpContent({"ALG_DESC": MODEL_HELP, "ALG_CREATOR": "Grove",
                          "ALG_HELP_CREATOR": "Grove"})

    x = 120.0

    def add_param(definition):
        nonlocal x
        mp = QgsProcessingModelParameter(definition.name())
        mp.setPosition(QPointF(x, 60.0))
        x += 200.0
        model.addModelParameter(definition, mp)

    add_param(QgsProcessingParameterFile(
        "INPUT", "UAV point cloud", behavior=file_behavior,
        fileFilter="LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)"))
    for name, label in EXPOSED.items():
        src = orchard.parameterDefinition(name)
        if src is None:
            raise SystemExit(f"grove:orchardmap has no parameter {name}")
        if isinstance(src, QgsProcessingParameterEnum):
            add_param(QgsProcessingParameterEnum(name, label, options=src.options(),
                                                 defaultValue=src.defaultValue()))
        else:
            add_param(QgsProcessingParameterNumber(name, label, type=double,
                                                   defaultValue=src.defaultValue()))
    add_param(QgsProcessingParameterFeatureSource(
        "LABELS", "Labelled areas (polygons)", [polygon]))
    add_param(QgsProcessingParameterField(
        "LABEL_FIELD", "Label field", parentLayerParameterName="LABELS", type=any_field))
    add_param(QgsProcessingParameterString(
        "OBSTACLE_VALUES", "Obstacle values (comma list)", defaultValue="obstacle,1"))
    add_param(QgsProcessingParameterNumber(
        "THRESHOLD", "Threshold (empty: chosen by the criterion)", type=double, optional=True))
    add_param(QgsProcessingParameterEnum(
        "CRITERION", "Criterion for choosing the threshold",
        options=["Maximum F1", "Youden's J (recall - false-positive rate)",
                 "Precision = recall (break-even)"], defaultValue=0))

    # grove:orchardmap: exposed parameters from the model, every other input at its default
    om = QgsProcessingModelChildAlgorithm("grove:orchardmap")
    om.setChildId("orchard_map")
    om.setDescription("UAV orchard map")
    om.setPosition(QPointF(420, 260))
    om.addParameterSources("INPUT", [Src.fromModelParameter("INPUT")])
    for definition in orchard.parameterDefinitions():
        name = definition.name()
        if name == "INPUT" or isinstance(definition, QgsProcessingDestinationParameter):
            continue
        if name in EXPOSED:
            om.addParameterSources(name, [Src.fromModelParameter(name)])
        elif definition.defaultValue() is not None:
            om.addParameterSources(name, [Src.fromStaticValue(definition.defaultValue())])
    out = QgsProcessingModelOutput("Occupancy map", "Occupancy map")
    out.setChildId("orchard_map")
    out.setChildOutputName("OUTPUT")
    out.setMandatory(True)
    out.setPosition(QPointF(620, 200))
    om.setModelOutputs({"Occupancy map": out})

    ev = QgsProcessingModelChildAlgorithm("grove:thresholdevaluation")
    ev.setChildId("evaluation")
    ev.setDescription("Evaluate map against labelled areas")
    ev.setPosition(QPointF(720, 420))
    ev.addParameterSources("INPUT", [Src.fromChildOutput("orchard_map", "OUTPUT")])
    ev.addParameterSources("BAND", [Src.fromStaticValue(1)])
    for name in ("LABELS", "LABEL_FIELD", "OBSTACLE_VALUES", "THRESHOLD", "CRITERION"):
        ev.addParameterSources(name, [Src.fromModelParameter(name)])
    outputs = {}
    for out_name, desc, mandatory in (("OUTPUT_HTML", "Evaluation report", True),
                                      ("OUTPUT_TABLE", "Sweep table", False),
                                      ("OUTPUT_MAP", "Obstacle map (thresholded)", False)):
        o = QgsProcessingModelOutput(desc, desc)
        o.setChildId("evaluation")
        o.setChildOutputName(out_name)
        o.setMandatory(mandatory)
        o.setPosition(QPointF(960, 380 + 60 * len(outputs)))
        outputs[desc] = o
    ev.setModelOutputs(outputs)

    model.addChildAlgorithm(om)
    model.addChildAlgorithm(ev)
    return model


def main():
    app, plugin = start_qgis()
    os.makedirs(os.path.dirname(MODEL_PATH), exist_ok=True)
    print(f"wrote {write_model(build_model(), MODEL_PATH)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
