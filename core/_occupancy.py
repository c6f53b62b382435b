"""Probabilistic occupancy grid maps for ground robots (Beta posterior).

This module implements the map of "Deriving precise orchard maps for
unmanned ground vehicles from UAV images": a point cloud classified into
*ground* and *off-ground* points becomes a raster in which every cell holds
the posterior mean probability that the cell is occupied (not driveable).

Per cell, with ``n`` points of which ``k`` are off-ground, and a
``Beta(alpha, beta)`` prior on the cell's off-ground probability, the
posterior is ``Beta(alpha + k, beta + n - k)`` and the map holds its mean::

    E = (alpha + k) / (alpha + beta + n)

Data-driven prior (Grove's reading of the method)
-------------------------------------------------
The method says: *"The prior reflects the binomial distribution of the
average points per cell in the categories off-ground and ground, weighted
by the inverse average surface densities of the respective partial
clouds."*  Grove reads it as follows.  Let, over the ``C`` observed cells
(``n > 0``),

* ``N_o``, ``N_g`` be the numbers of off-ground and ground points,
* ``C_o``, ``C_g`` the numbers of cells holding at least one off-ground
  (resp. ground) point: the footprints of the two partial clouds.

The average cell holds ``nbar = (N_o + N_g) / C`` points; under the binomial
split with the cloud's off-ground share ``N_o / (N_o + N_g)`` it holds
``N_o / C`` off-ground and ``N_g / C`` ground points.  The average surface
density of each partial cloud, in points per cell of its own footprint, is
``rho_o = N_o / C_o`` and ``rho_g = N_g / C_g``.  Weighting the expected
counts by the inverse densities gives dimensionless pseudo-counts::

    alpha = (N_o / C) / rho_o = C_o / C
    beta  = (N_g / C) / rho_g = C_g / C

So the prior mean ``alpha / (alpha + beta) = C_o / (C_o + C_g)`` is the share
of the mapped area that the off-ground cloud covers, *independent of how
densely each surface was sampled* (photogrammetry samples bush tops and bare
soil at very different densities, so the raw point shares would be biased),
and the prior weighs as ``alpha + beta = (C_o + C_g) / C``, between one and
two points.  When a partial cloud is empty its pseudo-count is floored at
``1 / C`` (one cell) to keep the prior proper.

Why sparse cells are damped
---------------------------
The posterior mean is a weighted average of the cell's own off-ground
share and the prior mean::

    E = w * (k / n) + (1 - w) * alpha / (alpha + beta),   w = n / (n + alpha + beta)

A cell seen by a single point has ``w = 1 / (1 + alpha + beta)`` (about 0.4
to 0.5), so one stray off-ground point (noise, a grass blade) cannot make it
"certainly occupied" and one ground point cannot make it "certainly free";
a cell with 20 points has ``w`` above 0.9 and is decided by its data.
Cells with no points have no posterior and are *unknown* (nodata), never
0 or 1.  The posterior standard deviation
``sqrt(p q / ((p + q)^2 (p + q + 1)))`` with ``p = alpha + k`` and
``q = beta + n - k`` tells how certain each cell is.

Memory
------
Counts accumulate chunk by chunk (:class:`OccupancyCounter`,
:func:`occupancy_grid_from_las`), so the memory needed is that of the grid
(two ``uint32`` bands), not of the cloud.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from typing import Optional, Sequence, Tuple

import numpy as np

from ._blocks import bbox, map_blocks, prefetch, threads
from ._errors import InputError
from ._jit import kernels
from ._lasio import (
    atomic_output,
    check_output_folder,
    crs_of_header,
    header_of,
    open_chunks,
)
from ._progress import as_monitor
from ._raster import DEFAULT_GRID_BUDGET, GridSpec, snapped_grid

__all__ = [
    "PRIOR_DATA",
    "PRIOR_UNIFORM",
    "PRIOR_MANUAL",
    "HeightFilterResult",
    "height_filter",
    "BetaPrior",
    "data_driven_prior",
    "resolve_prior",
    "posterior_mean",
    "posterior_std",
    "OccupancyCounter",
    "OccupancyMap",
    "occupancy_grid",
    "occupancy_grid_from_las",
    "occupancy_grid_spec",
    "ros_trinary",
    "check_ros_thresholds",
    "check_ros_output",
    "write_ros_map",
    "occupancy_best_threshold",
    "metres_per_crs_unit",
    "OrchardMapParams",
    "OrchardMapResult",
    "orchard_map",
    "read_map_points",
    "gross_low_outliers",
]

#: Prior kinds (the ``PRIOR`` enum of the algorithms: 0, 1, 2).
PRIOR_DATA = "data"
PRIOR_UNIFORM = "uniform"
PRIOR_MANUAL = "manual"
_PRIOR_KINDS = (PRIOR_DATA, PRIOR_UNIFORM, PRIOR_MANUAL)

#: ROS map_server trinary pixel values.
ROS_OCCUPIED = 0
ROS_FREE = 254
ROS_UNKNOWN = 205


# ---------------------------------------------------------------------------
# Height filter
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class HeightFilterResult:
    """Which points a height filter keeps.

    Attributes
    ----------
    below : ndarray of bool, shape (N,)
        Points lower than ``min_height`` above ground.
    above : ndarray of bool, shape (N,)
        Points higher than ``max_height`` above ground.
    """

    below: np.ndarray
    above: np.ndarray

    @property
    def keep(self) -> np.ndarray:
        """Boolean ``(N,)``: the points inside ``[min_height, max_height]``."""
        return ~(self.below | self.above)

    @property
    def kept_count(self) -> int:
        return int(self.below.size - np.count_nonzero(self.below | self.above))

    @property
    def removed_count(self) -> int:
        return int(np.count_nonzero(self.below | self.above))


def height_filter(height: np.ndarray, min_height: float = -0.2,
                  max_height: float = 6.0) -> HeightFilterResult:
    """Split points by their signed height above ground.

    Parameters
    ----------
    height : ndarray of float, shape (N,)
        Signed height above ground (m), e.g. the ``HeightAboveGround``
        dimension written by the cloth simulation filter.  NaN heights
        (points left out of the ground classification, such as noise) are
        neither below nor above: they are kept.
    min_height, max_height : float
        Bounds in metres; points with ``min_height <= h <= max_height`` are
        kept.  Defaults from the orchard-map method: drop points more than
        0.2 m below the cloth and above a ground robot's height (6 m).

    Returns
    -------
    HeightFilterResult

    Raises
    ------
    InputError
        If a bound is not finite or ``min_height >= max_height``.
    """
    min_height = float(min_height)
    max_height = float(max_height)
    if not (math.isfinite(min_height) and math.isfinite(max_height)):
        raise InputError("The height bounds must be finite numbers of metres.")
    if min_height >= max_height:
        raise InputError(
            f"The minimum height ({min_height:g} m) must be lower than the maximum "
            f"height ({max_height:g} m). Swap or correct the two bounds.")
    h = np.asarray(height)
    return HeightFilterResult(below=h < min_height, above=h > max_height)


# ---------------------------------------------------------------------------
# Beta prior and posterior
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class BetaPrior:
    """A ``Beta(alpha, beta)`` prior on a cell's off-ground probability.

    Attributes
    ----------
    alpha, beta : float
        Pseudo-counts of off-ground and ground points (both > 0).
    kind : str
        ``'data'``, ``'uniform'`` or ``'manual'``.
    """

    alpha: float
    beta: float
    kind: str = PRIOR_MANUAL

    @property
    def mean(self) -> float:
        """The prior mean ``alpha / (alpha + beta)``."""
        return self.alpha / (self.alpha + self.beta)

    @property
    def strength(self) -> float:
        """``alpha + beta``: how many points the prior weighs."""
        return self.alpha + self.beta


def _check_alpha_beta(alpha, beta) -> Tuple[float, float]:
    try:
        a = float(alpha)
        b = float(beta)
    except (TypeError, ValueError):
        raise InputError("The prior's alpha and beta must be numbers greater than 0.") from None
    if not (math.isfinite(a) and a > 0):
        raise InputError(
            f"The prior's alpha must be greater than 0 (got {alpha}). Use for example "
            "alpha = beta = 1 (uniform prior), or the data-driven prior.")
    if not (math.isfinite(b) and b > 0):
        raise InputError(
            f"The prior's beta must be greater than 0 (got {beta}). Use for example "
            "alpha = beta = 1 (uniform prior), or the data-driven prior.")
    return a, b


def data_driven_prior(n: np.ndarray, k: np.ndarray) -> BetaPrior:
    """The data-driven prior of the orchard-map method (see the module docs).

    ``alpha = C_o / C`` and ``beta = C_g / C``, where ``C`` is the number of
    observed cells (``n > 0``), ``C_o`` the number of cells with at least one
    off-ground point (``k > 0``) and ``C_g`` the number of cells with at
    least one ground point (``n - k > 0``).  This equals the expected
    off-ground and ground counts of an average cell, ``N_o / C`` and
    ``N_g / C``, each divided by its partial cloud's average surface density
    in points per cell of its footprint, ``N_o / C_o`` and ``N_g / C_g``.
    An empty partial cloud gets the pseudo-count ``1 / C``.

    Parameters
    ----------
    n, k : ndarray of int, any shape (the same)
        Points and off-ground points per cell.

    Returns
    -------
    BetaPrior

    Raises
    ------
    InputError
        When no cell is observed.

    Examples
    --------
    Four observed cells: two with off-ground points, three with ground
    points (one has both), so alpha = 2/4 and beta = 3/4.

    >>> import numpy as np
    >>> n = np.array([4, 2, 3, 1, 0]); k = np.array([4, 1, 0, 0, 0])
    >>> p = data_driven_prior(n, k); (p.alpha, p.beta)
    (0.5, 0.75)
    """
    n = np.asarray(n)
    k = np.asarray(k)
    cells = int(np.count_nonzero(n))
    if cells == 0:
        raise InputError(
            "No cell of the grid holds a point, so no prior can be estimated. "
            "Check that the cloud has points of the classes used.")
    c_off = int(np.count_nonzero(k))
    c_ground = int(np.count_nonzero(n > k))
    return BetaPrior(alpha=max(c_off, 1) / cells, beta=max(c_ground, 1) / cells, kind=PRIOR_DATA)


def resolve_prior(kind: str, n: Optional[np.ndarray] = None, k: Optional[np.ndarray] = None,
                  alpha: Optional[float] = None, beta: Optional[float] = None) -> BetaPrior:
    """The prior of a given kind.

    Parameters
    ----------
    kind : {'data', 'uniform', 'manual'}
        ``'data'``: :func:`data_driven_prior` of ``n`` and ``k``;
        ``'uniform'``: ``Beta(1, 1)``; ``'manual'``: ``Beta(alpha, beta)``.
    n, k : ndarray, optional
        Per-cell counts (needed for ``'data'``).
    alpha, beta : float, optional
        Needed for ``'manual'``; both must be > 0.
    """
    if kind == PRIOR_DATA:
        if n is None or k is None:
            raise InputError("The data-driven prior needs the cell counts.")
        return data_driven_prior(n, k)
    if kind == PRIOR_UNIFORM:
        return BetaPrior(1.0, 1.0, PRIOR_UNIFORM)
    if kind == PRIOR_MANUAL:
        if alpha is None or beta is None:
            raise InputError("A manual prior needs both alpha and beta (numbers greater than 0).")
        a, b = _check_alpha_beta(alpha, beta)
        return BetaPrior(a, b, PRIOR_MANUAL)
    raise InputError(f"Unknown prior '{kind}'. Use one of {', '.join(_PRIOR_KINDS)}.")


def posterior_mean(n: np.ndarray, k: np.ndarray, alpha: float, beta: float,
                   nodata: float = np.nan) -> np.ndarray:
    """Posterior mean occupancy ``E = (alpha + k) / (alpha + beta + n)``.

    Parameters
    ----------
    n, k : ndarray of int, shape (H, W) (or any shape)
        Points and off-ground points per cell, ``0 <= k <= n``.
    alpha, beta : float
        Prior pseudo-counts (> 0).
    nodata : float
        Value of cells with ``n == 0`` (unknown).  NaN by default.

    Returns
    -------
    ndarray of float32, same shape as ``n``

    Examples
    --------
    >>> import numpy as np
    >>> posterior_mean(np.array([0, 1, 4]), np.array([0, 1, 3]), 0.5, 0.75)
    array([      nan, 0.6666667, 0.6666667], dtype=float32)
    """
    a, b = _check_alpha_beta(alpha, beta)
    n = np.asarray(n)
    k = np.asarray(k)
    out = np.full(n.shape, nodata, dtype=np.float32)
    obs = n > 0
    kk = k[obs].astype(np.float32)
    kk += np.float32(a)
    nn = n[obs].astype(np.float32)
    nn += np.float32(a + b)
    kk /= nn
    out[obs] = kk
    return out


def posterior_std(n: np.ndarray, k: np.ndarray, alpha: float, beta: float,
                  nodata: float = np.nan) -> np.ndarray:
    """Posterior standard deviation ``sqrt(p q / ((p + q)^2 (p + q + 1)))``.

    With ``p = alpha + k`` and ``q = beta + n - k``.  Cells with ``n == 0``
    get ``nodata``.

    Returns
    -------
    ndarray of float32, same shape as ``n``

    Examples
    --------
    >>> import numpy as np
    >>> float(posterior_std(np.array([2]), np.array([1]), 1.0, 1.0)[0])  # Beta(2, 2)
    0.2236068...
    """
    a, b = _check_alpha_beta(alpha, beta)
    n = np.asarray(n)
    out = np.full(n.shape, nodata, dtype=np.float32)
    obs = n > 0
    p = np.asarray(k)[obs].astype(np.float64) + a
    s = n[obs].astype(np.float64) + (a + b)          # p + q
    q = s - p
    out[obs] = np.sqrt(p * q / (s * s * (s + 1.0)))
    return out


# ---------------------------------------------------------------------------
# Counting
# ---------------------------------------------------------------------------

def _accumulate(target: np.ndarray, flat: np.ndarray) -> None:
    """``target[flat] += 1`` for every entry of ``flat`` (repeats counted), fast."""
    if flat.size == 0:
        return
    lo = int(flat.min())
    hi = int(flat.max())
    span = hi - lo + 1
    if span <= 4 * flat.size + 65536:
        counts = np.bincount(flat - lo, minlength=span)
        target[lo:hi + 1] += counts.astype(target.dtype, copy=False)
    else:
        cells, counts = np.unique(flat, return_counts=True)
        target[cells] += counts.astype(target.dtype, copy=False)


class OccupancyCounter:
    """Accumulates points and off-ground points per cell, chunk by chunk.

    Parameters
    ----------
    grid : GridSpec
        The raster grid (absolute coordinates).

    Attributes
    ----------
    n, k : ndarray of uint32, shape (grid.height, grid.width)
        Points and off-ground points per cell so far.
    outside : int
        Points that fell outside the grid (dropped).

    Examples
    --------
    >>> import numpy as np
    >>> from grove.core import GridSpec
    >>> c = OccupancyCounter(GridSpec(0.0, 1.0, 0.5, 2, 2))
    >>> c.add(np.array([0.1, 0.2, 0.7]), np.array([0.9, 0.8, 0.1]), np.array([True, False, True]))
    >>> c.n.tolist(), c.k.tolist()
    ([[2, 0], [0, 1]], [[1, 0], [0, 1]])
    """

    def __init__(self, grid: GridSpec):
        self.grid = grid
        cells = grid.width * grid.height
        self._n = np.zeros(cells, dtype=np.uint32)
        self._k = np.zeros(cells, dtype=np.uint32)
        self.outside = 0
        self.points = 0

    @property
    def n(self) -> np.ndarray:
        return self._n.reshape(self.grid.shape)

    @property
    def k(self) -> np.ndarray:
        return self._k.reshape(self.grid.shape)

    def cell_index(self, x: np.ndarray, y: np.ndarray):
        """Flat cell index (int64) and the inside mask of points ``x, y``."""
        g = self.grid
        fc = (np.asarray(x, dtype=np.float64) - g.xmin) / g.cell
        fr = (g.ymax - np.asarray(y, dtype=np.float64)) / g.cell
        eps = 1e-6
        inside = (fc > -eps) & (fc < g.width + eps) & (fr > -eps) & (fr < g.height + eps)
        col = np.floor(fc).astype(np.int64)
        row = np.floor(fr).astype(np.int64)
        np.clip(col, 0, g.width - 1, out=col)
        np.clip(row, 0, g.height - 1, out=row)
        row *= g.width
        row += col
        return row, inside

    def add_cells(self, flat: np.ndarray, inside: np.ndarray, off_ground: np.ndarray) -> None:
        """Add points given by their :meth:`cell_index` (flat index and inside mask)."""
        off_ground = np.asarray(off_ground, dtype=bool)
        kern = kernels(flat.size)
        if kern is not None:
            outside = kern.count_cells(flat, np.asarray(inside, dtype=bool), off_ground, self._n, self._k)
            self.outside += int(outside)
            self.points += int(flat.size - outside)
            return
        if not inside.all():
            self.outside += int(inside.size - np.count_nonzero(inside))
            flat = flat[inside]
            off_ground = off_ground[inside]
        self.points += int(flat.size)
        _accumulate(self._n, flat)
        _accumulate(self._k, flat[off_ground])

    def add(self, x: np.ndarray, y: np.ndarray, off_ground: np.ndarray) -> None:
        """Add points.

        Parameters
        ----------
        x, y : ndarray of float, shape (M,)
            Absolute coordinates (the grid's CRS units).
        off_ground : ndarray of bool, shape (M,)
            True for off-ground points, False for ground points.
        """
        flat, inside = self.cell_index(x, y)
        off_ground = np.asarray(off_ground, dtype=bool)
        if not inside.all():
            self.outside += int(inside.size - np.count_nonzero(inside))
            flat = flat[inside]
            off_ground = off_ground[inside]
        self.points += int(flat.size)
        _accumulate(self._n, flat)
        _accumulate(self._k, flat[off_ground])


@dataclass(frozen=True)
class OccupancyMap:
    """Counts per cell and the prior: everything the occupancy map is made of.

    Attributes
    ----------
    grid : GridSpec
    n, k : ndarray of uint32, shape (H, W)
        Points and off-ground points per cell.
    prior : BetaPrior
    crs : str or None
    outside : int
        Points dropped because they fell outside the grid.
    """

    grid: GridSpec
    n: np.ndarray
    k: np.ndarray
    prior: BetaPrior
    crs: Optional[str] = None
    outside: int = 0

    @property
    def cells(self) -> int:
        """Number of cells of the grid (width x height)."""
        return int(self.grid.width * self.grid.height)

    @property
    def observed(self) -> int:
        """Number of cells holding at least one point."""
        return int(np.count_nonzero(self.n))

    @property
    def coverage(self) -> float:
        """Share of the grid's cells that hold at least one point (0-1)."""
        return self.observed / self.cells if self.cells else 0.0

    @property
    def points_per_observed_cell(self) -> float:
        """Mean number of points in the observed cells."""
        obs = self.observed
        return float(self.n.sum(dtype=np.int64)) / obs if obs else 0.0

    @property
    def ground_points(self) -> int:
        return int(self.n.sum(dtype=np.int64) - self.k.sum(dtype=np.int64))

    @property
    def off_ground_points(self) -> int:
        return int(self.k.sum(dtype=np.int64))

    def mean(self, nodata: float = np.nan) -> np.ndarray:
        """Posterior mean occupancy, float32 ``(H, W)``, ``nodata`` where unobserved."""
        return posterior_mean(self.n, self.k, self.prior.alpha, self.prior.beta, nodata)

    def std(self, nodata: float = np.nan) -> np.ndarray:
        """Posterior standard deviation, float32 ``(H, W)``."""
        return posterior_std(self.n, self.k, self.prior.alpha, self.prior.beta, nodata)

    def count_bands(self):
        """The three bands of the counts raster: n, k, posterior std (float32)."""
        return [self.n.astype(np.float32), self.k.astype(np.float32), self.std()]


def occupancy_grid_spec(xmin: float, ymin: float, xmax: float, ymax: float, cell_size: float,
                        budget: int = DEFAULT_GRID_BUDGET) -> GridSpec:
    """The occupancy grid covering a box, snapped to multiples of ``cell_size``.

    Refuses (with the size in the message) a cell size that is not positive
    or so small for the extent that the grid would not fit in memory.
    """
    try:
        cell = float(cell_size)
    except (TypeError, ValueError):
        raise InputError(f"The cell size must be a number of metres greater than 0 (got {cell_size!r}).") from None
    if not (math.isfinite(cell) and cell > 0):
        raise InputError(
            f"The cell size must be greater than 0 m (got {cell_size}). The method uses 0.05 m.")
    # the counts need two uint32 bands and the map one float32 band; the
    # budget applies to one band, as for every Grove raster
    return snapped_grid(xmin, ymin, xmax, ymax, cell, bytes_per_cell=4, budget=budget,
                        what="occupancy grid")


def _finish_map(counter: OccupancyCounter, prior: str, alpha, beta, crs) -> OccupancyMap:
    n, k = counter.n, counter.k
    total = counter.points
    if total == 0:
        raise InputError(
            "No point is left to build the occupancy grid: every point was filtered out "
            "(ignored classes, withheld, or outside the height bounds). Check the class "
            "lists and the height bounds.")
    offs = int(counter._k.sum(dtype=np.int64))
    if offs == total:
        raise InputError(
            "The cloud has no ground points of the ground classes, so ground and "
            "obstacles cannot be told apart. Classify the ground first (Grove: 'Classify "
            "ground (cloth simulation)'), or set the ground classes to the codes your "
            "cloud uses for ground.")
    p = resolve_prior(prior, n, k, alpha, beta)
    return OccupancyMap(counter.grid, n, k, p, crs, counter.outside)


def occupancy_grid(x: np.ndarray, y: np.ndarray, off_ground: np.ndarray, cell_size: float = 0.05,
                   prior: str = PRIOR_DATA, alpha: Optional[float] = None,
                   beta: Optional[float] = None, crs: Optional[str] = None,
                   grid: Optional[GridSpec] = None, budget: int = DEFAULT_GRID_BUDGET) -> OccupancyMap:
    """Occupancy map of points held in memory.

    Parameters
    ----------
    x, y : ndarray of float, shape (N,)
        Absolute coordinates of the points to count (ground and off-ground;
        remove ignored points first).
    off_ground : ndarray of bool, shape (N,)
    cell_size : float
        Cell size in metres (0.05 in the method).
    prior, alpha, beta
        See :func:`resolve_prior`.
    crs : str, optional
        Carried into the result.
    grid : GridSpec, optional
        A grid to use instead of the one snapped around the points.

    Returns
    -------
    OccupancyMap
    """
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    if prior == PRIOR_MANUAL:
        _check_alpha_beta(alpha, beta)
    if x.size == 0:
        raise InputError(
            "No point is left to build the occupancy grid: every point was filtered out. "
            "Check the class lists and the height bounds.")
    if grid is None:
        grid = occupancy_grid_spec(float(x.min()), float(y.min()), float(x.max()), float(y.max()),
                                   cell_size, budget)
    counter = OccupancyCounter(grid)
    counter.add(x, y, off_ground)
    return _finish_map(counter, prior, alpha, beta, crs)


def _classes_mask(codes: np.ndarray, classes: Sequence[int]) -> np.ndarray:
    classes = sorted({int(c) for c in classes})
    if not classes:
        return np.zeros(codes.shape, dtype=bool)
    lut = np.zeros(256, dtype=bool)
    lut[[c for c in classes if 0 <= c <= 255]] = True
    return lut[codes]


def occupancy_grid_from_las(path: str, cell_size: float = 0.05, ground_classes: Sequence[int] = (2,),
                            ignore_classes: Sequence[int] = (7, 18), prior: str = PRIOR_DATA,
                            alpha: Optional[float] = None, beta: Optional[float] = None,
                            chunk_size: int = 1_000_000, budget: int = DEFAULT_GRID_BUDGET,
                            progress=None, is_cancelled=None) -> OccupancyMap:
    """Occupancy map of a classified LAS/LAZ file, streamed chunk by chunk.

    Memory is the grid's (two ``uint32`` bands), whatever the cloud's size.
    Points of ``ignore_classes`` and withheld points are not counted; points
    of ``ground_classes`` are ground; every other point is off-ground.  The
    grid covers the header's extent, snapped to multiples of ``cell_size``.

    Parameters
    ----------
    path : str
        Classified cloud (for example the output of the cloth simulation filter).
    cell_size : float
        Metres.
    ground_classes, ignore_classes : sequence of int
        LAS classification codes.
    prior, alpha, beta
        See :func:`resolve_prior`.
    chunk_size : int
        Points per chunk read.
    progress, is_cancelled : callable, optional

    Returns
    -------
    OccupancyMap

    Raises
    ------
    InputError
        Unreadable file, empty cloud, no ground points, every point ignored,
        a bad cell size or prior; :class:`MemoryBudgetError` for a grid too
        large for memory.
    """
    mon = as_monitor(progress, is_cancelled)
    ground_classes = tuple(int(c) for c in ground_classes)
    ignore_classes = tuple(int(c) for c in ignore_classes)
    both = set(ground_classes) & set(ignore_classes)
    if not ground_classes:
        raise InputError("No ground class was given. Give the classification codes of ground, usually 2.")
    if both:
        raise InputError(
            f"The class(es) {sorted(both)} are both ground and ignored. Remove them from one of the lists.")
    if prior == PRIOR_MANUAL:
        _check_alpha_beta(alpha, beta)
    header = header_of(path)
    total = int(header.point_count)
    if total == 0:
        raise InputError(f"The point cloud '{path}' has no points. Choose a cloud with points.")
    mins, maxs = header.mins, header.maxs
    grid = occupancy_grid_spec(float(mins[0]), float(mins[1]), float(maxs[0]), float(maxs[1]),
                               cell_size, budget)
    counter = OccupancyCounter(grid)
    ground_lut = _classes_mask(np.arange(256, dtype=np.uint8), ground_classes)
    ignore_lut = _classes_mask(np.arange(256, dtype=np.uint8), ignore_classes)
    done = 0
    mon.check()
    for chunk in open_chunks(path, chunk_size):
        cls = np.asarray(chunk.classification, dtype=np.uint8)
        use = ~ignore_lut[cls]
        try:
            use &= ~np.asarray(chunk.withheld, dtype=bool)
        except (AttributeError, ValueError):  # pragma: no cover - all formats have it
            pass
        x = np.asarray(chunk.x, dtype=np.float64)
        y = np.asarray(chunk.y, dtype=np.float64)
        if not use.all():
            x, y, cls = x[use], y[use], cls[use]
        counter.add(x, y, ~ground_lut[cls])
        done += len(chunk)
        mon.step(done / total)
    return _finish_map(counter, prior, alpha, beta, crs_of_header(header))


def metres_per_crs_unit(crs: Optional[str]) -> Tuple[float, str]:
    """Metres per horizontal unit of a projected CRS, and the unit's name.

    Grove's parameters are in metres; clouds in a CRS measured in feet get
    their lengths converted with this factor (heights are assumed to be in
    the same unit as x and y, as in LAS files from such surveys).  ``None``
    (no CRS) is taken as metres.

    Raises
    ------
    InputError
        For a geographic CRS (degrees), where a cell size in metres has no
        meaning.
    """
    if not crs:
        return 1.0, "metre"
    from ._raster import _gdal

    _gdal_mod, osr = _gdal()
    srs = osr.SpatialReference()
    try:
        if srs.SetFromUserInput(crs) != 0:
            return 1.0, "metre"
    except RuntimeError:
        return 1.0, "metre"
    if srs.IsGeographic():
        raise InputError(
            "The cloud's coordinates are geographic (degrees), so cells and heights in metres "
            "cannot be laid out. Reproject the cloud to a projected CRS (e.g. its UTM zone) "
            "first, for example with PDAL or CloudCompare.")
    factor = float(srs.GetLinearUnits() or 1.0)
    name = srs.GetLinearUnitsName() or "metre"
    return (factor if factor > 0 else 1.0), name


# ---------------------------------------------------------------------------
# ROS map_server export
# ---------------------------------------------------------------------------

def check_ros_thresholds(free_thresh: float, occupied_thresh: float) -> Tuple[float, float]:
    """Validate ROS thresholds: ``0 <= free_thresh < occupied_thresh <= 1``."""
    f = float(free_thresh)
    o = float(occupied_thresh)
    if not (math.isfinite(f) and math.isfinite(o) and 0.0 <= f <= 1.0 and 0.0 <= o <= 1.0):
        raise InputError(
            f"The ROS thresholds must lie between 0 and 1 (got free {free_thresh}, "
            f"occupied {occupied_thresh}).")
    if f >= o:
        raise InputError(
            f"The free threshold ({f:g}) must be lower than the occupied threshold ({o:g}); "
            "cells between the two are 'unknown'. The defaults are 0.196 and 0.65.")
    return f, o


def check_ros_output(yaml_path: str) -> str:
    """Check a ROS map destination (``.yaml``/``.yml`` in an existing, writable folder)."""
    if not yaml_path:
        raise InputError("No ROS map file was given. Choose a .yaml destination.")
    path = os.path.abspath(os.fspath(yaml_path))
    if not path.lower().endswith((".yaml", ".yml")):
        raise InputError(f"The ROS map '{path}' must end in .yaml (map_server reads a YAML file).")
    check_output_folder(path)
    return path


def ros_trinary(mean: np.ndarray, free_thresh: float = 0.196,
                occupied_thresh: float = 0.65) -> np.ndarray:
    """ROS trinary pixel values of an occupancy map.

    0 (occupied) where ``E > occupied_thresh``, 254 (free) where
    ``E < free_thresh``, 205 (unknown) elsewhere and where ``E`` is NaN.
    map_server (``negate: 0``) reads a pixel ``v`` as occupancy
    ``(255 - v) / 255``: 0 -> 1.0, 254 -> 0.004, 205 -> 0.196, which its own
    thresholds classify back the same way.

    Returns
    -------
    ndarray of uint8, same shape as ``mean``
    """
    f, o = check_ros_thresholds(free_thresh, occupied_thresh)
    mean = np.asarray(mean)
    out = np.full(mean.shape, ROS_UNKNOWN, dtype=np.uint8)
    with np.errstate(invalid="ignore"):
        out[mean > o] = ROS_OCCUPIED
        out[mean < f] = ROS_FREE
    return out


def write_ros_map(yaml_path: str, mean: np.ndarray, grid: GridSpec, free_thresh: float = 0.196,
                  occupied_thresh: float = 0.65, crs: Optional[str] = None) -> Tuple[str, str]:
    """Write a ROS ``map_server`` map: a YAML file and a binary PGM beside it.

    Parameters
    ----------
    yaml_path : str
        Destination ``.yaml``; the image is written next to it with the same
        name and ``.pgm``.
    mean : ndarray of float, shape (H, W)
        Occupancy (NaN = unknown), rows north-up as in the GeoTIFF.
    grid : GridSpec
        Gives ``resolution`` (cell size) and ``origin`` (the lower-left
        corner ``[xmin, ymin, 0]``).
    free_thresh, occupied_thresh : float
    crs : str, optional
        Recorded as a comment (map_server ignores it).

    Returns
    -------
    (yaml_path, pgm_path) : tuple of str
    """
    f, o = check_ros_thresholds(free_thresh, occupied_thresh)
    yaml_path = check_ros_output(yaml_path)
    mean = np.asarray(mean)
    if mean.shape != grid.shape:
        raise ValueError(f"map of shape {mean.shape} does not match the grid {grid.shape}")
    pgm_path = os.path.splitext(yaml_path)[0] + ".pgm"
    pixels = ros_trinary(mean, f, o)
    header = b"P5\n# Grove occupancy map\n%d %d\n255\n" % (grid.width, grid.height)
    crs_note = ""
    if crs:
        first = " ".join(str(crs).split())
        crs_note = "# CRS of origin: " + (first if len(first) < 200 else first[:200] + " ...") + "\n"
    text = (
        "# ROS map_server map written by Grove (occupancy = posterior mean, trinary)\n"
        + crs_note
        + f"image: {os.path.basename(pgm_path)}\n"
        + "mode: trinary\n"
        + f"resolution: {_yaml_float(grid.cell)}\n"
        + f"origin: [{_yaml_float(grid.xmin)}, {_yaml_float(grid.ymin)}, 0.0]\n"
        + "negate: 0\n"
        + f"occupied_thresh: {_yaml_float(o)}\n"
        + f"free_thresh: {_yaml_float(f)}\n"
    )
    with atomic_output(pgm_path, suffix=".pgm") as tmp_pgm, \
            atomic_output(yaml_path, suffix=".yaml") as tmp_yaml:
        with open(tmp_pgm, "wb") as fh:
            fh.write(header)
            fh.write(np.ascontiguousarray(pixels).tobytes())
        with open(tmp_yaml, "w", encoding="utf-8") as fh:
            fh.write(text)
    return yaml_path, pgm_path


def _yaml_float(v: float) -> str:
    s = repr(float(v))
    return s if ("." in s or "e" in s or "n" in s) else s + ".0"


# ---------------------------------------------------------------------------
# Threshold sweep (for accuracy checks of a map against a truth mask)
# ---------------------------------------------------------------------------

def occupancy_best_threshold(values: np.ndarray, truth: np.ndarray,
                             threshold: Optional[float] = None, criterion: str = "balanced") -> dict:
    """Precision and recall of ``values >= t`` against a boolean truth.

    Parameters
    ----------
    values : ndarray of float, any shape
        Map values; NaN cells are ignored (unknown).
    truth : ndarray of bool, same shape
        True where the cell is an obstacle.
    threshold : float, optional
        Evaluate this threshold instead of choosing one.
    criterion : {'balanced', 'f1'}
        How the threshold is chosen over all distinct values: ``'balanced'``
        maximises ``min(precision, recall)`` (the break-even point: the
        threshold at which "precision and recall both >= x" holds for the
        largest x); ``'f1'`` maximises F1.

    Returns
    -------
    dict with ``threshold``, ``precision``, ``recall``, ``f1``, ``cells``
    (evaluated), ``positives``.
    """
    v = np.asarray(values, dtype=np.float64).ravel()
    t = np.asarray(truth, dtype=bool).ravel()
    ok = np.isfinite(v)
    v, t = v[ok], t[ok]
    pos = int(np.count_nonzero(t))
    if v.size == 0 or pos == 0:
        raise InputError("The truth has no obstacle cells among the observed cells.")
    if criterion not in ("balanced", "f1"):
        raise InputError(f"Unknown criterion '{criterion}'; use 'balanced' or 'f1'.")
    if threshold is not None:
        pred = v >= threshold
        tp = int(np.count_nonzero(pred & t))
        fp = int(np.count_nonzero(pred & ~t))
        prec = tp / (tp + fp) if tp + fp else 1.0
        rec = tp / pos
        f1 = 2 * prec * rec / (prec + rec) if prec + rec else 0.0
        return dict(threshold=float(threshold), precision=prec, recall=rec, f1=f1,
                    cells=int(v.size), positives=pos)
    order = np.argsort(-v, kind="stable")
    vs = v[order]
    ts = t[order]
    tp = np.cumsum(ts)
    fp = np.cumsum(~ts)
    # the last index of each run of equal values: predicting >= that value
    last = np.flatnonzero(np.r_[vs[1:] != vs[:-1], True])
    tp, fp, thr = tp[last], fp[last], vs[last]
    prec = tp / (tp + fp)
    rec = tp / pos
    with np.errstate(invalid="ignore", divide="ignore"):
        f1 = np.where(prec + rec > 0, 2 * prec * rec / (prec + rec), 0.0)
    score = f1 if criterion == "f1" else np.minimum(prec, rec)
    i = int(np.argmax(score))
    return dict(threshold=float(thr[i]), precision=float(prec[i]), recall=float(rec[i]),
                f1=float(f1[i]), cells=int(v.size), positives=pos)


# ---------------------------------------------------------------------------
# The orchard-map chain (two-pass CSF -> height filter -> occupancy), in memory
# ---------------------------------------------------------------------------

#: the class and withheld bits of the LAS point formats 0-5 (raw_classification) and
#: 6-10 (classification, classification_flags), as laspy defines them
_CLASS_0, _WITHHELD_0, _WITHHELD_6 = 0b00011111, 0b10000000, 0b00000100


def _class_fields(names):
    """``(class field, class mask, flag field, withheld mask)`` of a record layout, or None."""
    if "classification" in names and "classification_flags" in names:
        return "classification", 0xFF, "classification_flags", _WITHHELD_6
    if "raw_classification" in names:
        return "raw_classification", _CLASS_0, "raw_classification", _WITHHELD_0
    return None


def read_map_points(path: str, chunk_size: int = 2_000_000, progress=None, is_cancelled=None):
    """Read only what the orchard map needs from a LAS/LAZ file, chunk by chunk.

    Returns
    -------
    xyz : ndarray of float64, shape (N, 3)
        Coordinates relative to ``origin``.
    origin : ndarray of float64, shape (3,)
        The header's minimum rounded down to whole metres.
    classification : ndarray of uint8, shape (N,)
    withheld : ndarray of bool, shape (N,)
    header : laspy.LasHeader
    """
    mon = as_monitor(progress, is_cancelled)
    header = header_of(path)
    total = int(header.point_count)
    origin = np.floor(np.asarray(header.mins, dtype=np.float64))
    if not np.all(np.isfinite(origin)):
        origin = np.zeros(3)
    xyz = np.empty((total, 3), dtype=np.float64)
    cls = np.empty(total, dtype=np.uint8)
    wh = np.zeros(total, dtype=bool)
    scales = np.asarray(header.scales, dtype=np.float64)
    offsets = np.asarray(header.offsets, dtype=np.float64)
    i = 0
    kern = kernels(total)
    fields = None
    for chunk in prefetch(_coordinate_chunks(path, chunk_size)):   # decoded while converted
        m = len(chunk)
        if i + m > total:  # header count wrong: grow
            grow = max(i + m, 2 * total)
            xyz = np.resize(xyz, (grow, 3))
            cls = np.resize(cls, grow)
            wh = np.resize(wh, grow)
            total = grow
        arr = chunk.array
        if kern is not None and fields is None:
            fields = _class_fields(arr.dtype.names)   # the same layout for every chunk
        if kern is not None and fields:      # one compiled pass over the records
            craw, cmask, fraw, wmask = fields
            kern.map_chunk(arr["X"], arr["Y"], arr["Z"], arr[craw], cmask, arr[fraw], wmask,
                           *(float(v) for v in scales), *(float(offsets[d] - origin[d]) for d in range(3)),
                           xyz[i:i + m], cls[i:i + m], wh[i:i + m])
        else:
            for d, name in enumerate(("X", "Y", "Z")):
                dst = xyz[i:i + m, d]
                np.multiply(arr[name], scales[d], out=dst, casting="unsafe")
                dst += offsets[d] - origin[d]
            cls[i:i + m] = chunk.classification
            try:
                wh[i:i + m] = chunk.withheld
            except (AttributeError, ValueError):  # pragma: no cover
                pass
        i += m
        mon.step(i / max(int(header.point_count), 1))
    if i != xyz.shape[0]:
        xyz, cls, wh = xyz[:i], cls[:i], wh[:i]
    return xyz, origin, cls, wh, header


#: the cloth simulation's building blocks used to get two cloths from one simulation
_CSF_PARTS = ("_as_points", "_bounds", "_check_memory", "_cloth_geometry", "_nearest_points",
              "_fill_heights", "_simulate", "_slope_smoothing", "_classify", "_CLOTH_START",
              "ClothSurface")


_bbox = bbox


_CHUNK = 1 << 16          # points per block of the per-point stages: cache-sized temporaries


_threads = threads


def _map_chunks(func, n: int):
    """``[func(start) for start in range(0, n, _CHUNK)]``, on up to two threads, in order."""
    return map_blocks(func, n, _CHUNK)


def _node_keys(xyz, ox, oy, res, nx, ny) -> np.ndarray:
    """The nearest cloth node of every point (flat index ``row * nx + col``), shape (N,).

    The cloth rasterisation's rule (``int(d / res + 0.5)`` along x and y,
    clipped to the grid), in blocks on two threads.
    """
    n = len(xyz)
    keys = np.empty(n, dtype=np.int32 if nx * ny < 2 ** 31 - 1 else np.int64)

    def work(s):
        e = min(s + _CHUNK, n)
        u = np.subtract(xyz[s:e, 0], ox)
        u /= res
        u += 0.5
        col = u.astype(np.intp)
        np.subtract(xyz[s:e, 1], oy, out=u)
        u /= res
        u += 0.5
        row = u.astype(np.intp)
        np.minimum(col, nx - 1, out=col)
        np.minimum(row, ny - 1, out=row)
        row *= nx
        row += col
        keys[s:e] = row

    _map_chunks(work, n)
    return keys


def _cloth_pass(xyz: np.ndarray, csf, mon, smoothed: bool = False, bounds=None):
    """Heights of the points above a simulated cloth (and above the slope-smoothed cloth).

    The same steps and numbers as :func:`classify_ground` (tested), built
    from the cloth simulation's own building blocks (``grove.core._csf``)
    with the same rasterisation.  Slope smoothing
    is a post-processing of the simulated cloth, so with ``smoothed=True``
    both cloths come from one simulation.  Should the building blocks be
    unavailable, it falls back on :func:`classify_ground` (twice when
    ``smoothed``: the same numbers, more time).

    Returns
    -------
    h_plain : ndarray of float32, shape (N,)
    h_smooth : ndarray of float32, shape (N,), or None
    plain, smooth : ClothSurface (``smooth`` None unless ``smoothed``)
    """
    from dataclasses import replace

    from . import _csf

    if not all(hasattr(_csf, name) for name in _CSF_PARTS):  # pragma: no cover - API fallback
        plain = _csf.classify_ground(xyz, replace(csf, slope_smoothing=False),
                                     progress=mon.sub(0, 0.5 if smoothed else 1.0))
        h_plain = np.asarray(plain.height, dtype=np.float32)
        if not smoothed:
            return h_plain, None, plain.cloth, None
        sm = _csf.classify_ground(xyz, replace(csf, slope_smoothing=True), progress=mon.sub(0.5, 1))
        return h_plain, np.asarray(sm.height, dtype=np.float32), plain.cloth, sm.cloth
    mon.check()
    xyz = _csf._as_points(xyz)
    mn, mx = _bbox(xyz) if bounds is None else bounds
    if not (np.all(np.isfinite(mn)) and np.all(np.isfinite(mx))) or (mx[0] == mn[0] and mx[1] == mn[1]):
        mn, mx = _csf._bounds(xyz)       # raises the cloth simulation's own message
    res = csf.cloth_resolution
    _csf._check_memory(mn, mx, res, csf.memory_budget)
    ox, oy, nx, ny = _csf._cloth_geometry(mn, mx, res)
    best = _csf._nearest_points(xyz, ox, oy, res, nx, ny, mon.sub(0.0, 0.12), bounds=(mn, mx))
    nearest = np.full(nx * ny, np.nan)
    has = best >= 0
    nearest[has] = -xyz[best[has], 2]
    del best, has
    hv, visited = _csf._fill_heights(nearest.reshape(ny, nx), nx, ny)
    del nearest
    mon.step(0.14)
    pos, movable, _n = _csf._simulate(hv, -float(mn[2]) + _csf._CLOTH_START, csf, mon.sub(0.14, 0.6))
    if not smoothed:
        _g, h = _csf._classify(xyz, pos, ox, oy, res, csf.class_threshold, mon.sub(0.6, 1.0),
                               dtype=np.float32)
        del _g
        mon.report(1.0)
        return h, None, _csf.ClothSurface(x0=ox, y0=oy, resolution=res, heights=-pos), None
    plain_pos = pos.copy()
    plain = _csf.ClothSurface(x0=ox, y0=oy, resolution=res, heights=-plain_pos)
    mon.check()
    _csf._slope_smoothing(pos, movable, hv, visited)
    del hv, visited, movable
    kern = kernels(len(xyz))
    if kern is not None and xyz.dtype == np.float64:
        # both cloths in one compiled pass: the same numbers as the patching below
        n = len(xyz)
        h_plain = np.empty(n, dtype=np.float32)
        h_smooth = np.empty(n, dtype=np.float32)
        cp = _csf._cell_coefficients(np.ascontiguousarray(plain_pos, dtype=np.float64))
        cs = _csf._cell_coefficients(np.ascontiguousarray(pos, dtype=np.float64))
        mon.check()
        kern.heights_two(xyz, *cp, *cs, float(ox), float(oy), float(res), int(nx), h_plain, h_smooth)
        smooth = _csf.ClothSurface(x0=ox, y0=oy, resolution=res, heights=-pos)
        mon.report(1.0)
        return h_plain, h_smooth, plain, smooth
    _g, h_smooth = _csf._classify(xyz, pos, ox, oy, res, csf.class_threshold, mon.sub(0.62, 0.95),
                                  dtype=np.float32)
    del _g
    # the plain cloth differs from the smoothed one only at the smoothed nodes:
    # recompute the heights of the points next to those nodes only
    h_plain = h_smooth.copy()
    changed = (plain_pos != pos).ravel()
    if changed.any():
        # a point's cloth cell has its nearest node as a corner, so the cell's corners
        # lie in the 3 x 3 nodes around that node: points whose nearest node is next
        # to a changed node (a superset of those next to the changed corners)
        c2 = changed.reshape(ny, nx)
        near = c2.copy()
        near[1:] |= c2[:-1]
        near[:-1] |= c2[1:]
        rows = near.copy()
        near[:, 1:] |= rows[:, :-1]
        near[:, :-1] |= rows[:, 1:]
        del rows
        sel = np.flatnonzero(near.ravel()[_node_keys(xyz, ox, oy, res, nx, ny)])
        if sel.size:
            _g, h = _csf._classify(xyz[sel], plain_pos, ox, oy, res, csf.class_threshold, mon.sub(0.95, 1.0))
            h_plain[sel] = h
            del _g, h
    smooth = _csf.ClothSurface(x0=ox, y0=oy, resolution=res, heights=-pos)
    mon.report(1.0)
    return h_plain, h_smooth, plain, smooth


def gross_low_outliers(xyz: np.ndarray, depth: float = 5.0, cell: float = 10.0,
                       quantile: float = 5.0, sample: int = 500_000, bounds=None) -> np.ndarray:
    """Points far below their neighbourhood: gross low outliers that would snag a cloth.

    A cloth simulation starts from the lowest point of the cloud; a few
    points tens of metres below the terrain (reconstruction or multipath
    errors, common in photogrammetry and in the ISPRS samples) pin the
    cloth down around them.  A point is a gross low outlier when it lies
    more than ``depth`` below the ``quantile``-th percentile of ``z`` in its
    ``cell`` x ``cell`` column.  The percentiles come from a regular
    subsample of at most ``sample`` points (cells with fewer than 20
    sampled points are not judged), so the cost is one pass over the cloud.

    Parameters
    ----------
    xyz : ndarray of float64, shape (N, 3)
    depth, cell : float
        Metres (CRS units).
    quantile : float
        Percentile (0-100) of the local reference height.
    sample : int
    bounds : (mn, mx), optional
        The points' bounding box (arrays of 3), when already known.

    Returns
    -------
    ndarray of bool, shape (N,)
    """
    n = xyz.shape[0]
    if n == 0 or not depth or depth <= 0:
        return np.zeros(n, dtype=bool)
    mn, mx = (xyz.min(axis=0), xyz.max(axis=0)) if bounds is None else bounds
    x0, y0 = mn[0], mn[1]
    ncol = int((mx[0] - x0) // cell) + 1
    nrow = int((mx[1] - y0) // cell) + 1
    stride = max(1, n // int(sample))
    sub = xyz[::stride]
    ks = ((sub[:, 1] - y0) // cell).astype(np.int64) * ncol + ((sub[:, 0] - x0) // cell).astype(np.int64)
    zs = sub[:, 2]
    order = np.lexsort((zs, ks))
    ks, zs = ks[order], zs[order]
    starts = np.flatnonzero(np.r_[True, ks[1:] != ks[:-1]])
    counts = np.diff(np.r_[starts, ks.size])
    ref_at = starts + np.floor(quantile / 100.0 * (counts - 1)).astype(np.int64)
    ok = counts >= 20
    if not ok.any():
        return np.zeros(n, dtype=bool)
    ref = np.full(nrow * ncol, -np.inf)
    ref[ks[starts][ok]] = zs[ref_at[ok]] - depth
    # only points below the highest local limit can be outliers: test those alone
    cand = np.flatnonzero(xyz[:, 2] < ref.max())
    low = np.zeros(n, dtype=bool)
    if cand.size:
        c = xyz[cand]
        key = ((c[:, 1] - y0) // cell).astype(np.int64) * ncol + ((c[:, 0] - x0) // cell).astype(np.int64)
        low[cand] = c[:, 2] < ref[key]
    return low


def _cell_indices(counter: OccupancyCounter, pts: np.ndarray, origin: np.ndarray):
    """Flat cell index (int32 when the grid allows) and inside mask of every point, two threads."""
    n = pts.shape[0]
    g = counter.grid
    dtype = np.int32 if g.width * g.height < 2 ** 31 - 1 else np.int64
    flat = np.empty(n, dtype=dtype)
    inside = np.empty(n, dtype=bool)
    kern = kernels(n)
    if kern is not None and pts.dtype == np.float64:
        kern.cell_indices(pts, float(origin[0]), float(origin[1]), float(g.xmin), float(g.ymax),
                          float(g.cell), int(g.width), int(g.height), flat, inside)
        return flat, inside

    def cells(s):
        e = min(s + _CHUNK, n)
        f, ins = counter.cell_index(pts[s:e, 0] + origin[0], pts[s:e, 1] + origin[1])
        flat[s:e] = f
        inside[s:e] = ins

    _map_chunks(cells, n)
    return flat, inside


def _under_obstacles(flat: np.ndarray, z: np.ndarray, off: np.ndarray, cells: int,
                     gap: float) -> np.ndarray:
    """Ground points lying ``gap`` or more below an off-ground point of their own cell.

    Such a point is at the foot of a bush wall or under a canopy: the column
    of the cell holds an obstacle at least ``gap`` high above it, so the
    point is no evidence that a robot can drive through the cell.

    The per-cell maximum of ``z`` over the off-ground points is found by
    repeated scatter assignment (``top[cell] = z`` keeps one of the writers;
    the points still above it write again), which is much faster than
    ``np.maximum.at`` on numpy < 1.25 and needs no sort.

    Returns
    -------
    ndarray of bool, shape (N,): True for the ground points to count as off-ground.
    """
    kern = kernels(flat.size)
    if kern is not None:
        out = np.empty(flat.size, dtype=bool)
        kern.under_obstacles(flat, z, np.asarray(off, dtype=bool), int(cells), float(gap), out)
        return out
    oi = np.flatnonzero(off)
    top = np.full(cells, -np.inf, dtype=np.float32)
    oc = flat[oi]
    zo = z[oi].astype(np.float32)
    del oi
    while oc.size:
        top[oc] = zo
        bad = zo > top[oc]
        oc = oc[bad]
        zo = zo[bad]
    del oc, zo
    n = flat.size
    out = np.empty(n, dtype=bool)
    g = np.float32(gap)

    def work(s):
        e = min(s + _CHUNK, n)
        lim = top[flat[s:e]]
        lim -= g
        o = np.less_equal(z[s:e], lim, out=out[s:e])
        o &= ~off[s:e]

    _map_chunks(work, n)
    return out


def _compact_rows(a: np.ndarray, mask: np.ndarray, block: int = 1 << 20) -> np.ndarray:
    """``a[mask]`` written into the first rows of ``a`` itself (no full copy); returns that view.

    Rows are moved block by block in increasing order; the source row of the
    j-th kept row is at index >= j, so no row is overwritten before it is read.
    """
    kern = kernels(a.shape[0])
    if kern is not None and a.ndim == 2 and a.shape[1] == 3:
        return a[:kern.compact_rows(a, np.asarray(mask, dtype=bool))]
    idx = np.flatnonzero(mask)
    for s in range(0, idx.size, block):
        part = idx[s:s + block]
        a[s:s + part.size] = a[part]
    return a[:idx.size]


def _coordinate_chunks(path: str, chunk_size: int):
    """Chunks of a LAS/LAZ file, decompressing only x, y, z, class and flags when possible.

    LAZ files of point formats 6-10 are compressed in layers, and laspy can
    skip the layers it is not asked for (colours, GPS time, intensity, ...),
    which makes reading much faster.  Other files are read as usual.
    """
    from ._lasio import _is_compressed, _laspy, _require_laz_backend, check_input_path

    laspy = _laspy()
    sel_type = getattr(laspy, "DecompressionSelection", None)
    path = check_input_path(path)
    compressed = path.lower().endswith(".laz") or _is_compressed(path)
    if sel_type is None or not compressed:
        yield from open_chunks(path, chunk_size)
        return
    sel = sel_type.XY_RETURNS_CHANNEL | sel_type.Z | sel_type.CLASSIFICATION | sel_type.FLAGS
    try:
        with laspy.open(path, laz_backend=_require_laz_backend(laspy, path),
                        decompression_selection=sel) as reader:
            yield from _decoded_chunks(laspy, reader, int(chunk_size))
    except InputError:
        raise
    except TypeError:  # pragma: no cover - an older laspy without the keyword
        yield from open_chunks(path, chunk_size)
    except Exception as exc:
        raise InputError(
            f"The point cloud '{path}' could not be read: {exc}. The file may be damaged.") from exc


#: decode buffers in turn: the one being decoded, one waiting in the prefetch
#: queue and the one the caller works on
_RING = 3


def _decoded_chunks(laspy, reader, chunk_size: int):
    """``reader.chunk_iterator(chunk_size)``, decoding into a few reused buffers.

    laspy allocates a new record per chunk, and the first write into new
    memory is expensive on virtual machines; lazrs's decompressor can fill
    an existing buffer instead.  Each chunk stays valid until ``_RING - 1``
    further chunks have been taken (the prefetch queue of
    :func:`read_map_points` holds one).  Falls back on laspy's iterator when
    its decompressor is not reachable.
    """
    dec = getattr(getattr(reader, "point_source", None), "decompressor", None)
    if dec is None or not hasattr(dec, "decompress_many"):  # pragma: no cover - other laspy
        yield from reader.chunk_iterator(chunk_size)
        return
    fmt = reader.header.point_format
    dt = fmt.dtype()
    total = int(reader.header.point_count)
    size = dt.itemsize
    ring = [np.empty(min(chunk_size, max(total, 1)) * size, np.uint8)
            for _ in range(min(_RING, -(-total // chunk_size)))]
    done = 0
    j = 0
    while done < total:
        m = min(chunk_size, total - done)
        buf = ring[j % len(ring)][:m * size]
        dec.decompress_many(buf)
        yield laspy.PackedPointRecord(buf.view(dt), fmt)
        done += m
        j += 1


@dataclass(frozen=True)
class OrchardMapParams:
    """Parameters of the orchard-map chain (defaults from the method).

    Attributes
    ----------
    coarse_scene : int
        Scene of the coarse cloth: 0 steep slope, 1 relief, 2 flat
        (rigidness 1, 2, 3).  The method uses relief.
    coarse_resolution : float
        Cloth resolution of the coarse pass, m (2.0).
    below_tolerance : float
        Points more than this below the coarse cloth are dropped, m (0.2).
    max_height : float
        Points higher than this above the coarse cloth are dropped, m (6.0,
        the ground robot's height).
    fine_resolution : float
        Cloth resolution of the fine pass, m (0.5).
    fine_threshold : float
        Class threshold of the fine pass, m (0.2).
    fine_scene : int or None
        Scene of the fine cloth; ``None`` uses ``coarse_scene``.
    cell_size : float
        Map cell size, m (0.05).
    prior : str
        ``'data'``, ``'uniform'`` or ``'manual'``.
    alpha, beta : float or None
        For the manual prior.
    iterations, time_step : int, float
        Cloth simulation settings of both passes.
    ignore_classes : tuple of int
        Points already of these classes (noise 7, 18) are left out.
    refine : bool
        Grove's refinement (default True).  The fine cloth is slope-smoothed
        (CSF's post-processing), so that it settles on raised flat surfaces
        such as patches of tall grass instead of bridging under them, which
        would make the grass an obstacle.  Smoothing can also lift the cloth
        onto gently rounded low bushes, so the cloth *before* smoothing (the
        same simulation) keeps a vote: a point is off-ground when it lies
        ``fine_threshold`` or more above the smoothed cloth **or**
        ``vote_threshold`` or more above the plain one.  ``False`` is the
        paper's rule: off-ground when ``|h_fine| >= fine_threshold`` with the
        plain fine cloth (what the graphical model computes).
    vote_threshold : float
        Height above the plain fine cloth from which a point is an obstacle
        whatever the smoothing did, m (0.5, CSF's default class threshold).
    column_gap : float
        With ``refine``: a ground point lying this much or more below an
        off-ground point of its own map cell counts as off-ground, m (0.5;
        0 disables).  It stands at the foot of a bush wall or under a
        canopy, so it is no evidence that a robot can drive through the
        cell (see :func:`_under_obstacles`).
    outlier_depth : float
        Points more than this below their 10 m neighbourhood (see
        :func:`gross_low_outliers`) are removed before the cloths are
        simulated, m (5.0; 0 disables).  They count as removed below.
    """

    coarse_scene: int = 1
    coarse_resolution: float = 2.0
    below_tolerance: float = 0.2
    max_height: float = 6.0
    fine_resolution: float = 0.5
    fine_threshold: float = 0.2
    fine_scene: Optional[int] = None
    cell_size: float = 0.05
    prior: str = PRIOR_DATA
    alpha: Optional[float] = None
    beta: Optional[float] = None
    iterations: int = 500
    time_step: float = 0.65
    ignore_classes: Tuple[int, ...] = (7, 18)
    refine: bool = True
    vote_threshold: float = 0.5
    outlier_depth: float = 5.0
    column_gap: float = 0.5

    def in_units(self, metres_per_unit: float) -> "OrchardMapParams":
        """The same parameters with every length converted from metres to CRS units."""
        f = 1.0 / float(metres_per_unit)
        if f == 1.0:
            return self
        from dataclasses import replace
        return replace(self, coarse_resolution=self.coarse_resolution * f,
                       below_tolerance=self.below_tolerance * f, max_height=self.max_height * f,
                       fine_resolution=self.fine_resolution * f,
                       fine_threshold=self.fine_threshold * f, cell_size=self.cell_size * f,
                       vote_threshold=self.vote_threshold * f, outlier_depth=self.outlier_depth * f,
                       column_gap=self.column_gap * f)

    def check(self) -> None:
        """Raise :class:`InputError` for unusable values (before any work)."""
        for name in ("coarse_resolution", "fine_resolution"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise InputError(f"The {name.replace('_', ' ')} must be greater than 0 m (got {v}).")
        if not (math.isfinite(self.below_tolerance) and self.below_tolerance >= 0):
            raise InputError(
                f"The tolerance below the cloth must be 0 m or more (got {self.below_tolerance}).")
        if not (math.isfinite(self.max_height) and self.max_height > -self.below_tolerance):
            raise InputError(
                f"The maximum height ({self.max_height} m) must be above the lower bound "
                f"({-self.below_tolerance} m).")
        if not (math.isfinite(self.vote_threshold) and self.vote_threshold > 0):
            raise InputError(f"The vote threshold must be greater than 0 m (got {self.vote_threshold}).")
        if not (math.isfinite(self.column_gap) and self.column_gap >= 0):
            raise InputError(f"The column gap must be 0 m or more (got {self.column_gap}).")
        if not (math.isfinite(self.fine_threshold) and self.fine_threshold > 0):
            raise InputError(f"The fine class threshold must be greater than 0 m (got {self.fine_threshold}).")
        if not (math.isfinite(self.cell_size) and self.cell_size > 0):
            raise InputError(
                f"The cell size must be greater than 0 m (got {self.cell_size}). The method uses 0.05 m.")
        if self.prior not in _PRIOR_KINDS:
            raise InputError(f"Unknown prior '{self.prior}'.")
        if self.prior == PRIOR_MANUAL:
            _check_alpha_beta(self.alpha, self.beta)


@dataclass(frozen=True)
class OrchardMapResult:
    """What :func:`orchard_map` returns.

    Attributes
    ----------
    map : OccupancyMap
    kept : ndarray of bool, shape (N,)
        Points inside the height bounds of the coarse pass (including
        ignored points inside them, which are not counted in the map).
    ground : ndarray of bool, shape (N,)
        Ground points of the fine pass (False for points not kept or ignored).
    counted : ndarray of bool, shape (N,)
        Points counted in the map (kept and not ignored).
    height : ndarray of float32, shape (N,) or (0,)
        Signed height above the fine cloth for kept points, above the
        coarse cloth for the others (empty unless ``keep_heights``).  With
        the two-cloth rule the classification also uses the coarse heights,
        so it is not always ``|height| < fine_threshold``.
    below, above : int
        Points (not ignored) dropped below / above the height bounds; the
        gross low outliers count as below.
    timings : dict
        Seconds per step.
    """

    map: OccupancyMap
    kept: np.ndarray
    ground: np.ndarray
    counted: np.ndarray
    height: np.ndarray
    below: int
    above: int
    timings: dict = field(default_factory=dict)


def orchard_map(xyz: np.ndarray, origin: Sequence[float], params: OrchardMapParams = OrchardMapParams(),
                ignore: Optional[np.ndarray] = None, crs: Optional[str] = None,
                keep_heights: bool = False, budget: int = DEFAULT_GRID_BUDGET,
                consume: bool = False, progress=None, is_cancelled=None) -> OrchardMapResult:
    """The orchard-map recipe on a cloud held in memory.

    1. coarse cloth simulation (``coarse_scene``, ``coarse_resolution``)
       giving each point its signed height above the coarse cloth;
    2. drop points lower than ``-below_tolerance`` or higher than
       ``max_height``;
    3. fine cloth simulation of the kept points (``fine_resolution``,
       ``fine_threshold``): ground / off-ground, by the paper's rule or by
       Grove's two-cloth rule (``params.refine``, see
       :class:`OrchardMapParams`);
    4. counts per ``cell_size`` cell and the Beta posterior mean (see the
       module docs for the prior).

    The intermediate clouds stay in memory (index arrays), nothing is
    written: this is what grove:csfground -> grove:heightfilter ->
    grove:csfground -> grove:occupancygrid compute, without writing and
    reading the cloud three times.

    Parameters
    ----------
    xyz : ndarray of float64, shape (N, 3)
        Coordinates relative to ``origin`` (see :func:`read_map_points`).
    origin : sequence of 3 floats
        Added to ``xyz`` to get absolute coordinates (the grid is snapped in
        absolute coordinates so that maps align across tiles).
    params : OrchardMapParams
    ignore : ndarray of bool, shape (N,), optional
        Points left out of the simulations and the map (noise, withheld),
        as grove:csfground and grove:occupancygrid do.
    crs : str, optional
    keep_heights : bool
        Compute :attr:`OrchardMapResult.height` (needed to write the cloud).
    budget : int
        Memory budget of one grid band, bytes.
    consume : bool
        Allow overwriting ``xyz`` (the kept points are compacted in place
        instead of copied, which saves one copy of the cloud: 2.4 GB at 100
        million points).  The caller must not use ``xyz`` afterwards.
    progress, is_cancelled : callable, optional

    Returns
    -------
    OrchardMapResult
    """
    import time

    from ._csf import CSF

    params.check()
    mon = as_monitor(progress, is_cancelled)
    xyz = np.asarray(xyz, dtype=np.float64)
    origin = np.asarray(origin, dtype=np.float64)
    n_all = xyz.shape[0]
    if n_all == 0:
        raise InputError("The point cloud has no points. Choose a cloud with points.")
    ignore = np.zeros(n_all, dtype=bool) if ignore is None else np.asarray(ignore, dtype=bool)
    box_all = _bbox(xyz)
    gross = 0
    if params.outlier_depth and params.outlier_depth > 0:
        low = gross_low_outliers(xyz, params.outlier_depth, bounds=box_all)
        low &= ~ignore
        gross = int(np.count_nonzero(low))
        if gross:
            ignore = ignore | low
        del low
    any_ignored = bool(ignore.any())
    idx_use = np.flatnonzero(~ignore) if any_ignored else None
    pts = xyz[idx_use] if any_ignored else xyz
    if pts.shape[0] < 3:
        raise InputError(
            f"Only {pts.shape[0]} point(s) are left once noise (7, 18) and withheld points are "
            "left out; the cloth simulation needs more. Choose a larger cloud or reset its "
            "classification.")
    timings = {}
    fine_scene = params.coarse_scene if params.fine_scene is None else params.fine_scene
    # an extent check before the heavy work (the grid is built from the kept points)
    lo, hi = _bbox(pts) if any_ignored else box_all
    occupancy_grid_spec(lo[0] + origin[0], lo[1] + origin[1], hi[0] + origin[0], hi[1] + origin[1],
                        params.cell_size, budget)

    # 1. coarse pass
    t0 = time.perf_counter()
    coarse = CSF.from_scene(params.coarse_scene, cloth_resolution=params.coarse_resolution,
                            class_threshold=0.5, iterations=params.iterations,
                            time_step=params.time_step)
    h_coarse, _none, coarse_cloth, _none = _cloth_pass(pts, coarse, mon.sub(0.0, 0.42), bounds=(lo, hi))
    timings["coarse"] = time.perf_counter() - t0

    # 2. height filter
    hf = height_filter(h_coarse, -params.below_tolerance, params.max_height)
    keep_use = hf.keep
    below = int(np.count_nonzero(hf.below)) + gross
    above = int(np.count_nonzero(hf.above))
    del hf
    n_keep = int(np.count_nonzero(keep_use))
    if n_keep < 3:
        raise InputError(
            f"Only {n_keep} point(s) lie between {-params.below_tolerance:g} m and "
            f"{params.max_height:g} m above the coarse cloth: everything was filtered out. "
            "Check the height bounds and the coarse cloth resolution.")
    mon.check()

    # 3. fine pass
    t0 = time.perf_counter()
    if consume or any_ignored:        # pts is ours to overwrite
        kept_pts = _compact_rows(pts, keep_use)
    else:
        kern = kernels(pts.shape[0])
        kept_pts = kern.take_rows(pts, keep_use, 2 * _threads()) if kern is not None else pts[keep_use]
    del pts
    if not keep_heights:
        del h_coarse
    kb = _bbox(kept_pts)
    grid = occupancy_grid_spec(float(kb[0][0] + origin[0]), float(kb[0][1] + origin[1]),
                               float(kb[1][0] + origin[0]), float(kb[1][1] + origin[1]),
                               params.cell_size, budget)
    counter = OccupancyCounter(grid)
    fine = CSF.from_scene(fine_scene, cloth_resolution=params.fine_resolution,
                          class_threshold=params.fine_threshold, iterations=params.iterations,
                          time_step=params.time_step)
    t = np.float32(params.fine_threshold)
    # the map cells of the kept points do not depend on the fine cloth: they are
    # computed on a second thread meanwhile (the cloth simulation itself runs on one)
    from concurrent.futures import ThreadPoolExecutor

    pool = ThreadPoolExecutor(max_workers=1)
    cells_job = pool.submit(_cell_indices, counter, kept_pts, origin)
    try:
        if params.refine:
            h_plain, h_fine, _plain_cloth, fine_cloth = _cloth_pass(kept_pts, fine, mon.sub(0.42, 0.92),
                                                                    smoothed=True, bounds=kb)
            off = h_fine >= t
            off |= h_plain >= np.float32(params.vote_threshold)
            del h_plain, _plain_cloth
            ground_kept = ~off
            del off
        else:
            h_fine, _none, fine_cloth, _none = _cloth_pass(kept_pts, fine, mon.sub(0.42, 0.92), bounds=kb)
            ground_kept = np.abs(h_fine) < t
    finally:
        pool.shutdown(wait=True)
    flat, inside = cells_job.result()
    del pool, cells_job
    if not keep_heights:
        h_fine = fine_cloth = None
    timings["fine"] = time.perf_counter() - t0
    if not ground_kept.any():
        raise InputError(
            "The fine cloth simulation found no ground points, so ground and obstacles cannot be "
            "told apart. Check that the cloud shows the ground between the rows.")

    # 4. counts and the posterior
    t0 = time.perf_counter()
    if params.refine and params.column_gap > 0:
        under = _under_obstacles(flat, kept_pts[:, 2], ~ground_kept, grid.width * grid.height,
                                 params.column_gap)
        ground_kept &= ~under
        del under
    counter.add_cells(flat, inside, ~ground_kept)
    del flat, inside
    mon.report(1.0)
    del kept_pts
    omap = _finish_map(counter, params.prior, params.alpha, params.beta, crs)
    timings["grid"] = time.perf_counter() - t0

    # per-point masks over the whole cloud
    if any_ignored:
        counted = np.zeros(n_all, dtype=bool)
        counted[idx_use[keep_use]] = True
    else:
        counted = keep_use
    ground = np.zeros(n_all, dtype=bool)
    ground[counted] = ground_kept
    kept = counted
    height = np.empty(0, dtype=np.float32)
    if keep_heights:
        height = np.empty(n_all, dtype=np.float32)
        if any_ignored:
            height[idx_use] = h_coarse
            ign = np.flatnonzero(ignore)
            hi_ign = xyz[ign, 2] - coarse_cloth.height_at(xyz[ign, 0], xyz[ign, 1])
            in_bounds = (hi_ign >= -params.below_tolerance) & (hi_ign <= params.max_height)
            height[ign] = hi_ign
            kept = counted.copy()
            kept[ign[in_bounds]] = True
            ign = ign[in_bounds]
            height[ign] = xyz[ign, 2] - fine_cloth.height_at(xyz[ign, 0], xyz[ign, 1])
        else:
            height[:] = h_coarse
        height[counted] = h_fine
    mon.report(1.0)
    return OrchardMapResult(omap, kept, ground, counted, height, below, above, timings)
