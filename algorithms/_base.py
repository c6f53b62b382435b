"""The base class of every Grove Processing algorithm.

A Grove algorithm is a thin wrapper: it maps its parameters to a
:mod:`grove.core` parameter object, calls one core verb, writes and styles
the outputs.  This module gives all of them the same plumbing, in the style
of QGIS's own algorithms:

* ``tr()`` with the class name as translation context;
* ``createInstance()``, group ids, help kept apart from the code
  (``help/en.yaml``, as ``processing/algs/help/qgis.yaml``) and a
  ``helpUrl()`` pointing at the help shipped with the plugin;
* ``canExecute()`` that explains how to install missing Python packages
  (never an ImportError at plugin load, as in qgis-processing-r);
* one progress idiom: :meth:`GroveAlgorithm.monitor` turns the
  ``QgsProcessingFeedback`` into a :class:`grove.core.Monitor`, whose
  sub-ranges (``mon.sub(a, b)``) the core verbs report into;
* one cancel path: a :class:`grove.core.CancelledError` from core, turned
  into one message here;
* every :class:`grove.core.GroveError` becomes a ``QgsProcessingException``
  with the core's message, translated when it has a catalogue code (no
  traceback);
* lengths: parameters are metres; :meth:`GroveAlgorithm.units_of` reads
  the units of an input's CRS (refusing degrees) and says what is
  converted;
* output styling and naming through layer post-processors (as in 3liz
  QuickOSM), with a reference kept to each post-processor.

Subclasses set the class attributes ``_name``, ``_display``, ``_group_id``
(and ``_requires``) and implement ``initAlgorithm`` and :meth:`execute`
(not ``run``, which is QGIS's own ``QgsProcessingAlgorithm.run``).
"""

import importlib
import os

from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingLayerPostProcessorInterface,
    QgsProcessingParameterFileDestination,
)
from qgis.PyQt.QtCore import QT_TRANSLATE_NOOP, QCoreApplication
from qgis.PyQt.QtGui import QIcon

from . import _compat

PLUGIN_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STYLE_DIR = os.path.join(PLUGIN_DIR, "styles")
ICON_DIR = os.path.join(PLUGIN_DIR, "icons")
HELP_FILE = os.path.join(PLUGIN_DIR, "help", "en.yaml")
HELP_HTML_DIR = os.path.join(PLUGIN_DIR, "help", "html")
DOCS_URL = "https://github.com/grove-gis/grove/blob/main/docs/algorithms.md"
#: translation context of the core's error catalogue (grove.core.errors.MESSAGES)
ERRORS_CONTEXT = "GroveErrors"

#: group id -> English group name (translated through GroveAlgorithm.tr)
GROUPS = {
    "ground": "Ground",
    "orchardmaps": "Orchard maps",
    "trees": "Trees",
    "classification": "Classification",
    "evaluation": "Evaluation",
    "tools": "Tools",
    "largeareas": "Large areas",
}

#: Python packages an algorithm may need -> how to get them
DEPENDENCY_HINTS = {
    "laspy": "laspy",
    "lazrs": "lazrs",
    "scipy": "scipy",
    "sklearn": "scikit-learn",
    "osgeo": "GDAL",
}

LAS_FILTER = QT_TRANSLATE_NOOP("GroveAlgorithm", "LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)")
LAS_DEST_FILTER = QT_TRANSLATE_NOOP("GroveAlgorithm", "LAZ point cloud (*.laz);;LAS point cloud (*.las)")



_HELP = {}


def help_texts():
    """The English help of every algorithm, keyed by algorithm name (read once)."""
    if not _HELP:
        import yaml

        with open(HELP_FILE, encoding="utf-8") as fh:
            _HELP.update(yaml.safe_load(fh))
    return _HELP


def missing_packages(modules):
    """The pip names of the ``modules`` that cannot be imported."""
    missing = []
    for mod in modules:
        try:
            importlib.import_module(mod)
        except Exception:
            missing.append(DEPENDENCY_HINTS.get(mod, mod))
    return missing


def install_hint(packages):
    """How to install ``packages`` into QGIS's Python, per operating system."""
    names = " ".join(packages)
    return QCoreApplication.translate(
        "GroveAlgorithm",
        "Grove needs the Python package(s) {names}, which QGIS's Python cannot "
        "import.\n"
        "- Windows (OSGeo4W / QGIS installer): open the 'OSGeo4W Shell' and run "
        "'python -m pip install {names}'.\n"
        "- macOS: run '/Applications/QGIS.app/Contents/MacOS/bin/python3 -m pip "
        "install {names}'.\n"
        "- Debian/Ubuntu: 'sudo apt install python3-scipy python3-sklearn' and "
        "'python3 -m pip install --user --break-system-packages {names}' (Debian 12 and "
        "Ubuntu 23.04 or later refuse pip without --break-system-packages).\n"
        "Then restart QGIS."
    ).format(names=names)


def translated_error(exc):
    """The message of a :class:`grove.core.GroveError`, translated when it has a code."""
    from ..core.errors import MESSAGES

    code = getattr(exc, "code", None)
    if code in MESSAGES:
        text = QCoreApplication.translate(ERRORS_CONTEXT, MESSAGES[code])
        try:
            return text.format(**exc.params)
        except (KeyError, IndexError, ValueError):  # a broken translation: the English message
            return str(exc)
    return str(exc)


#: post-processors in use (QuickOSM keeps a reference the same way)
_STYLERS = []


def _legend_decimals(shader, decimals):
    """Legend labels with ``decimals`` places (heights such as 249.01, not 249.011826)."""
    try:
        from qgis.core import QgsBasicNumericFormat, QgsColorRampLegendNodeSettings
    except ImportError:  # pragma: no cover
        return
    old = shader.legendSettings()
    settings = QgsColorRampLegendNodeSettings(old) if old is not None else QgsColorRampLegendNodeSettings()
    fmt = QgsBasicNumericFormat()
    fmt.setNumberDecimalPlaces(decimals)
    fmt.setShowTrailingZeros(True)
    settings.setNumericFormat(fmt)
    shader.setLegendSettings(settings)


def fit_style(layer):
    """Fit a loaded raster style to the layer's values, as its ``grove/fit`` property asks.

    ``minmax``: a pseudocolour ramp stored on 0..1 is stretched over the band's
    minimum..maximum (terrain heights differ from place to place);
    ``unique``: a paletted style gets one random colour per value (crown ids).

    The fitted renderer is a new one given to ``layer.setRenderer``, which tells
    the layer's legend (``rendererChanged``): changing the loaded renderer in
    place would leave the Layers panel showing the style's 0..1.
    """
    fit = layer.customProperty("grove/fit")
    if fit not in ("minmax", "unique"):
        return
    from qgis.core import (
        QgsPalettedRasterRenderer,
        QgsRandomColorRamp,
        QgsRasterBandStats,
        QgsSingleBandPseudoColorRenderer,
    )

    renderer = layer.renderer()
    if fit == "minmax" and isinstance(renderer, QgsSingleBandPseudoColorRenderer):
        stats = layer.dataProvider().bandStatistics(renderer.band(), QgsRasterBandStats.Min | QgsRasterBandStats.Max)
        lo, hi = stats.minimumValue, stats.maximumValue
        if not hi > lo:
            hi = lo + 1.0
        fitted = renderer.clone()
        shader = fitted.shader().rasterShaderFunction()
        old_lo, old_hi = renderer.classificationMin(), renderer.classificationMax()
        span = (old_hi - old_lo) or 1.0
        items = shader.colorRampItemList()
        for item in items:
            item.value = lo + (item.value - old_lo) / span * (hi - lo)
            item.label = f"{item.value:.1f}"
        shader.setColorRampItemList(items)
        shader.setMinimumValue(lo)
        shader.setMaximumValue(hi)
        _legend_decimals(shader, 2 if hi - lo < 100 else 1)
        fitted.shader().setMinimumValue(lo)
        fitted.shader().setMaximumValue(hi)
        fitted.setClassificationMin(lo)
        fitted.setClassificationMax(hi)
        layer.setRenderer(fitted)
    elif fit == "unique" and isinstance(renderer, QgsPalettedRasterRenderer):
        ramp = QgsRandomColorRamp()
        classes = QgsPalettedRasterRenderer.classDataFromRaster(
            layer.dataProvider(), renderer.band(), ramp)
        nodata = layer.dataProvider().sourceNoDataValue(renderer.band())
        classes = [c for c in classes if c.value != nodata]
        layer.setRenderer(QgsPalettedRasterRenderer(layer.dataProvider(), renderer.band(), classes))


class LayerStyler(QgsProcessingLayerPostProcessorInterface):
    """Applies a ``.qml`` style and a display name to a loaded output layer."""

    def __init__(self, qml=None, name=None):
        super().__init__()
        self.qml = qml
        self.name = name

    def postProcessLayer(self, layer, context, feedback):  # noqa: N802 (Qt API)
        if layer is None or not layer.isValid():
            return
        if self.qml:
            path = os.path.join(STYLE_DIR, self.qml)
            if os.path.exists(path):
                layer.loadNamedStyle(path)
                fit_style(layer)     # a new renderer: the legend follows (rendererChanged)
                layer.triggerRepaint()
        if self.name:
            layer.setName(self.name)


class GroveAlgorithm(QgsProcessingAlgorithm):
    """Base class; see the module docstring."""

    _name = ""
    _display = ""
    _group_id = "ground"
    #: modules this algorithm needs besides QGIS (checked by canExecute)
    _requires = ("numpy", "laspy", "lazrs")

    # -- identity ----------------------------------------------------------
    def tr(self, string):
        """``string`` translated in the context of the algorithm's class name.

        Strings of the base class and of module-level helpers that several
        algorithms share are kept in the context ``GroveAlgorithm``
        (``scripts/i18n.py``), which is looked up second.
        """
        text = QCoreApplication.translate(type(self).__name__, string)
        if text == string:
            text = QCoreApplication.translate("GroveAlgorithm", string)
        return text

    def createInstance(self):  # noqa: N802
        return type(self)()

    def name(self):
        return self._name

    def displayName(self):  # noqa: N802
        return self.tr(self._display)

    def group(self):
        return QCoreApplication.translate("GroveProvider", GROUPS[self._group_id])

    def groupId(self):  # noqa: N802
        return self._group_id

    def shortHelpString(self):  # noqa: N802
        return self.tr(help_texts().get(self._name, ""))

    def helpUrl(self):  # noqa: N802
        """The help page shipped with the plugin (works offline), else the online docs."""
        page = os.path.join(HELP_HTML_DIR, f"{self._name}.html")
        if os.path.exists(page):
            from qgis.PyQt.QtCore import QUrl

            return QUrl.fromLocalFile(page).toString()
        return f"{DOCS_URL}#{self._name}"

    def icon(self):
        path = os.path.join(ICON_DIR, f"{self._group_id}.svg")
        if not os.path.exists(path):
            path = os.path.join(ICON_DIR, "grove.svg")
        return QIcon(path)

    # -- dependencies ------------------------------------------------------
    def canExecute(self):  # noqa: N802
        missing = missing_packages(self._requires)
        if missing:
            return False, install_hint(missing)
        return True, ""

    # -- parameter helpers ---------------------------------------------------
    def add_cloud_input(self, name, description, optional=False):
        """A LAS/LAZ input: a point cloud layer where QGIS can load clouds (a file path is
        taken too), else a file (``_compat.point_cloud_layers``)."""
        param = _compat.cloud_input_parameter(name, description, self.tr(LAS_FILTER), optional)
        self.addParameter(param)
        return param

    def add_cloud_output(self, name, description, optional=False):
        """A LAS/LAZ destination; loaded as a point cloud layer where QGIS can (see output_path)."""
        param = QgsProcessingParameterFileDestination(
            name, description, fileFilter=self.tr(LAS_DEST_FILTER), optional=optional,
            createByDefault=not optional)
        param.setMetadata({"grove_cloud_output": True})
        self.addParameter(param)
        return param

    def input_path(self, parameters, name, context):
        """A checked, absolute LAS/LAZ input path (a loaded point cloud layer: its file).

        A cloud without points is refused here, with the catalogue's "has no
        points", the same words for every algorithm and model.
        """
        from ..core import InputError
        from ..core.io import check_input_path, header_of

        path = check_input_path(_compat.cloud_input_path(self, parameters, name, context))
        if int(getattr(header_of(path), "point_count", 1)) == 0:
            raise InputError.of("empty_cloud", path=path)
        return path

    def output_path(self, parameters, name, context, default_suffix=".laz"):
        """A destination path; an empty or temporary name gets ``default_suffix``.

        A cloud output (``add_cloud_output``) is loaded on completion as a point
        cloud layer, styled by class, where QGIS has a point cloud provider.
        """
        path = self.parameterAsFileOutput(parameters, name, context)
        if path and not os.path.splitext(path)[1]:
            path += default_suffix
        param = self.parameterDefinition(name)
        if path and param is not None and (param.metadata() or {}).get("grove_cloud_output"):
            styler = LayerStyler("classification.qml", param.description())
            if _compat.load_cloud_on_completion(context, path, param.description(), styler):
                _STYLERS.append(styler)
        return path

    # -- lengths -------------------------------------------------------------
    def units_of(self, crs, feedback, what=None):
        """The :class:`grove.core.Units` of an input's CRS, said in the log when not metres.

        Every length parameter is in metres; Grove computes in metres and
        writes rasters and point attributes in the CRS's units.  A
        geographic CRS (degrees) is refused.
        """
        from ..core.io import units

        u = units(crs, what or "point cloud")
        if crs is None and feedback is not None:
            self.warn(feedback, self.tr(
                "The input has no CRS; its coordinates are taken as metres and the outputs have "
                "no CRS either. Assign one in the LAS header (e.g. with PDAL or CloudCompare) "
                "to georeference them."))
        if not u.metric and feedback is not None:
            feedback.pushInfo(self.tr(
                "The CRS is measured in {0} ({1:g} m; heights in {2}, {3:g} m): the lengths you "
                "gave in metres are converted, Grove computes in metres, and rasters and point "
                "attributes are written in the CRS's units. Heights, areas and distances in "
                "tables and reports are in metres.").format(
                    u.name, u.horizontal, u.vertical_name, u.vertical))
        return u

    # -- running -------------------------------------------------------------
    @staticmethod
    def monitor(feedback):
        """A :class:`grove.core.Monitor` reporting into ``feedback`` (the one progress idiom)."""
        from ..core import Monitor

        if feedback is None:
            return Monitor()
        return Monitor(feedback.setProgress, feedback.isCanceled)

    def step(self, feedback, text):
        """Name the step that starts, in the progress bar and the log."""
        if feedback is not None:
            feedback.setProgressText(text)
            feedback.pushInfo(text)

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        from ..core import CancelledError, GroveError

        ok, message = self.canExecute()
        if not ok:
            raise QgsProcessingException(message)
        try:
            results = self.execute(parameters, context, feedback)
            if feedback is not None:
                feedback.setProgress(100)
            return results
        except CancelledError:
            raise QgsProcessingException(self.tr("Cancelled by the user; no output was written."))
        except GroveError as exc:
            raise QgsProcessingException(translated_error(exc))
        except QgsProcessingException:
            raise
        except MemoryError:
            raise QgsProcessingException(self.tr(
                "Out of memory. Use a coarser resolution, or split the cloud into tiles."))
        except OSError as exc:     # a full disk, a file removed or locked while running
            raise QgsProcessingException(self.tr(
                "A file could not be read or written ({0}); no output was kept. Check the free "
                "disk space and the permissions of the input and output folders.").format(
                    exc.strerror or exc))

    def execute(self, parameters, context, feedback):
        """Do the work; return the results dict.  Implemented by subclasses."""
        raise NotImplementedError

    # -- output styling --------------------------------------------------------
    def style_output(self, context, layer_path_or_id, qml=None, name=None):
        """Style and name an output layer when QGIS loads it on completion."""
        if not layer_path_or_id or not context.willLoadLayerOnCompletion(layer_path_or_id):
            return
        styler = LayerStyler(qml, name)
        # Processing runs a copy of the algorithm and deletes it before the
        # layers are loaded: keep the post-processor alive at module level.
        _STYLERS.append(styler)
        del _STYLERS[:-1000]
        context.layerToLoadOnCompletionDetails(layer_path_or_id).setPostProcessor(styler)

    def warn(self, feedback, message):
        if feedback is not None:
            feedback.pushWarning(message) if hasattr(feedback, "pushWarning") else feedback.reportError(message)

    def report_low_vegetation(self, feedback, params, count):
        """Log how many points the orchard map's low-vegetation rule counted as ground."""
        if params.min_obstacle_height_used > 0:
            feedback.pushInfo(self.tr(
                "Low vegetation: {0} off-ground points with nothing {1:g} m high within {2:g} m "
                "counted as ground (MIN_OBSTACLE_HEIGHT; 0 turns this off).").format(
                count, params.min_obstacle_height_used, params.obstacle_radius))

    def report_gap_tops(self, feedback, count, params, scale):
        """Log how many trees the gap tops (GAP_DISTANCE) added, at the crown scale ``scale``."""
        if params.gap_distance > 0 and scale is not None and scale.estimated:       # as detect_trees
            feedback.pushInfo(self.tr(
                "Gap tops: {0} added where the canopy lay more than {1:g} crown spacings "
                "({2:.2f} m) from every tree (GAP_DISTANCE; 0 turns this off).").format(
                count, params.gap_distance, params.gap_distance * scale.spacing))

    def report_crown_scale(self, feedback, scale, text=None):
        """Log the crown spacing a detection used (and the planting grid, when that set it)."""
        if scale is None:
            return
        feedback.pushInfo((text or self.tr("Crown spacing estimated from the CHM: {0:.2f} m.")).format(
            scale.spacing))
        lattice = scale.lattice_spacing
        if lattice == lattice and abs(lattice - scale.spacing) <= 1e-6 * lattice:   # the grid set it
            feedback.pushInfo(self.tr("The canopy shows a planting grid: {0:.1f} m² per tree "
                                      "(a spacing of {1:.2f} m).").format(lattice ** 2, lattice))
        chosen = scale.smoothing_scale
        if chosen == chosen:                                   # NaN: no choice was made
            feedback.pushInfo(self.tr("Smoothing chosen per scene (SMOOTHING_SCALE against "
                                      "SMOOTHING_CHOICES): sigma {0:g} crown spacings ({1:.2f} m).").format(
                chosen, chosen * scale.spacing))
