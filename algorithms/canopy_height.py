"""grove:canopyheight — Canopy height model (DTM, DSM, nDSM)."""

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterRasterLayer,
    QgsProcessingParameterString,
)

from . import _compat
from ._base import GroveAlgorithm
from ._outputs import qgs_crs
from ._params import DTM_METHODS, class_list, raster_output


class CanopyHeightAlgorithm(GroveAlgorithm):
    """DTM, DSM and canopy height (nDSM) rasters from a classified cloud."""

    INPUT = "INPUT"
    RESOLUTION = "RESOLUTION"
    GROUND_CLASSES = "GROUND_CLASSES"
    EXCLUDE_CLASSES = "EXCLUDE_CLASSES"
    DSM_CLASSES = "DSM_CLASSES"
    DTM_METHOD = "DTM_METHOD"
    TERRAIN = "TERRAIN"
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
        self.addParameter(QgsProcessingParameterRasterLayer(
            self.TERRAIN, self.tr("Terrain model to measure from instead of the ground points"),
            optional=True))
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

    def _check_terrain_crs(self, cloud_crs, layer, cx, cy, context, feedback):
        """Refuse a terrain model in another CRS: one whose coordinates of the cloud's centre differ.

        The same CRS is often written two ways (a LAS file's WKT, a GeoTIFF's EPSG code), which
        QGIS's equality tells apart, so the cloud's centre is transformed instead.
        """
        from qgis.core import QgsCoordinateTransform, QgsPointXY

        from .. import core

        tcrs = layer.crs()
        if not cloud_crs.isValid() or not tcrs.isValid():
            self.warn(feedback, self.tr(
                "The point cloud or the terrain model has no CRS; the terrain model is used as it is, "
                "in the cloud's coordinates."))
            return
        if tcrs == cloud_crs:
            return
        moved = None
        try:
            p = QgsCoordinateTransform(cloud_crs, tcrs, context.transformContext()).transform(
                QgsPointXY(cx, cy))
            moved = abs(p.x() - cx) + abs(p.y() - cy)
        except Exception:  # noqa: BLE001 - a failed transform means another CRS
            moved = None
        if moved is None or not moved <= 0.01 or tcrs.mapUnits() != cloud_crs.mapUnits():
            raise core.InputError(self.tr(
                "The terrain model is in {0}, the point cloud in {1}. Reproject the terrain model "
                "to the cloud's CRS first (Raster > Projections > Warp).").format(
                tcrs.authid() or tcrs.description(), cloud_crs.authid() or cloud_crs.description()))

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

        terrain_layer = self.parameterAsRasterLayer(parameters, self.TERRAIN, context)
        if terrain_layer is not None:               # refused before the cloud is read
            header = io.header_of(inp)
            (x0, y0), (x1, y1) = header.mins[:2], header.maxs[:2]
            self._check_terrain_crs(qgs_crs(io.crs_of_header(header)), terrain_layer,
                                    (x0 + x1) / 2, (y0 + y1) / 2, context, feedback)
        mon = self.monitor(feedback)
        self.step(feedback, self.tr("Reading {0}").format(inp))
        cloud = core.read_cloud(inp, progress=mon.sub(0.0, 0.15), coordinates_only=True)
        crs = cloud.crs
        units = self.units_of(crs, feedback)
        terrain = None if terrain_layer is None else terrain_layer.source()
        model = trees.canopy_height_cloud(cloud, params, progress=mon.sub(0.15, 0.9), terrain=terrain)
        if terrain is not None:
            feedback.pushInfo(self.tr("Heights above the terrain model {0}.").format(terrain))
        del cloud
        feedback.pushInfo(self.tr(
            "{0} x {1} cells at {2:g} m; {3} ground points; {4} empty DSM cells filled.").format(
            model.grid.width, model.grid.height, model.grid.cell * units.horizontal, model.n_ground,
            model.n_filled))
        if terrain is not None and model.n_terrain_missing:
            self.warn(feedback, self.tr(
                "The terrain model does not cover {0} of the cloud's cells ({1:.1%}); they are nodata.").format(
                model.n_terrain_missing, model.n_terrain_missing / max(model.n_terrain_missing
                                                                         + int(model.footprint.sum()), 1)))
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
