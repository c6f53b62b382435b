"""Shared fixtures for Grove's tests.

- ``grove_processing``: QGIS Processing initialised with the Grove provider
  (use it for ``processing.run('grove:...')``).
- ``run_alg(alg_id, params, feedback=None)``: processing.run with a fresh
  context; returns the results dict.
- ``qgis_process(*args)``: runs ``scripts/qgis_process`` in a subprocess and
  returns the ``CompletedProcess`` (text mode).  ``qgis_process_json`` parses
  ``--json`` output.
- ``shared_data``: the ``../shared/data`` folder; tests that need it are
  skipped with a visible reason when it is absent (CI has it).
- ``data_dir``: ``tests/data``.
"""

import json
import os
import subprocess
import sys

import pytest

TESTS = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(TESTS)
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "data"))
QGIS_PROCESS = os.path.join(ROOT, "scripts", "qgis_process")

for _p in (TESTS, os.path.join(ROOT, "scripts")):  # tests/lasfactory.py, scripts/*.py
    if _p not in sys.path:
        sys.path.insert(0, _p)


_KEEP = []


@pytest.fixture(scope="session")
def data_dir():
    return os.path.join(TESTS, "data")


@pytest.fixture(scope="session")
def shared_data():
    if not os.path.isdir(SHARED):
        pytest.skip(f"real data not available: {SHARED} is missing (CI has it)")
    return SHARED


@pytest.fixture(scope="session")
def grove_processing(qgis_app, qgis_processing):
    """Processing with the Grove provider registered (once per session)."""
    from qgis.core import QgsApplication

    registry = QgsApplication.processingRegistry()
    if registry.providerById("grove") is None:
        from grove.plugin import GrovePlugin

        plugin = GrovePlugin(None)
        plugin.initProcessing()
        _KEEP.append(plugin)  # keep it alive for the session
    return registry.providerById("grove")


@pytest.fixture
def run_alg(grove_processing):
    """``run_alg(alg_id, params, feedback=None, context=None)`` -> results dict."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback, QgsProject

    def _run(alg_id, params, feedback=None, context=None):
        if context is None:
            context = QgsProcessingContext()
            context.setProject(QgsProject.instance())
        return processing.run(alg_id, params, feedback=feedback or QgsProcessingFeedback(),
                              context=context)

    return _run


def _env():
    env = dict(os.environ)
    env.pop("QGIS_CUSTOM_CONFIG_PATH", None)
    return env


@pytest.fixture(scope="session")
def qgis_process():
    """Run ``scripts/qgis_process`` with the given arguments (cwd: a temp dir)."""

    def _run(*args, cwd=None, env=None, timeout=600):
        full_env = _env()
        if env:
            full_env.update(env)
        return subprocess.run([QGIS_PROCESS, *map(str, args)], cwd=cwd or "/tmp",
                              capture_output=True, text=True, env=full_env, timeout=timeout)

    return _run


@pytest.fixture(scope="session")
def qgis_process_json(qgis_process):
    """Run ``qgis_process --json run ALG -- K=V ...``; returns (proc, parsed or None)."""

    def _run(alg_id, params, **kw):
        args = ["--json", "run", alg_id, "--"] + [f"{k}={v}" for k, v in params.items()]
        proc = qgis_process(*args, **kw)
        parsed = None
        start = proc.stdout.find("{")
        if start >= 0:
            try:
                parsed = json.loads(proc.stdout[start:])
            except ValueError:
                parsed = None
        return proc, parsed

    return _run


class CancellingFeedback:
    """Factory for a QgsProcessingFeedback that cancels once progress reaches a percentage."""

    @staticmethod
    def make(at_percent):
        from qgis.core import QgsProcessingFeedback

        fb = QgsProcessingFeedback()

        def _on_progress(p):
            if p >= at_percent and not fb.isCanceled():
                fb.cancel()

        fb.progressChanged.connect(_on_progress)
        fb._keep = _on_progress
        return fb


@pytest.fixture
def cancelling_feedback():
    """``cancelling_feedback(30)``: a feedback that cancels at 30 % progress."""
    return CancellingFeedback.make


@pytest.fixture
def info_log():
    """A QgsProcessingFeedback that keeps every ``pushInfo`` line in ``.lines``."""
    from qgis.core import QgsProcessingFeedback

    class Log(QgsProcessingFeedback):
        def __init__(self):
            super().__init__()
            self.lines = []

        def pushInfo(self, info):  # noqa: N802 (Qt API)
            self.lines.append(info)

    return Log()


#: files whose tests are slow as a whole: Dask clusters, the official CSF library on the
#: ISPRS samples, large cancel inputs, classifier training, compiled-against-numpy runs on
#: millions of points, German runs through qgis_process, LAZ layer copies of large files
SLOW_FILES = {"test_tiles.py", "test_csf_agreement.py", "test_cancel.py", "test_multiscale_inventory.py",
              "test_multiscale_accuracy.py", "test_palm_models.py", "test_jit.py", "test_errors_de.py",
              "test_lazpatch.py", "test_multiscale_alg.py"}
#: fixtures that start a QGIS process (2-3 s each) or train a classifier
SLOW_FIXTURES = {"qgis_process", "qgis_process_json", "palm_model", "palm_classifier", "trained"}


#: CPU seconds of the longest files (measured one file at a time on the reference machine,
#: rounded).  ``make test`` runs whole files on two workers (``--dist loadfile``): the files are
#: handed out longest first, so that no long file starts last while the other worker idles.
#: A file not listed counts as short; the order only affects the wall time, never a result.
FILE_SECONDS = {
    "test_tiles.py": 120, "test_csf_agreement.py": 105, "test_jit.py": 65, "test_cancel.py": 75,
    "test_multiscale_inventory.py": 70, "test_palm_inventory.py": 65, "test_multiscale_alg.py": 65,
    "test_multiscale_accuracy.py": 60, "test_palm_models.py": 45, "test_errors_de.py": 15,
    "test_csf_ground.py": 35, "test_lazpatch.py": 30, "test_desktop.py": 30, "test_units.py": 28,
    "test_evaluation_alg.py": 27, "test_styles.py": 22, "test_orchard_map.py": 22, "test_voxel.py": 21,
}


def pytest_configure(config):
    # pytest-xdist's default for --dist loadfile orders the files by their number of tests,
    # which put single-test files of a minute and more at the very end: keep the order below
    if hasattr(config.option, "loadscopereorder"):
        config.option.loadscopereorder = False


def pytest_collection_modifyitems(config, items):
    """Mark ``slow`` (``make test-fast`` leaves them out; ``make test`` and CI run them), and
    order the files longest first (:data:`FILE_SECONDS`; the tests of a file keep their order)."""
    for item in items:
        name = os.path.basename(str(item.fspath))
        if name in SLOW_FILES or SLOW_FIXTURES & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.slow)
    items.sort(key=lambda item: -FILE_SECONDS.get(os.path.basename(str(item.fspath)), 0))
