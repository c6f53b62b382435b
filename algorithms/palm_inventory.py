"""grove:palminventory — Palm inventory from a UAV point cloud."""

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingOutputString,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFile,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterString,
)
from qgis.PyQt.QtCore import QT_TRANSLATE_NOOP

from . import _compat
from ._base import GroveAlgorithm
from ._outputs import write_detection_outputs
from ._params import (
    POURING_NAMES,
    add_ground_method,
    add_pouring_parameters,
    add_terrain_check,
    check_palm_resolution,
    check_smoothing,
    number,
    palm_params_from,
    raster_output,
)

STEP_NAMES = {
    "Voxel filter": QT_TRANSLATE_NOOP("PalmInventoryAlgorithm", "Voxel filter"),
    "Classification": QT_TRANSLATE_NOOP("PalmInventoryAlgorithm", "Classifying points with the model"),
    "Ground: existing class 2": QT_TRANSLATE_NOOP("PalmInventoryAlgorithm", "Ground: using the existing class 2"),
    "Ground: cloth simulation": QT_TRANSLATE_NOOP("PalmInventoryAlgorithm",
                                                  "Ground: cloth simulation (no class 2 in the cloud)"),
    "Ground: adaptive filter": QT_TRANSLATE_NOOP("PalmInventoryAlgorithm",
                                                 "Ground: adaptive filter (no class 2 in the cloud)"),
    "Heights: terrain check": QT_TRANSLATE_NOOP("PalmInventoryAlgorithm",
                                                "Heights: checking the cloth's terrain with the adaptive filter"),
    "Canopy height model": QT_TRANSLATE_NOOP("PalmInventoryAlgorithm", "Canopy height model"),
    "Tree detection (pouring)": QT_TRANSLATE_NOOP("PalmInventoryAlgorithm", "Tree detection (pouring and ray correction)"),
}


class PalmInventoryAlgorithm(GroveAlgorithm):
    """Ground, canopy height and pouring in one algorithm with the paper's defaults."""

    INPUT = "INPUT"
    RESOLUTION = "RESOLUTION"
    SMOOTHING_SIZE = "SMOOTHING_SIZE"
    MIN_HEIGHT = "MIN_HEIGHT"
    VOXEL_SIZE = "VOXEL_SIZE"
    MODEL = "MODEL"
    OUTPUT_TREES = "OUTPUT_TREES"
    OUTPUT_CROWNS = "OUTPUT_CROWNS"
    OUTPUT_CHM = "OUTPUT_CHM"
    TREE_COUNT = "TREE_COUNT"
    SMOOTHING_USED = "SMOOTHING_USED"
    GROUND_SOURCE = "GROUND_SOURCE"
    PALM_CLASSES = "PALM_CLASSES"
    GROUND_METHOD = "GROUND_METHOD"
    TERRAIN_CHECK = "TERRAIN_CHECK"
    GROUND_CLASSES = "GROUND_CLASSES"

    _name = "palminventory"
    _display = "Palm inventory from a UAV point cloud"
    _group_id = "trees"
    _requires = ("numpy", "scipy", "laspy", "lazrs", "osgeo")

    def initAlgorithm(self, config=None):  # noqa: N802
        from ..core.trees import PALM_PARAMS

        self.add_cloud_input(self.INPUT, self.tr("Input point cloud"))
        number(self, self.RESOLUTION, self.tr("Resolution (m)"), 0.25, 0.01)
        add_pouring_parameters(self, PALM_PARAMS, include=("SMOOTHING_SIZE", "MIN_HEIGHT"))
        number(self, self.VOXEL_SIZE, self.tr("Voxel size (m, 0 = off)"), 0.1, 0.0)
        add_ground_method(self, 0, self.tr("Ground (when the cloud has no ground class)"))
        add_terrain_check(self)
        self.addParameter(QgsProcessingParameterFile(
            self.MODEL, self.tr("Trained point classifier"),
            behavior=_compat.FILE_BEHAVIOR_FILE, extension="json", optional=True))
        self.addParameter(_compat.set_advanced(QgsProcessingParameterString(
            self.PALM_CLASSES, self.tr("Palm classes of the classifier"), defaultValue="5")))
        self.addParameter(_compat.set_advanced(QgsProcessingParameterString(
            self.GROUND_CLASSES, self.tr("Ground classes"), defaultValue="2")))
        add_pouring_parameters(self, PALM_PARAMS, advanced=("MAX_CROWN_RADIUS", "N_RAYS"), include=tuple(
            n for n in POURING_NAMES if n not in ("SMOOTHING_SIZE", "MIN_HEIGHT"))
            + ("SMOOTHING_CHOICES", "RAY_CORRECTION"))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_TREES, self.tr("Palms"), _compat.TYPE_VECTOR_POINT))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_CROWNS, self.tr("Crowns"), _compat.TYPE_VECTOR_POLYGON, optional=True,
            createByDefault=False))
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT_CHM, self.tr("Canopy height model"), optional=True,
            createByDefault=False))
        self.addOutput(QgsProcessingOutputNumber(self.TREE_COUNT, self.tr("Number of palms")))
        self.addOutput(QgsProcessingOutputNumber(
            self.SMOOTHING_USED, self.tr("Gaussian smoothing window used (m)")))
        self.addOutput(QgsProcessingOutputString(self.GROUND_SOURCE, self.tr("Ground from")))

    def execute(self, parameters, context, feedback):
        import os

        from .. import core
        from ..core import classify, io, trees

        inp = self.input_path(parameters, self.INPUT, context)
        params = palm_params_from(self, parameters, context)
        check_smoothing(self, feedback, params.pouring)
        check_palm_resolution(self, feedback, params)
        chm_path = raster_output(self, parameters, self.OUTPUT_CHM, context, [inp])
        model_path = self.parameterAsFile(parameters, self.MODEL, context)
        model = None
        if model_path:
            if not os.path.isfile(model_path):
                raise core.InputError(self.tr("The model file '{0}' does not exist.").format(model_path))
            model = classify.load_model(model_path)

        mon = self.monitor(feedback)
        self.step(feedback, self.tr("Reading the point cloud"))
        cloud = core.read_cloud(inp, progress=mon.sub(0.0, 0.08), coordinates_only=True)
        crs = cloud.crs
        self.units_of(crs, feedback)
        result = trees.palm_inventory_cloud(cloud, params, model=model, progress=mon.sub(0.08, 0.96),
                                            on_step=lambda name: self.step(feedback, self.tr(STEP_NAMES[name])))
        del cloud
        for note in result.notes:
            self.warn(feedback, self.tr(note))
        det = result.trees
        feedback.pushInfo(self.tr("{0} of {1} points used; ground from {2}; {3} palms.").format(
            result.n_used, result.n_input, result.ground_source, len(det)))
        feedback.pushInfo(self.tr("Gaussian window {0:.2f} m (sigma {1:.2f} m).").format(
            det.smoothing_window_used, det.smoothing_window_used / 6))
        self.report_crown_scale(feedback, det.crown_scale)
        self.report_gap_tops(feedback, det.n_gaps, params.pouring, det.crown_scale)
        if result.terrain_checked > 0.01 or result.terrain_dropped:
            feedback.pushInfo(self.tr(
                "The cloth lay more than 1 m below the checked terrain on {0:.0%} of the area (steep "
                "slopes): the palm heights and the canopy height model are measured against the "
                "checked terrain ({1} tops below the minimum height on it were dropped).").format(
                result.terrain_checked, result.terrain_dropped))
        if len(det) == 0:
            self.warn(feedback, self.tr(
                "No tree top reaches the minimum height of {0:g} m: the outputs are empty. "
                "Lower MIN_HEIGHT or check the cloud's ground classification.").format(
                params.pouring.min_height))
        mon.check()
        results = {self.TREE_COUNT: len(det), self.GROUND_SOURCE: result.ground_source,
                   self.SMOOTHING_USED: float(det.smoothing_window_used)}
        self.step(feedback, self.tr("Writing the outputs"))
        with io.all_or_nothing() as written:
            if chm_path:
                written(io.write_height_raster(chm_path, result.chm.chm, result.chm.grid, crs,
                                               "canopy height"))
                results[self.OUTPUT_CHM] = chm_path
                self.style_output(context, chm_path, "chm.qml", self.tr("Canopy height"))
            write_detection_outputs(self, det, parameters, context, feedback, crs, results,
                                    self.OUTPUT_TREES, self.OUTPUT_CROWNS, trees_name=self.tr("Palms"))
        return results
