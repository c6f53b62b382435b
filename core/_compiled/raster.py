"""Compiled (numba) kernels of the canopy height model (:mod:`grove.core.trees.chm`).

Imported only through :func:`grove.core._compiled.jit.kernels`; each kernel
gives the numpy code's result to the last bit.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np


@nb.njit(cache=True, nogil=True, parallel=True)
def clipped_cells(x, y, xmin, ymax, cell, width, height, out):
    """``out[i]`` = the flat cell (row 0 north) of point ``i``, clipped into the grid
    (:func:`grove.core.trees.chm._cell_index`'s arithmetic)."""
    for i in nb.prange(x.shape[0]):
        col = np.int64(math.floor((x[i] - xmin) / cell))
        row = np.int64(math.floor((ymax - y[i]) / cell))
        col = min(max(col, 0), width - 1)
        row = min(max(row, 0), height - 1)
        out[i] = row * width + col


@nb.njit(cache=True, nogil=True)
def highest_per_cell(idx, z, z0, quantum, out):
    """``out[c]`` = the highest ``z`` of cell ``c`` quantised as
    :func:`grove.core.trees.chm.rasterize_max` does (``z0 + rint((z - z0) / quantum)
    * quantum``, as float32); cells without points are left as they are."""
    best = np.full(out.shape[0], -1, np.int32)        # quantised heights are < 2^24
    for i in range(idx.shape[0]):
        q = np.int32(np.rint((z[i] - z0) / quantum))
        c = idx[i]
        if q > best[c]:
            best[c] = q
    for c in range(out.shape[0]):
        if best[c] >= 0:
            out[c] = np.float32(z0 + best[c] * quantum)
