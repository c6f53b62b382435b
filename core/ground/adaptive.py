"""Adaptive ground classification: a slope-thresholded progressive morphological filter.

One default parameter set for airborne lidar (the ISPRS filter-test samples) and
UAV photogrammetry of orchards and plantations (no ground under the canopy).

Method
------
The filter follows the Simple Morphological Filter (SMRF; Pingel, Clarke &
McBride 2013, *An improved simple morphological filter for the terrain
classification of airborne LIDAR data*, ISPRS J. 77:21-30) with changes
that make one parameter set work from 0.2 to several thousand points per m²:

1. **Robust cell lows.**  Each grid cell (``cell`` metres, nodes at multiples
   of ``cell``) takes the ``floor(quantile * count)``-th lowest height of its
   points (at most the 9th), not the minimum: in dense photogrammetric clouds
   a handful of low blunders per cell no longer pins the surface; sparse lidar
   cells (a few points) keep their minimum.
2. **Low outliers.**  Cells more than ``pit_depth`` below the closing of their
   neighbourhood (radius one cell) are dropped (SMRF's own test).  In dense
   clouds, a cell whose low point is isolated (the next point of the cell is
   more than 0.1 m higher) and lies more than ``dense_pit_depth`` below all
   but one of its neighbours within two cells is dropped as well (pairs of
   low cells are found too).
3. **Progressive opening with a slope threshold** (SMRF): the surface is
   opened with octagons of radius 1, 2, ... ``window`` metres; a cell whose
   height drops by more than ``slope * radius`` between two successive
   openings is an object.  The grid is first padded with planes fitted to a
   provisional terrain near each edge, so terrain rising towards the edge of
   the tile is not cut as an object.
4. **Interpolation.**  Object and empty cells are filled by harmonic
   (membrane) interpolation between the ground cells, with the padded planes
   as far boundary, so terrain under crowns and buildings is interpolated,
   planes exactly.  The cell lows are then moved from their point's position
   to the node along the local slope (a cell low sits at the downhill side
   of its cell), and the surface is interpolated again.

A point is ground when ``|z - surface| <= threshold + s * min(slope_scale,
spacing)`` with ``s`` the surface slope (rise over run) and ``spacing`` the
local point spacing at the point (SMRF's final test, whose slope allowance
stands for horizontal offsets of about the point spacing); its signed height
above the surface is returned for every point.

Orientation
-----------
:class:`TerrainSurface` stores ``heights[j, i]`` at ``x0 + i * resolution``,
``y0 + j * resolution``: **row 0 is the minimum y** (south).

Speed and memory
----------------
Two passes over the points (cell lows, classification) plus the bounding box,
then grid work that scales with the number of cells, not points.  With numba
(:mod:`grove.core._compiled.smrf`) the point passes, the opening steps and
the relaxation run as compiled single-threaded kernels (a 5M-point orchard: about 0.3 s; 1.8M cells of
sparse lidar: about 10 s); without numba the same steps run in numpy chunks
with the same results, bit for bit.  The grid is refused before anything
large is allocated when it would exceed ``memory_budget``; the outputs take 5
(float32 heights) or 9 bytes per point.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Optional

import numpy as np

from .._compiled.jit import kernels
from ..errors import InputError, MemoryBudgetError
from ..progress import as_monitor
from .surface import NodeSurface

__all__ = [
    "AdaptiveGround",
    "AdaptiveGroundResult",
    "TerrainSurface",
    "classify_ground_adaptive",
    "estimate_grid_memory",
    "tolerance_grid",
]

_CHUNK = 1 << 20            # points per chunk of the numpy per-point passes
_MAX_RANK = 8               # the cell low is at most the 9th lowest point
_GAP = 0.1                  # dense pit test: the cell low is isolated above this gap (m)
_DENSE = 8.0                # dense pit test: neighbourhood points per cell at least
_BYTES_PER_CELL = 360       # working grids (float64) incl. padding and multigrid levels
_SMOOTH_ITERS = 30          # red-black SOR sweeps per multigrid level
_DIRECT = 48 * 48           # grids up to this many cells are solved directly


# -------------------------------------------------------------------------------------- parameters


def _pos(name, v, hint, zero_ok=False):
    try:
        f = float(v)
    except (TypeError, ValueError):
        raise InputError(f"The {name} must be a number (got {v!r}). {hint}") from None
    if not math.isfinite(f) or f < 0 or (f == 0 and not zero_ok):
        raise InputError(f"The {name} must be a {'non-negative' if zero_ok else 'positive'} "
                         f"finite number (got {v!r}). {hint}")
    return f


@dataclass(frozen=True)
class AdaptiveGround:
    """Parameters of :func:`classify_ground_adaptive` (lengths in metres).

    Attributes
    ----------
    cell : float
        Grid resolution of the terrain surface.  1.5 m suits 0.2 to several
        thousand points per m²; the terrain under objects is interpolated.
    slope : float
        Terrain slope (rise over run) the progressive opening tolerates
        between two window sizes; larger keeps more terrain relief and more
        low objects.
    window : float
        Largest opening radius: half the width of the largest object
        (building, crown) to remove.
    threshold : float
        Points within this height of the surface (plus the slope term) are
        ground.
    slope_scale : float
        Horizontal uncertainty (m): the tolerance grows by the surface slope
        times the smaller of this and the local point spacing, since on steep
        ground small horizontal offsets give large height differences.
    quantile : float
        The cell low is the ``floor(quantile * count)``-th lowest point of the
        cell (at most the 9th), robust to low blunders in dense clouds.
    pit_depth : float
        Cells this much below the closing of their 3 x 3 neighbourhood are
        low outliers.
    dense_pit_depth : float
        In dense clouds (8 or more points per cell around), an isolated cell
        low this much below all but one of its 24 neighbours within two
        cells is a low outlier.  0 turns the test off.
    memory_budget : int
        Bytes the grid may use; larger grids are refused with
        :class:`MemoryBudgetError` before anything large is allocated.

    Examples
    --------
    >>> AdaptiveGround().cell
    1.5
    >>> AdaptiveGround(window=30.0).window
    30.0
    """

    cell: float = 1.5
    slope: float = 0.15
    window: float = 24.0
    threshold: float = 0.5
    slope_scale: float = 1.25
    quantile: float = 0.01
    pit_depth: float = 5.0
    dense_pit_depth: float = 0.3
    memory_budget: int = 4 * 1024 ** 3

    def __post_init__(self):
        vals = dict(
            cell=_pos("cell size", self.cell, "Give the grid resolution in metres, e.g. 1.0."),
            slope=_pos("slope", self.slope, "Give a rise over run, e.g. 0.15 (15 %)."),
            window=_pos("window", self.window,
                        "Give the largest opening radius in metres, e.g. 24 (half the "
                        "width of the largest building or crown)."),
            threshold=_pos("threshold", self.threshold, "Give a height in metres, e.g. 0.5.",
                           zero_ok=True),
            slope_scale=_pos("slope scale", self.slope_scale,
                             "Give a horizontal uncertainty in metres, e.g. 1.25 (0 turns "
                             "the slope term off).", zero_ok=True),
            quantile=_pos("quantile", self.quantile,
                          "Give a fraction below 0.5, e.g. 0.01 (0 takes the cell minimum).",
                          zero_ok=True),
            pit_depth=_pos("pit depth", self.pit_depth, "Give a depth in metres, e.g. 5."),
            dense_pit_depth=_pos("dense pit depth", self.dense_pit_depth,
                                 "Give a depth in metres, e.g. 0.3 (0 turns the test off).",
                                 zero_ok=True),
        )
        if vals["quantile"] >= 0.5:
            raise InputError(f"The quantile must be below 0.5 (got {self.quantile}); "
                             "the usual value is 0.01.")
        if vals["window"] < vals["cell"]:
            raise InputError(f"The window ({self.window} m) must be at least one cell "
                             f"({self.cell} m); the usual value is 24 m.")
        try:
            budget = int(self.memory_budget)
        except (TypeError, ValueError):
            budget = -1
        if budget <= 0 or budget != self.memory_budget:
            raise InputError(f"The memory budget must be a positive whole number of bytes "
                             f"(got {self.memory_budget!r}).")
        vals["memory_budget"] = budget
        for k, v in vals.items():
            object.__setattr__(self, k, v)


# ----------------------------------------------------------------------------------------- results


@dataclass(frozen=True, eq=False)
class TerrainSurface(NodeSurface):
    """The adaptive filter's terrain surface on its grid of nodes.

    The fields (``x0``, ``y0``, ``resolution``, ``heights`` with row 0 south)
    are those of :class:`~grove.core.ground.surface.NodeSurface`; the heights
    between the nodes are interpolated bilinearly.
    """

    def height_at(self, x, y) -> np.ndarray:
        """Surface height at ``(x, y)``, interpolated bilinearly.

        Uses the classification's arithmetic, so ``z - height_at(x, y)``
        equals :attr:`AdaptiveGroundResult.height` for the classified points.

        Parameters
        ----------
        x, y : float or array_like
            Coordinates (broadcast together).

        Returns
        -------
        ndarray of float64
            Same shape as the broadcast inputs; NaN outside the grid.
        """
        x = np.asarray(x, dtype=np.float64)
        y = np.asarray(y, dtype=np.float64)
        x, y = np.broadcast_arrays(x, y)
        ny, nx = self.heights.shape
        r = self.resolution
        fx = (x.ravel() - self.x0) / r
        fy = (y.ravel() - self.y0) / r
        with np.errstate(invalid="ignore"):
            inside = (fx >= 0) & (fy >= 0) & (fx <= nx - 1) & (fy <= ny - 1)
        fx = np.where(inside, fx, 0.0)
        fy = np.where(inside, fy, 0.0)
        out = _bilinear_np(self.heights, fx, fy)
        return np.where(inside, out, np.nan).reshape(x.shape)


@dataclass(frozen=True, eq=False)
class AdaptiveGroundResult:
    """Result of :func:`classify_ground_adaptive`.

    Attributes
    ----------
    ground : ndarray, shape (N,), bool
        Ground points.
    height : ndarray, shape (N,), float64 (or the requested dtype)
        Signed height of each point above the terrain surface.
    surface : TerrainSurface
        The terrain surface.
    spacing : ndarray, shape (ny, nx), float64
        Mean point spacing (m) around each node (5 x 5 cells), which caps
        the slope term of the tolerance (see :func:`tolerance_grid`).
    low_outlier_cells : int
        Grid cells dropped as low outliers.
    object_cells : int
        Grid cells with points that the opening found to be objects.
    backend : str
        ``'numba'`` or ``'numpy'``: how the per-point passes ran.
    """

    ground: np.ndarray
    height: np.ndarray
    surface: TerrainSurface
    spacing: np.ndarray
    low_outlier_cells: int
    object_cells: int
    backend: str


# ------------------------------------------------------------------------------------ input checks


def _as_points(xyz) -> np.ndarray:
    try:
        a = np.asarray(xyz)
    except Exception as exc:  # pragma: no cover - exotic inputs
        raise InputError(f"The points cannot be read as an array ({exc}).") from None
    if a.ndim != 2 or a.shape[1] != 3:
        raise InputError(f"The points must be an array of shape (N, 3) with x, y, z columns "
                         f"(got shape {a.shape}).")
    if not (np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.integer)):
        raise InputError(f"The points must be numbers (got dtype {a.dtype}).")
    if a.dtype != np.float64:
        a = a.astype(np.float64)
    if len(a) == 0:
        raise InputError("The point cloud is empty: there are no points to find the ground "
                         "in. Check the input file or the filter that produced it.")
    if len(a) < 3:
        raise InputError(f"The point cloud has only {len(a)} point{'s' if len(a) > 1 else ''}; "
                         "the ground filter needs at least 3 points spread over an area.")
    return a


def _bounds(xyz, kern):
    if kern is not None:
        mn, mx, bad, first = kern.smrf_bounds(np.ascontiguousarray(xyz))
    else:
        mn = np.full(3, np.inf)
        mx = np.full(3, -np.inf)
        bad, first = 0, -1
        for s in range(0, len(xyz), _CHUNK):
            c = xyz[s:s + _CHUNK]
            lo = np.array([c[:, k].min() for k in range(3)])
            hi = np.array([c[:, k].max() for k in range(3)])
            if not (np.isfinite(lo).all() and np.isfinite(hi).all()):
                ok = np.isfinite(c).all(axis=1)
                nb = int(ok.size - np.count_nonzero(ok))
                if first < 0:
                    first = s + int(np.argmin(ok))
                bad += nb
                continue
            np.minimum(mn, lo, out=mn)
            np.maximum(mx, hi, out=mx)
    if bad:
        raise InputError(
            f"{bad:,} point{'s have' if bad > 1 else ' has'} a coordinate that is not a finite "
            f"number (NaN or infinite; the first is point {first}). Remove or repair them "
            "before classifying the ground.")
    return np.asarray(mn, np.float64), np.asarray(mx, np.float64)


# -------------------------------------------------------------------------------- geometry, memory


def _geometry(mn, mx, cell, origin=(0.0, 0.0)):
    ox, oy = float(origin[0]), float(origin[1])
    x0 = math.floor((float(mn[0]) + ox) / cell) * cell - ox
    y0 = math.floor((float(mn[1]) + oy) / cell) * cell - oy
    nx = int(math.floor((float(mx[0]) - x0) / cell + 0.5)) + 1
    ny = int(math.floor((float(mx[1]) - y0) / cell + 0.5)) + 1
    return x0, y0, nx, ny


def _kbuf(n_points, n_cells, quantile):
    """Per-cell buffer of lowest heights: the selectable rank plus one for the gap test."""
    mean = n_points / max(n_cells, 1)
    return int(min(max(math.floor(quantile * mean * 2.0), 0), _MAX_RANK)) + 2


def estimate_grid_memory(xyz_min, xyz_max, params: AdaptiveGround = AdaptiveGround(),
                         n_points: int = 0) -> int:
    """Bytes of working memory the grid of a cloud with this bounding box needs.

    Parameters
    ----------
    xyz_min, xyz_max : sequence of float
        Minimum and maximum coordinates (x, y[, z]).
    params : AdaptiveGround
    n_points : int
        Number of points (sizes the per-cell buffers of the lowest heights).

    Returns
    -------
    int
        Estimated peak bytes of the grid work (the per-point outputs, 5-9
        bytes per point, come on top).

    Examples
    --------
    >>> estimate_grid_memory((0, 0), (100, 100)) < 64 * 1024 ** 2
    True
    """
    mn = [float(v) for v in xyz_min][:2]
    mx = [float(v) for v in xyz_max][:2]
    if len(mn) < 2 or len(mx) < 2 or not all(map(math.isfinite, mn + mx)):
        raise InputError("The bounding box needs finite minimum and maximum x and y.")
    _, _, nx, ny = _geometry(mn, mx, params.cell)
    pad = 2 * (int(math.ceil(params.window / params.cell)) + 1)
    cells = (nx + pad) * (ny + pad)
    k = _kbuf(n_points, nx * ny, params.quantile)
    return int(cells * _BYTES_PER_CELL + nx * ny * k * 16 + 32 * 1024 ** 2)


def _check_memory(mn, mx, params, n):
    need = estimate_grid_memory(mn, mx, params, n)
    if need <= params.memory_budget:
        return
    _, _, nx, ny = _geometry(mn, mx, params.cell)
    gib = 1024 ** 3
    area = max((mx[0] - mn[0]) * (mx[1] - mn[1]), 1e-12)
    fit = math.sqrt(area * (_BYTES_PER_CELL + 48) / max(params.memory_budget - 32 * 1024 ** 2, 1))
    nice = float(f"{max(fit * 1.1, params.cell * 1.01):.2g}")
    raise MemoryBudgetError(
        f"The terrain grid would have {nx * ny:,} cells ({nx:,} x {ny:,} at {params.cell:g} m) "
        f"and need about {need / gib:,.1f} GiB, more than the memory budget of "
        f"{params.memory_budget / gib:,.1f} GiB. Use a larger cell (about {nice:g} m fits), "
        "raise the memory budget, or split the point cloud into tiles and classify each tile "
        "(check the coordinates too: a few points far away make the grid huge).")


# --------------------------------------------------------------------- per-point pass 1: cell lows


def _keys(c, x0, y0, cell, nx, ny):
    i = np.floor((c[:, 0] - x0) / cell + 0.5).astype(np.int64)
    j = np.floor((c[:, 1] - y0) / cell + 0.5).astype(np.int64)
    np.clip(i, 0, nx - 1, out=i)
    np.clip(j, 0, ny - 1, out=j)
    return j * nx + i


def _lowest(kk, zz, ii, kbuf):
    """Keep the ``kbuf`` lowest entries per cell, sorted by (cell, height, index).

    The entries must already be in index order within equal (cell, height).
    """
    order = np.argsort(zz, kind="stable")
    order = order[np.argsort(kk[order], kind="stable")]
    kk, zz, ii = kk[order], zz[order], ii[order]
    first = np.flatnonzero(np.r_[True, kk[1:] != kk[:-1]])
    rank = np.arange(kk.size) - np.repeat(first, np.diff(np.r_[first, kk.size]))
    keep = rank < kbuf
    return kk[keep], zz[keep], ii[keep], rank[keep]


def _cell_lows_numpy(xyz, x0, y0, cell, nx, ny, kbuf, mon, p0, p1):
    """Lowest ``kbuf`` heights per cell and their point indices (numpy, chunked).

    A regular subsample gives each cell an upper bound of its ``kbuf``-th
    lowest height (the ``kbuf``-th lowest of the subsample); only points at
    or below it can be among the lowest, so only those are sorted.
    """
    ncell = nx * ny
    n = len(xyz)
    bound = np.full(ncell, np.inf)
    stride = 16
    if n >= 4 * stride * kbuf:
        sub = xyz[::stride]
        sk, sz, _, sr = _lowest(_keys(sub, x0, y0, cell, nx, ny), sub[:, 2],
                                np.arange(len(sub)), kbuf)
        full = sr == kbuf - 1
        bound[sk[full]] = sz[full]
    count = np.zeros(ncell, np.int64)
    run_k = np.zeros(0, np.int64)
    run_z = np.zeros(0)
    run_i = np.zeros(0, np.int64)
    for s in range(0, n, _CHUNK):
        c = xyz[s:s + _CHUNK]
        key = _keys(c, x0, y0, cell, nx, ny)
        count += np.bincount(key, minlength=ncell)
        cand = np.flatnonzero(c[:, 2] <= bound[key])
        run_k, run_z, run_i, _ = _lowest(np.concatenate([run_k, key[cand]]),
                                         np.concatenate([run_z, c[cand, 2]]),
                                         np.concatenate([run_i, cand + s]), kbuf)
        mon.step(p0 + (p1 - p0) * min(s + _CHUNK, n) / n)
    lowz = np.full((ncell, kbuf), np.inf)
    lowi = np.full((ncell, kbuf), -1, np.int64)
    first = np.flatnonzero(np.r_[True, run_k[1:] != run_k[:-1]])
    rank = np.arange(run_k.size) - np.repeat(first, np.diff(np.r_[first, run_k.size]))
    lowz[run_k, rank] = run_z
    lowi[run_k, rank] = run_i
    return lowz, lowi, count


def _cell_lows(xyz, x0, y0, cell, nx, ny, kbuf, kern, mon, p0, p1):
    if kern is None:
        return _cell_lows_numpy(xyz, x0, y0, cell, nx, ny, kbuf, mon, p0, p1)
    ncell = nx * ny
    lowz = np.full(ncell * kbuf, np.inf)
    lowi = np.full(ncell * kbuf, -1, np.int64)
    count = np.zeros(ncell, np.int64)
    n = len(xyz)
    step = 1 << 23
    for s in range(0, n, step):
        kern.smrf_cell_lows(xyz, float(x0), float(y0), float(cell), nx, ny, kbuf, lowz, lowi, count,
                       s, min(s + step, n))
        mon.step(p0 + (p1 - p0) * min(s + step, n) / n)
    return lowz.reshape(ncell, kbuf), lowi.reshape(ncell, kbuf), count


# --------------------------------------------------------------------------------- grid morphology


def _shift_reduce(a, op, cross):
    """One octagon step: min/max over the 4- (cross) or 8-neighbourhood (square).

    Cells outside the grid are ignored.
    """
    out = a.copy()
    if cross:
        op(out[1:], a[:-1], out=out[1:])
        op(out[:-1], a[1:], out=out[:-1])
        op(out[:, 1:], a[:, :-1], out=out[:, 1:])
        op(out[:, :-1], a[:, 1:], out=out[:, :-1])
        return out
    # the square is separable: rows, then columns
    op(out[:, 1:], a[:, :-1], out=out[:, 1:])
    op(out[:, :-1], a[:, 1:], out=out[:, :-1])
    row = out.copy()
    op(out[1:], row[:-1], out=out[1:])
    op(out[:-1], row[1:], out=out[:-1])
    return out


def _morph(a, r, kern, dilate):
    """One opening step (a cross at odd ``r``, else a square): compiled or numpy."""
    if kern is not None:
        out = np.empty_like(a)
        kern.smrf_step(a, out, dilate, r % 2 == 1)
        return out
    return _shift_reduce(a, np.maximum if dilate else np.minimum, cross=(r % 2 == 1))


def _erode(a, r, kern=None):
    return _morph(a, r, kern, False)


def _dilate(a, r, kern=None):
    return _morph(a, r, kern, True)


def _objects(z, slope, max_r, cell, kern=None, mon=None):
    """SMRF progressive opening: cells whose height drops by > slope * r * cell (bool grid)."""
    obj = np.zeros(z.shape, bool)
    prev = z
    ero = z
    for r in range(1, max_r + 1):
        ero = _erode(ero, r, kern)
        op = ero
        for k in range(r, 0, -1):
            op = _dilate(op, k, kern)
        obj |= (prev - op) > slope * cell * r
        prev = op
        if mon is not None:
            mon.check()
    return obj


def _closing1(z):
    return _erode(_dilate(z, 1), 1)


def _shift(a, dj, di, fill):
    ny, nx = a.shape
    out = np.full_like(a, fill)
    out[max(0, dj):ny + min(0, dj), max(0, di):nx + min(0, di)] = \
        a[max(0, -dj):ny + min(0, -dj), max(0, -di):nx + min(0, -di)]
    return out


def _box_mean(a, rad):
    """Mean over the (2 rad + 1)^2 box, edges replicated."""
    k = 2 * rad + 1
    p = np.pad(a, rad, mode="edge")
    c = np.cumsum(np.cumsum(p, axis=0), axis=1)
    c = np.pad(c, ((1, 0), (1, 0)))
    s = c[k:, k:] - c[:-k, k:] - c[k:, :-k] + c[:-k, :-k]
    return s / (k * k)


# -------------------------------------------------------------------------- harmonic interpolation


def _nbr_sum(a):
    s = np.zeros_like(a)
    s[1:] += a[:-1]
    s[:-1] += a[1:]
    s[:, 1:] += a[:, :-1]
    s[:, :-1] += a[:, 1:]
    return s


def _relax(z, known, iters, kern=None, omega=1.8):
    """Red-black over-relaxation of the unknown cells towards the mean of their neighbours.

    Uses the compiled kernel when numba is loaded (the same arithmetic, so the
    same result to the last bit).
    """
    if kern is not None:
        kern.smrf_relax(z, ~known, iters, omega)
        return z
    ny, nx = z.shape
    cnt = _nbr_sum(np.ones((ny, nx)))
    par = (np.add.outer(np.arange(ny), np.arange(nx)) & 1).astype(bool)
    # per colour: omega / count on its unknown cells, 0 elsewhere
    w = [np.where(~known & (par == c), omega / cnt, 0.0) for c in (False, True)]
    keep = [np.where(~known & (par == c), 1.0 - omega, 1.0) for c in (False, True)]
    s = np.empty_like(z)
    for _ in range(iters):
        for c in (0, 1):
            s.fill(0.0)
            s[1:] += z[:-1]
            s[:-1] += z[1:]
            s[:, 1:] += z[:, :-1]
            s[:, :-1] += z[:, 1:]
            s *= w[c]
            z *= keep[c]
            z += s
    return z


def _direct(z, known):
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla

    ny, nx = z.shape
    out = np.where(known, z, 0.0)
    unk = ~known
    nu = int(unk.sum())
    if nu == 0:
        return out
    idx = np.full((ny, nx), -1, np.int64)
    idx[unk] = np.arange(nu)
    jj, ii = np.nonzero(unk)
    me = idx[jj, ii]
    rows, cols, vals = [], [], []
    b = np.zeros(nu)
    deg = np.zeros(nu)
    for dj, di in ((0, 1), (1, 0), (0, -1), (-1, 0)):
        j2, i2 = jj + dj, ii + di
        ok = (j2 >= 0) & (j2 < ny) & (i2 >= 0) & (i2 < nx)
        deg[me[ok]] += 1
        j2, i2, m = j2[ok], i2[ok], me[ok]
        u = unk[j2, i2]
        rows.append(m[u])
        cols.append(idx[j2[u], i2[u]])
        vals.append(np.full(int(u.sum()), -1.0))
        np.add.at(b, m[~u], out[j2[~u], i2[~u]])
    rows.append(np.arange(nu))
    cols.append(np.arange(nu))
    vals.append(deg)
    a = sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(nu, nu))
    out[unk] = spla.spsolve(a, b)
    return out


def _harmonic(z, known, kern=None, mon=None):
    """Fill the cells where ``known`` is False by harmonic interpolation (Neumann edges).

    Coarse-to-fine: the known cells are averaged into a grid of half the
    size, filled recursively, interpolated back as a start and relaxed with
    red-black over-relaxation.  Grids up to ``_DIRECT`` cells are solved
    exactly.  Every connected part of the grid needs a known cell somewhere.
    """
    ny, nx = z.shape
    z = np.where(known, z, 0.0)
    if known.all():
        return z
    if ny * nx <= _DIRECT:
        return _direct(z, known)
    py, px = ny % 2, nx % 2
    zk = np.pad(z, ((0, py), (0, px)))
    kk = np.pad(known.astype(np.float64), ((0, py), (0, px)))
    cy, cx = (ny + py) // 2, (nx + px) // 2
    s = zk.reshape(cy, 2, cx, 2).sum(axis=(1, 3))
    c = kk.reshape(cy, 2, cx, 2).sum(axis=(1, 3))
    ck = c > 0
    coarse = _harmonic(np.where(ck, s / np.maximum(c, 1.0), 0.0), ck, kern, mon)
    yc = (np.arange(ny) + 0.5) / 2 - 0.5
    xc = (np.arange(nx) + 0.5) / 2 - 0.5
    j0 = np.clip(np.floor(yc).astype(np.int64), 0, cy - 1)
    i0 = np.clip(np.floor(xc).astype(np.int64), 0, cx - 1)
    j1 = np.minimum(j0 + 1, cy - 1)
    i1 = np.minimum(i0 + 1, cx - 1)
    ty = np.clip(yc - j0, 0.0, 1.0)[:, None]
    tx = np.clip(xc - i0, 0.0, 1.0)[None, :]
    up = ((coarse[j0][:, i0] * (1 - tx) + coarse[j0][:, i1] * tx) * (1 - ty)
          + (coarse[j1][:, i0] * (1 - tx) + coarse[j1][:, i1] * tx) * ty)
    z = np.where(known, z, up)
    _relax(z, known, _SMOOTH_ITERS, kern)
    if mon is not None:
        mon.check()
    return z


# ------------------------------------------------------------------------------------ edge padding


#: the cells an edge plane is fitted to: from this many cells in from the edge to before
#: that many (cells 1-5: 1.5-9 m at the default 1.5 m cell; on grids under 3 cells deep, from
#: 0).  Planes fitted farther in (cells 16-47 before, at most a third of the grid: cells 8-24,
#: 12-37 m, on a 36 m plot) and extrapolated to the edge missed curved ground by 0.3-3.5 m
#: within 4 m of the edge of a 35 m scene with 10 m of rolling relief
_EDGE_FIT = (1, 6)


def _edge_planes(z, d0, pad, band):
    """``z`` padded by ``pad`` cells with planes fitted to ``d0`` near each edge.

    Along each edge, segments of ``band`` cells get the least-squares plane
    of ``d0`` over the cells ``_EDGE_FIT`` from that edge (and ``band`` to
    either side); corners average the two sides.
    """
    ny, nx = z.shape
    out = np.full((ny + 2 * pad, nx + 2 * pad), np.nan)
    out[pad:pad + ny, pad:pad + nx] = z
    seg = max(band, 1)
    for side in range(4):
        n_along, depth = (nx, ny) if side < 2 else (ny, nx)
        dmin = min(_EDGE_FIT[0], depth // 3)
        dmax = max(min(_EDGE_FIT[1], depth), dmin + 1)
        for a0 in range(0, n_along, seg):
            a1 = min(a0 + seg, n_along)
            lo_a, hi_a = max(0, a0 - band), min(n_along, a1 + band)
            # the band's cells as (row, column) ranges
            if side == 0:
                rows, cols = np.arange(dmin, dmax), np.arange(lo_a, hi_a)
            elif side == 1:
                rows, cols = np.arange(ny - dmax, ny - dmin), np.arange(lo_a, hi_a)
            elif side == 2:
                rows, cols = np.arange(lo_a, hi_a), np.arange(dmin, dmax)
            else:
                rows, cols = np.arange(lo_a, hi_a), np.arange(nx - dmax, nx - dmin)
            J, II = np.meshgrid(rows, cols, indexing="ij")
            if J.size < 3:
                J, II = np.mgrid[0:ny, 0:nx]
            a = np.column_stack([np.ones(J.size), II.ravel(), J.ravel()])
            coef = np.linalg.lstsq(a, d0[J, II].ravel(), rcond=None)[0]
            lo = a0 - (pad if a0 == 0 else 0)
            hi = a1 + (pad if a1 == n_along else 0)
            if side == 0:
                jj, ii = np.mgrid[-pad:0, lo:hi]
            elif side == 1:
                jj, ii = np.mgrid[ny:ny + pad, lo:hi]
            elif side == 2:
                jj, ii = np.mgrid[lo:hi, -pad:0]
            else:
                jj, ii = np.mgrid[lo:hi, nx:nx + pad]
            val = coef[0] + coef[1] * ii + coef[2] * jj
            cur = out[jj + pad, ii + pad]
            out[jj + pad, ii + pad] = np.where(np.isnan(cur), val, 0.5 * (cur + val))
    return out


# ---------------------------------------------------------------- per-point pass 2: classification


def _weights(shape, fx, fy):
    """Cell indices and bilinear weights of fractional node coordinates."""
    ny, nx = shape
    i0 = np.clip(np.floor(fx).astype(np.int64), 0, max(nx - 2, 0))
    j0 = np.clip(np.floor(fy).astype(np.int64), 0, max(ny - 2, 0))
    i1 = i0 + 1 if nx > 1 else i0
    j1 = j0 + 1 if ny > 1 else j0
    tx = np.clip(fx - i0, 0.0, 1.0)
    ty = np.clip(fy - j0, 0.0, 1.0)
    return j0 * nx + i0, j0 * nx + i1, j1 * nx + i0, j1 * nx + i1, tx, ty


def _interp(flat, w):
    k00, k01, k10, k11, tx, ty = w
    ux = 1.0 - tx
    a = flat[k00] * ux + flat[k01] * tx
    b = flat[k10] * ux + flat[k11] * tx
    return a * (1.0 - ty) + b * ty


def _bilinear_np(grid, fx, fy):
    return _interp(grid.ravel(), _weights(grid.shape, fx, fy))


def _classify(xyz, heights, thr, x0, y0, cell, kern, mon, p0, p1, dtype):
    n = len(xyz)
    ground = np.empty(n, bool)
    height = np.empty(n, dtype)
    if kern is not None:
        step = 1 << 22
        direct = height.dtype in (np.float64, np.float32)    # the kernel writes both
        buf = height if direct else np.empty(min(step, n))
        for s in range(0, n, step):
            e = min(s + step, n)
            kern.smrf_classify(xyz, heights, thr, float(x0), float(y0), float(cell), ground,
                          buf, s, e, 0 if direct else s)
            if not direct:
                height[s:e] = buf[:e - s]
            mon.step(p0 + (p1 - p0) * e / n)
        return ground, height
    hf, tf = heights.ravel(), thr.ravel()
    for s in range(0, n, _CHUNK):
        c = xyz[s:s + _CHUNK]
        w = _weights(heights.shape, (c[:, 0] - x0) / cell, (c[:, 1] - y0) / cell)
        h = c[:, 2] - _interp(hf, w)
        t = _interp(tf, w)
        height[s:s + len(c)] = h
        ground[s:s + len(c)] = np.abs(h) <= t
        mon.step(p0 + (p1 - p0) * min(s + _CHUNK, n) / n)
    return ground, height


# ---------------------------------------------------------------------------------------- the verb


def tolerance_grid(heights, cell, spacing, threshold, slope_scale):
    """Ground tolerance at each node: ``threshold + s * min(slope_scale, spacing)``.

    ``s`` is the surface slope (rise over run).  The slope term allows for
    the horizontal offset between a point and the surface it is compared
    with, which is about the point spacing in sparse lidar but only
    centimetres in dense photogrammetry: it is capped at the local spacing.

    Parameters
    ----------
    heights : ndarray, shape (ny, nx)
        Surface heights.
    cell : float
        Node spacing (m).
    spacing : ndarray, shape (ny, nx)
        Local point spacing (m).
    threshold, slope_scale : float

    Returns
    -------
    ndarray, shape (ny, nx), float64
    """
    ny, nx = heights.shape
    if min(nx, ny) > 1:
        gy, gx = np.gradient(heights, cell)
        s = np.hypot(gx, gy)
    else:
        s = np.zeros_like(heights)
    return threshold + s * np.minimum(slope_scale, spacing)



def classify_ground_adaptive(xyz: np.ndarray, params: AdaptiveGround = AdaptiveGround(),
                             progress: Optional[Callable[[float], None]] = None,
                             is_cancelled: Optional[Callable[[], bool]] = None, *,
                             height_dtype=np.float64, origin=(0.0, 0.0)) -> AdaptiveGroundResult:
    """Classify ground points with one parameter set for lidar and photogrammetry.

    Parameters
    ----------
    xyz : ndarray, shape (N, 3), float64
        Point coordinates relative to an origin (metres), noise points
        already left out.  Low outliers that remain do not pin the surface.
    params : AdaptiveGround
        The filter's parameters (the defaults suit 0.2 to several thousand
        points per m²).
    progress, is_cancelled : callable, optional
        See :mod:`grove.core.progress`.
    height_dtype : numpy dtype, optional
        dtype of :attr:`AdaptiveGroundResult.height` (float32 halves its memory).
    origin : (float, float), optional
        The x, y origin of ``xyz`` (metres).  The cells are multiples of the
        cell size in absolute coordinates, so that a cloud gives the same
        ground whatever origin it is stored with (LAS offsets, tiles).

    Returns
    -------
    AdaptiveGroundResult
        ``ground`` (N,) bool, ``height`` (N,) signed height above the surface,
        ``surface`` the :class:`TerrainSurface`.

    Raises
    ------
    InputError
        Empty or tiny clouds, NaN or infinite coordinates, wrong shapes.
    MemoryBudgetError
        The grid would exceed ``params.memory_budget``.
    CancelledError
        ``is_cancelled`` returned True.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> xy = rng.random((5000, 2)) * 40
    >>> z = 0.1 * xy[:, 0] + np.where(np.hypot(xy[:, 0] - 20, xy[:, 1] - 20) < 4, 6.0, 0.0)
    >>> r = classify_ground_adaptive(np.column_stack([xy, z]))
    >>> bool(r.ground[z < 0.1 * xy[:, 0] + 1].mean() > 0.99), bool(r.ground[z > 5].any())
    (True, False)
    """
    if not isinstance(params, AdaptiveGround):
        raise InputError("params must be an AdaptiveGround (the filter's parameters).")
    mon = as_monitor(progress, is_cancelled)
    mon.step(0)
    xyz = _as_points(xyz)
    kern = kernels(len(xyz))     # numba for a million points or more (or once loaded)
    if kern is not None:
        xyz = np.ascontiguousarray(xyz)
    p = params
    mn, mx = _bounds(xyz, kern)
    mon.step(0.05)
    _check_memory(mn, mx, p, len(xyz))
    cell = p.cell
    x0, y0, nx, ny = _geometry(mn, mx, cell, origin)
    if nx * ny < 2:
        raise InputError(
            f"All points lie within one {cell:g} m cell, so there is no surface to find. "
            "Use a smaller cell or a larger cloud (check the x and y coordinates).")
    kbuf = _kbuf(len(xyz), nx * ny, p.quantile)

    # -- pass 1: robust low of every cell
    lowz, lowi, count = _cell_lows(xyz, x0, y0, cell, nx, ny, kbuf, kern, mon, 0.05, 0.45)
    count = count.reshape(ny, nx)
    has = count > 0
    rank = np.minimum(np.floor(p.quantile * count).astype(np.int64), kbuf - 2)
    rank = np.minimum(rank, np.maximum(count - 1, 0)).ravel()
    rows = np.arange(nx * ny)
    zlow = lowz[rows, rank].reshape(ny, nx)
    sel = lowi[rows, rank].reshape(ny, nx)
    nxt = lowz[rows, rank + 1].reshape(ny, nx)       # inf when the cell has no more points
    del lowz, lowi
    zlow = np.where(has, zlow, 0.0)
    mon.step(0.5)

    # -- low outliers
    zfill = _harmonic(zlow, has, kern, mon)
    low = has & ((_closing1(zfill) - zfill) > p.pit_depth)
    if p.dense_pit_depth > 0:
        dense = _box_mean(count.astype(np.float64), 2) >= _DENSE
        cand = has & dense & ((nxt - zlow) > _GAP)
        if cand.any():
            zz = np.where(has, zlow, np.inf)
            m1 = np.full(zz.shape, np.inf)          # lowest and second lowest neighbour
            m2 = np.full(zz.shape, np.inf)
            for dj in range(-2, 3):
                for di in range(-2, 3):
                    if dj or di:
                        v = _shift(zz, dj, di, np.inf)
                        np.minimum(m2, np.maximum(m1, v), out=m2)
                        np.minimum(m1, v, out=m1)
            low |= cand & np.isfinite(m2) & (zlow < m2 - p.dense_pit_depth)
    keep0 = has & ~low
    if not keep0.any():
        keep0 = has
    zsurf = _harmonic(zlow, keep0, kern, mon)
    mon.step(0.6)

    # -- progressive opening, then again on a grid padded with edge planes
    R = max(1, int(math.ceil(p.window / cell - 1e-9)))
    obj0 = _objects(zsurf, p.slope, R, cell, kern, mon)
    k0 = keep0 & ~obj0
    d0 = _harmonic(zlow, k0 if k0.any() else keep0, kern, mon)
    P = R + 1
    padded = _edge_planes(zsurf, d0, P, R)
    mon.step(0.7)
    obj = _objects(padded, p.slope, R, cell, kern, mon)[P:-P, P:-P]
    keep = keep0 & ~obj
    if not keep.any():
        keep = keep0
    mon.step(0.85)

    ring = np.zeros(padded.shape, bool)
    ring[0, :] = ring[-1, :] = ring[:, 0] = ring[:, -1] = True

    def fill(values):
        zp = padded.copy()
        kp = ring.copy()
        zp[P:-P, P:-P] = np.where(keep, values, 0.0)
        kp[P:-P, P:-P] = keep
        return _harmonic(zp, kp, kern, mon)[P:-P, P:-P]

    dtm = fill(zlow)
    # move each cell low from its point to the node along the surface slope
    gy, gx = np.gradient(dtm, cell) if min(nx, ny) > 1 else (np.zeros_like(dtm),) * 2
    jj, ii = np.nonzero(keep)
    pts = sel[jj, ii]
    zc = zlow.copy()
    zc[jj, ii] += (gx[jj, ii] * (x0 + ii * cell - xyz[pts, 0])
                   + gy[jj, ii] * (y0 + jj * cell - xyz[pts, 1]))
    dtm = fill(zc)
    mon.step(0.9)

    # -- pass 2: classification
    spacing = cell / np.sqrt(np.maximum(_box_mean(count.astype(np.float64), 2), 1e-12))
    thr = tolerance_grid(dtm, cell, spacing, p.threshold, p.slope_scale)
    dtm = np.ascontiguousarray(dtm)
    ground, height = _classify(xyz, dtm, np.ascontiguousarray(thr), x0, y0, cell, kern, mon,
                               0.9, 1.0, np.dtype(height_dtype))
    mon.report(1.0)
    return AdaptiveGroundResult(
        ground=ground, height=height,
        surface=TerrainSurface(float(x0), float(y0), float(cell), dtm), spacing=spacing,
        low_outlier_cells=int(low.sum()), object_cells=int((obj & has).sum()),
        backend="numba" if kern is not None else "numpy")
