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


@nb.njit(cache=True, nogil=True)
def cell_tops(flat, inside, values, top):
    """``top[cell] = max(top[cell], values[i])`` over the inside points (float32 ``top``)."""
    for i in range(flat.shape[0]):
        if inside[i]:
            v = np.float32(values[i])
            if v > top[flat[i]]:
                top[flat[i]] = v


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


