"""grove:palminventorytiles — Palm inventory in tiles (large areas, Dask)."""

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFile,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterString,
)

from . import _compat
from ._base import GroveAlgorithm
from ._outputs import tree_sink, write_trees
from ._params import (
    POURING_NAMES,
    add_ground_method,
    add_pouring_parameters,
    add_terrain_check,
    check_palm_resolution,
    check_smoothing,
    number,
    palm_params_from,
)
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


class PalmInventoryTilesAlgorithm(GroveAlgorithm):
    """grove:palminventory over many files, tile by tile with buffers, on Dask."""

    INPUT = "INPUT"
    RESOLUTION = "RESOLUTION"
    VOXEL_SIZE = "VOXEL_SIZE"
    MODEL = "MODEL"
    PALM_CLASSES = "PALM_CLASSES"
    GROUND_CLASSES = "GROUND_CLASSES"
    OUTPUT_TREES = "OUTPUT_TREES"
    OUTPUT_CROWNS = "OUTPUT_CROWNS"
    OUTPUT_CHM = "OUTPUT_CHM"
    TREE_COUNT = "TREE_COUNT"
    GROUND_METHOD = "GROUND_METHOD"
    TERRAIN_CHECK = "TERRAIN_CHECK"

    _name = "palminventorytiles"
    _display = "Palm inventory in tiles (large areas)"
    _group_id = "largeareas"
    _requires = TILE_REQUIRES

    def initAlgorithm(self, config=None):  # noqa: N802
        from ..core.tiles import DEFAULT_BUFFER
        from ..core.trees import PALM_PARAMS

        add_tile_input(self)
        number(self, self.RESOLUTION, self.tr("Resolution (m)"), 0.25, 0.01)
        add_pouring_parameters(self, PALM_PARAMS, include=("SMOOTHING_SIZE", "MIN_HEIGHT"))
        number(self, self.VOXEL_SIZE, self.tr("Voxel size (m, 0 = off)"), 0.1, 0.0)
        self.addParameter(QgsProcessingParameterFile(
            self.MODEL, self.tr("Trained point classifier"),
            behavior=_compat.FILE_BEHAVIOR_FILE, extension="json", optional=True))
        self.addParameter(_compat.set_advanced(QgsProcessingParameterString(
            self.PALM_CLASSES, self.tr("Palm classes of the classifier"), defaultValue="5")))
        self.addParameter(_compat.set_advanced(QgsProcessingParameterString(
            self.GROUND_CLASSES, self.tr("Ground classes"), defaultValue="2")))
        add_ground_method(self, 0, self.tr("Ground (when a tile has no ground class)"))
        add_terrain_check(self)
        add_pouring_parameters(self, PALM_PARAMS, advanced=("MAX_CROWN_RADIUS", "N_RAYS"), include=tuple(
            n for n in POURING_NAMES if n not in ("SMOOTHING_SIZE", "MIN_HEIGHT"))
            + ("SMOOTHING_CHOICES", "RAY_CORRECTION"))
        add_tile_parameters(self, DEFAULT_BUFFER)
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_TREES, self.tr("Palms"), _compat.TYPE_VECTOR_POINT))
        self.addParameter(QgsProcessingParameterFeatureSink(
            self.OUTPUT_CROWNS, self.tr("Crowns"), _compat.TYPE_VECTOR_POLYGON, optional=True,
            createByDefault=False))
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT_CHM, self.tr("Canopy height mosaic"), optional=True, createByDefault=False))
        self.addOutput(QgsProcessingOutputNumber(self.TREE_COUNT, self.tr("Number of palms")))

    def execute(self, parameters, context, feedback):
        import os

        from .. import core
        from ..core import tiles

        inputs, folder, tile_size, buffer, cluster = tile_settings(self, parameters, context)
        params = palm_params_from(self, parameters, context)
        check_smoothing(self, feedback, params.pouring)
        check_palm_resolution(self, feedback, params)
        chm = raster_destination(self, parameters, self.OUTPUT_CHM, context)
        model = self.parameterAsFile(parameters, self.MODEL, context) or None
        if model:
            if not os.path.isfile(model):
                raise core.InputError(self.tr("The model file '{0}' does not exist.").format(model))
            from ..core import classify

            classify.load_model(model)          # refused here, not on every worker
        check_buffer(self, feedback, buffer, tiles.minimum_buffer("palm", params))
        self.step(feedback, self.tr("Ground, canopy height and pouring in tiles"))
        mon = self.monitor(feedback)
        result = tiles.palm_inventory_tiles(inputs, folder, params, model_path=model,
                                            tile_size=tile_size, buffer=buffer, cluster=cluster,
                                            chm=chm, progress=mon.sub(0.0, 0.95),
                                            log=logger(feedback))
        n = result.extra["trees"]
        self.report_crown_scale(feedback, result.extra.get("crown_scale"), self.tr(
            "Crown spacing estimated on the fullest tile and used by every tile: {0:.2f} m."))
        self.report_gap_tops(feedback, result.extra["gap_tops"], params.pouring,
                             result.extra.get("crown_scale"))
        feedback.pushInfo(self.tr("{0} tiles, {1} points; ground from {2}; {3} palms.").format(
            len(result.tiles), result.points, ", ".join(result.extra["ground_sources"]), n))
        if result.extra["ground_sources"] and len(result.extra["ground_sources"]) > 1:
            self.warn(feedback, self.tr(
                "The tiles took their ground from different sources ({0}): some files have ground "
                "points (class 2) and others not. Classify the ground of every file the same way "
                "first for an even result.").format(", ".join(result.extra["ground_sources"])))
        if n == 0:
            self.warn(feedback, self.tr(
                "No tree top reaches the minimum height of {0:g} m: the outputs are empty. "
                "Lower MIN_HEIGHT or check the clouds' ground classification.").format(
                params.pouring.min_height))
        mon.check()
        self.step(feedback, self.tr("Writing the trees"))
        results = tile_results(self, result)
        results[self.TREE_COUNT] = n
        dest, cdest = self._write_trees(result, parameters, context, mon)
        results[self.OUTPUT_TREES] = dest
        self.style_output(context, dest, "tree_tops.qml", self.tr("Palms"))
        if cdest:
            results[self.OUTPUT_CROWNS] = cdest
            self.style_output(context, cdest, "crowns.qml", self.tr("Crowns"))
        if chm:
            results[self.OUTPUT_CHM] = result.outputs["chm"]
            self.style_output(context, chm, "chm.qml", self.tr("Canopy height"))
        return results

    def _write_trees(self, result, parameters, context, mon):
        """Write the trees of every tile into the palm and crown sinks; their destinations.

        The sinks live only in this function: a GeoPackage commits when its sink closes.
        """
        from .. import core
        from ..core import tiles

        sink, dest = tree_sink(self, parameters, self.OUTPUT_TREES, context, result.crs)
        if sink is None:
            raise core.InputError(self.tr("The tree output could not be created. Check its file "
                                          "name and format."))
        csink, cdest = tree_sink(self, parameters, self.OUTPUT_CROWNS, context, result.crs,
                                 polygons=True)
        for batch in tiles.iter_trees(result.folder, result.tiles):
            mon.check()
            write_trees(batch, sink)
            if csink is not None:
                write_trees(batch, csink, polygons=True)
        return dest, (cdest if csink is not None else None)
