"""Compiled (numba) kernels of the point-cloud I/O and a threading check.

Imported only through :func:`grove.core._compiled.jit.kernels`; each kernel
gives the numpy code's result to the last bit.
"""

from __future__ import annotations

import numba as nb
import numpy as np


@nb.njit(cache=True, parallel=True)
def _sum(a):
    s = 0.0
    for i in nb.prange(a.shape[0]):
        s += a[i]
    return s


def check_threads():
    """Run a tiny parallel kernel: raises when numba has no usable threading layer."""
    if _sum(np.ones(64)) != 64.0:  # pragma: no cover - a broken numba
        raise RuntimeError("numba's parallel kernels give wrong results")


# -- I/O ----------------------------------------------------------------------------


@nb.njit(cache=True, nogil=True, parallel=True)
def scale_coordinates(X, Y, Z, sx, sy, sz, ax, ay, az, out):
    """``out[:, d] = integer * scale + add`` for the three LAS coordinates (strided views)."""
    for i in nb.prange(out.shape[0]):
        out[i, 0] = X[i] * sx + ax
        out[i, 1] = Y[i] * sy + ay
        out[i, 2] = Z[i] * sz + az



@nb.njit(cache=True, nogil=True)
def records_in_box(raw, X, Y, sx, sy, ox, oy, x0, y0, x1, y1, out, j):
    """Copy the records whose coordinates lie in a closed box to ``out[j:]``; the new ``j``.

    ``raw`` (N, W) uint8 are the records, ``X, Y`` their integer coordinates
    (views); a record is in the box when ``X * sx + ox`` and ``Y * sy + oy``
    (laspy's scaled x and y) are within ``[x0, x1]`` and ``[y0, y1]``.  The kept
    records fill the rows of ``out`` from ``j`` on, in their order.
    """
    w = raw.shape[1]
    n = raw.shape[0]
    src = raw.reshape(n * w)
    dst = out.reshape(out.shape[0] * w)
    i = 0
    while i < n:
        x = X[i] * sx + ox
        y = Y[i] * sy + oy
        if x >= x0 and x <= x1 and y >= y0 and y <= y1:
            k = i + 1                       # a run of records in the box: copied at once
            while k < n:
                x = X[k] * sx + ox
                y = Y[k] * sy + oy
                if not (x >= x0 and x <= x1 and y >= y0 and y <= y1):
                    break
                k += 1
            dst[j * w:(j + k - i) * w] = src[i * w:k * w]
            j += k - i
            i = k + 1                       # record k is outside (or the end)
        else:
            i += 1
    return j


@nb.njit(cache=True, nogil=True, parallel=True)
def map_chunk(X, Y, Z, craw, cmask, fraw, wmask, sx, sy, sz, ax, ay, az, xyz, cls, wh):
    """One pass over a chunk of LAS records: coordinates, class and withheld flag.

    ``cls = craw & cmask``, ``wh = (fraw & wmask) != 0`` (the class and flag
    bytes of the point format); coordinates as :func:`scale_coordinates`.
    """
    for i in nb.prange(xyz.shape[0]):
        xyz[i, 0] = X[i] * sx + ax
        xyz[i, 1] = Y[i] * sy + ay
        xyz[i, 2] = Z[i] * sz + az
        cls[i] = craw[i] & cmask
        wh[i] = (fraw[i] & wmask) != 0



@nb.njit(cache=True, nogil=True, parallel=True)
def bounds(xyz, parts):
    """Per-part minima and maxima of an (N, 3) float64 array, one pass.

    Returns an array of shape (parts, 9): minima, maxima and, per axis,
    whether a NaN was seen (numpy's reduction gives NaN then).
    """
    n = xyz.shape[0]
    out = np.empty((parts, 9))
    step = (n + parts - 1) // parts
    for p in nb.prange(parts):
        s = p * step
        e = min(n, s + step)
        a0 = np.inf
        a1 = np.inf
        a2 = np.inf
        b0 = -np.inf
        b1 = -np.inf
        b2 = -np.inf
        n0 = False
        n1 = False
        n2 = False
        for i in range(s, e):
            x = xyz[i, 0]
            y = xyz[i, 1]
            z = xyz[i, 2]
            n0 |= x != x
            n1 |= y != y
            n2 |= z != z
            a0 = min(a0, x)
            b0 = max(b0, x)
            a1 = min(a1, y)
            b1 = max(b1, y)
            a2 = min(a2, z)
            b2 = max(b2, z)
        out[p, 0] = a0
        out[p, 1] = a1
        out[p, 2] = a2
        out[p, 3] = b0
        out[p, 4] = b1
        out[p, 5] = b2
        out[p, 6] = 1.0 if n0 else 0.0
        out[p, 7] = 1.0 if n1 else 0.0
        out[p, 8] = 1.0 if n2 else 0.0
    return out
