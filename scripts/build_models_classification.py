#!/usr/bin/env python3
"""Regenerate the classification workflow's graphical model.

Writes, with the QGIS Python API (so the file is exactly what QGIS reads):

- ``models/classify_multiscale.model3``: Voxel-grid subsampling (0.1 m, as
  in the palm paper) -> Classify points by multi-scale dimensionality (with
  small ground clusters removed).  Parameters: the cloud, the model file,
  the voxel size and the minimum ground cluster extent.

Run with the project's Python: ``.venv/bin/python scripts/build_models_classification.py``.
"""

import os

from _model_util import ModelBuilder, start_qgis, write_model  # noqa: E402  (scripts/ is on sys.path)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODELS = os.path.join(ROOT, "models")
MODEL_FILE = "classify_multiscale.model3"




def build_model(path):
    from grove.algorithms import _compat
    from qgis.core import (
        QgsProcessingModelAlgorithm,
        QgsProcessingParameterFile,
        QgsProcessingParameterNumber,
    )
    from qgis.core import QgsProcessingModelChildParameterSource as Src

    model = QgsProcessingModelAlgorithm("Voxel filter and classify (model)", "Classification",
                                        "classification")
    model.setHelpContent({
        "ALG_DESC": (
            "The palm paper's preparation of a cloud as a graphical model, to open and adapt "
            "in the modeler: Voxel-grid subsampling (one real point per voxel, 0.1 m) -> "
            "Classify points by multi-scale dimensionality with a model from 'Train "
            "multi-scale point classifier', removing ground clusters smaller than 0.5 m. The "
            "thinned cloud goes to a temporary file; the output is the classified, thinned "
            "cloud with the Confidence dimension."),
        "INPUT": "Point cloud (.las/.laz).",
        "MODEL": "Model file (.json) from grove:trainmultiscale.",
        "VOXEL_SIZE": "Voxel edge (m); 0.1 as in the paper. Use the size the training clouds "
                      "were thinned with.",
        "MIN_CLUSTER_EXTENT": "Ground clusters smaller than this (m) are reassigned; 0 = off.",
        "SMOOTHING": ("Cell (m) over which the class probabilities are averaged before the "
                      "class is chosen; 0 = off. 1.0 as in grove:classifymultiscale."),
        "ALG_CREATOR": "Grove",
    })
    b = ModelBuilder(model)
    add_param = b.param

    add_param(QgsProcessingParameterFile(
        "INPUT", "Input point cloud", behavior=_compat.FILE_BEHAVIOR_FILE,
        fileFilter="LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)"))
    add_param(QgsProcessingParameterFile(
        "MODEL", "Model file (.json)", behavior=_compat.FILE_BEHAVIOR_FILE,
        fileFilter="Grove model (*.json)"))
    add_param(QgsProcessingParameterNumber(
        "VOXEL_SIZE", "Voxel size (m)", type=_compat.NUMBER_DOUBLE, defaultValue=0.1))
    add_param(QgsProcessingParameterNumber(
        "MIN_CLUSTER_EXTENT", "Minimum ground cluster extent (m)", type=_compat.NUMBER_DOUBLE,
        defaultValue=0.5))
    add_param(QgsProcessingParameterNumber(
        "SMOOTHING", "Smoothing cell (m, 0 = off)", type=_compat.NUMBER_DOUBLE,
        defaultValue=1.0, minValue=0.0))

    child = b.child
    child("grove:voxelfilter", "Voxel filter", 420.0, 80.0, {
        "INPUT": Src.fromModelParameter("INPUT"),
        "VOXEL_SIZE": Src.fromModelParameter("VOXEL_SIZE"),
    })
    child("grove:classifymultiscale", "Classify", 420.0, 230.0, {
        "INPUT": Src.fromChildOutput("Voxel filter", "OUTPUT"),
        "MODEL": Src.fromModelParameter("MODEL"),
        "CLEAN_CLASS": Src.fromStaticValue(2),
        "MIN_CLUSTER_EXTENT": Src.fromModelParameter("MIN_CLUSTER_EXTENT"),
        "CLUSTER_DISTANCE": Src.fromStaticValue(0.0),
        "CORE_SPACING": Src.fromStaticValue(0.0),
        "SMOOTHING": Src.fromModelParameter("SMOOTHING"),
    }, {"Classified": ("OUTPUT", "Classified point cloud")})
    return write_model(model, path)


def main():
    app, plugin = start_qgis()
    os.makedirs(MODELS, exist_ok=True)
    print(build_model(os.path.join(MODELS, MODEL_FILE)))
    del plugin
    app.exitQgis()


if __name__ == "__main__":
    main()
