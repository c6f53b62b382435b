"""grove:occupancygrid — Occupancy grid map (Beta posterior)."""

import math
import os

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
    QgsProcessingParameterString,
)

from . import _compat
from ._base import GroveAlgorithm

#: the PRIOR enum, in order
PRIOR_KINDS = ("data", "uniform", "manual")

OCCUPANCY_QML = "occupancy.qml"

PRIOR_HELP = (
    "<p><b>The posterior.</b> Each cell with <i>n</i> points of which <i>k</i> are "
    "off-ground gets the posterior mean E = (&alpha; + k) / (&alpha; + &beta; + n) of a "
    "Beta(&alpha;, &beta;) prior updated by its points. Cells without points are "
    "<i>unknown</i> (nodata), never 0 or 1.</p>"
    "<p><b>Data-driven prior</b> (Grove's reading of the method's \"the prior reflects "
    "the binomial distribution of the average points per cell in the categories "
    "off-ground and ground, weighted by the inverse average surface densities of the "
    "respective partial clouds\"): over the C observed cells, an average cell holds "
    "N<sub>o</sub>/C off-ground and N<sub>g</sub>/C ground points; the off-ground and "
    "ground clouds have average densities N<sub>o</sub>/C<sub>o</sub> and "
    "N<sub>g</sub>/C<sub>g</sub> points per cell of their own footprints "
    "(C<sub>o</sub>, C<sub>g</sub>: cells holding at least one off-ground, resp. ground "
    "point). Dividing gives &alpha; = C<sub>o</sub>/C and &beta; = C<sub>g</sub>/C. The "
    "prior mean C<sub>o</sub>/(C<sub>o</sub>+C<sub>g</sub>) is the share of the area the "
    "obstacles cover, whatever the sampling density of each surface, and the prior "
    "weighs between one and two points.</p>"
    "<p><b>Damping.</b> E = w&middot;k/n + (1&minus;w)&middot;&alpha;/(&alpha;+&beta;) with "
    "w = n/(n+&alpha;+&beta;): a cell seen by one or two points stays close to the prior "
    "mean (one stray point cannot make it certain), a cell with many points is decided "
    "by them.</p>"
)


def parse_classes(text, what, tr):
    """Classification codes from a comma list such as ``"7,18"`` (empty -> none)."""
    from .. import core

    codes = []
    for part in str(text or "").replace(";", ",").replace(" ", ",").split(","):
        part = part.strip()
        if not part:
            continue
        try:
            value = int(part)
        except ValueError:
            raise core.InputError(tr(
                "The {0} '{1}' are not a comma-separated list of class codes: '{2}' is not a "
                "whole number. Write for example '2' or '7,18'.").format(what, text, part)) from None
        if not 0 <= value <= 255:
            raise core.InputError(tr(
                "The class code {0} in the {1} is outside 0-255. LAS classes are 0-255.").format(value, what))
        codes.append(value)
    return tuple(sorted(set(codes)))


def raster_output(alg, parameters, name, context, inputs=()):
    """A raster destination path (``.tif`` added if missing), its folder checked."""
    from .. import core

    path = alg.parameterAsOutputLayer(parameters, name, context)
    if not path:
        return None
    if not os.path.splitext(path)[1]:
        path += ".tif"
    path = os.path.abspath(path)
    for inp in inputs:
        if inp and os.path.abspath(inp) == path:
            raise core.InputError(alg.tr("The output '{0}' is an input file. Choose another file name.").format(path))
    core.check_output_folder(path)
    return path


def ros_output(alg, parameters, name, context):
    from .. import core

    path = alg.parameterAsFileOutput(parameters, name, context)
    if not path:
        return None
    return core.check_ros_output(path)


def write_map_outputs(alg, omap, out, counts, ros, free_t, occ_t, context, feedback, factor=1.0):
    """Write the occupancy GeoTIFF, the counts and the ROS map; return the results dict."""
    from .. import core

    mean = omap.mean()
    core.write_geotiff(out, [mean], omap.grid, omap.crs, nodata=float("nan"),
                       band_names=["occupancy (posterior mean)"], predictor=False)
    results = {"OUTPUT": out}
    alg.style_output(context, out, OCCUPANCY_QML, alg.tr("Occupancy probability"))
    if counts:
        core.write_geotiff(counts, omap.count_bands(), omap.grid, omap.crs, nodata=float("nan"),
                           band_names=["n (points)", "k (off-ground points)", "posterior std"],
                           predictor=False)
        results["OUTPUT_COUNTS"] = counts
        alg.style_output(context, counts, "counts.qml", alg.tr("Occupancy counts (n, k, posterior std)"))
    if ros:
        yaml_path, pgm_path = core.write_ros_map(ros, mean, omap.grid, free_t, occ_t, omap.crs)
        results["OUTPUT_ROS"] = yaml_path
        feedback.pushInfo(alg.tr("ROS map: {0} (image {1})").format(yaml_path, pgm_path))
    p = omap.prior
    results.update({
        "ALPHA_USED": p.alpha, "BETA_USED": p.beta,
        "COVERAGE": omap.coverage, "CELLS": omap.cells,
    })
    feedback.pushInfo(alg.tr(
        "Grid {0} x {1} cells of {2:g} m; {3:.1%} observed; prior Beta({4:.4g}, {5:.4g}), "
        "prior mean {6:.4f}.").format(omap.grid.width, omap.grid.height, omap.grid.cell * factor,
                                      omap.coverage, p.alpha, p.beta, p.mean))
    if omap.outside:
        alg.warn(feedback, alg.tr("{0} points lay outside the header's extent and were not counted.").format(
            omap.outside))
    if omap.crs is None:
        alg.warn(feedback, alg.tr("The input has no CRS; the map has none either."))
    density = omap.points_per_observed_cell
    if density < 2.0:
        alg.warn(feedback, alg.tr(
            "Only {0:.1f} points per observed cell on average ({1:.1%} of the cells observed): at "
            "this cell size the map is mostly its prior. Use a larger cell for this cloud, about "
            "{2:.2g} m or more.").format(density, omap.coverage,
                                         factor * omap.grid.cell * math.sqrt(3.0 / max(density * omap.coverage, 1e-9))))
    return results


def report_units(alg, feedback, factor, unit, metres, units):
    """Tell the user when lengths are converted to a non-metric CRS unit."""
    if factor != 1.0:
        feedback.pushInfo(alg.tr(
            "The CRS is measured in {0} ({1:g} m): lengths given in metres are converted, e.g. "
            "the cell size {2:g} m = {3:.4g} {0}. Heights are assumed to be in the same unit.").format(
            unit, factor, metres, units))


class OccupancyGridAlgorithm(GroveAlgorithm):
    """Counts per cell of ground / off-ground points and their Beta posterior mean."""

    INPUT = "INPUT"
    CELL_SIZE = "CELL_SIZE"
    GROUND_CLASSES = "GROUND_CLASSES"
    IGNORE_CLASSES = "IGNORE_CLASSES"
    PRIOR = "PRIOR"
    ALPHA = "ALPHA"
    BETA = "BETA"
    OUTPUT = "OUTPUT"
    OUTPUT_COUNTS = "OUTPUT_COUNTS"
    OUTPUT_ROS = "OUTPUT_ROS"
    FREE_THRESH = "FREE_THRESH"
    OCCUPIED_THRESH = "OCCUPIED_THRESH"
    ALPHA_USED = "ALPHA_USED"
    BETA_USED = "BETA_USED"
    COVERAGE = "COVERAGE"
    CELLS = "CELLS"

    _name = "occupancygrid"
    _display = "Occupancy grid map (Beta posterior)"
    _group_id = "orchardmaps"
    _help = (
        "<p>Turns a cloud classified into ground and off-ground points into a "
        "probabilistic occupancy grid for ground robots: a float32 GeoTIFF whose cells "
        "hold the probability (0 = driveable, 1 = obstacle) that the cell is occupied, "
        "styled white to black with unknown cells transparent. The counts are "
        "accumulated chunk by chunk while the file is read, so memory is that of the "
        "grid, not of the cloud (100 million points and more work).</p>"
        + PRIOR_HELP +
        "<h3>Parameters</h3>"
        "<dl>"
        "<dt>Input point cloud</dt><dd>A classified .las/.laz cloud, for example the "
        "output of grove:csfground.</dd>"
        "<dt>Cell size (m, default 0.05)</dt><dd>The method uses 5 cm. Use cells holding "
        "a few points at least: about 5-10 points per cell for dense UAV "
        "photogrammetry (2000 points/m&sup2; at 5 cm gives 5). Larger cells for sparse "
        "clouds. The grid's origin is snapped to multiples of the cell size so that "
        "maps of different flights and tiles align cell for cell.</dd>"
        "<dt>Ground classes (default \"2\")</dt><dd>Comma list of the codes that mean "
        "ground; every other counted point is off-ground.</dd>"
        "<dt>Ignored classes (default \"7,18\")</dt><dd>Codes not counted at all (noise). "
        "Withheld points are never counted.</dd>"
        "<dt>Prior (default: data-driven)</dt><dd><i>Data-driven</i> as above; "
        "<i>uniform</i> Beta(1, 1); <i>manual</i> uses Alpha and Beta.</dd>"
        "<dt>Alpha, Beta (manual prior, default 1)</dt><dd>Prior pseudo-counts of "
        "off-ground and ground points, both greater than 0. Their sum is how many "
        "points the prior weighs.</dd>"
        "<dt>ROS free / occupied thresholds (FREE_THRESH, OCCUPIED_THRESH; advanced, defaults "
        "0.196 / 0.65)</dt><dd>For the ROS "
        "map: cells with E below the free threshold are free (254), above the occupied "
        "threshold occupied (0), others and unknown cells 205. The defaults are "
        "map_server's; the free threshold must be lower than the occupied one.</dd>"
        "</dl>"
        "<h3>Outputs</h3>"
        "<ul>"
        "<li><b>Occupancy</b>: band 1 = E, nodata (NaN) where no point fell, in the "
        "input's CRS.</li>"
        "<li><b>Counts</b> (optional): band 1 = n, band 2 = k, band 3 = the posterior "
        "standard deviation &radic;(pq / ((p+q)&sup2;(p+q+1))), p = &alpha;+k, "
        "q = &beta;+n&minus;k.</li>"
        "<li><b>ROS map</b> (optional .yaml): a map_server map (trinary mode) with a "
        "binary PGM of the same name beside it; origin = the lower-left corner, rows "
        "north-up as in the GeoTIFF. Load it with nav2's map_server: "
        "<code>ros2 run nav2_map_server map_server --ros-args -p "
        "yaml_filename:=map.yaml</code>.</li>"
        "<li>ALPHA_USED, BETA_USED, COVERAGE (share of the grid's cells observed) and "
        "CELLS (cells in the grid).</li>"
        "</ul>"
        "<p>Grids too large for memory (e.g. 10 km at 5 cm) are refused with their size: "
        "use a larger cell or tiles. The cell size is in metres and converted when the CRS "
        "is measured in feet; geographic CRSs (degrees) are refused. Clouds with fewer than "
        "2 points per observed cell get a warning with a suggested cell size.</p>"
        "<p>Reference: Deriving precise orchard maps for unmanned ground vehicles from "
        "UAV images (5 cm Beta-posterior occupancy map; obstacles separated at about "
        "E = 0.40 with precision and recall over 0.97); occupancy grids after Elfes, A. (1989), "
        "Using occupancy grids for mobile robot perception and navigation, Computer 22(6), "
        "46-57.</p>"
    )

    def initAlgorithm(self, config=None):  # noqa: N802
        self.add_cloud_input(self.INPUT, self.tr("Classified point cloud"))
        self.addParameter(QgsProcessingParameterNumber(
            self.CELL_SIZE, self.tr("Cell size (m)"), type=_compat.NUMBER_DOUBLE, defaultValue=0.05))
        self.addParameter(QgsProcessingParameterString(
            self.GROUND_CLASSES, self.tr("Ground classes"), defaultValue="2"))
        self.addParameter(QgsProcessingParameterString(
            self.IGNORE_CLASSES, self.tr("Ignored classes"), defaultValue="7,18", optional=True))
        add_prior_parameters(self)
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT, self.tr("Occupancy map")))
        add_extra_outputs(self)
        add_numeric_outputs(self)

    def execute(self, parameters, context, feedback):
        from .. import core

        inp = core.check_input_path(self.input_path(parameters, self.INPUT, context))
        cell = self.parameterAsDouble(parameters, self.CELL_SIZE, context)
        ground = parse_classes(self.parameterAsString(parameters, self.GROUND_CLASSES, context),
                               self.tr("ground classes"), self.tr)
        ignore = parse_classes(self.parameterAsString(parameters, self.IGNORE_CLASSES, context),
                               self.tr("ignored classes"), self.tr)
        prior, alpha, beta = prior_from_parameters(self, parameters, context)
        out, counts, ros, free_t, occ_t = check_map_outputs(self, parameters, context, [inp])
        if not ground:
            raise core.InputError(self.tr(
                "No ground class was given. Set Ground classes to the code(s) of ground, usually 2."))

        factor, unit = core.metres_per_crs_unit(core.crs_of_header(core.header_of(inp)))
        cell_units = cell / factor if cell > 0 else cell
        report_units(self, feedback, factor, unit, cell, cell_units)

        steps = self.multi_step(2, feedback)
        omap = core.occupancy_grid_from_las(
            inp, cell_units, ground, ignore, prior, alpha, beta,
            progress=steps.setProgress, is_cancelled=steps.isCanceled)
        steps.setCurrentStep(1)
        if steps.isCanceled():
            raise core.CancelledError("Cancelled by the user.")
        results = write_map_outputs(self, omap, out, counts, ros, free_t, occ_t, context, feedback, factor)
        steps.setProgress(100)
        return results


def add_prior_parameters(alg, advanced=False):
    p = QgsProcessingParameterEnum(
        "PRIOR", alg.tr("Prior"),
        options=[alg.tr("Data-driven (from the cloud)"), alg.tr("Uniform Beta(1, 1)"),
                 alg.tr("Manual (Alpha, Beta)")],
        defaultValue=0)
    alg.addParameter(p)
    for name, label in (("ALPHA", alg.tr("Alpha (manual prior)")), ("BETA", alg.tr("Beta (manual prior)"))):
        param = QgsProcessingParameterNumber(name, label, type=_compat.NUMBER_DOUBLE,
                                             defaultValue=1.0, optional=True)
        alg.addParameter(_compat.set_advanced(param) if advanced else param)


def add_extra_outputs(alg):
    alg.addParameter(QgsProcessingParameterRasterDestination(
        "OUTPUT_COUNTS", alg.tr("Counts (n, k, posterior std)"), optional=True, createByDefault=False))
    alg.addParameter(QgsProcessingParameterFileDestination(
        "OUTPUT_ROS", alg.tr("ROS map (map_server YAML)"), fileFilter=alg.tr("ROS map YAML (*.yaml)"),
        optional=True, createByDefault=False))
    for name, label, default in (("FREE_THRESH", alg.tr("ROS free threshold"), 0.196),
                                 ("OCCUPIED_THRESH", alg.tr("ROS occupied threshold"), 0.65)):
        alg.addParameter(_compat.set_advanced(QgsProcessingParameterNumber(
            name, label, type=_compat.NUMBER_DOUBLE, defaultValue=default)))


def add_numeric_outputs(alg):
    alg.addOutput(QgsProcessingOutputNumber("ALPHA_USED", alg.tr("Prior alpha used")))
    alg.addOutput(QgsProcessingOutputNumber("BETA_USED", alg.tr("Prior beta used")))
    alg.addOutput(QgsProcessingOutputNumber("COVERAGE", alg.tr("Share of cells observed")))
    alg.addOutput(QgsProcessingOutputNumber("CELLS", alg.tr("Cells in the grid")))


def prior_from_parameters(alg, parameters, context):
    """``(kind, alpha, beta)``; alpha and beta checked when the prior is manual."""
    from .. import core

    kind = PRIOR_KINDS[alg.parameterAsEnum(parameters, "PRIOR", context)]
    alpha = beta = None
    if kind == "manual":
        alpha = alg.parameterAsDouble(parameters, "ALPHA", context)
        beta = alg.parameterAsDouble(parameters, "BETA", context)
        core.resolve_prior("manual", alpha=alpha, beta=beta)
    return kind, alpha, beta


def check_map_outputs(alg, parameters, context, inputs):
    """Check every map output before any work: ``(out, counts, ros, free, occupied)``."""
    from .. import core

    out = raster_output(alg, parameters, "OUTPUT", context, inputs)
    if not out:
        raise core.InputError(alg.tr("No occupancy map output was given. Choose a .tif file."))
    counts = raster_output(alg, parameters, "OUTPUT_COUNTS", context, inputs)
    if counts and counts == out:
        raise core.InputError(alg.tr("The counts and the occupancy map must be different files."))
    ros = ros_output(alg, parameters, "OUTPUT_ROS", context)
    free_t = alg.parameterAsDouble(parameters, "FREE_THRESH", context)
    occ_t = alg.parameterAsDouble(parameters, "OCCUPIED_THRESH", context)
    core.check_ros_thresholds(free_t, occ_t)
    return out, counts, ros, free_t, occ_t
