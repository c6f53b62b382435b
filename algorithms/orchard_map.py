"""grove:orchardmap — UAV orchard map (two-pass CSF -> occupancy)."""

import os

import numpy as np
from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
)

from . import _compat
from ._base import GroveAlgorithm
from .occupancy_grid import (
    PRIOR_HELP,
    add_extra_outputs,
    add_numeric_outputs,
    add_prior_parameters,
    check_map_outputs,
    prior_from_parameters,
    report_units,
    write_map_outputs,
)

NOISE_CLASSES = (7, 18)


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
    _help = (
        "<p>Runs the whole recipe of \"Deriving precise orchard maps for unmanned ground "
        "vehicles from UAV images\" on a UAV point cloud, with the paper's defaults, and "
        "writes a georeferenced probabilistic occupancy grid for ground robots:</p>"
        "<ol>"
        "<li>a coarse cloth simulation (scene <i>Relief</i>, 2.0 m cloth) gives every "
        "point its height above the ground;</li>"
        "<li>points more than 0.2 m below the cloth (outliers, holes) and above the "
        "robot's height (6 m) are dropped;</li>"
        "<li>a fine cloth simulation (0.5 m cloth, 0.2 m class threshold) of the "
        "remaining points separates ground from off-ground (bushes, trunks, tall "
        "grass, obstacles);</li>"
        "<li>a 5 cm grid of the posterior mean occupancy under a Beta prior.</li>"
        "</ol>"
        "<p>Before the coarse pass, gross low outliers (points more than 5 m below their "
        "10 m neighbourhood, which would pin the cloth down) are removed; they count as "
        "removed below. Lengths are in metres and converted when the CRS is in feet.</p>"
        "<p>The cloud is read once; the intermediate clouds stay in memory. It gives the "
        "same map as the graphical model <i>Orchard map (model)</i>, which chains "
        "grove:csfground, grove:heightfilter, grove:csfground and grove:occupancygrid "
        "and can be edited in the modeler.</p>"
        + PRIOR_HELP +
        "<h3>Parameters</h3>"
        "<dl>"
        "<dt>UAV point cloud</dt><dd>A .las/.laz cloud in a projected CRS, classified or not: "
        "its classes are replaced, except noise (7, 18), which is left out like withheld "
        "points.</dd>"
        "<dt>Coarse scene (default Relief)</dt><dd>Cloth rigidness of both passes: Steep "
        "slope, Relief or Flat, as in grove:csfground. Flat suits flat orchards, Steep "
        "slope terraces.</dd>"
        "<dt>Coarse cloth resolution (m, default 2.0)</dt><dd>Larger than the widest "
        "bush or crown, so that the coarse cloth does not sag into them.</dd>"
        "<dt>Tolerance below the coarse cloth (m, default 0.2)</dt><dd>Points lower than this "
        "below the coarse cloth are dropped.</dd>"
        "<dt>Maximum height above ground (m, default 6.0)</dt><dd>Points higher than this above the "
        "coarse cloth are dropped: the robot drives under them.</dd>"
        "<dt>Fine cloth resolution (m, default 0.5)</dt><dd>Follows the terrain between "
        "the rows closely.</dd>"
        "<dt>Fine classification threshold (m, default 0.2)</dt><dd>Points higher than "
        "this above the fine cloth are off-ground: the smallest obstacle height that "
        "matters for the robot. Grass taller than this counts as obstacle.</dd>"
        "<dt>Cell size (m, default 0.05)</dt><dd>Map resolution; see grove:occupancygrid.</dd>"
        "<dt>Prior (default: data-driven)</dt><dd>As in grove:occupancygrid.</dd>"
        "<dt>Alpha, Beta (advanced, manual prior, default 1)</dt><dd>The prior's "
        "pseudo-counts of off-ground and ground points, as in grove:occupancygrid.</dd>"
        "<dt>Grove refinement (advanced, default on)</dt><dd>The fine cloth is "
        "slope-smoothed (CSF's post-processing), so that it settles on raised flat "
        "surfaces such as patches of tall grass instead of bridging under them, which "
        "would turn the grass into an obstacle. Smoothing can also lift the cloth onto "
        "gently rounded low bushes, so the same cloth before smoothing keeps a vote: a "
        "point is off-ground when it is more than the fine threshold above the smoothed "
        "cloth <i>or</i> 0.5 m or more above the plain one. And a ground point lying "
        "0.5 m or more below an off-ground point of its own map cell counts as "
        "off-ground: it is the foot of a bush wall or lies under a canopy, not "
        "driveable ground. Off: the paper's rule, "
        "off-ground when |height above the plain fine cloth| &ge; the fine threshold, "
        "exactly what the graphical model computes.</dd>"
        "<dt>ROS free / occupied thresholds (FREE_THRESH, OCCUPIED_THRESH; advanced, defaults "
        "0.196 / 0.65)</dt><dd>For the ROS map, as in grove:occupancygrid.</dd>"
        "</dl>"
        "<h3>Outputs</h3>"
        "<ul>"
        "<li><b>Occupancy map</b>: float32 GeoTIFF, band 1 = posterior mean E (0 driveable "
        "to 1 obstacle), nodata where no point fell, in the input's CRS, the origin "
        "snapped to the cell size; styled white to black.</li>"
        "<li><b>Classified point cloud</b> (optional): the points kept by the height filter, "
        "classified as in the map (2 ground, 1 off-ground; noise keeps its class), with "
        "HeightAboveGround above the (smoothed) fine cloth; every other attribute unchanged.</li>"
        "<li><b>Counts</b> (optional): n, k and the posterior standard deviation.</li>"
        "<li><b>ROS map</b> (optional): map_server YAML + PGM, as in grove:occupancygrid.</li>"
        "<li>Numbers: KEPT_COUNT, REMOVED_COUNT (height filter), GROUND_COUNT, "
        "OFFGROUND_COUNT (fine pass), ALPHA_USED, BETA_USED, COVERAGE, CELLS.</li>"
        "</ul>"
        "<p>Caveats: photogrammetry sees no ground under dense bushes; those cells are "
        "decided by the bush points above them. Tall grass is an obstacle above the fine "
        "threshold. The published map separates obstacles from driveable ground at "
        "E = 0.4013 with precision and recall above 0.97; check yours with "
        "<i>Evaluate map against labelled areas</i>.</p>"
        "<p>References: Deriving precise orchard maps for unmanned ground vehicles from UAV "
        "images (the method and its defaults); Zhang, W. et al. (2016), An easy-to-use "
        "airborne LiDAR data filtering method based on cloth simulation, Remote Sensing 8(6), "
        "501 (CSF); Elfes, A. (1989), Using occupancy grids for mobile robot perception and "
        "navigation, Computer 22(6), 46-57.</p>"
    )

    def initAlgorithm(self, config=None):  # noqa: N802
        self.add_cloud_input(self.INPUT, self.tr("UAV point cloud"))
        self.addParameter(QgsProcessingParameterEnum(
            self.COARSE_SCENE, self.tr("Coarse scene"),
            options=[self.tr("Steep slope"), self.tr("Relief"), self.tr("Flat")], defaultValue=1))
        for name, label, default in (
                (self.COARSE_RESOLUTION, self.tr("Coarse cloth resolution (m)"), 2.0),
                (self.BELOW_TOLERANCE, self.tr("Tolerance below the coarse cloth (m)"), 0.2),
                (self.MAX_HEIGHT, self.tr("Maximum height above ground (m)"), 6.0),
                (self.FINE_RESOLUTION, self.tr("Fine cloth resolution (m)"), 0.5),
                (self.FINE_THRESHOLD, self.tr("Fine classification threshold (m)"), 0.2),
                (self.CELL_SIZE, self.tr("Cell size (m)"), 0.05)):
            self.addParameter(QgsProcessingParameterNumber(
                name, label, type=_compat.NUMBER_DOUBLE, defaultValue=default))
        add_prior_parameters(self, advanced=True)
        self.addParameter(_compat.set_advanced(QgsProcessingParameterBoolean(
            self.REFINE, self.tr("Grove refinement: smoothed fine cloth with a vote of the plain one"),
            defaultValue=True)))
        self.addParameter(QgsProcessingParameterRasterDestination(self.OUTPUT, self.tr("Occupancy map")))
        self.add_cloud_output(self.OUTPUT_CLOUD, self.tr("Classified point cloud"), optional=True)
        add_extra_outputs(self)
        add_numeric_outputs(self)
        for name, label in ((self.KEPT_COUNT, self.tr("Points kept by the height filter")),
                            (self.REMOVED_COUNT, self.tr("Points removed by the height filter")),
                            (self.GROUND_COUNT, self.tr("Ground points (fine pass)")),
                            (self.OFFGROUND_COUNT, self.tr("Off-ground points (fine pass)"))):
            self.addOutput(QgsProcessingOutputNumber(name, label))

    def execute(self, parameters, context, feedback):
        from .. import core

        inp = core.check_input_path(self.input_path(parameters, self.INPUT, context))
        num = {name: self.parameterAsDouble(parameters, name, context) for name in (
            self.COARSE_RESOLUTION, self.BELOW_TOLERANCE, self.MAX_HEIGHT, self.FINE_RESOLUTION,
            self.FINE_THRESHOLD, self.CELL_SIZE)}
        prior, alpha, beta = prior_from_parameters(self, parameters, context)
        params = core.OrchardMapParams(
            coarse_scene=self.parameterAsEnum(parameters, self.COARSE_SCENE, context),
            coarse_resolution=num[self.COARSE_RESOLUTION], below_tolerance=num[self.BELOW_TOLERANCE],
            max_height=num[self.MAX_HEIGHT], fine_resolution=num[self.FINE_RESOLUTION],
            fine_threshold=num[self.FINE_THRESHOLD], cell_size=num[self.CELL_SIZE],
            prior=prior, alpha=alpha, beta=beta, ignore_classes=NOISE_CLASSES,
            refine=self.parameterAsBool(parameters, self.REFINE, context))
        params.check()
        out, counts, ros, free_t, occ_t = check_map_outputs(self, parameters, context, [inp])
        factor, unit = core.metres_per_crs_unit(core.crs_of_header(core.header_of(inp)))
        report_units(self, feedback, factor, unit, params.cell_size, params.cell_size / factor)
        params = params.in_units(factor)
        cloud_out = None
        if self.parameterAsFileOutput(parameters, self.OUTPUT_CLOUD, context):
            cloud_out = core.check_output_path(
                self.output_path(parameters, self.OUTPUT_CLOUD, context), [inp])

        steps = self.multi_step(4 if cloud_out else 3, feedback)
        feedback.pushDebugInfo("grove.core: " + core.kernel_status())
        feedback.pushInfo(self.tr("Reading {0}").format(inp))
        cloud = None
        if cloud_out:
            cloud = core.read_cloud(inp, progress=steps.setProgress, is_cancelled=steps.isCanceled)
            xyz, origin = cloud.xyz(), cloud.origin
            classes, withheld, crs = cloud.classification, cloud.withheld, cloud.crs
        else:
            xyz, origin, classes, withheld, header = core.read_map_points(
                inp, progress=steps.setProgress, is_cancelled=steps.isCanceled)
            crs = core.crs_of_header(header)
        ignore = core.noise_mask(classes, withheld)
        del withheld
        if cloud is None:
            del classes
        if crs is None:
            self.warn(feedback, self.tr("The input has no CRS; the outputs will have none either."))

        steps.setCurrentStep(1)
        feedback.pushInfo(self.tr("Coarse and fine cloth simulations, occupancy counts"))
        result = core.orchard_map(xyz, origin, params, ignore=ignore, crs=crs,
                                  keep_heights=cloud is not None, consume=cloud is None,
                                  progress=steps.setProgress, is_cancelled=steps.isCanceled)
        del xyz
        n_ground = int(np.count_nonzero(result.ground))
        n_counted = int(np.count_nonzero(result.counted))
        feedback.pushInfo(self.tr(
            "Height filter: {0} kept, {1} below, {2} above. Fine pass: {3} ground, {4} off-ground. "
            "Times: coarse {5:.1f} s, fine {6:.1f} s, grid {7:.1f} s.").format(
            n_counted, result.below, result.above, n_ground, n_counted - n_ground,
            result.timings.get("coarse", 0), result.timings.get("fine", 0),
            result.timings.get("grid", 0)))

        steps.setCurrentStep(2)
        if steps.isCanceled():
            raise core.CancelledError("Cancelled by the user.")
        results = write_map_outputs(self, result.map, out, counts, ros, free_t, occ_t, context, feedback,
                                    factor)
        results.update({self.KEPT_COUNT: n_counted, self.REMOVED_COUNT: result.below + result.above,
                        self.GROUND_COUNT: n_ground, self.OFFGROUND_COUNT: n_counted - n_ground})

        if cloud is not None:
            steps.setCurrentStep(3)
            feedback.pushInfo(self.tr("Writing {0}").format(cloud_out))
            kept = result.kept
            new_classes = np.where(result.ground, 2, 1).astype(np.uint8)
            new_classes[ignore] = classes[ignore]
            sub = cloud.subset(kept)
            del cloud
            sub.set_classification(new_classes[kept])
            sub.set_extra_dimension(core.HEIGHT_DIMENSION, result.height[kept],
                                    description="Height above CSF cloth (m)")
            try:
                core.write_cloud(sub, cloud_out, progress=steps.setProgress, is_cancelled=steps.isCanceled)
            except BaseException:  # cancelled or failed: all outputs or none
                written = [results.get(k) for k in (self.OUTPUT, self.OUTPUT_COUNTS, self.OUTPUT_ROS)]
                if results.get(self.OUTPUT_ROS):
                    written.append(os.path.splitext(results[self.OUTPUT_ROS])[0] + ".pgm")
                for path in filter(None, written):
                    try:
                        os.unlink(path)
                    except OSError:
                        pass
                raise
            results[self.OUTPUT_CLOUD] = cloud_out
        steps.setProgress(100)
        return results
