"""Voxel-grid subsampling: one real point per occupied voxel.

The voxel grid is aligned to multiples of the voxel size in the cloud's CRS
coordinates, so that two tiles or two flights of the same site are
subsampled on the same grid.  Each occupied voxel keeps exactly one *real*
point (never a synthetic centroid, so every attribute of the kept point is
the original one): the point nearest to the centroid of the voxel's points.
Ties (squared distances equal within 1e-6 voxel size squared, as two
points of a voxel are from their midpoint) go to the lowest point index, which
makes the result deterministic and independent of the number of threads.

Two entry points:

:func:`voxel_filter`
    In memory, on an ``(N, 3)`` array; returns the kept indices.
:func:`voxel_filter_file`
    Streams a LAS/LAZ file of any size with bounded memory (see its notes)
    and writes the kept points, with every attribute, to a new file.

Voxel of a point
----------------
With global coordinates ``g = xyz + origin`` and voxel size ``s`` the voxel
index along each axis is ``floor(g / s)``.  Binary floating point cannot
represent most decimal multiples of ``s`` (``0.3 / 0.1 = 2.9999999999999996``),
so a coordinate within ``1e-6`` voxel below a boundary counts in the upper
voxel, as its decimal value says it should.  LAS coordinates are quantised
to at least ``1e-4`` m in practice, far coarser than that tolerance.

With numba (:mod:`grove.core._compiled.jit`) :func:`voxel_filter` and
:func:`voxel_indices` run compiled kernels for large clouds, which keep the
same points to the last bit (about 2× faster, with a lower peak).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Optional

import numpy as np

from .._compiled.jit import kernels
from ..errors import CancelledError, InputError, MemoryBudgetError
from ..io._laspy_shim import vlr_list
from ..io.crs import crs_of_header
from ..io.crs import units as crs_units
from ..io.las import (
    _is_compressed,
    _laspy,
    _require_laz_backend,
    atomic_output,
    check_input_path,
    check_output_path,
)
from ..progress import as_monitor

__all__ = ["voxel_filter", "voxel_filter_file", "VoxelFileResult", "voxel_indices"]

#: a coordinate closer than this (in voxel units) below a boundary counts above it
_BOUNDARY_TOL = 1e-6
#: squared distances within this many voxel-size^2 of the minimum are ties.
#: Two points of a voxel are equidistant from their midpoint, which float
#: rounding would otherwise break either way: local coordinates of UTM-sized
#: clouds carry ~1e-9 m of rounding, so squared distances ~1e-10 m^2.
_TIE_TOL = 1e-6
#: bytes of state per occupied voxel in the streaming filter (key, sums,
#: count, centroid, minimum distance) with the merge and sort copies (measured)
_BYTES_PER_VOXEL = 176
#: default memory budget of the streaming filter's per-voxel state
DEFAULT_VOXEL_BUDGET = 2 * 1024 ** 3

_NOT_FINITE = ("Some coordinates are not finite (NaN or infinite). Remove those "
               "points first, for example with PDAL's filters.range.")


def _check_voxel_size(voxel_size) -> float:
    try:
        s = float(voxel_size)
    except (TypeError, ValueError):
        raise InputError(
            f"The voxel size {voxel_size!r} is not a number. Give a positive "
            "size in metres, for example 0.1.") from None
    if not np.isfinite(s) or s <= 0:
        raise InputError(
            f"The voxel size must be positive (got {voxel_size}). Give a size "
            "in metres, for example 0.1 (the palm paper's minimum distance).")
    return s


def voxel_indices(xyz: np.ndarray, voxel_size: float,
                  origin: Optional[np.ndarray] = None) -> np.ndarray:
    """Integer voxel coordinates of points, aligned to multiples of the size.

    Parameters
    ----------
    xyz : ndarray, shape (N, 3)
        Coordinates, possibly relative to ``origin``.
    voxel_size : float
        Edge of the cubic voxels, in CRS units (> 0).
    origin : array-like, shape (3,), optional
        Added to ``xyz`` before voxelising, so that the grid is aligned in
        CRS coordinates (pass ``PointCloud.origin`` with ``PointCloud.xyz()``).

    Returns
    -------
    ndarray, shape (N, 3), int64
        ``floor((xyz + origin) / voxel_size)`` with the boundary tolerance
        explained in the module notes.
    """
    s = _check_voxel_size(voxel_size)
    xyz = np.asarray(xyz, dtype=np.float64)
    kern = kernels(xyz.size)
    if kern is not None and xyz.ndim == 2 and xyz.shape[1] == 3:
        o = np.zeros(3) if origin is None else np.asarray(origin, dtype=np.float64).reshape(3)
        k = np.empty(xyz.shape, dtype=np.int64)
        if kern.voxel_grid_indices(np.ascontiguousarray(xyz), o, s, _BOUNDARY_TOL, k):
            raise InputError(_NOT_FINITE)
        return k
    if origin is not None:
        q = (xyz + np.asarray(origin, dtype=np.float64).reshape(1, 3)) / s
    else:
        q = xyz / s
    k = np.floor(q)
    # points a hair below the next boundary belong to the next voxel
    k += (k + 1.0 - q) < _BOUNDARY_TOL
    if not np.all(np.isfinite(k)):
        raise InputError(_NOT_FINITE)
    return k.astype(np.int64)


def _spans(kmin: np.ndarray, kmax: np.ndarray) -> Optional[tuple]:
    """The voxel grid's extent along x, y, z, or None if one int64 key per voxel would
    overflow."""
    span = [int(b) - int(a) + 1 for a, b in zip(kmin, kmax)]   # Python ints: no overflow here
    if span[0] * span[1] * span[2] >= 2 ** 62:
        return None
    return tuple(span)


def _pack_keys(k: np.ndarray, kmin: np.ndarray, kmax: np.ndarray) -> Optional[np.ndarray]:
    """One int64 key per voxel (row-major over x, y, z), or None if it would overflow."""
    span = _spans(kmin, kmax)
    if span is None:
        return None
    d = k - kmin
    return (d[:, 0] * int(span[1]) + d[:, 1]) * int(span[2]) + d[:, 2]


def _group(k: np.ndarray):
    """Sort points by voxel: (order, starts, group id of each sorted point)."""
    n = len(k)
    keys = _pack_keys(k, k.min(axis=0), k.max(axis=0))
    if keys is not None:
        order = np.argsort(keys, kind="stable")
        sk = keys[order]
        change = np.empty(n, dtype=bool)
        change[0] = True
        np.not_equal(sk[1:], sk[:-1], out=change[1:])
    else:  # absurd extents: lexicographic sort of the three indices
        order = np.lexsort((np.arange(n), k[:, 2], k[:, 1], k[:, 0]))
        sk = k[order]
        change = np.empty(n, dtype=bool)
        change[0] = True
        np.any(sk[1:] != sk[:-1], axis=1, out=change[1:])
    starts = np.flatnonzero(change)
    group = np.cumsum(change) - 1
    return order, starts, group


def _tie_tolerance(s: float) -> float:
    """Squared distances closer than this (m^2) count as equal (a tie)."""
    return _TIE_TOL * s * s


def _nearest_to_centroid(xyz_sorted: np.ndarray, starts: np.ndarray,
                         group: np.ndarray, tol: float) -> np.ndarray:
    """Position (in the sorted order) of the point nearest each group's centroid.

    Squared distances within ``tol`` of the group's minimum are ties; within a
    group the sorted order is ascending original index (stable sort), so the
    first of the tied points is the lowest index.
    """
    counts = np.diff(np.append(starts, len(xyz_sorted)))
    centroid = np.add.reduceat(xyz_sorted, starts, axis=0) / counts[:, None]
    diff = xyz_sorted - centroid[group]
    d2 = np.einsum("ij,ij->i", diff, diff)
    dmin = np.minimum.reduceat(d2, starts)
    cand = np.flatnonzero(d2 <= dmin[group] + tol)
    gcand = group[cand]
    first = np.empty(len(cand), dtype=bool)
    first[0] = True
    np.not_equal(gcand[1:], gcand[:-1], out=first[1:])
    return cand[first]


def voxel_filter(xyz: np.ndarray, voxel_size: float, progress=None, is_cancelled=None,
                 origin: Optional[np.ndarray] = None) -> np.ndarray:
    """Indices of the points a voxel-grid subsampling keeps.

    Parameters
    ----------
    xyz : ndarray, shape (N, 3)
        Point coordinates (float).  ``PointCloud.xyz()`` gives them relative
        to ``PointCloud.origin``; pass that as ``origin`` so the voxels are
        aligned in CRS coordinates.
    voxel_size : float
        Edge of the cubic voxels, in CRS units (metres), > 0.
    progress, is_cancelled : callable, optional
        See :mod:`grove.core.progress`.
    origin : array-like, shape (3,), optional
        Added to ``xyz`` before voxelising (default: zero).

    Returns
    -------
    ndarray, shape (K,), int64
        Ascending indices into ``xyz``: exactly one point per occupied voxel,
        the one nearest to the centroid of that voxel's points (lowest index
        on ties).

    Raises
    ------
    InputError
        For a voxel size that is not positive or non-finite coordinates.

    Examples
    --------
    >>> import numpy as np
    >>> pts = np.array([[0.1, 0.1, 0.1], [0.2, 0.2, 0.2], [0.9, 0.9, 0.9],
    ...                 [1.5, 0.5, 0.5]])
    >>> voxel_filter(pts, 1.0).tolist()   # centroid of the first voxel is (0.4,)*3
    [1, 3]
    """
    mon = as_monitor(progress, is_cancelled)
    s = _check_voxel_size(voxel_size)
    xyz = np.asarray(xyz, dtype=np.float64)
    if xyz.ndim != 2 or xyz.shape[1] != 3:
        raise InputError(f"Expected an (N, 3) array of coordinates, got shape {xyz.shape}.")
    if len(xyz) == 0:
        return np.zeros(0, dtype=np.int64)
    mon.check()
    kern = kernels(len(xyz)) if len(xyz) < 2 ** 31 - 1 else None   # voxel numbers are int32
    if kern is not None:
        xyz = np.ascontiguousarray(xyz)         # once, for both kernels
    k = voxel_indices(xyz, s, origin)
    mon.step(0.2)
    span = None
    if kern is not None:
        kmin = k.min(axis=0)
        span = _spans(kmin, k.max(axis=0))
    if span is not None:
        # compiled: the same points as the numpy code below (see grove.core._compiled.voxel)
        members, starts = kern.voxel_groups(k, kmin, span[1], span[2])
        del k
        mon.step(0.6)
        keep = np.zeros(len(xyz), dtype=bool)
        kern.voxel_nearest(xyz, members, starts, _tie_tolerance(s), keep)
        mon.report(1.0)
        return np.flatnonzero(keep).astype(np.int64, copy=False)
    order, starts, group = _group(k)
    del k
    mon.step(0.6)
    pos = _nearest_to_centroid(xyz[order], starts, group, _tie_tolerance(s))
    kept = np.sort(order[pos])
    mon.report(1.0)
    return kept.astype(np.int64, copy=False)


# ---------------------------------------------------------------------------
# Streaming
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class VoxelFileResult:
    """What :func:`voxel_filter_file` did.

    Attributes
    ----------
    n_input : int
        Points read.
    n_kept : int
        Points written (= occupied voxels).
    n_stripes : int
        Number of x-stripes the voxel state was split into to stay within the
        memory budget (1 when it fitted at once).
    path : str
        The output file.
    """

    n_input: int
    n_kept: int
    n_stripes: int
    path: str


class _Reader:
    """Re-openable chunked reader giving local float64 xyz like PointCloud.xyz()."""

    def __init__(self, path, chunk_size):
        laspy = _laspy()
        self.laspy = laspy
        self.path = path
        self.chunk_size = int(chunk_size)
        self.kwargs = {}
        if path.lower().endswith(".laz") or _is_compressed(path):
            self.kwargs["laz_backend"] = _require_laz_backend(laspy, path)
        try:
            with laspy.open(path, **self.kwargs) as reader:
                self.header = copy.deepcopy(reader.header)
                evlrs = getattr(reader, "evlrs", None)
                if evlrs is None:
                    evlrs = getattr(reader.header, "evlrs", None)
                self.evlrs = copy.deepcopy(evlrs) if evlrs else None
        except Exception as exc:
            raise InputError(
                f"The point cloud '{path}' could not be read: {exc}. The file may "
                "be damaged or truncated; try opening it in CloudCompare.") from exc
        hdr = self.header
        self.n = int(hdr.point_count)
        self.origin = np.floor(np.asarray(hdr.mins, dtype=np.float64))
        if not np.all(np.isfinite(self.origin)):
            self.origin = np.zeros(3)
        self.scales = np.asarray(hdr.scales, dtype=np.float64)
        self.offsets = np.asarray(hdr.offsets, dtype=np.float64)

    def chunks(self, mon=None):
        """Yield ``(start, points, xyz_local)`` per chunk."""
        start = 0
        try:
            with self.laspy.open(self.path, **self.kwargs) as reader:
                for pts in reader.chunk_iterator(self.chunk_size):
                    if mon is not None:
                        mon.check()
                    n = len(pts)
                    xyz = np.empty((n, 3), dtype=np.float64)
                    for i, name in enumerate(("X", "Y", "Z")):
                        raw = np.asarray(pts.array[name])
                        np.multiply(raw, self.scales[i], out=xyz[:, i], casting="unsafe")
                        xyz[:, i] += self.offsets[i] - self.origin[i]
                    yield start, pts, xyz
                    start += n
                    if mon is not None and self.n:
                        mon.step(start / self.n)
        except (InputError, MemoryBudgetError, CancelledError):
            raise
        except Exception as exc:
            raise InputError(
                f"The point cloud '{self.path}' could not be read: {exc}. The file "
                "may be damaged or truncated.") from exc


def _reduce(keys, sums, counts):
    """Merge duplicate keys: sorted unique keys with summed sums and counts."""
    order = np.argsort(keys, kind="stable")
    keys = keys[order]
    change = np.empty(len(keys), dtype=bool)
    if len(keys):
        change[0] = True
        np.not_equal(keys[1:], keys[:-1], out=change[1:])
    starts = np.flatnonzero(change)
    return (keys[starts], np.add.reduceat(sums[order], starts, axis=0) if len(keys) else sums,
            np.add.reduceat(counts[order], starts) if len(keys) else counts)


class _Overflow(Exception):
    pass


@dataclass
class _StripeState:
    """Per-voxel state of one x-stripe: sorted keys, centroids, minimum distances."""

    lo: int
    hi: int
    keys: np.ndarray       # (V,) int64, sorted
    centroid: np.ndarray   # (V, 3) float64, local frame
    dmin: np.ndarray       # (V,) float64
    taken: np.ndarray      # (V,) bool, voxel's point already chosen


def _merge(merged, acc_k, acc_s, acc_c):
    return _reduce(np.concatenate([merged[0]] + acc_k),
                   np.concatenate([merged[1]] + acc_s),
                   np.concatenate([merged[2]] + acc_c))


def _stripe_state(reader, stripe, kmin, kmax, s, max_voxels, mon, histogram=None):
    """Passes 1 and 2 over the file for the voxels with x-index in ``stripe``.

    Raises :class:`_Overflow` when the stripe holds more than ``max_voxels``.
    """
    lo, hi = stripe
    # -- pass 1: per-voxel sums of the raw integer coordinates (exact) -------
    acc_k, acc_s, acc_c = [], [], []
    merged = (np.zeros(0, np.int64), np.zeros((0, 3), np.int64), np.zeros(0, np.int64))
    pending = 0
    overflow = False
    for _start, pts, xyz in reader.chunks(mon.sub(0.0, 0.5)):
        k = voxel_indices(xyz, s, reader.origin)
        if np.any(k < kmin) or np.any(k > kmax):
            raise InputError(
                f"Points of '{reader.path}' lie outside the bounds its header "
                "declares. Repair the header (for example 'lasinfo -repair' or "
                "rewriting the file with PDAL) and run again.")
        if histogram is not None:
            histogram += np.bincount(k[:, 0] - kmin[0], minlength=len(histogram))
        if overflow:            # only the histogram is still needed, to plan strips
            continue
        sel = (k[:, 0] >= lo) & (k[:, 0] < hi)
        if not sel.any():
            continue
        raw = np.stack([np.asarray(pts.array[n])[sel] for n in ("X", "Y", "Z")], axis=1)
        keys = _pack_keys(k[sel], kmin, kmax)
        rk, rs, rc = _reduce(keys, raw.astype(np.int64), np.ones(len(keys), np.int64))
        acc_k.append(rk)
        acc_s.append(rs)
        acc_c.append(rc)
        pending += len(rk)
        if pending > max(max_voxels // 4, 250_000):
            merged = _merge(merged, acc_k, acc_s, acc_c)
            acc_k, acc_s, acc_c, pending = [], [], [], 0
            if len(merged[0]) > max_voxels:
                if histogram is None:
                    raise _Overflow()
                overflow = True
                merged = None
    if overflow:
        raise _Overflow()
    if acc_k:
        merged = _merge(merged, acc_k, acc_s, acc_c)
    del acc_k, acc_s, acc_c
    vkeys, vsum, vcount = merged
    if len(vkeys) > max_voxels:
        raise _Overflow()
    # centroid in the same local frame as the chunks' xyz
    centroid = (vsum / vcount[:, None]) * reader.scales + (reader.offsets - reader.origin)
    del vsum, vcount, merged
    # -- pass 2: smallest squared distance to the centroid, per voxel --------
    dmin = np.full(len(vkeys), np.inf)
    for _start, _pts, xyz in reader.chunks(mon.sub(0.5, 1.0)):
        k = voxel_indices(xyz, s, reader.origin)
        sel = np.flatnonzero((k[:, 0] >= lo) & (k[:, 0] < hi))
        if not len(sel):
            continue
        v = np.searchsorted(vkeys, _pack_keys(k[sel], kmin, kmax))
        diff = xyz[sel] - centroid[v]
        np.minimum.at(dmin, v, np.einsum("ij,ij->i", diff, diff))
    return _StripeState(lo, hi, vkeys, centroid, dmin, np.zeros(len(vkeys), dtype=bool))


def _chosen_in_chunk(xyz, st, s, origin, kmin, kmax, tol):
    """Chunk-local indices (ascending) of the points chosen in this chunk.

    A point is chosen when its distance ties the voxel's minimum (within
    ``tol``) and no earlier point of that voxel was chosen: streaming in file
    order, that is the lowest index among the ties, as in :func:`voxel_filter`.
    """
    k = voxel_indices(xyz, s, origin)
    sel = np.flatnonzero((k[:, 0] >= st.lo) & (k[:, 0] < st.hi))
    if not len(sel):
        return sel
    v = np.searchsorted(st.keys, _pack_keys(k[sel], kmin, kmax))
    diff = xyz[sel] - st.centroid[v]
    d2 = np.einsum("ij,ij->i", diff, diff)
    ok = (d2 <= st.dmin[v] + tol) & ~st.taken[v]
    sel, v = sel[ok], v[ok]
    _, first = np.unique(v, return_index=True)
    st.taken[v[first]] = True
    return np.sort(sel[first])


def _plan_stripes(histogram, max_voxels):
    """Split voxel columns into stripes holding at most ``max_voxels`` points each."""
    stripes, lo, acc = [], 0, 0
    for col, cnt in enumerate(histogram.tolist()):
        if acc and acc + cnt > max_voxels:
            stripes.append((lo, col))
            lo, acc = col, 0
        acc += cnt
    stripes.append((lo, len(histogram)))
    return stripes


def voxel_filter_file(in_path: str, out_path: str, voxel_size: float,
                      progress=None, is_cancelled=None, chunk_size: int = 1_000_000,
                      memory_budget: int = DEFAULT_VOXEL_BUDGET) -> VoxelFileResult:
    """Voxel-grid subsample a LAS/LAZ file of any size into a new file.

    The same selection as :func:`voxel_filter` (one real point per voxel,
    the nearest to the voxel's centroid, lowest index on ties), streamed.

    Parameters
    ----------
    in_path : str
        The input LAS/LAZ file (never modified).
    out_path : str
        The output .las/.laz file, written atomically.  Same point format,
        version, scales, offsets, VLRs and EVLRs as the input; points keep
        their order and every attribute.
    voxel_size : float
        Edge of the cubic voxels in metres, > 0; converted to the unit of the
        cloud's CRS (feet, say).  Voxels are aligned to multiples of it in CRS
        coordinates.
    progress, is_cancelled : callable, optional
        See :mod:`grove.core.progress`.
    chunk_size : int
        Points per chunk read (default 1 million, ~300 MB of work arrays).
    memory_budget : int
        Bytes allowed for the per-voxel state (default 2 GiB).

    Returns
    -------
    VoxelFileResult

    Notes
    -----
    Memory is bounded by ``chunk_size`` points plus ``memory_budget``,
    whatever the file's size:

    1. *Pass 1* streams the chunks and accumulates, per occupied voxel, the
       exact integer sums of the raw LAS coordinates and the point count in a
       sorted key array (merged every few chunks), plus a histogram of points
       per voxel column along x.
    2. *Pass 2* streams again and keeps, per voxel, the smallest squared
       distance to the centroid.
    3. *Pass 3* streams a last time and writes, per voxel, the first point (in
       file order, so the lowest index) whose distance ties that minimum.

    If the voxel state of pass 1 outgrows ``memory_budget`` (about 176 bytes
    per occupied voxel, so 12 million voxels for 2 GiB), pass 1 only
    finishes the histogram and the voxel columns are split into x-strips of
    at most that many points (from the histogram);
    passes 1-2 and a selection pass run once per stripe into a kept mask of one
    byte per input point, then pass 3 writes.  Time grows with the number of
    stripes, memory does not.  The centroids come from exact integer sums, so
    only when two points' squared distances differ by about 1e-6 voxel size
    squared (the tie tolerance) can the choice differ from
    :func:`voxel_filter`'s, which sums floats.
    """
    mon = as_monitor(progress, is_cancelled)
    s = _check_voxel_size(voxel_size)
    in_path = check_input_path(in_path)
    out_path = check_output_path(out_path, [in_path])
    reader = _Reader(in_path, chunk_size)
    s = s / crs_units(crs_of_header(reader.header)).horizontal
    max_voxels = max(int(memory_budget // _BYTES_PER_VOXEL), 1000)
    tol = _tie_tolerance(s)
    hdr = reader.header
    if reader.n == 0:
        raise InputError(f"The point cloud '{in_path}' has no points. Choose another file.")
    box = np.stack([np.asarray(hdr.mins, dtype=np.float64),
                    np.asarray(hdr.maxs, dtype=np.float64)]) - reader.origin
    kbox = voxel_indices(box, s, reader.origin)
    # one voxel of slack for header bounds rounded to the scale
    kmin, kmax = kbox[0] - 1, kbox[1] + 1
    if _pack_keys(kbox, kmin, kmax) is None:
        raise InputError(
            f"The cloud's extent is too large for voxels of {s} (more than 2^62 "
            "voxels). Use a larger voxel size or split the cloud into tiles.")
    ncols = int(kmax[0] - kmin[0] + 1)
    histogram = np.zeros(ncols, dtype=np.int64)
    work = mon.sub(0.0, 0.75)
    state, keep, n_stripes = None, None, 1
    try:
        state = _stripe_state(reader, (int(kmin[0]), int(kmax[0]) + 1), kmin, kmax, s,
                              max_voxels, work, histogram=histogram)
    except _Overflow:
        plan = _plan_stripes(histogram, max_voxels)
        n_stripes = len(plan)
        keep = np.zeros(reader.n, dtype=bool)
        for i, (a, b) in enumerate(plan):
            sub = work.sub(i / n_stripes, (i + 1) / n_stripes)
            try:
                # a strip holds at most max_voxels points, unless one column alone has more
                st = _stripe_state(reader, (a + int(kmin[0]), b + int(kmin[0])),
                                   kmin, kmax, s, 4 * max_voxels, sub.sub(0.0, 0.67))
            except _Overflow:  # one column holds more voxels than even 4x budget
                raise MemoryBudgetError(
                    f"A single {s} m wide column of the cloud holds more voxels than "
                    "the memory budget allows. Use a larger voxel size or tile the "
                    "cloud.") from None
            for start, _pts, xyz in reader.chunks(sub.sub(0.67, 1.0)):
                keep[start + _chosen_in_chunk(xyz, st, s, reader.origin, kmin, kmax, tol)] = True
            del st
    # -- pass 3: write -------------------------------------------------------
    laspy = reader.laspy
    compress = out_path.lower().endswith(".laz")
    wkw = {"do_compress": compress}
    if compress:
        wkw["laz_backend"] = _require_laz_backend(laspy, out_path)
    n_kept = 0
    with atomic_output(out_path) as tmp:
        with open(tmp, "wb") as fh:
            from ..io.las import without_copc

            # a thinned COPC is a plain LAS/LAZ
            header, evlrs = without_copc(reader.header, reader.evlrs)
            with laspy.LasWriter(fh, header=header, closefd=False, **wkw) as writer:
                for start, pts, xyz in reader.chunks(mon.sub(0.75, 1.0)):
                    if keep is None:
                        idx = _chosen_in_chunk(xyz, state, s, reader.origin, kmin, kmax, tol)
                    else:
                        idx = np.flatnonzero(keep[start:start + len(pts)])
                    if len(idx):
                        writer.write_points(pts[idx])
                        n_kept += len(idx)
                if evlrs and reader.header.version.minor >= 4:
                    writer.write_evlrs(vlr_list(evlrs))
        mon.check()
    mon.report(1.0)
    return VoxelFileResult(n_input=reader.n, n_kept=n_kept, n_stripes=n_stripes, path=out_path)
