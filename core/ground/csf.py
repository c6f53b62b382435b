"""Ground classification with the Cloth Simulation Filter (CSF).

The Cloth Simulation Filter (Zhang, Qi, Wan, Wang, Xie, Wang & Yan 2016,
*An easy-to-use airborne LiDAR data filtering method based on cloth
simulation*, Remote Sensing 8(6):501) turns the point cloud upside down and
drops a cloth of particles onto it.  Particles that hit the (inverted)
surface stick; the others hang, held by the cloth's stiffness.  Points close
to the final cloth are ground.

This module is a vectorised numpy re-implementation that follows the
official C++ library (``jianboqi/CSF``, PyPI ``cloth-simulation-filter``
1.1.7) step by step:

1. **Cloth** -- node ``(i, j)`` (column ``i`` along x, row ``j`` along y)
   sits at ``(x_min - 2 r + i r, y_min - 2 r + j r)`` with ``r`` the cloth
   resolution; there are ``floor((x_max - x_min) / r) + 4`` columns and
   ``floor((y_max - y_min) / r) + 4`` rows.  The cloth starts 0.05 m below
   the lowest point (the library works on the inverted cloud, where that is
   0.05 above the highest point).
2. **Rasterisation** -- every point goes to the node nearest in x and y
   (``int(dx / r + 0.5)``); a node takes the height of its horizontally
   nearest point (the first one, in point order, among equally near ones).
   A node without points takes the height of the first node with points
   found by scanning its row towards +x, then towards -x, then its column
   towards -y, then towards +y; when the whole row and column are empty, a
   breadth-first search over the cloth's neighbour graph, in the library's
   neighbour order, finds one.
3. **Simulation** -- each iteration moves every free node by Verlet
   integration (damping 0.01, gravity ``0.2 * time_step**4``: the library
   multiplies the gravity by ``time_step**2`` twice), then satisfies the
   cloth's constraints, vertically only, between each node and its eight
   neighbours and the eight nodes two steps away (axes and diagonals), with
   the library's ``rigidness``-dependent displacement tables, node by node
   in raster order (see :mod:`._clothsim`), then pins the nodes that went
   below their terrain height at that height.  It stops
   after ``iterations`` iterations or when the largest move of a free node
   is below 0.005 m (and not zero).
4. **Slope smoothing** (optional, ``slope_smoothing=True``) -- in every
   4-connected group of more than 50 free nodes, nodes that touch a pinned
   node whose terrain height differs by less than 0.3 m, and the nodes
   connected to those through such small terrain steps, are pinned at their
   terrain height.
5. **Classification** -- the cloth height under a point is bilinearly
   interpolated from the four surrounding nodes; the point is ground if
   ``|z - cloth| < class_threshold``.

Agreement with the official library
-----------------------------------
Every step reproduces the library's arithmetic: steps 1, 2 and 4
exactly (including its tie breaking and the quirks of its neighbour
search), step 5 to rounding (1e-15).  Step 3 follows the library's
*sequential* order: the library satisfies the constraints particle by
particle in raster order, each correction seeing the previous ones (a
Gauss-Seidel sweep), and the resting shape of a hanging cloth depends on
that order (the same sweep run right to left changes 3 % of the labels of
the ISPRS samples on average, up to 20 %).  :mod:`._clothsim` re-schedules
that sweep into vectorised stages without changing its result, so the
cloth equals the single-threaded library's particle by particle (the tests
compare it to the library's exported cloth to its 8 decimals) and the
labels are the library's.  With several OpenMP threads the library itself
races at the thread boundaries and changes up to a few per cent of its
labels from run to run; Grove is deterministic.

Orientation
-----------
:class:`ClothSurface` stores the final cloth in real (not inverted)
heights, ``heights[j, i]`` at ``x = x0 + i * resolution``,
``y = y0 + j * resolution``: **row 0 is the minimum y** (south), column 0
the minimum x (west).  Flip it vertically (``heights[::-1]``) for a
north-up raster.

Memory and speed
----------------
The cloth needs about :data:`BYTES_PER_PARTICLE` bytes per node;
:func:`classify_ground` estimates it first and refuses clouds whose cloth
exceeds ``CSF.memory_budget`` (:class:`MemoryBudgetError`).  The per-point
stages work in chunks of points (on two threads where available) and
allocate, besides the outputs (9 bytes per point), only a few megabytes.
"""

from __future__ import annotations

import math
import os
import threading
from concurrent.futures import ThreadPoolExecutor, wait
from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np

from .._compiled.blocks import bbox, map_blocks
from .._compiled.jit import kernels
from ..errors import InputError, MemoryBudgetError
from ..progress import as_monitor
from .clothsim import SequentialCloth
from .surface import NodeSurface

__all__ = [
    "CSF",
    "Cloth",
    "ClothSurface",
    "GroundResult",
    "classify_ground",
    "simulate_cloth",
    "smooth_cloth",
    "cloth_heights",
    "cloth_height_pair",
    "estimate_cloth_memory",
    "BYTES_PER_PARTICLE",
]

# -- constants of the official library (Particle.h, Cloth.h, CSF.cpp) -------

#: fraction of the height difference moved by the free particle of a
#: constraint with one pinned particle, after ``rigidness`` repetitions
_SINGLE_MOVE = (0, 0.3, 0.51, 0.657, 0.7599, 0.83193, 0.88235, 0.91765,
                0.94235, 0.95965, 0.97175, 0.98023, 0.98616, 0.99031, 0.99322)
#: the same for a constraint between two free particles (each moves this much)
_DOUBLE_MOVE = (0, 0.3, 0.42, 0.468, 0.4872, 0.4949, 0.498, 0.4992, 0.4997,
                0.4999, 0.4999, 0.5, 0.5, 0.5, 0.5)
_GRAVITY = 0.2
_DAMPING = 0.01
_CLOTH_START = 0.05          # cloth_y_height: start above the inverted cloud
_BUFFER = 2                  # clothbuffer_d: extra nodes on each side
_EARLY_STOP = 0.005          # stop when the largest move is below this
_SMOOTH_THRESHOLD = 0.3      # slope smoothing: max terrain step between nodes
_HEIGHT_THRESHOLD = 9999.0   # slope smoothing: max cloth-terrain distance
_MIN_GROUP = 50              # slope smoothing: only groups larger than this
_NO_HEIGHT = -9999999999.0   # MIN_INF of the library: node without terrain

#: neighbour order of a particle in the library (Cloth constructor):
#: (dx, dy) of ring 1, then ring 2
_RING1 = ((-1, -1), (-1, 0), (-1, 1), (0, -1), (1, -1), (1, 0), (0, 1), (1, 1))
_NEIGHBOURS = _RING1 + tuple((2 * a, 2 * b) for a, b in _RING1)

#: bytes of working memory per cloth particle (float64 simulation state,
#: coefficients and checkpoints of the sequential simulation, rasterisation,
#: gap-filling and slope-smoothing arrays)
BYTES_PER_PARTICLE = 448
_FIXED_OVERHEAD = 64 * 1024 ** 2   # chunk buffers, thread-local copies

_CHUNK = 1 << 16                   # points per chunk in the per-point stages
_SCENES = {0: "steep slope", 1: "relief", 2: "flat"}


def _threads() -> int:
    return max(1, min(os.cpu_count() or 1, 2))


# -- parameters ---------------------------------------------------------------


def _positive(name, value, hint):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"The {name} {value!r} is not a number. {hint}") from None
    if not math.isfinite(v) or v <= 0:
        raise InputError(f"The {name} must be a positive number (got {value}). {hint}")
    return v


def _integer(name, value):
    if isinstance(value, (bool, np.bool_)):
        raise InputError(f"The {name} must be a whole number (got {value!r}).")
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)) and float(value).is_integer():
        return int(value)
    raise InputError(f"The {name} must be a whole number (got {value!r}).")


@dataclass(frozen=True)
class CSF:
    """Parameters of the Cloth Simulation Filter (lidR style: pass to a verb).

    Attributes
    ----------
    cloth_resolution : float
        Distance between cloth particles (m).  About the point spacing or
        larger; larger cloths bridge larger objects.
    rigidness : int
        1 (steep slope), 2 (relief) or 3 (flat): how stiff the cloth is.
    time_step : float
        Simulation time step (the library's default 0.65).
    class_threshold : float
        Points closer than this to the cloth (m) are ground.
    iterations : int
        Maximum number of simulation iterations.
    slope_smoothing : bool
        Post-process the cloth on slopes (the library's ``bSloopSmooth``).
    memory_budget : int
        Bytes the cloth may use; larger cloths are refused with
        :class:`~grove.core.MemoryBudgetError` before anything is allocated.

    Examples
    --------
    >>> CSF(cloth_resolution=1.0, rigidness=1, slope_smoothing=True).rigidness
    1
    >>> CSF.from_scene(2).rigidness
    3
    """

    cloth_resolution: float = 2.0
    rigidness: int = 2
    time_step: float = 0.65
    class_threshold: float = 0.5
    iterations: int = 500
    slope_smoothing: bool = False
    memory_budget: int = 4 * 1024 ** 3

    def __post_init__(self):
        res = _positive("cloth resolution", self.cloth_resolution,
                        "Give the distance between cloth particles in metres, "
                        "for example 0.5 to 2 (about the point spacing or larger).")
        rig = _integer("rigidness", self.rigidness)
        if rig not in (1, 2, 3):
            raise InputError(
                f"The rigidness must be 1 (steep slope), 2 (relief) or 3 (flat) "
                f"(got {self.rigidness}).")
        ts = _positive("time step", self.time_step,
                       "The usual value is 0.65; smaller values make the cloth "
                       "fall more slowly.")
        thr = _positive("classification threshold", self.class_threshold,
                        "Give the largest height above the cloth (m) of ground "
                        "points, for example 0.5.")
        it = _integer("number of iterations", self.iterations)
        if it < 1:
            raise InputError(
                f"The number of iterations must be at least 1 (got {self.iterations}); "
                "the usual value is 500.")
        budget = _integer("memory budget", self.memory_budget)
        if budget <= 0:
            raise InputError(
                f"The memory budget must be a positive number of bytes "
                f"(got {self.memory_budget}).")
        if not isinstance(self.slope_smoothing, (bool, np.bool_)):
            raise InputError(
                f"slope_smoothing must be True or False (got {self.slope_smoothing!r}).")
        for name, value in (("cloth_resolution", res), ("rigidness", rig),
                            ("time_step", ts), ("class_threshold", thr),
                            ("iterations", it), ("memory_budget", budget),
                            ("slope_smoothing", bool(self.slope_smoothing))):
            object.__setattr__(self, name, value)

    @classmethod
    def from_scene(cls, scene: int, **kw) -> "CSF":
        """Parameters for a CloudCompare scene: 0 steep slope, 1 relief, 2 flat.

        The scene sets the rigidness (1, 2, 3); every other field can be
        given as a keyword.
        """
        if "rigidness" in kw:
            raise InputError("Give either a scene or a rigidness, not both.")
        s = _integer("scene", scene)
        if s not in _SCENES:
            raise InputError(
                f"The scene must be 0 (steep slope), 1 (relief) or 2 (flat) (got {scene}).")
        return cls(rigidness=s + 1, **kw)


@dataclass(frozen=True, eq=False)
class ClothSurface(NodeSurface):
    """The final cloth, in real (not inverted) heights, on its grid of particles.

    The fields (``x0``, ``y0``, ``resolution``, ``heights`` with row 0 south)
    are those of :class:`~grove.core.ground.surface.NodeSurface`; the heights
    between the nodes are interpolated as the official library does.
    """

    def height_at(self, x, y) -> np.ndarray:
        """Cloth height at ``(x, y)``, interpolated bilinearly.

        Uses the classification's arithmetic, so ``z - height_at(x, y)``
        equals :attr:`GroundResult.height` for the classified points.

        Parameters
        ----------
        x, y : float or array_like
            Coordinates (broadcast together).

        Returns
        -------
        ndarray of float64
            NaN outside the cloth.
        """
        x = np.asarray(x, dtype=np.float64)
        y = np.asarray(y, dtype=np.float64)
        x, y = np.broadcast_arrays(x, y)
        ny, nx = self.heights.shape
        r = self.resolution
        dx = x - self.x0
        dy = y - self.y0
        with np.errstate(invalid="ignore"):
            inside = ((dx >= 0) & (dy >= 0) & (dx <= (nx - 1) * r) & (dy <= (ny - 1) * r)
                      & np.isfinite(dx) & np.isfinite(dy))
        dx = np.where(inside, dx, 0.0)
        dy = np.where(inside, dy, 0.0)
        c0 = np.minimum((dx / r).astype(np.intp), nx - 2) if nx > 1 else np.zeros(dx.shape, np.intp)
        r0 = np.minimum((dy / r).astype(np.intp), ny - 2) if ny > 1 else np.zeros(dy.shape, np.intp)
        inv = -self.heights  # the library interpolates the inverted cloth
        coef = _cell_coefficients(inv)
        kk = r0 * nx + c0
        f = _interpolate(coef, kk.ravel(), ((dx - c0 * r) / r).ravel(),
                         ((dy - r0 * r) / r).ravel()).reshape(dx.shape)
        return np.where(inside, -f, np.nan)


@dataclass(frozen=True, eq=False)
class GroundResult:
    """Result of :func:`classify_ground`.

    Attributes
    ----------
    ground : ndarray, shape (N,), bool
        Ground points.
    height : ndarray, shape (N,), float64 (or ``height_dtype``)
        Signed height of each point above the cloth (``z - cloth``).
    cloth : ClothSurface
        The final cloth.
    iterations_run : int
        Simulation iterations done (fewer than ``iterations`` after the
        early stop, or when every particle is pinned and nothing can move).
    """

    ground: np.ndarray
    height: np.ndarray
    cloth: ClothSurface
    iterations_run: int

    @property
    def surface(self) -> ClothSurface:
        """The cloth, under the name every ground algorithm's result uses."""
        return self.cloth


# -- geometry and memory --------------------------------------------------------


def _cloth_geometry(mn, mx, res):
    """(origin x, origin y, nx, ny) of the cloth, as the library computes them."""
    ox = float(mn[0]) - _BUFFER * res
    oy = float(mn[1]) - _BUFFER * res
    nx = int(math.floor((float(mx[0]) - float(mn[0])) / res)) + 2 * _BUFFER
    ny = int(math.floor((float(mx[1]) - float(mn[1])) / res)) + 2 * _BUFFER
    return ox, oy, nx, ny


#: the lattice's start height is used only this far (m) below the cloud's own lowest point:
#: the cloth falls in 250 iterations from 500 m and does not settle in 500 from 2000 m (a
#: gross outlier's height in the estate's header); lower, the tile starts at its own point
_LATTICE_MAX_DROP = 200.0


def _on_lattice(mn, lattice, res):
    """``mn`` moved down onto the lattice of cloth nodes through ``lattice`` (x, y[, z])."""
    lat = [float(v) for v in lattice]
    if len(lat) not in (2, 3) or not all(map(math.isfinite, lat)):
        raise InputError(f"The cloth's lattice must be finite (x, y) or (x, y, z) (got {lattice}).")
    out = np.array(mn, dtype=np.float64)
    for i in (0, 1):
        out[i] = min(out[i], lat[i] + math.floor((out[i] - lat[i]) / res + 1e-9) * res)
    if len(lat) == 3 and out[2] - _LATTICE_MAX_DROP <= lat[2] < out[2]:
        out[2] = lat[2]
    return out


def estimate_cloth_memory(xyz_min: Sequence[float], xyz_max: Sequence[float],
                          resolution: float) -> int:
    """Bytes the cloth of a cloud with this bounding box needs.

    Parameters
    ----------
    xyz_min, xyz_max : sequence of float
        Minimum and maximum coordinates (x, y[, z]) of the cloud.
    resolution : float
        Cloth resolution (m).

    Returns
    -------
    int
        Estimated peak working memory of the cloth in bytes (the per-point
        outputs, 9 bytes per point, come on top).

    Examples
    --------
    >>> estimate_cloth_memory((0, 0, 0), (20000, 20000, 10), 0.01) > 10 ** 14
    True
    """
    res = _positive("cloth resolution", resolution,
                    "Give the distance between cloth particles in metres.")
    mn = [float(v) for v in xyz_min][:2]
    mx = [float(v) for v in xyz_max][:2]
    if len(mn) < 2 or len(mx) < 2 or not all(map(math.isfinite, mn + mx)):
        raise InputError("The bounding box needs finite minimum and maximum x and y.")
    _, _, nx, ny = _cloth_geometry(mn, mx, res)
    return nx * ny * BYTES_PER_PARTICLE + _FIXED_OVERHEAD


def _check_memory(mn, mx, res, budget):
    _, _, nx, ny = _cloth_geometry(mn, mx, res)
    need = estimate_cloth_memory(mn, mx, res)
    if need <= budget:
        return
    gib = 1024 ** 3
    area = max((mx[0] - mn[0]) * (mx[1] - mn[1]), 1e-12)
    # particles ~ area / r^2 -> resolution that fits the budget
    fit = math.sqrt(area * BYTES_PER_PARTICLE / max(budget - _FIXED_OVERHEAD, 1))
    fit = max(fit, res * 1.01)
    nice = float(f"{fit:.2g}")
    if nice < fit:
        nice = float(f"{fit * 1.1:.2g}")
    raise MemoryBudgetError(
        f"The cloth would have {nx * ny:,} particles ({nx:,} x {ny:,} at "
        f"{res:g} m) and need about {need / gib:,.1f} GiB, more than the memory "
        f"budget of {budget / gib:,.1f} GiB. Use a larger cloth resolution "
        f"(about {nice:g} m or more fits), or split the point cloud into tiles "
        "and classify each tile.")


# -- input checks -------------------------------------------------------------------


def _as_points(xyz) -> np.ndarray:
    try:
        a = np.asarray(xyz)
    except Exception as exc:  # pragma: no cover - exotic inputs
        raise InputError(f"The points cannot be read as an array ({exc}).") from None
    if a.ndim != 2 or a.shape[1] != 3:
        raise InputError(
            f"The points must be an array of shape (N, 3) with x, y, z columns "
            f"(got shape {a.shape}).")
    if a.dtype != np.float64:
        if not (np.issubdtype(a.dtype, np.floating) or np.issubdtype(a.dtype, np.integer)):
            raise InputError(f"The points must be numbers (got dtype {a.dtype}).")
        a = a.astype(np.float64)
    n = len(a)
    if n == 0:
        raise InputError(
            "The point cloud is empty: CSF needs points to drop the cloth on. "
            "Check the input file or the filter that produced it.")
    if n < 3:
        raise InputError(
            f"The point cloud has only {n} point{'s' if n > 1 else ''}; CSF needs "
            "at least 3 points spread over an area. Use a larger cloud.")
    return a


def _bounds(xyz):
    mn, mx = bbox(xyz)
    mn, mx = np.asarray(mn, dtype=np.float64), np.asarray(mx, dtype=np.float64)
    if not (np.all(np.isfinite(mn)) and np.all(np.isfinite(mx))):
        bad = 0
        first = -1
        for s in range(0, len(xyz), 1 << 20):
            ok = np.isfinite(xyz[s:s + (1 << 20)]).all(axis=1)
            nbad = int(ok.size - np.count_nonzero(ok))
            if nbad and first < 0:
                first = s + int(np.argmin(ok))
            bad += nbad
        raise InputError(
            f"{bad:,} point{'s have' if bad > 1 else ' has'} a coordinate that is "
            f"not a finite number (NaN or infinite; the first is point {first}). "
            "Remove or repair them before classifying the ground.")
    if mx[0] == mn[0] and mx[1] == mn[1]:
        raise InputError(
            "All points lie on one vertical line (the cloud has no horizontal "
            "extent), so there is no surface for the cloth to drape over. CSF "
            "needs points spread over an area; check the coordinates (x and y "
            "may be missing or constant).")
    return mn, mx


# -- threads ----------------------------------------------------------------------


class _Stopped(Exception):
    """A worker thread noticed the stop flag."""


class _Work:
    """Chunked iteration over a point range, with progress and cancellation.

    Inline (one part) it reports to the monitor itself; on threads it only
    counts, and :func:`_parallel` reports and polls from the calling thread
    (QGIS feedback objects expect that).
    """

    def __init__(self, stop, done, k, mon=None, total=1):
        self.stop, self.done, self.k, self.mon, self.total = stop, done, k, mon, total

    def chunks(self, s0, s1):
        for s in range(s0, s1, _CHUNK):
            if self.mon is not None:
                self.mon.step(sum(self.done) / self.total)
            elif self.stop.is_set():
                raise _Stopped()
            e = min(s + _CHUNK, s1)
            yield s, e
            self.done[self.k] += e - s


def _split(n, k):
    k = max(1, min(k, (n + _CHUNK - 1) // _CHUNK))
    edges = np.linspace(0, n, k + 1).astype(np.int64)
    return [(int(edges[i]), int(edges[i + 1])) for i in range(k)]


def _parallel(func, parts, mon):
    """``[func(part, work) for part in parts]``, on one thread per part."""
    stop = threading.Event()
    done = [0] * len(parts)
    total = max(sum(b - a for a, b in parts), 1)
    if len(parts) == 1:
        return [func(parts[0], _Work(stop, done, 0, mon, total))]
    with ThreadPoolExecutor(max_workers=len(parts)) as pool:
        futures = [pool.submit(func, part, _Work(stop, done, k, None, total))
                   for k, part in enumerate(parts)]
        pending = set(futures)
        try:
            while pending:
                _, pending = wait(pending, timeout=0.05)
                if any(f.done() and f.exception() is not None for f in futures):
                    break
                mon.step(sum(done) / total)
        finally:
            if pending or any(f.exception() is not None for f in futures if f.done()):
                stop.set()
            wait(futures)
        for f in futures:
            exc = f.exception()
            if exc is not None and not isinstance(exc, _Stopped):
                raise exc
        return [f.result() for f in futures]


# -- rasterisation --------------------------------------------------------------------


def _first_min(key, d):
    """Per distinct key, the position of its smallest ``d`` (first one in ties).

    Returns ``(keys, positions)``.  A stable sort of the keys (fast on the
    runs of spatially ordered clouds) then a minimum per run.
    """
    order = np.argsort(key, kind="stable")
    ks = key[order]
    ds = d[order]
    start = np.empty(ks.size, dtype=bool)
    start[0] = True
    np.not_equal(ks[1:], ks[:-1], out=start[1:])
    starts = np.flatnonzero(start)
    mins = np.minimum.reduceat(ds, starts)
    counts = np.diff(np.append(starts, ks.size))
    hit = np.flatnonzero(ds == np.repeat(mins, counts))
    g = ks[hit]
    first = np.empty(g.size, dtype=bool)
    first[0] = True
    np.not_equal(g[1:], g[:-1], out=first[1:])
    return g[first], order[hit[first]]


def _nearest_points(xyz, ox, oy, res, nx, ny, mon, bounds=None):
    """Index of the horizontally nearest point of every node (-1: none).

    As the library: a point belongs to the node ``int(d / res + 0.5)`` away
    from the origin along x and y, and a node keeps the first point (in
    point order) at the smallest squared horizontal distance.  A strided
    sample of the points first gives every node an upper bound of that
    distance, so that in the full pass only the few points that can still
    win are sorted.  ``bounds`` = ``(xyz_min, xyz_max)`` if known.
    """
    n_particles = nx * ny
    # the node of the largest coordinate is the last one (the library relies
    # on it); clip only if rounding ever said otherwise
    if bounds is None:
        xmax, ymax = float(xyz[:, 0].max()), float(xyz[:, 1].max())
    else:
        xmax, ymax = float(bounds[1][0]), float(bounds[1][1])
    clip = (int((xmax - ox) / res + 0.5) > nx - 1) or (int((ymax - oy) / res + 0.5) > ny - 1)
    kern = kernels(len(xyz))
    if kern is not None and xyz.dtype == np.float64:
        mon.check()
        best_i = kern.nearest_points(xyz, float(ox), float(oy), float(res), int(nx), int(ny),
                                     bool(clip), _threads())
        mon.step(1.0)
        return best_i

    def keys(x, y):
        col = ((x - ox) / res + 0.5).astype(np.intp)
        row = ((y - oy) / res + 0.5).astype(np.intp)
        if clip:
            np.minimum(col, nx - 1, out=col)
            np.minimum(row, ny - 1, out=row)
        dx = x - (ox + col * res)
        dy = y - (oy + row * res)
        d2 = dx * dx
        d2 += dy * dy
        key = row
        key *= nx
        key += col
        return key, d2

    # upper bound per node: the distance of a sampled point (inclusive)
    bound = np.full(n_particles, np.inf)
    stride = 16
    if len(xyz) >= 64 * stride:
        sample = xyz[::stride]
        for s in range(0, len(sample), _CHUNK):
            key, d2 = keys(sample[s:s + _CHUNK, 0], sample[s:s + _CHUNK, 1])
            _lower(bound, key, d2)
        mon.check()

    def work(part, w):
        best_d = np.full(n_particles, np.inf)
        best_i = np.full(n_particles, -1, dtype=np.int64)
        limit = bound.copy()        # d2 <= limit: can still win
        for s, e in w.chunks(*part):
            key, d2 = keys(xyz[s:e, 0], xyz[s:e, 1])
            sel = np.flatnonzero(d2 <= limit[key])
            if sel.size == 0:
                continue
            k_sel, win = _first_min(key[sel], d2[sel])
            d_win = d2[sel[win]]
            better = d_win < best_d[k_sel]          # earlier points win ties
            k_sel, win, d_win = k_sel[better], win[better], d_win[better]
            best_d[k_sel] = d_win
            best_i[k_sel] = sel[win] + s
            limit[k_sel] = np.nextafter(d_win, -np.inf)   # from now on: strictly closer
        return best_d, best_i

    results = _parallel(work, _split(len(xyz), _threads()), mon)
    best_d, best_i = results[0]
    for d, i in results[1:]:      # later parts have later points: strict <
        better = d < best_d
        best_d[better] = d[better]
        best_i[better] = i[better]
    return best_i


def _lower(bound, key, d2):
    """``bound[k] = min(bound[k], d2 of the points with key k)``."""
    k_sel, win = _first_min(key, d2)
    bound[k_sel] = np.minimum(bound[k_sel], d2[win])


def _fill_heights(nearest, nx, ny):
    """Heights of nodes without points, and the library's stale visit flags.

    Parameters
    ----------
    nearest : ndarray, shape (ny, nx), float64
        Inverted height (-z) of the nearest point, NaN where a node has none.

    Returns
    -------
    hv : ndarray, shape (ny, nx)
        Terrain height of every node (inverted).
    visited : ndarray, shape (ny, nx), bool
        Nodes the library leaves marked "visited" after its neighbour search
        (they are skipped by the slope smoothing's grouping).
    """
    valid = ~np.isnan(nearest)
    hv = nearest.copy()
    visited = np.zeros((ny, nx), dtype=bool)
    todo = ~valid
    if not todo.any():
        return hv, visited
    xs = np.arange(nx)
    ys = np.arange(ny)
    # scan the row towards +x, then -x, then the column towards -y, then +y
    right = np.where(valid, xs[None, :], nx)
    right = np.minimum.accumulate(right[:, ::-1], axis=1)[:, ::-1]
    left = np.maximum.accumulate(np.where(valid, xs[None, :], -1), axis=1)
    down = np.maximum.accumulate(np.where(valid, ys[:, None], -1), axis=0)
    up = np.where(valid, ys[:, None], ny)
    up = np.minimum.accumulate(up[::-1], axis=0)[::-1]
    jj, ii = np.nonzero(todo)
    src = np.full(jj.size, -1, dtype=np.int64)
    for cand_j, cand_i, ok in (
            (jj, right[jj, ii], right[jj, ii] < nx),
            (jj, left[jj, ii], left[jj, ii] >= 0),
            (down[jj, ii], ii, down[jj, ii] >= 0),
            (up[jj, ii], ii, up[jj, ii] < ny)):
        m = ok & (src < 0)
        src[m] = np.asarray(cand_j)[m] * nx + np.asarray(cand_i)[m]
    flat = nearest.ravel()
    got = src >= 0
    hv[jj[got], ii[got]] = flat[src[got]]
    rest = np.flatnonzero(~got)
    if rest.size:
        _bfs_fill(hv, valid, flat, jj[rest], ii[rest], visited, nx, ny)
    return hv, visited


def _bfs_fill(hv, valid, nearest_flat, jj, ii, visited, nx, ny):
    """The library's findHeightValByNeighbor, level by level, in its order.

    The search starts with the node's neighbours (not marked visited, so
    they can be queued again), marks the node itself visited for good and,
    once a node with points is found, clears the marks of every queued
    node; ``visited`` carries those marks from one search to the next.
    Works on the grid padded by two ghost nodes on each side (marked
    visited, so never queued), which makes a neighbour one fixed offset.
    """
    w = nx + 4
    offsets = np.array([dy * w + dx for dx, dy in _NEIGHBOURS], dtype=np.int64)
    vis = np.ones((ny + 4, w), dtype=bool)
    vis[2:-2, 2:-2] = visited
    vis = vis.ravel()
    val = np.zeros((ny + 4, w), dtype=bool)
    val[2:-2, 2:-2] = valid
    val = val.ravel()
    near = np.zeros((ny + 4, w))
    near[2:-2, 2:-2] = nearest_flat.reshape(ny, nx)
    near = near.ravel()
    ghost = np.ones((ny + 4, w), dtype=bool)
    ghost[2:-2, 2:-2] = False
    ghost = ghost.ravel()
    kern = kernels(5000 * len(jj))       # about 5 ms of numpy per searched node
    if kern is not None:
        kern.bfs_fill(hv, val, near, vis, ghost, offsets, np.ascontiguousarray(jj, dtype=np.int64),
                      np.ascontiguousarray(ii, dtype=np.int64), int(nx), int(ny), _NO_HEIGHT)
        visited[...] = vis.reshape(ny + 4, w)[2:-2, 2:-2]
        return
    for j, i in zip(jj.tolist(), ii.tolist()):
        p = (j + 2) * w + i + 2
        init = p + offsets
        init = init[~ghost[init]]
        if init.size == 0:
            hv[j, i] = _NO_HEIGHT
            continue
        vis[p] = True
        level = init
        marked = []
        result = _NO_HEIGHT
        while level.size:
            v = val[level]
            if v.any():
                result = near[level[int(np.argmax(v))]]
                for m in marked:
                    vis[m] = False
                vis[init] = False
                break
            cand = (level[:, None] + offsets[None, :]).ravel()
            cand = cand[~vis[cand]]
            if cand.size:
                _, first = np.unique(cand, return_index=True)
                if first.size < cand.size:
                    first.sort()
                    cand = cand[first]
                vis[cand] = True
                marked.append(cand)
            level = cand
        hv[j, i] = result
    visited[...] = vis.reshape(ny + 4, w)[2:-2, 2:-2]


# -- simulation ------------------------------------------------------------------------


def _simulate(hv, start, params, mon):
    """The cloth simulation, in the library's sequential order (see :mod:`._clothsim`).

    Returns ``(heights, movable, n_iterations)``: inverted cloth heights
    (ny, nx) float64, free particles (ny, nx) bool, iterations run.
    """
    ts2 = params.time_step * params.time_step
    rig = params.rigidness
    cloth = SequentialCloth(hv, start, _NEIGHBOURS, (-_GRAVITY * ts2) * ts2,
                            _SINGLE_MOVE[rig], _DOUBLE_MOVE[rig])
    heights, movable, n_it = cloth.simulate(params.iterations, mon)
    mon.report(1.0)
    return heights, movable, n_it


# -- slope smoothing (the library's movableFilter) -----------------------------------------


def _slope_smoothing(pos, movable, hv, visited):
    """Pin slope parts of large free groups at their terrain height (in place)."""
    from scipy import ndimage
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    ny, nx = pos.shape
    cand = movable & ~visited
    four = np.array([[0, 1, 0], [1, 1, 1], [0, 1, 0]])
    labels, n = ndimage.label(cand, structure=four)
    if n == 0:
        return
    sizes = np.bincount(labels.ravel(), minlength=n + 1)
    big = sizes > _MIN_GROUP
    big[0] = False
    member = big[labels]
    if not member.any():
        return
    ok = member & (np.abs(pos - hv) < _HEIGHT_THRESHOLD)
    pinned = ~movable
    # the four neighbours: (this, other) slice pairs
    pairs = (((slice(None), slice(1, None)), (slice(None), slice(None, -1))),
             ((slice(None), slice(None, -1)), (slice(None), slice(1, None))),
             ((slice(1, None), slice(None)), (slice(None, -1), slice(None))),
             ((slice(None, -1), slice(None)), (slice(1, None), slice(None))))
    seed = np.zeros((ny, nx), dtype=bool)
    for this, other in pairs:
        seed[this] |= (ok[this] & pinned[other]
                       & (np.abs(hv[this] - hv[other]) < _SMOOTH_THRESHOLD)
                       & (pos[this] - hv[this] < _HEIGHT_THRESHOLD))
    # graph of small terrain steps between members
    idx = np.arange(ny * nx).reshape(ny, nx)
    e1 = ok[:, :-1] & ok[:, 1:] & (np.abs(hv[:, :-1] - hv[:, 1:]) < _SMOOTH_THRESHOLD)
    e2 = ok[:-1, :] & ok[1:, :] & (np.abs(hv[:-1, :] - hv[1:, :]) < _SMOOTH_THRESHOLD)
    ea = np.concatenate([idx[:, :-1][e1], idx[:-1, :][e2]])
    eb = np.concatenate([idx[:, 1:][e1], idx[1:, :][e2]])
    graph = coo_matrix((np.ones(ea.size, dtype=np.int8), (ea, eb)), shape=(nx * ny, nx * ny))
    _, comp = connected_components(graph, directed=False)
    comp = comp.reshape(ny, nx)
    reached = np.zeros(comp.max() + 1, dtype=bool)
    reached[comp[seed]] = True
    # Library quirk: a free neighbour left "visited" by the terrain search
    # stands for the group's first particle (x-major scan order).
    stale = movable & visited
    if stale.any():
        near_stale = np.zeros((ny, nx), dtype=bool)
        for this, other in pairs:
            near_stale[this] |= member[this] & stale[other]
        if near_stale.any():
            order_key = np.arange(nx)[None, :] * ny + np.arange(ny)[:, None]
            first = np.full(n + 1, np.iinfo(np.int64).max, dtype=np.int64)
            np.minimum.at(first, labels[member], order_key[member])
            fx, fy = first // ny, first % ny      # first particle of each group
            while True:
                src = near_stale & reached[comp] & ok
                lab = labels[src]
                tx, ty = fx[lab], fy[lab]
                good = (np.abs(hv[src] - hv[ty, tx]) < _SMOOTH_THRESHOLD) & ok[ty, tx]
                new = comp[ty[good], tx[good]]
                new = new[~reached[new]]
                if new.size == 0:
                    break
                reached[new] = True
    pin = ok & reached[comp]
    pos[pin] = pos[pin] + (hv[pin] - pos[pin])
    movable[pin] = False


# -- classification ---------------------------------------------------------------------------


def _bilinear(p00, p10, p01, p11, sx, sy):
    """The library's interpolation, in its order of operations."""
    omx = 1 - sx
    omy = 1 - sy
    f = p00 * omx * omy
    f += p01 * omx * sy
    f += p11 * sx * sy
    f += p10 * sx * omy
    return f


def _cell_coefficients(inv):
    """Per node ``(a, b, c, d)``: the cell's interpolation ``a + sx b + sy c + sx sy d``.

    The same bilinear interpolation as the library's (to rounding, ~1e-15
    relative), with one lookup per coefficient instead of per corner.
    Flattened (ny * nx,) arrays; the last row and column are unused.
    """
    ny, nx = inv.shape
    a = inv
    b = np.zeros_like(inv)
    c = np.zeros_like(inv)
    d = np.zeros_like(inv)
    b[:, :-1] = inv[:, 1:] - inv[:, :-1]
    c[:-1, :] = inv[1:, :] - inv[:-1, :]
    d[:-1, :-1] = (inv[1:, 1:] - inv[1:, :-1]) - b[:-1, :-1]
    return a.ravel(), b.ravel(), c.ravel(), d.ravel()


def _interpolate(coef, kk, sx, sy):
    a, b, c, d = coef
    f = d[kk]
    f *= sy
    f += b[kk]
    f *= sx
    t = c[kk]
    t *= sy
    f += t
    f += a[kk]
    return f


def _classify(xyz, inv, ox, oy, res, thr, mon, dtype=np.float64):
    """Ground mask and height above the cloth of every point.

    ``inv`` is the inverted cloth (the library's heights): a point's height
    above the cloth is ``z - (-f) = f + z`` with ``f`` the interpolated
    inverted cloth (the library's ``fxy - pc.y``).  The heights are
    computed in float64 and stored as ``dtype``; the ground test uses the
    float64 value.
    """
    n = len(xyz)
    ny, nx = inv.shape
    coef = _cell_coefficients(np.ascontiguousarray(inv, dtype=np.float64))
    height = np.empty(n, dtype=dtype)
    ground = np.empty(n, dtype=bool)
    kern = kernels(n)
    if kern is not None and xyz.dtype == np.float64:
        a, b, c, d = coef
        step = 1 << 22                  # a cancellation check every 4M points
        for s in range(0, n, step):
            mon.step(s / max(n, 1))
            kern.classify_points(xyz, s, min(n, s + step), a, b, c, d, float(ox), float(oy),
                                 float(res), int(nx), float(thr), ground, height)
        mon.report(1.0)
        return ground, height

    def work(part, w):
        for s, e in w.chunks(*part):
            dx = xyz[s:e, 0] - ox
            dy = xyz[s:e, 1] - oy
            c0 = (dx / res).astype(np.intp)
            r0 = (dy / res).astype(np.intp)
            sx = dx - c0 * res
            sx /= res
            sy = dy - r0 * res
            sy /= res
            kk = r0 * nx
            kk += c0
            f = _interpolate(coef, kk, sx, sy)
            f += xyz[s:e, 2]
            height[s:e] = f
            np.abs(f, out=f)
            np.less(f, thr, out=ground[s:e])

    _parallel(work, _split(n, _threads()), mon)
    return ground, height


# -- the staged API: simulate, smooth, heights ------------------------------------------


@dataclass(eq=False)
class Cloth:
    """A simulated cloth, between the stages of :func:`classify_ground`.

    :func:`simulate_cloth` makes one, :func:`smooth_cloth` post-processes a
    copy (the library's slope smoothing), :func:`cloth_heights` measures
    points against it.  Two cloths from one simulation (plain and smoothed)
    therefore cost one simulation.

    Attributes
    ----------
    x0, y0, resolution : float
        Node ``(0, 0)`` (minimum x and y) and the node spacing (m).
    inverted : ndarray of float64, shape (ny, nx)
        The library's (inverted) cloth heights: ``-inverted`` is the cloth.
    movable : ndarray of bool, shape (ny, nx)
        Particles still free at the end.
    terrain : ndarray of float64, shape (ny, nx)
        The inverted heights of the rasterised points under each node.
    visited : ndarray of bool, shape (ny, nx)
        Nodes that got their terrain height from the gap-filling search.
    iterations_run : int
    smoothed : bool
        Whether :func:`smooth_cloth` made it.
    """

    x0: float
    y0: float
    resolution: float
    inverted: np.ndarray
    movable: np.ndarray
    terrain: np.ndarray
    visited: np.ndarray
    iterations_run: int
    smoothed: bool = False

    def surface(self) -> ClothSurface:
        """The cloth in real heights (row 0 south), as :class:`ClothSurface`."""
        return ClothSurface(x0=self.x0, y0=self.y0, resolution=self.resolution,
                            heights=-self.inverted)


def simulate_cloth(xyz: np.ndarray, algorithm: CSF = CSF(), progress=None, is_cancelled=None,
                   bounds=None, lattice=None) -> Cloth:
    """Steps 1-3 of CSF: the cloth over ``xyz``, rasterised and simulated.

    Parameters
    ----------
    xyz : ndarray, shape (N, 3), float64
        Offset-subtracted coordinates.  Not modified.
    algorithm : CSF
    progress, is_cancelled : callable, optional
    bounds : (ndarray (3,), ndarray (3,)), optional
        ``(xyz.min(axis=0), xyz.max(axis=0))`` when the caller has them.
    lattice : sequence of float, (x, y) or (x, y, z), optional
        The smallest coordinates of a larger cloud that ``xyz`` was cut
        from (a tile of an estate), in the coordinates of ``xyz``.  The
        cloth's corner moves down onto that cloud's lattice of cloth nodes
        (by less than one cell) and, with z, the cloth starts where that
        cloud's would (if that is at most 200 m below the points' own
        lowest): so neighbouring tiles lay their cloths on the nodes of
        one run over the whole.  Default: the official CSF's cloth, on
        the points' own corner.

    Returns
    -------
    Cloth
        Without slope smoothing, whatever ``algorithm.slope_smoothing``
        says (see :func:`smooth_cloth`).

    Raises
    ------
    InputError, MemoryBudgetError, CancelledError
        As :func:`classify_ground`.
    """
    if not isinstance(algorithm, CSF):
        raise InputError(
            f"The algorithm must be a CSF parameter object (got {type(algorithm).__name__}).")
    mon = as_monitor(progress, is_cancelled)
    mon.check()
    xyz = _as_points(xyz)
    mn, mx = (None, None) if bounds is None else bounds
    if mn is None or not (np.all(np.isfinite(mn)) and np.all(np.isfinite(mx))) \
            or (mx[0] == mn[0] and mx[1] == mn[1]):
        mn, mx = _bounds(xyz)           # raises the cloth simulation's own message
    res = algorithm.cloth_resolution
    if lattice is not None:
        mn = _on_lattice(mn, lattice, res)
    _check_memory(mn, mx, res, algorithm.memory_budget)
    ox, oy, nx, ny = _cloth_geometry(mn, mx, res)
    mon.report(0.0)
    best = _nearest_points(xyz, ox, oy, res, nx, ny, mon.sub(0.0, 0.18), bounds=(mn, mx))
    nearest = np.full(nx * ny, np.nan)
    has = best >= 0
    nearest[has] = -xyz[best[has], 2]
    del best, has
    nearest = nearest.reshape(ny, nx)
    mon.check()
    hv, visited = _fill_heights(nearest, nx, ny)
    del nearest
    mon.step(0.2)
    start = -float(mn[2]) + _CLOTH_START
    pos, movable, n_it = _simulate(hv, start, algorithm, mon.sub(0.2, 1.0))
    return Cloth(float(ox), float(oy), float(res), pos, movable, hv, visited, int(n_it))


def smooth_cloth(cloth: Cloth) -> Cloth:
    """Step 4 of CSF, the library's slope smoothing, on a copy of ``cloth``."""
    pos = cloth.inverted.copy()
    movable = cloth.movable.copy()
    _slope_smoothing(pos, movable, cloth.terrain, cloth.visited)
    return replace(cloth, inverted=pos, movable=movable, smoothed=True)


def cloth_heights(xyz: np.ndarray, cloth, class_threshold: float, progress=None,
                  is_cancelled=None, dtype=np.float64):
    """Step 5 of CSF: ground mask and signed height above the cloth of every point.

    Parameters
    ----------
    xyz : ndarray, shape (N, 3), float64
    cloth : Cloth or ClothSurface
    class_threshold : float
        Points with ``|height| < class_threshold`` are ground.
    dtype : numpy dtype
        Of the heights (computed in float64 either way).

    Returns
    -------
    ground : ndarray of bool, shape (N,)
    height : ndarray of ``dtype``, shape (N,)
    """
    mon = as_monitor(progress, is_cancelled)
    inv = cloth.inverted if isinstance(cloth, Cloth) else -np.asarray(cloth.heights)
    return _classify(_as_points(xyz), inv, cloth.x0, cloth.y0, cloth.resolution,
                     float(class_threshold), mon, dtype=np.dtype(dtype))


def cloth_height_pair(xyz: np.ndarray, plain: Cloth, smoothed: Cloth, progress=None,
                      is_cancelled=None):
    """Heights above two cloths of one simulation (plain and slope-smoothed), float32.

    The same numbers as two calls of :func:`cloth_heights`, in one compiled
    pass, or (numpy) with the plain heights recomputed only next to the
    nodes the smoothing moved.

    Returns
    -------
    h_plain, h_smooth : ndarray of float32, shape (N,)
    """
    mon = as_monitor(progress, is_cancelled)
    xyz = _as_points(xyz)
    ox, oy, res = plain.x0, plain.y0, plain.resolution
    ny, nx = plain.inverted.shape
    kern = kernels(len(xyz))
    if kern is not None:
        n = len(xyz)
        h_plain = np.empty(n, dtype=np.float32)
        h_smooth = np.empty(n, dtype=np.float32)
        cp = _cell_coefficients(np.ascontiguousarray(plain.inverted, dtype=np.float64))
        cs = _cell_coefficients(np.ascontiguousarray(smoothed.inverted, dtype=np.float64))
        mon.check()
        kern.heights_two(xyz, *cp, *cs, float(ox), float(oy), float(res), int(nx), h_plain, h_smooth)
        mon.report(1.0)
        return h_plain, h_smooth
    _g, h_smooth = _classify(xyz, smoothed.inverted, ox, oy, res, 1.0, mon.sub(0.0, 0.9),
                             dtype=np.float32)
    del _g
    h_plain = h_smooth.copy()
    changed = (plain.inverted != smoothed.inverted).ravel()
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
            _g, h = _classify(xyz[sel], plain.inverted, ox, oy, res, 1.0, mon.sub(0.9, 1.0))
            h_plain[sel] = h
    mon.report(1.0)
    return h_plain, h_smooth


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

    map_blocks(work, n, _CHUNK)
    return keys


# -- the verb --------------------------------------------------------------------------------


def classify_ground(xyz: np.ndarray, algorithm: CSF = CSF(), progress=None,
                    is_cancelled=None, height_dtype=np.float64, lattice=None) -> GroundResult:
    """Classify ground points with the Cloth Simulation Filter.

    :func:`simulate_cloth`, :func:`smooth_cloth` when
    ``algorithm.slope_smoothing``, then :func:`cloth_heights`.

    Parameters
    ----------
    xyz : ndarray, shape (N, 3), float64
        Point coordinates, offset-subtracted (small numbers; see
        :meth:`PointCloud.xyz`).  Not modified.
    algorithm : CSF
        Parameters.
    progress, is_cancelled : callable, optional
        See :mod:`grove.core.progress`.  Cancellation is checked at least
        once per chunk of points and per simulation iteration.
    height_dtype : numpy dtype, default float64
        Type of :attr:`GroundResult.height`.  The heights are computed in
        float64 either way; ``np.float32`` stores them as a LAS extra
        dimension does, in half the memory.
    lattice : (x, y) or (x, y, z), optional
        The corner of the larger cloud that ``xyz`` is a tile of (see
        :func:`simulate_cloth`).

    Returns
    -------
    GroundResult

    Raises
    ------
    InputError
        Empty or tiny cloud, non-finite coordinates, no horizontal extent,
        invalid parameters.
    MemoryBudgetError
        The cloth would exceed ``algorithm.memory_budget`` (checked before
        anything is allocated).
    CancelledError
        ``is_cancelled`` returned True.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> xyz = np.column_stack([rng.random(2000) * 50, rng.random(2000) * 50,
    ...                        rng.normal(0, 0.05, 2000)])
    >>> xyz[:100, 2] += 5                        # some points 5 m up
    >>> r = classify_ground(xyz, CSF(cloth_resolution=1.0))
    >>> bool(r.ground[100:].all()), bool(r.ground[:100].any())
    (True, False)
    """
    mon = as_monitor(progress, is_cancelled)
    cloth = simulate_cloth(xyz, algorithm, mon.sub(0.0, 0.85), lattice=lattice)
    if algorithm.slope_smoothing:
        mon.check()
        cloth = smooth_cloth(cloth)
    mon.step(0.87)
    ground, height = cloth_heights(xyz, cloth, algorithm.class_threshold, mon.sub(0.87, 1.0),
                                   dtype=height_dtype)
    mon.report(1.0)
    return GroundResult(ground=ground, height=height, cloth=cloth.surface(),
                        iterations_run=cloth.iterations_run)
