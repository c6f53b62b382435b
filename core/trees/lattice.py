"""The planting lattice of a plantation, from the autocorrelation of its CHM.

Palms, orchards and most tree crops are planted on a regular grid
(triangular or square, sometimes with a longer distance between the rows
than along them).  The grid shows in the autocorrelation of the canopy
height model as a lattice of peaks: the two shortest independent peak
vectors ``v1``, ``v2`` span the grid's cell, so the area per planting
position is ``|v1 x v2|`` whatever the crowns look like: interlocking,
separated, small and young or large.  That makes it a better crown spacing
than the count of maxima wherever a grid exists; natural stands have no
lattice and :func:`planting_lattice` returns None there (none was found
on any of the NEON, MixedConifer or UAS plots).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

import numpy as np

#: a peak of the normalised autocorrelation counts from this value (noise and the side
#: lobes of single crowns stay below it in natural stands)
_MIN_PEAK = 0.15
#: the lattice's peaks are searched from 0.5 to 2 first-estimate spacings
_SEARCH = (0.5, 2.0)
#: peaks within this fraction of the strongest are "strong"
_STRONG = 0.6
#: the second vector is at least this many degrees off the first
_MIN_ANGLE = 40.0
#: the lattice's third vector (v1 - v2 or v1 + v2) must show at least this fraction of
#: the weaker of the two first peaks (two chance peaks do not make a grid)
_THIRD = 0.5
#: halfway to a peak the autocorrelation must fall to this fraction of it: a peak on the
#: flat ridge of continuous rows (hedgerows, row crops) is no planting position
_DIP = 0.5


@dataclass(frozen=True)
class Lattice:
    """A planting lattice (:func:`planting_lattice`).

    Attributes
    ----------
    spacing : float
        ``sqrt(|v1 x v2|)`` (m): the side of a square with the area of one
        planting position (0.93 times the planting distance of a triangular
        grid, the distance itself on a square one).
    v1, v2 : tuple of float
        The two shortest independent lattice vectors (m, x east, y north).
    strength : float
        The weaker of the two peaks of the normalised autocorrelation (0-1).
    """

    spacing: float
    v1: tuple
    v2: tuple
    strength: float

    @property
    def distances(self) -> tuple:
        """The planting distances along ``v1`` and ``v2`` (m)."""
        return (math.hypot(*self.v1), math.hypot(*self.v2))


def _high_pass(c, cell, min_height, sigma_m):
    from scipy import ndimage

    v = np.isfinite(c)
    z = np.where(v & (c >= min_height), c, 0.0).astype(np.float64)
    w = v.astype(np.float64)
    sig = sigma_m / cell
    mean = ndimage.gaussian_filter(z, sig, mode="nearest")
    norm = ndimage.gaussian_filter(w, sig, mode="nearest")
    with np.errstate(invalid="ignore", divide="ignore"):
        z = np.where(v, z - mean / np.maximum(norm, 1e-6), 0.0)
    return z, w


def _autocorrelation(tiles: Sequence[np.ndarray], cell: float, min_height: float, s0: float,
                     k: int):
    """Normalised autocorrelation (2k+1, 2k+1) of the high-passed tiles, summed over tiles."""
    tiles = [t for t in tiles if np.shape(t)[0] > k and np.shape(t)[1] > k]
    if not tiles:
        return None
    num = np.zeros((2 * k + 1, 2 * k + 1))
    den = np.zeros_like(num)
    for t in tiles:
        z, w = _high_pass(np.asarray(t, np.float64), cell, min_height, 1.1 * s0)
        H, W = z.shape
        shape = (2 * H, 2 * W)
        a = np.fft.fftshift(np.fft.irfft2(np.abs(np.fft.rfft2(z, s=shape)) ** 2, s=shape))
        m = np.fft.fftshift(np.fft.irfft2(np.abs(np.fft.rfft2(w, s=shape)) ** 2, s=shape))
        num += a[H - k:H + k + 1, W - k:W + k + 1]
        den += m[H - k:H + k + 1, W - k:W + k + 1]
    if den[k, k] < 1 or num[k, k] <= 0:
        return None
    acf = num / np.maximum(den, 1.0)
    return acf / acf[k, k]


def planting_lattice(tiles: Sequence[np.ndarray], cell: float, first_spacing: float,
                     min_height: float = 3.5) -> Optional[Lattice]:
    """The planting grid of a CHM, or None when it has none.

    The CHM (heights below ``min_height`` set to 0, minus its local mean
    over about one spacing, so that blocks of taller and lower trees do not
    count) is autocorrelated by FFT; peaks of the normalised autocorrelation
    of at least 0.15 between 0.5 and 2 ``first_spacing`` are the candidates.
    ``v1`` is the shortest of the peaks within 60 % of the strongest,
    ``v2`` the shortest peak at least 40 degrees off ``v1`` within 60 % of
    it, and the lattice is accepted only when its third vector (``v1 - v2``
    or ``v1 + v2``) shows a peak of at least half the weaker of the two,
    when the autocorrelation halfway to ``v1`` and to ``v2`` falls to half
    their peaks (the ridge of continuous rows has no planting positions),
    and when no strong peak lies inside the cell (at ``(v1 +- v2) / 2``: the
    cell would be smaller).  Otherwise None: no grid rather than a wrong one.

    Parameters
    ----------
    tiles : sequence of ndarray (H, W)
        The CHM, whole or as tiles (m, NaN = nodata), all with cells of
        ``cell``; their autocorrelations are summed.
    cell : float
        Cell size (m); about 0.5 m is plenty.
    first_spacing : float
        A first estimate of the crown spacing (m) that sets the search range.
    min_height : float

    Returns
    -------
    Lattice or None
    """
    from scipy import ndimage

    if not (first_spacing > 0 and math.isfinite(first_spacing)):
        return None
    s0 = float(first_spacing)
    k = int(math.ceil(_SEARCH[1] * s0 * 1.5 / cell)) + 2    # v1 +- v2 (up to 2.83 s0) inside
    acf = _autocorrelation(tiles, cell, min_height, s0, k)
    if acf is None:
        return None
    yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
    xm, ym = xx * cell, -yy * cell                       # map offsets: rows run south
    rr = np.hypot(xm, ym)
    size = max(3, int(0.3 * s0 / cell) | 1)
    peak = (acf >= ndimage.maximum_filter(acf, size=size)) & (acf >= _MIN_PEAK)
    peak &= (rr >= _SEARCH[0] * s0) & (rr <= _SEARCH[1] * s0)
    iy, ix = np.nonzero(peak)
    if len(iy) < 2:
        return None
    val = acf[iy, ix]
    vec = np.column_stack([xm[iy, ix], ym[iy, ix]])
    r = np.hypot(vec[:, 0], vec[:, 1])
    strong = np.nonzero(val >= _STRONG * val.max())[0]
    i1 = int(strong[np.argmin(r[strong])])
    v1, p1 = vec[i1], float(val[i1])
    best = None
    for j in np.nonzero(val >= _STRONG * p1)[0]:
        if j == i1:
            continue
        cross = abs(v1[0] * vec[j, 1] - v1[1] * vec[j, 0])
        if math.degrees(math.asin(min(1.0, cross / (r[i1] * r[j])))) < _MIN_ANGLE:
            continue
        if best is None or r[j] < r[best] - 0.5 * cell:
            best = int(j)
    if best is None:
        return None
    v2, p2 = vec[best], float(val[best])
    cross = abs(v1[0] * v2[1] - v1[1] * v2[0])

    def at(v, near=True):
        """The autocorrelation at offset ``v`` (m): the highest of its 3 x 3 cells, or its cell."""
        col, row = int(round(v[0] / cell)) + k, k - int(round(v[1] / cell))
        if not (1 <= row < 2 * k and 1 <= col < 2 * k):
            return 0.0
        return float(acf[row - 1:row + 2, col - 1:col + 2].max() if near else acf[row, col])

    weaker = min(p1, p2)
    if max(at(v1 - v2), at(v1 + v2)) < _THIRD * weaker:
        return None                                  # no third vector: not a grid
    if at(v1 / 2, False) > _DIP * p1 or at(v2 / 2, False) > _DIP * p2:
        return None                                  # a ridge, not a peak (continuous rows)
    if max(at((v1 + v2) / 2), at((v1 - v2) / 2)) >= _STRONG * weaker:
        return None                                  # a peak inside the cell: it is smaller
    return Lattice(spacing=math.sqrt(cross), v1=(float(v1[0]), float(v1[1])),
                   v2=(float(v2[0]), float(v2[1])), strength=weaker)
