"""Reading the points of a box from several LAS/LAZ files, chunk by chunk.

No file is ever loaded whole: each file is streamed in blocks of
:data:`BLOCK` points and only the points inside the box are kept.  Because
a tile's buffer reaches into its neighbours' files, a tile would otherwise
decode every neighbour completely; a *block index* (the bounding box of
each block of :data:`BLOCK` points, made once per file by decoding only x
and y, kept in the output folder) lets a tile seek to the blocks that meet
its box and decode only those.  UAV clouds are written in spatially
coherent order (flight strips, dense-matching tiles), so a box meets few
blocks.  COPC files are read with laspy's spatial queries instead (their
octree is the index).

Points from files of another point format or other scales and offsets
are converted to the first file's layout, so the tile is one
:class:`~grove.core.io.PointCloud`.
"""

from __future__ import annotations

import copy
import os
import tempfile
from typing import Optional, Sequence

import numpy as np

from .._compiled.jit import kernels
from ..errors import InputError
from ..io.las import PointCloud, check_input_path, header_of
from .catalog import CatalogFile

__all__ = ["BLOCK", "block_index", "ensure_block_index", "read_box"]

#: points per block of the block index (the LAZ chunk size laspy and LAStools write)
BLOCK = 50_000
#: points decoded at a time: 8 blocks, ~15 MB of records of 38 bytes, under glibc's largest
#: mmap threshold (32 MiB), so that the chunks reuse freed memory instead of faulting in fresh
#: pages (records with many extra bytes go over it, and are only slower)
CHUNK = 8 * BLOCK
#: the decoded fields of a "coordinates only" read (x, y, z, returns, classes, flags)
COORDINATES = "coordinates"
ALL = "all"


def _laspy():
    try:
        import laspy
    except ImportError as exc:  # pragma: no cover
        raise InputError.of("missing_package", package="laspy") from exc
    return laspy


def _backend(laspy):
    available = laspy.LazBackend.detect_available()
    for name in ("Lazrs", "LazrsParallel", "Laszip"):
        backend = getattr(laspy.LazBackend, name, None)
        if backend is not None and backend in available:
            return backend
    raise InputError.of("missing_package", package="lazrs")


def _selection(laspy, fields: str):
    sel = getattr(laspy, "DecompressionSelection", None)
    if sel is None:  # pragma: no cover - laspy < 2.4
        return None
    if fields == COORDINATES:
        return sel.XY_RETURNS_CHANNEL | sel.Z | sel.CLASSIFICATION | sel.FLAGS
    if fields == "xy":
        return sel.XY_RETURNS_CHANNEL
    return sel.all()


def _open(laspy, path: str, fields: str):
    kwargs = {"laz_backend": _backend(laspy)}
    sel = _selection(laspy, fields)
    if sel is not None:
        kwargs["decompression_selection"] = sel
    return laspy.open(path, **kwargs)


def _damaged(path, exc):
    if isinstance(exc, InputError):
        return exc
    return InputError.of("damaged_cloud", path=path, reason=exc)


def block_index(path: str, block: int = BLOCK) -> np.ndarray:
    """The bounding box of each block of ``block`` points of a file.

    Decodes only x and y (layered LAZ files skip every other layer).

    Returns
    -------
    ndarray of float64, shape (ceil(N / block), 4)
        ``xmin, ymin, xmax, ymax`` of each block (CRS units).
    """
    laspy = _laspy()
    path = check_input_path(path)
    rows = []
    try:
        with _open(laspy, path, "xy") as reader:
            for chunk in reader.chunk_iterator(int(block)):
                if len(chunk) == 0:
                    continue
                x = np.asarray(chunk.x)
                y = np.asarray(chunk.y)
                rows.append((x.min(), y.min(), x.max(), y.max()))
    except InputError:
        raise
    except Exception as exc:
        raise _damaged(path, exc) from exc
    return np.asarray(rows, dtype=np.float64).reshape(-1, 4)


def _index_path(index_dir: str, f: CatalogFile) -> str:
    return os.path.join(index_dir, f"{os.path.splitext(f.name)[0]}-{f.token}.npy")


def ensure_block_index(f: CatalogFile, index_dir: Optional[str]) -> np.ndarray:
    """The block index of ``f``, read from ``index_dir`` or made and kept there (atomically)."""
    if index_dir:
        path = _index_path(index_dir, f)
        if os.path.exists(path):
            try:
                return np.load(path)
            except (OSError, ValueError):
                pass
    index = block_index(f.path)
    if index_dir:
        os.makedirs(index_dir, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".grove-", suffix=".npy", dir=index_dir)
        os.close(fd)
        try:
            np.save(tmp, index)
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise
    return index


def _runs(hit: np.ndarray):
    """``(first, count)`` of the runs of consecutive True blocks."""
    idx = np.flatnonzero(hit)
    if idx.size == 0:
        return []
    breaks = np.flatnonzero(np.diff(idx) > 1)
    starts = np.r_[idx[0], idx[breaks + 1]]
    ends = np.r_[idx[breaks], idx[-1]]
    return list(zip(starts.tolist(), (ends - starts + 1).tolist()))


def _plan(f: CatalogFile, box, index_dir: Optional[str]):
    """The runs ``(first point, count)`` of ``f`` that :func:`_records` decodes for ``box``
    (None for a COPC file, which is queried by its octree)."""
    if f.copc:
        return None
    x0, y0, x1, y1 = box
    if f.mins[0] >= x0 and f.maxs[0] <= x1 and f.mins[1] >= y0 and f.maxs[1] <= y1:
        return [(0, int(f.point_count))]
    index = ensure_block_index(f, index_dir)
    hit = ~((index[:, 2] < x0) | (index[:, 0] > x1) | (index[:, 3] < y0) | (index[:, 1] > y1))
    return [(first * BLOCK, min(count * BLOCK, f.point_count - first * BLOCK))
            for first, count in _runs(hit)]


def _records(laspy, f: CatalogFile, box, fields: str, plan):
    """The point records of ``f`` inside ``box`` (xmin, ymin, xmax, ymax), chunk by chunk
    (at most :data:`CHUNK` points, reading the runs of ``plan``)."""
    x0, y0, x1, y1 = box
    if f.copc:
        from laspy.copc import Bounds

        sel = _selection(laspy, fields)
        kwargs = {"decompression_selection": sel} if sel is not None else {}
        with laspy.CopcReader.open(f.path, **kwargs) as reader:
            rec = reader.query(bounds=Bounds(mins=np.array([x0, y0]), maxs=np.array([x1, y1])))
        yield rec
        return
    with _open(laspy, f.path, fields) as reader:
        for first, left in plan:
            if first:
                reader.seek(first)
            while left > 0:
                n = min(left, CHUNK)
                rec = reader.read_points(n)
                if len(rec) == 0:
                    break
                left -= len(rec)
                yield rec


def _converted(laspy, rec, header):
    """``rec`` in the layout, scales and offsets of ``header`` (a ScaleAwarePointRecord)."""
    new = laspy.ScaleAwarePointRecord.zeros(len(rec), header=header)
    new.copy_fields_from(rec)
    new.x = np.asarray(rec.x)
    new.y = np.asarray(rec.y)
    new.z = np.asarray(rec.z)
    return new.array


def read_box(files: Sequence[CatalogFile], box, fields: str = ALL,
             index_dir: Optional[str] = None, origin=None, is_cancelled=None) -> Optional[PointCloud]:
    """The points of ``files`` inside ``box`` as one :class:`~grove.core.io.PointCloud`.

    Parameters
    ----------
    files : sequence of CatalogFile
        The files that may hold points of the box.
    box : (xmin, ymin, xmax, ymax)
        CRS units, closed.
    fields : {'all', 'coordinates'}
        ``'coordinates'`` decodes only coordinates, returns, classes and flags of
        layered LAZ files (the other dimensions are not decoded and hold no data): for workflows that
        write no cloud.
    index_dir : str, optional
        Where block indexes are kept (made when missing).
    origin : sequence of 2 floats, optional
        The horizontal origin of the cloud's local coordinates
        (:attr:`PointCloud.origin`; default the header's minimum floored to
        whole metres).  Tiles use their core's corner, a multiple of every
        cell size, so that local and absolute grids agree.
    is_cancelled : callable, optional

    Returns
    -------
    PointCloud or None
        The first file's header (bounds set to the box's points), the points
        in file order; None when the box holds no point.

    Raises
    ------
    InputError
        A damaged file, named.
    """
    from ..errors import CancelledError

    laspy = _laspy()
    x0, y0, x1, y1 = (float(v) for v in box)
    if not files:
        return None
    header = copy.deepcopy(header_of(files[0].path))     # the cloud's header, read once
    dtype = header.point_format.dtype()
    parts = []
    plans = {}
    for f in files:
        try:
            plans[f.path] = _plan(f, (x0, y0, x1, y1), index_dir)
        except InputError:
            raise
        except Exception as exc:
            raise _damaged(f.path, exc) from exc
    kern = kernels(sum(f.point_count for f in files))
    buf, used = None, 0
    if kern is not None and all(p is not None for p in plans.values()):
        # compiled: the records in the box are copied once, as bytes, into one buffer as
        # large as the runs decoded (its untouched pages cost nothing on Linux and macOS; a
        # system that commits reserved memory counts it whole); numpy copies packed records
        # field by field and would copy them again to concatenate
        buf = np.empty((sum(c for p in plans.values() for _s, c in p), dtype.itemsize),
                       dtype=np.uint8)
    for f in files:
        same = None
        try:
            for rec in _records(laspy, f, (x0, y0, x1, y1), fields, plans[f.path]):
                if is_cancelled is not None and is_cancelled():
                    raise CancelledError.of("cancelled")
                if len(rec) == 0:
                    continue
                if same is None:
                    same = (rec.array.dtype == dtype
                            and np.allclose(rec.scales, header.scales, rtol=0, atol=0)
                            and np.allclose(rec.offsets, header.offsets, rtol=0, atol=0))
                a = rec.array
                if buf is not None and same and a.flags.c_contiguous:
                    raw = a.view(np.uint8).reshape(len(a), a.dtype.itemsize)
                    s, o = rec.scales, rec.offsets
                    start = used
                    used = kern.records_in_box(raw, a["X"], a["Y"], float(s[0]), float(s[1]),
                                               float(o[0]), float(o[1]), x0, y0, x1, y1, buf, used)
                    if used > start:
                        parts.append(buf[start:used])
                    continue
                x = np.asarray(rec.x)
                y = np.asarray(rec.y)
                keep = (x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)
                del x, y
                if not keep.any():
                    continue
                sub = rec[keep] if not keep.all() else rec
                parts.append(np.array(sub.array, copy=True) if same else _converted(laspy, sub, header))
        except (InputError, CancelledError):
            raise
        except Exception as exc:
            raise _damaged(f.path, exc) from exc
    if not parts:
        return None
    width = dtype.itemsize
    if buf is not None and all(p.dtype == np.uint8 for p in parts):
        flat = buf[:used]                         # the parts are consecutive rows of buf
    else:
        rows = [p if p.dtype == np.uint8 else p.view(np.uint8).reshape(len(p), width)
                for p in parts]
        # concatenated as bytes: numpy's copy of packed records goes field by field
        flat = rows[0] if len(rows) == 1 else np.concatenate(rows)
        del rows
    del parts
    array = flat.reshape(-1).view(dtype)
    points = laspy.PackedPointRecord(array, header.point_format)
    header.point_count = len(points)
    las = laspy.LasData(header=header, points=points)
    # the bounds from the integer coordinates: scaling is monotonic, so the scaled minimum
    # and maximum are the scaled integer ones (laspy's las.x.min() to the last bit)
    lo, hi = [], []
    for d, name in enumerate("XYZ"):
        ints = array[name]
        ends = (ints.min() * header.scales[d] + header.offsets[d],
                ints.max() * header.scales[d] + header.offsets[d])
        lo.append(min(ends))
        hi.append(max(ends))
    las.header.mins = np.array(lo)
    las.header.maxs = np.array(hi)
    cloud = PointCloud(las, files[0].path if files else None)
    if origin is not None:
        cloud.origin = np.array([float(origin[0]), float(origin[1]), cloud.origin[2]])
    return cloud
