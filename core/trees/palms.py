"""The palm inventory chain: ground, canopy height model, pouring.

Kattenborn et al. (2014) map single palms from a UAV photogrammetric cloud
in three steps, which :func:`palm_inventory` runs in memory with one
progress bar:

1. **Ground.**  Existing ground points (class 2) are used when the cloud
   has them; otherwise the ground is classified with the Cloth Simulation
   Filter (:func:`grove.core.classify_ground`); the palm heights are then
   measured against the cloth's terrain *checked* with the adaptive filter
   (``terrain_check``, below), because the cloth hangs metres below steep
   slopes.  With a trained multi-scale
   classifier (``model``) every point is classified instead (the paper's
   CANUPO-style classification), small isolated ground clusters are
   removed, and the surface is built from the palm class only, so that
   undergrowth and broadleaf trees do not become palms.
2. **Canopy height model** (:func:`grove.core.canopy_height_model`).
3. **Trees** by pouring with ray-based crown correction
   (:func:`grove.core.detect_trees`, palm defaults
   :data:`grove.core.PALM_PARAMS`: smoothing and windows scaled to the
   crown spacing estimated from the CHM; the DTM is passed so that the
   tree positions are not pulled downhill on slopes).

An optional voxel filter (0.1 m in the paper) first thins the cloud to one
point per voxel, which evens out the density of photogrammetric clouds and
speeds up every later step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Callable, Optional, Sequence, Tuple

import numpy as np

from ..classes import GROUND, NOISE_CLASSES, OFF_GROUND, PALM, parse_class_list
from ..classify.multiscale import classify_points, remove_small_clusters
from ..classify.voxel import voxel_filter
from ..errors import InputError
from ..ground.adaptive import AdaptiveGround
from ..ground.classify import classify_ground
from ..ground.csf import CSF
from ..io.las import PointCloud
from ..progress import as_monitor
from .chm import CanopyHeightModel, CanopyHeightParams, canopy_height_model, canopy_heights, terrain_on
from .pouring import PALM_PARAMS, PouringParams, TreeDetection, detect_trees

__all__ = ["PalmCanopy", "PalmInventoryParams", "PalmInventoryResult", "checked_ground", "palm_canopy",
           "palm_canopy_cloud", "palm_inventory", "palm_inventory_cloud", "palm_trees"]

#: Cloth simulation for clouds without ground: 2 m cloth (scene "relief")
#: and a 0.3 m class threshold.  On generated plantations 0.3 m gave a
#: lower DTM error (MAE 0.064 m against 0.075 m) and a higher mapping
#: accuracy (0.953 against 0.947) than CSF's usual 0.5 m, because ground
#: cover and shrub bases no longer lift the terrain under small trees.
CSF_RESOLUTION = 2.0
CSF_THRESHOLD = 0.3
#: The terrain check of the heights (``PalmInventoryParams.terrain_check``): an adaptive
#: ground point is kept when it lies at most CHECK_TOLERANCE + CHECK_SLOPE x d above the
#: cloth's ground nearby (:func:`checked_ground`, on a grid of CHECK_CELL, up to
#: CHECK_RADIUS); the heights' terrain is the cloth's, raised to the checked one where that
#: lies CHECK_RAMP[0] m above it or more (fully from CHECK_RAMP[1] m).  Chosen on the
#: tuning seeds (1-3) of unclassified family clouds: the steepest terrain kept is 39
#: degrees (the family's slopes reach 25), and crowns are at least 3.5 m high; below 0.3 m
#: the adaptive filter's ground cover would lift the terrain of flat plantations.
CHECK_SLOPE = 0.8
CHECK_TOLERANCE = 0.5
CHECK_RADIUS = 10.0
CHECK_CELL = 1.0
CHECK_RAMP = (0.3, 1.0)
#: GROUND_METHOD of grove:palminventory: 'csf' (the paper's cloth) or 'adaptive'
GROUND_METHODS = ("csf", "adaptive")


def ground_algorithm(method: str):
    """The ground algorithm of the palm inventory for clouds without ground points.

    ``'csf'``: the paper's cloth simulation (2 m cloth, scene relief, class
    threshold 0.3 m); ``'adaptive'``: :class:`~grove.core.ground.AdaptiveGround`
    with its defaults.
    """
    if method == "csf":
        return CSF(cloth_resolution=CSF_RESOLUTION, class_threshold=CSF_THRESHOLD)
    if method == "adaptive":
        return AdaptiveGround()
    raise InputError(f"Unknown ground method '{method}'; use 'csf' or 'adaptive'.")


@dataclass(frozen=True)
class PalmInventoryParams:
    """Parameters of :func:`palm_inventory`.

    Attributes
    ----------
    resolution : float
        Canopy height model cell size (m), default 0.25.
    voxel_size : float
        Voxel filter edge (m) before everything, default 0.1; 0 = off.
    pouring : PouringParams
        Tree detection parameters (default :data:`PALM_PARAMS`).
    exclude_classes : tuple of int
        Classes left out everywhere (default the noise classes 7, 18).
    ground_classes : tuple of int
        The ground classes: of the input cloud, and of the classifier's
        labels when a model is given (default 2).
    palm_classes : tuple of int
        The classifier's palm classes, the only ones that build the canopy
        surface when a model is given (default 5).
    min_cluster_extent : float
        With a classifier: ground clusters smaller than this (m) are
        reassigned (default 0.5 m, as in the paper).
    ground : CSF, AdaptiveGround or None
        The ground algorithm for clouds without ground points (``None``:
        :func:`ground_algorithm` of ``ground_method``).
    ground_method : {'csf', 'adaptive'}
        See :func:`ground_algorithm`.  Default ``'csf'``, the paper's cloth.
        On unclassified clouds of the plantation family neither is better
        everywhere: the cloth alone put the palm heights up to 15 m off on
        15-25° slopes (``terrain_check`` corrects them), the adaptive filter
        took a closed canopy of interlocking crowns for ground in one of 144
        validation scenes (MA 0.47 against 0.94; docs/accuracy.md).
    dtm_method : str
        'tin' (default) or 'idw'.
    ground_cell, ground_tolerance : float
        With a classifier: ground points more than ``ground_tolerance`` (m)
        above the lowest ground point of the surrounding 3 x 3 cells of
        ``ground_cell`` (m) are not used for the DTM (default 2 m, 1.5 m).
    terrain_check : bool
        When the cloth simulation classifies the ground (a cloud without
        ground points, ``ground_method='csf'``): measure the palm heights,
        and the canopy height model returned, against the cloth's terrain
        raised where the checked terrain (the cloth's ground points plus the
        adaptive filter's that agree with them, :func:`checked_ground`) lies
        0.3 m or more above it.  The palms are still found on the cloth's
        canopy height model, so their positions do not change; a top whose
        checked height is below the minimum height is dropped (bare ground
        under a hanging cloth).  Default True.  The cloth hangs below slopes
        of 15-25 degrees and put the heights 1-14 m off (mean |dh| per scene;
        28 of 60 tuning scenes above 0.5 m); checked, the worst tuning scene
        is 0.50 m, the worst of 144 validation scenes 0.73 m (14.7 m
        unchecked), the mapping accuracy rose in 37 of them and fell in none,
        and the chain takes 1.2-1.6 times as long (benchmarks/terrain_check.py).
    """

    resolution: float = 0.25
    voxel_size: float = 0.1
    pouring: PouringParams = PALM_PARAMS
    exclude_classes: Tuple[int, ...] = NOISE_CLASSES
    ground_classes: Tuple[int, ...] = (GROUND,)
    palm_classes: Tuple[int, ...] = (PALM,)
    min_cluster_extent: float = 0.5
    ground: object = None
    ground_method: str = "csf"
    dtm_method: str = "tin"
    ground_cell: float = 2.0
    ground_tolerance: float = 1.5
    terrain_check: bool = True

    def __post_init__(self):
        """Refuse unusable values (:class:`InputError` naming the parameter and the fix)."""
        if not (self.resolution > 0 and math.isfinite(self.resolution)):
            raise InputError(f"The resolution must be more than 0 m, e.g. 0.25 (got {self.resolution}).")
        if not (self.voxel_size >= 0 and math.isfinite(self.voxel_size)):
            raise InputError(f"The voxel size must be 0 (off) or more, e.g. 0.1 (got {self.voxel_size}).")
        for name in ("exclude_classes", "ground_classes", "palm_classes"):
            object.__setattr__(self, name, parse_class_list(getattr(self, name), name.replace("_", " ")))
        if not self.ground_classes:
            raise InputError("No ground class was given. Give at least one, for example '2'.")
        if not self.palm_classes:
            raise InputError("No palm class was given. Give the classifier's palm class, for example '5'.")
        if self.ground_method not in GROUND_METHODS:
            raise InputError(f"Unknown ground method '{self.ground_method}'; use 'csf' or 'adaptive'.")


@dataclass(frozen=True)
class PalmInventoryResult:
    """The result of :func:`palm_inventory`.

    Attributes
    ----------
    trees : TreeDetection
    chm : CanopyHeightModel
    ground_source : str
        ``'classes'`` (existing class 2), ``'csf'`` or ``'model'``.
    n_input, n_used : int
        Points in the input and after the voxel filter.
    labels : ndarray (n_used,), uint8
        The classes the chain worked with (ground 2; with a model its labels).
    kept : ndarray (n_used,), int64 or None
        Indices of the used points in the input (``None``: all points).
    notes : list of str
        Remarks for the user (e.g. a step that was skipped).
    terrain_checked : float
        With the terrain check: the share of the canopy height model's
        footprint where the checked terrain lies more than 1 m above the
        cloth's (where the cloth hung below the ground); NaN without it.
    terrain_dropped : int
        Tops found on the cloth's canopy heights whose checked height is
        below the minimum height (dropped).
    dropped_xy : ndarray of shape ``(terrain_dropped, 2)``
        Their positions (map coordinates; in the CRS's units from
        :func:`palm_inventory_cloud`, as the trees).

    ``labels`` and the trees' ``smoothed`` / ``top_smoothed`` are the
    cloth's, on which the palms were found.
    """

    trees: TreeDetection
    chm: CanopyHeightModel
    ground_source: str
    n_input: int
    n_used: int
    labels: np.ndarray
    kept: Optional[np.ndarray]
    notes: list = field(default_factory=list)
    terrain_checked: float = math.nan
    terrain_dropped: int = 0
    dropped_xy: np.ndarray = field(default_factory=lambda: np.zeros((0, 2)))

    def in_crs(self, units) -> "PalmInventoryResult":
        """The trees' positions and the CHM in the units of a CRS (``units``, from metres)."""
        if units.metric:
            return self
        return replace(self, trees=self.trees.in_crs(units), chm=self.chm.in_crs(units),
                       dropped_xy=self.dropped_xy / units.horizontal)


@dataclass(frozen=True)
class PalmCanopy:
    """What :func:`palm_canopy` hands to :func:`palm_trees`: steps 1-3 of the palm inventory.

    Attributes
    ----------
    chm : CanopyHeightModel
        On the ground the chain used (the cloth's with the terrain check).
    checked : CanopyHeightModel or None
        With the terrain check: the canopy heights on the checked terrain.
    terrain_check : bool
        Whether the terrain check ran (a cloth simulation on a cloud
        without ground classes).
    ground_source : str
        As :attr:`PalmInventoryResult.ground_source`.
    n_input, n_used : int
    labels : ndarray (n_used,), uint8, or None
    kept : ndarray (n_used,), int64, or None
        As in :class:`PalmInventoryResult` (None once written to a file and
        read back).
    notes : tuple of str
    """

    chm: CanopyHeightModel
    checked: Optional[CanopyHeightModel]
    terrain_check: bool
    ground_source: str
    n_input: int
    n_used: int
    labels: Optional[np.ndarray] = None
    kept: Optional[np.ndarray] = None
    notes: tuple = ()


def checked_ground(xyz: np.ndarray, cloth: np.ndarray, adaptive: np.ndarray,
                   slope: float = CHECK_SLOPE, tolerance: float = CHECK_TOLERANCE,
                   radius: float = CHECK_RADIUS, cell: float = CHECK_CELL) -> np.ndarray:
    """The cloth's ground points plus the adaptive filter's that agree with them.

    The two filters fail in opposite ways.  The cloth (CSF) misses ground
    but rarely takes anything else for it: on steep slopes it hangs below
    the terrain and touches only the lowest ground.  The adaptive filter
    follows slopes but, under a closed canopy, can take low crowns for
    ground.  An adaptive ground point is kept when it lies at most
    ``tolerance + slope * d`` above the cloth's ground nearby: terrain may
    rise that steeply, a crown rises faster.  The bound is computed on a
    grid of ``cell`` metres: each cell's lowest cloth ground point, and
    ``d`` the chamfer distance between cell centres (steps to the 8
    neighbours, ``cell`` or ``sqrt(2) cell`` long) over at most
    ``radius / cell`` steps; so ``d`` is exact to about a cell, and a point
    with no cloth ground point within that many steps is kept.  The work is
    a few passes over the grid.

    Parameters
    ----------
    xyz : ndarray of shape ``(N, 3)``
        Coordinates (m).
    cloth, adaptive : ndarray of bool, shape ``(N,)``
        Ground points of the cloth simulation and of the adaptive filter.
    slope : float
        Steepest terrain (rise over run) between a kept point and the cloth's ground.
    tolerance : float
        Height (m) allowed on top.
    radius : float
        Cloth ground points more than this (m, in cell steps) away do not
        bound a point; a point with none within it is kept.
    cell : float
        Grid of the bound (m).

    Returns
    -------
    ndarray of bool, shape ``(N,)``

    Examples
    --------
    >>> import numpy as np
    >>> xyz = np.array([[0, 0, 0.0], [5, 0, 3.0], [5, 1, 8.0], [40, 0, 20.0]])
    >>> cloth = np.array([True, False, False, False])
    >>> checked_ground(xyz, cloth, np.array([False, True, True, True])).tolist()
    [True, True, False, True]
    """
    xyz = np.asarray(xyz, dtype=np.float64)
    cloth = np.asarray(cloth, dtype=bool)
    extra = np.asarray(adaptive, dtype=bool) & ~cloth
    if not extra.any() or not cloth.any():
        return cloth | extra
    x0, y0 = xyz[:, 0].min(), xyz[:, 1].min()
    ix = np.floor((xyz[:, 0] - x0) / cell).astype(np.int64)
    iy = np.floor((xyz[:, 1] - y0) / cell).astype(np.int64)
    H, W = int(iy.max()) + 1, int(ix.max()) + 1
    bound = _cell_lows(ix[cloth], iy[cloth], xyz[cloth, 2], (H, W))
    step, diag = slope * cell, slope * cell * math.sqrt(2.0)
    for _ in range(max(1, int(round(radius / cell)))):
        p = np.pad(bound, 1, constant_values=np.inf)
        new = bound.copy()
        for dy in (-1, 0, 1):
            for dx in (-1, 0, 1):
                if dy or dx:
                    np.minimum(new, p[1 + dy:1 + dy + H, 1 + dx:1 + dx + W] + (diag if dy and dx else step),
                               out=new)
        bound = new
    ok = xyz[extra, 2] <= bound[iy[extra], ix[extra]] + tolerance
    out = cloth.copy()
    out[np.flatnonzero(extra)[ok]] = True
    return out


def _high_ground(xyz, ground, cell, tolerance):
    """Ground points more than ``tolerance`` above the lowest ground nearby.

    The lowest ground point of each cell of ``cell`` metres, minimum-filtered
    over the 3 x 3 neighbouring cells, is the local floor.  Returns a
    boolean mask of shape ``(N,)``.
    """
    from scipy import ndimage

    out = np.zeros(len(xyz), dtype=bool)
    idx = np.flatnonzero(ground)
    if len(idx) < 10 or cell <= 0:
        return out
    g = xyz[idx]
    ix = np.floor((g[:, 0] - g[:, 0].min()) / cell).astype(np.int64)
    iy = np.floor((g[:, 1] - g[:, 1].min()) / cell).astype(np.int64)
    shape = (int(iy.max()) + 1, int(ix.max()) + 1)
    floor = ndimage.minimum_filter(_cell_lows(ix, iy, g[:, 2], shape), size=3, mode="nearest")
    out[idx] = g[:, 2] > floor[iy, ix] + tolerance
    return out


def _cell_lows(ix, iy, z, shape):
    """The lowest ``z`` of each cell ``(iy, ix)`` of a grid of ``shape`` (``inf`` where empty)."""
    key = iy * shape[1] + ix
    order = np.lexsort((z, key))                   # per cell, its lowest point first
    ks = key[order]
    first = np.r_[True, ks[1:] != ks[:-1]]
    lows = np.full(shape[0] * shape[1], np.inf)
    lows[ks[first]] = z[order[first]]
    return lows.reshape(shape)


def palm_inventory(xyz: np.ndarray, classification: np.ndarray,
                   params: PalmInventoryParams = PalmInventoryParams(),
                   origin=(0.0, 0.0, 0.0), model=None, progress=None, is_cancelled=None,
                   on_step: Optional[Callable[[str], None]] = None,
                   withheld: Optional[np.ndarray] = None,
                   anchor: Optional[Sequence[float]] = None) -> PalmInventoryResult:
    """Palms (positions, heights, crowns) from a UAV point cloud.

    Parameters
    ----------
    xyz : ndarray of shape ``(N, 3)``, float64
        Coordinates relative to ``origin`` (``PointCloud.xyz()``).
    classification : ndarray of shape ``(N,)``
        Existing class codes (0 when unclassified).
    params : PalmInventoryParams
    origin : sequence of 3 floats
    model : object, optional
        A trained multi-scale classifier (:func:`grove.core.load_model`).
    progress, is_cancelled : callable, optional
    on_step : callable, optional
        Called with the name of each step as it starts.
    withheld : ndarray of bool, shape ``(N,)``, optional
        Points left out before anything else (the LAS withheld flag).
    anchor : sequence of 3 floats, optional
        The smallest x, y, z (metres, absolute) of the estate that the
        cloud is a tile of: a cloth simulation lays its cloth on the
        estate's lattice (see :func:`grove.core.ground.classify_cloud`).

    Returns
    -------
    PalmInventoryResult
        :func:`palm_trees` of :func:`palm_canopy`.

    Raises
    ------
    InputError
        An empty cloud, every point excluded, no palm class among the
        classifier's labels.
    """
    mon = as_monitor(progress, is_cancelled)
    canopy = palm_canopy(xyz, classification, params, origin=origin, model=model,
                         progress=mon.sub(0.0, 0.8), on_step=on_step, withheld=withheld, anchor=anchor)
    result = palm_trees(canopy, params, progress=mon.sub(0.8, 1.0), on_step=on_step)
    mon.report(1.0)
    return result


def palm_canopy(xyz: np.ndarray, classification: np.ndarray,
                params: PalmInventoryParams = PalmInventoryParams(),
                origin=(0.0, 0.0, 0.0), model=None, progress=None, is_cancelled=None,
                on_step: Optional[Callable[[str], None]] = None,
                withheld: Optional[np.ndarray] = None,
                anchor: Optional[Sequence[float]] = None) -> PalmCanopy:
    """Steps 1-3 of :func:`palm_inventory`: voxel filter, ground, canopy height model.

    The parameters are :func:`palm_inventory`'s (``params.pouring`` is not
    used).  :func:`palm_trees` finds the palms on the result; the tiles
    (:func:`grove.core.tiles.palm_inventory_tiles`) compute the canopies of
    several tiles while the estate's crown scale is being set.

    Returns
    -------
    PalmCanopy

    Raises
    ------
    InputError
        As :func:`palm_inventory`.
    """
    mon = as_monitor(progress, is_cancelled)
    step = on_step or (lambda name: None)
    xyz = np.asarray(xyz, dtype=np.float64)
    cls = np.asarray(classification).astype(np.uint8, copy=False)
    n_input = len(xyz)
    if n_input == 0:
        raise InputError.of("no_points")
    notes = []
    origin = np.asarray(origin, dtype=np.float64)
    present = None
    if withheld is not None and np.any(withheld):
        present = np.flatnonzero(~np.asarray(withheld, dtype=bool))
        xyz, cls = xyz[present], cls[present]
        if len(xyz) == 0:
            raise InputError.of("all_noise")

    # 1. voxel filter -------------------------------------------------------------------
    kept = None
    if params.voxel_size and params.voxel_size > 0:
        step("Voxel filter")
        kept = voxel_filter(xyz, params.voxel_size, progress=mon.sub(0.0, 0.1), origin=origin)
        if len(kept) == len(xyz):
            kept = None
        else:
            xyz = xyz[kept]
            cls = cls[kept]
    if present is not None:
        kept = present if kept is None else present[kept]
    mon.step(0.1)

    # 2. ground (and classes) -----------------------------------------------------------
    excluded = np.isin(cls, np.asarray(params.exclude_classes, dtype=np.uint8))
    ground_codes = np.asarray(params.ground_classes, dtype=np.uint8)
    palm_codes = np.asarray(params.palm_classes, dtype=np.uint8)
    dsm_classes = None
    height_ground = None          # the terrain check's ground, when it differs from the cloth's
    check = False
    if model is not None:
        step("Classification")
        sub = mon.sub(0.1, 0.6875)
        inc = ~excluded
        res = classify_points(xyz[inc] if not inc.all() else xyz, model,
                                   progress=sub.sub(0.0, 0.9))
        if params.min_cluster_extent > 0:
            res = remove_small_clusters(xyz[inc] if not inc.all() else xyz, res,
                                             clean_class=int(ground_codes[0]),
                                             min_extent=params.min_cluster_extent)
        labels = cls.copy()
        labels[inc] = np.asarray(res.labels, dtype=np.uint8)
        # Misclassified "ground" on crowns would lift the DTM: drop ground points far
        # above the local lowest ground (they keep no class: neither DTM nor DSM).
        high = _high_ground(xyz, np.isin(labels, ground_codes) & ~excluded, params.ground_cell,
                            params.ground_tolerance)
        labels[high] = OFF_GROUND
        ground_source = "model"
        if not np.any(np.isin(labels, palm_codes) & ~excluded):
            codes = ", ".join(str(c) for c in params.palm_classes)
            raise InputError(
                f"The classifier found no palm points (class {codes}) in this cloud. Check that "
                f"the model was trained on palms (class {codes}) or set PALM_CLASSES to the "
                "model's palm class, or leave MODEL empty.")
        dsm_classes = tuple(params.palm_classes)
    elif np.any(np.isin(cls, ground_codes) & ~excluded):
        step("Ground: existing class 2")
        labels = cls
        ground_source = "classes"
    else:
        algorithm = params.ground if params.ground is not None else ground_algorithm(params.ground_method)
        step("Ground: cloth simulation" if isinstance(algorithm, CSF) else "Ground: adaptive filter")
        inc = ~excluded
        if not inc.any():
            raise InputError.of("all_noise")
        check = params.terrain_check and isinstance(algorithm, CSF)
        pts = xyz[inc] if not inc.all() else xyz
        gres = classify_ground(pts, algorithm, progress=mon.sub(0.1, 0.6 if check else 0.6875),
                               is_cancelled=is_cancelled, origin=origin, anchor=anchor)
        cloth = np.asarray(gres.ground, dtype=bool)
        labels = cls.copy()
        labels[inc] = np.where(cloth, ground_codes[0], OFF_GROUND)
        ground_source = "csf" if isinstance(algorithm, CSF) else "adaptive"
        if check:
            step("Heights: terrain check")
            ares = classify_ground(pts, AdaptiveGround(), progress=mon.sub(0.6, 0.6875),
                                   is_cancelled=is_cancelled, origin=origin)
            checked = checked_ground(pts, cloth, np.asarray(ares.ground, dtype=bool))
            del ares
            if checked.sum() > cloth.sum():
                height_ground = np.zeros(len(xyz), dtype=bool)
                height_ground[inc] = checked
            del pts, checked
    mon.step(0.6875)

    # 3. canopy height model ------------------------------------------------------------
    step("Canopy height model")
    chm_params = CanopyHeightParams(resolution=params.resolution, ground_classes=tuple(params.ground_classes),
                                    exclude_classes=tuple(params.exclude_classes),
                                    dsm_classes=dsm_classes, dtm_method=params.dtm_method)
    two = height_ground is not None
    chm = canopy_height_model(xyz, labels, chm_params, origin=origin,
                              progress=mon.sub(0.6875, 0.875 if two else 1.0))
    checked_chm = None
    if two:
        checked_chm = _checked_model(chm, terrain_on(chm, xyz, height_ground, chm_params, origin,
                                                     progress=mon.sub(0.875, 1.0)))
        del height_ground
    mon.report(1.0)
    return PalmCanopy(chm=chm, checked=checked_chm, terrain_check=check, ground_source=ground_source,
                      n_input=n_input, n_used=len(xyz), labels=labels, kept=kept, notes=tuple(notes))


def palm_trees(canopy: PalmCanopy, params: PalmInventoryParams = PalmInventoryParams(),
               progress=None, is_cancelled=None,
               on_step: Optional[Callable[[str], None]] = None) -> PalmInventoryResult:
    """Step 4 of :func:`palm_inventory`: the palms on a :func:`palm_canopy`, by pouring.

    ``params.pouring`` sets the detection (the palm defaults, or a fixed
    crown scale handed to every tile of an estate).  With the terrain check
    the tops found on the cloth's canopy heights get their heights on the
    checked ones, and those below the minimum height are dropped.

    Returns
    -------
    PalmInventoryResult
        Its ``labels`` and ``kept`` are the canopy's (``None`` for a canopy
        read back from a file).
    """
    mon = as_monitor(progress, is_cancelled)
    step = on_step or (lambda name: None)
    chm, checked_chm = canopy.chm, canopy.checked
    step("Tree detection (pouring)")
    # the DTM lets the positions ignore the slope (tops on CHM + DTM)
    trees = detect_trees(chm.chm, chm.grid, params.pouring, progress=mon.sub(0.0, 1.0),
                         dtm=chm.dtm)
    share, dropped = math.nan, np.zeros((0, 2))
    if canopy.terrain_check:
        share = 0.0
        if checked_chm is not None:
            # found on the cloth's canopy heights, measured against the checked terrain
            with np.errstate(invalid="ignore"):
                lifted = checked_chm.dtm > chm.dtm + 1.0
            share = float(np.count_nonzero(lifted)) / max(int(np.count_nonzero(chm.footprint)), 1)
            trees = _heights_on(trees, checked_chm.chm)
            high = trees.height >= params.pouring.min_height
            dropped = np.column_stack([trees.x[~high], trees.y[~high]])
            trees = _drop_trees(trees, high)
            chm = checked_chm
    mon.report(1.0)
    return PalmInventoryResult(trees=trees, chm=chm, ground_source=canopy.ground_source,
                               n_input=canopy.n_input, n_used=canopy.n_used, labels=canopy.labels,
                               kept=canopy.kept, notes=list(canopy.notes), terrain_checked=share,
                               terrain_dropped=len(dropped), dropped_xy=dropped)


def _checked_model(chm: CanopyHeightModel, checked_dtm: np.ndarray) -> CanopyHeightModel:
    """``chm`` on the cloth's terrain raised towards ``checked_dtm`` (:data:`CHECK_RAMP`).

    The raise is ``diff * w`` with ``diff`` the checked terrain above the cloth's and the
    weight ``w`` rising linearly from 0 at ``CHECK_RAMP[0]`` to 1 at ``CHECK_RAMP[1]``.
    """
    lo, hi = CHECK_RAMP
    with np.errstate(invalid="ignore"):
        diff = checked_dtm.astype(np.float64) - chm.dtm
        dtm = np.where(np.isfinite(diff), chm.dtm + diff * np.clip((diff - lo) / (hi - lo), 0.0, 1.0),
                       chm.dtm)
    dtm = dtm.astype(np.float32)
    return replace(chm, dtm=dtm, chm=canopy_heights(chm.dsm, dtm, chm.footprint))


def _heights_on(trees: TreeDetection, chm: np.ndarray) -> TreeDetection:
    """``trees`` with each height the highest cell of ``chm`` within its crown segment
    (the cell under the top where the segment has none)."""
    from .pouring import _label_max

    n = len(trees)
    if n == 0:
        return trees
    h = _label_max(np.where(np.isfinite(chm), chm, -np.inf), trees.segments, n)
    g = trees.grid
    col = np.clip(np.floor((trees.x - g.xmin) / g.cell).astype(np.int64), 0, g.width - 1)
    row = np.clip(np.floor((g.ymax - trees.y) / g.cell).astype(np.int64), 0, g.height - 1)
    at_top = chm[row, col].astype(np.float64)
    h = np.where(np.isfinite(h), h, at_top)
    return replace(trees, height=np.where(np.isfinite(h), h, trees.height))


def _drop_trees(trees: TreeDetection, keep: np.ndarray) -> TreeDetection:
    """The trees ``keep`` (bool, shape ``(n,)``), renumbered 1..m in their order."""
    keep = np.asarray(keep, dtype=bool)
    if keep.all():
        return trees
    lut = np.zeros(len(trees) + 1, dtype=np.int32)
    lut[1:][keep] = np.arange(1, int(keep.sum()) + 1, dtype=np.int32)
    return replace(trees, tree_id=np.arange(1, int(keep.sum()) + 1, dtype=np.int32),
                   gap=None if trees.gap is None else trees.gap[keep],
                   x=trees.x[keep], y=trees.y[keep], height=trees.height[keep],
                   top_smoothed=trees.top_smoothed[keep], crown_area=trees.crown_area[keep],
                   crown_diameter=trees.crown_diameter[keep], crowns=trees.crowns[keep],
                   radii=trees.radii[keep], corrected=trees.corrected[keep],
                   segments=lut[trees.segments])


def palm_inventory_cloud(cloud: PointCloud, params: PalmInventoryParams = PalmInventoryParams(),
                         model=None, progress=None, is_cancelled=None,
                         on_step: Optional[Callable[[str], None]] = None,
                         anchor: Optional[Sequence[float]] = None) -> PalmInventoryResult:
    """:func:`palm_inventory` of a whole cloud, its trees and CHM in the units of its CRS.

    Withheld points are left out before anything else.  The chain runs
    in metres (a cloud in feet is converted on the way in); the trees'
    positions and the CHM's grid and heights are given back in the CRS's
    units, their attributes (height, crown area and diameter) in metres.
    """
    units = cloud.units
    xyz, origin = cloud.xyz_metres()
    result = palm_inventory(xyz, cloud.classification, params, origin=origin, model=model,
                            progress=progress, is_cancelled=is_cancelled, on_step=on_step,
                            withheld=cloud.withheld, anchor=anchor)
    return result.in_crs(units)


def palm_canopy_cloud(cloud: PointCloud, params: PalmInventoryParams = PalmInventoryParams(),
                      model=None, progress=None, is_cancelled=None,
                      on_step: Optional[Callable[[str], None]] = None,
                      anchor: Optional[Sequence[float]] = None) -> PalmCanopy:
    """:func:`palm_canopy` of a whole cloud, in metres (as :func:`palm_inventory_cloud`).

    ``palm_trees(palm_canopy_cloud(cloud, p), p).in_crs(cloud.units)`` is
    ``palm_inventory_cloud(cloud, p)``.
    """
    xyz, origin = cloud.xyz_metres()
    return palm_canopy(xyz, cloud.classification, params, origin=origin, model=model,
                       progress=progress, is_cancelled=is_cancelled, on_step=on_step,
                       withheld=cloud.withheld, anchor=anchor)
