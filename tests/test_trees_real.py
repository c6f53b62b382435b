"""Tree detection on real lidar against lidR's documented baseline (issue 14).

The NEON TEAK plots (hand-drawn crown boxes; the five plots that no default was chosen
on) and lidR's MixedConifer (its ``treeID`` segmentation; GPL-3, read from ../shared
only).  The CHM is ``grove:canopyheight``'s (0.25 m); Grove runs ``grove:pouringtrees``'s
defaults; the baseline is ``locate_trees(chm, lmf(ws = 3, hmin = 2))`` on the raw CHM.
Measured here: NEON 0.272 against 0.258, MixedConifer 0.683 against 0.650 (docs/accuracy.md).
The issue's target (+0.05) is not met; these tests hold the margin that is.  The UAS PNW
clips (CC0, field-surveyed conifers) hold the defaults' recall (a regression test: the blob
markers of the defaults were chosen on them, with four NEON plots and generated forests).
"""

import csv
import math
import os

import numpy as np
import pytest
from grove import core

pytestmark = pytest.mark.shared

NEON_VALIDATION = ("TEAK_047", "TEAK_049", "TEAK_050", "TEAK_051", "TEAK_052")


def lmf(chm, grid, ws=3.0, hmin=2.0):
    """Cells that are the highest within a circle of ``ws`` m (lidR's lmf on a raster)."""
    from scipy import ndimage

    r = ws / 2 / grid.cell
    k = int(math.ceil(r))
    yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
    v = np.where(np.isfinite(chm), chm, -np.inf)
    mx = ndimage.maximum_filter(v, footprint=np.hypot(yy, xx) <= r + 1e-9, mode="constant",
                                cval=-np.inf)
    lab, n = ndimage.label((v >= mx) & (v >= hmin), np.ones((3, 3)))
    rc = np.array(ndimage.center_of_mass(np.ones_like(v), lab, range(1, n + 1))).reshape(-1, 2)
    return np.column_stack([grid.xmin + (rc[:, 1] + 0.5) * grid.cell,
                            grid.ymax - (rc[:, 0] + 0.5) * grid.cell])


def _chm(cloud):
    m = core.canopy_height_model(cloud.xyz(), cloud.classification, core.CanopyHeightParams(),
                                 origin=cloud.origin)
    return m.chm, m.grid


def _scores(plots):
    """Accumulated (n_ref, n_det, pairs) of Grove and of the baseline over ``plots``."""
    grove, base = np.zeros(3), np.zeros(3)
    for chm, grid, ref in plots:
        det = core.detect_trees(chm, grid, core.PouringParams())
        for tot, xy in ((grove, np.column_stack([det.x, det.y])), (base, lmf(chm, grid))):
            m = core.match_trees(ref, xy, 2.0)
            tot += (m.n_reference, m.n_detected, m.detected)
    return [t[2] / (t[0] + t[1] - t[2]) for t in (grove, base)]


def test_neon_validation_plots_beat_lmf(shared_data):
    base = os.path.join(shared_data, "trees", "neon_teak")
    refs = {}
    with open(os.path.join(base, "crown_boxes_utm.csv")) as fh:
        for row in csv.DictReader(fh):
            refs.setdefault(row["plot"], []).append((float(row["cx"]), float(row["cy"])))
    plots = []
    for plot in NEON_VALIDATION:
        chm, grid = _chm(core.read_cloud(os.path.join(base, "lidar", f"{plot}.laz")))
        plots.append((chm, grid, np.array(refs[plot])))
    grove_ma, lmf_ma = _scores(plots)
    print(f"\nNEON validation plots: Grove MA {grove_ma:.3f}, lmf(ws = 3) {lmf_ma:.3f}")
    assert grove_ma >= lmf_ma + 0.01
    assert grove_ma == pytest.approx(0.272, abs=0.01)


def test_mixed_conifer_beats_lmf(shared_data):
    cloud = core.read_cloud(os.path.join(shared_data, "trees", "MixedConifer.laz"))
    tid = np.asarray(cloud.las["treeID"])
    xyz = cloud.xyz(local=False)
    order = np.lexsort((xyz[:, 2], tid))
    ts = tid[order]
    tops = xyz[order][np.r_[ts[1:] != ts[:-1], True]]       # the highest point of each treeID
    chm, grid = _chm(cloud)
    grove_ma, lmf_ma = _scores([(chm, grid, tops[:, :2])])
    print(f"\nMixedConifer: Grove MA {grove_ma:.3f}, lmf(ws = 3) {lmf_ma:.3f}")
    assert grove_ma >= lmf_ma + 0.02
    assert grove_ma == pytest.approx(0.683, abs=0.01)


def _uas_plots(base):
    """``[(chm, grid, ref_xy)]`` per plot of the UAS PNW clips: the clips' points minus the plot's
    DTM, highest per 0.25 m cell, small gaps between returns filled by ring means; reference:
    the analysts' averaged tops of the clipped trees (recall only: neighbours are cut)."""
    from grove.core.io.raster import read_raster
    from scipy import ndimage

    rows = list(csv.DictReader(open(os.path.join(base, "TreeData.csv"))))
    clips = sorted(os.listdir(os.path.join(base, "clips")))
    plots = []
    for plot in sorted({int(c.split("_")[1]) for c in clips}):
        mine = [c for c in clips if int(c.split("_")[1]) == plot]
        ref = np.array([(float(r["aveTopX"]), float(r["aveTopY"])) for r in rows
                        if int(r["Plot_Number"]) == plot and f"Plot_{plot}_Tree_{r['Tag_Num']}.laz" in mine])
        xyz = np.concatenate([core.read_cloud(os.path.join(base, "clips", c)).xyz(local=False) for c in mine])
        dtm, (x0, dx, _, y1, _, _), _wkt = read_raster(os.path.join(base, f"Plot_{plot}_ground.tif"))
        col = np.floor((xyz[:, 0] - x0) / dx).astype(int)
        row = np.floor((y1 - xyz[:, 1]) / dx).astype(int)
        ok = (row >= 0) & (row < dtm.shape[0]) & (col >= 0) & (col < dtm.shape[1])
        xyz = xyz[ok]
        xyz[:, 2] -= dtm[row[ok], col[ok]]
        gx, gy = math.floor(xyz[:, 0].min()), math.ceil(xyz[:, 1].max())
        grid = core.GridSpec(float(gx), float(gy), 0.25, int(math.ceil((xyz[:, 0].max() - gx) / 0.25)) + 1,
                             int(math.ceil((gy - xyz[:, 1].min()) / 0.25)) + 1)
        chm = core.trees.rasterize_max(xyz[:, 0], xyz[:, 1], xyz[:, 2], grid)
        occupied = np.isfinite(chm)
        chm = core.trees.fill_gaps(chm, ndimage.binary_dilation(occupied, iterations=3) & ~occupied)
        plots.append((np.maximum(chm, 0).astype(np.float32), grid, ref))
    return plots


def test_uas_conifers_recall_with_blob_markers(shared_data):
    """The UAS PNW clips (CC0; tall narrow conifers a few metres apart). Without blob markers
    the top window merges neighbours (recall 0.80 against lmf's 0.88). The defaults' markers
    (MARKER_SCALE 0.18, markers without a top at 0.6 spacings; chosen on these clips, four NEON
    plots and generated forests, so this is a regression test, not a validation) find 0.94
    (docs/accuracy.md). Commissions, within the clips' mosaic (its neighbours are cut for both
    methods alike): the defaults' mapping accuracy 0.79 against lmf's 0.77."""
    plots = _uas_plots(os.path.join(shared_data, "trees", "uas_pnw"))
    variants = {"no markers": core.PouringParams(marker_scale=0.0, orphan_distance=0.0),
                "defaults": core.PouringParams()}
    found = dict.fromkeys([*variants, "lmf"], 0)
    n_det = dict(found)
    n_ref = 0
    for chm, grid, ref in plots:
        n_ref += len(ref)
        for name, params in variants.items():
            det = core.detect_trees(chm, grid, params)
            found[name] += core.match_trees(ref, np.column_stack([det.x, det.y]), 2.0).detected
            n_det[name] += len(det)
        tops = lmf(chm, grid)
        found["lmf"] += core.match_trees(ref, tops, 2.0).detected
        n_det["lmf"] += len(tops)
    recall = {k: v / n_ref for k, v in found.items()}
    ma = {k: v / (n_ref + n_det[k] - v) for k, v in found.items()}
    print(f"\nUAS clips ({n_ref} trees), recall: {recall}, MA in the clips: {ma}")
    assert len(plots) >= 4 and n_ref >= 100
    assert recall["no markers"] == pytest.approx(0.796, abs=0.01)
    assert recall["defaults"] == pytest.approx(0.935, abs=0.01)
    assert recall["defaults"] >= recall["lmf"] + 0.05
    assert ma["defaults"] >= ma["lmf"] + 0.02
