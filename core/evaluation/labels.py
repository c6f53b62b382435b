"""Label polygons and values: which cells of a raster are obstacle or driveable.

:func:`rasterize_labels` turns label polygons (ring coordinate arrays in the
raster's CRS) into cells of the raster's grid by the **cell-centre rule**: a
cell belongs to a polygon when its centre lies inside it (even-odd rule over
the polygon's rings, so holes are holes), on spans of cells per row,
vectorised over all edges of all polygons.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass, replace
from typing import List, Optional, Sequence, Tuple, Union

import numpy as np

from ..errors import InputError
from ..io import is_rotated
from ..progress import as_monitor

_CHUNK = 1 << 22  # values per chunk in streaming passes (~4M)

__all__ = [
    "normalize_label",
    "parse_value_list",
    "is_obstacle_label",
    "polygons_from_wkb",
    "LabelRaster",
    "rasterize_labels",
]

def normalize_label(value) -> Optional[str]:
    """A label value as a comparable string, or ``None`` for NULL.

    Numbers that are whole give their integer form (``1``, ``1.0`` and
    ``'1'`` all become ``'1'``); strings are stripped and lower-cased.
    """
    if value is None:
        return None
    is_null = getattr(value, "isNull", None)  # QVariant NULL
    if callable(is_null):
        try:
            if is_null():
                return None
        except TypeError:
            pass
    if isinstance(value, (bool, np.bool_)):
        return "1" if value else "0"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        if not math.isfinite(float(value)):
            return str(float(value)).lower()
        if float(value).is_integer():
            return str(int(value))
        return repr(float(value))
    text = str(value).strip()
    try:
        num = float(text)
    except ValueError:
        return text.lower()
    if math.isfinite(num) and num.is_integer() and text.lstrip("+-").replace(".", "", 1).isdigit():
        return str(int(num))
    return text.lower()


def parse_value_list(text: str) -> List[str]:
    """The comma-separated values of ``text``, normalised (see :func:`normalize_label`).

    >>> parse_value_list(" Obstacle, 1 ,")
    ['obstacle', '1']
    """
    out = []
    for part in str(text or "").split(","):
        norm = normalize_label(part)
        if norm:
            out.append(norm)
    return out


def is_obstacle_label(values: Sequence, obstacle_values: Union[str, Sequence[str]]):
    """Which label values mean obstacle.

    Parameters
    ----------
    values : sequence of length N
        Field values (str, numbers, ``None`` or QVariant NULL).
    obstacle_values : str or sequence of str
        A comma list such as ``"obstacle,1"``, or already parsed values.

    Returns
    -------
    obstacle : ndarray of bool, shape (N,)
    labelled : ndarray of bool, shape (N,)
        ``False`` for NULL values (those features are ignored).
    """
    wanted = set(parse_value_list(obstacle_values) if isinstance(obstacle_values, str)
                 else [normalize_label(v) for v in obstacle_values])
    norm = [normalize_label(v) for v in values]
    labelled = np.array([n is not None for n in norm], dtype=bool)
    obstacle = np.array([n is not None and n in wanted for n in norm], dtype=bool)
    return obstacle, labelled


def polygons_from_wkb(wkb: bytes) -> List[List[np.ndarray]]:
    """The polygons of a WKB geometry as ring coordinate arrays.

    Reads ISO and extended WKB (either byte order, with Z and/or M) of
    Polygon, MultiPolygon and GeometryCollection; members that are not
    polygons (points, lines) have no area and are skipped.

    Returns
    -------
    list of polygons; each polygon is a list of rings, each an ndarray of
    shape ``(n, 2)`` (x, y), the exterior ring first.

    Raises
    ------
    InputError
        For curved or other unsupported geometry types.
    """
    buf = memoryview(bytes(wkb))
    polygons: List[List[np.ndarray]] = []

    def read(off: int) -> int:
        order = "<" if buf[off] == 1 else ">"
        (code,) = struct.unpack_from(order + "I", buf, off + 1)
        off += 5
        has_z = bool(code & 0x80000000)
        has_m = bool(code & 0x40000000)
        if code & 0x20000000:  # EWKB SRID
            off += 4
        code &= 0x0FFFFFFF
        base, dims = code % 1000, code // 1000
        has_z = has_z or dims in (1, 3)
        has_m = has_m or dims in (2, 3)
        ndim = 2 + has_z + has_m
        if base == 1:  # point
            return off + 8 * ndim
        if base == 2:  # linestring
            (n,) = struct.unpack_from(order + "I", buf, off)
            return off + 4 + 8 * ndim * n
        if base == 3:  # polygon
            (nrings,) = struct.unpack_from(order + "I", buf, off)
            off += 4
            rings = []
            for _ in range(nrings):
                (n,) = struct.unpack_from(order + "I", buf, off)
                off += 4
                arr = np.frombuffer(buf, dtype=order + "f8", count=n * ndim, offset=off)
                off += 8 * ndim * n
                rings.append(np.array(arr.reshape(n, ndim)[:, :2], dtype=np.float64))
            if rings:
                polygons.append(rings)
            return off
        if base in (4, 5, 6, 7):  # multi*, collection
            (n,) = struct.unpack_from(order + "I", buf, off)
            off += 4
            for _ in range(n):
                off = read(off)
            return off
        raise InputError(
            f"A label geometry has the unsupported WKB type {code}. Use plain "
            "polygons: convert curves with 'Segmentize by maximum angle' first."
        )

    if len(buf):
        read(0)
    return polygons


@dataclass(frozen=True)
class LabelRaster:
    """Label polygons rasterised onto a window of a raster's grid.

    Attributes
    ----------
    row0, col0 : int
        Offset of the window in the raster (row, column of ``codes[0, 0]``).
    codes : ndarray of uint8, shape (h, w)
        0 unlabelled, 1 driveable, 2 obstacle, 3 covered by both classes.
    n_outside : int
        Cells of the raster's grid (extended beyond its edges) whose centre
        lies in a label polygon but which are outside the raster.
    geotransform : tuple of 6 floats
        The raster's GDAL geotransform.
    shape : (int, int)
        The raster's ``(height, width)``.
    label_extent : (xmin, ymin, xmax, ymax)
        Extent of all label vertices, in the raster's CRS.
    n_obstacle_polygons, n_free_polygons : int
        Number of polygons (multipolygon parts count one each) per class.
    """

    row0: int
    col0: int
    codes: np.ndarray
    n_outside: int
    geotransform: tuple
    shape: tuple
    label_extent: tuple
    n_obstacle_polygons: int
    n_free_polygons: int

    @property
    def window(self) -> Tuple[int, int, int, int]:
        """``(col0, row0, width, height)``: a GDAL ``ReadAsArray`` window."""
        h, w = self.codes.shape
        return (self.col0, self.row0, w, h)

    @property
    def raster_extent(self) -> Tuple[float, float, float, float]:
        gt = self.geotransform
        h, w = self.shape
        xs = (gt[0], gt[0] + w * gt[1])
        ys = (gt[3], gt[3] + h * gt[5])
        return (min(xs), min(ys), max(xs), max(ys))


def _merge_intervals(starts: np.ndarray, ends: np.ndarray):
    """Union of half-open integer intervals: sorted, disjoint, non-touching."""
    if starts.size == 0:
        return starts, ends
    order = np.argsort(starts, kind="stable")
    s = starts[order]
    e = np.maximum.accumulate(ends[order])
    new = np.empty(s.size, dtype=bool)
    new[0] = True
    new[1:] = s[1:] > e[:-1]
    first = np.flatnonzero(new)
    last = np.r_[first[1:] - 1, s.size - 1]
    return s[first], e[last]


def _mask_from_intervals(starts: np.ndarray, ends: np.ndarray, size: int) -> np.ndarray:
    """Boolean array of ``size`` that is True on the disjoint sorted intervals."""
    if starts.size == 0:
        return np.zeros(size, dtype=bool)
    lengths = np.empty(2 * starts.size + 1, dtype=np.int64)
    lengths[0] = starts[0]
    lengths[1:-1:2] = ends - starts
    lengths[2:-1:2] = starts[1:] - ends[:-1]
    lengths[-1] = size - ends[-1]
    pattern = np.zeros(lengths.size, dtype=bool)
    pattern[1::2] = True
    return np.repeat(pattern, lengths)


def _check_geotransform(geotransform) -> tuple:
    gt = tuple(float(g) for g in geotransform)
    if len(gt) != 6:
        raise InputError("The raster has no valid geotransform; georeference it first.")
    if gt[1] == 0.0 or gt[5] == 0.0 or not all(map(math.isfinite, gt)):
        raise InputError("The raster's cell size is zero or not finite; check its georeferencing.")
    if is_rotated(gt):
        raise InputError(
            "The raster is rotated or sheared (its geotransform has rotation "
            "terms). Warp it to a north-up grid first with 'Warp (reproject)'."
        )
    return (gt[0], gt[1], 0.0, gt[3], 0.0, gt[5])         # rounding-sized rotation terms dropped


def rasterize_labels(polygons: Sequence[Sequence[np.ndarray]], obstacle: Sequence[bool],
                     geotransform, shape, progress=None, is_cancelled=None,
                     max_crossings: int = 50_000_000) -> LabelRaster:
    """Rasterise label polygons onto a raster's grid by the cell-centre rule.

    A cell belongs to a polygon when its centre is inside it (even-odd rule
    over its rings; a centre exactly on an edge counts for the cell to its
    right/below, as in GDAL).  Polygons of one class are united; cells
    under polygons of both classes get code 3.

    Parameters
    ----------
    polygons : sequence of P polygons
        Each a sequence of rings, each an array of shape ``(n, 2)`` of x, y
        in the raster's CRS (closed or not).  Multipolygon parts are given
        as separate polygons.
    obstacle : sequence of bool, shape (P,)
        ``True`` for obstacle polygons, ``False`` for driveable ones.
    geotransform : 6 floats
        GDAL geotransform of the raster (north-up or south-up, no rotation).
    shape : (height, width)
    progress, is_cancelled : callables, optional
    max_crossings : int
        Refuse labels that cross more rows of cells than this in total
        (a wrong CRS usually), instead of running out of memory.

    Returns
    -------
    LabelRaster
    """
    mon = as_monitor(progress, is_cancelled)
    gt = _check_geotransform(geotransform)
    height, width = int(shape[0]), int(shape[1])
    obstacle = np.asarray(obstacle, dtype=bool)
    if obstacle.shape != (len(polygons),):
        raise ValueError("obstacle must have one flag per polygon")

    rings, ring_poly = [], []
    for i, poly in enumerate(polygons):
        for ring in poly:
            r = np.asarray(ring, dtype=np.float64)
            if r.ndim != 2 or r.shape[0] < 3:
                continue
            r = r[:, :2]
            if not np.all(np.isfinite(r)):
                raise InputError(
                    "A label polygon has coordinates that are not finite (it could "
                    "not be reprojected to the raster's CRS). Check the labels' CRS.")
            if not np.array_equal(r[0], r[-1]):
                r = np.vstack([r, r[:1]])
            rings.append(r)
            ring_poly.append(i)
    if not rings:
        raise InputError("The label layer has no polygon with an area. Draw labelled polygons first.")
    mon.step(0.05)

    lens = np.array([len(r) for r in rings], dtype=np.int64)
    pts = np.concatenate(rings)
    extent = (float(pts[:, 0].min()), float(pts[:, 1].min()),
              float(pts[:, 0].max()), float(pts[:, 1].max()))
    u = (pts[:, 0] - gt[0]) / gt[1]  # fractional column
    v = (pts[:, 1] - gt[3]) / gt[5]  # fractional row
    edge_ok = np.ones(len(pts) - 1, dtype=bool)
    edge_ok[np.cumsum(lens)[:-1] - 1] = False  # no edge between rings
    e0 = np.flatnonzero(edge_ok)
    edge_poly = np.repeat(np.asarray(ring_poly, dtype=np.int64), lens - 1)
    va, vb, ua, ub = v[e0], v[e0 + 1], u[e0], u[e0 + 1]
    # rows whose centre (r + 0.5) satisfies min(v) <= r + 0.5 < max(v)
    r_first = np.ceil(np.minimum(va, vb) - 0.5)
    r_stop = np.ceil(np.maximum(va, vb) - 0.5)
    counts = r_stop - r_first
    total = float(counts.sum())
    if total > max_crossings:
        raise InputError(
            f"The label polygons span about {total:,.0f} row crossings of the raster's "
            f"grid (extent {extent[0]:.6g}, {extent[1]:.6g} – {extent[2]:.6g}, {extent[3]:.6g} "
            "in the raster's CRS), far more than the raster itself. Check that the "
            "label layer's CRS is set correctly, or clip the labels to the raster.")
    counts = counts.astype(np.int64)
    live = counts > 0
    e_idx = np.repeat(np.flatnonzero(live), counts[live])
    n_cross = e_idx.size
    mon.step(0.2)
    if n_cross == 0:
        return _empty_labels(gt, (height, width), extent, edge_poly, obstacle)
    offsets = np.arange(n_cross, dtype=np.int64) - np.repeat(np.cumsum(counts[live]) - counts[live], counts[live])
    row = r_first[e_idx].astype(np.int64) + offsets
    t = (row + 0.5 - va[e_idx]) / (vb[e_idx] - va[e_idx])
    x = ua[e_idx] + t * (ub[e_idx] - ua[e_idx])
    pid = edge_poly[e_idx]
    del t, offsets
    mon.step(0.4)
    order = np.lexsort((x, row, pid))
    x, row, pid = x[order], row[order], pid[order]
    del order
    # closed rings cross every row an even number of times: pair them up
    xa, xb, rr, pp = x[0::2], x[1::2], row[0::2], pid[0::2]
    c_start = np.ceil(xa - 0.5).astype(np.int64)
    c_stop = np.ceil(xb - 0.5).astype(np.int64)
    keep = c_stop > c_start
    c_start, c_stop, rr, pp = c_start[keep], c_stop[keep], rr[keep], pp[keep]
    is_obst = obstacle[pp]
    mon.step(0.6)

    n_outside = 0
    if c_start.size:
        # all labelled cells of the extended grid (both classes, united)
        rmin, cmin, cmax = int(rr.min()), int(c_start.min()), int(c_stop.max())
        wext = cmax - cmin + 1
        if (int(rr.max()) - rmin + 1) * wext >= 2 ** 62:
            raise InputError(
                "The label polygons are absurdly far from the raster in its CRS. "
                "Check that the label layer's CRS is set correctly.")
        key = (rr - rmin) * wext
        gs, ge = _merge_intervals(key + (c_start - cmin), key + (c_stop - cmin))
        n_all = int((ge - gs).sum())
    else:
        n_all = 0
    # clip to the raster
    cs = np.clip(c_start, 0, width)
    ce = np.clip(c_stop, 0, width)
    inside = (rr >= 0) & (rr < height) & (ce > cs)
    cs, ce, ri, oi = cs[inside], ce[inside], rr[inside], is_obst[inside]
    if cs.size == 0:
        lab = _empty_labels(gt, (height, width), extent, edge_poly, obstacle)
        return replace(lab, n_outside=n_all)
    row0, row1 = int(ri.min()), int(ri.max()) + 1
    col0, col1 = int(cs.min()), int(ce.max())
    hw, ww = row1 - row0, col1 - col0
    key = (ri - row0) * ww - col0
    size = hw * ww
    codes = np.zeros(size, dtype=np.uint8)
    for flag, code in ((False, 1), (True, 2)):
        sel = oi == flag
        s, e = _merge_intervals(key[sel] + cs[sel], key[sel] + ce[sel])
        mask = _mask_from_intervals(s, e, size)
        np.add(codes, mask.view(np.uint8) * np.uint8(code), out=codes)
        del mask
        mon.step(0.7 + 0.1 * code)
    s, e = _merge_intervals(key + cs, key + ce)
    n_inside = int((e - s).sum())
    n_outside = n_all - n_inside
    mon.step(1.0)
    n_poly_obst, n_poly_free = _count_polygons(edge_poly, obstacle)
    return LabelRaster(row0, col0, codes.reshape(hw, ww), int(n_outside), gt,
                       (height, width), extent, n_poly_obst, n_poly_free)


def _count_polygons(edge_poly, obstacle):
    used = np.unique(edge_poly)
    n_obst = int(obstacle[used].sum())
    return n_obst, int(used.size - n_obst)


def _empty_labels(gt, shape, extent, edge_poly, obstacle) -> LabelRaster:
    n_obst, n_free = _count_polygons(edge_poly, obstacle)
    return LabelRaster(0, 0, np.zeros((0, 0), dtype=np.uint8), 0, gt, tuple(shape),
                       extent, n_obst, n_free)
