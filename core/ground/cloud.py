"""Ground classification of a whole LAS/LAZ cloud, with Grove's bookkeeping.

:func:`classify_cloud` is the verb behind ``grove:csfground``: it applies a
ground algorithm (:class:`~grove.core.ground.csf.CSF`) to a
:class:`~grove.core.io.las.PointCloud` in place, as lidR's
``classify_ground(las, csf())`` does:

* noise (classes 7, 18) and withheld points are left out of the algorithm
  and keep their class (:func:`grove.core.classes.noise_mask`);
* every other point becomes ground (2) or off-ground (1);
* every point gets its signed height above the ground surface in the
  float32 extra dimension ``HeightAboveGround``, in the unit of the cloud's
  ``z`` (the CRS's vertical unit).

The algorithm runs in metres: a cloud in a CRS measured in feet is
converted on the way in (:meth:`PointCloud.xyz_metres`), so that its
parameters (metres) and the algorithm's own constants mean what they say,
and the result equals that of the same cloud converted to metres.

:func:`write_surface` writes the ground surface as a north-up GeoTIFF whose
cell centres are the surface's nodes, in the cloud's CRS units.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np

from ..classes import GROUND, OFF_GROUND, noise_mask
from ..errors import InputError
from ..io.crs import Units
from ..io.las import HEIGHT_DIMENSION, PointCloud
from ..io.raster import GridSpec, write_geotiff
from .classify import classify_ground, height_description
from .csf import CSF

__all__ = ["CloudGround", "classify_cloud", "write_surface", "SURFACE_NODATA"]

#: nodata of the surface GeoTIFF
SURFACE_NODATA = -9999.0


@dataclass(frozen=True, eq=False)
class CloudGround:
    """What :func:`classify_cloud` did.

    Attributes
    ----------
    result : GroundResult or AdaptiveGroundResult
        The algorithm's result for the points it classified, in metres
        relative to ``origin`` (the cloud's origin in metres).
    ground : ndarray of bool, shape (N,)
        Ground points of the whole cloud (False for left-out points).
    included : ndarray of bool, shape (N,)
        Points the algorithm classified (not noise, not withheld).
    """

    result: object
    ground: np.ndarray
    included: np.ndarray
    origin: np.ndarray
    units: Units

    @property
    def n_ground(self) -> int:
        return int(np.count_nonzero(self.ground))

    @property
    def n_offground(self) -> int:
        return int(np.count_nonzero(self.included)) - self.n_ground

    @property
    def n_excluded(self) -> int:
        return int(self.included.size - np.count_nonzero(self.included))

    @property
    def surface(self):
        """The ground surface (a cloth or a terrain grid) in metres relative to :attr:`origin`."""
        return self.result.surface


def classify_cloud(cloud: PointCloud, algorithm: CSF = CSF(), progress=None,
                   is_cancelled=None, anchor=None) -> CloudGround:
    """Classify the ground of ``cloud`` in place (classes 2 / 1 and ``HeightAboveGround``).

    Parameters
    ----------
    cloud : PointCloud
        Changed in place: its classification (except noise and withheld
        points) and the extra dimension ``HeightAboveGround`` (float32, in
        the cloud's vertical unit), added if missing.
    algorithm : CSF or AdaptiveGround
        The ground algorithm and its parameters (metres).
    progress, is_cancelled : callable, optional
    anchor : sequence of 3 floats, optional
        The smallest x, y, z (metres, absolute) of the estate that
        ``cloud`` is a tile of (its files' headers): the cloth is laid on
        that lattice and starts at that height, so that neighbouring tiles
        agree with each other, and with one run over the estate unless
        noise or withheld points lie lower or further out than every
        other point (see :func:`~grove.core.ground.csf.simulate_cloth`).  The adaptive
        filter's cells are in absolute coordinates anyway.

    Returns
    -------
    CloudGround

    Raises
    ------
    InputError
        An empty cloud, one whose points are all noise or withheld, or one
        in a geographic CRS.
    """
    if cloud.n == 0:
        raise InputError.of("empty_cloud", path=cloud.path or "")
    classes = cloud.classification
    included = ~noise_mask(classes, cloud.withheld)
    if not included.any():
        raise InputError.of("all_noise")
    units = cloud.units
    xyz, origin = cloud.xyz_metres()
    every = bool(included.all())
    sub = xyz if every else xyz[included]
    result = classify_ground(sub, algorithm, progress=progress, is_cancelled=is_cancelled,
                             height_dtype=np.float32, origin=origin, anchor=anchor)
    if every:
        height = result.height
        ground = result.ground
    else:
        height = xyz[:, 2] - result.surface.height_at(xyz[:, 0], xyz[:, 1])
        height[included] = result.height
        ground = np.zeros(len(xyz), dtype=bool)
        ground[included] = result.ground
    del xyz, sub
    new = np.where(ground, np.uint8(GROUND), np.uint8(OFF_GROUND))
    new[~included] = classes[~included]
    cloud.set_classification(new)
    height = units.heights_from_metres(np.asarray(height, dtype=np.float32))
    cloud.set_extra_dimension(HEIGHT_DIMENSION, height,
                              description=height_description(algorithm, _unit(units)))
    return CloudGround(result=result, ground=ground, included=included, origin=origin, units=units)


def _unit(units: Units) -> str:
    """The short name of the CRS's vertical unit ('m', 'ft', ...)."""
    if units.vertical == 1.0:
        return "m"
    return "ft" if "f" in units.vertical_name.lower() else units.vertical_name


def write_surface(path: str, done: CloudGround, crs: Optional[str]) -> str:
    """Write the ground surface of :func:`classify_cloud` as a float32 GeoTIFF.

    North up, cell centres on the surface's nodes, coordinates and heights
    in the units of the cloud's CRS.

    Parameters
    ----------
    path : str
    done : CloudGround
    crs : str or None
    """
    surface, origin, units = done.surface, done.origin, done.units
    res = surface.resolution
    heights = np.asarray(surface.heights, dtype=np.float32)
    ny, nx = heights.shape
    x0 = surface.x0 + origin[0] - res / 2.0
    ytop = surface.y0 + origin[1] + (ny - 1) * res + res / 2.0
    grid = units.grid_from_metres(GridSpec(float(x0), float(ytop), float(res), int(nx), int(ny)))
    band = units.heights_from_metres(heights[::-1] + np.float32(origin[2]))
    return write_geotiff(path, [band.astype(np.float32)], grid, crs, nodata=SURFACE_NODATA,
                         band_names=["cloth height"])
