"""grove:orchardmap — UAV orchard map (two-pass CSF -> occupancy)."""

from qgis.core import QgsProcessingOutputNumber

from ._base import GroveAlgorithm
from ._outputs import write_map_outputs
from ._params import add_map_outputs, add_orchard_parameters, map_outputs, orchard_params_from


class OrchardMapAlgorithm(GroveAlgorithm):
    """The whole orchard-map recipe in one algorithm, intermediate clouds in memory."""

    INPUT = "INPUT"
    COARSE_SCENE = "COARSE_SCENE"
    COARSE_RESOLUTION = "COARSE_RESOLUTION"
    BELOW_TOLERANCE = "BELOW_TOLERANCE"
    MAX_HEIGHT = "MAX_HEIGHT"
    FINE_RESOLUTION = "FINE_RESOLUTION"
    FINE_THRESHOLD = "FINE_THRESHOLD"
    CELL_SIZE = "CELL_SIZE"
    PRIOR = "PRIOR"
    REFINE = "REFINE"
    DETREND = "DETREND"
    FLATTEN = "FLATTEN"
    NEIGHBOURHOOD = "NEIGHBOURHOOD"
    SIDE_STEP = "SIDE_STEP"
    MIN_OBSTACLE_HEIGHT = "MIN_OBSTACLE_HEIGHT"
    GROUND_METHOD = "GROUND_METHOD"
    OUTPUT = "OUTPUT"
    OUTPUT_CLOUD = "OUTPUT_CLOUD"
    OUTPUT_COUNTS = "OUTPUT_COUNTS"
    OUTPUT_ROS = "OUTPUT_ROS"
    KEPT_COUNT = "KEPT_COUNT"
    REMOVED_COUNT = "REMOVED_COUNT"
    GROUND_COUNT = "GROUND_COUNT"
    OFFGROUND_COUNT = "OFFGROUND_COUNT"

    _name = "orchardmap"
    _display = "UAV orchard map (two-pass CSF \u2192 occupancy)"
    _group_id = "orchardmaps"

    def initAlgorithm(self, config=None):  # noqa: N802
        self.add_cloud_input(self.INPUT, self.tr("UAV point cloud"))
        add_orchard_parameters(self)
        add_map_outputs(self)
        self.add_cloud_output(self.OUTPUT_CLOUD, self.tr("Classified point cloud"), optional=True)
        for name, label in ((self.KEPT_COUNT, self.tr("Points kept by the height filter")),
                            (self.REMOVED_COUNT, self.tr("Points removed by the height filter")),
                            (self.GROUND_COUNT, self.tr("Ground points (fine pass)")),
                            (self.OFFGROUND_COUNT, self.tr("Off-ground points (fine pass)"))):
            self.addOutput(QgsProcessingOutputNumber(name, label))

    def execute(self, parameters, context, feedback):
        import numpy as np

        from .. import core
        from ..core import io, occupancy

        inp = self.input_path(parameters, self.INPUT, context)
        params = orchard_params_from(self, parameters, context)
        out, counts, ros, free_t, occ_t = map_outputs(self, parameters, context, [inp])
        cloud_out = None
        if self.parameterAsFileOutput(parameters, self.OUTPUT_CLOUD, context):
            cloud_out = io.check_output_path(self.output_path(parameters, self.OUTPUT_CLOUD, context), [inp])
        units = self.units_of(io.crs_of_header(io.header_of(inp)), feedback)

        mon = self.monitor(feedback)
        feedback.pushDebugInfo("grove.core: " + core.kernel_status())
        self.step(feedback, self.tr("Coarse and fine cloth simulations, occupancy counts"))
        result, kept_cloud = occupancy.orchard_map_file(inp, params, keep_cloud=cloud_out is not None,
                                                        progress=mon.sub(0.0, 0.8))
        n_ground = int(np.count_nonzero(result.ground))
        n_counted = int(np.count_nonzero(result.counted))
        feedback.pushInfo(self.tr(
            "Height filter: {0} kept, {1} below, {2} above. Fine pass: {3} ground, {4} off-ground. "
            "Times: coarse {5:.1f} s, fine {6:.1f} s, grid {7:.1f} s.").format(
            n_counted, result.below, result.above, n_ground, n_counted - n_ground,
            result.timings.get("coarse", 0), result.timings.get("fine", 0),
            result.timings.get("grid", 0)))
        if result.tilt > 0:
            feedback.pushInfo(self.tr(
                "The site's mean tilt of {0:.1f} % was removed before the cloth simulations.").format(
                100 * result.tilt))
        self.report_low_vegetation(feedback, params, result.low_vegetation)
        mon.check()
        with io.all_or_nothing() as written:
            results = write_map_outputs(self, result.map, out, counts, ros, free_t, occ_t, context,
                                        feedback, units, written)
            if kept_cloud is not None:
                self.step(feedback, self.tr("Writing {0}").format(cloud_out))
                written(core.write_cloud(kept_cloud, cloud_out, progress=mon.sub(0.85, 1.0)))
                results[self.OUTPUT_CLOUD] = cloud_out
        results.update({self.KEPT_COUNT: n_counted, self.REMOVED_COUNT: result.below + result.above,
                        self.GROUND_COUNT: n_ground, self.OFFGROUND_COUNT: n_counted - n_ground})
        return results
