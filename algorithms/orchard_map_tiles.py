"""grove:orchardmaptiles — UAV orchard map in tiles (large areas, Dask)."""

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterRasterDestination,
)

from ._base import GroveAlgorithm
from ._params import add_orchard_parameters, number, orchard_params_from
from ._tile_params import (
    TILE_REQUIRES,
    add_tile_input,
    add_tile_parameters,
    check_buffer,
    logger,
    raster_destination,
    tile_results,
    tile_settings,
)


class OrchardMapTilesAlgorithm(GroveAlgorithm):
    """grove:orchardmap over many files, tile by tile with buffers, on Dask."""

    INPUT = "INPUT"
    COARSE_SCENE = "COARSE_SCENE"
    COARSE_RESOLUTION = "COARSE_RESOLUTION"
    BELOW_TOLERANCE = "BELOW_TOLERANCE"
    MAX_HEIGHT = "MAX_HEIGHT"
    FINE_RESOLUTION = "FINE_RESOLUTION"
    FINE_THRESHOLD = "FINE_THRESHOLD"
    CELL_SIZE = "CELL_SIZE"
    REFINE = "REFINE"
    GROUND_METHOD = "GROUND_METHOD"
    DETREND = "DETREND"
    FLATTEN = "FLATTEN"
    NEIGHBOURHOOD = "NEIGHBOURHOOD"
    SIDE_STEP = "SIDE_STEP"
    MIN_OBSTACLE_HEIGHT = "MIN_OBSTACLE_HEIGHT"
    OUTPUT = "OUTPUT"
    OUTPUT_COUNTS = "OUTPUT_COUNTS"
    ROS_MAPS = "ROS_MAPS"
    KEPT_COUNT = "KEPT_COUNT"
    REMOVED_COUNT = "REMOVED_COUNT"
    GROUND_COUNT = "GROUND_COUNT"

    _name = "orchardmaptiles"
    _display = "UAV orchard map in tiles (large areas)"
    _group_id = "largeareas"
    _requires = TILE_REQUIRES

    def initAlgorithm(self, config=None):  # noqa: N802
        from ..core.tiles import DEFAULT_BUFFER

        add_tile_input(self)
        add_orchard_parameters(self)
        add_tile_parameters(self, DEFAULT_BUFFER)
        self.addParameter(QgsProcessingParameterRasterDestination(self.OUTPUT, self.tr("Occupancy map")))
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT_COUNTS, self.tr("Counts (n, k, posterior std)"), optional=True,
            createByDefault=False))
        self.addParameter(QgsProcessingParameterBoolean(
            self.ROS_MAPS, self.tr("ROS maps per tile (map_server YAML)"), defaultValue=False))
        number(self, "FREE_THRESH", self.tr("ROS free threshold"), 0.196, advanced=True)
        number(self, "OCCUPIED_THRESH", self.tr("ROS occupied threshold"), 0.65, advanced=True)
        for name, label in (("ALPHA_USED", self.tr("Prior alpha used")),
                            ("BETA_USED", self.tr("Prior beta used")),
                            ("CELLS", self.tr("Observed cells")),
                            (self.KEPT_COUNT, self.tr("Points kept by the height filter")),
                            (self.REMOVED_COUNT, self.tr("Points removed by the height filter")),
                            (self.GROUND_COUNT, self.tr("Ground points (fine pass)"))):
            self.addOutput(QgsProcessingOutputNumber(name, label))

    def execute(self, parameters, context, feedback):
        from .. import core
        from ..core import occupancy, tiles

        inputs, folder, tile_size, buffer, cluster = tile_settings(self, parameters, context)
        params = orchard_params_from(self, parameters, context)
        out = raster_destination(self, parameters, self.OUTPUT, context)
        if not out:
            raise core.InputError(self.tr("No occupancy map output was given. Choose a .tif or "
                                          ".vrt file."))
        counts = raster_destination(self, parameters, self.OUTPUT_COUNTS, context)
        ros = None
        if self.parameterAsBool(parameters, self.ROS_MAPS, context):
            ros = occupancy.check_ros_thresholds(
                self.parameterAsDouble(parameters, "FREE_THRESH", context),
                self.parameterAsDouble(parameters, "OCCUPIED_THRESH", context))
        check_buffer(self, feedback, buffer, tiles.minimum_buffer("orchard", params))
        feedback.pushDebugInfo("grove.core: " + core.kernel_status())
        self.step(feedback, self.tr("Cloth simulations and occupancy counts in tiles"))
        result = tiles.orchard_map_tiles(inputs, folder, params, tile_size=tile_size, buffer=buffer,
                                         cluster=cluster, output=out, counts=counts, ros=ros,
                                         progress=self.monitor(feedback), log=logger(feedback))
        self.report_low_vegetation(feedback, params, result.extra["low_vegetation"])
        p = result.extra["prior"]
        feedback.pushInfo(self.tr("{0} tiles; {1} observed cells; prior Beta({2:.4g}, {3:.4g}) over "
                                  "the whole area.").format(len(result.tiles), result.extra["cells"],
                                                            p.alpha, p.beta))
        results = tile_results(self, result)
        results.update({self.OUTPUT: result.outputs["occupancy"], "ALPHA_USED": p.alpha,
                        "BETA_USED": p.beta, "CELLS": result.extra["cells"],
                        self.KEPT_COUNT: result.extra["counted"],
                        self.REMOVED_COUNT: result.extra["removed"],
                        self.GROUND_COUNT: result.extra["ground"]})
        self.style_output(context, out, "occupancy.qml", self.tr("Occupancy probability"))
        if counts:
            results[self.OUTPUT_COUNTS] = result.outputs["counts"]
            self.style_output(context, counts, "counts.qml",
                              self.tr("Occupancy counts (n, k, posterior std)"))
        if ros is not None:
            feedback.pushInfo(self.tr("{0} ROS maps in {1}").format(
                len(result.outputs.get("ros", [])), folder))
        return results
