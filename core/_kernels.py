"""Compiled (numba) kernels of the cloth simulation filter's hot loops.

Imported only through :func:`grove.core._jit.kernels`, which falls back on
the numpy code when numba is missing or disabled (``GROVE_NO_JIT=1``).
Every kernel does the numpy path's floating-point operations in the same
order (no ``fastmath``, so no contraction into fused multiply-adds): the
results are equal to the last bit, which the tests check.

The kernels are compiled on first use and cached next to this file (or in
numba's user cache when the plugin folder is read-only).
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


_FREE = 2
_PINNED = 1
_DAMP = 1.0 - 0.01
_EARLY_STOP = 0.005


@nb.njit(cache=True, nogil=True)
def cloth_iterations(pos, old, state, hv, rows, nx, ny, wp, off, acc, sgl, dbl, n_iter):
    """Up to ``n_iter`` iterations of the library's sequential cloth simulation, in place.

    Parameters
    ----------
    pos, old, hv : ndarray of float64, shape ((ny + 4) * wp,)
        Positions, previous positions and terrain heights of the particles
        on the grid padded by two ghost rows and columns on each side.
    state : ndarray of int8, same shape
        0 ghost, 1 pinned, 2 free.
    rows : ndarray of int64, shape (3, ny)
        Per row: the free particles, and the first and last column holding
        one (kept up to date; the columns only matter where there are any).
    off : ndarray of int64, shape (16,)
        Flat offsets of the 16 neighbours in the library's order.
    acc, sgl, dbl : float
        Gravity step and the constraint coefficients.

    Returns
    -------
    ran : int
        Iterations run.
    status : int
        0: all ran and the cloth still moves; 1: early stop (the largest
        move was below 0.005 m, not zero) after the last one; 2: no free
        particle is left (later iterations change nothing).
    """
    for t in range(n_iter):
        collide_verlet_rows(pos, old, state, hv, rows, 0, ny, nx, wp, acc, False, True)
        sweep_rows(pos, state, rows, 0, ny, nx, ny, wp, off, sgl, dbl)
        maxdiff, free = collide_verlet_rows(pos, old, state, hv, rows, 0, ny, nx, wp, acc,
                                            True, False)
        if maxdiff != 0.0 and maxdiff < _EARLY_STOP:
            return t + 1, 1
        if free == 0:
            return t + 1, 2
    return n_iter, 0


@nb.njit(cache=True, nogil=True, parallel=True)
def nearest_points(xyz, ox, oy, res, nx, ny, clip, parts):
    """Index of the horizontally nearest point of every node (-1: none), shape (ny * nx,).

    The library's rule: the node ``int(d / res + 0.5)`` away along x and
    y, the first point (in point order) at the smallest squared distance.
    ``parts`` contiguous ranges of points run in parallel and are merged
    in order (a later part wins only when strictly nearer).
    """
    n = xyz.shape[0]
    m = nx * ny
    best_d = np.full((parts, m), np.inf)
    best_i = np.full((parts, m), -1, dtype=np.int64)
    step = (n + parts - 1) // parts
    for p in nb.prange(parts):
        bd = best_d[p]
        bi = best_i[p]
        for i in range(p * step, min(n, (p + 1) * step)):
            x = xyz[i, 0]
            y = xyz[i, 1]
            col = int((x - ox) / res + 0.5)
            row = int((y - oy) / res + 0.5)
            if clip:
                col = min(col, nx - 1)
                row = min(row, ny - 1)
            dx = x - (ox + col * res)
            dy = y - (oy + row * res)
            d2 = dx * dx + dy * dy
            key = row * nx + col
            if d2 < bd[key]:
                bd[key] = d2
                bi[key] = i
    out = best_i[0].copy()
    for p in range(1, parts):
        d0 = best_d[0]
        for k in range(m):
            if best_d[p, k] < d0[k]:
                d0[k] = best_d[p, k]
                out[k] = best_i[p, k]
    return out


@nb.njit(cache=True, nogil=True, inline="always")
def _cell_of(xyz, i, ox, oy, res, nx):
    """Cloth cell ``kk`` of point ``i`` and its position ``(sx, sy)`` in the cell (0-1)."""
    dx = xyz[i, 0] - ox
    dy = xyz[i, 1] - oy
    c0 = int(dx / res)
    r0 = int(dy / res)
    return r0 * nx + c0, (dx - c0 * res) / res, (dy - r0 * res) / res


@nb.njit(cache=True, nogil=True, inline="always")
def _interpolate(a, b, c, d, kk, sx, sy):
    """``((d sy + b) sx + c sy) + a`` of cell ``kk``, in the numpy code's order."""
    f = d[kk] * sy
    f += b[kk]
    f *= sx
    f += c[kk] * sy
    f += a[kk]
    return f


@nb.njit(cache=True, nogil=True, parallel=True)
def classify_points(xyz, s0, s1, a, b, c, d, ox, oy, res, nx, thr, ground, height):
    """Height above the cloth and ground flag of points ``s0:s1`` (in place).

    ``a, b, c, d`` are the per-node cell coefficients of
    :func:`grove.core._csf._cell_coefficients`.
    """
    for i in nb.prange(s0, s1):
        kk, sx, sy = _cell_of(xyz, i, ox, oy, res, nx)
        h = _interpolate(a, b, c, d, kk, sx, sy) + xyz[i, 2]
        height[i] = h
        ground[i] = abs(h) < thr


@nb.njit(cache=True, nogil=True)
def bfs_fill(hv, val, near, vis, ghost, offsets, jj, ii, nx, ny, no_height):
    """The library's ``findHeightValByNeighbor`` for nodes ``(jj, ii)``, in order, in place.

    The same search as :func:`grove.core._csf._bfs_fill` (which documents
    it), on the grid padded by two ghost nodes (width ``nx + 4``): ``val``,
    ``near``, ``vis`` and ``ghost`` are flat padded arrays, ``hv`` is
    (ny, nx).  ``vis`` keeps the library's stale marks between searches.
    """
    w = nx + 4
    marked = np.empty(vis.size, dtype=np.int64)
    init = np.empty(offsets.size, dtype=np.int64)
    for t in range(jj.size):
        j = jj[t]
        i = ii[t]
        p = (j + 2) * w + i + 2
        n_init = 0
        for q in range(offsets.size):
            c = p + offsets[q]
            if not ghost[c]:
                init[n_init] = c
                n_init += 1
        if n_init == 0:
            hv[j, i] = no_height
            continue
        vis[p] = True
        n_marked = 0
        result = no_height
        # the level being searched: init first, then marked[lo:hi]
        lo = -1
        hi = -1
        while True:
            if lo < 0:                     # the level: init first, then marked[lo:hi]
                src, q0, q1 = init, 0, n_init
            else:
                src, q0, q1 = marked, lo, hi
            found = -1
            for q in range(q0, q1):
                if val[src[q]]:
                    found = src[q]
                    break
            if found >= 0:
                result = near[found]
                for q in range(n_marked):
                    vis[marked[q]] = False
                for q in range(n_init):
                    vis[init[q]] = False
                break
            start = n_marked
            for q in range(q0, q1):
                for r in range(offsets.size):
                    c = src[q] + offsets[r]
                    if not vis[c]:
                        vis[c] = True
                        marked[n_marked] = c
                        n_marked += 1
            if n_marked == start:
                break
            lo = start
            hi = n_marked
        hv[j, i] = result


# -- the orchard map's per-point stages ---------------------------------------------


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


# -- I/O ----------------------------------------------------------------------------


@nb.njit(cache=True, nogil=True, parallel=True)
def scale_coordinates(X, Y, Z, sx, sy, sz, ax, ay, az, out):
    """``out[:, d] = integer * scale + add`` for the three LAS coordinates (strided views)."""
    for i in nb.prange(out.shape[0]):
        out[i, 0] = X[i] * sx + ax
        out[i, 1] = Y[i] * sy + ay
        out[i, 2] = Z[i] * sz + az


# -- the cloth simulation on two threads -----------------------------------------------


@nb.njit(cache=True, nogil=True)
def collide_verlet_rows(pos, old, state, hv, rows, r0, r1, nx, wp, acc, collide, verlet):
    """Rows ``r0 .. r1-1``: the terrain collision of the previous iteration, then the Verlet step.

    Each particle's collision (with its share of the largest move) comes
    before its own Verlet step, as in the library, where all collisions of
    an iteration precede all Verlet steps of the next.  Returns
    ``(largest move, free particles left)`` of these rows.
    """
    maxdiff = 0.0
    free = 0
    for j in range(r0, r1):
        if rows[0, j] == 0:
            continue
        base = (j + 2) * wp + 2
        left = 0
        first = nx
        last = -1
        for k in range(base + rows[1, j], base + rows[2, j] + 1):
            if state[k] != _FREE:
                continue
            if collide:
                d = abs(old[k] - pos[k])
                if d > maxdiff:
                    maxdiff = d
                h = hv[k]
                if pos[k] < h:
                    pos[k] = pos[k] + (h - pos[k])
                    state[k] = _PINNED
                    continue
            left += 1
            c = k - base
            if c < first:
                first = c
            last = c
            if verlet:
                p = pos[k]
                pos[k] = (p + (p - old[k]) * _DAMP) + acc
                old[k] = p
        rows[0, j] = left
        rows[1, j] = first
        rows[2, j] = last
        free += left
    return maxdiff, free


@nb.njit(cache=True, nogil=True)
def sweep_rows(pos, state, rows, r0, r1, nx, ny, wp, off, sgl, dbl):
    """The constraint sweep of rows ``r0 .. r1-1`` in raster order (as :func:`cloth_iterations`).

    A particle's 16 neighbours lie within two rows and two columns, so only
    the columns within two of a free particle in the rows within two can
    change: the rest of the row (pinned particles with no free neighbour)
    is skipped, as are whole rows with no free particle near.
    """
    for j in range(r0, r1):
        near = 0
        lo = nx
        hi = -1
        for jj in range(max(0, j - 2), min(ny, j + 3)):
            if rows[0, jj] > 0:
                near += rows[0, jj]
                lo = min(lo, rows[1, jj])
                hi = max(hi, rows[2, jj])
        if near == 0:
            continue
        base = (j + 2) * wp + 2
        for k in range(base + max(0, lo - 2), base + min(nx, hi + 3)):
            s1 = state[k]
            for q in range(off.shape[0]):
                k2 = k + off[q]
                s2 = state[k2]
                if s1 == _FREE:
                    if s2 == _FREE:
                        c = (pos[k2] - pos[k]) * dbl
                        pos[k] = pos[k] + c
                        pos[k2] = pos[k2] - c
                    elif s2 == _PINNED:
                        pos[k] = pos[k] + (pos[k2] - pos[k]) * sgl
                elif s1 == _PINNED and s2 == _FREE:
                    pos[k2] = pos[k2] - (pos[k2] - pos[k]) * sgl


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
def heights_two(xyz, a1, b1, c1, d1, a2, b2, c2, d2, ox, oy, res, nx, h1, h2):
    """Heights above two cloths of the same grid in one pass (as :func:`classify_points`)."""
    for i in nb.prange(xyz.shape[0]):
        kk, sx, sy = _cell_of(xyz, i, ox, oy, res, nx)
        z = xyz[i, 2]
        h1[i] = _interpolate(a1, b1, c1, d1, kk, sx, sy) + z
        h2[i] = _interpolate(a2, b2, c2, d2, kk, sx, sy) + z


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
