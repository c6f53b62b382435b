"""Multi-scale dimensionality classification of points (CANUPO-style).

Brodu & Lague (2012) describe each point by how one-, two- or
three-dimensional the cloud looks around it at several scales (see
:mod:`grove.core._msfeatures`) and separate classes with a linear
classifier in that feature space.  This module trains such classifiers,
stores them in a plain JSON file (plus an ``.npz`` of arrays for random
forests), classifies clouds with them, and removes small clusters of a
class afterwards, as the palm paper (Kattenborn et al.) does for ground.

Classifiers
-----------
``'lda'`` (0, default)
    Linear discriminant analysis with equal priors and Ledoit-Wolf
    shrinkage of the pooled covariance, implemented in numpy (no
    scikit-learn needed).  With two classes it is CANUPO's linear
    discriminant; scores are the LDA posteriors.
``'svm'`` (1)
    Linear support vector machine (scikit-learn ``LinearSVC``, one-vs-rest,
    balanced class weights).  Scores are a softmax of the decision values
    with a temperature fitted on the training data.
``'rf'`` (2)
    Random forest (scikit-learn ``RandomForestClassifier``).  Its trees are
    stored as arrays (children, feature, threshold, leaf class fractions) and
    evaluated in numpy, so classification never needs scikit-learn.

Scores and confidence
---------------------
``scores`` are class probabilities (rows sum to 1); the ``confidence`` of a
point is the margin between its best and second-best class probability, in
``[0, 1]``: 0 on the decision boundary, 1 when one class takes it all
(CANUPO's confidence is likewise the distance to the boundary).
:func:`classify_points` smooths the probabilities in space by default
(:func:`smooth_scores`, 1 m cells), then :func:`remove_small_clusters` hands
small clusters of a class (ground) to the next best class.

Model file
----------
JSON (never pickle or joblib: loading a pickle runs code, and models are
shared between users).  It holds the format name and version, the feature
definition (set, scales, neighbour cap, subsampling), class codes and names,
the classifier's parameters (coefficients inline; random-forest trees in an
``.npz`` beside it, loaded with ``allow_pickle=False``, whose SHA-256 is in
the JSON), a SHA-256 checksum of all of that, and a training summary.
Class names, the smoothing cell (``postprocess``) and the summary may be
edited by hand; anything else edited or damaged makes :func:`load_model`
refuse the file with an explanation.
"""

from __future__ import annotations

import datetime
import hashlib
import json
import math
import os
from dataclasses import dataclass, field, replace
from typing import Dict, Optional, Sequence

import numpy as np

from ._errors import InputError
from ._lasio import NOISE_CLASSES, atomic_output, check_output_folder, noise_mask
from ._msfeatures import (
    DEFAULT_MAX_NEIGHBORS,
    FEATURE_SETS,
    MIN_POINTS,
    _check_feature_set,
    _check_scales,
    eigen_proportions,
    feature_names,
    multiscale_features,
    parse_scales,
)
from ._progress import as_monitor

__all__ = [
    "MultiscaleModel",
    "PointClassification",
    "multiscale_features",
    "eigen_proportions",
    "feature_names",
    "parse_scales",
    "parse_classes",
    "sample_training_points",
    "train_classifier",
    "train_from_clouds",
    "classify_points",
    "remove_small_clusters",
    "smooth_scores",
    "DEFAULT_SMOOTHING",
    "save_model",
    "load_model",
    "balanced_accuracy",
    "confusion_matrix",
    "training_report_html",
    "write_training_report",
    "train_from_files",
    "labels_from_polygons",
    "classify_cloud",
    "CloudClassification",
    "CONFIDENCE_DIMENSION",
    "NOISE_CLASSES",
    "CLASSIFIERS",
    "CLASS_NAMES",
    "DEFAULT_SCALES",
    "MODEL_FORMAT",
    "MODEL_VERSION",
    "MIN_CLASS_POINTS",
]

#: the float32 extra dimension holding each point's classification confidence
CONFIDENCE_DIMENSION = "Confidence"
MODEL_FORMAT = "grove-multiscale-classifier"
MODEL_VERSION = 1
#: version of the feature computation; models record it and must match
FEATURE_IMPLEMENTATION = 1
#: index (as in the CLASSIFIER enum) -> name
CLASSIFIERS = ("lda", "svm", "rf")
#: default cell (m) of the spatial smoothing of class probabilities
DEFAULT_SMOOTHING = 1.0
#: fewest training points a class may have
MIN_CLASS_POINTS = 20
#: default scales (ball diameters, m): 10 scales from 0.25 to 6 m
DEFAULT_SCALES = (0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0)
#: Grove's (ASPRS-like) class names
CLASS_NAMES: Dict[int, str] = {
    0: "never classified / object",
    1: "unclassified",
    2: "ground",
    3: "low vegetation",
    4: "other vegetation",
    5: "palm",
    6: "building",
    7: "low noise",
    9: "water",
    18: "high noise",
}


# ---------------------------------------------------------------------------
# Results and models
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class PointClassification:
    """The classification of every point of a cloud.

    Attributes
    ----------
    labels : ndarray, shape (N,), uint8
        The model's class code of each point.
    confidence : ndarray, shape (N,), float32
        Best minus second-best class probability, in ``[0, 1]``.
    scores : ndarray, shape (N, C), float32
        Class probabilities, columns in the order of ``classes``.
    classes : tuple of int
        The class codes (length C).
    n_reassigned : int
        Points moved to another class by :func:`remove_small_clusters`.
    """

    labels: np.ndarray
    confidence: np.ndarray
    scores: np.ndarray
    classes: tuple
    n_reassigned: int = 0


@dataclass(frozen=True)
class MultiscaleModel:
    """A trained multi-scale classifier (see the module notes).

    Attributes
    ----------
    scales : tuple of float
        Ball diameters (m), increasing.
    classes : tuple of int
        Class codes, in the order of the classifier's outputs.
    class_names : tuple of str
    classifier : str
        ``'lda'``, ``'svm'`` or ``'rf'``.
    params : dict of str -> ndarray
        The classifier's arrays: ``mean``, ``scale`` (standardisation) and
        ``coef (C, F)``, ``intercept (C,)`` (+ ``temperature``) for the
        linear ones; ``left``, ``right``, ``feature``, ``threshold``,
        ``value (nodes, C)``, ``roots (T,)``, ``depth`` for the forest.
    feature_set : str
        ``'eigen'``, ``'proportions'`` or ``'canupo'``.
    max_neighbors : int
        Neighbour cap of the feature computation (see :func:`multiscale_features`).
    smoothing : float
        Default cell (m) of :func:`smooth_scores` when classifying (0: none).
    summary : dict
        Training summary (JSON-serialisable).
    version : int
        :data:`MODEL_VERSION`.
    """

    scales: tuple
    classes: tuple
    class_names: tuple
    classifier: str
    params: dict
    feature_set: str = "eigen"
    max_neighbors: int = DEFAULT_MAX_NEIGHBORS
    smoothing: float = DEFAULT_SMOOTHING
    summary: dict = field(default_factory=dict)
    version: int = MODEL_VERSION

    @property
    def n_features(self) -> int:
        return len(self.scales) * len(FEATURE_SETS[self.feature_set])

    @property
    def feature_names(self) -> list:
        return feature_names(self.scales, self.feature_set)

    def features(self, xyz, core_idx=None, progress=None, is_cancelled=None) -> np.ndarray:
        """This model's features of the core points of a cloud, ``(M, F)`` float32."""
        return multiscale_features(
            xyz, self.scales, core_idx=core_idx, max_neighbors=self.max_neighbors,
            progress=progress, is_cancelled=is_cancelled, feature_set=self.feature_set)

    def predict_proba(self, features: np.ndarray) -> np.ndarray:
        """Class probabilities ``(M, C)`` float32 of feature rows ``(M, F)``."""
        if self.classifier == "rf":
            f = np.asarray(features, dtype=np.float32)
            if f.ndim != 2 or f.shape[1] != self.n_features:
                raise InputError(
                    f"The model expects {self.n_features} features per point, got "
                    f"{f.shape[1] if f.ndim == 2 else f.shape}.")
            return _forest_proba(f, self.params).astype(np.float32)
        f = np.asarray(features, dtype=np.float32)
        if f.ndim != 2 or f.shape[1] != self.n_features:
            raise InputError(
                f"The model expects {self.n_features} features per point, got "
                f"{f.shape[1] if f.ndim == 2 else f.shape}. Compute them with the "
                "model's own scales and feature set.")
        out = np.empty((len(f), len(self.classes)), dtype=np.float32)
        step = 65536
        for lo in range(0, len(f), step):
            out[lo:lo + step] = _predict_block(self, f[lo:lo + step])
        return out


def _softmax(d: np.ndarray) -> np.ndarray:
    d = d - d.max(axis=1, keepdims=True)
    e = np.exp(d)
    return e / e.sum(axis=1, keepdims=True)


def _predict_block(model: MultiscaleModel, f: np.ndarray) -> np.ndarray:
    p = model.params
    if model.classifier == "rf":
        return _forest_proba(f, p)
    z = (f.astype(np.float64) - p["mean"]) / p["scale"]
    d = z @ p["coef"].T + p["intercept"]
    if model.classifier == "svm":
        d = d * float(p["temperature"])
    return _softmax(d)


def _forest_tables(p: dict):
    """Compact lookup tables for :func:`_forest_proba` (cached in ``p``).

    Children as one int32 array ``[left0, right0, left1, right1, ...]``;
    thresholds rounded *down* to float32, which for float32 features gives
    exactly scikit-learn's float64 comparison (``x <= t`` iff ``x <= floor32(t)``).
    """
    tab = p.get("_tables")
    if tab is None:
        child = np.stack([p["left"], p["right"]], axis=1).astype(np.int32).ravel()
        t64 = np.asarray(p["threshold"], dtype=np.float64)
        t32 = t64.astype(np.float32)
        up = t32.astype(np.float64) > t64
        t32[up] = np.nextafter(t32[up], np.float32(-np.inf))
        tab = (child, np.asarray(p["feature"], dtype=np.int32), t32,
               np.asarray(p["value"], dtype=np.float32), np.asarray(p["roots"], dtype=np.int32))
        p["_tables"] = tab
    return tab


def _forest_proba(f: np.ndarray, p: dict) -> np.ndarray:
    """Average leaf class fractions of all trees, as scikit-learn's predict_proba.

    Leaves point to themselves, so every row walks ``depth`` steps in lock-step,
    vectorised over rows and trees (blocks of rows on all cores; numpy's
    gathers release the GIL).  A row goes left when ``feature <= threshold``
    (float32 feature against the float64 threshold, as in scikit-learn).
    """
    from concurrent.futures import ThreadPoolExecutor

    child, feat, thr, value, roots = _forest_tables(p)
    depth = int(p["depth"])
    f = np.ascontiguousarray(f, dtype=np.float32)
    n, nf = f.shape
    out = np.zeros((n, value.shape[1]), dtype=np.float64)
    step = max(1, 1_000_000 // max(len(roots), 1))

    def block(lo):
        x = f[lo:lo + step].ravel()
        rows = len(x) // nf
        base = (np.arange(rows, dtype=np.int32) * np.int32(nf))[:, None]
        node = np.broadcast_to(roots, (rows, len(roots))).copy()
        for _ in range(depth):
            right = x[base + feat[node]] > thr[node]
            node *= 2
            node += right
            node = child[node]
        out[lo:lo + step] = value[node].mean(axis=1)

    starts = range(0, n, step)
    workers = min(os.cpu_count() or 1, 8, len(starts)) or 1
    if workers == 1:
        for lo in starts:
            block(lo)
    else:
        with ThreadPoolExecutor(max_workers=workers) as pool:
            list(pool.map(block, starts))
    return out


# ---------------------------------------------------------------------------
# Parsing helpers
# ---------------------------------------------------------------------------

def parse_classes(spec) -> tuple:
    """Class codes and names from ``"2,4,5"`` or ``"2=ground,5=palm"``.

    Returns
    -------
    (codes, names) : tuple of int, tuple of str
        Codes in the given order (duplicates removed); names default to
        :data:`CLASS_NAMES` (or ``'class N'``).

    Raises
    ------
    InputError
        For an empty list, a code that is not an integer in 0-255, or fewer
        than two classes.
    """
    if isinstance(spec, str):
        items = [t.strip() for t in spec.replace(";", ",").split(",") if t.strip()]
    else:
        items = [str(t) for t in spec]
    codes, names = [], []
    for item in items:
        code_txt, _, name = item.partition("=")
        try:
            code = int(code_txt.strip())
        except ValueError:
            raise InputError(
                f"'{item}' is not a class code. Give integer LAS classes, e.g. "
                "'2,4,5' or '2=ground,4=vegetation,5=palm'.") from None
        if not 0 <= code <= 255:
            raise InputError(f"Class code {code} is outside 0-255. Use LAS class codes.")
        if code in codes:
            continue
        codes.append(code)
        names.append(name.strip() or CLASS_NAMES.get(code, f"class {code}"))
    if len(codes) < 2:
        raise InputError(
            "At least two classes are needed to train a classifier (got "
            f"{len(codes)}). List the codes to learn, e.g. '2,4,5' for ground, "
            "other vegetation and palms.")
    return tuple(codes), tuple(names)


def sample_training_points(labels: np.ndarray, classes: Sequence[int], max_per_class: int,
                           seed: int = 0) -> np.ndarray:
    """Indices of at most ``max_per_class`` random points of each class.

    Parameters
    ----------
    labels : ndarray, shape (N,)
        Class code of each point.
    classes : sequence of int
        The codes to sample; points of other classes are never sampled.
    max_per_class : int
        Cap per class (> 0).
    seed : int

    Returns
    -------
    ndarray, int64
        Sorted indices.
    """
    if int(max_per_class) <= 0:
        raise InputError(
            f"The number of points per class must be positive (got {max_per_class}); "
            "10000 is the default.")
    labels = np.asarray(labels)
    rng = np.random.default_rng(seed)
    out = []
    for c in classes:
        idx = np.flatnonzero(labels == c)
        if len(idx) > max_per_class:
            idx = rng.choice(idx, int(max_per_class), replace=False)
        out.append(idx)
    return np.sort(np.concatenate(out)) if out else np.zeros(0, np.int64)


# ---------------------------------------------------------------------------
# Metrics
# ---------------------------------------------------------------------------

def confusion_matrix(truth: np.ndarray, predicted: np.ndarray, classes: Sequence[int]) -> np.ndarray:
    """Counts ``(C, C)`` int64: row = true class, column = predicted class.

    Points whose true or predicted code is not in ``classes`` are not counted.
    """
    classes = np.asarray(list(classes), dtype=np.int64)
    order = np.argsort(classes)
    sc = classes[order]

    def index(v):
        v = np.asarray(v, dtype=np.int64).ravel()
        pos = np.clip(np.searchsorted(sc, v), 0, len(sc) - 1)
        return np.where(sc[pos] == v, order[pos], -1)

    a, b = index(truth), index(predicted)
    ok = (a >= 0) & (b >= 0)
    C = len(classes)
    return np.bincount(a[ok] * C + b[ok], minlength=C * C).reshape(C, C)


def balanced_accuracy(truth: np.ndarray, predicted: np.ndarray, classes: Sequence[int]) -> float:
    """Mean over classes (present in ``truth``) of the share of points recognised."""
    cm = confusion_matrix(truth, predicted, classes)
    n = cm.sum(axis=1)
    present = n > 0
    if not present.any():
        return float("nan")
    return float(np.mean(np.diag(cm)[present] / n[present]))


# ---------------------------------------------------------------------------
# Training
# ---------------------------------------------------------------------------

def _ledoit_wolf(x: np.ndarray) -> float:
    """Ledoit-Wolf shrinkage intensity of centred data ``x`` (n, F)."""
    n, f = x.shape
    x2 = x ** 2
    emp_trace = x2.sum(axis=0) / n
    mu = emp_trace.sum() / f
    beta_ = float(np.sum(x2.T @ x2))
    delta_ = float(np.sum((x.T @ x) ** 2)) / n ** 2
    beta = (beta_ / n - delta_) / (f * n)
    delta = (delta_ - 2.0 * mu * emp_trace.sum() + f * mu ** 2) / f
    beta = min(beta, delta)
    return 0.0 if beta <= 0 or delta <= 0 else float(beta / delta)


def _standardise(x: np.ndarray):
    mean = x.mean(axis=0)
    scale = x.std(axis=0)
    scale[~(scale > 1e-12)] = 1.0
    return mean, scale


def _fit_lda(x: np.ndarray, y: np.ndarray, n_classes: int) -> dict:
    mean, scale = _standardise(x)
    z = (x - mean) / scale
    means = np.stack([z[y == c].mean(axis=0) for c in range(n_classes)])
    r = z - means[y]
    alpha = _ledoit_wolf(r)
    cov = r.T @ r / max(len(z) - n_classes, 1)
    mu = np.trace(cov) / cov.shape[0]
    cov = (1.0 - alpha) * cov + alpha * mu * np.eye(cov.shape[0])
    cov += 1e-9 * max(mu, 1e-12) * np.eye(cov.shape[0])
    w = np.linalg.solve(cov, means.T).T                          # (C, F)
    intercept = -0.5 * np.sum(w * means, axis=1) + math.log(1.0 / n_classes)
    return {"mean": mean, "scale": scale, "coef": w, "intercept": intercept,
            "shrinkage": np.float64(alpha)}


def _sklearn(what):
    try:
        import sklearn  # noqa: F401
    except ImportError:
        raise InputError(
            f"The {what} classifier needs the Python package scikit-learn, which "
            "QGIS's Python cannot import. Install it (python -m pip install "
            "scikit-learn) or use the linear discriminant (classifier 0), which "
            "needs no extra package.") from None


def _fit_temperature(d: np.ndarray, y: np.ndarray) -> float:
    """Temperature t minimising the log loss of softmax(t * d)."""
    from scipy.optimize import minimize_scalar

    rows = np.arange(len(y))

    def loss(logt):
        p = _softmax(d * math.exp(logt))
        return -float(np.mean(np.log(np.maximum(p[rows, y], 1e-12))))

    res = minimize_scalar(loss, bounds=(-5.0, 5.0), method="bounded")
    return float(math.exp(res.x))


def _fit_svm(x, y, n_classes, c=1.0, seed=0) -> dict:
    _sklearn("linear SVM")
    from sklearn.svm import LinearSVC

    mean, scale = _standardise(x)
    z = (x - mean) / scale
    svm = LinearSVC(C=c, class_weight="balanced", dual=False, max_iter=20000,
                    random_state=seed)
    import warnings
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        svm.fit(z, y)
    coef = np.asarray(svm.coef_, dtype=np.float64)
    intercept = np.asarray(svm.intercept_, dtype=np.float64)
    if n_classes == 2:               # one decision value d: classes (-d, +d) / 2
        coef = np.vstack([-coef[0], coef[0]]) / 2.0
        intercept = np.array([-intercept[0], intercept[0]]) / 2.0
    d = z @ coef.T + intercept
    return {"mean": mean, "scale": scale, "coef": coef, "intercept": intercept,
            "temperature": np.float64(_fit_temperature(d, y))}


#: random-forest settings (bounded model size and prediction depth)
RF_TREES = 40
RF_MAX_DEPTH = 12
RF_MIN_LEAF = 3


def _fit_rf(x, y, n_classes, seed=0, n_trees=RF_TREES, max_depth=RF_MAX_DEPTH) -> dict:
    _sklearn("random forest")
    from sklearn.ensemble import RandomForestClassifier

    rf = RandomForestClassifier(n_estimators=n_trees, max_depth=max_depth,
                                min_samples_leaf=RF_MIN_LEAF, class_weight="balanced",
                                n_jobs=-1, random_state=seed)
    rf.fit(x.astype(np.float32), y)
    return _forest_arrays(rf, n_classes)


def _forest_arrays(rf, n_classes) -> dict:
    """Concatenate a fitted forest's trees into flat arrays (leaves loop on themselves)."""
    lefts, rights, feats, thrs, vals, roots = [], [], [], [], [], []
    offset = 0
    depth = 0
    cls = list(rf.classes_)
    for est in rf.estimators_:
        t = est.tree_
        n = t.node_count
        left = t.children_left.astype(np.int64)
        right = t.children_right.astype(np.int64)
        leaf = left < 0
        ids = np.arange(n)
        left = np.where(leaf, ids, left) + offset
        right = np.where(leaf, ids, right) + offset
        feat = np.where(leaf, 0, t.feature).astype(np.int32)
        thr = np.where(leaf, 0.0, t.threshold).astype(np.float64)
        v = t.value[:, 0, :].astype(np.float64)
        full = np.zeros((n, n_classes))
        full[:, cls] = v
        s = full.sum(axis=1, keepdims=True)
        full = full / np.where(s > 0, s, 1.0)
        lefts.append(left), rights.append(right), feats.append(feat)
        thrs.append(thr), vals.append(full.astype(np.float32)), roots.append(offset)
        depth = max(depth, int(t.max_depth))
        offset += n
    return {"left": np.concatenate(lefts).astype(np.int32),
            "right": np.concatenate(rights).astype(np.int32),
            "feature": np.concatenate(feats), "threshold": np.concatenate(thrs),
            "value": np.concatenate(vals), "roots": np.asarray(roots, dtype=np.int32),
            "depth": np.int64(depth)}


def _fit(kind, x, y, n_classes, seed):
    if kind == "lda":
        return _fit_lda(x, y, n_classes)
    if kind == "svm":
        return _fit_svm(x, y, n_classes, seed=seed)
    return _fit_rf(x, y, n_classes, seed=seed)


def _check_classifier(classifier) -> str:
    if isinstance(classifier, (int, np.integer)):
        if not 0 <= int(classifier) < len(CLASSIFIERS):
            raise InputError(
                f"Unknown classifier {classifier}. Use 0 (linear discriminant), 1 "
                "(linear SVM) or 2 (random forest).")
        return CLASSIFIERS[int(classifier)]
    name = str(classifier).lower()
    if name not in CLASSIFIERS:
        raise InputError(
            f"Unknown classifier '{classifier}'. Use 'lda', 'svm' or 'rf'.")
    return name


def _folds(y: np.ndarray, k: int, seed: int) -> np.ndarray:
    """Stratified fold number (0..k-1) of each sample."""
    rng = np.random.default_rng(seed + 1)
    fold = np.empty(len(y), dtype=np.int64)
    for c in np.unique(y):
        idx = np.flatnonzero(y == c)
        rng.shuffle(idx)
        fold[idx] = np.arange(len(idx)) % k
    return fold


def train_classifier(features: np.ndarray, labels: np.ndarray, classifier="lda", *,
                     scales: Sequence[float], classes: Optional[Sequence[int]] = None,
                     class_names: Optional[Sequence[str]] = None,
                     feature_set: str = "eigen",
                     max_neighbors: int = DEFAULT_MAX_NEIGHBORS,
                     seed: int = 0, cv_folds: int = 5, separability: bool = True,
                     summary: Optional[dict] = None,
                     progress=None, is_cancelled=None) -> MultiscaleModel:
    """Train a classifier on multi-scale features.

    Parameters
    ----------
    features : ndarray, shape (M, F)
        From :func:`multiscale_features` with the same ``scales``,
        ``feature_set`` and ``max_neighbors``.
    labels : ndarray, shape (M,)
        Class code of each sample.
    classifier : {'lda', 'svm', 'rf'} or {0, 1, 2}
        See the module notes.
    scales : sequence of float
        The ball diameters the features were computed at.
    classes : sequence of int, optional
        The codes to learn, in output order (default: the sorted codes
        present in ``labels``).  Samples of other codes are ignored.
    class_names : sequence of str, optional
    feature_set, max_neighbors
        As used for the features (stored in the model).
    seed : int
        Seed of the cross-validation folds and of the random forest.
    cv_folds : int
        Folds of the stratified cross-validation reported in the summary
        (0 or 1: none).
    separability : bool
        Also report, per scale, the cross-validated balanced accuracy of a
        linear discriminant using that scale's features alone.
    summary : dict, optional
        Extra entries for the model's training summary.
    progress, is_cancelled : callable, optional

    Returns
    -------
    MultiscaleModel

    Raises
    ------
    InputError
        Fewer than 2 classes present, a class with fewer than
        :data:`MIN_CLASS_POINTS` samples, features not matching the scales.
    """
    mon = as_monitor(progress, is_cancelled)
    kind = _check_classifier(classifier)
    feature_set = _check_feature_set(feature_set)
    scales = tuple(float(s) for s in _check_scales(scales))
    x = np.asarray(features, dtype=np.float64)
    labels = np.asarray(labels).astype(np.int64)
    per = len(FEATURE_SETS[feature_set])
    if x.ndim != 2 or x.shape[1] != per * len(scales) or len(x) != len(labels):
        raise InputError(
            f"Expected features of shape (M, {per * len(scales)}) for {len(scales)} scales "
            f"and {len(labels)} labels, got {x.shape}.")
    if classes is None:
        classes = tuple(int(c) for c in np.unique(labels))
    classes = tuple(int(c) for c in classes)
    if class_names is None:
        class_names = tuple(CLASS_NAMES.get(c, f"class {c}") for c in classes)
    keep = np.isin(labels, classes)
    x, labels = x[keep], labels[keep]
    counts = {c: int(np.sum(labels == c)) for c in classes}
    present = [c for c in classes if counts[c] > 0]
    if len(present) < 2:
        raise InputError(
            "The training labels contain fewer than 2 of the classes to learn "
            f"(found {', '.join(str(c) for c in present) or 'none'} of "
            f"{', '.join(str(c) for c in classes)}). Label points of at least two "
            "classes in the classification field (e.g. in QGIS's point cloud "
            "editing or CloudCompare), or correct the class list.")
    small = [c for c in classes if counts[c] < MIN_CLASS_POINTS]
    if small:
        desc = ", ".join(f"class {c} has {counts[c]}" for c in small)
        raise InputError(
            f"Too few training points: {desc} (at least {MIN_CLASS_POINTS} are "
            "needed per class). Label more points of that class, or remove it "
            "from the class list.")
    if not np.all(np.isfinite(x)):
        raise InputError("Some features are not finite; recompute them with multiscale_features.")
    lut = {c: i for i, c in enumerate(classes)}
    y = np.array([lut[int(v)] for v in labels], dtype=np.int64)
    C = len(classes)
    mon.check()
    info = {"classifier": kind, "n_samples": int(len(y)),
            "samples_per_class": {str(c): counts[c] for c in classes}}
    k = min(int(cv_folds), min(counts.values()))
    if k >= 2:
        fold = _folds(y, k, seed)
        pred = np.empty(len(y), dtype=np.int64)
        cv = mon.sub(0.0, 0.6)
        for i in range(k):
            tr, te = fold != i, fold == i
            m = _model(kind, _fit(kind, x[tr], y[tr], C, seed), scales, classes,
                       class_names, feature_set, max_neighbors)
            pred[te] = np.argmax(m.predict_proba(x[te]), axis=1)
            cv.step((i + 1) / k)
        codes = np.asarray(classes)
        cm = confusion_matrix(codes[y], codes[pred], classes)
        info["cv_folds"] = k
        info["cv_balanced_accuracy"] = balanced_accuracy(codes[y], codes[pred], classes)
        info["cv_confusion"] = cm.tolist()
        if separability:
            sep = []
            m2 = mon.sub(0.6, 0.8)
            for j in range(len(scales)):
                cols = slice(j * per, (j + 1) * per)
                pj = np.empty(len(y), dtype=np.int64)
                for i in range(k):
                    tr, te = fold != i, fold == i
                    prm = _fit_lda(x[tr][:, cols], y[tr], C)
                    z = (x[te][:, cols] - prm["mean"]) / prm["scale"]
                    pj[te] = np.argmax(z @ prm["coef"].T + prm["intercept"], axis=1)
                sep.append(balanced_accuracy(codes[y], codes[pj], classes))
                m2.step((j + 1) / len(scales))
            info["scale_separability"] = sep
    params = _fit(kind, x, y, C, seed)
    mon.step(0.95)
    model = _model(kind, params, scales, classes, class_names, feature_set, max_neighbors)
    train_pred = np.argmax(model.predict_proba(x), axis=1)
    codes = np.asarray(classes)
    info["train_balanced_accuracy"] = balanced_accuracy(codes[y], codes[train_pred], classes)
    info["trained"] = datetime.datetime.now().isoformat(timespec="seconds")
    if summary:
        info.update(summary)
    mon.report(1.0)
    return replace(model, summary=info)


def _model(kind, params, scales, classes, class_names, feature_set,
           max_neighbors) -> MultiscaleModel:
    return MultiscaleModel(scales=tuple(scales), classes=tuple(classes),
                           class_names=tuple(class_names), classifier=kind, params=params,
                           feature_set=feature_set, max_neighbors=int(max_neighbors))


def _shares(labels_all, classes, cap):
    """Samples per cloud and class: the cap split in proportion to the labelled points
    (largest remainders), so the total per class is exactly ``min(cap, total)``."""
    out = [dict() for _ in labels_all]
    for c in classes:
        n = np.array([int(np.sum(lab == c)) for lab in labels_all], dtype=np.int64)
        total = int(n.sum())
        if total <= cap:
            for i in range(len(n)):
                out[i][c] = int(n[i])
            continue
        exact = cap * n / total
        base = np.floor(exact).astype(np.int64)
        rest = cap - int(base.sum())
        order = np.argsort(-(exact - base), kind="stable")
        base[order[:rest]] += 1
        for i in range(len(n)):
            out[i][c] = int(min(base[i], n[i]))
    return out


def train_from_clouds(clouds: Sequence, classes: Sequence[int], scales: Sequence[float],
                      classifier="lda", max_points_per_class: int = 10000,
                      class_names: Optional[Sequence[str]] = None,
                      feature_set: str = "eigen",
                      max_neighbors: int = DEFAULT_MAX_NEIGHBORS,
                      seed: int = 0, cv_folds: int = 5, names: Optional[Sequence[str]] = None,
                      progress=None, is_cancelled=None) -> MultiscaleModel:
    """Sample labelled points of one or more clouds and train a classifier.

    Parameters
    ----------
    clouds : sequence of (xyz (N, 3), labels (N,))
        Training clouds.  Every point takes part in the neighbourhoods, but
        only points whose label is in ``classes`` are training samples, so a
        cloud may be labelled only in part (the rest left as 0 or 1).
    classes : sequence of int
        Codes to learn.
    scales : sequence of float
        Ball diameters (m).
    classifier : {'lda', 'svm', 'rf'} or {0, 1, 2}
    max_points_per_class : int
        At most this many random samples per class over all clouds together
        (each cloud contributes in proportion to its labelled points).
    class_names, feature_set, max_neighbors, seed, cv_folds
        See :func:`train_classifier`.
    names : sequence of str, optional
        Names of the clouds for the training summary.

    Returns
    -------
    MultiscaleModel
    """
    mon = as_monitor(progress, is_cancelled)
    classes = tuple(int(c) for c in classes)
    scales = tuple(float(s) for s in _check_scales(scales))
    _check_classifier(classifier)
    if not clouds:
        raise InputError("No training cloud was given. Choose a labelled .las/.laz file.")
    # per-class totals over all clouds, to share the cap in proportion
    totals = {c: 0 for c in classes}
    labels_all = []
    for _xyz, lab in clouds:
        lab = np.asarray(lab)
        labels_all.append(lab)
        for c in classes:
            totals[c] += int(np.sum(lab == c))
    present = [c for c in classes if totals[c] > 0]
    if len(present) < 2:
        raise InputError(
            "The training cloud(s) contain fewer than 2 of the classes to learn "
            f"(found {', '.join(str(c) for c in present) or 'none'} of "
            f"{', '.join(str(c) for c in classes)} in the classification field). "
            "Label points of at least two classes (see the documentation: "
            "labelling training points in QGIS or CloudCompare), or correct the "
            "class list.")
    small = [c for c in classes if totals[c] < MIN_CLASS_POINTS]
    if small:
        desc = ", ".join(f"class {c} has {totals[c]}" for c in small)
        raise InputError(
            f"Too few training points: {desc} (at least {MIN_CLASS_POINTS} are "
            "needed per class). Label more points of that class, or remove it "
            "from the class list.")
    shares = _shares(labels_all, classes, int(max_points_per_class))
    feats, labs, sources = [], [], []
    nclouds = len(clouds)
    fm = mon.sub(0.0, 0.7)
    for i, ((xyz, _), lab) in enumerate(zip(clouds, labels_all)):
        quota = []
        idx_parts = []
        rng = np.random.default_rng(seed + 17 * i)
        for c in classes:
            idx = np.flatnonzero(lab == c)
            share = shares[i][c]
            if len(idx) > share:
                idx = rng.choice(idx, share, replace=False)
            idx_parts.append(np.sort(idx))
            quota.append(len(idx))
        core = np.sort(np.concatenate(idx_parts))
        sub = fm.sub(i / nclouds, (i + 1) / nclouds)
        if len(core):
            f = multiscale_features(xyz, scales, core_idx=core, max_neighbors=max_neighbors,
                                    progress=sub, feature_set=feature_set)
            feats.append(f)
            labs.append(lab[core])
        sources.append({"name": (names[i] if names else f"cloud {i + 1}"), "points": int(len(lab)),
                        "samples": {str(c): q for c, q in zip(classes, quota)}})
    x = np.concatenate(feats)
    y = np.concatenate(labs)
    extra = {"sources": sources, "max_points_per_class": int(max_points_per_class)}
    return train_classifier(x, y, classifier, scales=scales, classes=classes,
                            class_names=class_names, feature_set=feature_set,
                            max_neighbors=max_neighbors,
                            seed=seed, cv_folds=cv_folds, summary=extra,
                            progress=mon.sub(0.7, 1.0))


# ---------------------------------------------------------------------------
# Classification
# ---------------------------------------------------------------------------

def _margin(scores: np.ndarray) -> np.ndarray:
    if scores.shape[1] < 2:
        return np.ones(len(scores), dtype=np.float32)
    part = np.partition(scores, -2, axis=1)
    return np.clip(part[:, -1] - part[:, -2], 0.0, 1.0).astype(np.float32)


def classify_points(xyz: np.ndarray, model: MultiscaleModel, progress=None, is_cancelled=None,
                    core_idx: Optional[np.ndarray] = None,
                    smoothing: Optional[float] = None) -> PointClassification:
    """Classify every point of a cloud with a multi-scale model.

    Parameters
    ----------
    xyz : ndarray, shape (N, 3)
        The cloud (metres; local coordinates are fine).
    model : MultiscaleModel
    progress, is_cancelled : callable, optional
    core_idx : ndarray of int, shape (M,), optional
        Core points at which features are computed (default: every point).
        Every point then takes the scores of its nearest core point (so
        labels change at most at the spacing of the cores); a voxel-grid
        subsample (:func:`~grove.core.voxel_filter`) of 0.1-0.25 m makes
        dense clouds several times faster at almost no cost in accuracy.
    smoothing : float, optional
        Cell size (m) of the spatial smoothing of the class probabilities
        (see :func:`smooth_scores`); default the model's
        (:data:`DEFAULT_SMOOTHING`, 1 m); 0 turns it off.

    Returns
    -------
    PointClassification
    """
    mon = as_monitor(progress, is_cancelled)
    xyz = np.asarray(xyz, dtype=np.float64)
    n = len(xyz)
    if n == 0:
        raise InputError("The cloud has no points to classify. Choose another file.")
    if smoothing is None:
        smoothing = model.smoothing
    if smoothing < 0 or not math.isfinite(smoothing):
        raise InputError(f"The smoothing cell must be 0 (off) or positive metres (got {smoothing}).")
    feats = model.features(xyz, core_idx=core_idx, progress=mon.sub(0.0, 0.85))
    mon.check()
    scores = model.predict_proba(feats)
    del feats
    mon.step(0.92)
    if core_idx is not None:
        from scipy.spatial import cKDTree

        core_idx = np.asarray(core_idx, dtype=np.int64)
        if len(core_idx) == 0:
            raise InputError("No core points were given. Use a smaller core spacing.")
        if len(core_idx) < n:
            _, near = cKDTree(xyz[core_idx]).query(xyz, k=1, workers=-1)
            scores = scores[near]
    if smoothing > 0:
        mon.step(0.95)
        scores = _box_smooth(xyz, scores, float(smoothing))
    classes = np.asarray(model.classes, dtype=np.uint8)
    labels = classes[np.argmax(scores, axis=1)]
    mon.report(1.0)
    return PointClassification(labels=labels, confidence=_margin(scores),
                               scores=scores.astype(np.float32, copy=False),
                               classes=tuple(model.classes))


def _cell_keys(xyz: np.ndarray, cell: float):
    """Sorted unique cell keys, the cell of each point, the cells' integer coords, key spans."""
    k = np.floor(xyz / cell).astype(np.int64)
    k -= k.min(axis=0) - 1
    span = k.max(axis=0) + 2
    key = (k[:, 0] * span[1] + k[:, 1]) * span[2] + k[:, 2]
    ukey, inv = np.unique(key, return_inverse=True)
    uk = np.stack([ukey // (span[1] * span[2]), (ukey // span[2]) % span[1], ukey % span[2]], axis=1)
    return ukey, inv, uk, span


def _neighbour_cells(ukey, uk, span, offsets):
    """For each offset: (cells having that neighbour, the neighbour's index)."""
    for off in offsets:
        nk = uk + off
        nkey = (nk[:, 0] * span[1] + nk[:, 1]) * span[2] + nk[:, 2]
        pos = np.minimum(np.searchsorted(ukey, nkey), len(ukey) - 1)
        hit = ukey[pos] == nkey
        yield np.flatnonzero(hit), pos[hit]


_ALL_OFFSETS = np.array([(dx, dy, dz) for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                         for dz in (-1, 0, 1) if (dx, dy, dz) != (0, 0, 0)], dtype=np.int64)


def _box_smooth(xyz: np.ndarray, scores: np.ndarray, cell: float) -> np.ndarray:
    ukey, inv, uk, span = _cell_keys(xyz, cell)
    u, C = len(ukey), scores.shape[1]
    sums = np.stack([np.bincount(inv, weights=scores[:, c], minlength=u) for c in range(C)], axis=1)
    count = np.bincount(inv, minlength=u).astype(np.float64)
    tot, tn = sums.copy(), count.copy()
    for cells, nb in _neighbour_cells(ukey, uk, span, _ALL_OFFSETS):
        tot[cells] += sums[nb]
        tn[cells] += count[nb]
    return (tot / tn[:, None])[inv]


def smooth_scores(xyz: np.ndarray, result: PointClassification, cell: float = 1.0) -> PointClassification:
    """Smooth class probabilities in space: the mean over a 3 x 3 x 3 block of cells.

    Point-wise features are noisy; neighbours usually belong to the same
    object.  The points are put into cubic cells of side ``cell``; each point
    takes the mean class probabilities of all points in its cell and the 26
    cells around it (a box of ``3 x cell`` on a side), then the class with
    the highest mean.  On generated plantations a 1 m cell raised the balanced
    accuracy of a random forest from 0.93 to 0.97, mostly by making palm and
    broadleaf crowns homogeneous; smaller cells help less, 1.5 m starts
    eroding small objects (shrubs, ground patches).

    Parameters
    ----------
    xyz : ndarray, shape (N, 3)
    result : PointClassification
    cell : float
        Cell size (m), > 0.

    Returns
    -------
    PointClassification
        New labels, confidence (margin of the smoothed probabilities) and scores.
    """
    if not (cell > 0 and math.isfinite(cell)):
        raise InputError(f"The smoothing cell must be positive metres (got {cell}).")
    sc = _box_smooth(np.asarray(xyz, dtype=np.float64), np.asarray(result.scores, np.float64), cell)
    labels = np.asarray(result.classes, dtype=np.uint8)[np.argmax(sc, axis=1)]
    return replace(result, labels=labels, confidence=_margin(sc), scores=sc.astype(np.float32))


def _default_distance(pts: np.ndarray, min_extent: float) -> float:
    from scipy.spatial import cKDTree

    if len(pts) < 2:
        return max(min_extent / 2.0, 1e-3)
    sample = pts if len(pts) <= 100_000 else pts[
        np.random.default_rng(0).choice(len(pts), 100_000, replace=False)]
    d, _ = cKDTree(pts).query(sample, k=2, workers=-1)
    spacing = float(np.median(d[:, 1]))
    return max(min_extent / 2.0, 3.0 * spacing)


_NEIGHBOUR_OFFSETS = np.array([(dx, dy, dz) for dx in (-1, 0, 1) for dy in (-1, 0, 1)
                               for dz in (-1, 0, 1) if (dx, dy, dz) > (0, 0, 0)], dtype=np.int64)


def _cell_components(pts: np.ndarray, cell: float):
    """Connected components of points whose cubes of side ``cell`` touch.

    Returns ``(component of each point (n,), number of components)``.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    ukey, inv, uk, span = _cell_keys(pts, cell)
    u = len(ukey)
    rows, cols = [np.arange(u)], [np.arange(u)]
    for cells, nb in _neighbour_cells(ukey, uk, span, _NEIGHBOUR_OFFSETS):
        rows.append(cells)
        cols.append(nb)
    r = np.concatenate(rows)
    c = np.concatenate(cols)
    graph = coo_matrix((np.ones(len(r), dtype=np.int8), (r, c)), shape=(u, u)).tocsr()
    ncomp, comp = connected_components(graph, directed=False)
    return comp[inv], ncomp


def remove_small_clusters(xyz: np.ndarray, result: PointClassification, clean_class: int = 2,
                          min_extent: float = 0.5,
                          distance: Optional[float] = None) -> PointClassification:
    """Reassign small connected clusters of one class to the best other class.

    As in the palm paper, where ground clusters smaller than 0.5 m were
    removed: isolated bits of "ground" in crowns or on stems are not ground.

    Parameters
    ----------
    xyz : ndarray, shape (N, 3)
    result : PointClassification
        From :func:`classify_points`.
    clean_class : int
        The class code whose small clusters are removed (default 2, ground).
    min_extent : float
        Clusters whose extent (largest side of their 3-D bounding box, m) is
        below this are reassigned (default 0.5 m; 0 turns cleaning off).
    distance : float, optional
        Connectivity distance (m).  Points of ``clean_class`` are put into
        cubic cells of this side; clusters are the connected groups of cells
        that share a face, edge or corner.  Hence two points closer than
        ``distance`` are always in the same cluster and points more than
        ``2 * sqrt(3) * distance`` apart never directly linked.  Default:
        ``max(min_extent / 2, 3 x the median nearest-neighbour spacing of the
        class's points)``, so sparse clouds do not crumble into single points.

    Returns
    -------
    PointClassification
        A new result; reassigned points take the class with the highest score
        other than ``clean_class`` and the confidence of that choice (margin
        over the next other class).  ``n_reassigned`` counts them.
    """
    xyz = np.asarray(xyz, dtype=np.float64)
    if int(clean_class) not in result.classes:
        raise InputError(
            f"Class {clean_class} is not one of the model's classes "
            f"({', '.join(str(c) for c in result.classes)}). Choose one of them to clean.")
    if min_extent < 0 or not math.isfinite(min_extent):
        raise InputError(f"The minimum cluster extent must be 0 or more metres (got {min_extent}).")
    if len(result.classes) < 2 or min_extent == 0:
        return result
    sel = np.flatnonzero(result.labels == clean_class)
    if len(sel) == 0:
        return result
    pts = xyz[sel]
    if distance is None:
        distance = _default_distance(pts, float(min_extent))
    if not (distance > 0 and math.isfinite(distance)):
        raise InputError(f"The connectivity distance must be positive (got {distance}).")
    comp, ncomp = _cell_components(pts, float(distance))
    lo = np.full((ncomp, 3), np.inf)
    hi = np.full((ncomp, 3), -np.inf)
    np.minimum.at(lo, comp, pts)
    np.maximum.at(hi, comp, pts)
    extent = (hi - lo).max(axis=1)
    small = extent < min_extent
    move = sel[small[comp]]
    if len(move) == 0:
        return result
    ci = list(result.classes).index(int(clean_class))
    sc = result.scores[move].astype(np.float64)
    sc[:, ci] = -np.inf
    best = np.argmax(sc, axis=1)
    labels = result.labels.copy()
    labels[move] = np.asarray(result.classes, dtype=np.uint8)[best]
    conf = result.confidence.copy()
    others = np.delete(result.scores[move], ci, axis=1)
    if others.shape[1] >= 2:
        part = np.partition(others, -2, axis=1)
        conf[move] = np.clip(part[:, -1] - part[:, -2], 0, 1)
    else:
        conf[move] = 1.0
    return replace(result, labels=labels, confidence=conf,
                   n_reassigned=result.n_reassigned + int(len(move)))


# ---------------------------------------------------------------------------
# Whole clouds (LAS/LAZ)
# ---------------------------------------------------------------------------

def _usable(cloud) -> np.ndarray:
    """Points that take part: not noise (7, 18) and not withheld."""
    return ~noise_mask(cloud.classification, cloud.withheld)


def labels_from_polygons(xy: np.ndarray, polygons: Sequence, outside: int = -1) -> np.ndarray:
    """Class codes of points inside labelled polygons (seen from above).

    Parameters
    ----------
    xy : ndarray, shape (N, 2)
        Point coordinates in the polygons' CRS.
    polygons : sequence of (rings, code)
        ``rings`` is a list of ``(K, 2)`` arrays: the outer ring and its holes
        (even-odd rule, so holes are holes; rings may be closed or not).
        ``code`` is the class of the points inside.  Later polygons win
        where polygons overlap.
    outside : int
        The value of points in no polygon (default -1: unlabelled).

    Returns
    -------
    ndarray, shape (N,), int16

    Examples
    --------
    >>> sq = [np.array([[0, 0], [2, 0], [2, 2], [0, 2]])]
    >>> labels_from_polygons(np.array([[1, 1], [3, 1]]), [(sq, 5)]).tolist()
    [5, -1]
    """
    xy = np.asarray(xy, dtype=np.float64)
    out = np.full(len(xy), outside, dtype=np.int16)
    for rings, code in polygons:
        rings = [np.asarray(r, dtype=np.float64).reshape(-1, 2) for r in rings if len(r) >= 3]
        if not rings:
            continue
        allpts = np.vstack(rings)
        lo, hi = allpts.min(axis=0), allpts.max(axis=0)
        cand = np.flatnonzero((xy[:, 0] >= lo[0]) & (xy[:, 0] <= hi[0]) &
                              (xy[:, 1] >= lo[1]) & (xy[:, 1] <= hi[1]))
        if not len(cand):
            continue
        px, py = xy[cand, 0], xy[cand, 1]
        inside = np.zeros(len(cand), dtype=bool)
        for ring in rings:
            a = ring
            b = np.roll(ring, -1, axis=0)
            for (x1, y1), (x2, y2) in zip(a, b):
                if y1 == y2:
                    continue
                cross = (y1 > py) != (y2 > py)
                xint = x1 + (py - y1) * (x2 - x1) / (y2 - y1)
                inside ^= cross & (px < xint)
        out[cand[inside]] = int(code)
    return out


def train_from_files(paths: Sequence[str], classes: Sequence[int], scales: Sequence[float],
                     classifier="rf", max_points_per_class: int = 10000,
                     class_names: Optional[Sequence[str]] = None,
                     feature_set: str = "eigen",
                     max_neighbors: int = DEFAULT_MAX_NEIGHBORS, seed: int = 0,
                     cv_folds: int = 5, polygons: Optional[Sequence] = None,
                     progress=None, is_cancelled=None) -> MultiscaleModel:
    """Train on one or more labelled LAS/LAZ files (see :func:`train_from_clouds`).

    The training labels are the files' classification codes or, when
    ``polygons`` are given (see :func:`labels_from_polygons`, in the clouds'
    CRS), the codes of the polygons the points fall in; points outside every
    polygon are then unlabelled context.  Noise (7, 18) and withheld points
    are left out of the neighbourhoods and the samples.
    """
    from ._lasio import read_cloud

    mon = as_monitor(progress, is_cancelled)
    paths = [p for p in paths if p]
    if not paths:
        raise InputError("No training cloud was given. Choose a labelled .las/.laz file.")
    clouds, names = [], []
    for i, path in enumerate(paths):
        cloud = read_cloud(path, progress=mon.sub(0.2 * i / len(paths), 0.2 * (i + 1) / len(paths)))
        keep = _usable(cloud)
        xyz = cloud.xyz()
        if polygons is not None:
            labels = labels_from_polygons(xyz[:, :2] + cloud.origin[:2], polygons)
        else:
            labels = cloud.classification
        clouds.append((xyz[keep], labels[keep]))
        names.append(os.path.basename(path))
        del cloud, xyz
    return train_from_clouds(clouds, classes, scales, classifier=classifier,
                             max_points_per_class=max_points_per_class,
                             class_names=class_names, feature_set=feature_set,
                             max_neighbors=max_neighbors, seed=seed, cv_folds=cv_folds,
                             names=names, progress=mon.sub(0.2, 1.0))


@dataclass(frozen=True)
class CloudClassification:
    """What :func:`classify_cloud` did.

    Attributes
    ----------
    result : PointClassification
        Of the classified points (noise and withheld points excluded).
    classified : ndarray, shape (N,), bool
        Which points of the cloud were classified.
    counts : dict of int -> int
        Points per model class after cleaning.
    """

    result: PointClassification
    classified: np.ndarray
    counts: dict


def classify_cloud(cloud, model: MultiscaleModel, clean_class: Optional[int] = 2,
                   min_cluster_extent: float = 0.5, cluster_distance: Optional[float] = None,
                   core_spacing: float = 0.0, smoothing: Optional[float] = None,
                   progress=None, is_cancelled=None) -> CloudClassification:
    """Classify a :class:`~grove.core.PointCloud` in place with a multi-scale model.

    Sets the classification of every point (except noise 7/18 and withheld
    points, which keep their class and take no part) to the model's codes,
    and the float32 extra dimension ``Confidence`` (0 for the excluded points).

    Parameters
    ----------
    cloud : PointCloud
    model : MultiscaleModel
    clean_class : int or None
        Class whose connected clusters smaller than ``min_cluster_extent`` are
        reassigned to the best other class (default 2, ground; None: no
        cleaning).  See :func:`remove_small_clusters`.
    min_cluster_extent : float
        Metres (default 0.5; 0 turns cleaning off).
    cluster_distance : float, optional
        Connectivity distance (m); default automatic, see :func:`remove_small_clusters`.
    core_spacing : float
        0 (default): features at every point.  Otherwise the core points are a
        voxel-grid subsample at this spacing (m) and every point takes the
        scores of its nearest core point.
    smoothing : float, optional
        Cell (m) of :func:`smooth_scores` (default: the model's, 1 m; 0 off).
    progress, is_cancelled : callable, optional
    """
    from ._voxel import voxel_filter

    mon = as_monitor(progress, is_cancelled)
    use = _usable(cloud)
    if not use.any():
        raise InputError(
            "Every point is classified as noise (7, 18) or withheld, so there is nothing "
            "to classify. Reset the classification of the cloud first.")
    xyz = cloud.xyz()
    sub = xyz if use.all() else xyz[use]
    del xyz
    core = None
    if core_spacing and core_spacing > 0:
        core = voxel_filter(sub, core_spacing, origin=cloud.origin)
    res = classify_points(sub, model, progress=mon.sub(0.0, 0.9), core_idx=core,
                          smoothing=smoothing)
    if clean_class is not None and min_cluster_extent > 0 and int(clean_class) in res.classes:
        res = remove_small_clusters(sub, res, clean_class=int(clean_class),
                                    min_extent=float(min_cluster_extent),
                                    distance=cluster_distance)
    mon.step(0.95)
    codes = cloud.classification
    codes[use] = res.labels
    cloud.set_classification(codes)
    conf = np.zeros(cloud.n, dtype=np.float32)
    conf[use] = res.confidence
    cloud.set_extra_dimension(CONFIDENCE_DIMENSION, conf,
                              description="Multi-scale class confidence")
    counts = {int(c): int(np.sum(res.labels == c)) for c in res.classes}
    mon.report(1.0)
    return CloudClassification(result=res, classified=use, counts=counts)


# ---------------------------------------------------------------------------
# Model file
# ---------------------------------------------------------------------------

_LINEAR_KEYS = ("mean", "scale", "coef", "intercept")
_FOREST_KEYS = ("left", "right", "feature", "threshold", "value", "roots", "depth")


def _feature_block(model: MultiscaleModel) -> dict:
    return {
        "kind": "multiscale-dimensionality",
        "implementation": FEATURE_IMPLEMENTATION,
        "set": model.feature_set,
        "per_scale": list(FEATURE_SETS[model.feature_set]),
        "scales": [float(s) for s in model.scales],
        "scale_meaning": "ball diameter in metres (neighbours within s/2)",
        "max_neighbors": int(model.max_neighbors),
        "min_points": MIN_POINTS,
        "definition": ("eigenvalues l1>=l2>=l3 of the covariance of the neighbours, "
                       "p_i = l_i/(l1+l2+l3), spread = sqrt(l1+l2+l3)/(s/2); eigen: p1, p2, "
                       "p3, spread; proportions: p1, p2, p3; canupo: a = p1-p2, "
                       "b = 2(p2-p3); balls with < 3 points take the next smaller valid "
                       "scale; at most max_neighbors points or voxels of points per ball"),
        "columns": feature_names(model.scales, model.feature_set),
    }


def _canonical(obj) -> str:
    return json.dumps(obj, sort_keys=True, separators=(",", ":"), allow_nan=False)


def _checksum(doc: dict) -> str:
    core = {"format": doc["format"], "version": doc["version"], "features": doc["features"],
            "classes": [c["code"] for c in doc["classes"]], "classifier": doc["classifier"]}
    return hashlib.sha256(_canonical(core).encode("utf-8")).hexdigest()


def _jsonable(v):
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, (np.floating,)):
        return float(v)
    if isinstance(v, (np.integer,)):
        return int(v)
    if isinstance(v, dict):
        return {str(k): _jsonable(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_jsonable(x) for x in v]
    return v


def _npz_path(json_path: str) -> str:
    base = os.path.splitext(json_path)[0]
    return base + ".npz"


def save_model(model: MultiscaleModel, path: str) -> str:
    """Write a model to ``path`` (.json) and, for a forest, ``<stem>.npz`` beside it.

    Both are written atomically.  Returns the JSON path.
    """
    if not path:
        raise InputError("No model file was given. Choose a .json destination.")
    path = os.path.abspath(os.fspath(path))
    if not path.lower().endswith(".json"):
        raise InputError(f"The model file '{path}' must end in .json. Choose a .json file name.")
    check_output_folder(path)
    doc = {
        "format": MODEL_FORMAT,
        "version": MODEL_VERSION,
        "features": _feature_block(model),
        "classes": [{"code": int(c), "name": str(nm)}
                    for c, nm in zip(model.classes, model.class_names)],
    }
    p = model.params
    if model.classifier in ("lda", "svm"):
        clf = {"type": model.classifier}
        for k in _LINEAR_KEYS:
            clf[k] = np.asarray(p[k], dtype=np.float64).tolist()
        if model.classifier == "svm":
            clf["temperature"] = float(p["temperature"])
        if "shrinkage" in p:
            clf["shrinkage"] = float(p["shrinkage"])
        doc["classifier"] = clf
        npz = None
    else:
        npz = _npz_path(path)
        arrays = {k: np.asarray(p[k]) for k in _FOREST_KEYS}
        with atomic_output(npz) as tmp:
            with open(tmp, "wb") as fh:
                np.savez_compressed(fh, **arrays)
            with open(tmp, "rb") as fh:
                digest = hashlib.sha256(fh.read()).hexdigest()
        doc["classifier"] = {"type": "rf", "n_trees": int(len(p["roots"])),
                             "n_nodes": int(len(p["left"])), "depth": int(p["depth"]),
                             "arrays": {"file": os.path.basename(npz), "sha256": digest,
                                        "keys": list(_FOREST_KEYS)}}
    doc["checksum"] = _checksum(doc)
    doc["postprocess"] = {"smoothing": float(model.smoothing),
                          "smoothing_meaning": "cell (m) of the 3x3x3-cell mean of class "
                                               "probabilities when classifying; 0 = off"}
    doc["training"] = _jsonable(model.summary or {})
    with atomic_output(path) as tmp:
        with open(tmp, "w", encoding="utf-8") as fh:
            json.dump(doc, fh, indent=1, allow_nan=False)
            fh.write("\n")
    return path


def _bad(path, why, fix="Retrain it with grove:trainmultiscale, or use the original file."):
    return InputError(f"The model file '{path}' cannot be used: {why}. {fix}")


def load_model(path: str) -> MultiscaleModel:
    """Read and verify a model written by :func:`save_model`.

    Raises
    ------
    InputError
        When the file is missing, not JSON, not a Grove multi-scale model,
        of another format version or feature definition, edited or damaged
        (checksum), or its ``.npz`` is missing, altered or holds objects.
    """
    if not path:
        raise InputError("No model file was given. Choose a .json file made by grove:trainmultiscale.")
    path = os.path.abspath(os.fspath(path))
    if not os.path.isfile(path):
        raise InputError(
            f"The model file '{path}' does not exist. Train one with grove:trainmultiscale "
            "or check the path.")
    try:
        with open(path, encoding="utf-8") as fh:
            doc = json.load(fh)
    except UnicodeDecodeError:
        raise _bad(path, "it is not a text (JSON) file - Grove models are JSON, never pickle")
    except ValueError as exc:
        raise _bad(path, f"it is not valid JSON ({exc}); it may be truncated or edited")
    except OSError as exc:
        raise InputError(f"The model file '{path}' cannot be read ({exc}). Check its permissions.")
    if not isinstance(doc, dict) or doc.get("format") != MODEL_FORMAT:
        raise _bad(path, f"it is not a Grove multi-scale classifier (no \"format\": \"{MODEL_FORMAT}\")",
                   "Choose a .json model made by grove:trainmultiscale.")
    version = doc.get("version")
    if version != MODEL_VERSION:
        raise _bad(path, f"it has model format version {version!r}, and this Grove reads version "
                   f"{MODEL_VERSION}", "Retrain it with this Grove's grove:trainmultiscale "
                   "(or update Grove if the model is newer).")
    feats = doc.get("features")
    if not isinstance(feats, dict) or feats.get("kind") != "multiscale-dimensionality":
        raise _bad(path, "its feature definition is missing or of another kind")
    if feats.get("implementation") != FEATURE_IMPLEMENTATION or feats.get("set") not in FEATURE_SETS:
        raise _bad(path, f"it uses another feature set (set {feats.get('set')!r}, implementation "
                   f"{feats.get('implementation')!r}; this Grove computes "
                   f"{sorted(FEATURE_SETS)} implementation {FEATURE_IMPLEMENTATION})",
                   "Retrain it with this Grove's grove:trainmultiscale.")
    for key in ("classes", "classifier", "checksum"):
        if key not in doc:
            raise _bad(path, f"the entry \"{key}\" is missing; the file was edited or damaged")
    try:
        if doc["checksum"] != _checksum(doc):
            raise _bad(path, "its checksum does not match its content: the scales, classes or "
                       "classifier parameters were edited or damaged (only class names and "
                       "the training summary may be edited)")
    except (KeyError, TypeError, ValueError) as exc:
        if isinstance(exc, InputError):
            raise
        raise _bad(path, f"its structure is damaged ({exc})")
    try:
        scales = tuple(float(s) for s in feats["scales"])
        _check_scales(scales)
        classes = tuple(int(c["code"]) for c in doc["classes"])
        names = tuple(str(c.get("name", f"class {c['code']}")) for c in doc["classes"])
        clf = doc["classifier"]
        kind = clf["type"]
        feature_set = feats["set"]
        F = len(scales) * len(FEATURE_SETS[feature_set])
        C = len(classes)
        if C < 2 or len(set(classes)) != C or not all(0 <= c <= 255 for c in classes):
            raise ValueError("the class list is invalid")
        if kind in ("lda", "svm"):
            params = {k: np.asarray(clf[k], dtype=np.float64) for k in _LINEAR_KEYS}
            if params["coef"].shape != (C, F) or params["intercept"].shape != (C,) \
                    or params["mean"].shape != (F,) or params["scale"].shape != (F,):
                raise ValueError("the coefficient arrays do not match the scales and classes")
            if kind == "svm":
                params["temperature"] = np.float64(clf["temperature"])
            if not all(np.all(np.isfinite(v)) for v in params.values()):
                raise ValueError("some coefficients are not finite")
        elif kind == "rf":
            params = _load_forest(path, clf, C, F)
        else:
            raise ValueError(f"unknown classifier type {kind!r}")
        model = MultiscaleModel(
            scales=scales, classes=classes, class_names=names, classifier=kind, params=params,
            feature_set=feature_set, max_neighbors=int(feats["max_neighbors"]),
            smoothing=float((doc.get("postprocess") or {}).get("smoothing", DEFAULT_SMOOTHING)),
            summary=doc.get("training") or {}, version=MODEL_VERSION)
    except InputError:
        raise
    except (KeyError, TypeError, ValueError, IndexError) as exc:
        raise _bad(path, f"its content is damaged ({exc})")
    if model.max_neighbors < 8:
        raise _bad(path, "its feature parameters are out of range")
    if not (model.smoothing >= 0 and math.isfinite(model.smoothing)):
        raise _bad(path, f"its smoothing cell ({model.smoothing}) is not 0 or a positive number",
                   "Set \"postprocess\": {\"smoothing\": 1.0} in the file, or retrain.")
    return model


def _load_forest(path, clf, C, F) -> dict:
    arrays = clf.get("arrays") or {}
    npz = os.path.join(os.path.dirname(path), os.path.basename(str(arrays.get("file", ""))))
    if not os.path.isfile(npz):
        raise _bad(path, f"its random-forest arrays '{npz}' are missing",
                   "Keep the .npz file next to the .json file (same name), or retrain.")
    with open(npz, "rb") as fh:
        data = fh.read()
    if hashlib.sha256(data).hexdigest() != arrays.get("sha256"):
        raise _bad(path, f"its random-forest arrays '{npz}' do not match the model (SHA-256 "
                   "differs): they were replaced, edited or damaged",
                   "Use the .npz saved with this .json, or retrain.")
    try:
        with np.load(npz, allow_pickle=False) as z:
            p = {k: np.array(z[k]) for k in _FOREST_KEYS}
    except ValueError as exc:  # object arrays need pickle: refused
        raise _bad(path, f"its arrays file holds objects that would need pickle ({exc})")
    except Exception as exc:
        raise _bad(path, f"its arrays file cannot be read ({exc})")
    n = len(p["left"])
    if not (p["right"].shape == (n,) and p["feature"].shape == (n,) and p["threshold"].shape == (n,)
            and p["value"].shape == (n, C)):
        raise ValueError("the tree arrays have inconsistent shapes")
    for k in ("left", "right", "roots"):
        if p[k].size and (p[k].min() < 0 or p[k].max() >= n):
            raise ValueError("the tree arrays link outside the forest")
    if p["feature"].size and (p["feature"].min() < 0 or p["feature"].max() >= F):
        raise ValueError("the trees use features the scales do not provide")
    p["left"] = p["left"].astype(np.int64)
    p["right"] = p["right"].astype(np.int64)
    p["feature"] = p["feature"].astype(np.int64)
    p["roots"] = p["roots"].astype(np.int64)
    p["depth"] = np.int64(p["depth"])
    return p


from ._msreport import training_report_html, write_training_report  # noqa: E402
