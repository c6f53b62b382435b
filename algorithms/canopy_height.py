"""grove:canopyheight — Canopy height model (DTM, DSM, nDSM)."""

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterString,
)

from . import _compat
from ._base import GroveAlgorithm
from ._params import DTM_METHODS, class_list, raster_output


class CanopyHeightAlgorithm(GroveAlgorithm):
    """DTM, DSM and canopy height (nDSM) rasters from a classified cloud."""

    INPUT = "INPUT"
    RESOLUTION = "RESOLUTION"
    GROUND_CLASSES = "GROUND_CLASSES"
    EXCLUDE_CLASSES = "EXCLUDE_CLASSES"
    DSM_CLASSES = "DSM_CLASSES"
    DTM_METHOD = "DTM_METHOD"
    OUTPUT_CHM = "OUTPUT_CHM"
    OUTPUT_DTM = "OUTPUT_DTM"
    OUTPUT_DSM = "OUTPUT_DSM"
    GROUND_COUNT = "GROUND_COUNT"
    FILLED_CELLS = "FILLED_CELLS"
    MAX_HEIGHT = "MAX_HEIGHT"

    _name = "canopyheight"
    _display = "Canopy height model (DTM, DSM, nDSM)"
    _group_id = "trees"
    _requires = ("numpy", "scipy", "laspy", "lazrs", "osgeo")

    def initAlgorithm(self, config=None):  # noqa: N802
        self.add_cloud_input(self.INPUT, self.tr("Input point cloud (classified)"))
        self.addParameter(QgsProcessingParameterNumber(
            self.RESOLUTION, self.tr("Resolution (m)"), type=_compat.NUMBER_DOUBLE,
            defaultValue=0.25, minValue=0.01))
        self.addParameter(QgsProcessingParameterString(
            self.GROUND_CLASSES, self.tr("Ground classes"), defaultValue="2"))
        self.addParameter(QgsProcessingParameterString(
            self.EXCLUDE_CLASSES, self.tr("Excluded classes"), defaultValue="7,18",
            optional=True))
        self.addParameter(QgsProcessingParameterString(
            self.DSM_CLASSES, self.tr("DSM classes (empty: all non-excluded points)"),
            defaultValue="", optional=True))
        self.addParameter(QgsProcessingParameterEnum(
            self.DTM_METHOD, self.tr("DTM method"),
            options=[self.tr("TIN (linear, Delaunay)"), self.tr("IDW (k nearest)")],
            defaultValue=0))
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT_CHM, self.tr("Canopy height model (nDSM)")))
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT_DTM, self.tr("Terrain model (DTM)"), optional=True,
            createByDefault=False))
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT_DSM, self.tr("Surface model (DSM)"), optional=True,
            createByDefault=False))
        self.addOutput(QgsProcessingOutputNumber(self.GROUND_COUNT, self.tr("Ground points")))
        self.addOutput(QgsProcessingOutputNumber(self.FILLED_CELLS, self.tr("Filled DSM cells")))
        self.addOutput(QgsProcessingOutputNumber(self.MAX_HEIGHT, self.tr("Highest canopy (m)")))

    def execute(self, parameters, context, feedback):
        import numpy as np

        from .. import core
        from ..core import io, trees

        inp = self.input_path(parameters, self.INPUT, context)
        params = core.CanopyHeightParams(
            resolution=self.parameterAsDouble(parameters, self.RESOLUTION, context),
            ground_classes=class_list(self, parameters, self.GROUND_CLASSES, context, self.tr("ground classes")),
            exclude_classes=class_list(self, parameters, self.EXCLUDE_CLASSES, context,
                                       self.tr("excluded classes")),
            dsm_classes=class_list(self, parameters, self.DSM_CLASSES, context, self.tr("DSM classes")) or None,
            dtm_method=DTM_METHODS[self.parameterAsEnum(parameters, self.DTM_METHOD, context)])
        outs = {}
        for key in (self.OUTPUT_CHM, self.OUTPUT_DTM, self.OUTPUT_DSM):
            path = raster_output(self, parameters, key, context, [inp] + list(outs.values()))
            if path:
                outs[key] = path
        if self.OUTPUT_CHM not in outs:
            raise core.InputError(self.tr("Choose a file for the canopy height model."))

        mon = self.monitor(feedback)
        self.step(feedback, self.tr("Reading {0}").format(inp))
        cloud = core.read_cloud(inp, progress=mon.sub(0.0, 0.15))
        crs = cloud.crs
        units = self.units_of(crs, feedback)
        model = trees.canopy_height_cloud(cloud, params, progress=mon.sub(0.15, 0.9))
        del cloud
        feedback.pushInfo(self.tr(
            "{0} x {1} cells at {2:g} m; {3} ground points; {4} empty DSM cells filled.").format(
            model.grid.width, model.grid.height, model.grid.cell * units.horizontal, model.n_ground,
            model.n_filled))
        mon.check()
        top = float(np.nanmax(model.chm)) * units.vertical if np.isfinite(model.chm).any() else 0.0
        results = {self.GROUND_COUNT: model.n_ground, self.FILLED_CELLS: model.n_filled,
                   self.MAX_HEIGHT: top}
        with io.all_or_nothing() as written:
            for key, arr, name, label, qml in (
                    (self.OUTPUT_CHM, model.chm, "canopy height", self.tr("Canopy height"), "chm.qml"),
                    (self.OUTPUT_DTM, model.dtm, "terrain height", self.tr("Terrain model (DTM)"), "terrain.qml"),
                    (self.OUTPUT_DSM, model.dsm, "surface height", self.tr("Surface model (DSM)"), "terrain.qml")):
                if key in outs:
                    written(io.write_height_raster(outs[key], arr, model.grid, crs, name))
                    results[key] = outs[key]
                    self.style_output(context, outs[key], qml, label)
                    mon.check()
        return results
