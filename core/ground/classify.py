"""One verb for every ground algorithm: ``classify_ground(xyz, CSF())`` or ``(xyz, AdaptiveGround())``.

As lidR's ``classify_ground(las, csf())`` / ``(las, pmf())``: the parameter
object says which algorithm runs.  Both results have ``ground`` (N,),
``height`` (N,) and the ``surface`` (a grid with ``height_at(x, y)``).
"""

from __future__ import annotations

import numpy as np

from ..errors import InputError
from . import adaptive, csf

__all__ = ["classify_ground", "GROUND_ALGORITHMS", "height_description"]

#: the algorithms' parameter classes
GROUND_ALGORITHMS = (csf.CSF, adaptive.AdaptiveGround)


def classify_ground(xyz: np.ndarray, algorithm=csf.CSF(), progress=None, is_cancelled=None,
                    height_dtype=np.float64, origin=(0.0, 0.0), anchor=None):
    """Ground points and signed heights above the ground surface, by ``algorithm``.

    Parameters
    ----------
    xyz : ndarray, shape (N, 3), float64
        Coordinates in metres, relative to an origin.
    algorithm : CSF or AdaptiveGround
        The algorithm and its parameters.
    progress, is_cancelled : callable, optional
    height_dtype : numpy dtype
        Of the heights (computed in float64 either way).
    origin : (float, float) or (float, float, float)
        The origin of ``xyz`` (metres): the adaptive filter's cells are
        laid out in absolute coordinates (the cloth, as the official CSF,
        starts at the cloud's corner).
    anchor : (x, y) or (x, y, z), optional
        CSF only: the corner (absolute metres) of the estate that ``xyz`` is
        a tile of; the cloth is laid on its lattice (``anchor - origin``,
        see :func:`~grove.core.ground.csf.simulate_cloth`; z only with a
        three-value ``origin``).

    Returns
    -------
    GroundResult or AdaptiveGroundResult
        ``ground`` (N,) bool, ``height`` (N,), ``surface``.
    """
    if isinstance(algorithm, csf.CSF):
        lattice = None if anchor is None else tuple(float(a) - float(o) for a, o in zip(anchor, origin))
        return csf.classify_ground(xyz, algorithm, progress=progress, is_cancelled=is_cancelled,
                                   height_dtype=height_dtype, lattice=lattice)
    if isinstance(algorithm, adaptive.AdaptiveGround):
        return adaptive.classify_ground_adaptive(xyz, algorithm, progress=progress,
                                                 is_cancelled=is_cancelled, height_dtype=height_dtype,
                                                 origin=(origin[0], origin[1]))
    raise InputError(f"The ground algorithm must be CSF(...) or AdaptiveGround(...) (got "
                     f"{type(algorithm).__name__}).")


def height_description(algorithm, unit: str = "m") -> str:
    """The description of the ``HeightAboveGround`` dimension an algorithm writes (31 bytes at most)."""
    if isinstance(algorithm, csf.CSF):
        return f"Height above CSF cloth ({unit})"
    return f"Height above ground ({unit})"
