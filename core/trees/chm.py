"""Canopy height model: DTM, DSM and nDSM (canopy height) rasters from a cloud.

The three rasters share one north-up grid snapped to multiples of the
resolution (see :func:`grove.core.snapped_grid`), so that models of
different flights and tiles align cell for cell.

Method
------
*DSM* (digital surface model)
    The highest non-excluded point in each cell (optionally only points of
    ``dsm_classes``, for example palms after a classification).
*Footprint*
    The cells holding any non-excluded point, closed morphologically with a
    disc of diameter ``max_gap`` (concave edges and narrow gaps), with every
    hole enclosed by data filled.  Cells outside it stay nodata in all three
    rasters: nothing is invented beyond the data's outline.
*Gap filling*
    Empty DSM cells inside the footprint (sparse lidar between returns,
    photogrammetric holes over low-texture patches) are filled by *ring
    means*: repeatedly, every empty cell with at least one filled
    8-neighbour takes the mean of its filled neighbours, so a gap is filled
    from its rim inwards with values between those of its rim (no
    overshoot, no new maxima).  With ``dsm_classes``, small gaps (narrower
    than ``max_gap``) inside those classes are filled from those classes
    first; cells holding only points of other classes get the DTM (canopy
    height 0: "no canopy here").
*DTM* (digital terrain model)
    Ground points are first averaged per cell of ``ground_thinning`` metres
    (noise reduction and speed), then interpolated at the cell centres, either
    linearly on their Delaunay triangulation (TIN) or by inverse-distance
    weighting of the ``idw_neighbours`` nearest ground points (IDW, power
    ``idw_power``).  Outside the convex hull of the ground points a TIN
    extrapolates by IDW: a convex combination of ground heights, so it can
    never produce values outside the range of the nearby ground (no wild
    edges).
*nDSM* (canopy height)
    ``DSM - DTM``, negative values clamped to 0.

All three are float32 with NaN as nodata in memory; :func:`write_height_raster`
writes them with the nodata value :data:`HEIGHT_NODATA`.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, replace
from typing import Optional, Tuple

import numpy as np

from .._compiled.jit import kernels
from ..errors import CancelledError, InputError
from ..io.crs import Units
from ..io.las import PointCloud
from ..io.raster import DEFAULT_GRID_BUDGET, GridSpec, read_raster_over, snapped_grid
from ..progress import as_monitor, run_polled

__all__ = [
    "CanopyHeightParams",
    "CanopyHeightModel",
    "canopy_height_model",
    "terrain_on",
    "rasterize_max",
    "interpolate_ground",
    "fill_gaps",
    "remove_spikes",
]


_DTM_METHODS = ("tin", "idw")


@dataclass(frozen=True)
class CanopyHeightParams:
    """Parameters of :func:`canopy_height_model`.

    Attributes
    ----------
    resolution : float
        Cell size in metres (default 0.25, as in Kattenborn et al.).
    ground_classes : tuple of int
        Classes that are ground (default ``(2,)``).
    exclude_classes : tuple of int
        Classes ignored everywhere (default ``(7, 18)``: low and high noise).
    dsm_classes : tuple of int or None
        When given, only these classes build the DSM (for example ``(5,)``,
        palms after a classification).  ``None``: every non-excluded point.
    dtm_method : {'tin', 'idw'}
        Ground interpolation: linear on a Delaunay TIN, or IDW.
    idw_neighbours : int
        Neighbours of IDW (and of the TIN's edge extrapolation); default 8.
    idw_power : float
        Power of the IDW weights ``1 / d**power``; default 2.
    max_gap : float
        Widest DSM gap (m) that is filled by interpolation; default 2 m.
    ground_thinning : float
        Ground points are averaged per cell of this size (m) before
        interpolation; at least ``resolution``.  Default 0.5 m.
    spike_threshold : float
        A DSM cell more than this (m) above the second-highest of its (at
        least four) filled 8-neighbours is a spike (one or two outliers in
        the air) and takes that neighbour's height.  Default 1.5 m; 0 = off.
    budget : int
        Memory budget of one grid band in bytes.
    """

    resolution: float = 0.25
    ground_classes: Tuple[int, ...] = (2,)
    exclude_classes: Tuple[int, ...] = (7, 18)
    dsm_classes: Optional[Tuple[int, ...]] = None
    dtm_method: str = "tin"
    idw_neighbours: int = 8
    idw_power: float = 2.0
    max_gap: float = 2.0
    ground_thinning: float = 0.5
    spike_threshold: float = 1.5
    budget: int = DEFAULT_GRID_BUDGET

    def __post_init__(self):
        """Refuse unusable values (:class:`InputError` naming the parameter and the fix)."""
        if not (self.resolution > 0 and math.isfinite(self.resolution)):
            raise InputError(
                f"The resolution must be a positive number of metres (got {self.resolution}). "
                "Use for example 0.25.")
        if self.dtm_method not in _DTM_METHODS:
            raise InputError(
                f"Unknown DTM method '{self.dtm_method}'. Use 'tin' (0) or 'idw' (1).")
        if not self.ground_classes:
            raise InputError("No ground class was given. Give at least one, for example '2'.")
        if self.idw_neighbours < 1:
            raise InputError("IDW needs at least one neighbour; use for example 8.")
        if self.max_gap < 0 or self.ground_thinning < 0 or self.spike_threshold < 0:
            raise InputError("The gap size, the ground thinning and the spike threshold "
                             "must not be negative.")
        overlap = set(self.ground_classes) & set(self.exclude_classes)
        if overlap:
            raise InputError(
                f"The class(es) {sorted(overlap)} are both ground and excluded. "
                "Remove them from one of the two lists.")


@dataclass(frozen=True)
class CanopyHeightModel:
    """The result of :func:`canopy_height_model`.

    Attributes
    ----------
    grid : GridSpec
        The common grid (absolute coordinates).
    dtm, dsm, chm : ndarray of shape ``grid.shape``, float32
        Terrain, surface and canopy height (m); NaN outside the footprint.
    footprint : ndarray of shape ``grid.shape``, bool
        Cells covered by the data (closing of the occupied cells).
    n_ground : int
        Ground points used (0 with a terrain model).
    n_surface : int
        Points that built the DSM.
    n_filled : int
        DSM cells filled by interpolation.
    n_terrain_missing : int
        With a terrain model: cells of the data's footprint it does not
        cover (nodata in every raster; the footprint leaves them out).
    """

    grid: GridSpec
    dtm: np.ndarray
    dsm: np.ndarray
    chm: np.ndarray
    footprint: np.ndarray
    n_ground: int
    n_surface: int
    n_filled: int
    n_terrain_missing: int = 0

    def in_crs(self, units: Units) -> "CanopyHeightModel":
        """The model computed in metres, laid out and valued in the units of a CRS."""
        if units.metric:
            return self
        return replace(self, grid=units.grid_from_metres(self.grid),
                       dtm=units.heights_from_metres(self.dtm), dsm=units.heights_from_metres(self.dsm),
                       chm=units.heights_from_metres(self.chm))


def _cell_index(x, y, grid: GridSpec):
    kern = kernels(len(x))
    if kern is not None:
        out = np.empty(len(x), dtype=np.int64)
        kern.clipped_cells(np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64),
                           float(grid.xmin), float(grid.ymax), float(grid.cell), int(grid.width),
                           int(grid.height), out)
        return out
    col = np.floor((x - grid.xmin) / grid.cell).astype(np.int64)
    row = np.floor((grid.ymax - y) / grid.cell).astype(np.int64)
    np.clip(col, 0, grid.width - 1, out=col)
    np.clip(row, 0, grid.height - 1, out=row)
    return row * grid.width + col


def rasterize_max(x: np.ndarray, y: np.ndarray, z: np.ndarray, grid: GridSpec) -> np.ndarray:
    """The highest ``z`` per cell.

    Parameters
    ----------
    x, y, z : ndarray of shape ``(N,)``
        Coordinates in the grid's (absolute) coordinate system.
    grid : GridSpec

    Returns
    -------
    ndarray of shape ``grid.shape``, float32, NaN in empty cells
    """
    out = np.full(grid.width * grid.height, np.nan, dtype=np.float32)
    if len(z):
        idx = _cell_index(x, y, grid)
        # One sort of a combined integer key (cell, z quantised to 1 mm or
        # finer) is several times faster than a two-key lexsort.
        z = np.asarray(z, dtype=np.float64)
        z0 = float(z.min())
        span = float(z.max()) - z0
        bits = 24
        quantum = max(1e-3, span / (2 ** bits - 2)) if span > 0 else 1e-3
        kern = kernels(len(z))
        if kern is not None:                    # the same values without the sort
            kern.highest_per_cell(idx, z, z0, quantum, out)
            return out.reshape(grid.shape)
        zq = np.rint((z - z0) / quantum).astype(np.int64)
        key = (idx << bits) | zq
        key.sort()
        cell = key >> bits
        last = np.empty(len(cell), dtype=bool)
        last[:-1] = cell[1:] != cell[:-1]
        last[-1] = True
        out[cell[last]] = z0 + (key[last] & ((1 << bits) - 1)) * quantum
    return out.reshape(grid.shape)


def _closing(mask: np.ndarray, radius_px: float) -> np.ndarray:
    """Morphological closing with a disc of ``radius_px`` (outside = empty)."""
    from scipy import ndimage

    if radius_px <= 0 or not mask.any():
        return mask.copy()
    pad = int(math.ceil(radius_px)) + 1
    padded = np.pad(mask, pad, mode="constant", constant_values=False)
    dilated = ndimage.distance_transform_edt(~padded) <= radius_px
    closed = ndimage.distance_transform_edt(dilated) > radius_px
    return closed[pad:-pad, pad:-pad] | mask


def fill_gaps(values: np.ndarray, target: np.ndarray, progress=None,
              is_cancelled=None) -> np.ndarray:
    """Fill the NaN cells of ``values`` that are in ``target`` by ring means.

    Repeatedly, each target cell with at least one valid 8-neighbour takes
    the mean of its valid neighbours; cells the rings cannot reach (no valid
    cell connected through target cells) take the nearest valid value.

    Parameters
    ----------
    values : ndarray of shape ``(H, W)``, float
        NaN where empty.  Not modified.
    target : ndarray of shape ``(H, W)``, bool
        Cells that may be filled.

    Returns
    -------
    ndarray of shape ``(H, W)``, same dtype: ``values`` with the gaps filled.
    """
    from scipy import ndimage

    mon = as_monitor(progress, is_cancelled)
    out = values.copy()
    valid = np.isfinite(out)
    todo = target & ~valid
    n_todo = int(todo.sum())
    if n_todo == 0 or not valid.any():
        return out
    kernel = np.ones((3, 3), dtype=np.float32)
    kernel[1, 1] = 0
    # Work on the bounding box of the gaps (plus a margin of one cell).
    rows = np.flatnonzero(todo.any(axis=1))
    cols = np.flatnonzero(todo.any(axis=0))
    r0, r1 = max(rows[0] - 1, 0), min(rows[-1] + 2, out.shape[0])
    c0, c1 = max(cols[0] - 1, 0), min(cols[-1] + 2, out.shape[1])
    sub = out[r0:r1, c0:c1]
    sub_valid = valid[r0:r1, c0:c1]
    sub_todo = todo[r0:r1, c0:c1]
    remaining = n_todo
    win = (slice(None), slice(None))
    for it in range(10_000):
        mon.step(1.0 - remaining / n_todo)
        v, ok, td = sub[win], sub_valid[win], sub_todo[win]
        filled = np.where(ok, v, 0).astype(np.float32)
        num = ndimage.convolve(filled, kernel, mode="constant")
        cnt = ndimage.convolve(ok.astype(np.float32), kernel, mode="constant")
        new = td & (cnt > 0)
        if not new.any():
            break
        v[new] = (num[new] / cnt[new]).astype(v.dtype)
        ok |= new
        td &= ~new
        remaining = int(np.count_nonzero(td))
        if remaining == 0:
            break
        if it % 4 == 3:  # shrink the window to the remaining gaps
            rr = np.flatnonzero(sub_todo.any(axis=1))
            cc = np.flatnonzero(sub_todo.any(axis=0))
            win = (slice(max(rr[0] - 1, 0), rr[-1] + 2), slice(max(cc[0] - 1, 0), cc[-1] + 2))
    if sub_todo.any():
        _, (ir, ic) = ndimage.distance_transform_edt(~sub_valid, return_indices=True)
        sub[sub_todo] = sub[ir[sub_todo], ic[sub_todo]]
    mon.report(1.0)
    return out


def remove_spikes(dsm: np.ndarray, threshold: float) -> np.ndarray:
    """Replace spikes: cells ``threshold`` above all but one of their filled neighbours.

    Parameters
    ----------
    dsm : ndarray of shape ``(H, W)``, NaN = empty
    threshold : float
        Metres.  Only cells with at least four filled 8-neighbours are tested.

    Returns
    -------
    ndarray of shape ``(H, W)``: a copy with spikes set to the second-highest neighbour.
    """
    spike, nb_max = _spikes(dsm, threshold)
    out = dsm.copy()
    out[spike] = nb_max[spike]
    return out


def _spikes(dsm, threshold):
    """Spike mask (H, W) and the replacement height of each cell.

    A cell is a spike when it is more than ``threshold`` above the
    *second*-highest of its filled 8-neighbours (so pairs of outliers are
    caught too) and at least four neighbours are filled; it is replaced by
    that second-highest neighbour.
    """
    from scipy import ndimage

    valid = np.isfinite(dsm)
    v = np.where(valid, dsm, -np.inf).astype(np.float32)
    fp = np.ones((3, 3), dtype=bool)
    fp[1, 1] = False
    second = ndimage.rank_filter(v, rank=6, footprint=fp, mode="constant", cval=-np.inf)
    nb_cnt = ndimage.convolve(valid.astype(np.uint8), fp.astype(np.uint8), mode="constant")
    return valid & (nb_cnt >= 4) & (v > second + threshold), second


def _thin_ground(x, y, z, cell, anchor=(0.0, 0.0)):
    """Mean x, y, z of the ground points in each cell of ``cell`` metres.

    The cells are multiples of ``cell`` in absolute coordinates (``x +
    anchor[0]``, ``y + anchor[1]``), so that clouds cut differently (tiles
    with buffers) thin the same ground points into the same cells.
    """
    if cell <= 0 or len(z) < 2:
        return x, y, z
    ix = np.floor((x + anchor[0]) / cell).astype(np.int64)
    iy = np.floor((y + anchor[1]) / cell).astype(np.int64)
    ix -= ix.min()
    iy -= iy.min()
    key = ix * (int(iy.max()) + 1) + iy
    uniq, inv, counts = np.unique(key, return_inverse=True, return_counts=True)
    if len(uniq) == len(z):
        return x, y, z
    mx = np.bincount(inv, weights=x) / counts
    my = np.bincount(inv, weights=y) / counts
    mz = np.bincount(inv, weights=z) / counts
    return mx, my, mz


def _idw(tree, gz, qx, qy, k, power):
    """IDW of ``gz`` at query points (k nearest; exact hits take the point)."""
    k = min(k, len(gz))
    d, i = tree.query(np.column_stack([qx, qy]), k=k)
    if k == 1:
        return gz[i]
    w = 1.0 / np.maximum(d, 1e-6) ** power
    return np.sum(w * gz[i], axis=1) / np.sum(w, axis=1)


def interpolate_ground(gx: np.ndarray, gy: np.ndarray, gz: np.ndarray,
                       qx: np.ndarray, qy: np.ndarray, method: str = "tin",
                       neighbours: int = 8, power: float = 2.0,
                       progress=None, is_cancelled=None) -> np.ndarray:
    """Ground height at query points by TIN (with IDW edges) or by IDW.

    Parameters
    ----------
    gx, gy, gz : ndarray of shape ``(G,)``
        Ground points (local coordinates, G >= 1).
    qx, qy : ndarray of shape ``(Q,)``
        Query points (same coordinates).
    method : {'tin', 'idw'}
    neighbours, power : int, float
        IDW parameters (also used for the TIN's extrapolation outside the
        convex hull of the ground points).

    Returns
    -------
    ndarray of shape ``(Q,)``, float64.  Every value lies within the range
    of ``gz`` (linear interpolation and IDW are both convex combinations).
    """
    from scipy.spatial import cKDTree

    mon = as_monitor(progress, is_cancelled)
    out = np.full(len(qx), np.nan, dtype=np.float64)
    if len(qx) == 0:
        return out
    pts = np.column_stack([gx, gy])
    tree = cKDTree(pts)
    tin = method == "tin" and len(gz) >= 3
    if tin:
        from scipy.spatial import Delaunay

        try:
            # qhull releases the GIL while it triangulates (no check points of its own):
            # polled on a worker thread
            tri = run_polled(lambda: Delaunay(pts), mon)
        except CancelledError:
            raise
        except Exception:  # collinear or degenerate ground: IDW instead
            tri = None
        mon.step(0.3)
        if tri is not None:
            _tin_values(tri, np.asarray(gz, dtype=np.float64), qx, qy, out, mon.sub(0.3, 0.9))
    idw = mon.sub(0.9, 1.0) if tin else mon
    miss = np.flatnonzero(~np.isfinite(out))
    chunk = 50_000               # a cancel check every few hundredths of a second
    for s in range(0, len(miss), chunk):
        part = miss[s:s + chunk]
        out[part] = _idw(tree, gz, qx[part], qy[part], neighbours, power)
        idw.step(min(s + chunk, len(miss)) / len(miss))
    mon.report(1.0)
    return out


#: triangles per step of the barycentric transforms, query points per step of the point location
_TIN_CHUNK = 200_000


def barycentric_transforms(points: np.ndarray, simplices: np.ndarray, mon=None) -> np.ndarray:
    """The barycentric transforms of 2-D triangles, as ``scipy.spatial.Delaunay.transform``.

    Parameters
    ----------
    points : ndarray of shape ``(G, 2)``
    simplices : ndarray of shape ``(T, 3)``
        Vertex indices.
    mon : Monitor, optional
        Checked between steps of :data:`_TIN_CHUNK` triangles.

    Returns
    -------
    ndarray of shape ``(T, 3, 2)``: ``T[i, :2]`` is the inverse of the
    matrix whose columns are ``v0 - v2`` and ``v1 - v2``, ``T[i, 2]`` is
    ``v2``; NaN for a degenerate triangle.  scipy computes the same with one
    LAPACK call per triangle (seconds for a large cloud, and much longer
    when BLAS threads share busy cores); this is closed-form numpy.
    """
    out = np.empty((len(simplices), 3, 2), dtype=np.float64)
    for s in range(0, len(simplices), _TIN_CHUNK):
        if mon is not None:
            mon.check()
        sim = simplices[s:s + _TIN_CHUNK]
        v0, v1, v2 = points[sim[:, 0]], points[sim[:, 1]], points[sim[:, 2]]
        a, c = v0[:, 0] - v2[:, 0], v0[:, 1] - v2[:, 1]          # [[a, b], [c, d]]
        b, d = v1[:, 0] - v2[:, 0], v1[:, 1] - v2[:, 1]
        det = a * d - b * c
        scale = np.maximum(np.abs(a) + np.abs(c), np.abs(b) + np.abs(d))
        bad = ~(np.abs(det) > 1e-12 * scale * scale)
        det = np.where(bad, np.nan, det)
        o = out[s:s + len(sim)]
        o[:, 0, 0], o[:, 0, 1] = d / det, -b / det
        o[:, 1, 0], o[:, 1, 1] = -c / det, a / det
        o[:, 2] = v2
    return out


def _tin_values(tri, z, qx, qy, out, mon):
    """Linear interpolation of ``z`` on the Delaunay triangulation ``tri`` at the queries, into ``out``.

    Parameters
    ----------
    tri : scipy.spatial.Delaunay
        Of the ground points (2-D).
    z : ndarray of shape ``(G,)``
    qx, qy : ndarray of shape ``(Q,)``
    out : ndarray of shape ``(Q,)``, float64
        Set where a query lies in a triangle (its boundary included, within
        scipy's tolerance); left alone outside the convex hull.
    mon : Monitor

    The same values as ``scipy.interpolate.LinearNDInterpolator`` to
    rounding.  The barycentric transforms come from
    :func:`barycentric_transforms` and are handed to ``tri`` before its
    point location (``find_simplex``) runs in steps of :data:`_TIN_CHUNK`
    queries with a cancel check between them; should a scipy version not
    take them, it computes its own (slower, the same result).
    """
    transform = barycentric_transforms(tri.points, tri.simplices, mon.sub(0.0, 0.3))
    try:
        tri._transform = transform        # what the ``transform`` property caches
    except AttributeError:
        pass
    sim = tri.simplices
    n = len(qx)
    sub = mon.sub(0.3, 1.0)
    for s in range(0, n, _TIN_CHUNK):
        e = min(s + _TIN_CHUNK, n)
        q = np.column_stack([qx[s:e], qy[s:e]])
        k = tri.find_simplex(q)
        ok = np.flatnonzero(k >= 0)
        k = k[ok]
        d = q[ok] - transform[k, 2]
        l0 = transform[k, 0, 0] * d[:, 0] + transform[k, 0, 1] * d[:, 1]
        l1 = transform[k, 1, 0] * d[:, 0] + transform[k, 1, 1] * d[:, 1]
        out[s + ok] = l0 * z[sim[k, 0]] + l1 * z[sim[k, 1]] + (1.0 - l0 - l1) * z[sim[k, 2]]
        sub.step(e / n)


def canopy_height_model(xyz: np.ndarray, classification: np.ndarray,
                        params: CanopyHeightParams = CanopyHeightParams(),
                        origin=(0.0, 0.0, 0.0), progress=None,
                        is_cancelled=None, terrain=None) -> CanopyHeightModel:
    """DTM, DSM and canopy height (nDSM) of a classified cloud.

    With ``terrain`` the heights are measured from a terrain model the user
    has (a survey DTM, lidR's ``normalize_height(las, dtm)``) instead of the
    cloud's ground points, which it then does not need.

    Parameters
    ----------
    xyz : ndarray of shape ``(N, 3)``, float64
        Coordinates, relative to ``origin`` (as from ``PointCloud.xyz()``).
    classification : ndarray of shape ``(N,)``, integer
        Class codes (ASPRS: 2 ground, 7 and 18 noise).
    params : CanopyHeightParams
    origin : sequence of 3 floats
        Added to ``xyz`` to get map coordinates; the grid is snapped to
        multiples of the resolution in map coordinates.
    progress, is_cancelled : callable, optional
    terrain : (ndarray of shape (H, W), sequence of 6 floats), optional
        A terrain model in map coordinates and the cloud's height unit:
        its values (NaN where it has none) and its GDAL geotransform
        (north up).  It is interpolated bilinearly between its cell
        centres at the centres of the model's cells; cells it does not
        cover are nodata in the DTM and the canopy height model.

    Returns
    -------
    CanopyHeightModel

    Raises
    ------
    InputError
        No ground points (run ``grove:csfground`` first; not with
        ``terrain``), no DSM points, bad parameters, a rotated ``terrain``,
        or one that does not overlap the cloud.
    MemoryBudgetError
        When the grid would not fit the memory budget.

    Examples
    --------
    >>> import numpy as np
    >>> xy = np.random.default_rng(0).uniform(0, 10, (2000, 2))
    >>> z = np.where(np.hypot(*(xy - 5).T) < 2, 3.0, 0.0)
    >>> cls = np.where(z > 0, 5, 2)
    >>> m = canopy_height_model(np.column_stack([xy, z]), cls,
    ...                         CanopyHeightParams(resolution=0.5))
    >>> float(np.nanmax(m.chm))
    3.0
    """
    mon = as_monitor(progress, is_cancelled)
    xyz = np.asarray(xyz, dtype=np.float64)
    if xyz.ndim != 2 or xyz.shape[1] < 3:
        raise InputError("The coordinates must be an (N, 3) array.")
    cls = np.asarray(classification)
    if cls.shape != (len(xyz),):
        raise InputError("There must be one classification code per point.")
    if len(xyz) == 0:
        raise InputError("The point cloud is empty. Choose a cloud with points.")
    ox, oy, oz = (float(v) for v in origin)
    finite = np.all(np.isfinite(xyz[:, :3]), axis=1)
    keep = finite & ~np.isin(cls, np.asarray(params.exclude_classes, dtype=cls.dtype)) \
        if params.exclude_classes else finite
    if not keep.any():
        raise InputError(
            "Every point is in an excluded class "
            f"({', '.join(map(str, params.exclude_classes))}). Check EXCLUDE_CLASSES.")
    ground = keep & np.isin(cls, np.asarray(params.ground_classes, dtype=cls.dtype))
    n_ground = int(ground.sum())
    if n_ground == 0 and terrain is None:
        present = ", ".join(str(c) for c in np.unique(cls[keep])[:12])
        raise InputError(
            "The cloud has no ground points (class "
            f"{', '.join(map(str, params.ground_classes))}; classes present: {present}). "
            "Classify the ground first with 'grove:csfground' (Grove > Ground), "
            "or set GROUND_CLASSES to the class your ground is stored in.")
    if params.dsm_classes:
        surface = keep & np.isin(cls, np.asarray(params.dsm_classes, dtype=cls.dtype))
        if not surface.any():
            present = ", ".join(str(c) for c in np.unique(cls[keep])[:12])
            raise InputError(
                f"No point is in the DSM classes {', '.join(map(str, params.dsm_classes))} "
                f"(classes present: {present}). Leave DSM_CLASSES empty to use every "
                "non-excluded point, or classify the cloud first.")
    else:
        surface = keep
    mon.step(0.02)

    # -- grid -----------------------------------------------------------------
    px = xyz[keep, 0] + ox
    py = xyz[keep, 1] + oy
    res = float(params.resolution)
    grid = snapped_grid(float(px.min()), float(py.min()), float(px.max()), float(py.max()),
                        res, bytes_per_cell=4, budget=params.budget, what="canopy height model")
    shape = grid.shape

    # -- footprint: occupied cells, closed, with interior holes filled ----------
    from scipy import ndimage

    occ_idx = _cell_index(px, py, grid)
    occupied = np.zeros(grid.width * grid.height, dtype=bool)
    occupied[occ_idx] = True
    occupied = occupied.reshape(shape)
    del occ_idx, px, py
    radius_px = 0.5 * params.max_gap / res
    footprint = ndimage.binary_fill_holes(_closing(occupied, radius_px))
    mon.step(0.08)

    # -- DTM on the footprint ---------------------------------------------------------
    n_missing = 0
    if terrain is None:
        dtm = _dtm_on(xyz, ground, grid, footprint, (ox, oy, oz), params, mon.sub(0.08, 0.7))
    else:
        dtm = terrain_on_grid(terrain[0], terrain[1], grid)
        dtm[~footprint] = np.nan
        if not np.isfinite(dtm).any():
            raise InputError(
                "The terrain model does not cover the point cloud (no cell of the cloud's "
                "footprint lies inside it). Check that both are in the same CRS and area.")
        n_missing = int(np.count_nonzero(footprint & ~np.isfinite(dtm)))
        footprint = footprint & np.isfinite(dtm)
        n_ground = 0                             # none used
        mon.step(0.7)

    # -- DSM ------------------------------------------------------------------------------
    sx = xyz[surface, 0] + ox
    sy = xyz[surface, 1] + oy
    sz = xyz[surface, 2] + oz
    dsm = rasterize_max(sx, sy, sz, grid)
    n_surface = int(len(sz))
    del sx, sy, sz
    mon.step(0.75)
    if params.spike_threshold > 0:
        if params.dsm_classes:
            # spikes are judged on the surface of all points, then emptied (and filled)
            dsm_all = rasterize_max(xyz[keep, 0] + ox, xyz[keep, 1] + oy, xyz[keep, 2] + oz, grid)
            spikes, _ = _spikes(dsm_all, params.spike_threshold)
            del dsm_all
            dsm[spikes] = np.nan
        else:
            dsm = remove_spikes(dsm, params.spike_threshold)
    n_filled = 0
    if params.dsm_classes:
        # small gaps inside the DSM classes: interpolated from those classes
        surf_occ = np.isfinite(dsm)
        small = _closing(surf_occ, radius_px) & footprint & ~surf_occ
        n_filled += int(small.sum())
        dsm = fill_gaps(dsm, small, mon.sub(0.75, 0.85))
        # cells with only other points: bare ground, no canopy
        bare = footprint & occupied & ~np.isfinite(dsm)
        dsm[bare] = dtm[bare]
    # holes without any point inside the footprint: ring means from their rim
    holes = footprint & ~np.isfinite(dsm)
    n_filled += int(holes.sum())
    dsm = fill_gaps(dsm, holes, mon.sub(0.85, 0.98))
    dsm[~footprint] = np.nan

    chm = canopy_heights(dsm, dtm, footprint)
    mon.report(1.0)
    return CanopyHeightModel(grid=grid, dtm=dtm, dsm=dsm, chm=chm,
                             footprint=footprint, n_ground=n_ground, n_surface=n_surface,
                             n_filled=n_filled, n_terrain_missing=n_missing)


def terrain_on_grid(values: np.ndarray, geotransform, grid: GridSpec) -> np.ndarray:
    """A terrain raster interpolated bilinearly at the centres of ``grid``'s cells.

    Between the raster's outermost cell centres and its edge the value of
    the nearest centre row or column is kept (the cells the raster covers
    all get a value); a NaN neighbour is left out of the weighting, and a
    cell gets a value when at least half of its weight is finite.

    Parameters
    ----------
    values : ndarray, shape (H, W)
        Heights, NaN where the raster has none.
    geotransform : sequence of 6 floats
        GDAL's ``(x0, dx, 0, y0, 0, -dy)``, north up, in the units of ``grid``.
    grid : GridSpec

    Returns
    -------
    ndarray of float32, shape ``grid.shape``
        NaN outside the raster and where less than half the weight is finite.

    Examples
    --------
    >>> import numpy as np
    >>> from grove.core.io.raster import GridSpec
    >>> v = np.array([[0.0, 1.0], [2.0, 3.0]])          # 1 m cells, north-west at (0, 2)
    >>> terrain_on_grid(v, (0.0, 1.0, 0.0, 2.0, 0.0, -1.0), GridSpec(0.5, 1.5, 1.0, 1, 1)).tolist()
    [[1.5]]
    >>> terrain_on_grid(v, (0.0, 1.0, 0.0, 2.0, 0.0, -1.0), GridSpec(0.0, 2.0, 0.5, 4, 1)).tolist()
    [[0.0, 0.25, 0.75, 1.0]]
    """
    gt = [float(v) for v in geotransform]
    if gt[2] != 0.0 or gt[4] != 0.0 or gt[1] <= 0 or gt[5] >= 0:
        raise InputError(
            "The terrain model is rotated or not north up. Warp it to a north-up grid first "
            "(Raster > Projections > Warp).")
    values = np.asarray(values, dtype=np.float64)
    out = np.full(grid.shape, np.nan, dtype=np.float32)
    if values.size == 0:
        return out
    h, w = values.shape
    eps = 1e-6
    xs = grid.xmin + (np.arange(grid.width) + 0.5) * grid.cell
    fx = (xs - gt[0]) / gt[1] - 0.5          # fractional column of the raster's cell centres
    inx = (fx >= -0.5 - eps) & (fx <= w - 0.5 + eps)
    fx = np.clip(fx, 0.0, w - 1.0)
    c0 = np.minimum(np.floor(fx).astype(np.int64), max(w - 2, 0))
    c1 = np.minimum(c0 + 1, w - 1)
    tx = (fx - c0)[None, :]
    strip = max(1, (1 << 20) // max(grid.width, 1))      # rows per strip: about 1M cells
    for a in range(0, grid.height, strip):
        b = min(a + strip, grid.height)
        ys = grid.ymax - (np.arange(a, b) + 0.5) * grid.cell
        fy = (ys - gt[3]) / gt[5] - 0.5
        iny = (fy >= -0.5 - eps) & (fy <= h - 0.5 + eps)
        fy = np.clip(fy, 0.0, h - 1.0)
        r0 = np.minimum(np.floor(fy).astype(np.int64), max(h - 2, 0))
        r1 = np.minimum(r0 + 1, h - 1)
        ty = (fy - r0)[:, None]
        num = np.zeros((b - a, grid.width))
        den = np.zeros((b - a, grid.width))
        for rr, cc, wgt in ((r0, c0, (1 - tx) * (1 - ty)), (r0, c1, tx * (1 - ty)),
                            (r1, c0, (1 - tx) * ty), (r1, c1, tx * ty)):
            val = values[rr[:, None], cc[None, :]]
            ok = np.isfinite(val) & (wgt > 0)
            num += np.where(ok, val, 0.0) * wgt
            den += np.where(ok, wgt, 0.0)
        part = np.where(den >= 0.5, num / np.where(den > 0, den, 1.0), np.nan)
        part[~(iny[:, None] & inx[None, :])] = np.nan
        out[a:b] = part
    return out


def canopy_heights(dsm: np.ndarray, dtm: np.ndarray, footprint: np.ndarray) -> np.ndarray:
    """``dsm - dtm``, at least 0 on the footprint and NaN off it (float32, shape of ``dsm``)."""
    chm = dsm - dtm
    np.maximum(chm, 0, out=chm, where=footprint)
    chm[~footprint] = np.nan
    return chm.astype(np.float32, copy=False)


def _dtm_on(xyz, ground, grid, footprint, origin, params, mon):
    """The DTM (float32, NaN off the footprint) of the points ``ground`` on ``grid``."""
    ox, oy, oz = origin
    res = float(grid.cell)
    # Local coordinates relative to the grid's north-west corner (precision).
    gx = xyz[ground, 0] + (ox - grid.xmin)
    gy = xyz[ground, 1] + (oy - grid.ymax)
    gz = xyz[ground, 2] + oz
    gx, gy, gz = _thin_ground(gx, gy, gz, max(params.ground_thinning, res), anchor=(grid.xmin, grid.ymax))
    cells = np.flatnonzero(footprint.ravel())
    rows, cols = np.divmod(cells, grid.width)
    qx = (cols + 0.5) * res
    qy = -(rows + 0.5) * res
    del rows, cols
    dtm_vals = interpolate_ground(gx, gy, gz, qx, qy, params.dtm_method,
                                  params.idw_neighbours, params.idw_power, mon)
    del qx, qy, gx, gy, gz
    dtm = np.full(grid.width * grid.height, np.nan, dtype=np.float32)
    dtm[cells] = dtm_vals
    return dtm.reshape(grid.shape)


def terrain_on(model: CanopyHeightModel, xyz: np.ndarray, ground: np.ndarray,
               params: CanopyHeightParams = CanopyHeightParams(), origin=(0.0, 0.0, 0.0),
               progress=None, is_cancelled=None) -> np.ndarray:
    """The DTM of other ground points on the grid and footprint of ``model``.

    The DSM and the footprint do not depend on which points are ground, so a second
    terrain for the same cloud needs only this step of :func:`canopy_height_model`
    (of a model built from ground points: one built with ``terrain`` has the
    footprint cut to where that terrain has values).

    Parameters
    ----------
    model : CanopyHeightModel
        The model of the same ``xyz`` (its grid and footprint are used).
    xyz : ndarray of shape ``(N, 3)``
        Coordinates relative to ``origin``.
    ground : ndarray of bool, shape ``(N,)``
        The ground points (at least one; points with a non-finite coordinate are left
        out).  Which classes count as ground, and which are excluded, is the caller's
        choice: nothing else is filtered.
    params : CanopyHeightParams
        The model's parameters (ground thinning, DTM method).
    origin : sequence of 3 floats

    Returns
    -------
    ndarray of shape ``model.grid.shape``, float32
        NaN off the footprint.
    """
    xyz = np.asarray(xyz, dtype=np.float64)
    ground = np.asarray(ground, dtype=bool)
    if xyz.ndim != 2 or xyz.shape[1] < 3 or ground.shape != (len(xyz),):
        raise InputError("The coordinates must be an (N, 3) array with one ground flag per point.")
    ground = ground & np.all(np.isfinite(xyz[:, :3]), axis=1)
    if not ground.any():
        raise InputError("No ground point was given for the terrain.")
    mon = as_monitor(progress, is_cancelled)
    out = _dtm_on(xyz, ground, model.grid, model.footprint,
                  tuple(float(v) for v in origin), params, mon)
    mon.report(1.0)
    return out


def _terrain_over(path: str, cloud: PointCloud, pad: float):
    """``(values, geotransform)`` of a terrain raster over the cloud's box plus ``pad`` (CRS units)."""
    (x0, y0, _z0), (x1, y1, _z1) = cloud.bounds
    values, gt = read_raster_over(path, x0 - pad, y0 - pad, x1 + pad, y1 + pad)
    if values.size == 0:
        raise InputError.of("terrain_not_covering", path=path)
    return values, gt


def canopy_height_cloud(cloud: PointCloud, params: CanopyHeightParams = CanopyHeightParams(),
                        progress=None, is_cancelled=None, terrain=None) -> CanopyHeightModel:
    """:func:`canopy_height_model` of a whole cloud, in the units of its CRS.

    ``terrain`` (values, geotransform), as in :func:`canopy_height_model`,
    is in the cloud's CRS and height unit; or the path of a terrain raster
    in that CRS, of which the window over the cloud's box (with two model
    cells to spare: the model's edge cells' centres can lie up to half a
    cell outside the box) is read (:func:`~grove.core.io.read_raster_over`).

    Withheld points are left out like the excluded classes.  The model is
    computed in metres (a cloud in feet is converted on the way in) and
    given back laid out and valued in the CRS's units.

    Raises
    ------
    InputError
        As :func:`canopy_height_model`, for a geographic CRS, and for a
        terrain raster that does not cover the cloud.
    """
    units = cloud.units
    if isinstance(terrain, (str, os.PathLike)):
        terrain = _terrain_over(os.fspath(terrain), cloud, 2.0 * params.resolution / units.horizontal)
    cls = cloud.classification
    withheld = cloud.withheld
    if withheld.any():
        cls[withheld] = 255                     # never ground, never surface
        params = replace(params, exclude_classes=tuple(params.exclude_classes) + (255,))
    xyz, origin = cloud.xyz_metres()
    if terrain is not None and not units.metric:
        values, gt = terrain
        gt = [float(v) * units.horizontal for v in gt]
        terrain = (np.asarray(values, dtype=np.float64) * units.vertical, gt)
    model = canopy_height_model(xyz, cls, params, origin=origin, progress=progress,
                                is_cancelled=is_cancelled, terrain=terrain)
    return model.in_crs(units)
