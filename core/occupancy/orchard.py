"""The orchard-map chain: two cloth simulations, the height band and the Beta posterior.

"Deriving precise orchard maps for unmanned ground vehicles from UAV images"
maps a UAV cloud for ground robots in four steps, which :func:`orchard_map`
runs on a cloud held in memory (the intermediate clouds are index arrays):

1. a coarse cloth simulation (CSF, scene relief, 2 m cloth) gives every
   point its height above the ground;
2. points more than 0.2 m below or 6 m above the coarse cloth are dropped;
3. a fine cloth simulation (0.5 m cloth, 0.2 m threshold) of the kept
   points separates ground from off-ground points;
4. per 5 cm cell, ``n`` points of which ``k`` are off-ground give the
   occupancy ``E = (alpha + k) / (alpha + beta + n)`` under the
   data-driven Beta prior (:mod:`grove.core.occupancy.posterior`).

Both cloths come from the staged cloth simulation of
:mod:`grove.core.ground.csf` (simulate, optionally slope-smooth, heights of
points); the refinement's two cloths come from one simulation, which by
default runs over the kept points' heights above the step-1 ground instead
of their elevations (``OrchardMapParams.flatten``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Optional, Sequence, Tuple

import numpy as np

from .._compiled.blocks import bbox, map_blocks, threads
from .._compiled.jit import kernels
from ..classes import GROUND, OFF_GROUND, noise_mask
from ..errors import InputError
from ..ground import csf as _csf
from ..ground.adaptive import AdaptiveGround, classify_ground_adaptive
from ..ground.cloud import _unit
from ..ground.heights import gross_low_outliers, ground_plane, height_filter
from ..io.crs import crs_of_header
from ..io.crs import units as crs_units
from ..io.las import HEIGHT_DIMENSION, PointCloud, read_cloud, read_points
from ..io.raster import DEFAULT_GRID_BUDGET
from ..progress import as_monitor
from .grid import OccupancyCounter, OccupancyMap, _finish_map, occupancy_grid_spec
from .posterior import _PRIOR_KINDS, PRIOR_DATA, PRIOR_MANUAL, _check_alpha_beta, _check_strength

#: the ground under the height band: the paper's coarse cloth, or the adaptive filter
GROUND_CSF = "csf"
GROUND_ADAPTIVE = "adaptive"
GROUND_METHODS = (GROUND_CSF, GROUND_ADAPTIVE)

__all__ = ["GROUND_CSF", "GROUND_ADAPTIVE", "GROUND_METHODS", "OrchardMapParams", "OrchardMapResult", "orchard_map", "orchard_cloud", "orchard_map_file"]


_CHUNK = 1 << 16          # points per block of the per-point stages: cache-sized temporaries


def _map_chunks(func, n: int):
    """``[func(start) for start in range(0, n, _CHUNK)]``, on up to two threads, in order."""
    return map_blocks(func, n, _CHUNK)


def _cloth_pass(xyz: np.ndarray, csf, mon, smoothed: bool = False, bounds=None, lattice=None):
    """Heights of the points above a simulated cloth (and above its slope-smoothed copy).

    One :func:`~grove.core.ground.csf.simulate_cloth`; with ``smoothed`` the
    plain and the smoothed cloth of that one simulation.

    Returns
    -------
    h_plain : ndarray of float32, shape (N,)
    h_smooth : ndarray of float32, shape (N,), or None
    plain, smooth : ClothSurface (``smooth`` None unless ``smoothed``)
    """
    cloth = _csf.simulate_cloth(xyz, csf, mon.sub(0.0, 0.6), bounds=bounds, lattice=lattice)
    if not smoothed:
        _g, h = _csf.cloth_heights(xyz, cloth, csf.class_threshold, mon.sub(0.6, 1.0),
                                   dtype=np.float32)
        mon.report(1.0)
        return h, None, cloth.surface(), None
    mon.check()
    smooth = _csf.smooth_cloth(cloth)
    h_plain, h_smooth = _csf.cloth_height_pair(xyz, cloth, smooth, mon.sub(0.62, 1.0))
    mon.report(1.0)
    return h_plain, h_smooth, cloth.surface(), smooth.surface()


#: ``OrchardMapParams.min_obstacle_height`` with the refinement (m)
_MIN_OBSTACLE_HEIGHT = 0.55

#: planes tilted less than this (rise over run, 2 %) are not removed: the cloths
#: follow such slopes, and nearly flat sites give exactly the method's cloths
_DETREND_MIN_SLOPE = 0.02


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

    The per-cell maximum of ``z`` over the off-ground points is
    :func:`_cell_tops` (repeated scatter assignment, no sort).

    Returns
    -------
    ndarray of bool, shape (N,): True for the ground points to count as off-ground.
    """
    kern = kernels(flat.size)
    if kern is not None:
        out = np.empty(flat.size, dtype=bool)
        kern.under_obstacles(flat, z, np.asarray(off, dtype=bool), int(cells), float(gap), out)
        return out
    top = _cell_tops(flat, off, z, cells)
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


def _cell_tops(flat: np.ndarray, inside: np.ndarray, values: np.ndarray, cells: int) -> np.ndarray:
    """Highest of ``values`` per flat cell index over the inside points (``-inf`` where none), float32.

    Repeated scatter assignment: ``top[cell] = v`` keeps one writer per cell and the
    points still above it write again (much faster than ``np.maximum.at`` on numpy < 1.25).
    NaN values are left out, as the compiled kernels' ``v > top`` leaves them.

    Parameters
    ----------
    flat : ndarray of int, shape (N,)
        Flat cell index of every point.
    inside : ndarray of bool, shape (N,)
        The points to take (in the grid, or a selection such as the off-ground ones).
    values : ndarray of float, shape (N,)
    cells : int

    Returns
    -------
    ndarray of float32, shape (cells,)
    """
    top = np.full(cells, -np.inf, dtype=np.float32)
    take = np.asarray(inside, dtype=bool)
    sel = None if take.all() else np.flatnonzero(take)
    idx = np.asarray(flat if sel is None else flat[sel])
    v = np.asarray(values if sel is None else values[sel], dtype=np.float32)
    number = ~np.isnan(v)
    if not number.all():
        idx, v = idx[number], v[number]
    while idx.size:
        top[idx] = v
        higher = v > top[idx]
        idx = idx[higher]
        v = v[higher]
    return top


def _obstacle_sides(flat: np.ndarray, inside: np.ndarray, height: np.ndarray,
                    above_cloth: np.ndarray, ground: np.ndarray, grid, step: float,
                    lift: float, climb: float) -> np.ndarray:
    """Ground points on the sloping side of an obstacle that the smoothed cloth climbed onto.

    The slope-smoothed fine cloth settles on patches of tall grass, which is
    what it is for; it also climbs the rounded sides of low bushes standing in
    such grass, so a ring of cells around each bush reads driveable.  Those
    cells are recognised from their neighbours:

    * an *obstacle cell* has at least half of its points off-ground;
    * a cell that is not one, beside (8-neighbours) an obstacle cell whose
      highest point stands ``step`` or more above its own highest point, is
      on that obstacle's side;
    * its points count as off-ground where they stand ``lift`` or more above
      the ground under the height band **and** the smoothed cloth there lies
      ``climb`` or more above that ground (the cloth has climbed onto
      something).  On bare ground beside a bush, and beside tall bushes the
      cloth does not climb, nothing changes.

    Parameters
    ----------
    flat, inside : ndarray, shape (N,)
        Map cell of every point and whether it lies in the grid.
    height : ndarray of float32, shape (N,)
        Height above the ground under the height band (the coarse pass).
    above_cloth : ndarray of float32, shape (N,)
        Height above the smoothed fine cloth.
    ground : ndarray of bool, shape (N,)
        Ground points so far (the others are off-ground).
    grid : GridSpec
    step, lift, climb : float
        Metres.

    Returns
    -------
    ndarray of bool, shape (N,): the ground points to count as off-ground.
    """
    from scipy import ndimage

    cells = grid.width * grid.height
    kern = kernels(flat.size)
    if kern is not None:
        inside = np.asarray(inside, dtype=bool)
        ground = np.asarray(ground, dtype=bool)
        n = np.zeros(cells, dtype=np.uint32)
        k = np.zeros(cells, dtype=np.uint32)
        top = np.full(cells, -np.inf, dtype=np.float32)
        kern.cell_counts_tops(flat, inside, ground, height, n, k, top, threads())
        side = np.empty(cells, dtype=bool)
        kern.side_cells(n, k, top, int(grid.width), int(grid.height), float(step), side)
        del n, k, top
        out = np.empty(flat.size, dtype=bool)
        kern.side_points(flat, inside, ground, height, above_cloth, side, float(lift), float(climb), out)
        return out
    counter = OccupancyCounter(grid)
    counter.add_cells(flat, inside, ~ground)
    n, k = counter._n, counter._k
    core = k >= n - k
    core &= n > 0
    del counter, n, k
    top = _cell_tops(flat, inside, height, cells)
    beside = ndimage.maximum_filter(np.where(core, top, np.float32(-np.inf)).reshape(grid.shape),
                                    size=3, mode="constant", cval=-np.inf).ravel()
    with np.errstate(invalid="ignore"):          # -inf - -inf where no cell holds points
        beside -= top
        side = beside >= np.float32(step)
    side &= ~core
    del beside, top, core
    out = np.empty(flat.size, dtype=bool)

    def work(s):
        e = min(s + _CHUNK, flat.size)
        o = np.take(side, flat[s:e], out=out[s:e])
        o &= inside[s:e]
        o &= ground[s:e]
        h = height[s:e]
        o &= h >= np.float32(lift)
        o &= (h - above_cloth[s:e]) >= np.float32(climb)

    _map_chunks(work, flat.size)
    return out


def _low_vegetation(flat: np.ndarray, inside: np.ndarray, height: np.ndarray, grid,
                    min_height: float, radius: float) -> np.ndarray:
    """Points whose map cell has no point ``min_height`` high within ``radius`` (low vegetation).

    Parameters
    ----------
    flat : ndarray of int, shape (N,)
        Flat cell index of every kept point.
    inside : ndarray of bool, shape (N,)
        Points inside the grid.
    height : ndarray of float32, shape (N,)
        Heights above the band's ground (m).
    grid : GridSpec
        The map's grid (``radius`` is rounded to whole cells).
    min_height, radius : float
        m.

    Returns
    -------
    ndarray of bool, shape (N,)
        True for the inside points of cells whose highest point within
        ``radius`` (a square of ``2 round(radius / cell) + 1`` cells) lies
        under ``min_height``: they are ground whatever the cloths said.
    """
    from scipy import ndimage

    n = flat.size
    cells = grid.width * grid.height
    kern = kernels(n)
    if kern is not None:
        tall = np.zeros(cells, dtype=np.uint8)
        kern.tall_cells(flat, np.asarray(inside, dtype=bool), height, float(min_height), tall)
    else:
        top = _cell_tops(flat, inside, height, cells)
        tall = (top >= np.float32(min_height)).view(np.uint8)
        del top
    tall = tall.reshape(grid.height, grid.width)
    k = 2 * int(round(radius / float(grid.cell))) + 1
    if k > 1:
        tall = ndimage.maximum_filter(tall, size=k, mode="constant", cval=0)
    low = tall.ravel() == 0
    del tall
    if kern is not None:
        out = np.empty(n, dtype=bool)
        kern.low_points(flat, np.asarray(inside, dtype=bool), low, out)
        return out
    out = np.zeros(n, dtype=bool)

    def work(s):          # an outside point's index is never read (the kernels' contract too)
        e = min(s + _CHUNK, n)
        ins = inside[s:e]
        o = out[s:e]
        o[ins] = low[flat[s:e][ins]]

    _map_chunks(work, n)
    return out


def _remove_plane(pts: np.ndarray, a: float, b: float) -> None:
    """``pts[:, 2] -= a x + b y`` in place, in blocks (no full-size temporaries)."""
    n = pts.shape[0]

    def work(s):
        e = min(s + _CHUNK, n)
        t = pts[s:e, 0] * a
        t += pts[s:e, 1] * b
        pts[s:e, 2] -= t

    _map_chunks(work, n)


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
        plain fine cloth, and by default also the paper's cloths and prior
        (``detrend`` and ``neighbourhood`` follow ``refine``); with
        ``ground_method='csf'`` it is what the graphical model computes.
    vote_threshold : float
        Height above the plain fine cloth from which a point is an obstacle
        whatever the smoothing did, m (0.5, CSF's default class threshold).
    column_gap : float
        With ``refine``: a ground point lying this much or more below an
        off-ground point of its own map cell counts as off-ground, m (0.2,
        the fine class threshold; 0 disables).  It stands at the foot of a bush wall or under a
        canopy, so it is no evidence that a robot can drive through the
        cell (see :func:`_under_obstacles`).
    side_step : float
        With ``refine``: the side rule (see :func:`_obstacle_sides`; 0
        disables), m (0.1).  A cell beside an obstacle cell whose highest
        point stands ``side_step`` or more above its own, where the smoothed
        cloth lies ``side_climb`` or more above the ground, counts its points
        ``side_height`` or more above the ground as off-ground: they are the
        side of a low bush that the smoothed cloth climbed onto.  Chosen on
        the orchard family's tuning seeds (0-3) by the worst case: the worst
        member (low bushes in tall grass) rose from 0.882 to 0.897 at 600
        points/m^2, 0.922 to 0.934 at 1500 and 0.936 to 0.945 at 3000; 3 of
        the 84 scenes lost more than 0.002 (at most 0.004).
    side_height, side_climb : float
        See ``side_step``, m (0.15 and 0.3).
    outlier_depth : float
        Points more than this below their 10 m neighbourhood (see
        :func:`gross_low_outliers`) are removed before the cloths are
        simulated, m (5.0; 0 disables).  They count as removed below.
    ground_method : {'adaptive', 'csf'}
        The ground under the height band (step 1): ``'adaptive'`` (default),
        :class:`~grove.core.ground.AdaptiveGround` with its defaults, which
        follows sloped terrain where a 2 m cloth hangs below it, or
        ``'csf'``, the paper's coarse cloth (``coarse_scene``,
        ``coarse_resolution``).  The fine pass is the cloth simulation
        either way.  On the orchard family's tuning scenes the adaptive
        ground was never worse than the coarse cloth (by at most 0.0002 in
        min(P, R)) and better on slopes.  The paper's chain (the graphical
        model) is ``refine=False, ground_method='csf'``.
    detrend : bool or None
        Find the ground under the band (step 1) and, with ``flatten`` off,
        run the fine cloth on the cloud with its mean tilt removed (see
        :func:`ground_plane`); ``None`` (default) follows ``refine``.  The
        cloths then follow slopes of 20 % and more, where a cloth dropped
        onto the tilted cloud hangs metres below its uphill part (measured
        before ``flatten``; over the heights the fine cloth meets a flat
        cloud anyway: on a ``slope`` scene, seed 1, 17.6 %, 600 points/m^2,
        min(P, R) is 0.9858 with the tilt removed and 0.9857 without).  Heights above the cloths keep their
        meaning (the plane is removed from points and cloths alike); a tilt
        below 2 % is left alone (the cloths follow it), so nearly flat
        sites give exactly the method's cloths.
    neighbourhood : float or None
        Strength, in points, of the neighbourhood prior (0: off, the
        method's global prior for every cell).  With ``s > 0`` each cell's
        prior is the posterior of its 8 neighbours' pooled counts, weighing
        as ``s`` points (see :func:`neighbourhood_posterior_mean`).
        ``None`` (default) is 3 with ``refine`` and 0 without.  On sparse
        clouds (about 1.5 points per 5 cm cell, 600 points per m^2) it
        recovers much of the accuracy the per-cell counts lose; on dense
        ones (8 points per cell) a cell's own points outweigh it and the
        map barely changes.  With the side rule the worst tuning scene at
        400 / 600 points/m^2 rose from 0.878 / 0.897 (strength 1) to
        0.895 / 0.913 (3); beyond 3 it gained 0.002 per point while more
        scenes lost, and 3000 points/m^2 lost.
    flatten : bool or None
        Run the fine cloth over the points' heights above the ground under
        the band (step 1) instead of their elevations; ``None`` (default)
        follows ``refine``.  The fine cloth then meets a flat cloud on any
        terrain: on rolling ground a cloth dropped onto the elevations
        bridges the hollows and cuts the crests (the mean tilt's removal
        does not help there), and starts at the lowest kept point, so the
        parts over higher ground fall farther and land faster.  Over the
        heights every part starts at the band's floor (``-below_tolerance``)
        and falls the same short way, and a tile's fine cloth starts where
        one run's over the estate does.  Chosen on the orchard family's
        tuning seeds (0-3, with the adaptive ground's edge planes next to
        the edges): the worst case of the eight members rose from 0.777 /
        0.770 / 0.792 / 0.794 / 0.806 (400-3000 points/m^2, rolling ground)
        to 0.911 / 0.923 / 0.948 / 0.950 / 0.954 (docs/accuracy.md).
    min_obstacle_height : float or None
        Low vegetation is driveable: a kept point counts as off-ground only
        when some point within ``obstacle_radius`` of its map cell (a square
        of cells) stands this high or more above the band's ground (step
        1), m; 0 is the method's rule (every point ``fine_threshold`` above
        the fine cloth is an obstacle).  ``None`` (default) is 0.55 with
        ``refine`` and 0 without.  Grass and weeds lower than this that the
        fine cloth does not settle on (rough stands it bridges under, smooth
        ones it cuts through) otherwise read as obstacles across whole
        alleys; a bush, a trunk or a post reaches above the height within
        the radius of each of its cells, so its rims and sparse parts stay
        obstacles.  Chosen with ``obstacle_radius`` by the worst case over
        the orchard family's tuning seeds (0-3, 105-107) and the 15 scenes
        of an independent generator (weeds 0.35-0.8 m, bushes from 0.65 m);
        a radius of 0.1-0.2 m gained more there but cost see-through bushes
        on the family by up to 0.056.  Validation (family seeds 108-110,
        the independent scenes with new seeds): the independent worst case
        rose from 0.672 to 0.713 (median 0.940 to 0.947), the family's
        worst at 400 points/m^2 from 0.945 to 0.948, no scene lower by
        more than 0.002 (docs/accuracy.md).  Obstacles lower than this
        everywhere within the radius (stones, low stakes, seedlings) become
        driveable: set 0 where they matter.  An explicit value applies
        without ``refine`` too (over the ground of step 1).
    obstacle_radius : float
        See ``min_obstacle_height``, m (0.4).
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
    column_gap: float = 0.2
    side_step: float = 0.1
    side_height: float = 0.15
    side_climb: float = 0.3
    ground_method: str = GROUND_ADAPTIVE
    detrend: Optional[bool] = None
    neighbourhood: Optional[float] = None
    flatten: Optional[bool] = None
    min_obstacle_height: Optional[float] = None
    obstacle_radius: float = 0.4

    @property
    def flatten_used(self) -> bool:
        """Whether the fine cloth runs on the heights above the band's ground (``flatten``, or ``refine``)."""
        return bool(self.refine) if self.flatten is None else bool(self.flatten)

    @property
    def detrend_used(self) -> bool:
        """Whether the mean tilt is removed (``detrend``, or ``refine`` when it is None)."""
        return bool(self.refine) if self.detrend is None else bool(self.detrend)

    @property
    def neighbourhood_used(self) -> float:
        """The neighbourhood prior's strength (``neighbourhood``, or 3 / 0 with / without ``refine``)."""
        if self.neighbourhood is None:
            return 3.0 if self.refine else 0.0
        return float(self.neighbourhood)

    @property
    def min_obstacle_height_used(self) -> float:
        """The low-vegetation height (``min_obstacle_height``, or 0.55 / 0 m with / without ``refine``)."""
        if self.min_obstacle_height is None:
            return _MIN_OBSTACLE_HEIGHT if self.refine else 0.0
        return float(self.min_obstacle_height)

    def __post_init__(self):
        """Refuse unusable values (:class:`InputError` naming the parameter and the fix)."""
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
        for name in ("side_step", "side_height", "side_climb"):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                hint = "; a side step of 0 turns the side rule off" if name == "side_step" else ""
                raise InputError(f"The {name.replace('_', ' ')} must be 0 m or more (got {v}){hint}.")
        if not (math.isfinite(self.fine_threshold) and self.fine_threshold > 0):
            raise InputError(f"The fine class threshold must be greater than 0 m (got {self.fine_threshold}).")
        if not (math.isfinite(self.cell_size) and self.cell_size > 0):
            raise InputError(
                f"The cell size must be greater than 0 m (got {self.cell_size}). The method uses 0.05 m.")
        if self.ground_method not in GROUND_METHODS:
            raise InputError(f"Unknown ground method '{self.ground_method}'; use 'csf' or 'adaptive'.")
        if self.prior not in _PRIOR_KINDS:
            raise InputError(f"Unknown prior '{self.prior}'.")
        if self.prior == PRIOR_MANUAL:
            _check_alpha_beta(self.alpha, self.beta)
        if self.neighbourhood is not None:
            _check_strength(self.neighbourhood)
        h = self.min_obstacle_height_used
        if not (math.isfinite(h) and h >= 0):
            raise InputError(
                f"The minimum obstacle height must be 0 m (off) or more (got {h}); the default is "
                f"{_MIN_OBSTACLE_HEIGHT:g} m.")
        if h >= self.max_height:
            raise InputError(
                f"The minimum obstacle height ({h:g} m) must lie below the maximum height "
                f"({self.max_height:g} m), or nothing would be an obstacle: set MIN_OBSTACLE_HEIGHT "
                "below MAX_HEIGHT, or to 0 to turn the low-vegetation rule off.")
        if not (math.isfinite(self.obstacle_radius) and self.obstacle_radius >= 0):
            raise InputError(
                f"The obstacle radius must be 0 m or more (got {self.obstacle_radius}); the "
                "default is 0.4 m.")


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
    tilt : float
        The mean tilt removed before the cloth simulations (rise over run,
        e.g. 0.17 for 17 %; 0 when none was: ``detrend`` off or a tilt
        under 2 %).
    low : ndarray of bool, shape (N,) or (0,)
        Points the cloths called off-ground that the low-vegetation rule
        (``OrchardMapParams.min_obstacle_height``) counted as ground (empty
        when the rule is off); a tile counts the ones of its core.
    low_vegetation : int
        How many (property).
    """

    map: OccupancyMap
    kept: np.ndarray
    ground: np.ndarray
    counted: np.ndarray
    height: np.ndarray
    below: int
    above: int
    timings: dict = field(default_factory=dict)
    tilt: float = 0.0
    low: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))

    @property
    def low_vegetation(self) -> int:
        """Points the low-vegetation rule counted as ground (``low.sum()``)."""
        return int(np.count_nonzero(self.low))


def orchard_map(xyz: np.ndarray, origin: Sequence[float], params: OrchardMapParams = OrchardMapParams(),
                ignore: Optional[np.ndarray] = None, crs: Optional[str] = None,
                keep_heights: bool = False, budget: int = DEFAULT_GRID_BUDGET,
                consume: bool = False, progress=None, is_cancelled=None,
                lattice: Optional[Sequence[float]] = None) -> OrchardMapResult:
    """The orchard-map recipe on a cloud held in memory.

    0. with ``refine`` (``params.detrend_used``): the cloud's mean tilt
       (:func:`~grove.core.ground.heights.ground_plane`) is removed for the
       cloth simulations;
    1. coarse cloth simulation (``coarse_scene``, ``coarse_resolution``)
       giving each point its signed height above the coarse cloth;
    2. drop points lower than ``-below_tolerance`` or higher than
       ``max_height``;
    3. fine cloth simulation of the kept points (``fine_resolution``,
       ``fine_threshold``; with ``params.flatten_used`` over their heights
       above the step-1 ground): ground / off-ground, by the paper's rule or by
       Grove's two-cloth rule, side rule (:func:`_obstacle_sides`) and column
       rule (``params.refine``, see :class:`OrchardMapParams`);
    4. counts per ``cell_size`` cell and the Beta posterior mean (see
       :mod:`~grove.core.occupancy.posterior` for the prior), with ``refine``
       under the neighbourhood prior (``params.neighbourhood_used``, carried
       by the returned map).

    The intermediate clouds stay in memory (index arrays), nothing is
    written.  With ``refine=False, ground_method='csf'`` this is what grove:csfground ->
    grove:heightfilter -> grove:csfground -> grove:occupancygrid compute,
    without writing and reading the cloud three times.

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
    lattice : (x, y) or (x, y, z), optional
        Absolute coordinates (metres) of the corner of the estate that
        ``xyz`` is a tile of: the cloths' nodes are laid on the estate's
        lattice (see :func:`~grove.core.ground.csf.simulate_cloth`), so
        that the tiles' cloths share their nodes, and with z (the estate's
        lowest point) the coarse cloth (``ground_method='csf'``) starts at
        that height, as one run's over the estate would (not after a
        detrend: a tile's tilt is its own).  Default: each cloth on the
        points' own corner, as the official CSF.  The fine cloth starts at
        the band's floor with ``params.flatten_used``, else at the lowest
        kept point (a tile's own).

    Returns
    -------
    OrchardMapResult
    """
    import time

    mon = as_monitor(progress, is_cancelled)
    xyz = np.asarray(xyz, dtype=np.float64)
    origin = np.asarray(origin, dtype=np.float64)
    n_all = xyz.shape[0]
    if n_all == 0:
        raise InputError("The point cloud has no points. Choose a cloud with points.")
    ignore = np.zeros(n_all, dtype=bool) if ignore is None else np.asarray(ignore, dtype=bool)
    box_all = bbox(xyz)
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
    lo, hi = bbox(pts) if any_ignored else box_all
    occupancy_grid_spec(lo[0] + origin[0], lo[1] + origin[1], hi[0] + origin[0], hi[1] + origin[1],
                        params.cell_size, budget)
    rel = None if lattice is None else tuple(float(v) - o for v, o in zip(lattice, origin))
    plane = None
    if params.detrend_used:
        pa, pb, _pc = ground_plane(pts, bounds=(lo, hi))
        if math.hypot(pa, pb) >= _DETREND_MIN_SLOPE:
            plane = (pa, pb)
            if not (consume or any_ignored):      # pts is the caller's array
                pts = pts.copy()
            _remove_plane(pts, pa, pb)
            lo, hi = bbox(pts)
            if rel is not None:
                rel = rel[:2]         # heights in the tile's own tilted frame: no estate's lowest

    # 1. coarse pass
    t0 = time.perf_counter()
    if params.ground_method == GROUND_ADAPTIVE:
        res = classify_ground_adaptive(pts, AdaptiveGround(), progress=mon.sub(0.0, 0.42),
                                       height_dtype=np.float32, origin=origin)
        h_coarse, coarse_cloth = res.height, res.surface
        del res
    else:
        coarse = _csf.CSF.from_scene(params.coarse_scene, cloth_resolution=params.coarse_resolution,
                                     class_threshold=0.5, iterations=params.iterations,
                                     time_step=params.time_step)
        h_coarse, _none, coarse_cloth, _none = _cloth_pass(pts, coarse, mon.sub(0.0, 0.42),
                                                           bounds=(lo, hi), lattice=rel)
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
        kept_pts = kern.take_rows(pts, keep_use, 2 * threads()) if kern is not None else pts[keep_use]
    del pts
    sides = params.refine and params.side_step > 0
    low_veg = params.min_obstacle_height_used
    h_kept = h_coarse[keep_use] if (sides or low_veg > 0 or params.flatten_used) else None
    if params.flatten_used:
        # the fine cloth over the heights above the ground under the band: a flat cloud on any terrain
        kept_pts[:, 2] = h_kept
    if not sides and (low_veg == 0 or params.flatten_used):
        h_kept = None     # with the flattened cloud, kept_pts' heights are h_kept
    if not keep_heights:
        del h_coarse
    kb = bbox(kept_pts)
    grid = occupancy_grid_spec(float(kb[0][0] + origin[0]), float(kb[0][1] + origin[1]),
                               float(kb[1][0] + origin[0]), float(kb[1][1] + origin[1]),
                               params.cell_size, budget)
    counter = OccupancyCounter(grid)
    fine = _csf.CSF.from_scene(fine_scene, cloth_resolution=params.fine_resolution,
                          class_threshold=params.fine_threshold, iterations=params.iterations,
                          time_step=params.time_step)
    t = np.float32(params.fine_threshold)
    rel_fine = None if rel is None else rel[:2]
    if params.flatten_used:
        # the cloth starts at the band's floor in every tile (all kept heights lie above it)
        kb = (np.array([kb[0][0], kb[0][1], min(-params.below_tolerance, float(kb[0][2]))]), kb[1])
    # the map cells of the kept points do not depend on the fine cloth: they are
    # computed on a second thread meanwhile (the cloth simulation itself runs on one)
    from concurrent.futures import ThreadPoolExecutor

    pool = ThreadPoolExecutor(max_workers=1)
    cells_job = pool.submit(_cell_indices, counter, kept_pts, origin)
    try:
        if params.refine:
            h_plain, h_fine, _plain_cloth, fine_cloth = _cloth_pass(kept_pts, fine, mon.sub(0.42, 0.92),
                                                                    smoothed=True, bounds=kb,
                                                                    lattice=rel_fine)
            off = h_fine >= t
            off |= h_plain >= np.float32(params.vote_threshold)
            del h_plain, _plain_cloth
            ground_kept = ~off
            del off
        else:
            h_fine, _none, fine_cloth, _none = _cloth_pass(kept_pts, fine, mon.sub(0.42, 0.92), bounds=kb,
                                                           lattice=rel_fine)
            ground_kept = np.abs(h_fine) < t
    finally:
        pool.shutdown(wait=True)
    flat, inside = cells_job.result()
    del pool, cells_job
    if not keep_heights:
        fine_cloth = None
        if not sides:
            h_fine = None
    timings["fine"] = time.perf_counter() - t0
    if not ground_kept.any():
        raise InputError(
            "The fine cloth simulation found no ground points, so ground and obstacles cannot be "
            "told apart. Check that the cloud shows the ground between the rows.")

    # 4. counts and the posterior
    t0 = time.perf_counter()
    if sides:
        ground_kept &= ~_obstacle_sides(flat, inside, h_kept, h_fine, ground_kept, grid,
                                        params.side_step, params.side_height, params.side_climb)
        if low_veg == 0:
            h_kept = None
        if not keep_heights:
            h_fine = None
    if params.refine and params.column_gap > 0:
        under = _under_obstacles(flat, kept_pts[:, 2], ~ground_kept, grid.width * grid.height,
                                 params.column_gap)
        ground_kept &= ~under
        del under
    low_kept = None
    if low_veg > 0:
        mon.check()
        low_kept = _low_vegetation(flat, inside, kept_pts[:, 2] if h_kept is None else h_kept,
                                   grid, low_veg, params.obstacle_radius)
        low_kept &= ~ground_kept
        ground_kept |= low_kept
    h_kept = None
    counter.add_cells(flat, inside, ~ground_kept)
    del flat, inside
    mon.report(1.0)
    del kept_pts
    omap = _finish_map(counter, params.prior, params.alpha, params.beta, crs, params.neighbourhood_used)
    timings["grid"] = time.perf_counter() - t0

    # per-point masks over the whole cloud
    if any_ignored:
        counted = np.zeros(n_all, dtype=bool)
        counted[idx_use[keep_use]] = True
    else:
        counted = keep_use
    ground = np.zeros(n_all, dtype=bool)
    ground[counted] = ground_kept
    low = np.zeros(0, dtype=bool)
    if low_kept is not None:
        low = np.zeros(n_all, dtype=bool)
        low[counted] = low_kept
        del low_kept
    kept = counted
    height = np.empty(0, dtype=np.float32)
    if keep_heights:
        height = np.empty(n_all, dtype=np.float32)
        if any_ignored:
            height[idx_use] = h_coarse
            ign = np.flatnonzero(ignore)
            z_ign = xyz[ign, 2]
            if plane is not None:
                z_ign = z_ign - (plane[0] * xyz[ign, 0] + plane[1] * xyz[ign, 1])
            hi_ign = z_ign - coarse_cloth.height_at(xyz[ign, 0], xyz[ign, 1])
            in_bounds = (hi_ign >= -params.below_tolerance) & (hi_ign <= params.max_height)
            height[ign] = hi_ign
            kept = counted.copy()
            kept[ign[in_bounds]] = True
            z_ign = z_ign[in_bounds]
            ign = ign[in_bounds]
            base_ign = hi_ign[in_bounds] if params.flatten_used else z_ign
            height[ign] = base_ign - fine_cloth.height_at(xyz[ign, 0], xyz[ign, 1])
        else:
            height[:] = h_coarse
        height[counted] = h_fine
    mon.report(1.0)
    tilt = math.hypot(*plane) if plane is not None else 0.0
    return OrchardMapResult(omap, kept, ground, counted, height, below, above, timings, tilt, low=low)


def orchard_cloud(cloud: PointCloud, result: OrchardMapResult) -> PointCloud:
    """The points the map kept, classified as in the map, as a new cloud.

    Ground points are class 2, off-ground points class 1; noise and withheld
    points inside the height band keep their class.  ``HeightAboveGround``
    holds the height above the fine cloth, in the cloud's vertical unit
    (``result`` must come from :func:`orchard_map` with ``keep_heights=True``
    on the cloud's points in metres).
    """
    if result.height.size != cloud.n:
        raise InputError("orchard_cloud needs the heights: run orchard_map with keep_heights=True.")
    units = cloud.units
    classes = cloud.classification
    ignore = noise_mask(classes, cloud.withheld)
    new = np.where(result.ground, np.uint8(GROUND), np.uint8(OFF_GROUND))
    new[ignore] = classes[ignore]
    kept = result.kept
    sub = cloud.subset(kept)
    sub.set_classification(new[kept])
    sub.set_extra_dimension(HEIGHT_DIMENSION, units.heights_from_metres(result.height[kept]),
                            description=f"Height above CSF cloth ({_unit(units)})")
    return sub


def orchard_map_file(path: str, params: OrchardMapParams = OrchardMapParams(),
                     keep_cloud: bool = False, progress=None, is_cancelled=None):
    """:func:`orchard_map` of a LAS/LAZ file, noise and withheld points left out.

    The chain runs in metres: a cloud in a CRS measured in feet is converted
    on the way in, and the map's grid is given back in the CRS's units.

    Parameters
    ----------
    path : str
    params : OrchardMapParams
        Metres, as every Grove parameter.
    keep_cloud : bool
        Also return the classified points the map kept (:func:`orchard_cloud`).
        Without, only coordinates, classes and flags are read
        (:func:`~grove.core.io.las.read_points`: faster, less memory).

    Returns
    -------
    result : OrchardMapResult
        Its ``map`` is laid out in the CRS's units.
    cloud : PointCloud or None

    Raises
    ------
    InputError
        An empty cloud, a geographic CRS, or what :func:`orchard_map` refuses.
    """
    mon = as_monitor(progress, is_cancelled)
    if keep_cloud:
        cloud = read_cloud(path, progress=mon.sub(0.0, 0.15))
        crs = cloud.crs
        units = crs_units(crs)
        ignore = noise_mask(cloud.classification, cloud.withheld)
        xyz, origin = cloud.xyz_metres()
    else:
        cloud = None
        xyz, origin, classes, withheld, header = read_points(path, progress=mon.sub(0.0, 0.15))
        crs = crs_of_header(header)
        units = crs_units(crs)
        ignore = noise_mask(classes, withheld)
        del classes, withheld
        units.to_metres(xyz)
        units.to_metres(origin)
    if xyz.shape[0] == 0:
        raise InputError.of("empty_cloud", path=path)
    result = orchard_map(xyz, origin, params, ignore=ignore, crs=crs, keep_heights=keep_cloud,
                         consume=not keep_cloud, progress=mon.sub(0.15, 0.95 if keep_cloud else 1.0))
    del xyz
    if not units.metric:
        result = replace(result, map=replace(result.map, grid=units.grid_from_metres(result.map.grid)))
    if cloud is None:
        return result, None
    mon.check()
    sub = orchard_cloud(cloud, result)
    mon.report(1.0)
    return result, sub
