"""Voxel-grid subsampling: one real point per voxel (nearest the centroid), ties,
negative coordinates, CRS alignment, streaming = in memory, attributes, bad input."""

import os

import lasfactory
import numpy as np
import pytest
from grove import core, synthetic


def _brute(xyz, s, origin=(0.0, 0.0, 0.0)):
    """Reference: a Python loop over voxels (small inputs only)."""
    g = np.asarray(xyz) + np.asarray(origin)
    keys = {}
    for i, p in enumerate(g):
        k = tuple(int(v) for v in np.floor(p / s + 1e-9))
        keys.setdefault(k, []).append(i)
    kept = []
    for idx in keys.values():
        pts = np.asarray(xyz)[idx]
        d2 = ((pts - pts.mean(axis=0)) ** 2).sum(axis=1)
        best = min(range(len(idx)), key=lambda j: (round(d2[j], 12), idx[j]))
        kept.append(idx[best])
    return sorted(kept)


def test_hand_computed_example():
    pts = np.array([[0.1, 0.1, 0.1], [0.2, 0.2, 0.2], [0.9, 0.9, 0.9],  # voxel (0,0,0): centroid 0.4
                    [1.5, 0.5, 0.5],                                     # voxel (1,0,0) alone
                    [1.2, 1.2, 0.0], [1.3, 1.9, 0.1], [1.8, 1.5, 0.2]])  # voxel (1,1,0)
    # centroid of the last voxel: (1.4333, 1.5333, 0.1); distances^2: 0.2067, 0.1467, 0.1467+..
    kept = core.voxel_filter(pts, 1.0)
    d2 = ((pts[4:] - pts[4:].mean(0)) ** 2).sum(1)
    assert kept.tolist() == [1, 3, 4 + int(np.argmin(d2))]
    assert kept.dtype == np.int64


def test_one_point_per_voxel_nearest_centroid_matches_brute_force():
    rng = np.random.default_rng(3)
    xyz = rng.uniform(-3.0, 3.0, (3000, 3)).round(3)   # negative and positive coordinates
    for s in (0.5, 1.0, 0.37):
        kept = core.voxel_filter(xyz, s)
        assert kept.tolist() == _brute(xyz, s)
        vox = np.floor(xyz[kept] / s + 1e-9).astype(int)
        assert len(np.unique(vox, axis=0)) == len(kept)                  # one per voxel
        every = np.floor(xyz / s + 1e-9).astype(int)
        assert len(np.unique(every, axis=0)) == len(kept)                # every voxel


def test_ties_keep_lowest_index():
    # two points of a voxel are always equidistant from their midpoint
    pts = np.array([[0.75, 0.75, 0.75], [0.25, 0.25, 0.25],     # tie -> index 0
                    [1.2, 0.1, 0.1], [1.4, 0.1, 0.1], [1.6, 0.1, 0.1], [1.8, 0.1, 0.1]])
    # second voxel: centroid 1.5, points 1.4 and 1.6 tie -> index 3
    assert core.voxel_filter(pts, 1.0).tolist() == [0, 3]
    # duplicates: the first copy
    dup = np.array([[5.5, 5.5, 5.5]] * 4)
    assert core.voxel_filter(dup, 1.0).tolist() == [0]
    # float rounding does not break the tie: UTM-sized coordinates
    utm = np.array([[500000.31, 5400000.17, 250.03], [500000.69, 5400000.83, 250.97]])
    assert core.voxel_filter(utm - [500000, 5400000, 250], 1.0,
                             origin=[500000, 5400000, 250]).tolist() == [0]


def test_negative_coordinates_and_alignment_in_crs():
    s = 0.1
    # -0.05 lies in voxel -1 ([-0.1, 0)), 0.05 in voxel 0: never together
    pts = np.array([[-0.05, 0.02, 0.02], [0.05, 0.02, 0.02], [-0.15, 0.02, 0.02]])
    assert core.voxel_filter(pts, s).tolist() == [0, 1, 2]
    # coordinates that are decimal multiples of the size start a new voxel (0.3 / 0.1)
    edge = np.array([[0.3, 0.0, 0.0], [0.35, 0.0, 0.0], [0.29, 0.0, 0.0]])
    assert core.classify.voxel_indices(edge, s)[:, 0].tolist() == [3, 3, 2]
    # local coordinates plus origin voxelise like the global ones
    rng = np.random.default_rng(1)
    glob = np.column_stack([rng.uniform(500000.0, 500010.0, 2000),
                            rng.uniform(5399995.0, 5400005.0, 2000),
                            rng.uniform(-5.0, 5.0, 2000)]).round(3)
    origin = np.array([500003.0, 5399999.0, -7.0])      # whole metres, as PointCloud.origin
    a = core.voxel_filter(glob - origin, 0.7, origin=origin)
    assert a.tolist() == _brute(glob - origin, 0.7, origin)
    assert a.tolist() == core.voxel_filter(glob, 0.7).tolist()
    assert not np.array_equal(a, core.voxel_filter(glob - origin, 0.7))    # alignment matters


def test_voxel_size_must_be_positive():
    pts = np.zeros((4, 3))
    for bad in (0, -0.1, float("nan"), "x"):
        with pytest.raises(core.InputError, match="positive|not a number"):
            core.voxel_filter(pts, bad)
    with pytest.raises(core.InputError, match="not finite"):
        core.voxel_filter(np.array([[0.0, np.nan, 0.0]]), 0.1)
    assert core.voxel_filter(np.zeros((0, 3)), 0.1).size == 0


def _las_file(tmp_path, n=6000, version="1.4", fmt=7, name="in.laz", seed=0):
    rng = np.random.default_rng(seed)
    xyz = np.column_stack([rng.uniform(-20, 20, n) + 500000, rng.uniform(-20, 20, n) + 5400000,
                           rng.uniform(-2, 8, n)])
    las = lasfactory.make_las(xyz, version, fmt, seed=seed, evlr=False)
    if version == "1.4":
        import laspy
        from laspy.vlrs.vlrlist import VLRList

        evlrs = VLRList()
        evlrs.append(laspy.VLR(user_id="GroveTest", record_id=777, description="evlr",
                               record_data=b"extended record" * 10))
        las.evlrs = evlrs
    return lasfactory.write(las, tmp_path / name)


def _scene_file(tmp_path, point_format=3):
    scene = synthetic.make_plantation(synthetic.PlantationScene(size_x=30, size_y=30, density=8), seed=4)
    return synthetic.write_scene_las(scene, str(tmp_path / f"scene{point_format}.laz"),
                                point_format=point_format, with_instance=True)


@pytest.mark.parametrize("version,fmt", [("1.2", 3), ("1.4", 6), ("1.4", 7)])
def test_streaming_equals_in_memory_with_every_attribute(tmp_path, version, fmt):
    import laspy

    if fmt == 3:   # LAS 1.2 with GeoTIFF keys, RGB and extra bytes
        src = _scene_file(tmp_path, 3)
    else:
        src = _las_file(tmp_path, version=version, fmt=fmt)
    before = open(src, "rb").read()
    cloud = core.read_cloud(src)
    kept = core.voxel_filter(cloud.xyz(), 0.5, origin=cloud.origin)
    for budget, chunk in ((core.classify.voxel.DEFAULT_VOXEL_BUDGET, 1000), (96 * 1500, 700)):
        out = str(tmp_path / f"out_{budget}.laz")
        res = core.classify.voxel_filter_file(src, out, 0.5, chunk_size=chunk, memory_budget=budget)
        assert res.n_kept == len(kept) and res.n_input == cloud.n
        if budget < 10 ** 6:
            assert res.n_stripes > 1                      # the bounded-memory path ran
        a, b = laspy.read(src), laspy.read(out)
        assert b.header.point_format.id == a.header.point_format.id
        assert b.header.version == a.header.version
        np.testing.assert_array_equal(b.header.scales, a.header.scales)
        np.testing.assert_array_equal(b.header.offsets, a.header.offsets)
        assert b.header.point_count == len(kept)
        for dim in a.point_format.dimension_names:
            np.testing.assert_array_equal(np.asarray(b[dim]), np.asarray(a[dim])[kept], err_msg=dim)
        assert [(v.user_id, v.record_id) for v in b.header.vlrs] == \
            [(v.user_id, v.record_id) for v in a.header.vlrs]
        if version == "1.4":
            assert [(v.user_id, v.record_id) for v in b.evlrs] == [("GroveTest", 777)]
        else:
            assert b.header.version.minor == 2
        assert core.io.crs_of_header(b.header) == core.io.crs_of_header(a.header)
        np.testing.assert_allclose(b.header.mins, np.asarray(b.xyz).min(axis=0), atol=1e-3)
    assert open(src, "rb").read() == before


def test_streaming_on_real_data(shared_data, tmp_path):
    import laspy

    src = os.path.join(shared_data, "misc", "autzen_trim.laz")
    cloud = core.read_cloud(src)
    assert cloud.units.horizontal == 0.3048          # feet: the file filter takes metres
    for s in (1.0, 3.0):
        kept = core.voxel_filter(cloud.xyz(), s / 0.3048, origin=cloud.origin)
        out = str(tmp_path / "autzen_vf.laz")
        res = core.classify.voxel_filter_file(src, out, s, chunk_size=25000)
        assert res.n_kept == len(kept)
        np.testing.assert_array_equal(laspy.read(out).points.array, cloud.las.points.array[kept])


def test_streaming_refuses_bad_input_and_leaves_no_output(tmp_path):
    src = _las_file(tmp_path, n=500)
    out = str(tmp_path / "out.laz")
    with pytest.raises(core.InputError, match="positive"):
        core.classify.voxel_filter_file(src, out, 0.0)
    with pytest.raises(core.InputError, match="input"):
        core.classify.voxel_filter_file(src, src, 0.1)
    calls = []

    def cancel():
        calls.append(1)
        return len(calls) > 3

    with pytest.raises(core.CancelledError):
        core.classify.voxel_filter_file(src, out, 0.1, chunk_size=100, is_cancelled=cancel)
    assert not os.path.exists(out)
    assert not [f for f in os.listdir(tmp_path) if f.startswith(".grove-")]


def test_algorithm(tmp_path, run_alg):
    import laspy

    src = _las_file(tmp_path, n=3000)
    out = str(tmp_path / "vf.laz")
    res = run_alg("grove:voxelfilter", {"INPUT": src, "VOXEL_SIZE": 1.0, "OUTPUT": out})
    cloud = core.read_cloud(src)
    kept = core.voxel_filter(cloud.xyz(), 1.0, origin=cloud.origin)
    assert res["KEPT_COUNT"] == len(kept)
    np.testing.assert_array_equal(laspy.read(out).points.array, cloud.las.points.array[kept])


def test_algorithm_bad_voxel_size(tmp_path, qgis_process, run_alg):
    from qgis.core import QgsProcessingException

    src = _las_file(tmp_path, n=200)
    out = tmp_path / "vf.laz"
    proc = qgis_process("run", "grove:voxelfilter", "--", f"INPUT={src}", "VOXEL_SIZE=0",
                        f"OUTPUT={out}")                          # headless: no traceback
    assert proc.returncode != 0
    assert "voxel size must be positive" in (proc.stdout + proc.stderr)
    assert "Traceback" not in proc.stdout + proc.stderr
    assert not out.exists()
    with pytest.raises(QgsProcessingException, match="voxel size must be positive"):
        run_alg("grove:voxelfilter", {"INPUT": src, "VOXEL_SIZE": -0.1, "OUTPUT": str(out)})
    assert not out.exists()


def test_qgis_process_default_size(tmp_path, qgis_process_json):
    src = _las_file(tmp_path, n=2000)
    out = tmp_path / "vf.las"
    proc, res = qgis_process_json("grove:voxelfilter", {"INPUT": src, "OUTPUT": out})
    assert proc.returncode == 0, proc.stdout + proc.stderr
    cloud = core.read_cloud(src)
    assert res["results"]["KEPT_COUNT"] == len(core.voxel_filter(cloud.xyz(), 0.1, origin=cloud.origin))
