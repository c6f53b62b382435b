"""The layer-copying LAZ writer: the same file as laspy's full re-compression.

A cloud read with ``read_cloud(path, output=...)`` from a layered LAZ file
(LAS 1.4, point formats 6-10) decodes only coordinates, returns, classes and
flags; ``write_cloud`` then re-encodes the classification and the new extra
bytes and copies every other layer.  These tests compare its output byte
for byte with the full path (laspy + lazrs), which is the strongest check
that the arithmetic coder and the chunk layout are right.
"""

import os

import numpy as np
import pytest
from grove.core import CancelledError
from grove.core._compiled import jit as _jit
from grove.core.io import las as _lasio
from grove.core.io.laz import patch as _lazpatch
from lasfactory import make_las, terrain_cloud

pytest.importorskip("numba", reason="the layer-copying writer needs numba's compiled coder")

HAG = "HeightAboveGround"


@pytest.fixture(scope="module", autouse=True)
def compiled():
    if _jit.kernels() is None:
        pytest.skip(f"compiled kernels unavailable: {_jit.status()}")


def _cloud_file(tmp_path, fmt=7, n=120_001, extra=True, name="in.laz", channels=None, seed=0):
    xyz, _g = terrain_cloud(n=n, seed=seed)
    las = make_las(xyz, version="1.4", point_format=fmt, extra=extra, seed=seed)
    if channels is not None:
        las.scanner_channel = channels
    path = str(tmp_path / name)
    las.write(path)
    return path


def _classify(cloud, seed=0, constant_height=False):
    rng = np.random.default_rng(seed)
    n = cloud.n
    cls = rng.choice([1, 2, 2, 7], n).astype(np.uint8)
    cls[: n // 3] = 2                               # long runs too
    cloud.set_classification(cls)
    height = np.zeros(n, np.float32) if constant_height else rng.normal(0, 2, n).astype(np.float32)
    cloud.set_extra_dimension(HAG, height, description="Height above CSF cloth (m)")
    return cls, height


def _both(inp, tmp_path, tag="", **kw):
    """Write the same change through the full path and the layer copy; return both files' bytes."""
    full = _lasio.read_cloud(inp)
    part = _lasio.read_cloud(inp, output=str(tmp_path / "x.laz"))
    assert not full.partial and part.partial
    want = _classify(full, **kw)
    got = _classify(part, **kw)
    a, b = str(tmp_path / f"full{tag}.laz"), str(tmp_path / f"part{tag}.laz")
    _lasio.write_cloud(full, a)
    _lasio.write_cloud(part, b)
    assert part.partial, "the layer copy fell back on the full writer"
    for w, g in zip(want, got):
        np.testing.assert_array_equal(w, g)
    return a, b


@pytest.mark.parametrize("fmt,extra", [(6, False), (7, True), (8, True), (9, False), (10, True)])
def test_same_file_as_full_recompression(tmp_path, fmt, extra):
    """Point formats 6-10, with and without extra bytes, 3 LAZ chunks, a VLR, an EVLR and a CRS."""
    inp = _cloud_file(tmp_path, fmt=fmt, extra=extra)
    before = open(inp, "rb").read()
    a, b = _both(inp, tmp_path)
    assert open(a, "rb").read() == open(b, "rb").read()
    assert open(inp, "rb").read() == before                   # the input is untouched
    import laspy

    out = laspy.read(b)
    src = laspy.read(inp)
    for dim in src.point_format.dimension_names:
        if dim != "classification":
            np.testing.assert_array_equal(np.asarray(out[dim]), np.asarray(src[dim]), err_msg=dim)
    assert out.evlrs[0].record_data == src.evlrs[0].record_data
    assert out.header.parse_crs() == src.header.parse_crs()


def test_existing_height_dimension_is_rewritten_in_place(tmp_path):
    inp = _cloud_file(tmp_path, fmt=7)
    a, _b = _both(inp, tmp_path, tag="1")                     # a has HeightAboveGround now
    c, d = _both(a, tmp_path, tag="2", seed=5)
    assert open(c, "rb").read() == open(d, "rb").read()
    import laspy

    assert list(laspy.read(d).point_format.extra_dimension_names).count(HAG) == 1


def test_constant_values_give_empty_layers(tmp_path):
    """A height of 0 everywhere: LASzip's empty layers, read back as zeros."""
    import laspy

    inp = _cloud_file(tmp_path, fmt=6, extra=False)
    part = _lasio.read_cloud(inp, output=str(tmp_path / "o.laz"))
    cls, _h = _classify(part, constant_height=True)
    _lasio.write_cloud(part, str(tmp_path / "o.laz"))
    out = laspy.read(str(tmp_path / "o.laz"))
    np.testing.assert_array_equal(out.classification, cls)
    assert not np.asarray(out[HAG]).any()


def test_several_scanner_channels(tmp_path):
    """Interleaved channels: classes keep the layer copy; a new extra dimension falls back, same result."""
    import laspy

    n = 120_001
    rng = np.random.default_rng(3)
    inp = _cloud_file(tmp_path, fmt=6, n=n, channels=rng.choice(4, n, p=[0.7, 0.1, 0.1, 0.1]))
    full = _lasio.read_cloud(inp)
    part = _lasio.read_cloud(inp, output=str(tmp_path / "o.laz"))
    cls = rng.choice([1, 2], n).astype(np.uint8)
    full.set_classification(cls)
    part.set_classification(cls)
    _lasio.write_cloud(full, str(tmp_path / "a.laz"))
    _lasio.write_cloud(part, str(tmp_path / "b.laz"))
    assert part.partial
    assert open(tmp_path / "a.laz", "rb").read() == open(tmp_path / "b.laz", "rb").read()

    part = _lasio.read_cloud(inp, output=str(tmp_path / "o.laz"))
    _c, height = _classify(part)
    _lasio.write_cloud(part, str(tmp_path / "c.laz"))
    assert not part.partial                                   # read in full and written by laspy
    out = laspy.read(str(tmp_path / "c.laz"))
    np.testing.assert_array_equal(np.asarray(out[HAG]), height)
    np.testing.assert_array_equal(out.scanner_channel, laspy.read(inp).scanner_channel)


@pytest.mark.parametrize("case", ["las output", "format 3", "las input"])
def test_other_files_are_read_in_full(tmp_path, case):
    if case == "format 3":
        xyz, _g = terrain_cloud(n=2000)
        inp = str(tmp_path / "in.laz")
        make_las(xyz, version="1.2", point_format=3).write(inp)
    elif case == "las input":
        xyz, _g = terrain_cloud(n=2000)
        inp = str(tmp_path / "in.las")
        make_las(xyz, point_format=6).write(inp)
    else:
        inp = _cloud_file(tmp_path, n=2000)
    out = str(tmp_path / ("o.las" if case == "las output" else "o.laz"))
    assert not _lasio.read_cloud(inp, output=out).partial
    if case != "las output":
        assert _lazpatch.layered_source(inp)[0] is None


def test_partial_cloud_reads_the_rest_when_asked(tmp_path):
    import laspy

    inp = _cloud_file(tmp_path, n=5000)
    src = laspy.read(inp)
    cloud = _lasio.read_cloud(inp, output=str(tmp_path / "o.laz"))
    np.testing.assert_array_equal(cloud.classification, src.classification)
    np.testing.assert_array_equal(cloud.xyz(local=False)[:, 2], np.asarray(src.z))
    assert cloud.partial
    np.testing.assert_array_equal(cloud.get_dimension("intensity"), src.intensity)
    assert not cloud.partial
    # changes made before the full read survive it
    cloud = _lasio.read_cloud(inp, output=str(tmp_path / "o.laz"))
    cloud.set_classification(np.full(cloud.n, 2, np.uint8))
    cloud.set_extra_dimension(HAG, np.arange(cloud.n, dtype=np.float32))
    assert cloud.has_dimension(HAG)
    sub = cloud.subset(np.arange(cloud.n) % 2 == 0)
    np.testing.assert_array_equal(sub.get_dimension("gps_time"), np.asarray(src.gps_time)[::2])
    np.testing.assert_array_equal(sub.get_dimension(HAG), np.arange(0, cloud.n, 2, dtype=np.float32))
    assert (sub.classification == 2).all()


@pytest.mark.parametrize("fmt", [7, 3])
def test_coordinates_only_decodes_the_coordinate_layers(tmp_path, fmt):
    """A read-only cloud (palm inventory, canopy height): the same coordinates, classes and
    flags as a full read; the other layers only on demand; formats 0-5 are read whole."""
    import laspy

    inp = _cloud_file(tmp_path, fmt=fmt, n=20_000)
    src = laspy.read(inp)
    src.withheld = np.arange(len(src.points)) % 5 == 0
    src.write(inp)
    cloud = _lasio.read_cloud(inp, coordinates_only=True)
    assert cloud.partial == (fmt == 7)
    np.testing.assert_array_equal(cloud.xyz(local=False), np.column_stack([src.x, src.y, src.z]))
    np.testing.assert_array_equal(cloud.classification, src.classification)
    np.testing.assert_array_equal(cloud.withheld, np.asarray(src.withheld, dtype=bool))
    assert np.asarray(src.intensity).any()
    np.testing.assert_array_equal(cloud.get_dimension("intensity"), src.intensity)
    assert not cloud.partial


def test_a_partial_cloud_whose_file_is_gone_says_so_and_stays_partial(tmp_path):
    from grove.core import InputError

    inp = _cloud_file(tmp_path, n=5000)
    cloud = _lasio.read_cloud(inp, coordinates_only=True)
    os.rename(inp, inp + ".moved")
    for _ in range(2):                       # never the undecoded layers as if they were data
        with pytest.raises(InputError, match="in.laz"):
            cloud.get_dimension("intensity")
        assert cloud.partial


def test_cancel_leaves_no_output(tmp_path, monkeypatch):
    inp = _cloud_file(tmp_path, n=200_001)
    monkeypatch.setattr(_lazpatch, "_CHUNKS_PER_BATCH", 1)
    cloud = _lasio.read_cloud(inp, output=str(tmp_path / "o.laz"))
    _classify(cloud)
    calls = []

    def cancelled():
        calls.append(1)
        return len(calls) > 2

    with pytest.raises(CancelledError):
        _lasio.write_cloud(cloud, str(tmp_path / "o.laz"), is_cancelled=cancelled)
    assert sorted(os.listdir(tmp_path)) == ["in.laz"]


def test_csfground_uses_the_layer_copy(tmp_path, run_alg, monkeypatch):
    """grove:csfground on a layered LAZ: the layer copy, and the same file as the full path."""
    inp = _cloud_file(tmp_path, fmt=7, n=60_000)
    calls = []
    real = _lazpatch.rewrite_layers

    def spy(*args, **kwargs):
        calls.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(_lazpatch, "rewrite_layers", spy)
    res = run_alg("grove:csfground", {"INPUT": inp, "OUTPUT": str(tmp_path / "fast.laz")})
    assert calls == [1]
    monkeypatch.setenv("GROVE_NO_JIT", "1")
    res2 = run_alg("grove:csfground", {"INPUT": inp, "OUTPUT": str(tmp_path / "slow.laz")})
    assert calls == [1]
    assert res["GROUND_COUNT"] == res2["GROUND_COUNT"]
    assert open(tmp_path / "fast.laz", "rb").read() == open(tmp_path / "slow.laz", "rb").read()


def _rechunk(src, dst, fixed=None, variable=None, trailing_empty=False):
    """Re-compress ``src`` with another fixed chunk size or with variable chunks (point counts)."""
    import struct

    import laspy
    import lazrs

    data = open(src, "rb").read()
    header_size, offset, n_vlrs = struct.unpack_from("<HIL", data, 94)
    evlr_start, n_evlrs = struct.unpack_from("<QL", data, 235)
    las = laspy.read(src)
    vlr = lazrs.LazVlr.new_for_compression(data[104] & 0x3F, las.point_format.num_extra_bytes,
                                           variable is not None)
    record = bytearray(vlr.record_data())
    if fixed is not None:
        struct.pack_into("<I", record, 12, fixed)
        vlr = lazrs.LazVlr(bytes(record))
    block = bytearray(data[:offset])
    pos = header_size
    for _ in range(n_vlrs):
        user = bytes(block[pos + 2:pos + 18]).split(b"\0", 1)[0]
        rid, rlen = struct.unpack_from("<HH", block, pos + 18)
        if user == b"laszip encoded" and rid == 22204:
            block[pos + 54:pos + 54 + rlen] = record
        pos += 54 + rlen
    raw = las.points.array.tobytes()
    size = las.points.array.dtype.itemsize
    with open(dst, "wb") as fh:
        fh.write(block)
        comp = lazrs.LasZipCompressor(fh, vlr)
        comp.reserve_offset_to_chunk_table()
        if variable is None:
            comp.compress_many(raw)
        else:
            s = 0
            for c in variable:
                comp.compress_many(raw[s * size:(s + c) * size])
                s += c
                if s < len(las.points) or trailing_empty:
                    comp.finish_current_chunk()
        comp.done()
        if n_evlrs:
            at = fh.tell()
            fh.write(data[evlr_start:])
            fh.seek(235)
            fh.write(struct.pack("<Q", at))
    return str(dst)


def _same_values(a, b):
    import laspy

    la, lb = laspy.read(a), laspy.read(b)
    assert list(la.point_format.dimension_names) == list(lb.point_format.dimension_names)
    for dim in la.point_format.dimension_names:
        np.testing.assert_array_equal(np.asarray(la[dim]), np.asarray(lb[dim]), err_msg=dim)
    assert np.allclose(la.header.mins, lb.header.mins) and np.allclose(la.header.maxs, lb.header.maxs)
    assert list(la.header.number_of_points_by_return) == list(lb.header.number_of_points_by_return)


@pytest.mark.parametrize("layout", ["fixed 1000", "fixed 1", "variable", "trailing empty chunk"])
def test_other_chunk_layouts(tmp_path, layout):
    """Small fixed chunks and variable chunks are copied too; an empty chunk falls back."""
    base = _cloud_file(tmp_path, fmt=7, n=3001, name="base.laz")
    kw = {"fixed 1000": dict(fixed=1000), "fixed 1": dict(fixed=1),
          "variable": dict(variable=[7, 1, 2000, 993]),
          "trailing empty chunk": dict(variable=[1500, 1501], trailing_empty=True)}[layout]
    inp = _rechunk(base, tmp_path / "in.laz", **kw)
    if layout != "trailing empty chunk":
        a, b = _both(inp, tmp_path)
    else:
        part = _lasio.read_cloud(inp, output=str(tmp_path / "b.laz"))
        full = _lasio.read_cloud(inp)
        _classify(part)
        _classify(full)
        a, b = str(tmp_path / "a.laz"), str(tmp_path / "b.laz")
        _lasio.write_cloud(full, a)
        _lasio.write_cloud(part, b)
        assert not part.partial                   # fell back on the full writer
    _same_values(a, b)


def test_empty_cloud_and_standard_float_dimension(tmp_path):
    """No points, and a float32 *standard* dimension: the full writer, same values."""
    import laspy

    h = laspy.LasHeader(point_format=6, version="1.4")
    laspy.LasData(h).write(str(tmp_path / "empty.laz"))
    cloud = _lasio.read_cloud(str(tmp_path / "empty.laz"), output=str(tmp_path / "e.laz"))
    cloud.set_extra_dimension(HAG, np.zeros(0, np.float32))
    _lasio.write_cloud(cloud, str(tmp_path / "e.laz"))
    assert laspy.read(str(tmp_path / "e.laz")).header.point_count == 0

    inp = _cloud_file(tmp_path, fmt=9, n=5000, extra=False, name="f9.laz")
    values = np.linspace(-1, 1, 5000).astype(np.float32)
    outs = []
    for output in (None, str(tmp_path / "p.laz")):
        cloud = _lasio.read_cloud(inp, output=output)
        cloud.set_extra_dimension("return_point_wave_location", values)
        path = str(tmp_path / ("full.laz" if output is None else "p.laz"))
        _lasio.write_cloud(cloud, path)
        outs.append(path)
    _same_values(*outs)
    np.testing.assert_array_equal(laspy.read(outs[1]).return_point_wave_location, values)


def test_stale_header_bounds_are_recomputed_as_laspy_does(tmp_path):
    import struct

    inp = _cloud_file(tmp_path, fmt=7, n=5000)
    data = bytearray(open(inp, "rb").read())
    struct.pack_into("<d", data, 179, 1e7)                 # max x, far off
    open(inp, "wb").write(bytes(data))
    a, b = _both(inp, tmp_path)
    assert open(a, "rb").read() == open(b, "rb").read()
