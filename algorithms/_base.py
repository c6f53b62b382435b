"""The base class of every Grove Processing algorithm.

A Grove algorithm is a thin wrapper: it reads parameters, calls
:mod:`grove.core`, writes outputs and translates errors.  This module gives
all of them the same plumbing, in the style of QGIS's own algorithms:

* ``tr()`` with the class name as translation context;
* ``createInstance()``, group ids, ``helpUrl()`` pointing at the docs;
* ``canExecute()`` that explains how to install missing Python packages
  (never an ImportError at plugin load, as in qgis-processing-r);
* :meth:`GroveAlgorithm.monitor` turning a ``QgsProcessingFeedback`` into
  the progress/cancel callbacks of :mod:`grove.core`;
* ``processAlgorithm()`` that turns every :class:`grove.core.GroveError`
  into a ``QgsProcessingException`` with the core's message (no traceback);
* output styling and naming through layer post-processors (as in 3liz
  QuickOSM), with a reference kept to each post-processor.

Subclasses set the class attributes ``_name``, ``_display``, ``_group_id``
and ``_help`` and implement ``initAlgorithm`` and :meth:`execute` (not ``run``, which
is QGIS's own ``QgsProcessingAlgorithm.run`` used by ``processing.run``).
"""

import importlib
import os

from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingLayerPostProcessorInterface,
    QgsProcessingMultiStepFeedback,
    QgsProcessingParameterFile,
    QgsProcessingParameterFileDestination,
)
from qgis.PyQt.QtCore import QT_TRANSLATE_NOOP, QCoreApplication
from qgis.PyQt.QtGui import QIcon

from . import _compat

PLUGIN_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STYLE_DIR = os.path.join(PLUGIN_DIR, "styles")
ICON_DIR = os.path.join(PLUGIN_DIR, "icons")
DOCS_URL = "https://github.com/grove-gis/grove/blob/main/docs/algorithms.md"

#: group id -> English group name (translated through GroveAlgorithm.tr)
GROUPS = {
    "ground": "Ground",
    "orchardmaps": "Orchard maps",
    "trees": "Trees",
    "classification": "Classification",
    "evaluation": "Evaluation",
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
        "'python3 -m pip install --user {names}'.\n"
        "Then restart QGIS."
    ).format(names=names)


#: post-processors in use (QuickOSM keeps a reference the same way)
_STYLERS = []


def fit_style(layer):
    """Fit a loaded raster style to the layer's values, as its ``grove/fit`` property asks.

    ``minmax``: a pseudocolour ramp stored on 0..1 is stretched over the band's
    minimum..maximum (terrain heights differ from place to place);
    ``unique``: a paletted style gets one random colour per value (crown ids).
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
        shader = renderer.shader().rasterShaderFunction()
        old_lo, old_hi = renderer.classificationMin(), renderer.classificationMax()
        span = (old_hi - old_lo) or 1.0
        items = shader.colorRampItemList()
        for item in items:
            item.value = lo + (item.value - old_lo) / span * (hi - lo)
            item.label = f"{item.value:.1f}"
        shader.setColorRampItemList(items)
        shader.setMinimumValue(lo)
        shader.setMaximumValue(hi)
        renderer.setClassificationMin(lo)
        renderer.setClassificationMax(hi)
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
                fit_style(layer)
                layer.triggerRepaint()
        if self.name:
            layer.setName(self.name)


class GroveAlgorithm(QgsProcessingAlgorithm):
    """Base class; see the module docstring."""

    _name = ""
    _display = ""
    _group_id = "ground"
    _help = ""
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
        return self.tr(self._help)

    def helpUrl(self):  # noqa: N802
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

    # -- parameters helpers --------------------------------------------------
    def add_cloud_input(self, name, description, optional=False):
        param = QgsProcessingParameterFile(
            name, description, behavior=_compat.FILE_BEHAVIOR_FILE,
            fileFilter=self.tr(LAS_FILTER), optional=optional)
        self.addParameter(param)
        return param

    def add_cloud_output(self, name, description, optional=False):
        param = QgsProcessingParameterFileDestination(
            name, description, fileFilter=self.tr(LAS_DEST_FILTER), optional=optional,
            createByDefault=not optional)
        self.addParameter(param)
        return param

    def input_path(self, parameters, name, context):
        return self.parameterAsFile(parameters, name, context)

    def output_path(self, parameters, name, context, default_suffix=".laz"):
        """A destination path; an empty or temporary name gets ``default_suffix``."""
        path = self.parameterAsFileOutput(parameters, name, context)
        if path and not os.path.splitext(path)[1]:
            path += default_suffix
        return path

    # -- running -------------------------------------------------------------
    @staticmethod
    def monitor(feedback):
        """A :class:`grove.core.Monitor` reporting into ``feedback``."""
        from ..core import Monitor

        if feedback is None:
            return Monitor()
        return Monitor(feedback.setProgress, feedback.isCanceled)

    @staticmethod
    def multi_step(n_steps, feedback):
        return QgsProcessingMultiStepFeedback(n_steps, feedback)

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802
        from ..core import CancelledError, GroveError

        ok, message = self.canExecute()
        if not ok:
            raise QgsProcessingException(message)
        try:
            results = self.execute(parameters, context, feedback)
            if feedback is not None:
                # a QgsProcessingMultiStepFeedback's last step may stop short of 100 %
                # (QgsFeedback drops a repeated value); the run is done
                feedback.setProgress(100)
            return results
        except CancelledError:
            if feedback is not None:
                feedback.reportError(self.tr("Cancelled: no output was written."))
            raise QgsProcessingException(self.tr("Cancelled by the user; no output was written."))
        except GroveError as exc:
            raise QgsProcessingException(str(exc))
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
