"""Optional compiled kernels: numba when it is installed, the numpy code otherwise.

Grove runs everywhere on numpy alone.  When `numba <https://numba.pydata.org>`_
can be imported, the cloth simulation filter's hot loops (rasterisation,
simulation, classification) run as compiled kernels instead
(:mod:`grove.core._compiled.csf`, ``.grid``, ``.io``, ``.raster``, ``.smrf``, ``.voxel``), several times faster and with the same
results to the last bit.  Set the environment variable ``GROVE_NO_JIT=1``
to use the numpy code even when numba is there.

numba is imported on the first call of :func:`kernels`, not when
``grove.core`` is imported, so a missing or broken numba never stops the
plugin from loading.
"""

from __future__ import annotations

import os

_STATE = {}

#: below this much work a stage stays on numpy: importing numba and loading
#: the cached kernels costs about 0.5 s once per process, more than numpy
#: needs for a small job (a stage passes its own measure of work)
MIN_WORK = 1_000_000


def _disabled() -> bool:
    return os.environ.get("GROVE_NO_JIT", "").strip() not in ("", "0")


def expected() -> bool:
    """Whether large jobs will run the compiled kernels: numba is installed and not
    disabled (without importing numba; a numba that then fails to load gives False
    from :func:`kernels` only)."""
    if _disabled():
        return False
    if "installed" not in _STATE:
        import importlib.util

        _STATE["installed"] = importlib.util.find_spec("numba") is not None
    return _STATE["installed"]


def kernels(work=None):
    """The compiled kernels module, or None (numba missing, broken or disabled).

    ``work`` (points, particle updates, ...) below :data:`MIN_WORK` also
    gives None, unless the kernels are loaded already.
    """
    if _disabled():
        return None
    mod = _STATE.get("mod")
    if mod is not None:
        return mod
    if (work is not None and work < MIN_WORK) or _STATE.get("why"):
        return None
    try:
        import numba

        # Grove calls parallel kernels from several threads at once (QGIS runs
        # algorithms in background tasks; the orchard map overlaps two stages),
        # which numba's fallback "workqueue" layer does not allow: ask for a
        # thread-safe layer (tbb or OpenMP) and use numpy where there is none
        if numba.config.THREADING_LAYER == "default":
            numba.config.THREADING_LAYER = "threadsafe"
        from . import csf, grid, io, raster, smrf, voxel

        io.check_threads()
        mod = Kernels(numba, csf, grid, io, raster, smrf, voxel)
    except Exception as exc:  # ImportError, a numba/llvmlite that fails to load, no layer
        _STATE["why"] = f"{type(exc).__name__}: {exc}"
        return None
    _STATE["mod"] = mod
    return mod


class Kernels:
    """The compiled kernels of every subject as one namespace (``kern.nearest_points``)."""

    def __init__(self, numba, *modules):
        self.nb = numba
        for module in modules:
            for name, value in vars(module).items():
                if not name.startswith("_") and name not in ("annotations", "nb", "np", "math"):
                    setattr(self, name, value)


def status() -> str:
    """One line for logs: which code path runs and why (does not import numba)."""
    if _disabled():
        return "numpy (compiled kernels disabled by GROVE_NO_JIT)"
    mod = _STATE.get("mod")
    if mod is not None:
        return f"numba {mod.nb.__version__} compiled kernels"
    if _STATE.get("why"):
        return f"numpy (numba could not be loaded: {_STATE['why']})"
    import importlib.util

    if importlib.util.find_spec("numba") is None:
        return ("numpy (install numba for compiled kernels, several times faster: "
                "pip install numba)")
    return "numba compiled kernels for large jobs (loaded on first use), numpy for small ones"
