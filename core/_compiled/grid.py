"""Compiled (numba) kernels of the orchard map's per-point stages.

Imported only through :func:`grove.core._compiled.jit.kernels`; each kernel
gives the numpy code's result to the last bit.
"""

from __future__ import annotations

import numba as nb
import numpy as np


@nb.njit(cache=True, nogil=True, parallel=True)
def cell_indices(xyz, x0, y0, xmin, ymax, cell, width, height, flat, inside):
    """Map cell (flat, row 0 north) and inside flag of every point, in place.

    ``x0, y0`` turn the offset-subtracted coordinates into absolute ones;
    the rest is :meth:`grove.core.OccupancyCounter.cell_index`'s arithmetic.
    """
    eps = 1e-6
    for i in nb.prange(xyz.shape[0]):
        fc = ((xyz[i, 0] + x0) - xmin) / cell
        fr = (ymax - (xyz[i, 1] + y0)) / cell
        inside[i] = (fc > -eps) and (fc < width + eps) and (fr > -eps) and (fr < height + eps)
        col = min(max(int(np.floor(fc)), 0), width - 1)
        row = min(max(int(np.floor(fr)), 0), height - 1)
        flat[i] = row * width + col


@nb.njit(cache=True, nogil=True)
def count_cells(flat, inside, off, n, k):
    """``n[cell] += 1`` for the inside points, ``k[cell] += 1`` for the off-ground ones.

    Returns the number of points outside the grid.
    """
    outside = 0
    for i in range(flat.shape[0]):
        if inside[i]:
            c = flat[i]
            n[c] += 1
            if off[i]:
                k[c] += 1
        else:
            outside += 1
    return outside


@nb.njit(cache=True, nogil=True, parallel=True)
def cell_counts_tops(flat, inside, ground, height, n, k, top, parts):
    """Points, off-ground points and the highest ``height`` per cell, in ``parts`` bands of cells.

    Each band is one task that reads every point and writes only its own cells.
    """
    cells = n.shape[0]
    for p in nb.prange(parts):
        lo = cells * p // parts
        hi = cells * (p + 1) // parts
        for i in range(flat.shape[0]):
            c = flat[i]
            if c < lo or c >= hi or not inside[i]:
                continue
            n[c] += 1
            if not ground[i]:
                k[c] += 1
            v = np.float32(height[i])
            if v > top[c]:
                top[c] = v


@nb.njit(cache=True, nogil=True, parallel=True)
def side_cells(n, k, top, width, rows, step, side):
    """The side rule's cells (:func:`grove.core.occupancy.orchard._obstacle_sides`), into ``side``.

    ``n``, ``k``, ``top`` from :func:`cell_counts_tops`.
    """
    s = np.float32(step)
    for r in nb.prange(rows):
        for c in range(width):
            i = r * width + c
            side[i] = False
            if n[i] == 0 or k[i] >= n[i] - k[i]:
                continue
            best = np.float32(-np.inf)
            for dr in range(-1, 2):
                rr = r + dr
                if rr < 0 or rr >= rows:
                    continue
                for dc in range(-1, 2):
                    cc = c + dc
                    if cc < 0 or cc >= width:
                        continue
                    j = rr * width + cc
                    if n[j] > 0 and k[j] >= n[j] - k[j] and top[j] > best:
                        best = top[j]
            side[i] = np.float32(best - top[i]) >= s


@nb.njit(cache=True, nogil=True, parallel=True)
def side_points(flat, inside, ground, height, above, side, lift, climb, out):
    """The side rule's per-point test (:func:`grove.core.occupancy.orchard._obstacle_sides`)."""
    g = np.float32(lift)
    c = np.float32(climb)
    for i in nb.prange(flat.shape[0]):
        h = height[i]
        out[i] = (inside[i] and ground[i] and side[flat[i]] and h >= g
                  and np.float32(h - above[i]) >= c)


@nb.njit(cache=True, nogil=True)
def under_obstacles(flat, z, off, cells, gap, out):
    """Ground points ``gap`` or more below an off-ground point of their cell (float32 tops)."""
    top = np.full(cells, -np.inf, dtype=np.float32)
    for i in range(flat.shape[0]):
        if off[i]:
            v = np.float32(z[i])
            if v > top[flat[i]]:
                top[flat[i]] = v
    g = np.float32(gap)
    for i in range(flat.shape[0]):
        lim = top[flat[i]] - g
        out[i] = (not off[i]) and z[i] <= lim


@nb.njit(cache=True, nogil=True)
def tall_cells(flat, inside, height, min_height, tall):
    """``tall[cell] = 1`` where an inside point's float32 height is ``min_height`` or more (NaN never)."""
    h = np.float32(min_height)
    for i in range(flat.shape[0]):
        if inside[i] and np.float32(height[i]) >= h:
            tall[flat[i]] = 1


@nb.njit(cache=True, nogil=True, parallel=True)
def low_points(flat, inside, low, out):
    """``out[i] = inside[i] and low[flat[i]]``."""
    for i in nb.prange(flat.shape[0]):
        out[i] = inside[i] and low[flat[i]]


@nb.njit(cache=True, nogil=True, inline="always")
def _copy_row(src, i, dst, j):
    dst[j, 0] = src[i, 0]
    dst[j, 1] = src[i, 1]
    dst[j, 2] = src[i, 2]


@nb.njit(cache=True, nogil=True)
def compact_rows(a, mask):
    """``a[mask]`` moved into the first rows of ``a`` itself; returns the count.

    The j-th kept row comes from a row >= j, so the sequential pass never
    overwrites a row before reading it.
    """
    j = 0
    for i in range(a.shape[0]):
        if mask[i]:
            if i != j:
                _copy_row(a, i, a, j)
            j += 1
    return j


@nb.njit(cache=True, nogil=True, parallel=True)
def take_rows(a, mask, parts):
    """``a[mask]`` for an (N, 3) array, in ``parts`` blocks in parallel."""
    n = a.shape[0]
    step = (n + parts - 1) // parts
    counts = np.zeros(parts + 1, dtype=np.int64)
    for p in nb.prange(parts):
        c = 0
        for i in range(p * step, min(n, (p + 1) * step)):
            if mask[i]:
                c += 1
        counts[p + 1] = c
    for p in range(parts):
        counts[p + 1] += counts[p]
    out = np.empty((counts[parts], 3), dtype=a.dtype)
    for p in nb.prange(parts):
        j = counts[p]
        for i in range(p * step, min(n, (p + 1) * step)):
            if mask[i]:
                _copy_row(a, i, out, j)
                j += 1
    return out


