"""Parameters several Grove algorithms share: definitions and how they are read.

No algorithm imports another algorithm module; what they share is here
(parameters) and in :mod:`._outputs` (writing outputs).  Every length is in
metres.
"""

import os

from qgis.core import (
    QgsProcessingOutputNumber,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFileDestination,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterDestination,
)
from qgis.PyQt.QtCore import QT_TRANSLATE_NOOP

from . import _compat

#: the PRIOR enum, in order
PRIOR_KINDS = ("data", "uniform", "manual")
#: the DTM_METHOD enum, in order
DTM_METHODS = ("tin", "idw")
#: the scene enum of the cloth simulation (rigidness 1, 2, 3), in order
SCENES = (QT_TRANSLATE_NOOP("GroveAlgorithm", "Steep slope"), QT_TRANSLATE_NOOP("GroveAlgorithm", "Relief"),
          QT_TRANSLATE_NOOP("GroveAlgorithm", "Flat"))


def number(alg, name, label, default, minimum=None, integer=False, advanced=False, optional=False):
    """Add a number parameter (double unless ``integer``)."""
    kwargs = {"type": _compat.NUMBER_INTEGER if integer else _compat.NUMBER_DOUBLE,
              "defaultValue": default, "optional": optional}
    if minimum is not None:
        kwargs["minValue"] = minimum
    param = QgsProcessingParameterNumber(name, label, **kwargs)
    if advanced:
        _compat.set_advanced(param)
    alg.addParameter(param)
    return param


def add_scene(alg, name, label, default=1):
    alg.addParameter(QgsProcessingParameterEnum(
        name, label, options=[alg.tr(s) for s in SCENES], defaultValue=default))


#: the GROUND_METHOD enum of the workflows, in order (grove.core's names)
GROUND_METHODS = ("csf", "adaptive")


def add_ground_method(alg, default, label):
    """GROUND_METHOD: 0 = the cloth simulation as in the paper, 1 = the adaptive filter."""
    alg.addParameter(QgsProcessingParameterEnum(
        "GROUND_METHOD", label,
        options=[alg.tr("Cloth simulation (CSF, as the paper)"), alg.tr("Adaptive (grove:classifyground)")],
        defaultValue=default))


def add_terrain_check(alg):
    """TERRAIN_CHECK (advanced, default on): the palm heights against the cloth's terrain checked
    with the adaptive filter (:attr:`grove.core.trees.PalmInventoryParams.terrain_check`)."""
    from qgis.core import QgsProcessingParameterBoolean

    alg.addParameter(_compat.set_advanced(QgsProcessingParameterBoolean(
        "TERRAIN_CHECK", alg.tr("Check the cloth's terrain for the heights (adaptive filter)"),
        defaultValue=True)))


def ground_method(alg, parameters, context):
    return GROUND_METHODS[alg.parameterAsEnum(parameters, "GROUND_METHOD", context)]


def class_list(alg, parameters, name, context, what):
    """Class codes from a comma list parameter such as ``"7,18"`` (empty -> ``()``)."""
    from ..core.classes import parse_class_list

    return parse_class_list(alg.parameterAsString(parameters, name, context), what)


# -- the Beta prior ------------------------------------------------------------------


def add_prior_parameters(alg, advanced=False):
    alg.addParameter(QgsProcessingParameterEnum(
        "PRIOR", alg.tr("Prior"),
        options=[alg.tr("Data-driven (from the cloud)"), alg.tr("Uniform Beta(1, 1)"),
                 alg.tr("Manual (Alpha, Beta)")],
        defaultValue=0))
    for name, label in (("ALPHA", alg.tr("Alpha (manual prior)")), ("BETA", alg.tr("Beta (manual prior)"))):
        number(alg, name, label, 1.0, advanced=advanced, optional=True)


def prior_from_parameters(alg, parameters, context):
    """``(kind, alpha, beta)``; alpha and beta checked when the prior is manual."""
    from ..core.occupancy import resolve_prior

    kind = PRIOR_KINDS[alg.parameterAsEnum(parameters, "PRIOR", context)]
    alpha = beta = None
    if kind == "manual":
        alpha = alg.parameterAsDouble(parameters, "ALPHA", context)
        beta = alg.parameterAsDouble(parameters, "BETA", context)
        resolve_prior("manual", alpha=alpha, beta=beta)
    return kind, alpha, beta


# -- occupancy map outputs: GeoTIFF, counts, ROS -------------------------------------


def add_map_outputs(alg):
    """The occupancy map, the optional counts and ROS map, and the numeric outputs."""
    alg.addParameter(QgsProcessingParameterRasterDestination("OUTPUT", alg.tr("Occupancy map")))
    alg.addParameter(QgsProcessingParameterRasterDestination(
        "OUTPUT_COUNTS", alg.tr("Counts (n, k, posterior std)"), optional=True, createByDefault=False))
    alg.addParameter(QgsProcessingParameterFileDestination(
        "OUTPUT_ROS", alg.tr("ROS map (map_server YAML)"), fileFilter=alg.tr("ROS map YAML (*.yaml)"),
        optional=True, createByDefault=False))
    number(alg, "FREE_THRESH", alg.tr("ROS free threshold"), 0.196, advanced=True)
    number(alg, "OCCUPIED_THRESH", alg.tr("ROS occupied threshold"), 0.65, advanced=True)
    alg.addOutput(QgsProcessingOutputNumber("ALPHA_USED", alg.tr("Prior alpha used")))
    alg.addOutput(QgsProcessingOutputNumber("BETA_USED", alg.tr("Prior beta used")))
    alg.addOutput(QgsProcessingOutputNumber("COVERAGE", alg.tr("Share of cells observed")))
    alg.addOutput(QgsProcessingOutputNumber("CELLS", alg.tr("Cells in the grid")))


def raster_output(alg, parameters, name, context, inputs=()):
    """A raster destination path (``.tif`` added if missing), its folder checked; None if unset."""
    from ..core.io import check_output_folder

    path = alg.parameterAsOutputLayer(parameters, name, context)
    if not path:
        return None
    if not os.path.splitext(path)[1]:
        path += ".tif"
    path = os.path.abspath(path)
    check_distinct(alg, path, inputs)
    check_output_folder(path)
    return path


def check_distinct(alg, path, others):
    """Refuse an output that is an input or another output."""
    from ..core import InputError

    for other in others:
        if other and os.path.abspath(other) == os.path.abspath(path):
            raise InputError(alg.tr(
                "The output '{0}' is used twice (or is the input). Give every output its "
                "own file name.").format(path))


def map_outputs(alg, parameters, context, inputs):
    """Every map output checked before any work: ``(out, counts, ros, free, occupied)``."""
    from ..core import InputError
    from ..core.occupancy import check_ros_output, check_ros_thresholds

    out = raster_output(alg, parameters, "OUTPUT", context, inputs)
    if not out:
        raise InputError(alg.tr("No occupancy map output was given. Choose a .tif file."))
    counts = raster_output(alg, parameters, "OUTPUT_COUNTS", context, list(inputs) + [out])
    ros = alg.parameterAsFileOutput(parameters, "OUTPUT_ROS", context)
    ros = check_ros_output(ros) if ros else None
    free_t = alg.parameterAsDouble(parameters, "FREE_THRESH", context)
    occ_t = alg.parameterAsDouble(parameters, "OCCUPIED_THRESH", context)
    check_ros_thresholds(free_t, occ_t)
    return out, counts, ros, free_t, occ_t


# -- pouring -----------------------------------------------------------------------------

#: name, label, default, minimum, advanced, PouringParams field
POURING_PARAMS = [
    ("SMOOTHING_SIZE", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                         "Gaussian smoothing window (m; sigma = window / 6; 0 = automatic)"),
     2.75, 0.0, False, "smoothing_window"),
    ("MIN_HEIGHT", QT_TRANSLATE_NOOP("GroveAlgorithm", "Minimum tree height (m)"), 3.5, None, False, "min_height"),
    ("MAX_CROWN_RADIUS", QT_TRANSLATE_NOOP("GroveAlgorithm", "Maximum crown radius (m; 0 = automatic)"), 7.0, 0.0,
     False, "max_crown_radius"),
    ("N_RAYS", QT_TRANSLATE_NOOP("GroveAlgorithm", "Number of rays"), 32, 3, False, "n_rays"),
    ("TOP_RADIUS", QT_TRANSLATE_NOOP("GroveAlgorithm", "Top window radius (m)"), 1.75, 0.0, True, "top_radius"),
    ("MIN_PROMINENCE", QT_TRANSLATE_NOOP("GroveAlgorithm", "Minimum prominence of a top (m)"), 0.5, 0.0, True,
     "min_prominence"),
    ("MERGE_DISTANCE", QT_TRANSLATE_NOOP("GroveAlgorithm", "Merge tops closer than (m; 0 = off)"), 0.0, 0.0, True,
     "merge_distance"),
    ("MERGE_PROMINENCE", QT_TRANSLATE_NOOP("GroveAlgorithm", "... unless their saddle is deeper than (m)"), 2.0,
     0.0, True, "merge_prominence"),
    ("TOP_DEPTH", QT_TRANSLATE_NOOP("GroveAlgorithm", "Position: centroid of the top region this deep (m)"), 0.5,
     0.0, True, "top_depth"),
    ("SADDLE_RISE", QT_TRANSLATE_NOOP("GroveAlgorithm", "Ray correction: rise that marks a saddle (m)"), 0.5,
     0.01, True, "saddle_rise"),
    ("RADIUS_TOLERANCE", QT_TRANSLATE_NOOP("GroveAlgorithm", "Ray correction: radius tolerance (fraction)"), 0.35,
     0.01, True, "radius_tolerance"),
    ("MIN_BORDER_ANGLE", QT_TRANSLATE_NOOP("GroveAlgorithm", "Ray correction: sharpest border angle (degrees)"),
     60.0, 0.0, True, "min_border_angle"),
    # the crown scale (used by the blob markers and whatever is automatic)
    ("SMOOTHING_SCALE", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                          "Automatic smoothing: sigma as a fraction of the crown spacing"),
     0.08, 0.01, True, "smoothing_scale"),
    ("DEFAULT_SPACING", QT_TRANSLATE_NOOP("GroveAlgorithm", "Crown spacing when it cannot be estimated (m)"),
     6.0, 0.1, True, "default_spacing"),
    ("TOP_WINDOW", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                     "Top window as a fraction of the crown spacing (0 = use the radius)"),
     0.0, 0.0, True, "top_window"),
    ("SHAPE_MERGE", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                      "Shape merging: largest merged crown (squared crown spacings; 0 = off)"),
     0.0, 0.0, True, "shape_merge"),
    ("MAX_ELONGATION", QT_TRANSLATE_NOOP("GroveAlgorithm", "Shape merging: largest elongation of a merged crown"),
     1.5, 1.0, True, "max_elongation"),
    ("SHAPE_MERGE_PROMINENCE", QT_TRANSLATE_NOOP("GroveAlgorithm", "Shape merging: deepest saddle crossed (m)"),
     2.0, 0.0, True, "shape_merge_prominence"),
    ("FRAGMENT_AREA", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                        "Fragments: largest crown joined to a higher one (squared crown spacings; "
                                        "0 = off)"),
     0.0, 0.0, True, "fragment_area"),
    ("FRAGMENT_DISTANCE", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                            "Fragments: largest distance to the higher top (crown spacings)"),
     0.5, 0.0, True, "fragment_distance"),
    ("MARKER_SCALE", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                       "Blob markers: Laplacian-of-Gaussian sigma as a fraction of the crown "
                                       "spacing (0 = off)"),
     0.18, 0.0, True, "marker_scale"),
    ("MIN_TOP_DISTANCE", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                           "Closest tops of two trees (crown spacings at their height; "
                                           "0 = off)"),
     0.0, 0.0, True, "min_top_distance"),
    ("ORPHAN_DISTANCE", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                          "Markers without a top: a marker this far from every top is "
                                          "a tree (crown spacings; 0 = off)"),
     0.6, 0.0, True, "orphan_distance"),
    ("ORPHAN_DROP", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                      "Markers without a top: ... this far below the top beside it (m)"),
     1.0, 0.0, True, "orphan_drop"),
    ("GAP_DISTANCE", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                       "Gap tops: canopy this far from every tree gets a tree "
                                       "(crown spacings; 0 = off)"),
     0.0, 0.0, True, "gap_distance"),
    ("LOW_TOP_DEPTH", QT_TRANSLATE_NOOP("GroveAlgorithm",
                                        "Low crowns: a second pour this far below the minimum height (m; "
                                        "0 = off)"),
     0.0, 0.0, True, "low_top_depth"),
]

#: The names of POURING_PARAMS, in order.
POURING_NAMES = tuple(row[0] for row in POURING_PARAMS)


def pouring_defaults(base):
    """``{parameter name: default}`` of the pouring parameters for a PouringParams ``base``."""
    return {name: getattr(base, field) for name, _l, _d, _m, _a, field in POURING_PARAMS}


def add_pouring_parameters(alg, base=None, include=None, advanced=()):
    """Add the pouring parameters, their defaults those of ``base`` (a PouringParams)."""
    for name, label, default, minimum, adv, field in POURING_PARAMS:
        if include is not None and name not in include:
            continue
        if base is not None:
            default = getattr(base, field)
        number(alg, name, alg.tr(label), default, minimum,
               integer=name == "N_RAYS", advanced=adv or name in advanced)
    if include is None or "SMOOTHING_CHOICES" in include:
        from qgis.core import QgsProcessingParameterString

        from ..core.trees.pouring import format_smoothing_choices

        choices = () if base is None else base.smoothing_choices
        alg.addParameter(_compat.set_advanced(QgsProcessingParameterString(
            "SMOOTHING_CHOICES",
            alg.tr("Automatic smoothing: scales to choose from per scene (comma list; empty = "
                   "the smoothing scale alone)"),
            defaultValue=format_smoothing_choices(choices), optional=True)))
    if include is None or "RAY_CORRECTION" in include:
        alg.addParameter(_compat.set_advanced(QgsProcessingParameterBoolean(
            "RAY_CORRECTION", alg.tr("Ray-based crown correction"), defaultValue=True)))


def pouring_params_from(alg, parameters, context, base=None):
    """PouringParams from the algorithm's parameters (absent ones keep ``base``)."""
    from dataclasses import replace

    from ..core.trees import PouringParams

    values = {}
    names = {p.name() for p in alg.parameterDefinitions()}
    for name, _label, _default, _minimum, _advanced, field in POURING_PARAMS:
        if name in names:
            read = alg.parameterAsInt if name == "N_RAYS" else alg.parameterAsDouble
            values[field] = read(parameters, name, context)
    if "RAY_CORRECTION" in names:
        values["ray_correction"] = alg.parameterAsBool(parameters, "RAY_CORRECTION", context)
    if "SMOOTHING_CHOICES" in names:
        from ..core.trees.pouring import parse_smoothing_choices

        values["smoothing_choices"] = parse_smoothing_choices(
            alg.parameterAsString(parameters, "SMOOTHING_CHOICES", context))
    return replace(base or PouringParams(), **values)


#: the orchard chain's numbers: (parameter, label, default), in metres
ORCHARD_NUMBERS = (
    ("COARSE_RESOLUTION", QT_TRANSLATE_NOOP("GroveAlgorithm", "Coarse cloth resolution (m)"), 2.0),
    ("BELOW_TOLERANCE", QT_TRANSLATE_NOOP("GroveAlgorithm", "Tolerance below the coarse cloth (m)"), 0.2),
    ("MAX_HEIGHT", QT_TRANSLATE_NOOP("GroveAlgorithm", "Maximum height above ground (m)"), 6.0),
    ("FINE_RESOLUTION", QT_TRANSLATE_NOOP("GroveAlgorithm", "Fine cloth resolution (m)"), 0.5),
    ("FINE_THRESHOLD", QT_TRANSLATE_NOOP("GroveAlgorithm", "Fine classification threshold (m)"), 0.2),
    ("CELL_SIZE", QT_TRANSLATE_NOOP("GroveAlgorithm", "Cell size (m)"), 0.05),
)

#: GROUND_METHOD's default in the orchard map: the adaptive filter (chosen on the
#: orchard family's tuning seeds: never worse than the coarse cloth, better on slopes)
ORCHARD_GROUND_DEFAULT = 1


def add_orchard_parameters(alg):
    """The parameters of the orchard chain (grove:orchardmap and its tiled form)."""
    from qgis.core import QgsProcessingParameterBoolean

    add_ground_method(alg, ORCHARD_GROUND_DEFAULT, alg.tr("Ground under the height band"))
    add_scene(alg, "COARSE_SCENE", alg.tr("Coarse scene"))
    for name, label, default in ORCHARD_NUMBERS:
        number(alg, name, alg.tr(label), default)
    add_prior_parameters(alg, advanced=True)
    alg.addParameter(_compat.set_advanced(QgsProcessingParameterBoolean(
        "REFINE", alg.tr("Grove refinement: smoothed fine cloth with a vote of the plain one"),
        defaultValue=True)))
    alg.addParameter(_compat.set_advanced(QgsProcessingParameterBoolean(
        "DETREND", alg.tr("Remove the site's mean tilt before the cloths (with the refinement)"),
        defaultValue=True)))
    alg.addParameter(_compat.set_advanced(QgsProcessingParameterBoolean(
        "FLATTEN", alg.tr("Fine cloth over the heights above the band's ground (with the refinement)"),
        defaultValue=True)))
    number(alg, "NEIGHBOURHOOD",
           alg.tr("Neighbourhood prior strength (points, with the refinement; 0 = off)"), 3.0,
           minimum=0.0, advanced=True)
    number(alg, "SIDE_STEP",
           alg.tr("Obstacle sides: height step to a neighbouring obstacle (m, with the refinement; 0 = off)"),
           0.1, minimum=0.0, advanced=True)
    from ..core import occupancy

    number(alg, "MIN_OBSTACLE_HEIGHT",
           alg.tr("Low vegetation: minimum obstacle height (m, with the refinement; 0 = off)"),
           occupancy.OrchardMapParams().min_obstacle_height_used, minimum=0.0, advanced=True)


def orchard_params_from(alg, parameters, context):
    """:class:`grove.core.occupancy.OrchardMapParams` from :func:`add_orchard_parameters`' values."""
    from ..core import occupancy

    num = {name.lower(): alg.parameterAsDouble(parameters, name, context)
           for name, _label, _default in ORCHARD_NUMBERS}
    prior, alpha, beta = prior_from_parameters(alg, parameters, context)
    refine = alg.parameterAsBool(parameters, "REFINE", context)
    return occupancy.OrchardMapParams(
        coarse_scene=alg.parameterAsEnum(parameters, "COARSE_SCENE", context),
        prior=prior, alpha=alpha, beta=beta, refine=refine,
        detrend=alg.parameterAsBool(parameters, "DETREND", context) if refine else None,
        flatten=alg.parameterAsBool(parameters, "FLATTEN", context) if refine else None,
        neighbourhood=alg.parameterAsDouble(parameters, "NEIGHBOURHOOD", context) if refine else None,
        **({"side_step": alg.parameterAsDouble(parameters, "SIDE_STEP", context)} if refine else {}),
        min_obstacle_height=(alg.parameterAsDouble(parameters, "MIN_OBSTACLE_HEIGHT", context)
                             if refine else None),
        ground_method=ground_method(alg, parameters, context), **num)


#: a smoothing window from this many metres is most likely a number of pixels from before
#: SMOOTHING_SIZE became a length (11 px at 0.25 m = 2.75 m)
WIDE_SMOOTHING = 8.0

#: palm CHMs coarser than this were measured to lose palms (docs/accuracy.md, "CHM cell size")
PALM_CELL = 0.3


def check_smoothing(alg, feedback, pouring):
    """Warn about a smoothing window wide enough to be an old number of pixels; say that a fixed
    window leaves SMOOTHING_CHOICES unused."""
    w = float(pouring.smoothing_window)
    if w > 0 and pouring.smoothing_choices:
        feedback.pushInfo(alg.tr("SMOOTHING_SIZE is fixed ({0:g} m): SMOOTHING_CHOICES is not used "
                                 "(it chooses the automatic smoothing).").format(w))
    if w >= WIDE_SMOOTHING:
        alg.warn(feedback, alg.tr(
            "SMOOTHING_SIZE is {0:g} m (sigma {1:.2f} m), wide enough to merge neighbouring crowns. "
            "It is a length in metres since Grove 0.1.0, no longer a number of pixels: 11 px at "
            "0.25 m are 2.75 m; 0 chooses it from the crowns.").format(w, w / 6))


def check_palm_resolution(alg, feedback, params):
    """Warn when the palm inventory's CHM is coarser than the cells its defaults were chosen on."""
    if float(params.resolution) > PALM_CELL and params.pouring.automatic:
        alg.warn(feedback, alg.tr(
            "RESOLUTION is {0:g} m. The palm defaults were chosen on canopy height models of 0.25 m "
            "cells; on coarser ones the crown spacing is estimated too small where crowns touch "
            "(at 0.5 m the worst of 96 test plantations fell from 0.93 to 0.79 in mapping "
            "accuracy). Keep 0.25 m unless the cloud is too sparse for it.").format(
                float(params.resolution)))


def palm_params_from(alg, parameters, context):
    """The PalmInventoryParams of grove:palminventory and grove:palminventorytiles."""
    from ..core import trees

    return trees.PalmInventoryParams(
        resolution=alg.parameterAsDouble(parameters, "RESOLUTION", context),
        voxel_size=alg.parameterAsDouble(parameters, "VOXEL_SIZE", context),
        pouring=pouring_params_from(alg, parameters, context, base=trees.PALM_PARAMS),
        palm_classes=class_list(alg, parameters, "PALM_CLASSES", context, alg.tr("palm classes")),
        ground_classes=class_list(alg, parameters, "GROUND_CLASSES", context, alg.tr("ground classes")),
        ground_method=ground_method(alg, parameters, context),
        terrain_check=alg.parameterAsBool(parameters, "TERRAIN_CHECK", context))
