"""Compiled (numba) kernels of the voxel filter (:mod:`grove.core.classify.voxel`).

Imported only through :func:`grove.core._compiled.jit.kernels`; the result
is the numpy code's to the last bit.  The numpy code sorts the points by
voxel; here a hash table numbers the voxels in order of first appearance and
a counting sort lists each voxel's points in ascending index, the order the
numpy code's stable sort gives them.  The centroid's sums repeat numpy's
``add.reduceat`` (the first point plus numpy's pairwise sum of the others)
and the squared distances its ``einsum`` (which, in numpy 1.24 on x86-64, adds x²
and z² first; another numpy build may add in another order), so every
comparison sees the same numbers.  Ties within the filter's tolerance would
absorb a last-bit difference anyway; ``tests/test_jit.py`` compares both
paths on clouds with exact ties, clumps and points on voxel boundaries.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

#: numpy's pairwise summation: blocks of this many values are summed unrolled by 8
_PW_BLOCK = 128
#: Knuth's multiplicative hash constant (2^64 / golden ratio)
_HASH = np.uint64(0x9E3779B97F4A7C15)


@nb.njit(cache=True, nogil=True, parallel=True)
def voxel_grid_indices(xyz, origin, s, tol, k):
    """``k[i] = floor((xyz[i] + origin) / s)`` with the boundary tolerance; the count of
    non-finite coordinates (those rows of ``k`` are left undefined)."""
    bad = 0
    for i in nb.prange(xyz.shape[0]):
        for a in range(3):
            q = (xyz[i, a] + origin[a]) / s
            if not math.isfinite(q):
                bad += 1
                k[i, a] = 0
                continue
            f = math.floor(q)
            if (f + 1.0 - q) < tol:
                f += 1.0
            k[i, a] = np.int64(f)
    return bad


@nb.njit(cache=True, nogil=True)
def _block_sum(v, lo, n):
    """numpy's ``pairwise_sum`` of ``v[lo:lo + n]`` for ``n <= 128`` (one block)."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += v[lo + i]
        return res
    else:
        r0 = v[lo]
        r1 = v[lo + 1]
        r2 = v[lo + 2]
        r3 = v[lo + 3]
        r4 = v[lo + 4]
        r5 = v[lo + 5]
        r6 = v[lo + 6]
        r7 = v[lo + 7]
        i = 8
        end = n - (n % 8)
        while i < end:
            r0 += v[lo + i]
            r1 += v[lo + i + 1]
            r2 += v[lo + i + 2]
            r3 += v[lo + i + 3]
            r4 += v[lo + i + 4]
            r5 += v[lo + i + 5]
            r6 += v[lo + i + 6]
            r7 += v[lo + i + 7]
            i += 8
        res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
        while i < n:
            res += v[lo + i]
            i += 1
        return res


@nb.njit(cache=True, nogil=True)
def _pairwise(v, lo, n):
    """numpy's ``pairwise_sum`` of ``v[lo:lo + n]`` (float64).

    numpy halves a run longer than a block (at a multiple of 8) and adds the
    halves' sums; the halving is unrolled here onto a stack (numba cannot
    cache a recursive function), adding in the same order.
    """
    if n <= _PW_BLOCK:
        return _block_sum(v, lo, n)
    t_lo = np.empty(64, np.int64)       # the runs still open (each halving at least halves n)
    t_n = np.empty(64, np.int64)
    t_state = np.empty(64, np.int64)    # 0: left half next, 1: right half next, 2: add them
    vals = np.empty(65, np.float64)
    vp = 0
    t_lo[0] = lo
    t_n[0] = n
    t_state[0] = 0
    sp = 1
    while sp > 0:
        top = sp - 1
        a, m = t_lo[top], t_n[top]
        if m <= _PW_BLOCK:
            vals[vp] = _block_sum(v, a, m)
            vp += 1
            sp -= 1
            continue
        n2 = m // 2
        n2 -= n2 % 8
        state = t_state[top]
        if state == 0:
            t_state[top] = 1
            t_lo[sp], t_n[sp], t_state[sp] = a, n2, 0
            sp += 1
        elif state == 1:
            t_state[top] = 2
            t_lo[sp], t_n[sp], t_state[sp] = a + n2, m - n2, 0
            sp += 1
        else:
            vals[vp - 2] = vals[vp - 2] + vals[vp - 1]
            vp -= 1
            sp -= 1
    return vals[0]


@nb.njit(cache=True, nogil=True)
def voxel_groups(k, kmin, span1, span2):
    """Number the voxels of ``k`` (N, 3) in order of first appearance.

    Returns ``(members, starts)``: the point indices voxel by voxel, each voxel's
    ascending, and where each voxel's run starts (plus the end, N).
    """
    n = k.shape[0]
    bits = 1
    while (1 << bits) < 2 * n:
        bits += 1
    size = 1 << bits
    mask = size - 1
    shift = np.uint64(64 - bits)
    table_key = np.full(size, -1, np.int64)
    table_gid = np.empty(size, np.int32)      # voxel numbers (a cloud in memory has < 2^31 points)
    gid = np.empty(n, np.int32)
    ng = 0
    for i in range(n):
        key = ((k[i, 0] - kmin[0]) * span1 + (k[i, 1] - kmin[1])) * span2 + (k[i, 2] - kmin[2])
        h = np.int64((np.uint64(key) * _HASH) >> shift)
        while True:
            tk = table_key[h]
            if tk == key:
                gid[i] = table_gid[h]
                break
            if tk == -1:
                table_key[h] = key
                table_gid[h] = ng
                gid[i] = ng
                ng += 1
                break
            h = (h + 1) & mask
    starts = np.zeros(ng + 1, np.int64)
    for i in range(n):
        starts[gid[i] + 1] += 1
    for g in range(ng):
        starts[g + 1] += starts[g]
    fill = starts[:ng].copy()
    members = np.empty(n, np.int64)
    for i in range(n):
        g = gid[i]
        members[fill[g]] = i
        fill[g] += 1
    return members, starts


@nb.njit(cache=True, nogil=True, parallel=True)
def voxel_nearest(xyz, members, starts, tol, keep):
    """Set ``keep[i]`` for the point of each voxel nearest its centroid (the lowest
    index among those within ``tol`` of the smallest squared distance)."""
    ng = starts.shape[0] - 1
    for g in nb.prange(ng):
        lo = starts[g]
        m = starts[g + 1] - lo
        if m == 1:
            keep[members[lo]] = True
            continue
        col = np.empty(m, np.float64)
        c = np.empty(3, np.float64)
        for a in range(3):
            for j in range(m):
                col[j] = xyz[members[lo + j], a]
            c[a] = (col[0] + _pairwise(col, 1, m - 1)) / m
        d2 = np.empty(m, np.float64)
        dmin = np.inf
        for j in range(m):
            p = members[lo + j]
            dx = xyz[p, 0] - c[0]
            dy = xyz[p, 1] - c[1]
            dz = xyz[p, 2] - c[2]
            d = (dx * dx + dz * dz) + dy * dy       # einsum's order (numpy 1.24, x86-64)
            d2[j] = d
            if d < dmin:
                dmin = d
        for j in range(m):
            if d2[j] <= dmin + tol:
                keep[members[lo + j]] = True
                break
