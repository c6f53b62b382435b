"""What the build_models_*.py scripts share: QGIS start-up, a model builder and the writer."""

import os
import sys
import tempfile


def start_qgis():
    """A headless QGIS with Processing and Grove's provider; returns ``(app, plugin)``."""
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    from qgis.core import QgsApplication

    app = QgsApplication([], False)
    app.initQgis()
    sys.path.insert(0, "/usr/share/qgis/python/plugins")
    from processing.core.Processing import Processing

    Processing.initialize()
    from grove.plugin import GrovePlugin

    plugin = GrovePlugin(None)
    plugin.initProcessing()
    return app, plugin


def order_parameters(model):
    """Show the inputs in the order they were added (the input cloud first).

    A .model3 stores its parameter definitions as a map, sorted by name, and
    QGIS lists a model's inputs in that order unless the model has a parameter
    order (``setParameterOrder``, QGIS 3.14 and later), which it keeps in the file.
    """
    names = [d.name() for d in model.parameterDefinitions() if d.name() in model.parameterComponents()]
    if hasattr(model, "setParameterOrder"):
        model.setParameterOrder(names)


class ModelBuilder:
    """Adds parameters (one column, from the top) and children (placed by the caller) to a model."""

    def __init__(self, model):
        self.model = model
        self.y = 80.0

    def param(self, param, x=120.0):
        """Add the parameter definition ``param`` below the previous one."""
        from qgis.core import QgsProcessingModelParameter
        from qgis.PyQt.QtCore import QPointF

        comp = QgsProcessingModelParameter(param.name())
        comp.setPosition(QPointF(x, self.y))
        self.y += 70.0
        self.model.addModelParameter(param, comp)

    def child(self, alg_id, child_id, x, y_pos, sources, outputs=None):
        """Add a child algorithm; ``sources`` maps its parameters to sources, ``outputs`` maps a
        model output's name to ``(the child's output, label)``."""
        from qgis.core import QgsProcessingModelChildAlgorithm, QgsProcessingModelOutput
        from qgis.PyQt.QtCore import QPointF

        c = QgsProcessingModelChildAlgorithm(alg_id)
        c.setChildId(child_id)
        c.setDescription(child_id)
        c.setPosition(QPointF(x, y_pos))
        for name, src in sources.items():
            c.addParameterSources(name, [src])
        if outputs:
            outs = {}
            for out_name, (child_out, label) in outputs.items():
                o = QgsProcessingModelOutput(out_name, label)
                o.setChildId(child_id)
                o.setChildOutputName(child_out)
                o.setPosition(QPointF(x + 220.0, y_pos + 40.0 * len(outs)))
                outs[out_name] = o
            c.setModelOutputs(outs)
        self.model.addChildAlgorithm(c)
        return c


def write_model(model, path):
    """Validate ``model`` and write it to ``path`` atomically (a .model3); returns ``path``."""
    model.updateDestinationParameters()
    order_parameters(model)
    if hasattr(model, "validate"):
        ok, errors = model.validate()
        if not ok:
            raise SystemExit(f"The model {os.path.basename(path)} is not valid: " + "; ".join(errors))
    tmp = tempfile.NamedTemporaryFile(suffix=".model3", dir=os.path.dirname(path), delete=False)
    tmp.close()
    if not model.toFile(tmp.name):
        os.unlink(tmp.name)
        raise SystemExit(f"Could not write {path}")
    os.chmod(tmp.name, 0o644)
    os.replace(tmp.name, path)
    return path
