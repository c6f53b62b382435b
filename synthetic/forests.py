"""Generated forest canopy height models with known tree tops: a family for ``grove:pouringtrees``.

The plantation and orchard generators (:mod:`.scenes`) make point clouds;
tree detection in a forest starts from a canopy height model, so this family
draws CHMs directly, with the tree tops that can be seen from above as the
reference.  The blob markers of ``grove:pouringtrees``' generic defaults
were tuned on its seeds 0-9 (with real plots) and are validated on seeds
200-204 (docs/accuracy.md; seeds 100-104 were looked at while choosing).

Each member is a stand type; ``seed`` draws a stand of it:

=================  ==========================================================
member             stand (ranges drawn per scene, then per tree)
=================  ==========================================================
conifer_open       conical crowns 1.2-2.5 m in radius, 12-35 m high,
                   250-450 stems/ha, at least 3 m apart
conifer_dense      crowns 1.0-2.0 m, 15-40 m, 700-1100 stems/ha, at least
                   2 m apart (tall, narrow trees a few metres apart)
conifer_clumped    clumps of 2-4 conifers 1.8-3 m from the clump's first tree,
                   clump centres at least 6 m apart (trees of two clumps may
                   stand closer), 1.2-2.2 m crowns, 12-30 m
broadleaf          rounded crowns 3-6 m in radius, 12-28 m, 3-5 branch
                   bumps of 0.3-1.0 m on each (several maxima per crown),
                   80-200 stems/ha, at least 5 m apart
mixed              conifers (crowns 1.2-2.5 m) and broadleaf trees (3-5 m) half
                   and half, 250-400 stems/ha, at least 3 m apart, 12-32 m
two_storey         tall conifers (25-40 m, crowns 2-3 m) over a younger
                   storey (6-12 m, crowns 1-1.8 m) in their gaps
=================  ==========================================================

Every scene also varies the height noise (standard deviation 0.05-0.3 m),
lidar pits (1-8 % of the canopy cells fall 30-90 % of the way to the
ground, as first-return CHMs show) and the crown shape (a cone's exponent
0.8-1.6; a conifer crown's depth 40-70 % of the height, a broadleaf
dome's 20-35 %).  The CHM is drawn at
0.25 m and coarsened by the highest value of each block for 0.5 and 1 m
cells (``cell``).

Reference trees: the trees that show a top of their own (their crown is
the highest at the apex's cell, and that cell is a local maximum of the
noise-free canopy, not the shoulder of a taller crown), 5 m high or more,
more than 2 m inside the scene; ``heights`` are their drawn apex heights.
Suppressed trees are in ``all_tops`` only.  Score detections in the same window
(:meth:`ForestCHM.scored`): trees drawn outside the scene reach into its rim.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Dict

import numpy as np

from ..core.errors import InputError
from ..core.io.raster import GridSpec

__all__ = ["FOREST_FAMILY", "ForestCHM", "forest_member"]

#: the members of the forest family and what each one is
FOREST_FAMILY: Dict[str, str] = {
    "conifer_open": "conical crowns 1.2-2.5 m, 12-35 m high, 250-450 stems/ha, >= 3 m apart",
    "conifer_dense": "conical crowns 1.0-2.0 m, 15-40 m high, 700-1100 stems/ha, >= 2 m apart",
    "conifer_clumped": "clumps of 2-4 conifers 1.8-3 m apart, clumps >= 6 m apart",
    "broadleaf": "rounded crowns 3-6 m with 3-5 branch bumps each, 12-28 m, 80-200 stems/ha",
    "mixed": "conifers and broadleaf trees half and half",
    "two_storey": "tall conifers (25-40 m) over a younger storey (6-12 m) in their gaps",
}

#: a fixed random stream per member, so that a new member changes no other stand
_MEMBER_STREAM = {"conifer_open": 1, "conifer_dense": 2, "conifer_clumped": 3, "broadleaf": 4,
                  "mixed": 5, "two_storey": 6}

_X0, _Y0 = 500000.0, 5400000.0
_BASE_CELL = 0.25
_MARGIN = 6.0              # trees are drawn this far outside the scene too (no empty rim)


@dataclass(frozen=True)
class ForestCHM:
    """One generated stand.

    Attributes
    ----------
    chm : ndarray of shape ``grid.shape``, float32
        Canopy height (m), 0 on the ground.
    grid : GridSpec
    tops : ndarray of shape (T, 2)
        The reference trees' apexes (absolute x, y in m).
    heights : ndarray of shape (T,)
        Their heights (m).
    species : ndarray of shape (T,)
        ``'conifer'`` or ``'broadleaf'``.
    all_tops : ndarray of shape (N, 2)
        Every tree drawn in the scored window, suppressed ones included.
    window : tuple of float
        ``(xmin, ymin, xmax, ymax)`` of the scored window (absolute m): the scene less 2 m
        on every side, since trees outside the scene reach into its rim.
    """

    chm: np.ndarray
    grid: GridSpec
    tops: np.ndarray
    heights: np.ndarray
    species: np.ndarray
    all_tops: np.ndarray
    window: tuple

    def scored(self, xy: np.ndarray) -> np.ndarray:
        """Which of the points ``xy`` (shape (K, 2), absolute m) lie in the scored window (K,)."""
        xy = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        x0, y0, x1, y1 = self.window
        return (xy[:, 0] > x0) & (xy[:, 0] < x1) & (xy[:, 1] > y0) & (xy[:, 1] < y1)


def _disc_points(rng, lo, hi, n_max, dmin, existing=None):
    """Up to ``n_max`` uniform points in the square [lo, hi]² at least ``dmin`` apart (dart throwing)."""
    start = 0 if existing is None else len(existing)
    pts = np.empty((start + max(n_max, 0), 2), dtype=np.float64)
    if start:
        pts[:start] = existing
    k, tries = start, 0
    while k - start < n_max and tries < 60 * n_max:
        tries += 1
        p = rng.uniform(lo, hi, 2)
        if k and np.min(np.hypot(pts[:k, 0] - p[0], pts[:k, 1] - p[1])) < dmin:
            continue
        pts[k] = p
        k += 1
    return pts[start:k].copy()


def _stand(member, rng, size):
    """Trees of one stand: x, y (m in the scene), height, radius, kind (0 conifer, 1 broadleaf)."""
    area_ha = (size + 2 * _MARGIN) ** 2 / 1e4
    lo, hi = -_MARGIN, size + _MARGIN

    def conifers(n_per_ha, dmin, r, h, existing=None):
        xy = _disc_points(rng, lo, hi, int(n_per_ha * area_ha), dmin, existing)
        k = len(xy)
        return xy, rng.uniform(*h, k), rng.uniform(*r, k), np.zeros(k, np.int8)

    if member == "conifer_open":
        return conifers(rng.uniform(250, 450), 3.0, (1.2, 2.5), (12.0, 35.0))
    if member == "conifer_dense":
        return conifers(rng.uniform(700, 1100), 2.0, (1.0, 2.0), (15.0, 40.0))
    if member == "conifer_clumped":
        centres = _disc_points(rng, lo, hi, int(rng.uniform(90, 160) * area_ha), 6.0)
        pts = []
        for c in centres:
            m = int(rng.integers(2, 5))
            a0 = rng.uniform(0, 2 * math.pi)
            for j in range(m):
                d = rng.uniform(1.8, 3.0) * (0.0 if j == 0 else 1.0)
                a = a0 + 2 * math.pi * j / max(m - 1, 1)
                pts.append((c[0] + d * math.cos(a), c[1] + d * math.sin(a)))
        xy = np.asarray(pts).reshape(-1, 2)
        k = len(xy)
        return xy, rng.uniform(12.0, 30.0, k), rng.uniform(1.2, 2.2, k), np.zeros(k, np.int8)
    if member == "broadleaf":
        xy = _disc_points(rng, lo, hi, int(rng.uniform(80, 200) * area_ha), 5.0)
        k = len(xy)
        return xy, rng.uniform(12.0, 28.0, k), rng.uniform(3.0, 6.0, k), np.ones(k, np.int8)
    if member == "mixed":
        xy = _disc_points(rng, lo, hi, int(rng.uniform(250, 400) * area_ha), 3.0)
        k = len(xy)
        kind = (rng.random(k) < 0.5).astype(np.int8)
        r = np.where(kind == 1, rng.uniform(3.0, 5.0, k), rng.uniform(1.2, 2.5, k))
        return xy, rng.uniform(12.0, 32.0, k), r, kind
    if member == "two_storey":
        tall, h1, r1, k1 = conifers(rng.uniform(150, 300), 4.0, (2.0, 3.0), (25.0, 40.0))
        young = _disc_points(rng, lo, hi, int(rng.uniform(300, 600) * area_ha), 2.2, existing=tall)
        k = len(young)
        xy = np.vstack([tall, young])
        return (xy, np.r_[h1, rng.uniform(6.0, 12.0, k)], np.r_[r1, rng.uniform(1.0, 1.8, k)],
                np.r_[k1, np.zeros(k, np.int8)])
    raise InputError(f"Unknown forest member '{member}': expected one of {', '.join(FOREST_FAMILY)}.")


def forest_member(member: str, seed: int, size: float = 60.0, cell: float = 0.25) -> ForestCHM:
    """A stand of the forest family as a canopy height model with its visible tree tops.

    Parameters
    ----------
    member : str
        A key of :data:`FOREST_FAMILY`.
    seed : int
        Draws the stand (the same seed gives the same stand at every ``cell``).
    size : float
        Side of the square scene (m), default 60.
    cell : float
        CHM cell (m): 0.25 (drawn), or a multiple of it (the highest value of each block).

    Returns
    -------
    ForestCHM
    """
    f = int(round(cell / _BASE_CELL))
    if member not in FOREST_FAMILY:
        raise InputError(f"Unknown forest member '{member}': expected one of {', '.join(FOREST_FAMILY)}.")
    if f < 1 or abs(f * _BASE_CELL - cell) > 1e-9:
        raise InputError(f"The cell must be a multiple of {_BASE_CELL} m (got {cell}).")
    rng = np.random.default_rng([seed, _MEMBER_STREAM[member]])
    xy, h, r, kind = _stand(member, rng, size)
    n = int(round(size / _BASE_CELL))
    n -= n % f
    ext = n * _BASE_CELL                                   # the CHM's side (m), size rounded down
    c = (np.arange(n) + 0.5) * _BASE_CELL
    yy, xx = np.meshgrid(c[::-1], c, indexing="ij")       # row 0 north
    chm = np.zeros((n, n), dtype=np.float64)
    owner = np.full((n, n), -1, dtype=np.int64)
    p = rng.uniform(0.8, 1.6)                              # the cones' exponent, per scene
    for i in np.argsort(h):
        rad = r[i]
        r0 = max(int((ext - xy[i, 1]) / _BASE_CELL - rad / _BASE_CELL) - 1, 0)
        r1 = min(int((ext - xy[i, 1]) / _BASE_CELL + rad / _BASE_CELL) + 2, n)
        c0 = max(int(xy[i, 0] / _BASE_CELL - rad / _BASE_CELL) - 1, 0)
        c1 = min(int(xy[i, 0] / _BASE_CELL + rad / _BASE_CELL) + 2, n)
        if r0 >= r1 or c0 >= c1:
            continue
        dx = xx[r0:r1, c0:c1] - xy[i, 0]
        dy = yy[r0:r1, c0:c1] - xy[i, 1]
        d = np.hypot(dx, dy)
        depth = h[i] * rng.uniform(0.4, 0.7)
        if kind[i] == 0:
            z = h[i] - depth * (d / rad) ** p
        else:
            z = h[i] - 0.5 * depth * (d / rad) ** 2
            for _ in range(int(rng.integers(3, 6))):      # branch bumps: several maxima per crown
                a, q = rng.uniform(0, 2 * math.pi), rng.uniform(0.3, 0.7) * rad
                s = rng.uniform(0.6, 1.2)
                z = z + rng.uniform(0.3, 1.0) * np.exp(
                    -((dx - q * math.cos(a)) ** 2 + (dy - q * math.sin(a)) ** 2) / (2 * s * s))
            z = np.minimum(z, h[i])
        z = np.where(d <= rad, z, 0.0)
        win = chm[r0:r1, c0:c1]
        top = z > win
        win[top] = z[top]
        owner[r0:r1, c0:c1][top] = i
    canopy = chm > 0
    from scipy import ndimage

    peak = chm >= ndimage.maximum_filter(chm, size=3, mode="constant", cval=0.0) - 1e-9
    chm = chm + rng.normal(0.0, rng.uniform(0.05, 0.3), chm.shape) * canopy
    pits = canopy & (rng.random(chm.shape) < rng.uniform(0.01, 0.08))
    chm[pits] *= 1.0 - rng.uniform(0.3, 0.9, int(pits.sum()))
    chm = np.maximum(chm, 0.0).astype(np.float32)
    if f > 1:
        chm = chm.reshape(n // f, f, n // f, f).max(axis=(1, 3))
    grid = GridSpec(_X0, _Y0 + n * _BASE_CELL, cell, n // f, n // f)
    inside = (xy[:, 0] > 2) & (xy[:, 0] < ext - 2) & (xy[:, 1] > 2) & (xy[:, 1] < ext - 2)
    row = np.clip(((ext - xy[:, 1]) / _BASE_CELL).astype(int), 0, n - 1)
    col = np.clip((xy[:, 0] / _BASE_CELL).astype(int), 0, n - 1)
    # a reference shows a top of its own: its crown is the highest at its apex's cell and that
    # cell is a local maximum of the noise-free canopy (not a shoulder of a taller crown)
    visible = inside & (owner[row, col] == np.arange(len(h))) & peak[row, col] & (h >= 5.0)
    absolute = xy + np.array([_X0, _Y0])
    return ForestCHM(chm=chm, grid=grid, tops=absolute[visible], heights=h[visible],
                     species=np.where(kind[visible] == 1, "broadleaf", "conifer").astype(object),
                     all_tops=absolute[inside],
                     window=(_X0 + 2.0, _Y0 + 2.0, _X0 + ext - 2.0, _Y0 + ext - 2.0))
