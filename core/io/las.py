"""LAS/LAZ reading and writing without data loss.

Grove never rebuilds a point record: it reads the whole record with laspy,
changes only the dimensions an algorithm sets (for example
``classification`` and the extra dimension ``HeightAboveGround``) and writes
the record back with the header, VLRs and EVLRs it came with.  Point order,
point format, version, scales and offsets are kept.

For a layered LAZ file (LAS 1.4, point formats 6–10) that is classified and
written back as LAZ, even that is avoided: :func:`read_cloud` with ``output``
decodes only the layers an algorithm reads, and :func:`write_cloud` re-encodes
only the layers it changed and copies the others byte for byte
(:mod:`grove.core.io.laz.patch`); the file is the same as a full re-compression.

Outputs are written *atomically*: into a temporary file in the target folder
that is renamed over the destination only once it is complete, so a failed
or cancelled run leaves no (partial) output file.
"""

from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from typing import Iterator, Optional, Sequence

import numpy as np

from .._compiled.blocks import map_blocks, prefetch
from .._compiled.jit import kernels
from ..errors import InputError
from ..progress import as_monitor
from . import _laspy_shim as shim
from ._header import grow_header
from .crs import Units, crs_of_header
from .crs import units as crs_units

__all__ = [
    "HEIGHT_DIMENSION",
    "check_input_path",
    "check_output_path",
    "check_output_folder",
    "atomic_output",
    "all_or_nothing",
    "PointCloud",
    "read_cloud",
    "write_cloud",
    "write_records",
    "open_chunks",
    "header_of",
    "read_points",
]

#: The extra dimension in which Grove stores the signed height above ground.
HEIGHT_DIMENSION = "HeightAboveGround"
_LAS_SUFFIXES = (".las", ".laz")
_LAS_SIGNATURE = b"LASF"


def _laspy():
    try:
        import laspy  # noqa: F401
    except ImportError as exc:  # pragma: no cover - depends on the machine
        raise InputError.of("missing_package", package="laspy") from exc
    return laspy


def _laz_backend(laspy):
    """The fastest LAZ backend available (lazrs, multi-threaded if possible)."""
    available = laspy.LazBackend.detect_available()
    for name in ("LazrsParallel", "Lazrs", "Laszip"):
        backend = getattr(laspy.LazBackend, name, None)
        if backend is not None and backend in available:
            return backend
    return None


def _require_laz_backend(laspy, path):
    backend = _laz_backend(laspy)
    if backend is None:
        raise InputError.of("missing_package", package="lazrs")
    return backend


def check_input_path(path: str) -> str:
    """Check that ``path`` names an existing, readable LAS/LAZ file.

    Returns the absolute path.  Raises :class:`InputError` otherwise.
    """
    if not path:
        raise InputError.of("no_input")
    path = os.path.abspath(os.fspath(path))
    if not os.path.exists(path):
        raise InputError.of("missing_file", path=path)
    if not os.path.isfile(path):
        raise InputError.of("not_a_file", path=path)
    try:
        with open(path, "rb") as fh:
            signature = fh.read(4)
    except OSError as exc:
        raise InputError.of("unreadable_file", path=path, reason=exc.strerror or exc) from exc
    if signature != _LAS_SIGNATURE:
        raise InputError.of("not_las", path=path)
    return path


def check_output_path(path: str, inputs: Sequence[str] = ()) -> str:
    """Check that a point-cloud output can be written to ``path``.

    Refuses a missing or non-LAS/LAZ suffix, a path equal to one of
    ``inputs`` (Grove never modifies its input) and a folder that does not
    exist or cannot be written to.  Returns the absolute path.
    """
    if not path:
        raise InputError.of("no_output")
    path = os.path.abspath(os.fspath(path))
    if not path.lower().endswith(_LAS_SUFFIXES):
        raise InputError.of("output_suffix", path=path)
    for inp in inputs:
        if inp and _same_file(path, inp):
            raise InputError.of("output_is_input", path=path)
    check_output_folder(path)
    return path


def check_output_folder(path: str) -> None:
    """Raise :class:`InputError` if the folder of ``path`` is missing or read-only."""
    folder = os.path.dirname(os.path.abspath(path)) or "."
    if not os.path.isdir(folder):
        raise InputError.of("missing_folder", folder=folder)
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError.of("readonly_folder", folder=folder)
    # os.access can lie (root, network shares): try for real.
    try:
        fd, probe = tempfile.mkstemp(prefix=".grove-probe-", dir=folder)
    except OSError as exc:
        raise InputError.of("readonly_folder", folder=folder) from exc
    os.close(fd)
    os.unlink(probe)


def _same_file(a: str, b: str) -> bool:
    a, b = os.path.abspath(a), os.path.abspath(b)
    if os.path.exists(a) and os.path.exists(b):
        try:
            return os.path.samefile(a, b)
        except OSError:
            pass
    return os.path.normcase(os.path.realpath(a)) == os.path.normcase(os.path.realpath(b))


@contextmanager
def atomic_output(path: str, suffix: Optional[str] = None) -> Iterator[str]:
    """Yield a temporary path next to ``path``; rename it over ``path`` on success.

    On any exception (including cancellation) the temporary file is removed
    and ``path`` is left as it was.

    Examples
    --------
    >>> with atomic_output('/tmp/out.tif') as tmp:   # doctest: +SKIP
    ...     write_something(tmp)
    """
    path = os.path.abspath(path)
    folder = os.path.dirname(path) or "."
    if suffix is None:
        suffix = os.path.splitext(path)[1]
    fd, tmp = tempfile.mkstemp(prefix=".grove-", suffix=suffix, dir=folder)
    os.close(fd)
    try:
        yield tmp
        # mkstemp creates 0600 files: give the output the usual permissions
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        _remove_quietly(tmp)
        raise


@contextmanager
def all_or_nothing() -> Iterator:
    """Several outputs of one run: all kept, or none when anything fails.

    Yields a function to call with each output path once it is written
    (each one atomically, see :func:`atomic_output`).  On any exception,
    including cancellation, the outputs written so far are removed.

    Examples
    --------
    >>> with all_or_nothing() as written:              # doctest: +SKIP
    ...     written(write_geotiff("chm.tif", ...))
    ...     written(write_geotiff("dtm.tif", ...))
    """
    done = []
    try:
        yield done.append
    except BaseException:
        for path in done:
            _remove_quietly(path)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _remove_quietly(path: str) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


class PointCloud:
    """A LAS/LAZ point record held in memory, with float64 coordinates.

    Attributes
    ----------
    las : laspy.LasData
        The full record (header, VLRs, EVLRs, every dimension), untouched
        unless an algorithm sets a dimension.
    path : str or None
        The file it was read from.

    Notes
    -----
    :meth:`xyz` returns coordinates relative to :attr:`origin` (the
    header's minimum, rounded to whole metres) in float64, so UTM-sized
    coordinates keep sub-millimetre precision in all computations.

    A cloud read with ``read_cloud(path, output=...)`` from a layered LAZ
    file may hold only the coordinates, returns, classification and flags
    (see :func:`read_cloud`); it reads the rest of the file the first
    time anything else is asked of it, so it behaves like a full cloud.
    """

    def __init__(self, las, path: Optional[str] = None, layered=None):
        self._las = las
        self.path = path
        #: the parsed source (grove.core.io.laz.patch.LayeredSource) of a partial read
        self._layered = layered
        #: extra dimensions set on a partial cloud: name -> (float32 values, description)
        self._pending = {}
        hdr = las.header
        self.origin = np.floor(np.asarray(hdr.mins, dtype=np.float64))
        if not np.all(np.isfinite(self.origin)):
            self.origin = np.zeros(3)

    @property
    def las(self):
        """The laspy record, read in full first if only some layers were decoded."""
        if self._layered is not None:
            self._read_rest()
        return self._las

    @property
    def partial(self) -> bool:
        """Whether only the coordinates, returns, classification and flags are in memory."""
        return self._layered is not None

    def _read_rest(self) -> None:
        """Decode the whole file and apply the changes made so far."""
        laspy = _laspy()
        src = self._layered
        kwargs = {"laz_backend": _require_laz_backend(laspy, src.path)}
        try:
            full = laspy.read(src.path, **kwargs)
        except Exception as exc:    # moved or damaged since: the cloud stays partial
            raise InputError.of("damaged_cloud", path=src.path, reason=exc) from exc
        self._layered = None
        full.classification = np.asarray(self._las.classification)
        self._las = full
        pending, self._pending = self._pending, {}
        for name, (values, description) in pending.items():
            self.set_extra_dimension(name, values, description=description)

    # -- basic facts ---------------------------------------------------
    def __len__(self) -> int:
        return len(self._las.points)

    @property
    def n(self) -> int:
        """Number of points."""
        return len(self._las.points)

    @property
    def point_format(self) -> int:
        return self._las.header.point_format.id

    @property
    def dimension_names(self) -> list:
        names = list(self._las.point_format.dimension_names)
        return names + [n for n in self._pending if n not in names]

    def has_dimension(self, name: str) -> bool:
        return name in self._pending or name in self._las.point_format.dimension_names

    @property
    def crs(self) -> Optional[str]:
        """The CRS as WKT or ``'EPSG:<code>'``, or ``None`` when the file has none."""
        return crs_of_header(self._las.header)

    @property
    def bounds(self):
        """``(mins, maxs)``: the header's box, two ndarrays of 3 floats in the CRS's units."""
        hdr = self._las.header
        return (np.asarray(hdr.mins, dtype=np.float64).copy(),
                np.asarray(hdr.maxs, dtype=np.float64).copy())

    @property
    def units(self) -> Units:
        """Metres per unit of the cloud's CRS (:class:`~grove.core.io.crs.Units`).

        Raises :class:`InputError` for a geographic CRS (degrees).
        """
        return crs_units(self.crs, "point cloud")

    def xyz_metres(self):
        """``(xyz, origin)`` in metres: the coordinates of :meth:`xyz` in metres.

        Grove's algorithms compute in metres; a cloud in a CRS measured in
        feet is converted once here (metric clouds are not copied).  The
        origin is the metric origin floored to whole metres, as the cloud
        would have if it had been stored in metres.
        """
        u = self.units
        xyz = self.xyz()
        if u.metric:
            return xyz, self.origin.copy()
        # relative to a metric origin floored to whole metres, as the same cloud in metres
        # would have: grids aligned to the local coordinates come out the same
        o = u.to_metres(self.origin.astype(np.float64))
        om = np.floor(o)
        u.to_metres(xyz)
        xyz += o - om
        return xyz, om

    # -- coordinates -----------------------------------------------------
    def xyz(self, local: bool = True) -> np.ndarray:
        """Coordinates as a float64 array of shape ``(N, 3)``.

        With ``local=True`` (default) :attr:`origin` is subtracted, computed
        from the integer record so no precision is lost.  Converted in
        cache-sized blocks on two threads (numpy releases the GIL).
        """
        pts = self._las.points
        hdr = self._las.header
        n = len(pts)
        out = np.empty((n, 3), dtype=np.float64)
        shift = self.origin if local else np.zeros(3)
        arr = pts.array
        scales = [float(v) for v in hdr.scales]
        adds = [float(hdr.offsets[i] - shift[i]) for i in range(3)]
        kern = kernels(n)
        if kern is not None:
            kern.scale_coordinates(arr["X"], arr["Y"], arr["Z"], *scales, *adds, out)
            return out

        def work(s):
            e = min(s + _BLOCK, n)
            for i, name in enumerate(("X", "Y", "Z")):
                dst = out[s:e, i]
                np.multiply(arr[name][s:e], scales[i], out=dst, casting="unsafe")
                dst += adds[i]

        map_blocks(work, n, _BLOCK)
        return out

    # -- dimensions --------------------------------------------------------
    @property
    def classification(self) -> np.ndarray:
        """Classification codes as ``uint8`` of shape ``(N,)`` (a copy)."""
        return np.asarray(self._las.classification, dtype=np.uint8).copy()

    def set_classification(self, codes: np.ndarray, mask: Optional[np.ndarray] = None) -> None:
        """Set classification codes, optionally only where ``mask`` is true.

        Codes above 31 need point format 6 or later; they are refused for
        formats 0–5 with an explanation.
        """
        codes = np.asarray(codes)
        top = int(codes.max()) if codes.size else 0
        if self.point_format < 6 and top > 31:
            raise InputError.of("class_too_large", code=top, format=self.point_format)
        current = np.asarray(self._las.classification, dtype=np.uint8)
        if mask is None:
            new = np.broadcast_to(codes, current.shape).astype(np.uint8)
        else:
            new = current.copy()
            new[mask] = codes if codes.ndim == 0 else codes[mask] if codes.shape == current.shape else codes
        self._las.classification = new

    @property
    def withheld(self) -> np.ndarray:
        """Boolean ``(N,)``: the withheld flag of each point."""
        try:
            return np.asarray(self._las.withheld, dtype=bool)
        except Exception:  # pragma: no cover - every LAS format has it
            return np.zeros(self.n, dtype=bool)

    def get_dimension(self, name: str) -> np.ndarray:
        """A dimension's values (scaled if it is a scaled extra dimension)."""
        if name in self._pending:
            return self._pending[name][0]
        if self._layered is not None and name not in _DECODED:
            self._read_rest()
        return np.asarray(self._las[name])

    def set_extra_dimension(self, name: str, values: np.ndarray,
                            dtype=np.float32, description: str = "") -> None:
        """Set an extra-bytes dimension, adding it if it does not exist yet.

        An existing dimension of that name keeps its type and is updated.
        """
        if self._layered is not None:
            fmt = self._las.point_format
            plain = name not in fmt.dimension_names or (
                name in set(fmt.extra_dimension_names)
                and fmt.dtype().fields[name][0] == np.dtype("<f4")
                and getattr(fmt.dimension_by_name(name), "scales", None) is None)
            if plain and np.dtype(dtype) == np.float32:
                # a copy: later changes to the caller's array must not reach the file
                self._pending[name] = (np.array(values, dtype=np.float32), description)
                return
            self._read_rest()
        laspy = _laspy()
        if name not in self._las.point_format.dimension_names:
            _add_extra_dim(self._las, laspy.ExtraBytesParams(
                name=name, type=np.dtype(dtype), description=description[:31]))
        self._las[name] = np.asarray(values).astype(self._las[name].dtype, copy=False)

    def subset(self, mask: np.ndarray) -> "PointCloud":
        """A new cloud with the points where ``mask`` is true (same header, VLRs)."""
        if self._layered is not None:
            self._read_rest()
        laspy = _laspy()
        header = _copy_header(self._las.header)
        new = laspy.LasData(header=header, points=self._las.points[mask])
        if self._las.evlrs:
            new.evlrs = self._las.evlrs
        return PointCloud(new, self.path)


#: points per block of the per-point loops over the record (cache-sized)
_BLOCK = 1 << 18
_COPY_BLOCK = 1 << 16


def _copy_header(header):
    import copy
    return copy.deepcopy(header)


#: what a partial read decodes (the layers of coordinates, returns, classes and flags)
_DECODED = frozenset((
    "X", "Y", "Z", "x", "y", "z", "return_number", "number_of_returns", "scanner_channel",
    "classification", "synthetic", "key_point", "withheld", "overlap",
    "scan_direction_flag", "edge_of_flight_line"))


def read_cloud(path: str, progress=None, is_cancelled=None, *,
               output: Optional[str] = None, coordinates_only: bool = False) -> PointCloud:
    """Read a whole LAS/LAZ file (LAS 1.0–1.4, point formats 0–10).

    Parameters
    ----------
    path : str
        The file.  It is validated first (exists, starts with ``LASF``).
    progress, is_cancelled : callable, optional
        See :mod:`grove.core.progress`.
    output : str, optional
        Where the cloud will be written after its classification and a
        float32 extra dimension are set.  When this is a ``.laz`` path, the
        input is a layered LAZ file (LAS 1.4, point formats 6–10) of at
        least :data:`grove.core._compiled.jit.MIN_WORK` points and the compiled
        kernels are available, only the coordinates, returns,
        classification and flags are decoded, and :func:`write_cloud`
        re-encodes only the changed layers, copying the others from the
        input byte for byte (:mod:`grove.core.io.laz.patch`).  The output is
        the same file either way; this is several times faster.
    coordinates_only : bool, optional
        For a cloud that is read and not written (canopy height, palm
        inventory): on the same layered LAZ files only the coordinates,
        returns, classification and flags are decoded (about 40 % less
        time on a generated plantation).  Any other field, or
        :attr:`PointCloud.las`, still works: the rest is then decoded.

    Returns
    -------
    PointCloud

    Raises
    ------
    InputError
        When the file is missing, not a LAS/LAZ file, damaged or empty of
        readable content.
    """
    laspy = _laspy()
    mon = as_monitor(progress, is_cancelled)
    path = check_input_path(path)
    mon.check()
    kwargs = {}
    if path.lower().endswith(".laz") or _is_compressed(path):
        kwargs["laz_backend"] = _require_laz_backend(laspy, path)
    layered = _layered_input(path, output) if output is not None or coordinates_only else None
    if layered is not None:
        sel = laspy.DecompressionSelection
        kwargs["decompression_selection"] = (
            sel.XY_RETURNS_CHANNEL | sel.Z | sel.CLASSIFICATION | sel.FLAGS)
    try:
        las = laspy.read(path, **kwargs)
    except Exception as exc:
        raise InputError.of("damaged_cloud", path=path, reason=exc) from exc
    mon.report(1.0)
    return PointCloud(las, path, layered)


def _layered_input(path: str, output: Optional[str]):
    """The parsed layered-LAZ source when a partial read (and, with ``output``, a layer
    copy) applies, else None."""
    from .laz import patch as _lazpatch

    if output is not None and not str(output).lower().endswith(".laz"):
        return None
    laspy = _laspy()
    if getattr(laspy, "DecompressionSelection", None) is None:  # pragma: no cover - laspy < 2.4
        return None
    src, _why = _lazpatch.layered_source(path)
    if src is None:
        return None
    if kernels(src.point_count) is None:
        return None
    return src


def _is_compressed(path: str) -> bool:
    """Whether the LAS header says the point data is LAZ-compressed."""
    try:
        with open(path, "rb") as fh:
            head = fh.read(105)
        fmt = head[104]
        return bool(fmt & 0x80 or fmt & 0x40)
    except (OSError, IndexError):
        return False


def write_cloud(cloud: PointCloud, path: str, progress=None, is_cancelled=None) -> str:
    """Write ``cloud`` to ``path`` atomically (LAZ when ``path`` ends in .laz).

    The record is written as it is in memory: header fields, VLRs, EVLRs,
    point format, version, scales and offsets are kept.  Returns the path.
    """
    laspy = _laspy()
    mon = as_monitor(progress, is_cancelled)
    path = os.path.abspath(path)
    compress = path.lower().endswith(".laz")
    kwargs = {"do_compress": compress}
    if compress:
        kwargs["laz_backend"] = _require_laz_backend(laspy, path)
    mon.check()
    if cloud.partial and compress:
        from .laz.patch import NotPatchable

        try:
            with atomic_output(path) as tmp:
                with open(tmp, "wb") as fh:
                    _write_layers(cloud, fh, mon)
            mon.report(1.0)
            return path
        except NotPatchable:
            pass                    # written in full below
    with atomic_output(path) as tmp:
        with open(tmp, "wb") as fh:
            _write_las(cloud.las, fh, monitor=mon, **kwargs)
        mon.check()
    mon.report(1.0)
    return path


def write_records(path: str, header, records, progress=None, is_cancelled=None) -> str:
    """Stream point records to a LAS/LAZ file atomically (bounded memory).

    Parameters
    ----------
    path : str
        LAZ when it ends in ``.laz``.
    header : laspy.LasHeader
        The header the records were made for (laspy updates its counts and
        bounds while writing).
    records : iterable of (laspy point record, float)
        Each chunk of points and the fraction of the work done before it.
    progress, is_cancelled : callable, optional

    Returns
    -------
    str
        The absolute path.
    """
    laspy = _laspy()
    mon = as_monitor(progress, is_cancelled)
    path = check_output_path(path)
    compress = path.lower().endswith(".laz")
    kwargs = {"do_compress": compress}
    if compress:
        kwargs["laz_backend"] = _require_laz_backend(laspy, path)
    with atomic_output(path) as tmp:
        with laspy.open(tmp, mode="w", header=header, **kwargs) as writer:
            for record, fraction in records:
                mon.step(fraction)
                writer.write_points(record)
        mon.check()
    mon.report(1.0)
    return path


def _write_layers(cloud: PointCloud, fh, monitor) -> None:
    """Write a partial cloud by copying the unchanged LAZ layers of its source."""
    from .laz.patch import NotPatchable, rewrite_layers

    if len(cloud._pending) > 1:
        raise NotPatchable("more than one new extra dimension")
    las = cloud._las
    rec = las.points.array.view(np.uint8).reshape(-1, las.points.array.dtype.itemsize)
    returns = rec[:, 14]
    channel = (rec[:, 15] >> np.uint8(4)) & np.uint8(3)
    name, (values, description) = next(iter(cloud._pending.items()), (None, (None, "")))
    rewrite_layers(cloud._layered, las.header, fh, np.asarray(las.classification, np.uint8),
                   channel, returns, height=values, height_name=name or HEIGHT_DIMENSION,
                   height_description=description, monitor=monitor, points=las.points)


#: points per write call: a multiple of LASzip's 50,000-point chunks, so that the
#: compressed file is the one a single call gives; cancel is checked between calls
_WRITE_BLOCK = 150_000


def is_copc_record(vlr) -> bool:
    return getattr(vlr, "user_id", "").rstrip("\0") == "copc"


def _drop_copc(las) -> None:
    """Remove the COPC info VLR and hierarchy EVLR (``user_id`` 'copc') from ``las``.

    A cloud read from a COPC file keeps them in its header, but what Grove writes is a
    plain LAS/LAZ (its points are not in the octree's order), and laspy refuses to
    write them ("Writing COPC is not supported").
    """
    drop_copc_records(las.header)
    if getattr(las, "evlrs", None):
        keep = [v for v in las.evlrs if not is_copc_record(v)]
        if len(keep) != len(las.evlrs):
            las.evlrs = shim.vlr_list(keep)


def drop_copc_records(header) -> None:
    """Remove the COPC info VLR (and a hierarchy VLR) from a ``laspy.LasHeader``, in place."""
    if any(is_copc_record(v) for v in header.vlrs):
        header.vlrs = shim.vlr_list([v for v in header.vlrs if not is_copc_record(v)])


def without_copc(header, evlrs=()):
    """``(header, evlrs)`` of a plain LAS/LAZ written from a COPC file's header and EVLRs.

    The header is copied only when it holds COPC records (the caller's is left alone);
    ``evlrs`` comes back as a list without them.
    """
    if any(is_copc_record(v) for v in header.vlrs):
        import copy

        header = copy.deepcopy(header)
        drop_copc_records(header)
    return header, [v for v in (evlrs or []) if not is_copc_record(v)]


def _write_las(las, fh, do_compress: bool, laz_backend=None, monitor=None) -> None:
    """``las.write(fh, do_compress, laz_backend)`` with a faster header update, cancellable.

    laspy's writer updates the header (bounds, points per return, GPS time
    range) with full passes over the record, sorting the return numbers
    (``np.unique``): about 2 s for 35M points.  :func:`~grove.core.io._header.grow_header` does
    the same in blocks on two threads with a histogram; the file's bytes are
    the same (tested against ``LasData.write``).  The points go in blocks of
    :data:`_WRITE_BLOCK` with a progress report and a cancel check between
    them (laspy's extra-bytes statistics come from the first block, as from a
    single call); without the shim (another laspy) they go in one call.
    """
    laspy = _laspy()
    _drop_copc(las)
    with laspy.LasWriter(fh, las.header, do_compress=do_compress, closefd=False,
                         laz_backend=laz_backend) as writer:
        first = []

        def grow(header, points, extra=True, gps=True):
            grow_header(header, points, extra=extra and not first, gps=gps)
            first.append(True)

        points = las.points
        n = len(points)
        if shim.patch_header_update(writer, grow) and n > _WRITE_BLOCK:
            for s in range(0, n, _WRITE_BLOCK):
                if monitor is not None:
                    monitor.step(s / n)
                writer.write_points(points[s:s + _WRITE_BLOCK])
        else:
            writer.write_points(points)
        if las.header.version.minor >= 4 and las.evlrs is not None:
            writer.write_evlrs(las.evlrs)


def _add_extra_dim(las, params) -> None:
    """``las.add_extra_dim(params)``, copying the point records as raw bytes.

    laspy copies the records field by field (bit fields included), which
    takes seconds for millions of points.  The new dimension is appended
    after the existing ones, so the old bytes of every record are a prefix
    of the new record: a strided byte copy is the same copy.  Falls back to
    laspy when the layout is not a prefix.
    """
    laspy = _laspy()
    old = las.points
    old_dtype = old.array.dtype
    las.header.add_extra_dims([params])
    new = laspy.ScaleAwarePointRecord.zeros(len(old), header=las.header)
    new_dtype = new.array.dtype
    prefix = all(name in new_dtype.fields and new_dtype.fields[name] == old_dtype.fields[name]
                 for name in old_dtype.names)
    if prefix and new_dtype.itemsize >= old_dtype.itemsize and old.array.flags.c_contiguous:
        n = len(old)
        dst = new.array.view(np.uint8).reshape(n, new_dtype.itemsize)
        src = old.array.view(np.uint8).reshape(n, old_dtype.itemsize)
        w = old_dtype.itemsize

        def copy(s):       # row blocks on two threads: 4x faster than one strided copy
            dst[s:s + _COPY_BLOCK, :w] = src[s:s + _COPY_BLOCK]

        map_blocks(copy, n, _COPY_BLOCK)
    else:  # pragma: no cover - laspy always appends extra bytes
        new.copy_fields_from(old)
    shim.replace_points(las, new)   # same points: the setter's header update is not needed


def open_chunks(path: str, chunk_size: int = 2_000_000) -> Iterator:
    """Iterate over a LAS/LAZ file in chunks of laspy ``ScaleAwarePointRecord``.

    Memory stays bounded by ``chunk_size`` points, whatever the file's size.
    Use :func:`header_of` for the header.
    """
    laspy = _laspy()
    path = check_input_path(path)
    kwargs = {}
    if path.lower().endswith(".laz") or _is_compressed(path):
        kwargs["laz_backend"] = _require_laz_backend(laspy, path)
    try:
        with laspy.open(path, **kwargs) as reader:
            yield from reader.chunk_iterator(int(chunk_size))
    except InputError:
        raise
    except Exception as exc:
        raise InputError.of("damaged_cloud", path=path, reason=exc) from exc


def header_of(path: str):
    """Read only the header (and VLRs) of a LAS/LAZ file."""
    laspy = _laspy()
    path = check_input_path(path)
    try:
        with laspy.open(path) as reader:
            return reader.header
    except Exception as exc:
        raise InputError.of("damaged_cloud", path=path, reason=exc) from exc


# ---------------------------------------------------------------------------
# Reading only coordinates, classes and flags
# ---------------------------------------------------------------------------

#: the class and withheld bits of the LAS point formats 0-5 (raw_classification) and
#: 6-10 (classification, classification_flags), as laspy defines them
_CLASS_0, _WITHHELD_0, _WITHHELD_6 = 0b00011111, 0b10000000, 0b00000100


def _class_fields(names):
    """``(class field, class mask, flag field, withheld mask)`` of a record layout, or None."""
    if "classification" in names and "classification_flags" in names:
        return "classification", 0xFF, "classification_flags", _WITHHELD_6
    if "raw_classification" in names:
        return "raw_classification", _CLASS_0, "raw_classification", _WITHHELD_0
    return None


def read_points(path: str, chunk_size: int = 2_000_000, progress=None, is_cancelled=None):
    """Read only coordinates, classes and the withheld flag of a LAS/LAZ file, chunk by chunk.

    Faster and lighter than :func:`read_cloud` (about 26 bytes per point):
    layered LAZ files decode only those layers, chunks are decoded on a
    second thread into reused buffers and converted in one compiled pass.

    Returns
    -------
    xyz : ndarray of float64, shape (N, 3)
        Coordinates relative to ``origin``.
    origin : ndarray of float64, shape (3,)
        The header's minimum rounded down to whole metres.
    classification : ndarray of uint8, shape (N,)
    withheld : ndarray of bool, shape (N,)
    header : laspy.LasHeader
    """
    mon = as_monitor(progress, is_cancelled)
    header = header_of(path)
    total = int(header.point_count)
    origin = np.floor(np.asarray(header.mins, dtype=np.float64))
    if not np.all(np.isfinite(origin)):
        origin = np.zeros(3)
    xyz = np.empty((total, 3), dtype=np.float64)
    cls = np.empty(total, dtype=np.uint8)
    wh = np.zeros(total, dtype=bool)
    scales = np.asarray(header.scales, dtype=np.float64)
    offsets = np.asarray(header.offsets, dtype=np.float64)
    i = 0
    kern = kernels(total)
    fields = None
    for chunk in prefetch(_coordinate_chunks(path, chunk_size)):   # decoded while converted
        m = len(chunk)
        if i + m > total:  # header count wrong: grow
            grow = max(i + m, 2 * total)
            xyz = np.resize(xyz, (grow, 3))
            cls = np.resize(cls, grow)
            wh = np.resize(wh, grow)
            total = grow
        arr = chunk.array
        if kern is not None and fields is None:
            fields = _class_fields(arr.dtype.names)   # the same layout for every chunk
        if kern is not None and fields:      # one compiled pass over the records
            craw, cmask, fraw, wmask = fields
            kern.map_chunk(arr["X"], arr["Y"], arr["Z"], arr[craw], cmask, arr[fraw], wmask,
                           *(float(v) for v in scales), *(float(offsets[d] - origin[d]) for d in range(3)),
                           xyz[i:i + m], cls[i:i + m], wh[i:i + m])
        else:
            for d, name in enumerate(("X", "Y", "Z")):
                dst = xyz[i:i + m, d]
                np.multiply(arr[name], scales[d], out=dst, casting="unsafe")
                dst += offsets[d] - origin[d]
            cls[i:i + m] = chunk.classification
            try:
                wh[i:i + m] = chunk.withheld
            except (AttributeError, ValueError):  # pragma: no cover
                pass
        i += m
        mon.step(i / max(int(header.point_count), 1))
    if i != xyz.shape[0]:
        xyz, cls, wh = xyz[:i], cls[:i], wh[:i]
    return xyz, origin, cls, wh, header


def _coordinate_chunks(path: str, chunk_size: int):
    """Chunks of a LAS/LAZ file, decompressing only x, y, z, class and flags when possible.

    LAZ files of point formats 6-10 are compressed in layers, and laspy can
    skip the layers it is not asked for (colours, GPS time, intensity, ...),
    which makes reading much faster.  Other files are read as usual.
    """
    laspy = _laspy()
    sel_type = getattr(laspy, "DecompressionSelection", None)
    path = check_input_path(path)
    compressed = path.lower().endswith(".laz") or _is_compressed(path)
    if sel_type is None or not compressed:
        yield from open_chunks(path, chunk_size)
        return
    sel = sel_type.XY_RETURNS_CHANNEL | sel_type.Z | sel_type.CLASSIFICATION | sel_type.FLAGS
    try:
        with laspy.open(path, laz_backend=_require_laz_backend(laspy, path),
                        decompression_selection=sel) as reader:
            yield from _decoded_chunks(laspy, reader, int(chunk_size))
    except InputError:
        raise
    except TypeError:  # pragma: no cover - an older laspy without the keyword
        yield from open_chunks(path, chunk_size)
    except Exception as exc:
        raise InputError.of("damaged_cloud", path=path, reason=exc) from exc


#: decode buffers in turn: the one being decoded, one waiting in the prefetch
#: queue and the one the caller works on
_RING = 3


def _decoded_chunks(laspy, reader, chunk_size: int):
    """``reader.chunk_iterator(chunk_size)``, decoding into a few reused buffers.

    laspy allocates a new record per chunk, and the first write into new
    memory is expensive on virtual machines; lazrs's decompressor can fill
    an existing buffer instead.  Each chunk stays valid until ``_RING - 1``
    further chunks have been taken (the prefetch queue of
    :func:`read_points` holds one).  Falls back on laspy's iterator when
    its decompressor is not reachable.
    """
    dec = shim.decompressor(reader)
    if dec is None:  # pragma: no cover - other laspy
        yield from reader.chunk_iterator(chunk_size)
        return
    fmt = reader.header.point_format
    dt = fmt.dtype()
    total = int(reader.header.point_count)
    size = dt.itemsize
    ring = [np.empty(min(chunk_size, max(total, 1)) * size, np.uint8)
            for _ in range(min(_RING, -(-total // chunk_size)))]
    done = 0
    j = 0
    while done < total:
        m = min(chunk_size, total - done)
        buf = ring[j % len(ring)][:m * size]
        dec.decompress_many(buf)
        yield laspy.PackedPointRecord(buf.view(dt), fmt)
        done += m
        j += 1
