"""Write small COPC files for the tests (laspy cannot write COPC; lazrs compresses the nodes).

A COPC file (https://copc.io) is a LAZ 1.4 file (point format 6-8) whose first VLR is the
COPC info VLR, whose points are grouped by the nodes of an octree, each node one LAZ chunk
of variable size, and whose hierarchy EVLR lists every node's key, file offset, byte size
and point count.  :func:`write_copc` writes one from a ``laspy.LasData``: the octree has
``depth`` levels below the root, and each point goes to one node (a random share to the
coarser levels, as a real COPC keeps a subsample of the cloud at each level).
"""

import struct

import numpy as np

_COPC_INFO = struct.Struct("<5d2Q2d11Q")           # 160 bytes
_ENTRY = struct.Struct("<4iQii")                   # 32 bytes
_VLR_HEADER = struct.Struct("<H16sHH32s")          # 54 bytes
_EVLR_HEADER = struct.Struct("<H16sHQ32s")         # 60 bytes
_HEADER_SIZE = 375


def _vlr(user, record, data, description=b""):
    return _VLR_HEADER.pack(0, user.encode().ljust(16, b"\0"), record, len(data),
                            description.ljust(32, b"\0")) + data


def octree_nodes(xyz, depth=2, seed=0):
    """Node keys ``(level, x, y, z)`` per point and the root cube ``(center, halfsize)``."""
    mins, maxs = xyz.min(axis=0), xyz.max(axis=0)
    center = (mins + maxs) / 2
    halfsize = float(np.max(maxs - mins)) / 2 + 0.01
    rng = np.random.default_rng(seed)
    u = rng.random(len(xyz))
    # 1/64 of the points at the root, 1/8 of the rest at each level below, the rest at the leaves
    level = np.full(len(xyz), depth, dtype=np.int64)
    share = 1.0 / 64
    for lv in range(depth):
        take = (level == depth) & (u < share * (8 ** lv))
        level[take] = lv
    rel = (xyz - (center - halfsize)) / (2 * halfsize)            # 0..1 in the root cube
    cells = np.floor(rel * (2 ** level)[:, None]).astype(np.int64)
    cells = np.minimum(cells, (2 ** level)[:, None] - 1)
    keys = np.column_stack([level, cells])
    # a reader walks the octree from the root: every node with points needs its parent to
    # have points too, so the first point of an orphan moves up to its parent
    for lv in range(depth, 0, -1):
        have = {tuple(k) for k in keys[keys[:, 0] == lv - 1]}
        at = np.flatnonzero(keys[:, 0] == lv)
        parents = np.column_stack([np.full(len(at), lv - 1), keys[at, 1:] >> 1])
        _, first = np.unique(parents, axis=0, return_index=True)
        for i in first:
            if tuple(parents[i]) not in have:
                keys[at[i]] = parents[i]
                have.add(tuple(parents[i]))
    return keys, center, halfsize


def write_copc(las, path, depth=2, seed=0, extra_evlr=False):
    """Write ``las`` (a LAS 1.4 ``laspy.LasData`` of point format 6-8 with a WKT CRS) as COPC.

    ``extra_evlr`` adds a custom EVLR after the hierarchy (user "grove-test", record 7).
    """
    import lazrs

    h = las.header
    assert h.point_format.id in (6, 7, 8), "COPC needs point format 6, 7 or 8"
    xyz = np.column_stack([np.asarray(las.x), np.asarray(las.y), np.asarray(las.z)])
    keys, center, halfsize = octree_nodes(xyz, depth, seed)
    order = np.lexsort((keys[:, 3], keys[:, 2], keys[:, 1], keys[:, 0]))
    raw = las.points.array[order]
    keys = keys[order]
    starts = np.flatnonzero(np.r_[True, np.any(keys[1:] != keys[:-1], axis=1)])
    ends = np.r_[starts[1:], len(keys)]

    n_extra = h.point_format.num_extra_bytes
    laz_vlr = lazrs.LazVlr.new_for_compression(h.point_format.id, n_extra, use_variable_size_chunks=True)
    wkt = h.parse_crs().to_wkt().encode() + b"\0" if h.parse_crs() is not None else b""
    gps = np.asarray(las.gps_time) if "gps_time" in h.point_format.dimension_names else np.zeros(1)
    vlrs_wo_info = _vlr("laszip encoded", 22204, laz_vlr.record_data(), b"lazrs")
    if wkt:
        vlrs_wo_info += _vlr("LASF_Projection", 2112, wkt, b"WKT")
    info_len = _VLR_HEADER.size + _COPC_INFO.size
    offset_to_points = _HEADER_SIZE + info_len + len(vlrs_wo_info)

    with open(path, "w+b") as fh:
        fh.write(b"\0" * offset_to_points)
        comp = lazrs.LasZipCompressor(fh, laz_vlr)
        comp.reserve_offset_to_chunk_table()
        entries = []
        for s, e in zip(starts, ends):
            begin = fh.tell()
            comp.compress_many(raw[s:e].tobytes())
            comp.finish_current_chunk()
            entries.append((tuple(int(v) for v in keys[s]), begin, fh.tell() - begin, int(e - s)))
        comp.done()
        fh.seek(0, 2)
        evlr_start = fh.tell()
        page = b"".join(_ENTRY.pack(*k, off, size, cnt) for k, off, size, cnt in entries)
        fh.write(_EVLR_HEADER.pack(0, b"copc".ljust(16, b"\0"), 1000, len(page),
                                   b"EPT hierarchy".ljust(32, b"\0")))
        hier_offset = fh.tell()
        fh.write(page)
        n_evlrs = 1
        if extra_evlr:
            data = b"an extra EVLR"
            fh.write(_EVLR_HEADER.pack(0, b"grove-test".ljust(16, b"\0"), 7, len(data),
                                       b"test".ljust(32, b"\0")) + data)
            n_evlrs = 2
        info = _COPC_INFO.pack(center[0], center[1], center[2], halfsize, halfsize / 64,
                               hier_offset, len(page), float(gps.min()), float(gps.max()),
                               *([0] * 11))
        mins, maxs = xyz.min(axis=0), xyz.max(axis=0)
        counts = np.bincount(np.clip(np.asarray(las.return_number), 1, 15) - 1, minlength=15)[:15]
        header = struct.pack(
            "<4sHH16sBB32s32sHHHIIBHI5I3d3d6dQQIQ15Q",
            b"LASF", 0, 0x10 | 0x01, b"\0" * 16, 1, 4, b"grove tests".ljust(32, b"\0"),
            b"grove copcfactory".ljust(32, b"\0"), 1, 2026, _HEADER_SIZE, offset_to_points,
            3 if wkt else 2, h.point_format.id | 0x80, h.point_format.size, 0, 0, 0, 0, 0, 0,
            *h.scales, *h.offsets, maxs[0], mins[0], maxs[1], mins[1], maxs[2], mins[2],
            0, evlr_start, n_evlrs, len(xyz), *[int(c) for c in counts])
        assert len(header) == _HEADER_SIZE, len(header)
        fh.seek(0)
        fh.write(header)
        fh.write(_vlr("copc", 1, info, b"COPC info"))
        fh.write(vlrs_wo_info)
    return path
