"""grove:csfground — Classify ground (cloth simulation)."""

import os

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
)
from qgis.PyQt.QtCore import QCoreApplication

from . import _compat
from ._base import GroveAlgorithm

#: codes Grove never reclassifies (low and high noise)
NOISE_CLASSES = (7, 18)


class CsfGroundAlgorithm(GroveAlgorithm):
    """Ground / off-ground classification with the Cloth Simulation Filter."""

    INPUT = "INPUT"
    SCENE = "SCENE"
    CLOTH_RESOLUTION = "CLOTH_RESOLUTION"
    CLASS_THRESHOLD = "CLASS_THRESHOLD"
    ITERATIONS = "ITERATIONS"
    TIME_STEP = "TIME_STEP"
    SLOPE_SMOOTHING = "SLOPE_SMOOTHING"
    OUTPUT = "OUTPUT"
    OUTPUT_DTM = "OUTPUT_DTM"
    GROUND_COUNT = "GROUND_COUNT"
    OFFGROUND_COUNT = "OFFGROUND_COUNT"

    _name = "csfground"
    _display = "Classify ground (cloth simulation)"
    _group_id = "ground"
    _help = (
        "<p>Separates ground from off-ground points with the Cloth Simulation "
        "Filter (CSF): the cloud is turned upside down and a simulated cloth is "
        "dropped onto it. Where the cloth comes to rest it follows the terrain; "
        "points close to the cloth are ground (class 2), all others off-ground "
        "(class 1). Every point also gets its signed height above the cloth in "
        "the float32 extra dimension <b>HeightAboveGround</b> (m), which "
        "<i>Filter points by height above ground</i> and the orchard map use.</p>"
        "<h3>Parameters</h3>"
        "<dl>"
        "<dt>Input point cloud</dt><dd>A .las or .laz file (LAS 1.0-1.4, any point "
        "format). Points classified as noise (7, 18) or flagged withheld are left "
        "out of the simulation and keep their class.</dd>"
        "<dt>Scene</dt><dd>The cloth's rigidness. <i>Steep slope</i> (soft cloth) "
        "follows steep terrain and terraces; <i>Relief</i> (default) suits gently "
        "undulating orchards and plantations; <i>Flat</i> (stiff cloth) suits flat "
        "fields and bridges the dense canopy of hedgerows best. Same as in "
        "CloudCompare.</dd>"
        "<dt>Cloth resolution (m, default 2.0)</dt><dd>Spacing of the cloth's "
        "particles. It must be larger than the largest gap in the ground below "
        "off-ground objects: about the width of a bush row or a crown. Smaller "
        "values follow small terrain detail but let the cloth sag into bushes; "
        "0.5 m suits a second, fine pass after removing tall objects.</dd>"
        "<dt>Classification threshold (m, default 0.5)</dt><dd>Points within this "
        "distance of the cloth are ground. Use 0.1-0.3 m for dense, precise "
        "photogrammetric or lidar clouds of short vegetation, 0.5 m for noisy "
        "clouds.</dd>"
        "<dt>Maximum iterations (default 500)</dt><dd>The simulation stops "
        "earlier once the cloth moves less than 5 mm.</dd>"
        "<dt>Time step (advanced, default 0.65)</dt><dd>Gravity step of the "
        "simulation; rarely changed.</dd>"
        "<dt>Slope smoothing (default off)</dt><dd>After the simulation, pulls "
        "large unsettled parts of the cloth onto the terrain where it is "
        "continuous (steep slopes, embankments). Turn it on for steep terrain.</dd>"
        "</dl>"
        "<h3>Outputs</h3>"
        "<p>The classified point cloud (every point, in the same order, with every "
        "other dimension, VLR and the CRS unchanged), optionally the cloth "
        "surface as a GeoTIFF DTM at the cloth resolution, and the numbers of "
        "ground and off-ground points. A LAS 1.4 .laz input (point formats 6-10) written "
        "as .laz is not compressed again: only the classification and HeightAboveGround are "
        "encoded, and every other field is copied from the input as it is, which makes "
        "writing several times faster (with numba installed).</p>"
        "<h3>Photogrammetry and lidar</h3>"
        "<p>UAV photogrammetric clouds have no ground under dense canopy: keep "
        "the cloth resolution larger than the widest canopy. Lidar clouds with "
        "ground returns under trees allow finer cloths.</p>"
        "<p>Reference: Zhang, W. et al. (2016), An easy-to-use airborne LiDAR "
        "data filtering method based on cloth simulation, Remote Sensing 8(6), 501. "
        "Grove's implementation follows the official CSF library step by step, "
        "in its sequential order, and gives the library's labels; unlike the "
        "library on several threads it is deterministic.</p>"
    )

    def initAlgorithm(self, config=None):  # noqa: N802
        self.add_cloud_input(self.INPUT, self.tr("Input point cloud"))
        self.addParameter(QgsProcessingParameterEnum(
            self.SCENE, self.tr("Scene"),
            options=[self.tr("Steep slope"), self.tr("Relief"), self.tr("Flat")],
            defaultValue=1))
        self.addParameter(QgsProcessingParameterNumber(
            self.CLOTH_RESOLUTION, self.tr("Cloth resolution (m)"),
            type=_compat.NUMBER_DOUBLE, defaultValue=2.0, minValue=0.0))
        self.addParameter(QgsProcessingParameterNumber(
            self.CLASS_THRESHOLD, self.tr("Classification threshold (m)"),
            type=_compat.NUMBER_DOUBLE, defaultValue=0.5, minValue=0.0))
        self.addParameter(QgsProcessingParameterNumber(
            self.ITERATIONS, self.tr("Maximum iterations"),
            type=_compat.NUMBER_INTEGER, defaultValue=500, minValue=1))
        self.addParameter(_compat.set_advanced(QgsProcessingParameterNumber(
            self.TIME_STEP, self.tr("Time step"),
            type=_compat.NUMBER_DOUBLE, defaultValue=0.65, minValue=0.0)))
        self.addParameter(QgsProcessingParameterBoolean(
            self.SLOPE_SMOOTHING, self.tr("Slope smoothing"), defaultValue=False))
        self.add_cloud_output(self.OUTPUT, self.tr("Classified point cloud"))
        self.addParameter(QgsProcessingParameterRasterDestination(
            self.OUTPUT_DTM, self.tr("Cloth surface (DTM)"), optional=True,
            createByDefault=False))
        self.addOutput(QgsProcessingOutputNumber(self.GROUND_COUNT, self.tr("Ground points")))
        self.addOutput(QgsProcessingOutputNumber(self.OFFGROUND_COUNT, self.tr("Off-ground points")))

    def execute(self, parameters, context, feedback):
        from .. import core

        inp = core.check_input_path(self.input_path(parameters, self.INPUT, context))
        out = core.check_output_path(self.output_path(parameters, self.OUTPUT, context), [inp])
        dtm = self.parameterAsOutputLayer(parameters, self.OUTPUT_DTM, context)
        if dtm:
            if os.path.abspath(dtm) in (inp, out):
                raise core.InputError(self.tr("The DTM output must be a different file from the clouds."))
            core.check_output_folder(dtm)
        algorithm = core.CSF.from_scene(
            self.parameterAsEnum(parameters, self.SCENE, context),
            cloth_resolution=self.parameterAsDouble(parameters, self.CLOTH_RESOLUTION, context),
            class_threshold=self.parameterAsDouble(parameters, self.CLASS_THRESHOLD, context),
            iterations=self.parameterAsInt(parameters, self.ITERATIONS, context),
            time_step=self.parameterAsDouble(parameters, self.TIME_STEP, context),
            slope_smoothing=self.parameterAsBool(parameters, self.SLOPE_SMOOTHING, context),
        )

        steps = self.multi_step(3, feedback)
        feedback.pushDebugInfo("grove.core: " + core.kernel_status())
        feedback.pushInfo(self.tr("Reading {0}").format(inp))
        cloud = core.read_cloud(inp, output=out, **self._callbacks(steps))
        if cloud.crs is None:
            self.warn(feedback, self.tr(
                "The input has no CRS; the outputs will have none either. Assign one "
                "in the LAS header (e.g. with PDAL or CloudCompare) to georeference them."))

        steps.setCurrentStep(1)
        result, ground, included = classify_cloud(cloud, algorithm, self.monitor(steps))
        n_ground = int(ground.sum())
        n_off = int(included.sum()) - n_ground
        feedback.pushInfo(self.tr("{0} ground and {1} off-ground points ({2} left out as noise or "
                                  "withheld); {3} iterations.").format(
            n_ground, n_off, int((~included).sum()), result.iterations_run))

        steps.setCurrentStep(2)
        feedback.pushInfo(self.tr("Writing {0}").format(out))
        core.write_cloud(cloud, out, **self._callbacks(steps))
        results = {self.OUTPUT: out, self.GROUND_COUNT: n_ground, self.OFFGROUND_COUNT: n_off}
        if dtm:
            write_cloth_dtm(result.cloth, cloud, dtm)
            results[self.OUTPUT_DTM] = dtm
            self.style_output(context, dtm, "terrain.qml", self.tr("Cloth surface (DTM)"))
        steps.setProgress(100)
        return results

    def _callbacks(self, feedback):
        return {"progress": feedback.setProgress, "is_cancelled": feedback.isCanceled}


def classify_cloud(cloud, algorithm, monitor=None):
    """Run CSF on ``cloud`` in place: classes 2/1 and ``HeightAboveGround``.

    Noise (7, 18) and withheld points are left out of the simulation and keep
    their class; they still get a height above the cloth.

    Returns ``(GroundResult, ground mask (N,), included mask (N,))``.
    """
    import numpy as np

    from .. import core

    classes = cloud.classification
    included = ~core.noise_mask(classes, cloud.withheld)
    if not included.any():
        raise core.InputError(QCoreApplication.translate(
            "GroveAlgorithm",
            "Every point is classified as noise (7, 18) or withheld, so there is "
            "nothing to classify. Reset the classification of the cloud first."))
    xyz = cloud.xyz()
    sub = xyz if included.all() else xyz[included]
    result = core.classify_ground(sub, algorithm, progress=monitor, height_dtype=np.float32)
    if included.all():
        height = result.height
        ground = result.ground
    else:
        height = result.cloth.height_at(xyz[:, 0], xyz[:, 1])
        height = xyz[:, 2] - height
        height[included] = result.height
        ground = np.zeros(len(xyz), dtype=bool)
        ground[included] = result.ground
    del xyz, sub
    new = ground.view(np.uint8) + np.uint8(1)          # 2 ground, 1 off-ground
    new[~included] = classes[~included]
    cloud.set_classification(new)
    cloud.set_extra_dimension(core.HEIGHT_DIMENSION, np.asarray(height, dtype=np.float32),
                              description="Height above CSF cloth (m)")
    return result, ground, included


def write_cloth_dtm(cloth, cloud, path):
    """Write the cloth as a GeoTIFF whose cell centres are the cloth particles."""
    import numpy as np

    from .. import core

    res = cloth.resolution
    heights = np.asarray(cloth.heights, dtype=np.float32)
    ny, nx = heights.shape
    x0 = cloth.x0 + cloud.origin[0] - res / 2.0
    ytop = cloth.y0 + cloud.origin[1] + (ny - 1) * res + res / 2.0
    grid = core.GridSpec(float(x0), float(ytop), float(res), int(nx), int(ny))
    band = heights[::-1] + np.float32(cloud.origin[2])
    core.write_geotiff(path, [band.astype(np.float32)], grid, cloud.crs, nodata=-9999.0,
                       band_names=["cloth height"])
