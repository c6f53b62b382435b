"""Accuracy of multi-scale classification: generated plantations (train on one
seed, classify another) and the ISPRS ground/object reference samples."""

import glob
import os

import numpy as np
import pytest
from grove import core, synthetic

CLASSES = (2, 3, 4, 5)   # ground, low vegetation / shrubs, broadleaf, palm
SCENE = dict(size_x=80.0, size_y=80.0, density=80.0)


@pytest.fixture(scope="module")
def plantations():
    a = synthetic.make_plantation(synthetic.PlantationScene(**SCENE), seed=21)
    b = synthetic.make_plantation(synthetic.PlantationScene(**SCENE), seed=22)
    return (a.xyz - a.origin, a.labels), (b.xyz - b.origin, b.labels)


def test_plantation_other_seed_balanced_accuracy(plantations):
    (xa, la), (xb, lb) = plantations
    scales = core.classify.DEFAULT_SCALES
    train = core.classify.sample_training_points(la, CLASSES, 4000, seed=1)
    fa = core.multiscale_features(xa, scales, core_idx=train)
    # an unbiased estimate over the whole other scene: 40000 random points
    evaluate = np.sort(np.random.default_rng(2).choice(np.flatnonzero(np.isin(lb, CLASSES)),
                                                        40_000, replace=False))
    fb = core.multiscale_features(xb, scales, core_idx=evaluate)
    scores, models = {}, {}
    for clf in ("rf", "lda", "svm"):
        models[clf] = core.train_classifier(fa, la[train], clf, scales=scales, cv_folds=0)
        pred = np.asarray(CLASSES)[np.argmax(models[clf].predict_proba(fb), axis=1)]
        scores[clf] = core.classify.balanced_accuracy(lb[evaluate], pred, CLASSES)
        cm = core.classify.confusion_matrix(lb[evaluate], pred, CLASSES)
        print(f"\n{clf}: balanced accuracy {scores[clf]:.3f}\n{cm}")
        if clf == "rf":
            recall = np.diag(cm) / cm.sum(axis=1)
            assert recall[0] > 0.95 and recall[3] > 0.85
            assert cm[3, 0] < 0.01 * cm[3].sum()      # palms are not taken for ground
    assert scores["rf"] >= 0.90
    assert scores["lda"] >= 0.75 and scores["svm"] >= 0.75    # linear: well above chance 0.25

    # the whole chain on every point: features at 0.25 m core points, nearest-core
    # labels, small ground clusters removed
    keep = np.isin(lb, CLASSES)
    cores = core.voxel_filter(xb, 0.25)
    res = core.classify_points(xb, models["rf"], core_idx=cores)
    cleaned = core.classify.remove_small_clusters(xb, res, clean_class=2, min_extent=0.5)
    full = core.classify.balanced_accuracy(lb[keep], cleaned.labels[keep], CLASSES)
    print(f"whole scene, {len(cores)} core points for {len(xb)}: {full:.3f}, "
          f"{cleaned.n_reassigned} points of small ground clusters reassigned")
    assert full >= 0.90
    right = cleaned.labels[keep] == lb[keep]           # confident where right
    assert cleaned.confidence[keep][right].mean() > cleaned.confidence[keep][~right].mean() + 0.2


def _isprs(shared_data):
    files = sorted(glob.glob(os.path.join(shared_data, "isprs", "*.laz")))
    if len(files) < 8:
        pytest.skip("the ISPRS samples are incomplete")
    out = {}
    for path in files:
        cloud = core.read_cloud(path)
        out[os.path.basename(path)[:6]] = (cloud.xyz(), cloud.classification)
    return out


def _low_outliers(xyz, drop=5.0):
    """Points more than ``drop`` m below the median height of their 16 nearest (2-D) neighbours."""
    from scipy.spatial import cKDTree

    _, nb = cKDTree(xyz[:, :2]).query(xyz[:, :2], k=17)
    return xyz[:, 2] < np.median(xyz[nb[:, 1:], 2], axis=1) - drop


def test_isprs_ground_second_opinion(shared_data):
    data = _isprs(shared_data)
    train = ("samp11", "samp21", "samp31", "samp51")
    test = ("samp12", "samp41", "samp61", "samp71")
    scales = core.classify.parse_scales("2,4,6,10,15,20,30,40,60")     # ~1 point/m^2 lidar
    model = core.classify.train_from_clouds([data[k] for k in train], (0, 2), scales, "rf",
                                   max_points_per_class=8000, cv_folds=0)
    ours, baseline, csf = [], [], []
    for k in test:
        xyz, ref = data[k]
        res = core.classify.remove_small_clusters(xyz, core.classify_points(xyz, model), clean_class=2)
        err = float(np.mean((res.labels == 2) != (ref == 2)))
        ours.append(err)
        baseline.append(float(min(np.mean(ref == 2), np.mean(ref != 2))))  # majority class
        line = f"{k}: multi-scale total error {err:.3f}"
        # the samples hold low outliers (tens of metres below the terrain) that the
        # upside-down cloth would hang on: drop them first, as one would before CSF
        low = _low_outliers(xyz)
        g = np.zeros(len(xyz), dtype=bool)
        g[~low] = np.asarray(core.classify_ground(xyz[~low], core.CSF()).ground)
        csf.append(float(np.mean(g != (ref == 2))))
        line += f", CSF {csf[-1]:.3f} ({low.sum()} low outliers removed first)"
        print(line)
    print(f"mean: multi-scale {np.mean(ours):.3f}, majority class {np.mean(baseline):.3f}"
          + (f", CSF {np.mean(csf):.3f}" if csf else ""))
    # a second opinion, not a ground filter: roofs are as planar as the ground, so it
    # only has to beat the majority-class guess on these mixed urban/rural samples
    assert np.mean(ours) < np.mean(baseline)
    assert max(ours) < 0.45
