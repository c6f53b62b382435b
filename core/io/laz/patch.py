"""Rewrite a layered LAZ file, re-encoding only the layers that change.

LAS 1.4 point formats 6–10 are compressed by LASzip in *layers*: each chunk
of (usually 50,000) points holds its first point raw, then one separately
arithmetic-coded byte stream per field group (coordinates and returns, Z,
classification, flags, intensity, ..., RGB, one per extra byte).  A Grove
algorithm that sets the classification and a ``HeightAboveGround`` extra
dimension changes two kinds of layer only.  :func:`rewrite_layers` encodes
those (compiled, :mod:`grove.core.io.laz.coder`, chunks in parallel) and copies
every other layer of the input byte for byte, so the output holds exactly
the input's other dimensions without decoding them, and writing 35M points
takes a few seconds instead of a full re-compression.

The file layout it relies on (LAZ 1.4, compressor 3 "layered chunked",
item coders version 3):

* point data starts with the 64-bit file offset of the chunk table;
* a chunk is ``[first point raw][u32 point count][u32 size per layer]
  [layer bytes in the same order]``; a layer of size 0 means "the value of
  the first point throughout";
* the chunk table (after the chunks, before any EVLRs) holds the byte size
  (and for variable chunks the point count) of every chunk.

Any other layout (point formats 0–5, older LASzip versions, EVLRs before
the chunk table) is reported by :func:`layered_source`, and any change this
writer cannot make by copying layers (an existing ``HeightAboveGround`` that
is not plain float32 extra bytes, points of several scanner channels with a
new extra dimension, empty or inconsistent chunks) raises
:class:`NotPatchable` in :func:`rewrite_layers` before the output is
complete; the caller then writes the whole cloud the usual way.
"""

from __future__ import annotations

import copy
import io
import mmap
import os
import struct
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np

_POINT14, _RGB14, _RGBNIR14, _WAVEPACKET14, _BYTE14 = 10, 11, 12, 13, 14
#: layers per item type (BYTE14: one per byte)
_LAYERS = {_POINT14: 9, _RGB14: 1, _RGBNIR14: 2, _WAVEPACKET14: 1}
_CLASS_LAYER = 2          # within POINT14's nine
_CLASS_BYTE = 16          # offset of the classification in the raw POINT14 record
_CHUNKS_PER_BATCH = 32


@dataclass(frozen=True)
class LayeredSource:
    """A layered LAZ file, parsed far enough to copy its layers."""

    path: str
    offset_to_points: int
    laszip_record: bytes
    items: Tuple[Tuple[int, int, int], ...]   # (type, size, version)
    chunk_table_offset: int
    evlr_start: int
    n_evlrs: int
    file_size: int
    point_count: int

    @property
    def raw_size(self) -> int:
        return sum(size for _, size, _ in self.items)

    @property
    def extra_bytes(self) -> int:
        return sum(size for kind, size, _ in self.items if kind == _BYTE14)


def layered_source(path: str) -> Tuple[Optional[LayeredSource], str]:
    """Parse ``path`` as a layered LAZ file: ``(source, "")`` or ``(None, reason)``."""
    try:
        size = os.path.getsize(path)
        with open(path, "rb") as fh:
            head = fh.read(375)
            if len(head) < 375 or head[:4] != b"LASF" or head[25] != 4:
                return None, "not a LAS 1.4 file"
            header_size, offset, n_vlrs = struct.unpack_from("<HIL", head, 94)
            fmt = head[104]
            if not fmt & 0x80 or (fmt & 0x3F) < 6:
                return None, "not a LAZ file of point format 6-10"
            evlr_start, n_evlrs, point_count = struct.unpack_from("<QLQ", head, 235)
            fh.seek(header_size)
            block = fh.read(max(offset - header_size, 0))
            record = None
            pos = 0
            for _ in range(n_vlrs):
                if pos + 54 > len(block):
                    break
                user = block[pos + 2:pos + 18].split(b"\0", 1)[0]
                rid, rlen = struct.unpack_from("<HH", block, pos + 18)
                if user == b"copc":
                    # a COPC file: its layers could be copied, but its header's COPC records
                    # cannot be written by laspy, and the copy would not be a valid COPC
                    return None, "a COPC file"
                if user == b"laszip encoded" and rid == 22204:
                    record = bytes(block[pos + 54:pos + 54 + rlen])
                pos += 54 + rlen
            if record is None or len(record) < 34:
                return None, "no LASzip VLR"
            compressor = struct.unpack_from("<H", record, 0)[0]
            if compressor != 3:
                return None, "not layered-chunked LAZ"
            n_items = struct.unpack_from("<H", record, 32)[0]
            if len(record) != 34 + 6 * n_items:
                return None, "unexpected LASzip VLR size"
            items = tuple(struct.unpack_from("<HHH", record, 34 + 6 * i) for i in range(n_items))
            kinds = [k for k, _, _ in items]
            if not kinds or kinds[0] != _POINT14 or items[0][1] != 30:
                return None, "the first LAZ item is not a 1.4 point"
            if any(v != 3 for _, _, v in items):
                return None, "LAZ item coders other than version 3"
            if any(k not in _LAYERS and k != _BYTE14 for k in kinds):
                return None, "unknown LAZ item"
            if _BYTE14 in kinds and kinds.index(_BYTE14) != len(kinds) - 1:
                return None, "extra bytes are not the last LAZ item"
            fh.seek(offset)
            ct = struct.unpack("<q", fh.read(8))[0]
    except (OSError, struct.error) as exc:
        return None, f"unreadable ({exc})"
    if ct <= offset or ct >= size:
        return None, "no chunk table"
    if n_evlrs and evlr_start < ct:
        return None, "EVLRs before the chunk table"
    return LayeredSource(os.path.abspath(path), offset, record, items, ct,
                         evlr_start if n_evlrs else size, n_evlrs, size, point_count), ""


def _chunk_table(src: LayeredSource):
    import lazrs

    with open(src.path, "rb") as fh:
        fh.seek(src.offset_to_points)
        table = lazrs.read_chunk_table(fh, lazrs.LazVlr(src.laszip_record))
    if table is None:
        raise NotPatchable("the LAZ file has no chunk table")
    return [(int(c), int(b)) for c, b in table]


class NotPatchable(ValueError):
    """The file or the change cannot be written by copying layers."""


def _keep_descriptors(old_header, new_header, skip) -> None:
    """Give the other extra dimensions their input descriptors (min, max, ...) verbatim."""
    import ctypes

    old = old_header.vlrs.get("ExtraBytesVlr")
    new = new_header.vlrs.get("ExtraBytesVlr")
    if not old or not new:
        return
    by_name = {st.format_name(): st for st in old[0].extra_bytes_structs}
    for st in new[0].extra_bytes_structs:
        src = by_name.get(st.format_name())
        if src is not None and st.format_name() != skip and ctypes.sizeof(src) == ctypes.sizeof(st):
            ctypes.memmove(ctypes.addressof(st), ctypes.addressof(src), ctypes.sizeof(st))


def _grow_extra_bytes_vlr(hdr, name, values) -> None:
    """Set the min/max of ``name`` in the extra-bytes VLR, as laspy's writer does."""
    vlrs = hdr.vlrs.get("ExtraBytesVlr")
    if not vlrs:
        return
    for struct_ in vlrs[0].extra_bytes_structs:
        if struct_.format_name() == name:
            struct_.partial_reset()
            struct_.grow({name: values})


def _new_record(src: LayeredSource, n_extra_new: int) -> bytes:
    items = [list(it) for it in src.items]
    if items[-1][0] == _BYTE14:
        items[-1][1] = n_extra_new
    elif n_extra_new:
        items.append([_BYTE14, n_extra_new, 3])
    body = src.laszip_record[:32] + struct.pack("<H", len(items))
    return body + b"".join(struct.pack("<HHH", *it) for it in items)


def _chunk_parts(view, data_at, sizes, first_raw, count, new_layers):
    """The pieces of one output chunk: the input's layers, with ``new_layers`` in their places.

    ``sizes`` are the input's layer sizes, its layer bytes start at
    ``data_at`` in ``view``; ``new_layers`` maps layer index -> new bytes
    (an index past the input's layers appends a layer).
    """
    n_layers = max(len(sizes), max(new_layers) + 1)
    old_at = np.concatenate([[0], np.cumsum(sizes)]) + data_at
    layers = []
    for layer in range(n_layers):
        if layer in new_layers:
            layers.append(new_layers[layer])
        else:
            layers.append(view[old_at[layer]:old_at[layer + 1]])
    lengths = [memoryview(b).nbytes for b in layers]
    return [bytes(first_raw), struct.pack("<I", count),
            struct.pack(f"<{n_layers}I", *lengths)] + [b for b in layers if len(b)]


def rewrite_layers(src: LayeredSource, header, fh, classification, channel, returns,
                   height=None, height_name: str = "HeightAboveGround",
                   height_description: str = "", monitor=None, points=None) -> None:
    """Write ``src`` to ``fh`` with new classes and (optionally) a float32 extra dimension.

    Parameters
    ----------
    src : LayeredSource
        The input file (from :func:`layered_source`).
    header : laspy.LasHeader
        The input's header (not modified).
    fh : binary file opened for writing
    classification : ndarray of uint8, shape (N,)
        The classes to write.
    channel : ndarray of uint8, shape (N,)
        Scanner channel of each point (the layers' coding context).
    returns : ndarray of uint8, shape (N,)
        The return byte of each point (return number in the low 4 bits,
        number of returns in the high 4).
    height : ndarray of float32, shape (N,), optional
        Values of the extra dimension ``height_name``, added after the
        existing extra bytes, or replacing that dimension when the input has
        it as plain float32.
    monitor : grove.core.progress.Monitor, optional
        Progress from 0 to 1 and cancellation between batches of chunks.
    points : laspy point record, optional
        The decoded points (coordinates and returns at least): the header's
        bounds and points per return are then computed from them, as
        laspy's writer does; otherwise the input's are kept.

    Raises
    ------
    NotPatchable
        When the file or the change does not have the layout this writer
        copies (the caller then writes the cloud in full).  Raised before
        the output is complete; the caller discards what was written.
    """
    import laspy
    import lazrs

    from .coder import encode_chunks

    n = int(header.point_count)
    if len(classification) != n:
        raise ValueError("classification has the wrong length")
    if n == 0:
        raise NotPatchable("no points")
    ch = np.ascontiguousarray(channel, dtype=np.uint8)
    if height is not None and int(ch.min()) != int(ch.max()):
        # lazrs and LASzip disagree on the extra-bytes context when points of
        # several scanner channels interleave: leave such files to the full writer
        raise NotPatchable("points of several scanner channels")
    table = _chunk_table(src)
    variable = struct.unpack_from("<I", src.laszip_record, 12)[0] == 0xFFFFFFFF
    hdr = copy.deepcopy(header)
    try:
        hdr.vlrs.pop(hdr.vlrs.index("LasZipVlr"))
    except ValueError:
        pass
    if points is not None:
        from .._header import grow_header

        # bounds and points per return from the points, as laspy's writer (the
        # extra-bytes statistics of the copied layers are the input's, see below)
        hdr.partial_reset()
        grow_header(hdr, points, extra=False, gps=False)
        if hdr.point_count != n:      # pragma: no cover - the record is the header's
            raise NotPatchable("the points are not the header's")
    n_old = src.extra_bytes
    hag_at = None                       # byte offset of the height in the extra bytes
    if height is not None:
        fmt = hdr.point_format
        std = fmt.size - fmt.num_extra_bytes
        if height_name in fmt.dimension_names:
            if height_name not in set(fmt.extra_dimension_names):
                raise NotPatchable(f"{height_name} is a standard dimension")
            dt = fmt.dtype()
            field = dt.fields[height_name]
            dim = fmt.dimension_by_name(height_name)
            if field[0] != np.dtype("<f4") or getattr(dim, "scales", None) is not None:
                raise NotPatchable(f"{height_name} exists with another type")
            hag_at = field[1] - std
            if hag_at < 0 or hag_at + 4 > n_old:      # pragma: no cover - extra bytes follow
                raise NotPatchable(f"{height_name} is not in the extra bytes")
        else:
            hdr.add_extra_dims([laspy.ExtraBytesParams(
                name=height_name, type=np.float32, description=height_description[:31])])
            hag_at = n_old
        _grow_extra_bytes_vlr(hdr, height_name, height)
    _keep_descriptors(header, hdr, height_name if height is not None else None)
    n_new = n_old if (height is None or hag_at < n_old) else n_old + 4
    if hdr.point_format.num_extra_bytes != n_new:
        raise NotPatchable("unexpected extra-bytes layout")
    record = _new_record(src, n_new)
    hdr.vlrs.append(laspy.vlrs.known.LasZipVlr(record))
    hdr.are_points_compressed = True
    probe = io.BytesIO()
    hdr.write_to(probe)
    start = hdr.offset_to_point_data

    layers_before_bytes = sum(_LAYERS[k] for k, _, _ in src.items if k != _BYTE14)
    raw_old = src.raw_size
    n_layers_old = layers_before_bytes + n_old
    cls = np.ascontiguousarray(classification, dtype=np.uint8)
    ret = np.ascontiguousarray(returns, dtype=np.uint8)
    rn = ret & np.uint8(15)
    nr = ret >> np.uint8(4)
    if height is not None:
        extra = np.ascontiguousarray(height, dtype="<f4").view(np.uint8).reshape(n, 4)
    else:
        extra = np.zeros((n, 0), np.uint8)
    nbytes = extra.shape[1]

    fh.seek(0)
    fh.write(probe.getvalue())          # rewritten at the end with the EVLR offset
    fh.write(b"\0" * 8)                 # offset of the chunk table, set at the end
    new_table = []
    with open(src.path, "rb") as fin:
        mm = mmap.mmap(fin.fileno(), 0, access=mmap.ACCESS_READ)
        try:
            view = memoryview(mm)
            parts = heads = None
            pos = src.offset_to_points + 8
            first = 0
            n_chunks = len(table)
            for b0 in range(0, n_chunks, _CHUNKS_PER_BATCH):
                batch = table[b0:b0 + _CHUNKS_PER_BATCH]
                heads = []
                starts = np.empty(len(batch), np.int64)
                ends = np.empty(len(batch), np.int64)
                for j, (listed, size) in enumerate(batch):
                    if size < raw_old + 4 + 4 * n_layers_old or pos + size > src.chunk_table_offset:
                        raise NotPatchable("a chunk too small for its layers")
                    count = struct.unpack_from("<I", view, pos + raw_old)[0]
                    if count == 0 or (count != listed if variable else count > listed):
                        raise NotPatchable("a chunk's point count differs from the chunk table's")
                    sizes = np.frombuffer(view, "<u4", n_layers_old, pos + raw_old + 4).astype(np.int64)
                    heads.append((pos, count, sizes))
                    starts[j] = first
                    ends[j] = first + count
                    first += count
                    pos += size
                if first > n:
                    raise NotPatchable("the chunks hold more points than the header says")
                m = np.maximum(ends - starts - 1, 0)
                cap = 3 * m + 16
                flat = np.zeros(len(batch) * (nbytes + 1) + 1, np.int64)
                np.cumsum(np.repeat(cap, nbytes + 1), out=flat[1:])
                idx = np.arange(len(batch))[:, None] * (nbytes + 1) + np.arange(nbytes + 2)
                offsets = flat[idx]           # layer j of chunk c: offsets[c, j] .. offsets[c, j + 1]
                out = np.empty(int(offsets[-1, -1]), np.uint8)
                enc = np.zeros((len(batch), nbytes + 1), np.int64)
                encode_chunks(starts, ends, cls, ch, rn, nr, extra, out, offsets, enc)
                if (enc < 0).any():
                    raise NotPatchable("an encoded layer did not fit its buffer")
                for j, (cpos, count, sizes) in enumerate(heads):
                    s = int(starts[j])
                    new_layers = {_CLASS_LAYER: out[offsets[j, 0]:offsets[j, 0] + enc[j, 0]]}
                    for b in range(nbytes):
                        lo = offsets[j, b + 1]
                        new_layers[layers_before_bytes + hag_at + b] = out[lo:lo + enc[j, b + 1]]
                    first_raw = bytearray(view[cpos:cpos + raw_old])
                    first_raw[_CLASS_BYTE] = cls[s]
                    if nbytes:
                        xb = raw_old - n_old + hag_at     # extends the record when the bytes are new
                        first_raw[xb:xb + 4] = extra[s].tobytes()
                    parts = _chunk_parts(view, cpos + raw_old + 4 + 4 * n_layers_old, sizes,
                                         first_raw, count, new_layers)
                    fh.writelines(parts)
                    new_table.append((count, sum(memoryview(p).nbytes for p in parts)))
                if monitor is not None:
                    monitor.report(min(b0 + len(batch), n_chunks) / max(n_chunks, 1))
                    monitor.check()
            if first != n:
                raise NotPatchable("the chunks hold fewer points than the header says")
            table_at = fh.tell()
            chunk_table = io.BytesIO()
            lazrs.write_chunk_table(chunk_table, new_table, lazrs.LazVlr(record))
            fh.write(chunk_table.getvalue())
            hdr.number_of_evlrs = src.n_evlrs
            hdr.start_of_first_evlr = 0
            if src.n_evlrs:
                evlr_at = fh.tell()
                fh.write(view[src.evlr_start:src.file_size])
                hdr.start_of_first_evlr = evlr_at
        finally:
            del view, parts, heads
            mm.close()
    fh.seek(0)
    final = io.BytesIO()
    hdr.write_to(final)
    if hdr.offset_to_point_data != start:      # pragma: no cover - same header size
        raise ValueError("the header changed size")
    fh.write(final.getvalue())
    fh.write(struct.pack("<q", table_at))
    fh.seek(0, io.SEEK_END)
