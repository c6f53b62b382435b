"""grove:pouringtrees — Detect trees by pouring (TreesVis)."""

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterBand,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterRasterLayer,
)

from . import _compat
from ._base import GroveAlgorithm
from ._outputs import write_detection_outputs
from ._params import add_pouring_parameters, check_distinct, check_smoothing, pouring_params_from


class PouringTreesAlgorithm(GroveAlgorithm):
    """Tree tops and crowns from a canopy height model (pouring + ray correction)."""

    INPUT = "INPUT"
    BAND = "BAND"
    OUTPUT_TREES = "OUTPUT_TREES"
    OUTPUT_CROWNS = "OUTPUT_CROWNS"
    OUTPUT_SEGMENTS = "OUTPUT_SEGMENTS"
    TREE_COUNT = "TREE_COUNT"
    SMOOTHING_USED = "SMOOTHING_USED"

    _name = "pouringtrees"
    _display = "Detect trees by pouring (TreesVis)"
    _group_id = "trees"
    _requires = ("numpy", "scipy", "osgeo")

    def initAlgorithm(self, config=None):  # noqa: N802
        self.addParameter(QgsProcessingParameterRasterLayer(
            self.INPUT, self.tr("Canopy height model")))
        self.addParameter(_compat.set_advanced(QgsProcessingParameterBand(
            self.BAND, self.tr("Band"), defaultValue=1, parentLayerParameterName=self.INPUT,
            optional=True)))
        add_pouring_parameters(self)
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_TREES, self.tr("Tree tops"), _compat.TYPE_VECTOR_POINT))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_CROWNS, self.tr("Crowns"), _compat.TYPE_VECTOR_POLYGON, optional=True,
            createByDefault=False))
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT_SEGMENTS, self.tr("Crown segments (raster of crown ids)"), optional=True,
            createByDefault=False))
        self.addOutput(QgsProcessingOutputNumber(self.TREE_COUNT, self.tr("Number of trees")))
        self.addOutput(QgsProcessingOutputNumber(
            self.SMOOTHING_USED, self.tr("Gaussian smoothing window used (m)")))

    def execute(self, parameters, context, feedback):
        from .. import core
        from ..core import trees

        layer = self.parameterAsRasterLayer(parameters, self.INPUT, context)
        if layer is None or not layer.isValid():
            raise core.InputError(self.tr("The canopy height model could not be opened. Choose a raster "
                                          "layer, for example the output of 'Canopy height model'."))
        band = self.parameterAsInt(parameters, self.BAND, context) or 1
        params = pouring_params_from(self, parameters, context)
        check_smoothing(self, feedback, params)
        path = layer.source().split("|")[0]
        seg_path = self.parameterAsOutputLayer(parameters, self.OUTPUT_SEGMENTS, context)
        if seg_path:
            check_distinct(self, seg_path, [path])
        crs = layer.crs().toWkt() if layer.crs().isValid() else None
        self.units_of(crs, feedback, self.tr("canopy height model"))
        mon = self.monitor(feedback)
        det, wkt = trees.detect_trees_raster(path, band, params, progress=mon.sub(0.02, 0.95))
        feedback.pushInfo(self.tr("CHM: {0} x {1} cells; Gaussian window {2:.2f} m (sigma {3:.2f} m).").format(
            det.grid.width, det.grid.height, det.smoothing_window_used, det.smoothing_window_used / 6))
        self.report_crown_scale(feedback, det.crown_scale)
        self.report_gap_tops(feedback, det.n_gaps, params, det.crown_scale)
        if len(det) == 0:
            self.warn(feedback, self.tr(
                "No tree top reaches the minimum height of {0:g} m: the outputs are empty. "
                "Lower MIN_HEIGHT or check that the raster holds heights above ground in "
                "metres.").format(params.min_height))
        else:
            feedback.pushInfo(self.tr("{0} trees; {1} maxima merged into higher crowns; {2:.1f} % "
                                      "of the rays corrected.").format(
                len(det), det.n_merged, 100.0 * float(det.corrected.mean())))
        results = {self.TREE_COUNT: len(det), self.SMOOTHING_USED: float(det.smoothing_window_used)}
        write_detection_outputs(self, det, parameters, context, feedback, crs or wkt, results,
                                self.OUTPUT_TREES, self.OUTPUT_CROWNS, self.OUTPUT_SEGMENTS)
        return results
