"""Pouring tree detection with ray correction: core.detect_trees and grove:pouringtrees."""

import math
import os
from dataclasses import replace

import numpy as np
import pytest
from grove import core

CELL = 0.25
X0, Y0 = 500000.0, 5400000.0


def grid_of(h, w):
    return core.GridSpec(X0, Y0 + h * CELL, CELL, w, h)


def crowns_chm(trees, shape=(200, 200), noise=0.0, seed=0):
    """A CHM of paraboloid crowns ``(x, y, height, radius)`` in map metres from (X0, Y0)."""
    h, w = shape
    g = grid_of(h, w)
    xs, ys = g.centres()
    xx, yy = np.meshgrid(xs - X0, ys - Y0)
    chm = np.zeros(shape, np.float32)
    for x, y, top, r in trees:
        d = np.hypot(xx - x, yy - y)
        chm = np.maximum(chm, (top * np.clip(1 - (d / r) ** 2, 0, None)).astype(np.float32))
    if noise:
        chm += np.random.default_rng(seed).normal(0, noise, shape).astype(np.float32)
    return chm, g


TREES = [(12.0, 37.0, 10.0, 3.0), (22.0, 37.5, 12.0, 4.0), (37.0, 17.0, 8.0, 3.5), (15.0, 14.0, 15.0, 5.0)]


def test_sigma_mapping():
    assert core.trees.smoothing_sigma(20) == pytest.approx(20 / 6)
    assert core.trees.smoothing_sigma(1) == 0.0
    s = core.trees.smooth_chm(np.pad(np.ones((1, 1), np.float32), 30), 12)
    # the smoothed impulse is a Gaussian of sigma 2 px: its second moment is 2**2 per axis
    yy, xx = np.mgrid[-30:31, -30:31]
    var = float((s * xx ** 2).sum() / s.sum())
    assert var == pytest.approx(4.0, rel=0.02)


def test_smoothing_ignores_nodata():
    chm = np.full((40, 40), 10.0, np.float32)
    chm[:, :20] = np.nan
    s = core.trees.smooth_chm(chm, 12)
    assert np.all(np.isnan(s[:, :20]))
    np.testing.assert_allclose(s[:, 20:], 10.0, rtol=1e-5)  # not pulled down by nodata


def test_known_crowns():
    chm, g = crowns_chm(TREES)
    det = core.detect_trees(chm, g, core.PouringParams())
    assert len(det) == 4
    m = core.match_trees([[X0 + x, Y0 + y] for x, y, _, _ in TREES], np.column_stack([det.x, det.y]),
                         0.5, [t[2] for t in TREES], det.height)
    assert m.detected == 4
    assert m.mean_dpos < 0.15
    # height: the top of the unsmoothed CHM within the crown
    assert np.max(np.abs(m.dh)) < 0.05  # the cell nearest the apex
    # crown diameter: where the paraboloid falls below MIN_HEIGHT (3.5 m)
    for (x, y, top, r), (ri, di) in zip(TREES, m.pairs):
        expect = 2 * r * math.sqrt(1 - 3.5 / top)
        assert det.crown_diameter[di] == pytest.approx(expect, rel=0.12), (x, y)
    assert det.tree_id.tolist() == [1, 2, 3, 4]
    assert np.all(np.diff(det.y) <= 1e-9)  # north to south
    # segments carry the tree ids and lie inside their crowns
    for i in det.tree_id:
        cells = np.argwhere(det.segments == i)
        assert len(cells) > 0
        assert np.max(chm[det.segments == i]) == pytest.approx(det.height[i - 1], abs=1e-5)


def test_flat_top_and_plateau_are_one_tree():
    chm, g = crowns_chm([(25.0, 25.0, 12.0, 6.0)], shape=(200, 200))
    chm = np.minimum(chm, 9.0)  # a flat top 3.5 m across
    det = core.detect_trees(chm, g, core.PouringParams(smoothing_window=0))
    assert len(det) == 1
    assert det.x[0] - X0 == pytest.approx(25.0, abs=0.15)
    assert det.y[0] - Y0 == pytest.approx(25.0, abs=0.15)
    # float noise of 1e-6 on the plateau does not split it either
    noisy = chm + np.random.default_rng(1).normal(0, 1e-6, chm.shape).astype(np.float32)
    assert len(core.detect_trees(noisy, g, core.PouringParams())) == 1


def test_small_bumps_do_not_split_a_crown():
    g = grid_of(200, 200)
    xs, ys = g.centres()
    xx, yy = np.meshgrid(xs - X0, ys - Y0)
    d = np.hypot(xx - 25, yy - 25)
    dome = 12 * np.clip(1 - (d / 5.0) ** 4, 0, None)  # a broad, flat-topped crown
    chm = (dome + np.random.default_rng(0).normal(0, 0.04, dome.shape)).astype(np.float32)
    assert len(core.detect_trees(chm, g, core.PouringParams())) == 1
    # without smoothing (a window under one cell: none; 0 is automatic), window and prominence,
    # noise makes many "tops"
    raw = core.PouringParams(smoothing_window=0.01, top_window=0, top_radius=0, min_prominence=0)
    assert len(core.detect_trees(chm, g, raw)) > 5


def test_merge_distance_joins_palm_like_maxima():
    # a ring of frond arches (a palm seen from above): 6 maxima 2 m from the centre
    h, w = 160, 160
    g = grid_of(h, w)
    xs, ys = g.centres()
    xx, yy = np.meshgrid(xs - X0, ys - Y0)
    rho = np.hypot(xx - 20, yy - 20)
    phi = np.arctan2(yy - 20, xx - 20)
    chm = (np.clip(10 + 2.0 * np.exp(-((rho - 2.0) / 0.8) ** 2) * (1 + 0.6 * np.cos(6 * phi))
                   - 0.8 * np.clip(rho - 3, 0, None) ** 2, 0, None)).astype(np.float32)
    generic = core.detect_trees(chm, g, core.PouringParams())
    palm = core.detect_trees(chm, g, core.PALM_PARAMS)
    assert len(generic) > 1
    assert len(palm) == 1
    # its position is the ring's centre, not one of the arches
    assert math.hypot(palm.x[0] - X0 - 20, palm.y[0] - Y0 - 20) < 0.3


def test_two_close_trees_with_a_deep_saddle_stay_apart():
    # two narrow conifers 3.6 m apart (closer than the palm merge distance of 4 m)
    chm, g = crowns_chm([(20.0, 20.0, 15.0, 1.9), (23.6, 20.0, 14.0, 1.9)], shape=(160, 160))
    det = core.detect_trees(chm, g, core.PALM_PARAMS)
    assert len(det) == 2


def test_ray_correction_cuts_a_leak():
    # a round crown (radius 4 m) with a narrow ridge 5 m long leaking out to the east
    h, w = 200, 200
    g = grid_of(h, w)
    xs, ys = g.centres()
    xx, yy = np.meshgrid(xs - X0, ys - Y0)
    d = np.hypot(xx - 20, yy - 25)
    crown = 12 * np.clip(1 - (d / 4.0) ** 2, 0, None)
    ridge = np.where((np.abs(yy - 25) < 0.8) & (xx > 20) & (xx < 32), 6.0 - 0.2 * (xx - 20), 0)
    chm = np.maximum(crown, ridge).astype(np.float32)
    true_area = math.pi * (4.0 * math.sqrt(1 - 3.5 / 12)) ** 2
    # the defaults cut the crown at its radius too; the ridge (4-6 m high, 1.6 m wide) holds a blob
    # marker of its own 6.6 m from the top and becomes a small tree (a marker without a top)
    det = core.detect_trees(chm, g, core.PouringParams())
    assert len(det) == 2 and det.n_orphans == 1
    main = int(np.argmax(det.height))
    assert det.radii[main].max() < 4.0 and abs(det.crown_area[main] - true_area) < 0.1 * true_area
    assert 24.0 < det.x[1 - main] - X0 < 32.0 and abs(det.y[1 - main] - Y0 - 25.0) < 1.0
    assert det.crown_area[1 - main] < 3.0
    # the correction itself, on the one crown without markers
    plain = core.PouringParams(marker_scale=0.0, orphan_distance=0.0)
    on = core.detect_trees(chm, g, plain)
    off = core.detect_trees(chm, g, replace(plain, ray_correction=False))
    assert len(on) == len(off) == 1
    assert off.radii[0].max() > 6.0            # the ray along the ridge leaks
    assert on.radii[0].max() < 4.0             # corrected to the crown's radius
    assert on.corrected[0].sum() >= 1
    assert abs(on.crown_area[0] - true_area) < abs(off.crown_area[0] - true_area)
    assert on.crown_area[0] == pytest.approx(true_area, rel=0.1)
    # the segment raster is clipped to the corrected crown: the ridge is not in it
    assert on.segments[(np.abs(yy - 25) < 0.3) & (xx > 26)].max() == 0
    assert off.segments[(np.abs(yy - 25) < 0.3) & (xx > 26)].max() == 1
    assert on.segments[(np.abs(yy - 25) < 0.3) & (xx > 26) & (xx < 27)].max() == 0


def test_saddle_cut_along_a_ray():
    # a crown merged with a lower bump (prominence below MIN_PROMINENCE would not
    # separate it); the ray over the bump is cut at the saddle
    chm, g = crowns_chm([(20.0, 25.0, 12.0, 3.5), (24.0, 25.0, 10.0, 2.0)], shape=(200, 200))
    # force the bump into the big crown (with blob markers it would stay a tree of its own)
    p = core.PouringParams(min_prominence=5.0, marker_scale=0.0, orphan_distance=0.0)
    det = core.detect_trees(chm, g, p)
    assert len(det) == 1
    east = det.radii[0, 0]
    # cut at the saddle (about 2.6 m east) instead of the bump's far edge (5.6 m)
    assert east < 3.0
    assert det.corrected[0, 0]
    west = det.radii[0, 16]
    assert west == pytest.approx(3.5 * math.sqrt(1 - 3.5 / 12), abs=0.4)


def test_correct_rays_unit():
    r = np.full((2, 16), 3.0)
    r[0, 5] = 7.0              # a spike
    r[1, :] = 3.0 + 0.1 * np.sin(np.arange(16))  # smooth: untouched
    out, changed = core.trees.correct_rays(r)
    assert out[0, 5] == pytest.approx(3.0)
    assert changed[0].tolist() == [i == 5 for i in range(16)]
    assert not changed[1].any()
    np.testing.assert_allclose(out[1], r[1])


def test_no_tree_above_min_height_gives_empty_result():
    chm, g = crowns_chm([(20.0, 20.0, 3.0, 3.0)], shape=(160, 160))
    det = core.detect_trees(chm, g, core.PouringParams())
    assert len(det) == 0
    assert det.segments.max() == 0


def test_all_nodata_is_refused():
    with pytest.raises(core.InputError, match="no valid cell"):
        core.detect_trees(np.full((10, 10), np.nan, np.float32), grid_of(10, 10))


def test_bad_parameters():
    with pytest.raises(core.InputError, match="N_RAYS"):
        core.detect_trees(np.ones((10, 10), np.float32), grid_of(10, 10), core.PouringParams(n_rays=2))


def test_cancel_stops_promptly():
    chm, g = crowns_chm(TREES)
    calls = []

    def cancel():
        calls.append(1)
        return len(calls) > 3

    with pytest.raises(core.CancelledError):
        core.detect_trees(chm, g, core.PouringParams(), is_cancelled=cancel)


# ---------------------------------------------------------------------------
# grove:pouringtrees
# ---------------------------------------------------------------------------

def write_chm(path, chm, g, crs="EPSG:32632"):
    return core.io.write_height_raster(str(path), chm, g, crs)


def _features(path):
    from qgis.core import QgsVectorLayer

    layer = QgsVectorLayer(str(path), "x", "ogr")
    assert layer.isValid()
    return layer, list(layer.getFeatures())


def test_algorithm_outputs(tmp_path, run_alg):
    from osgeo import gdal

    chm, g = crowns_chm(TREES)
    src = write_chm(tmp_path / "chm.tif", chm, g)
    res = run_alg("grove:pouringtrees", {
        "INPUT": src, "OUTPUT_TREES": str(tmp_path / "trees.gpkg"),
        "OUTPUT_CROWNS": str(tmp_path / "crowns.gpkg"), "OUTPUT_SEGMENTS": str(tmp_path / "seg.tif")})
    assert res["TREE_COUNT"] == 4
    assert res["SMOOTHING_USED"] == 2.75        # the fixed generic default (m)
    layer, trees = _features(res["OUTPUT_TREES"])
    assert [f.name() for f in layer.fields()][1:] == ["tree_id", "height", "crown_area",
                                                      "crown_diameter", "rays_corrected"]
    assert layer.crs().authid() == "EPSG:32632"
    heights = sorted(round(f["height"], 2) for f in trees)
    assert heights == pytest.approx([8.0, 10.0, 12.0, 15.0], abs=0.05)
    clayer, crowns = _features(res["OUTPUT_CROWNS"])
    assert sorted(f["tree_id"] for f in crowns) == [1, 2, 3, 4]
    for t in trees:  # each top lies in its own crown; areas agree
        crown = [c for c in crowns if c["tree_id"] == t["tree_id"]][0]
        assert crown.geometry().contains(t.geometry())
        assert crown.geometry().area() == pytest.approx(t["crown_area"], rel=1e-6)
    seg = gdal.Open(res["OUTPUT_SEGMENTS"]).ReadAsArray()
    assert set(np.unique(seg)) == {0, 1, 2, 3, 4}


def test_a_scaled_integer_chm_with_a_mask_band_reads_as_heights(tmp_path, run_alg):
    """A CHM stored as centimetres in Int16 (scale 0.01, offset -5 m) with a GDAL
    mask band, not a nodata value: the same trees and heights as the float CHM."""
    from osgeo import gdal

    chm, g = crowns_chm(TREES)
    path = str(tmp_path / "chm_cm.tif")
    ds = gdal.GetDriverByName("GTiff").Create(path, g.width, g.height, 1, gdal.GDT_Int16)
    ds.SetGeoTransform(g.geotransform)
    ds.SetProjection(core.io.crs_to_wkt("EPSG:32632"))
    b = ds.GetRasterBand(1)
    raw = np.round((chm + 5.0) / 0.01).astype(np.int16)
    raw[:20, :20] = -32000                              # masked, not a nodata value
    b.WriteArray(raw)
    b.SetScale(0.01)
    b.SetOffset(-5.0)
    b.CreateMaskBand(gdal.GMF_PER_DATASET)
    mask = np.full(raw.shape, 255, np.uint8)
    mask[:20, :20] = 0
    b.GetMaskBand().WriteArray(mask)
    ds = None
    values, _gt, _wkt = core.io.read_raster(path)
    assert np.isnan(values[:20, :20]).all() and np.isfinite(values[20:]).all()
    assert np.allclose(values[20:], chm[20:], atol=0.006)
    res = run_alg("grove:pouringtrees", {"INPUT": path, "OUTPUT_TREES": str(tmp_path / "t.gpkg")})
    assert res["TREE_COUNT"] == 4
    _layer, trees = _features(res["OUTPUT_TREES"])
    heights = sorted(round(f["height"], 2) for f in trees)
    assert heights == pytest.approx([8.0, 10.0, 12.0, 15.0], abs=0.05)


def test_a_raster_without_georeferencing_is_refused_by_name(tmp_path, run_alg):
    from osgeo import gdal
    from qgis.core import QgsProcessingException

    path = str(tmp_path / "plain.tif")
    ds = gdal.GetDriverByName("GTiff").Create(path, 40, 40, 1, gdal.GDT_Float32)
    ds.GetRasterBand(1).WriteArray(np.full((40, 40), 5.0, np.float32))
    ds = None
    with pytest.raises(QgsProcessingException, match="no georeferencing"):
        run_alg("grove:pouringtrees", {"INPUT": path, "OUTPUT_TREES": str(tmp_path / "t.gpkg")})
    assert not os.path.exists(tmp_path / "t.gpkg")


def _palm_grid(n=6, spacing=8.0, seed=3):
    """Touching palm-like crowns (a ring of arches round a central pit) on a square grid."""
    rng = np.random.default_rng(seed)
    size = n * spacing
    shape = (int(size / CELL), int(size / CELL))
    g = grid_of(*shape)
    xs, ys = g.centres()
    xx, yy = np.meshgrid(xs - X0, ys - Y0)
    centres = [((i + 0.5) * spacing + rng.normal(0, 0.3), (j + 0.5) * spacing + rng.normal(0, 0.3),
                rng.uniform(9.0, 11.0)) for i in range(n) for j in range(n)]
    chm = np.zeros(shape, np.float32)
    for x, y, top in centres:
        d = np.hypot(xx - x, yy - y)
        fronds = 0.85 + 0.15 * np.cos(20 * np.arctan2(yy - y, xx - x) + rng.uniform(0, 6.3))
        crown = top - 1.2 + 1.2 * fronds * np.exp(-((d - 1.8) / 1.0) ** 2) \
            - 0.12 * np.maximum(d - 1.8, 0) ** 2
        chm = np.maximum(chm, np.where(d < 0.55 * spacing, crown, 0).astype(np.float32))
    chm += rng.normal(0, 0.03, shape).astype(np.float32)
    return chm, g, np.array([(X0 + x, Y0 + y) for x, y, _ in centres])


def test_blob_markers_one_per_crown():
    chm, g, ref = _palm_grid()
    scale = core.trees.pouring.estimate_crown_scale(chm, g, 3.5, blob_scale=0.28)
    assert 6.5 < scale.spacing < 9.0
    r, c = core.trees.pouring.blob_markers(chm, g, 0.28 * scale.spacing, 3.5)
    xy = np.column_stack([g.xmin + (c + 0.5) * g.cell, g.ymax - (r + 0.5) * g.cell])
    assert len(xy) == len(ref)                                  # one blob per crown
    inner = np.all((ref - [X0, Y0] > 6.0) & (ref - [X0, Y0] < 42.0), axis=1)
    m = core.match_trees(ref[inner], xy, 1.0)                   # at its centre (off the edges)
    assert m.detected == inner.sum()


def test_two_blobs_are_never_merged_by_prominence():
    """A young palm on the skirt of a taller one: its top rises less than MIN_PROMINENCE (0.03 m)
    above the saddle, so the prominence merge joins it, unless both hold a blob marker."""
    from scipy import ndimage

    cell = 0.25
    yy, xx = np.mgrid[0:120, 0:120] * cell
    tall = 16.0 - 1.3 * np.hypot(xx - 12.0, yy - 15.0)                # a 16 m crown sloping away
    young = 9.56 - 2.0 * np.hypot(xx - 17.15, yy - 15.0) ** 2         # 5.15 m from it
    s = np.maximum(np.maximum(tall, young), 0.0).astype(np.float32)
    peaks = (s == ndimage.maximum_filter(s, 3)) & (s > 3.5)
    (r0, r1), (c0, c1) = np.nonzero(peaks)
    assert (r0, c0, r1, c1) == (60, 48, 60, 69) and 9.53 < s[r1, c1] < 9.55
    pour = core.trees.pouring.pour
    seg, _rc, top, merged = pour(s, 3.5, 0.03, 0, 2.0, 0.0)
    assert len(top) == 1 and merged == 1                            # joined by prominence
    seg, _rc, top, merged = pour(s, 3.5, 0.03, 0, 2.0, 0.0, markers=(np.array([r0, r1]), np.array([c0, c1])))
    assert merged == 0 and np.allclose(top, [16.0, s[r1, c1]])
    assert seg[r0, c0] != seg[r1, c1] > 0
    # one marker only: merged as before
    seg, _rc, top, merged = pour(s, 3.5, 0.03, 0, 2.0, 0.0, markers=(np.array([r0]), np.array([c0])))
    assert len(top) == 1 and merged == 1


def test_a_marker_without_a_smoothed_top_becomes_a_tree():
    """A 12 m palm 5.5 m from a 16 m one, on its flank: the smoothed surface has no maximum of its
    own there (one tree without the rule), but the blob marker sees it (ORPHAN_DISTANCE)."""
    P = core.trees.pouring
    cell = 0.25
    yy, xx = (np.mgrid[0:120, 0:160] + 0.5) * cell
    tall = 16.0 - 0.9 * np.hypot(xx - 12.0, yy - 15.0)
    young = 12.0 - 0.3 * np.hypot(xx - 17.5, yy - 15.0) ** 2
    chm = np.maximum(np.maximum(tall, young), 0.0).astype(np.float32)
    g = core.GridSpec(0.0, 30.0, cell, 160, 120)
    scale = P.CrownScale(spacing=7.0, probe_sigma=1.26, n_maxima=0, canopy_area=np.nan,
                         intercept=7.0, slope=0.0)
    params = replace(core.PALM_PARAMS, crown_scale=scale)
    assert params.orphan_distance == 0.6 and params.orphan_drop == 1.0
    off = P.detect_trees(chm, g, replace(params, orphan_distance=0.0))
    assert len(off) == 1 and off.n_markers == 2 and off.n_orphans == 0
    det = P.detect_trees(chm, g, params)
    assert len(det) == 2 and det.n_orphans == 1
    young_tree = int(np.argmax(det.x))
    # the marker's position: the blob sits 1.4 m downhill of the young palm's peak (17.5, 15)
    assert np.hypot(det.x[young_tree] - 17.5, det.y[young_tree] - 15.0) < 1.5
    assert abs(det.height[young_tree] - 12.0) < 0.05         # its own top, not the tall palm's
    assert abs(det.height[1 - young_tree] - 15.84) < 0.01 and det.x[1 - young_tree] == off.x[0]
    # the generic defaults have the same rule (chosen on the real tuning plots, docs/accuracy.md):
    # the young tree too, at its marker, and without markers it is lost
    generic = P.detect_trees(chm, g, core.PouringParams())
    assert len(generic) == 2 and generic.n_orphans == 1
    young_tree = int(np.argmax(generic.x))
    assert np.hypot(generic.x[young_tree] - 17.5, generic.y[young_tree] - 15.0) < 1.5
    assert abs(generic.height[young_tree] - 12.0) < 0.1
    assert len(P.detect_trees(chm, g, core.PouringParams(marker_scale=0.0, orphan_distance=0.0))) == 1


def test_orphan_markers_need_a_drop_and_share_the_segment_by_distance():
    P = core.trees.pouring
    seg = np.ones((10, 20), np.int32)
    top_rc = np.array([[5.5, 2.5]])
    top_value = np.array([10.0])
    s = np.full((10, 20), 9.0, np.float32)
    markers = (np.array([5]), np.array([15]))               # 13 px from the top
    s[5, 15] = 9.5                                           # 0.5 m below the top: part of it
    assert not P._orphan_tops(seg, s, top_rc, top_value, markers, 6.0, 1.0)[3].any()
    s[5, 15] = 8.5                                           # 1.5 m below: a tree of its own
    seg2, rc2, tv2, orphan = P._orphan_tops(seg, s, top_rc, top_value, markers, 6.0, 1.0)
    assert orphan.tolist() == [False, True] and tv2.tolist() == [10.0, 8.5]
    assert rc2[1].tolist() == [5.5, 15.5]
    # every cell goes to the nearer top: columns 0-8 to the first (2.5), 9-19 to the marker (15.5)
    assert (seg2[:, :9] == 1).all() and (seg2[:, 9:] == 2).all() and (seg == 1).all()
    # too near the top (within 6 px), though low enough: no orphan
    s[5, 7] = 8.0
    assert not P._orphan_tops(seg, s, top_rc, top_value, (np.array([5]), np.array([7])), 6.0, 1.0)[3].any()
    # two candidates within 6 px of each other: the higher one only; a third far off: a top too,
    # and the segment is shared three ways; a marker outside every segment is ignored
    seg[0, 0] = 0
    s[5, 11] = 8.75
    wide = np.ones((10, 30), np.int32)
    wide[:, :20] = seg
    sw = np.full((10, 30), 9.0, np.float32)
    sw[:, :20] = s
    sw[5, 27] = 8.0
    markers = (np.array([5, 5, 5, 0]), np.array([15, 11, 27, 0]))
    seg3, rc3, tv3, orphan = P._orphan_tops(np.where(wide > 0, 1, 0).astype(np.int32), sw, top_rc,
                                            top_value, markers, 6.0, 1.0)
    assert orphan.tolist() == [False, True, True] and tv3.tolist() == [10.0, 8.75, 8.0]
    assert rc3[1:].tolist() == [[5.5, 11.5], [5.5, 27.5]]
    assert (seg3[1:, :7] == 1).all() and (seg3[:, 7:19] == 2).all() and (seg3[:, 20:] == 3).all()
    assert seg3[0, 0] == 0


def test_tops_closer_than_the_floor_are_one_tree():
    """MIN_TOP_DISTANCE: a top within the floor of a higher one joins it (chains join the highest);
    the floor is taken at the lower top's height."""
    P = core.trees.pouring
    seg = np.zeros((4, 40), np.int32)
    for k, c0 in enumerate((0, 8, 12, 30)):
        seg[:, c0:c0 + 4] = k + 1
    top_rc = np.array([[2.0, 2.0], [2.0, 10.0], [2.0, 14.0], [2.0, 32.0]])
    top_value = np.array([9.0, 12.0, 10.0, 11.0])
    # 8 px apart (tops 1 and 2), 4 px (2 and 3), 18 px (3 and 4); floor 5 px, 9 px below 9.5 m
    floor = lambda h: np.where(np.asarray(h) < 9.5, 9.0, 5.0)  # noqa: E731
    seg2, rc2, tv2, joined = P._merge_close_tops(seg, top_rc, top_value, floor)
    assert joined == 2 and tv2.tolist() == [12.0, 11.0] and rc2.tolist() == [[2.0, 10.0], [2.0, 32.0]]
    assert (seg2[:, :4] == 1).all() and (seg2[:, 8:16] == 1).all() and (seg2[:, 30:34] == 2).all()
    assert (seg2[:, 4:8] == 0).all() and (seg2[:, 16:30] == 0).all()
    # a floor of 3 px joins nothing
    assert P._merge_close_tops(seg, top_rc, top_value, lambda h: 3.0 + 0 * np.asarray(h))[3] == 0


def test_palm_params_find_pitted_touching_crowns():
    chm, g, ref = _palm_grid()
    det = core.detect_trees(chm, g, core.PALM_PARAMS)
    m = core.match_trees(ref, np.column_stack([det.x, det.y]), 2.0)
    assert m.mapping_accuracy == 1.0 and m.mean_dpos < 0.3
    assert det.n_markers == len(ref)
    chosen = det.crown_scale.smoothing_scale       # one of the palm defaults' choices
    assert chosen in core.PALM_PARAMS.smoothing_choices
    assert det.smoothing_window_used == pytest.approx(6 * chosen * det.crown_scale.spacing)


def _young_palms():
    """A CHM of young palms (stems 2.5-4 m, stars of fronds 9-11 m across on a 9.03 m square
    grid, 60 points/m²) from the independent generator (tests/data/README.md)."""
    d = np.load(os.path.join(os.path.dirname(__file__), "data", "young_palms", "young_palms_60.npz"))
    x0, y0, cell, w, h = d["grid"]
    chm = np.where(d["chm_cm"] >= 0, d["chm_cm"] / 100.0, np.nan).astype(np.float32)
    g = core.GridSpec(float(x0), float(y0), float(cell), int(w), int(h))
    sx, sy, size = d["scene"]
    inner = lambda xy: ((xy[:, 0] >= sx + 5) & (xy[:, 0] <= sx + size - 5)  # noqa: E731
                        & (xy[:, 1] >= sy + 5) & (xy[:, 1] <= sy + size - 5))
    return chm, g, d["tops"], inner


def test_young_palms_are_found_on_their_planting_grid_not_on_their_fronds():
    """Each young palm is a star of fronds over a low centre: the first spacing is that of
    the fronds (2.7 m), and the grid search around it (1.4-5.5 m) misses the 9 m grid, so
    before the wider search every palm was split into 3-7 trees (MA 0.14). The grid found
    from twice the first spacing holds one blob per position (0.74) and is used."""
    chm, g, tops, inner = _young_palms()
    det = core.detect_trees(chm, g, core.PALM_PARAMS)
    sc = det.crown_scale
    assert sc.first_spacing < 3.5 and sc.lattice_spacing == pytest.approx(9.03, rel=0.02)
    assert sc.spacing == pytest.approx(sc.lattice_spacing)
    assert sc.slope == 0.0 and sc.intercept == sc.spacing     # the grid sets s at every height
    xy = np.column_stack([det.x, det.y])
    m = core.match_trees(tops[inner(tops)], xy[inner(xy)], 2.0)
    assert m.mapping_accuracy >= 0.95 and m.mean_dpos < 0.5     # measured 1.000 (40 of 40), 0.23 m
    # without the wider search (the planting grid turned off altogether), the fronds are trees
    from grove.core.trees.pouring import estimate_crown_scale

    plain = estimate_crown_scale(chm, g, 3.5, core.PALM_PARAMS.scale_kappa,
                                 blob_scale=core.PALM_PARAMS.marker_scale, lattice=False)
    det0 = core.detect_trees(chm, g, replace(core.PALM_PARAMS, crown_scale=plain))
    xy0 = np.column_stack([det0.x, det0.y])
    assert core.match_trees(tops[inner(tops)], xy0[inner(xy0)], 2.0).mapping_accuracy < 0.3


def test_young_palms_beside_bare_ground_keep_their_grid():
    """The grid's positions are counted where there is canopy: the same plantation beside a
    bare field as large as itself (heights 0 m, a fallow block) keeps its 9 m grid."""
    chm, g, tops, inner = _young_palms()
    wide = np.concatenate([chm, np.zeros_like(chm)], axis=1)
    g2 = core.GridSpec(g.xmin, g.ymax, g.cell, 2 * g.width, g.height)
    det = core.detect_trees(wide, g2, core.PALM_PARAMS)
    assert det.crown_scale.spacing == pytest.approx(9.03, rel=0.02)
    xy = np.column_stack([det.x, det.y])
    assert core.match_trees(tops[inner(tops)], xy[inner(xy)], 2.0).mapping_accuracy >= 0.95


def test_a_grid_within_two_and_a_half_spacings_is_not_taken_from_the_wider_search():
    """The wider search takes a grid only when its shortest step is longer than 2.5 s: a
    grid's second shell lies at about 2 s, and the blobs at that scale, merging two palms
    each, would confirm it. The young palms' 9.03 m grid (confirmed by 0.74 blobs per
    position) is taken above a spacing of 3.4 m (steps 2.66 s) and refused above 3.8 m (2.38 s)."""
    from grove.core.progress import as_monitor
    from grove.core.trees import pouring as P

    chm, g, _tops, _inner = _young_palms()
    f = int(round(P._SCALE_CELL / g.cell))
    tiles = P._scale_tiles(P._block_mean(chm, f))
    cc = g.cell * f
    blob = core.PALM_PARAMS.marker_scale
    taken = P._wider_lattice(tiles, cc, 3.4, 3.5, blob, None, as_monitor(None, None))
    assert taken == pytest.approx(9.03, rel=0.02)
    assert P._wider_lattice(tiles, cc, 3.8, 3.5, blob, None, as_monitor(None, None)) is None


def _with_young_palm(top, slope):
    """The touching palm grid with palm 14 replaced by a cone ``top - slope * d`` (m)."""
    chm, g, ref = _palm_grid()
    xs, ys = g.centres()
    xx, yy = np.meshgrid(xs, ys)
    x, y = ref[14]
    d = np.hypot(xx - x, yy - y)
    chm = np.where(d < 3.8, np.maximum(0.2, top - slope * d), chm).astype(np.float32)
    return chm, g, ref, (x, y), np.unravel_index(np.argmin(d), d.shape)


def test_a_young_palm_whose_smoothed_peak_is_below_the_minimum_height_is_found():
    """A young palm among adults (a cone whose top is 4.3 m): the palm smoothing lowers its
    peak to 3.22 m, under the 3.5 m minimum height, so the first pour has no cell of it. The
    second pour from 3.0 m (LOW_TOP_DEPTH 0.5) adds it, as its unsmoothed top reaches 3.5 m,
    and leaves the other 35 palms where they were."""
    chm, g, ref, (x, y), centre = _with_young_palm(4.3, 0.9)
    det = core.detect_trees(chm, g, core.PALM_PARAMS)
    assert core.PALM_PARAMS.low_top_depth == 0.5
    assert 3.0 < det.smoothed[centre] < 3.5
    m = core.match_trees(ref, np.column_stack([det.x, det.y]), 2.0)
    assert m.mapping_accuracy == 1.0 and m.n_detected == 36
    young = int(np.argmin(np.hypot(det.x - x, det.y - y)))
    assert np.hypot(det.x[young] - x, det.y[young] - y) < 0.3
    assert det.height[young] == pytest.approx(4.3, abs=0.1)
    assert det.n_gaps == 0                       # found before the gap tops look
    off = core.detect_trees(chm, g, replace(core.PALM_PARAMS, low_top_depth=0.0, gap_distance=0.0))
    assert len(off.x) == 35 and np.hypot(off.x - x, off.y - y).min() > 2.0
    others = np.delete(np.column_stack([det.x, det.y]), young, axis=0)
    before = np.column_stack([off.x, off.y])
    assert np.array_equal(others[np.lexsort(others.T)], before[np.lexsort(before.T)])


def test_a_gap_in_the_canopy_gets_a_palm_of_its_own():
    """Without the low crowns the young palm (4.3 m) leaves a gap: canopy more than 0.7 crown
    spacings (8 m here) from every palm found.  The gap tops (GAP_DISTANCE 0.7) put a palm
    at its top, on the centre of the cone, with the cone's height; the 35 others stay where
    they were.  A cone of 4.0 m rises above the minimum height (3.5 m) on 1.06 m², under
    the smallest gap (0.02 s², 1.28 m²), so no palm is added there."""
    chm, g, ref, (x, y), centre = _with_young_palm(4.3, 0.9)
    no_low = replace(core.PALM_PARAMS, low_top_depth=0.0)
    assert core.PALM_PARAMS.gap_distance == 0.7
    det = core.detect_trees(chm, g, no_low)
    assert det.crown_scale.spacing == pytest.approx(8.0, abs=0.05)
    assert len(det) == 36 and det.n_gaps == 1 and det.n_orphans == 0
    young = int(np.argmin(np.hypot(det.x - x, det.y - y)))
    assert np.hypot(det.x[young] - x, det.y[young] - y) < 0.05
    assert det.height[young] == pytest.approx(4.3, abs=0.1)
    assert core.match_trees(ref, np.column_stack([det.x, det.y]), 2.0).mapping_accuracy == 1.0
    off = core.detect_trees(chm, g, replace(no_low, gap_distance=0.0))
    others = np.delete(np.column_stack([det.x, det.y]), young, axis=0)
    before = np.column_stack([off.x, off.y])
    assert np.array_equal(others[np.lexsort(others.T)], before[np.lexsort(before.T)])
    low, g, ref, (x, y), centre = _with_young_palm(4.0, 0.9)
    xx, yy = np.meshgrid(*g.centres())
    assert np.count_nonzero((np.hypot(xx - x, yy - y) < 3) & (low >= 3.5)) * g.cell ** 2 == 1.0625
    assert core.detect_trees(low, g, no_low).n_gaps == 0


def test_of_two_gap_tops_closer_than_half_a_spacing_the_higher_is_kept(monkeypatch):
    """Palm 14 replaced by two small cones 3 m apart (tops 4.6 and 4.5 m, two separate gaps):
    3 m is under 0.5 crown spacings (4 m), so only the higher cone gets a tree, at its top.
    With the separation at 0.1 spacings both do."""
    from grove.core.trees import pouring

    chm, g, ref = _palm_grid()
    xx, yy = np.meshgrid(*g.centres())
    x, y = ref[14]
    two = np.where(np.hypot(xx - x, yy - y) < 3.8, 0.2, chm).astype(np.float32)
    for dx, top in ((-1.5, 4.6), (1.5, 4.5)):
        d = np.hypot(xx - (x + dx), yy - y)
        two = np.where(d < 1.4, np.maximum(two, top - 0.9 * d), two).astype(np.float32)
    no_low = replace(core.PALM_PARAMS, low_top_depth=0.0)
    det = core.detect_trees(two, g, no_low)
    assert len(det) == 36 and det.n_gaps == 1
    j = int(np.flatnonzero(det.gap)[0])
    assert np.hypot(det.x[j] - (x - 1.5), det.y[j] - y) < 0.1 and det.height[j] == pytest.approx(4.6, abs=0.1)
    assert len(core.detect_trees(two, g, replace(no_low, gap_distance=0.0))) == 35
    monkeypatch.setattr(pouring, "_GAP_SEPARATION", 0.1)
    both = core.detect_trees(two, g, no_low)
    assert both.n_gaps == 2
    assert np.sort(both.x[both.gap] - x) == pytest.approx([-1.5, 1.5], abs=0.1)


def test_a_gap_top_needs_half_a_spacing_inside_the_raster_and_is_flagged():
    """The young palm's gap with the raster cut 3 m west of it (under 0.5 crown spacings, 4 m):
    no gap top, since its neighbours beyond the edge are unknown.  Cut 6 m west of it (clear of
    the pieces of the cut crowns west of it, which become trees at the edge 4.9 m away when the
    cut is at 5 m), the gap top is found.  The flag marks it, and dropping it (as the terrain check drops trees) takes
    the count with it."""
    from grove.core.trees.palms import _drop_trees

    chm, g, ref, (x, y), centre = _with_young_palm(4.3, 0.9)
    no_low = replace(core.PALM_PARAMS, low_top_depth=0.0)
    found = {}
    for margin in (3.0, 6.0):
        c0 = int(round((x - margin - g.xmin) / g.cell))
        cut = core.GridSpec(g.xmin + c0 * g.cell, g.ymax, g.cell, g.width - c0, g.height)
        det = core.detect_trees(chm[:, c0:], cut, no_low)
        assert det.crown_scale.n_maxima >= 12
        found[margin] = det
    assert found[3.0].n_gaps == 0 and not found[3.0].gap.any()
    det = found[6.0]
    assert det.n_gaps == 1 and det.gap.sum() == 1
    young = int(np.flatnonzero(det.gap)[0])
    assert np.hypot(det.x[young] - x, det.y[young] - y) < 0.05
    kept = _drop_trees(det, ~det.gap)
    assert len(kept) == len(det) - 1 and kept.n_gaps == 0 and not kept.gap.any()


def test_the_gap_tops_are_logged(tmp_path, run_alg, info_log):
    """grove:pouringtrees with GAP_DISTANCE 0.7 on the young-palm grid (low crowns off): the
    log says how many trees the gap tops added and at what distance."""
    from grove.algorithms._params import pouring_defaults

    chm, g, ref, (x, y), centre = _with_young_palm(4.3, 0.9)
    src = write_chm(tmp_path / "chm.tif", chm, g)
    params = {name: value for name, value in pouring_defaults(core.PALM_PARAMS).items()}
    params.update({"INPUT": src, "LOW_TOP_DEPTH": 0.0, "GAP_DISTANCE": 0.7,
                   "OUTPUT_TREES": str(tmp_path / "t.gpkg")})
    res = run_alg("grove:pouringtrees", params, feedback=info_log)
    det = core.detect_trees(chm, g, replace(core.PALM_PARAMS, low_top_depth=0.0, smoothing_choices=()))
    assert res["TREE_COUNT"] == len(det) == 36 and det.n_gaps == 1
    assert f"Gap tops: 1 added where the canopy lay more than 0.7 crown spacings " \
           f"({0.7 * det.crown_scale.spacing:.2f} m) from every tree" in "\n".join(info_log.lines)


def test_pouring_parameter_table_matches_the_defaults():
    from dataclasses import fields

    from grove.algorithms._params import POURING_NAMES, POURING_PARAMS, pouring_defaults

    assert len(set(POURING_NAMES)) == len(POURING_NAMES)
    names = {f.name for f in fields(core.PouringParams)}
    generic = pouring_defaults(core.PouringParams())
    for name, _label, default, _minimum, _advanced, field in POURING_PARAMS:
        assert field in names, field
        assert generic[name] == default, name     # grove:pouringtrees shows the generic defaults
    # every field in which the palm defaults differ from the generic ones can be set
    exposed = {row[5] for row in POURING_PARAMS} | {"smoothing_choices"}   # SMOOTHING_CHOICES, a list
    differ = {f.name for f in fields(core.PouringParams)
              if getattr(core.PALM_PARAMS, f.name) != getattr(core.PouringParams(), f.name)}
    assert differ <= exposed, differ - exposed


def test_a_window_of_old_pixels_is_warned_about(tmp_path, run_alg):
    """SMOOTHING_SIZE = 11 (11 px until 0.1.0) is 11 m now: it runs, and the log says why the
    trees merged and what the old value is in metres."""
    from qgis.core import QgsProcessingFeedback

    messages = []

    class FB(QgsProcessingFeedback):
        def pushWarning(self, msg):  # noqa: N802
            messages.append(msg)

    chm, g = crowns_chm(TREES)
    src = write_chm(tmp_path / "chm.tif", chm, g)
    res = run_alg("grove:pouringtrees", {"INPUT": src, "SMOOTHING_SIZE": 11,
                                         "OUTPUT_TREES": str(tmp_path / "t.gpkg")}, feedback=FB())
    assert res["SMOOTHING_USED"] == 11.0
    assert any("SMOOTHING_SIZE is 11 m" in m and "2.75 m" in m for m in messages), messages
    messages.clear()
    run_alg("grove:pouringtrees", {"INPUT": src, "OUTPUT_TREES": str(tmp_path / "t2.gpkg")},
            feedback=FB())
    assert not any("SMOOTHING_SIZE" in m for m in messages)


def test_algorithm_automatic_smoothing(tmp_path, run_alg):
    chm, g, ref = _palm_grid()
    src = write_chm(tmp_path / "palms.tif", chm, g)
    res = run_alg("grove:pouringtrees", {"INPUT": src, "SMOOTHING_SIZE": 0, "SMOOTHING_SCALE": 0.12,
                                         "TOP_WINDOW": 0.25, "SHAPE_MERGE": 1.4, "MARKER_SCALE": 0.28,
                                         "MIN_PROMINENCE": 0.03, "OUTPUT_TREES": str(tmp_path / "t.gpkg")})
    det = core.detect_trees(chm, g, core.PouringParams(
        smoothing_window=0, smoothing_scale=0.12, top_window=0.25, shape_merge=1.4, marker_scale=0.28,
        min_prominence=0.03))
    assert res["SMOOTHING_USED"] == pytest.approx(det.smoothing_window_used) and det.smoothing_window_used > 2.75
    assert res["TREE_COUNT"] == len(det) == len(ref)


def test_algorithm_empty_result_warns(tmp_path, run_alg):
    chm, g = crowns_chm([(20.0, 20.0, 3.0, 3.0)], shape=(160, 160))
    src = write_chm(tmp_path / "low.tif", chm, g)
    res = run_alg("grove:pouringtrees", {"INPUT": src, "OUTPUT_TREES": str(tmp_path / "t.gpkg")})
    assert res["TREE_COUNT"] == 0
    _, feats = _features(res["OUTPUT_TREES"])
    assert feats == []


def test_algorithm_refuses_degrees_and_all_nodata(tmp_path, run_alg):
    from qgis.core import QgsProcessingException

    chm, _ = crowns_chm(TREES, shape=(40, 40))
    geo = core.write_geotiff(str(tmp_path / "geo.tif"), [chm], core.GridSpec(7.0, 48.0, 1e-5, 40, 40),
                             "EPSG:4326", nodata=-9999.0)
    with pytest.raises(QgsProcessingException, match="geographic"):
        run_alg("grove:pouringtrees", {"INPUT": geo, "OUTPUT_TREES": str(tmp_path / "t.gpkg")})
    empty = write_chm(tmp_path / "empty.tif", np.full((30, 30), np.nan, np.float32), grid_of(30, 30))
    with pytest.raises(QgsProcessingException, match="only nodata"):
        run_alg("grove:pouringtrees", {"INPUT": empty, "OUTPUT_TREES": str(tmp_path / "t2.gpkg")})


@pytest.mark.parametrize("values, message", [
    ({"MIN_HEIGHT": 3.5, "LOW_TOP_DEPTH": 3.5},
     "LOW_TOP_DEPTH must be 0 .off. or a number of metres under MIN_HEIGHT"),
    ({"SMOOTHING_SIZE": 0, "SMOOTHING_CHOICES": "0.1, 12"},
     "SMOOTHING_CHOICES: '12' is not a fraction of the crown spacing in .0, 1.. Give a comma list such as 0.09"),
    ({"GAP_DISTANCE": 2.5}, "GAP_DISTANCE must be 0 .off. or a fraction of the crown spacing up to 2, e.g. 0.7"),
])
def test_bad_pouring_values_are_refused_by_name(tmp_path, run_alg, values, message):
    """A value out of its range is refused with its name and a fix; no output, the input untouched."""
    from qgis.core import QgsProcessingException

    chm, g = crowns_chm(TREES)
    src = write_chm(tmp_path / "chm.tif", chm, g)
    before = open(src, "rb").read()
    out = tmp_path / "t.gpkg"
    with pytest.raises(QgsProcessingException, match=message):
        run_alg("grove:pouringtrees", dict(values, INPUT=src, OUTPUT_TREES=str(out)))
    assert not out.exists() and open(src, "rb").read() == before


def test_algorithm_smoothing_choices_are_logged_and_reported(tmp_path, run_alg, info_log):
    """grove:pouringtrees with the palm inventory's choices: the scale used is in the log and
    SMOOTHING_USED is its window.  On these evenly spaced crowns every scale covers the canopy
    (coverage score 0), so SMOOTHING_SCALE (0.12) is kept."""
    chm, g, ref = _palm_grid()
    src = write_chm(tmp_path / "chm.tif", chm, g)
    feedback = info_log
    res = run_alg("grove:pouringtrees", {"INPUT": src, "SMOOTHING_SIZE": 0, "SMOOTHING_SCALE": 0.12,
                                         "SMOOTHING_CHOICES": "0.09,0.1,0.11", "MARKER_SCALE": 0.28,
                                         "OUTPUT_TREES": str(tmp_path / "t.gpkg")}, feedback=feedback)
    log = "\n".join(feedback.lines)
    det = core.detect_trees(chm, g, replace(core.PouringParams(), smoothing_window=0.0, smoothing_scale=0.12,
                                            smoothing_choices=(0.09, 0.1, 0.11), marker_scale=0.28))
    assert det.crown_scale.smoothing_scale == 0.12
    assert "Smoothing chosen per scene (SMOOTHING_SCALE against SMOOTHING_CHOICES): sigma 0.12 crown " \
           "spacings" in log
    assert res["SMOOTHING_USED"] == pytest.approx(det.smoothing_window_used)
    assert res["TREE_COUNT"] == len(det) == len(ref)


def test_algorithm_cancel_writes_nothing(tmp_path, run_alg, cancelling_feedback):
    from qgis.core import QgsProcessingException

    chm, g = crowns_chm(TREES, shape=(400, 400))
    src = write_chm(tmp_path / "chm.tif", chm, g)
    seg = str(tmp_path / "seg.tif")
    with pytest.raises(QgsProcessingException, match="Cancel"):
        run_alg("grove:pouringtrees", {"INPUT": src, "OUTPUT_TREES": str(tmp_path / "t.gpkg"),
                                        "OUTPUT_SEGMENTS": seg}, feedback=cancelling_feedback(30))
    assert not os.path.exists(seg)


# ---------------------------------------------------------------------------
# real data: lidR's MixedConifer (GPL-3, read from ../shared only)
# ---------------------------------------------------------------------------

def lmf_baseline(chm, g, sigma_px, ws=3.0, hmin=3.5):
    """lidR-style local maxima: highest cell in a circular window of ``ws`` m."""
    from scipy import ndimage

    s = core.trees.smooth_chm(chm, 6 * sigma_px)
    r = ws / 2 / g.cell
    k = int(math.ceil(r))
    yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
    v = np.where(np.isfinite(s), s, -np.inf)
    mx = ndimage.maximum_filter(v, footprint=np.hypot(yy, xx) <= r, mode="constant", cval=-np.inf)
    lab, n = ndimage.label((v == mx) & (v >= hmin), np.ones((3, 3)))
    rc = np.array(ndimage.center_of_mass(np.ones_like(v), lab, range(1, n + 1))).reshape(-1, 2)
    return np.column_stack([g.xmin + (rc[:, 1] + 0.5) * g.cell, g.ymax - (rc[:, 0] + 0.5) * g.cell])


def test_mixed_conifer_at_least_as_good_as_lmf(shared_data):
    cloud = core.read_cloud(os.path.join(shared_data, "trees", "MixedConifer.laz"))
    tid = np.asarray(cloud.las["treeID"])
    xyz = cloud.xyz(local=False)
    ok = tid < 1e300
    order = np.lexsort((xyz[ok, 2], tid[ok]))
    ts = tid[ok][order]
    last = np.r_[ts[1:] != ts[:-1], True]
    tops = xyz[ok][order][last]
    m = core.canopy_height_model(cloud.xyz(), cloud.classification, core.CanopyHeightParams(),
                                 origin=cloud.origin)
    p = core.PouringParams()
    det = core.detect_trees(m.chm, m.grid, p)
    grove_ma = core.match_trees(tops[:, :2], np.column_stack([det.x, det.y]), 2.0).mapping_accuracy
    base = lmf_baseline(m.chm, m.grid, core.trees.smoothing_sigma(p.smoothing_window / m.grid.cell))
    base_ma = core.match_trees(tops[:, :2], base, 2.0).mapping_accuracy
    assert grove_ma >= base_ma
    assert grove_ma > 0.65
    # the same CHM at 0.5 m cells (cell maxima): the smoothing is in metres, so the defaults hold
    # (measured 0.732; lidR's lmf(ws = 3) on the raw CHM 0.663; the window of 11 pixels that the
    # default was until 0.1.0, 5.5 m at 0.5 m, gave 0.536)
    h, w = (s // 2 * 2 for s in m.chm.shape)
    c = np.where(np.isfinite(m.chm), m.chm, -np.inf)[:h, :w].reshape(h // 2, 2, w // 2, 2).max(axis=(1, 3))
    c = np.where(np.isfinite(c), c, np.nan).astype(np.float32)
    g2 = core.GridSpec(m.grid.xmin, m.grid.ymax, 2 * m.grid.cell, w // 2, h // 2)
    det2 = core.detect_trees(c, g2, p)
    coarse_ma = core.match_trees(tops[:, :2], np.column_stack([det2.x, det2.y]), 2.0).mapping_accuracy
    raw_ma = core.match_trees(tops[:, :2], lmf_baseline(c, g2, 0.0), 2.0).mapping_accuracy
    assert coarse_ma >= raw_ma + 0.05 and coarse_ma > 0.7


def test_styles_load(tmp_path, grove_processing):
    from qgis.core import QgsRasterLayer, QgsVectorLayer

    styles = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "styles")
    chm, g = crowns_chm(TREES, shape=(40, 40))
    raster = QgsRasterLayer(write_chm(tmp_path / "chm.tif", chm, g), "chm")
    msg, ok = raster.loadNamedStyle(os.path.join(styles, "chm.qml"))
    assert ok, msg
    assert raster.renderer().type() == "singlebandpseudocolor"
    for name, kind, renderer in (("tree_tops.qml", "Point", "singleSymbol"),
                                 ("crowns.qml", "Polygon", "singleSymbol"),
                                 ("accuracy_status.qml", "Point", "categorizedSymbol")):
        layer = QgsVectorLayer(f"{kind}?crs=EPSG:32632&field=status:string&field=crown_diameter:double",
                               name, "memory")
        msg, ok = layer.loadNamedStyle(os.path.join(styles, name))
        assert ok, (name, msg)
        assert layer.renderer().type() == renderer
    cats = {c.value() for c in layer.renderer().categories()}
    assert cats == {"detected", "omission", "commission"}


def test_a_top_window_under_one_cell_suppresses_nothing():
    # regression: a window radius under one cell has no neighbour cell (it divided by zero)
    chm, g = crowns_chm(TREES)
    smoothed = core.trees.smooth_chm(chm, 5)
    seg, tops, values, _ = core.trees.pour(smoothed, 2.0, top_radius=0.4)
    seg1, tops1, values1, _ = core.trees.pour(smoothed, 2.0, top_radius=0.0)
    assert np.array_equal(tops, tops1) and np.array_equal(seg, seg1)


def test_position_comes_from_the_top_region_around_the_highest_cell():
    """Two tops in one segment (palms merged across a shallow saddle): the tree stands on the
    higher one, not halfway between them where no palm is."""
    from grove.core.trees.pouring import _top_centroids

    yy, xx = np.mgrid[0:21, 0:41].astype(float)
    s = np.maximum(10.0 - 0.1 * np.hypot(xx - 10, yy - 10) ** 2,
                   9.8 - 0.1 * np.hypot(xx - 30, yy - 10) ** 2)
    s = np.maximum(s, 9.0 - 0.0 * xx).astype(np.float32)   # a plateau 1 m down joins them
    seg = np.ones(s.shape, np.int32)
    top = np.array([[10.0, 10.0]])
    rc = _top_centroids(seg, s, top, np.array([10.0]), 0.75)
    # cells within 0.75 m of the top: a disc of radius sqrt(7.5) around (10, 10) and one of
    # radius sqrt(5.5) around (10, 30) (the plateau is 1 m down); the first alone is centred
    # on its pixel centre (the old rule, both discs, gave column 20.5)
    assert rc[0] == pytest.approx([10.5, 10.5])
    # a single top region still gives its centroid (an asymmetric crown keeps its centre)
    s2 = np.where(xx < 20, s, 0).astype(np.float32)
    s2[10, 11:14] = 10.0                                      # a ridge east of the top
    rc2 = _top_centroids(seg, s2, top, np.array([10.0]), 0.75)
    assert rc2[0, 0] == pytest.approx(10.5) and rc2[0, 1] > 10.5
    # the two lobes of one segment stay apart even where another segment's top region joins them
    seg3 = np.ones((1, 8), np.int32)
    seg3[0, 2:6] = 2
    s3 = np.array([[10, 10, 9.9, 9.9, 9.9, 9.9, 9.8, 9.8]], np.float32)
    seg3[0, 6:] = 1
    rc3 = _top_centroids(seg3, s3, np.array([[0.0, 0.0], [0.0, 2.0]]), np.array([10.0, 9.9]), 0.5)
    assert rc3[0] == pytest.approx([0.5, 1.0])      # lobe of cells 0-1, not all of 0-1 and 6-7


def _forest(seed, n=8, spacing=5.0):
    """Crowns 4.4-5.6 m across on a jittered 5 m grid, each with four branch bumps (0.25 m CHM)."""
    rng = np.random.default_rng(seed)
    g = grid_of(int(n * spacing / CELL), int(n * spacing / CELL))
    xs, ys = g.centres()
    xx, yy = np.meshgrid(xs - X0, ys - Y0)
    chm = np.zeros(g.shape, np.float32)
    ref = []
    for i in range(n):
        for j in range(n):
            x, y = (i + 0.5) * spacing + rng.normal(0, 0.4), (j + 0.5) * spacing + rng.normal(0, 0.4)
            top, r = rng.uniform(10, 20), rng.uniform(2.2, 2.8)
            d = np.hypot(xx - x, yy - y)
            crown = top * np.clip(1 - (d / r) ** 2, 0, None)
            for _ in range(4):
                a, rr = rng.uniform(0, 2 * np.pi), rng.uniform(0.8, 1.6)
                bump = np.exp(-((xx - x - rr * np.cos(a)) ** 2 + (yy - y - rr * np.sin(a)) ** 2) / 0.18)
                crown = crown + 0.6 * bump * (d < r)
            chm = np.maximum(chm, crown.astype(np.float32))
            ref.append((X0 + x, Y0 + y))
    return chm, g, np.array(ref)


@pytest.mark.parametrize("factor", [1, 2, 4])
def test_the_default_smoothing_is_in_metres_so_it_holds_at_every_cell_size(factor):
    """The same forest as a CHM of 0.25, 0.5 and 1 m cells (cell maxima): the same trees.

    Measured: MA 0.98-1.0 at every cell size. The window in pixels it replaced (11 px,
    2.75 m at 0.25 m but 11 m at 1 m) gave 0.97 at 0.5 m and 0.24-0.27 at 1 m without blob
    markers; the markers and the markers without a top (defaults since 0.1.0) recover most of
    the trees that the 11 m window flattens (0.97 and 0.92).
    """
    for seed in (0, 1):
        chm, g, ref = _forest(seed)
        h, w = chm.shape
        c = chm.reshape(h // factor, factor, w // factor, factor).max(axis=(1, 3))
        g2 = core.GridSpec(g.xmin, g.ymax, g.cell * factor, w // factor, h // factor)
        det = core.detect_trees(c, g2, core.PouringParams())
        assert det.smoothing_window_used == 2.75
        m = core.match_trees(ref, np.column_stack([det.x, det.y]), 2.0)
        assert m.mapping_accuracy >= 0.98, (seed, factor, m.mapping_accuracy)
        if factor == 4:
            old = core.PouringParams(smoothing_window=11 * g2.cell)
            for params, lo, hi in ((replace(old, marker_scale=0.0, orphan_distance=0.0), 0.0, 0.3),
                                   (old, 0.9, 1.0)):
                det = core.detect_trees(c, g2, params)
                ma = core.match_trees(ref, np.column_stack([det.x, det.y]), 2.0).mapping_accuracy
                assert lo <= ma <= hi


def test_a_crown_scale_survives_json():
    """The tiles keep the estate's crown scale as JSON (NaN fields included) and read it back equal."""
    import json
    from dataclasses import asdict

    chm, g, _ref = _forest(0)
    scale = core.trees.pouring.estimate_crown_scale(chm, g)
    assert scale.lattice_spacing == pytest.approx(5.0, abs=0.1)       # the forest's 5 m planting grid
    assert core.trees.pouring.CrownScale.from_dict(json.loads(json.dumps(asdict(scale)))) == scale
    scale = core.trees.pouring.estimate_crown_scale(chm, g, lattice=False)
    assert scale.valid and math.isnan(scale.lattice_spacing)          # NaN in JSON and back
    back = core.trees.pouring.CrownScale.from_dict(json.loads(json.dumps(asdict(scale))))
    assert back == scale


def test_the_fast_maxima_and_parts_are_the_reference_definitions():
    """The crown-scale maxima test their disc window at the 3 x 3 maxima only, and the top regions'
    connected parts come from a raster labelling: both equal the plain definitions (a full disc
    maximum filter; a graph of same-segment 8-neighbours) on random rasters with NaN, ties and
    segments that touch, diagonals included."""
    from scipy import ndimage

    P = core.trees.pouring
    rng = np.random.default_rng(5)
    for k in range(60):
        h, w = rng.integers(1, 40, 2)
        s = np.round(rng.normal(5, 2, (h, w)), 1).astype(np.float32)   # ties
        s[rng.random((h, w)) < 0.1] = np.nan
        radius = float(rng.choice([0.0, 1.0, 1.5, 2.0, 2.5, 3.7]))
        v = np.where(np.isfinite(s), s, -np.inf)
        peak = (v >= ndimage.maximum_filter(v, size=3, mode="constant", cval=-np.inf)) & (v >= 4.0)
        if radius > 1.5:
            q = int(np.floor(radius))
            yy, xx = np.mgrid[-q:q + 1, -q:q + 1]
            peak &= v >= ndimage.maximum_filter(v, footprint=yy * yy + xx * xx <= radius * radius,
                                                mode="constant", cval=-np.inf)
        assert P._maxima(s, 4.0, radius, count_only=True) == ndimage.label(peak, np.ones((3, 3)))[1]
        seg = rng.integers(0, 4, (h, w))
        idx = np.flatnonzero(seg.ravel() > 0)
        lab = seg.ravel()[idx]
        fast = P._segment_components(idx, lab, h, w)
        slow = P._segment_graph_components(idx, lab, h, w)
        # the same partition: a one-to-one map between the two labellings
        pairs = np.unique(np.column_stack([fast, slow]), axis=0)
        assert len(pairs) == len(np.unique(fast)) == len(np.unique(slow)), k


def test_the_coverage_score_counts_gaps_and_split_crowns():
    """A closed canopy on a 5 m grid: a missing tree leaves one gap, a split crown two close trees."""
    from types import SimpleNamespace

    from grove.core.trees.pouring import coverage_score

    g = core.GridSpec(X0, Y0 + 50.0, 0.5, 100, 100)            # 50 m x 50 m of 0.5 m cells
    chm = np.full(g.shape, 10.0, np.float32)
    xy = [(X0 + 2.5 + 5 * i, Y0 + 2.5 + 5 * j) for i in range(10) for j in range(10)]

    def score(points):
        p = np.array(points)
        return coverage_score(SimpleNamespace(x=p[:, 0], y=p[:, 1], grid=g), chm, 5.0)

    assert score(xy) == 0.0                    # every canopy cell within 0.7 s = 3.5 m of a tree
    missing = [p for p in xy if p != (X0 + 22.5, Y0 + 27.5)]
    assert score(missing) == 1.0               # one gap round the missing tree (its neighbours 5 m off)
    split = missing + [(X0 + 13.5, Y0 + 12.5)]  # 1 m from a tree: both closer than 0.5 s = 2.5 m
    assert score(split) == 2.0                 # one gap + 0.5 x 2 close trees
    chm[:, :] = 2.0                            # no canopy above the minimum height: nothing to cover
    assert score(missing) == 0.0


def test_smoothing_choices_are_parsed_and_refused_by_name():
    from grove.core.trees.pouring import parse_smoothing_choices

    assert parse_smoothing_choices("0.12, 0.1;0.1") == (0.1, 0.12)
    assert parse_smoothing_choices("") == () and parse_smoothing_choices(None) == ()
    for bad in ("0.1, x", "0", "1.5", "-0.1"):
        with pytest.raises(core.InputError, match="SMOOTHING_CHOICES"):
            parse_smoothing_choices(bad)
    with pytest.raises(core.InputError, match="at most 8"):
        parse_smoothing_choices(",".join(str(0.05 + 0.01 * i) for i in range(9)))
    with pytest.raises(core.InputError, match="SMOOTHING_CHOICES"):
        core.PouringParams(smoothing_choices=(0.1, 2.0))


@pytest.mark.parametrize("scores, chosen", [
    ({0.12: 10.0, 0.09: 8.0, 0.1: 9.0, 0.11: 9.0}, 0.09),     # 20 % fewer flaws: replaced
    ({0.12: 10.0, 0.09: 8.5, 0.1: 8.5, 0.11: 8.5}, 0.12),     # 15 % fewer: SMOOTHING_SCALE kept
    ({0.12: 5.0, 0.09: 3.0, 0.1: 2.0, 0.11: 2.0}, 0.11),      # a tie: the nearest to 0.12
    ({0.12: 0.0, 0.09: 0.0, 0.1: 0.0, 0.11: 0.0}, 0.12),      # nothing to gain
    ({0.12: 1.0, 0.09: 0.0, 0.1: 1.0, 0.11: 1.0}, 0.09),      # one gap fewer of one
])
def test_the_smoothing_choice_follows_the_scores(monkeypatch, scores, chosen):
    """The decision rule alone, with scripted coverage scores (the detection itself runs)."""
    seen = _script_the_scores(monkeypatch, scores)
    chm, g, _ref = _palm_grid()
    det = core.detect_trees(chm, g, core.PALM_PARAMS)
    assert det.crown_scale.smoothing_scale == chosen
    assert det.smoothing_window_used == pytest.approx(6 * chosen * det.crown_scale.spacing)
    assert seen == [0.12, 0.09, 0.1, 0.11]         # SMOOTHING_SCALE first, each scale once


def _script_the_scores(monkeypatch, scores):
    """Make the coverage score of each candidate scale ``scores[scale]``; returns the scales
    tried, in order (only the tops are found for each, then the crowns of the one kept)."""
    from grove.core.trees import pouring

    seen = []
    find = pouring._find_tops

    def tops(chm, grid, params, *args):
        seen.append(round(params.smoothing_scale, 2))
        return find(chm, grid, params, *args)

    monkeypatch.setattr(pouring, "_find_tops", tops)
    monkeypatch.setattr(pouring, "_coverage", lambda *args: scores[seen[-1]])
    return seen


def test_smoothing_scale_itself_is_always_a_candidate(monkeypatch):
    """SMOOTHING_SCALE 0.13, not among the choices, is tried first and kept unless beaten by 20 %."""
    seen = _script_the_scores(monkeypatch, {0.13: 4.0, 0.1: 3.5, 0.11: 3.5})
    chm, g, _ref = _palm_grid()
    det = core.detect_trees(chm, g, replace(core.PALM_PARAMS, smoothing_scale=0.13, smoothing_choices=(0.1, 0.11)))
    assert seen == [0.13, 0.1, 0.11]
    assert det.crown_scale.smoothing_scale == 0.13             # 3.5 is 12.5 % under 4: kept
