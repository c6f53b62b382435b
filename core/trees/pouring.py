"""Individual tree detection by pouring with ray-based crown correction.

This follows the TreesVis pouring algorithm (Weinacker et al. 2004; Koch,
Heyder & Weinacker 2006) as used for oil palms by Kattenborn et al. (2014):

0. **Crown scale** (:func:`estimate_crown_scale`).  The dominant crown
   spacing ``s`` of the scene is estimated from the CHM itself: the
   spacing ``sqrt(canopy area / N)`` of the ``N`` local maxima (the highest
   within ``1.5 sigma``) of the CHM smoothed with a Gaussian of
   ``sigma = kappa s`` — a fixed point, found
   on a geometric ladder of sigmas on a 0.5 m copy of the CHM.  Across
   plantations and forests one maximum per crown appears at sigma of
   0.16-0.2 times the crown spacing (below, arches, branches and noise
   add maxima; above, neighbours merge), so ``kappa = 0.18``.  The
   spacing's dependence on height, ``s(h)``, is a line through the median
   crown sizes (square root of the segment areas) of the maxima in five
   height classes.
1. **Smoothing.**  The canopy height model (CHM) is smoothed with a
   Gaussian whose window of ``smoothing_window`` metres spans ±3 σ, i.e.
   ``sigma = smoothing_window / 6``, whatever the CHM's cell size;
   ``smoothing_window = 0`` (the palm default) means automatic:
   ``sigma = smoothing_scale * s``.  With ``smoothing_choices`` (the palm
   default) the scale is chosen per scene among several, by how well the
   trees found cover the canopy (:func:`coverage_score`).  The value used is
   reported (``TreeDetection.smoothing_window_used``).  Nodata cells do
   not pull the smoothed surface down (normalised convolution).
2. **Sources.**  Every local maximum at or above ``min_height`` of the
   smoothed CHM is a tree top.  A plateau (connected cells of equal height
   with no higher neighbour) is one top at its centre; a flat with an exit
   drains through the exit.
3. **Pouring.**  Each cell belongs to the top its steepest-ascent path
   (slope to the 8 neighbours, diagonals at distance √2) reaches; this is
   the same as pouring water (upside down) from each top downhill until it
   meets the surrounding minima and saddles.  Cells below ``min_height``
   belong to no tree.  Computed for all cells at once by pointer jumping.
4. **Noise maxima.**  A top that is not the highest smoothed cell within
   its top window (``top_window * s(h)`` at its height ``h``, as lidR's
   ``lmf(ws = f(h))``, or a fixed ``top_radius``), or rises less than
   ``min_prominence`` above the saddle to a higher neighbouring segment,
   or lies closer than ``merge_distance`` to a higher top with a saddle
   shallower than ``merge_prominence``, is merged into its neighbour
   across the highest saddle (saddles processed from the highest down with
   a union-find: 0-dimensional persistence).  With ``shape_merge`` (palms)
   a top less than ``shape_merge_prominence`` above its saddle is also
   merged when the union still looks like one crown: an area of at most
   ``shape_merge * s**2`` and an elongation (square root of the ratio of
   its second moments) of at most ``max_elongation``.  The arches of one
   palm are sectors of a round crown; two neighbours are an elongated
   pair.  With ``fragment_area``, a small crown whose top lies near a
   higher, larger one joins it (the fronds of a low palm that rise above
   ``min_height`` around a centre below it).  Rounding noise, flat tops and
   small bumps (a frond, a branch) do not split a crown.
   With ``marker_scale`` (the default; palms 0.28) the crowns are also marked by **blobs**:
   the maxima of the scale-normalised Laplacian of Gaussian
   ``-sigma_L^2 (nabla^2 G * CHM)`` at ``sigma_L = marker_scale * s`` (about
   the crown radius over sqrt 2, which integrates a whole crown, central
   pit or spear included, into one blob).  No merge of two groups that each
   hold a marker is made, by prominence, top window or shape: two blobs are
   two crowns, however round their union and however shallow their saddle.
   This keeps touching crowns apart when the crown spacing was
   overestimated (interlocking crowns), where the shape rule alone merges
   several palms, and keeps a young palm whose top rises only centimetres
   above the skirt of a taller neighbour.
   The tree's position is the centroid of its cells within ``top_depth`` of
   its top on the smoothed surface — the CHM, or the surface model
   ``CHM + DTM`` when a DTM is given, so that a slope does not pull the
   tops downhill (a palm's centre rather than one arch).
   With ``gap_distance`` (palms) each area of canopy that is still far from
   every tree (a gap, as :func:`coverage_score` counts them at 0.7 ``s``)
   gets a tree at its own top: a short palm beside much taller ones, whose
   top the smoothing and the markers lose.
5. **Ray correction.**  From each top ``n_rays`` rays run outwards over the
   smoothed CHM until they leave the tree's segment, reach
   ``max_crown_radius``, or cross a saddle: where the profile, having
   descended, rises again by more than ``saddle_rise`` the ray is cut at the
   saddle (a leak along a saddle into the next crown).  A border point is
   then corrected to the median radius of its four neighbouring rays when
   its radius deviates by more than ``radius_tolerance`` (a fraction of the
   tree's median radius) both from its neighbours and from the tree's
   median radius, or when the angle at the border point between its two
   neighbouring border points is sharper than ``min_border_angle``.  The
   corrected border points form the crown polygon.

Outputs per tree: the top position (sub-pixel, on the smoothed CHM), the
height (maximum of the *unsmoothed* CHM within the crown), the crown
polygon, its area and its equivalent diameter ``2 sqrt(area / pi)``; per
scene the smoothing used and the crown scale.

Everything is vectorised over cells and rays (the merges loop in Python over
candidate saddles only); a 16-million-cell CHM runs in seconds and a few
hundred MB.

Defaults.  ``grove:palminventory`` (:data:`PALM_PARAMS`) is automatic:
chosen by the worst case over the tuning seeds of the plantation family
(five crown shapes, 30-1000 points/m², touching and separated crowns,
slopes, undergrowth, gaps, holes, broadleaf trees).  ``grove:pouringtrees``
(:class:`PouringParams`) keeps its fixed 2.75 m / 1.75 m / 0.5 m: on the
conifer plots (NEON, MixedConifer) the automatic variant
(:data:`AUTO_PARAMS`) was no better, and the palm rules (shape merging)
merge small conifers into their neighbours.  Since 0.1.0 it marks crowns with
blob markers at 0.18 s and makes a tree of a marker without a top (0.6 s):
chosen on the tuning plots and generated forests by the worst margin over
lidR's ``lmf(ws = 3)`` (the UAS clips' narrow conifers, 0.80 -> 0.94 recall;
docs/accuracy.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Optional, Tuple

import numpy as np

from ..errors import InputError
from ..io.crs import Units
from ..io.crs import units as crs_units
from ..io.raster import GridSpec, read_height_grid
from ..progress import as_monitor
from .lattice import planting_lattice

__all__ = [
    "PouringParams",
    "PALM_PARAMS",
    "CrownScale",
    "estimate_crown_scale",
    "blob_markers",
    "coverage_score",
    "parse_smoothing_choices",
    "format_smoothing_choices",
    "TreeDetection",
    "smooth_chm",
    "smoothing_sigma",
    "resolve_params",
    "FIXED_PARAMS",
    "AUTO_PARAMS",
    "FIXED_PALM_PARAMS",
    "pour",
    "detect_trees",
    "detect_trees_raster",
    "correct_rays",
]

# 8-neighbourhood: (drow, dcol)
_OFFSETS = ((-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1))
#: at most this many smoothing choices (``PouringParams.smoothing_choices``; each finds its
#: tops once more)
_MAX_CHOICES = 8


def parse_smoothing_choices(spec) -> Tuple[float, ...]:
    """``PouringParams.smoothing_choices`` from a comma list such as ``"0.09, 0.1, 0.11, 0.12"``.

    Parameters
    ----------
    spec : str or sequence of float
        Empty (or None): no choice, ``smoothing_scale`` alone.  ``PouringParams``
        passes its ``smoothing_choices`` through this, so a list or an array
        becomes the sorted tuple of floats.

    Returns
    -------
    tuple of float
        Sorted and unique.

    Raises
    ------
    InputError
        For an item that is not a number in (0, 1], or more than 8 items.

    Examples
    --------
    >>> parse_smoothing_choices("0.12, 0.1,0.1")
    (0.1, 0.12)
    """
    if spec is None:
        return ()
    if isinstance(spec, str):
        items = [t.strip() for t in spec.replace(";", ",").split(",") if t.strip()]
    else:
        try:
            items = list(spec)
        except TypeError:
            items = [spec]
    out = set()
    for t in items:
        try:
            k = float(t)
        except (TypeError, ValueError):
            k = math.nan
        if not 0 < k <= 1:
            raise InputError(
                f"SMOOTHING_CHOICES: {t!r} is not a fraction of the crown spacing in (0, 1]. "
                "Give a comma list such as 0.09, 0.1, 0.11, 0.12, or leave it empty to use "
                "SMOOTHING_SCALE alone.")
        out.add(k)
    if len(out) > _MAX_CHOICES:
        raise InputError(f"SMOOTHING_CHOICES has {len(out)} values; give at most {_MAX_CHOICES} "
                         "(each one finds the tops once more).")
    return tuple(sorted(out))


def format_smoothing_choices(choices) -> str:
    """The comma list of :func:`parse_smoothing_choices`, e.g. ``"0.09, 0.1, 0.11, 0.12"``."""
    return ", ".join(f"{k:g}" for k in choices)


@dataclass(frozen=True)
class PouringParams:
    """Parameters of :func:`detect_trees`.

    The defaults are the generic ones of ``grove:pouringtrees`` (forests
    and mixed stands); :data:`PALM_PARAMS` holds the palm-plantation
    defaults of ``grove:palminventory``.  Both scale themselves to the
    scene through the crown spacing estimated from the CHM
    (:func:`estimate_crown_scale`): the palms' smoothing, windows and
    markers, the generic defaults' markers (their smoothing and top window
    are fixed lengths).

    Attributes
    ----------
    smoothing_window : float
        Gaussian window in metres; it spans ±3 σ, so ``sigma = smoothing_window / 6``
        (m), the same smoothing at every cell size.  0: automatic, ``sigma =
        smoothing_scale * s`` with ``s`` the crown spacing (the palm default).
        A window of one cell or less: no smoothing.  Default 2.75 m (σ =
        0.46 m, 11 px at 0.25 m): on the conifer plots the automatic smoothing
        was no better (see the module notes).  (Up to Grove 0.1.0's
        development this was ``smoothing_size`` in pixels, which smoothed a
        0.5 m CHM twice and a 1 m CHM four times as much: mapping accuracy
        on the real plots fell from 0.28 / 0.68 / 0.80 (NEON / MixedConifer /
        UAS recall) at 0.25 m to 0.11 / 0.24 / 0.29 at 1 m.)
    smoothing_scale : float
        Automatic smoothing sigma as a fraction of the crown spacing
        (default 0.08; palms 0.12).
    smoothing_choices : tuple of float
        Automatic smoothing only: candidate values of ``smoothing_scale``.
        The trees are detected at ``smoothing_scale`` and at each, and the
        candidate whose trees cover the canopy best (:func:`coverage_score`:
        the fewest canopy areas far from every tree, and pairs of trees too
        close for two crowns; ties go to the candidate nearest
        ``smoothing_scale``) replaces ``smoothing_scale`` when its score is
        lower by 20 % or more (in a poor scene every scale leaves many
        gaps, and small differences are noise).  The choice needs an
        estimated crown spacing (12 maxima or more) and is
        kept in the result's crown scale (``CrownScale.smoothing_scale``),
        so a crown scale handed on (tiles) hands it on too.  Default ``()``,
        ``smoothing_scale`` alone; palms ``(0.09, 0.10, 0.11, 0.12)``: no one
        scale suits every plantation (crowns much wider than their spacing
        want less smoothing than mixed stands), and the choice needs no
        reference trees.  Chosen on 759 tuning scenes of the plantation
        family and validated on fresh seeds (docs/accuracy.md); each
        candidate finds its tops once more (the crowns are drawn only for
        the scale kept).
    scale_kappa : float
        The crown spacing is the spacing of the maxima at the smoothing
        ``scale_kappa * spacing`` (default 0.18; see :func:`estimate_crown_scale`).
    default_spacing : float
        Crown spacing (m) assumed when the CHM has too few maxima to
        estimate it (fewer than 12), default 6 (palms 9, a usual planting
        spacing).
    min_height : float
        Lowest tree top and crown cell (m), default 3.5.
    max_crown_radius : float
        Longest ray (m), default 7; 0: automatic (the crown spacing, at
        least 3 m).
    n_rays : int
        Rays per tree, default 32.
    top_window : float
        A top must be the highest smoothed cell within ``top_window * s(h)``
        metres, ``s(h)`` the crown spacing at the top's height ``h``
        (palms 0.25).  0 (default): use ``top_radius``.
    top_radius : float
        Fixed top window radius (m) when ``top_window`` is 0; 0 = off.
    min_prominence : float
        A top must rise at least this much (m) above the saddle to any
        higher neighbouring crown, default 0.5 (palms 0.1).
    merge_distance, merge_prominence : float
        Tops closer than ``merge_distance`` (m) to a higher top are merged
        into it unless the saddle between them is deeper than
        ``merge_prominence`` (m).  Default 0 (off) and 2 m.
    shape_merge : float
        Largest crown area, in units of ``s**2``, up to which a top less
        than ``shape_merge_prominence`` above its saddle is merged into its
        higher neighbour when the union is round (``max_elongation``).
        ``s`` is taken at the higher top's height, ``s(h)``.  Default 0 (off);
        palms 1.4.
    max_elongation : float
        Largest elongation of a merged crown (default 1.5).
    shape_merge_prominence : float
        Deepest saddle (m below the lower top) that a shape merge crosses
        (default 2).
    fragment_area, fragment_distance : float
        A crown smaller than ``fragment_area * s**2`` whose top lies within
        ``fragment_distance * s`` of a higher, larger crown's top is a
        fragment of it (the fronds of a low palm that rise above
        ``min_height`` around a centre below it) and joins it.  Default 0
        (off); palms 0.35 and 0.6.
    marker_scale : float
        Blob markers: sigma of the scale-normalised Laplacian of Gaussian as
        a fraction of the crown spacing ``s``; a top-window or shape merge of
        two groups that each hold one of its maxima is refused.  Default 0.18
        (0 = off); palms 0.28 (see :func:`blob_markers`).
    min_top_distance : float
        Two tops closer than ``min_top_distance * s(h)`` (``h`` the lower
        top's smoothed height) are one tree, the lower joining the higher,
        even when both hold a blob marker: the two blobs of one wide crown.
        Default 0 (off); palms 0.35.
    orphan_distance, orphan_drop : float
        A blob marker that lies farther than ``orphan_distance * s`` from
        every top, where the smoothed CHM is more than ``orphan_drop`` (m)
        below the top of the segment that holds it, becomes the top of a
        tree of its own, and that segment is shared between its tops by
        distance: a lower crown on the flank of a taller one, whose smoothed
        surface has no maximum of its own.  Needs ``marker_scale``.  Default
        0.6 (0 = off) and 1 m, as for palms.
    gap_distance : float
        Gap tops (a fraction of the crown spacing ``s``, default 0 = off;
        palms 0.7): after the tops are found (and the smoothing chosen), each
        connected area of canopy farther than ``gap_distance * s`` from every
        tree and of at least 0.02 ``s**2`` (a gap of
        :func:`coverage_score`) gets a tree at its highest cell of the
        lightly smoothed CHM (sigma 0.03 ``s``), when that cell is the highest
        within 0.2 ``s`` and lies 0.5 ``s`` inside the raster: a short palm
        beside much taller ones, whose top the smoothing and the markers
        lose.  It is placed at the centroid of the cells within 0.35 ``s``
        and 1.5 m below its top.  Needs a crown spacing estimated from 12
        maxima or more (not an assumed one).
    top_depth : float
        The position of a tree is the centroid of its crown cells within this
        height (m) below its smoothed top, default 0.5 (palms 0.75).  0: the
        highest cell.
    low_top_depth : float
        Low crowns (m, default 0 = off; palms 0.5): the smoothing lowers the peak of a small
        crown, so one whose top reaches ``min_height`` can have no smoothed cell above it.
        A second pour from ``min_height - low_top_depth`` adds each of its tops that lies
        outside every crown of the first, with its part of the second segment outside them,
        when the unsmoothed CHM there reaches ``min_height``.  The crowns of the first pour
        are left as they are.
    saddle_rise : float
        Rise (m) after a descent along a ray that marks a saddle, default 0.5.
    radius_tolerance : float
        Relative deviation of a ray from its neighbours and from the tree's
        median radius beyond which it is corrected, default 0.35.
    min_border_angle : float
        Border angles (degrees) sharper than this are corrected, default 60.
    ray_correction : bool
        Apply the saddle cut and the ray corrections (default True).  Without,
        the polygon follows the first exit of each ray from the segment.
    crown_scale : CrownScale, optional
        A crown scale to use instead of the estimate from this CHM (for
        example :func:`estimate_crown_scale` of a larger area).  The tiled
        palm inventory hands the estate's scale to every tile, so that the
        smoothing and the windows agree on both sides of every seam.
    """

    smoothing_window: float = 2.75
    smoothing_scale: float = 0.08
    smoothing_choices: Tuple[float, ...] = ()
    scale_kappa: float = 0.18
    default_spacing: float = 6.0
    min_height: float = 3.5
    max_crown_radius: float = 7.0
    n_rays: int = 32
    top_window: float = 0.0
    top_radius: float = 1.75
    min_prominence: float = 0.5
    merge_distance: float = 0.0
    merge_prominence: float = 2.0
    shape_merge: float = 0.0
    max_elongation: float = 1.5
    shape_merge_prominence: float = 2.0
    fragment_area: float = 0.0
    fragment_distance: float = 0.5
    marker_scale: float = 0.18
    min_top_distance: float = 0.0
    orphan_distance: float = 0.6
    orphan_drop: float = 1.0
    gap_distance: float = 0.0
    top_depth: float = 0.5
    low_top_depth: float = 0.0
    saddle_rise: float = 0.5
    radius_tolerance: float = 0.35
    min_border_angle: float = 60.0
    ray_correction: bool = True
    crown_scale: Optional["CrownScale"] = None

    def __post_init__(self):
        """Refuse unusable values (:class:`InputError` naming the parameter and the fix)."""
        # the sorted tuple of floats, or InputError naming SMOOTHING_CHOICES
        object.__setattr__(self, "smoothing_choices", parse_smoothing_choices(self.smoothing_choices))
        checks = [
            (self.smoothing_window >= 0 and math.isfinite(self.smoothing_window),
             "SMOOTHING_SIZE must be 0 (automatic) or a window in metres, e.g. 2.75"),
            (0 < self.smoothing_scale <= 1,
             "SMOOTHING_SCALE must be a fraction of the crown spacing in (0, 1], e.g. 0.08"),
            (0.05 <= self.scale_kappa <= 0.5,
             "SCALE_KAPPA must be in 0.05-0.5, e.g. 0.18"),
            (self.crown_scale is None or isinstance(self.crown_scale, CrownScale),
             "crown_scale must be None (estimate it) or a CrownScale"),
            (self.default_spacing > 0 and math.isfinite(self.default_spacing),
             "DEFAULT_SPACING must be a positive number of metres, e.g. 6"),
            (math.isfinite(self.min_height), "MIN_HEIGHT must be a number of metres, e.g. 3.5"),
            (self.max_crown_radius >= 0 and math.isfinite(self.max_crown_radius),
             "MAX_CROWN_RADIUS must be 0 (automatic) or a positive number of metres, e.g. 7"),
            (3 <= self.n_rays <= 720, "N_RAYS must be between 3 and 720, e.g. 32"),
            (0 <= self.top_window <= 2,
             "TOP_WINDOW must be 0 (use TOP_RADIUS) or a fraction of the crown spacing up "
             "to 2, e.g. 0.25"),
            (self.top_radius >= 0, "TOP_RADIUS must not be negative (0 = off)"),
            (self.min_prominence >= 0, "MIN_PROMINENCE must not be negative"),
            (self.merge_distance >= 0 and self.merge_prominence >= 0,
             "MERGE_DISTANCE and MERGE_PROMINENCE must not be negative"),
            (0 <= self.shape_merge <= 10,
             "SHAPE_MERGE must be 0 (off) or a crown area in units of the squared spacing "
             "up to 10, e.g. 1.4"),
            (self.max_elongation >= 1, "MAX_ELONGATION must be at least 1, e.g. 1.5"),
            (self.shape_merge_prominence >= 0, "SHAPE_MERGE_PROMINENCE must not be negative"),
            (0 <= self.fragment_area <= 2 and 0 <= self.fragment_distance <= 2,
             "FRAGMENT_AREA and FRAGMENT_DISTANCE must be in 0-2 (units of the crown spacing; "
             "0 = off), e.g. 0.25 and 0.5"),
            (0 <= self.marker_scale <= 1,
             "MARKER_SCALE must be 0 (off) or a fraction of the crown spacing up to 1, e.g. 0.28"),
            (0 <= self.min_top_distance <= 1,
             "MIN_TOP_DISTANCE must be 0 (off) or a fraction of the crown spacing up to 1, e.g. 0.35"),
            (0 <= self.orphan_distance <= 2,
             "ORPHAN_DISTANCE must be 0 (off) or a fraction of the crown spacing up to 2, e.g. 0.6"),
            (self.orphan_drop >= 0 and math.isfinite(self.orphan_drop),
             "ORPHAN_DROP must be a non-negative number of metres, e.g. 1"),
            (0 <= self.gap_distance <= 2,
             "GAP_DISTANCE must be 0 (off) or a fraction of the crown spacing up to 2, e.g. 0.7"),
            (self.top_depth >= 0, "TOP_DEPTH must not be negative"),
            (self.low_top_depth == 0 or (0 < self.low_top_depth < self.min_height),
             "LOW_TOP_DEPTH must be 0 (off) or a number of metres under MIN_HEIGHT, e.g. 0.5"),
            (self.saddle_rise > 0, "SADDLE_RISE must be a positive number of metres, e.g. 0.5"),
            (self.radius_tolerance > 0, "RADIUS_TOLERANCE must be positive, e.g. 0.35"),
            (0 <= self.min_border_angle < 180, "MIN_BORDER_ANGLE must be in 0-180 degrees, e.g. 60"),
        ]
        for ok, msg in checks:
            if not ok:
                raise InputError(msg + ".")

    @property
    def automatic(self) -> bool:
        """Whether the detection needs the crown scale of the scene."""
        return (self.smoothing_window == 0 or self.top_window > 0 or self.shape_merge > 0
                or self.max_crown_radius == 0 or self.fragment_area > 0 or self.marker_scale > 0
                or self.gap_distance > 0)


#: Defaults for palm plantations (``grove:palminventory``), chosen on the
#: tuning seeds of the plantation family by the worst case: automatic
#: smoothing of 0.12 crown spacings, a top window of 0.25 spacings,
#: prominence 0.03 m (noise only), the maxima of one crown (frond arches, a
#: flat top) merged when their union is round (elongation <= 1.5) and at
#: most 1.4 s(h)² (s at the top's height), fragments of low crowns
#: (< 0.35 s²) joined to a higher crown within 0.6 s, and the position from
#: the top 0.75 m (on CHM + DTM when palm_inventory passes the DTM).  Round 2
#: added blob markers at 0.28 s: window and shape merges between two marked
#: crowns are refused (worst case over the tuning scenes 0.57 -> 0.75, where
#: interlocking crowns made the crown spacing 20 % too large); since session
#: 13 the prominence merge refuses them too (docs/accuracy.md).  Since session 19 the
#: smoothing is chosen per scene among 0.09-0.12 spacings (``smoothing_choices``): 0.12 unless
#: another covers the canopy with 20 % fewer gaps and split crowns (validation seeds 116-118:
#: 10 of 240 scenes up, none down; the independent palms' worst 0.951 -> 0.959).  Since
#: session 20 the gaps that remain (canopy farther than 0.7 spacings from every palm) get a
#: palm of their own (``gap_distance``).
PALM_PARAMS = PouringParams(smoothing_window=0.0, smoothing_scale=0.12, default_spacing=9.0,
                            top_window=0.25, min_prominence=0.03, shape_merge=1.4,
                            max_elongation=1.5, shape_merge_prominence=2.0, fragment_area=0.35,
                            fragment_distance=0.6, marker_scale=0.28, min_top_distance=0.35,
                            orphan_distance=0.6, top_depth=0.75, low_top_depth=0.5,
                            smoothing_choices=(0.09, 0.10, 0.11, 0.12), gap_distance=0.7)

#: The generic defaults with everything automatic (``SMOOTHING_SIZE = 0``), chosen on
#: four NEON plots and the UAS clips; on MixedConifer they were worse than the fixed ones.
AUTO_PARAMS = PouringParams(smoothing_window=0.0, smoothing_scale=0.08, top_window=0.25,
                            min_prominence=0.5, marker_scale=0.0, orphan_distance=0.0)
#: The defaults before the crown scale (fixed smoothing and windows, no markers), for comparison.
FIXED_PARAMS = PouringParams(smoothing_window=2.75, top_window=0.0, top_radius=1.75,
                             marker_scale=0.0, orphan_distance=0.0)
FIXED_PALM_PARAMS = PouringParams(smoothing_window=5.0, top_window=0.0, top_radius=1.5,
                                  min_prominence=0.1, merge_distance=4.0, merge_prominence=2.0,
                                  top_depth=0.5, marker_scale=0.0, orphan_distance=0.0)


@dataclass(frozen=True)
class CrownScale:
    """The crown scale of a canopy height model (:func:`estimate_crown_scale`).

    Attributes
    ----------
    spacing : float
        Dominant crown spacing ``s`` (m): ``sqrt(canopy_area / n_maxima)``.
        NaN when the CHM has fewer than 12 maxima.
    probe_sigma : float
        Gaussian sigma (m) of the smoothing at which the maxima were
        counted (``kappa * spacing`` at the fixed point).
    n_maxima : int
    canopy_area : float
        Area (m²) of the cells at or above the minimum height.
    intercept, slope : float
        Spacing at height ``h``: ``intercept + slope * h`` (m), clipped to
        half and twice ``spacing`` (:meth:`spacing_at`).
    first_spacing : float
        The spacing of the smoothed maxima before the blob check (equal to
        ``spacing`` when the check was off or kept it).
    lattice_spacing : float
        ``sqrt`` of the area per planting position of the planting grid
        (:func:`~grove.core.trees.lattice.planting_lattice`), NaN when the
        canopy shows no grid.
    smoothing_scale : float
        The smoothing scale a detection with ``PouringParams.smoothing_choices``
        used on this canopy (a fraction of ``spacing``): ``smoothing_scale``
        itself when no choice covered the canopy better, NaN when no choice
        was made.  A detection with ``smoothing_choices`` that is
        handed this scale (``PouringParams.crown_scale``) uses it and does
        not choose again.
    """

    spacing: float
    probe_sigma: float
    n_maxima: int
    canopy_area: float
    intercept: float
    slope: float
    first_spacing: float = math.nan
    lattice_spacing: float = math.nan
    smoothing_scale: float = math.nan

    @classmethod
    def from_dict(cls, fields: dict) -> "CrownScale":
        """The scale from ``dataclasses.asdict`` of one (read back from JSON, say).

        Every NaN becomes ``math.nan``, the object :func:`estimate_crown_scale`
        uses, so that the reloaded scale compares equal to the original (NaN
        is not equal to itself, but a field holding the same object is).
        """
        return cls(**{k: (math.nan if isinstance(v, float) and v != v else v)
                      for k, v in fields.items()})

    @property
    def valid(self) -> bool:
        return bool(math.isfinite(self.spacing) and self.spacing > 0)

    @property
    def estimated(self) -> bool:
        """Whether the spacing was estimated from enough maxima (12 or more), not assumed
        (``default_spacing``): the smoothing choice and the gap tops need that."""
        return self.valid and self.n_maxima >= _SCALE_MIN_MAXIMA

    def spacing_at(self, h) -> np.ndarray:
        """Crown spacing (m) at heights ``h`` (array of any shape)."""
        h = np.asarray(h, dtype=np.float64)
        if not self.valid:
            return np.full(h.shape, np.nan)
        return np.clip(self.intercept + self.slope * h, 0.5 * self.spacing, 2.0 * self.spacing)


@dataclass(frozen=True)
class TreeDetection:
    """The result of :func:`detect_trees` (``n`` trees, ``R`` rays).

    Attributes
    ----------
    tree_id : ndarray (n,), int32
        1..n, ordered north to south, then west to east.
    x, y : ndarray (n,), float64
        Top positions (map coordinates).
    height : ndarray (n,), float64
        Highest unsmoothed CHM cell within the crown (m).
    top_smoothed : ndarray (n,), float64
        Height of the top on the smoothed CHM (m).
    crown_area : ndarray (n,), float64
        Area of the crown polygon (m²).
    crown_diameter : ndarray (n,), float64
        ``2 sqrt(crown_area / pi)`` (m).
    crowns : ndarray (n, R, 2), float64
        Crown polygon vertices (map x, y), counter-clockwise from east.
    radii : ndarray (n, R), float64
        Corrected ray lengths (m).
    corrected : ndarray (n, R), bool
        Which rays the correction changed (saddle cuts included).
    segments : ndarray (H, W), int32
        Crown id per cell (0 = none): the pouring segment clipped to the
        corrected crown polygon.
    smoothed : ndarray (H, W), float32
        The smoothed CHM (NaN = nodata).
    grid : GridSpec
    n_merged : int
        Maxima merged into a higher neighbour (prominence).
    n_markers : int
        Blob markers found (0 when ``marker_scale`` is off).
    n_orphans : int
        Trees whose top is a blob marker without a smoothed maximum near it
        (``orphan_distance``).
    gap : ndarray (n,), bool, or None
        Which trees were added in gaps of the canopy (``gap_distance``); None
        for a detection made without this field.
    n_gaps : int
        How many (property).
    smoothing_window_used : float
        The Gaussian window (m, ``sigma = smoothing_window_used / 6``) that
        was used: ``SMOOTHING_USED`` of the algorithms.
    crown_scale : CrownScale or None
        The crown scale estimated from the CHM (None when nothing was
        automatic).
    """

    tree_id: np.ndarray
    x: np.ndarray
    y: np.ndarray
    height: np.ndarray
    top_smoothed: np.ndarray
    crown_area: np.ndarray
    crown_diameter: np.ndarray
    crowns: np.ndarray
    radii: np.ndarray
    corrected: np.ndarray
    segments: np.ndarray
    smoothed: np.ndarray
    grid: GridSpec
    n_merged: int = 0
    n_markers: int = 0
    smoothing_window_used: float = 0.0
    crown_scale: Optional[CrownScale] = None
    n_orphans: int = 0
    gap: Optional[np.ndarray] = None

    def __len__(self) -> int:
        return len(self.tree_id)

    @property
    def n_gaps(self) -> int:
        """Trees added in gaps of the canopy (``gap.sum()``)."""
        return 0 if self.gap is None else int(np.count_nonzero(self.gap))

    def in_crs(self, units: Units) -> "TreeDetection":
        """Trees detected in metres, placed in the coordinates of a CRS.

        Positions, crown vertices and the grid are converted; heights,
        areas, diameters and radii stay in metres.
        """
        if units.metric:
            return self
        f = 1.0 / units.horizontal
        return replace(self, x=self.x * f, y=self.y * f, crowns=self.crowns * f,
                       grid=units.grid_from_metres(self.grid))


def smoothing_sigma(smoothing_size: float) -> float:
    """Gaussian sigma (pixels) of a window of ``smoothing_size`` pixels (±3 σ)."""
    return float(smoothing_size) / 6.0 if smoothing_size > 1 else 0.0


def smooth_chm(chm: np.ndarray, smoothing_size: float) -> np.ndarray:
    """Gaussian-smooth a CHM without letting nodata pull it down.

    Parameters
    ----------
    chm : ndarray of shape ``(H, W)``
        NaN = nodata.
    smoothing_size : float
        Window in pixels; ``sigma = smoothing_size / 6`` (truncated at 3 σ).

    Returns
    -------
    ndarray of shape ``(H, W)``, float32, NaN where ``chm`` is NaN.
    """
    from scipy import ndimage

    chm = np.asarray(chm, dtype=np.float32)
    valid = np.isfinite(chm)
    sigma = smoothing_sigma(smoothing_size)
    if sigma <= 0:
        return np.where(valid, chm, np.nan).astype(np.float32)
    filled = np.where(valid, chm, 0).astype(np.float32)
    num = ndimage.gaussian_filter(filled, sigma, mode="nearest", truncate=3.0)
    del filled
    if valid.all():
        return num
    den = ndimage.gaussian_filter(valid.astype(np.float32), sigma, mode="nearest", truncate=3.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        num /= den
    num[~valid] = np.nan
    return num


_SCALE_CELL = 0.5          # the crown scale is estimated on a copy of about this cell size (m)
_SCALE_MAX_CELLS = 600_000  # ... and on at most about this many cells (tiles of a large CHM)
_SCALE_TILE = 256
_SIGMA_LADDER = 0.25 * 2.0 ** (np.arange(0, 41) / 8.0)   # 0.25-8 m in eighth octaves
_SCALE_WINDOW = 1.5        # a counted maximum is the highest within 1.5 sigma
_SCALE_MIN_MAXIMA = 12     # fewer maxima (a few crowns) say nothing about the scene's scale
_SCALE_MAX_SIGMA = 2.5     # a fixed point beyond this sigma (crown spacing ~14 m) is a collapse
_SCALE_FALLBACK_SIGMA = 0.83  # ... then the maxima are counted at this sigma (20 px at 0.25 m)
_SCALE_STABLE_STEPS = 4    # with the blob check: a fixed point is stable when the count holds
_SCALE_STABLE_RATIO = 0.7  # ... at 70 % or more over half an octave (4 ladder steps) above it
#: the spacing is at least this times the median distance between neighbouring maxima: on a
#: triangular grid a closed canopy gives sqrt(A / N) = 0.93 x the planting distance, so 0.9
#: leaves it alone, while crowns with ground between them (young palms whose fronds lie
#: below the minimum height, separated crowns) get about the planting distance
_SCALE_NN_FACTOR = 0.9
_BLOB_WINDOW = 1.5         # a blob marker is the highest response within this many sigmas
_BLOB_ITERATIONS = 6       # the blob check: at most this many steps of s = sqrt(A / N_blobs)
_BLOB_TOLERANCE = 0.02     # ... until s changes by at most 2 %
_BLOB_RANGE = (0.7, 0.87)  # ... and it is used only 13-30 % below the first estimate
#: a planting lattice raises the spacing to its area per position when that is at most this
#: factor above it (a larger grid is ignored); it never lowers it (crowns wider than the grid,
#: where they interlock, need the larger scale)
_LATTICE_MAX_RAISE = 1.5
#: where the first search found no grid at or below 1.5 s, the grid is searched again from these
#: multiples of s (the first spacing of young palms is that of their fronds: a 9 m grid lies
#: beyond the first search's 2 s) ...
_LATTICE_WIDER = (2.0, 4.0)
#: ... and a grid is a candidate only when its shortest vector is longer than this times s (a
#: grid's second shell lies at about 2 s; chosen on the plantation family's seeds 104-106)
_LATTICE_FAR = 2.5
#: ... and used when the blob markers at its scale number this many per grid position over the
#: canopy's support (one per palm, some missing; the fronds give several per position)
_LATTICE_BLOBS = (0.5, 1.25)


def _block_mean(chm, f):
    """Nodata-aware mean of ``f x f`` blocks (float32, NaN where a block is empty)."""
    if f <= 1:
        return np.asarray(chm, dtype=np.float32)
    H, W = chm.shape
    h2, w2 = H // f * f, W // f * f
    c = np.asarray(chm[:h2, :w2], dtype=np.float32).reshape(h2 // f, f, w2 // f, f)
    v = np.isfinite(c)
    tot = np.where(v, c, 0).sum(axis=(1, 3), dtype=np.float64)
    n = v.sum(axis=(1, 3))
    with np.errstate(invalid="ignore", divide="ignore"):
        out = (tot / n).astype(np.float32)
    out[n == 0] = np.nan
    return out


def _scale_tiles(c):
    """The estimation tiles of a (coarse) CHM: all of it, or a regular subset of tiles."""
    H, W = c.shape
    if H * W <= _SCALE_MAX_CELLS:
        return [c]
    t = _SCALE_TILE
    rows, cols = range(0, H - t // 2, t), range(0, W - t // 2, t)
    cand = [(r, q) for r in rows for q in cols]
    step = max(1, int(math.ceil(len(cand) * t * t / _SCALE_MAX_CELLS)))
    return [c[r:r + t, q:q + t] for k, (r, q) in enumerate(cand) if k % step == 0]


def _maxima(s, min_height, window_px=0.0, count_only=False):
    """Local maxima at or above min_height that are the highest within ``window_px``.

    Returns row, column (int arrays) and height of each maximum (8-neighbourhood,
    a plateau counted once); with ``count_only`` just their number.
    """
    from scipy import ndimage

    v = np.where(np.isfinite(s), s, -np.inf)
    mx = ndimage.maximum_filter(v, size=3, mode="constant", cval=-np.inf)
    peak = (v >= mx) & (v >= min_height)
    if window_px > 1.5:
        # the highest within the disc: the disc holds the 3 x 3 neighbourhood, so only the
        # 3 x 3 maxima are tested (gathered discs instead of a full disc filter; the same cells)
        pr, pc = np.nonzero(peak)
        if len(pr):
            higher = _window_suppressed(v, pr, pc, v[pr, pc].astype(np.float64), window_px)
            peak[pr[higher], pc[higher]] = False
    lab, n = ndimage.label(peak, structure=np.ones((3, 3), bool))
    if count_only:
        return int(n)
    if n == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0)
    idx = np.arange(1, n + 1)
    rc = np.asarray(ndimage.center_of_mass(peak, lab, idx)).reshape(-1, 2)
    r = np.clip(np.round(rc[:, 0]).astype(np.int64), 0, s.shape[0] - 1)
    q = np.clip(np.round(rc[:, 1]).astype(np.int64), 0, s.shape[1] - 1)
    return r, q, np.asarray(ndimage.maximum(v, lab, idx), dtype=np.float64)


def _scaled(f, *values):
    """``values`` times ``f`` (the spacing and its height line raised together)."""
    return tuple(v * f for v in values)


def _neighbour_distance(smoothed, sigma_px, min_height, cell):
    """Median distance (m) from each maximum of the tiles smoothed at ``sigma_px`` to its nearest
    neighbour (0: too few maxima)."""
    from scipy.spatial import cKDTree

    d = []
    for t in smoothed:
        r, q, _h = _maxima(t, min_height, _SCALE_WINDOW * sigma_px)
        if len(r) >= 2:
            pts = np.column_stack([r, q]).astype(np.float64)
            d.append(cKDTree(pts).query(pts, k=2)[0][:, 1] * cell)
    if not d or sum(len(x) for x in d) < _SCALE_MIN_MAXIMA:
        return 0.0
    return float(np.median(np.concatenate(d)))


def estimate_crown_scale(chm: np.ndarray, grid: GridSpec, min_height: float = 3.5,
                         kappa: float = 0.18, progress=None, is_cancelled=None,
                         blob_scale: float = 0.0, lattice: bool = True) -> CrownScale:
    """The dominant crown spacing of a CHM, and how it changes with height.

    At a Gaussian smoothing of sigma, the CHM has ``N(sigma)`` local maxima
    at or above ``min_height`` that are the highest within ``1.5 sigma``, over
    the canopy area ``A``; their spacing is ``s(sigma) = sqrt(A / N(sigma))``.  Below the crown scale, frond
    arches, branches and noise add maxima; above it, neighbouring crowns
    merge.  Across plantations (5-12 m crowns, 6-10 m spacing, five crown
    shapes) and conifer stands one maximum per crown appears near
    ``sigma = 0.16-0.2 s``, so the crown spacing is the fixed point
    ``sigma = kappa s(sigma)``: the first sigma of the ladder (eighth
    octaves from 0.25 m, walked up from 0.5 m, then bisected) at which
    ``kappa s(sigma)`` falls to sigma.  (A second crossing, at much larger
    sigma when whole stands merge, is ignored.)  Interlocking crowns whose
    maxima thin out as fast as sigma grows may have no crossing before the
    count collapses (none below sigma = 2.5 m); the spacing is then that of
    the maxima at sigma = 0.83 m (the former palm smoothing).

    The estimate runs on a copy of the CHM of about 0.5 m cells, and for a
    large raster on a regular subset of its 128 m tiles (about 600 000
    cells, 15 ha, in all), so it costs a few smoothings of a small raster.  The
    height relation is a line through the median crown size (square root
    of the pouring segment's area) of the maxima in five height classes,
    scaled so that its median is ``s`` (a negative slope is set to 0).

    With ``blob_scale`` the spacing is then checked against the crown
    blobs (:func:`blob_markers` at ``blob_scale * s``): ``s`` is replaced by
    the fixed point of ``s = sqrt(A / N_blobs(blob_scale * s))`` when that
    lies 13-30 % below the first estimate.  Where crowns interlock,
    smoothed maxima vanish faster than crowns (the first estimate comes out
    15-30 % too large) while the blobs still count about one per crown; a
    smaller difference is left alone (the blobs of big crowns next to small
    ones), a larger one is a runaway to ever smaller blobs.

    Last, ``s`` is raised to 0.9 times the median distance between
    neighbouring maxima when that is larger: where ground shows between
    the crowns (young palms whose fronds lie below ``min_height``,
    separated crowns) the canopy area under-counts the planting distance,
    while a closed canopy on a triangular grid gives ``sqrt(A / N)`` = 0.93
    times it and is left alone.

    Last of all, where the canopy shows a planting grid
    (:func:`~grove.core.trees.lattice.planting_lattice`: peaks of the CHM's
    autocorrelation), ``s`` is raised to the grid's ``sqrt(area per
    position)`` when that is larger, and only when it is at most 1.5 times
    ``s`` (a larger grid is ignored).  Under a closed
    canopy ``sqrt(A / N)`` is exactly that area, so this is the same
    quantity measured where no crown can hide it: young palms whose fronds
    lie below ``min_height``, crowns that show as several maxima.  It never
    lowers ``s`` (crowns wider than the grid need the larger scale).

    With ``blob_scale``, where the first search found no grid at or below
    1.5 ``s``, the grid is searched again from 2 and 4 times ``s``, and a
    grid far above ``s`` (its shortest vector longer than 2.5 ``s``) is used
    when the blob markers at its scale number 0.5-1.25 per grid position
    over the canopy's support (:func:`_wider_lattice`); ``s`` is then the
    grid's spacing at every height.  Young palms, whose star of fronds
    stands apart from its neighbours over a lower centre, give a first ``s``
    of their fronds (1.3-3 m on 8-10 m grids), and a search around it never
    reaches the grid.  This runs for ``grove:pouringtrees`` as well (its
    markers are on by default); on the generated forests and the real plots
    it changed nothing.

    Parameters
    ----------
    chm : ndarray of shape ``grid.shape``
        Canopy height (m), NaN = nodata.
    grid : GridSpec
    min_height : float
    kappa : float
    progress, is_cancelled : callable, optional
    blob_scale : float
        0 (default): no blob check.
    lattice : bool
        Use the planting grid when there is one (default).

    Returns
    -------
    CrownScale
        ``spacing`` NaN when there are fewer than 12 maxima (a few crowns: the
        arches of one palm cannot be told from crowns);
        :func:`detect_trees` then assumes ``default_spacing``.
    """
    mon = as_monitor(progress, is_cancelled)
    cell = float(grid.cell)
    f = max(1, int(round(_SCALE_CELL / cell)))
    cc = cell * f
    tiles = _scale_tiles(_block_mean(np.asarray(chm, dtype=np.float32), f))
    with np.errstate(invalid="ignore"):
        area = float(sum(np.count_nonzero(t >= min_height) for t in tiles)) * cc * cc
    nan = CrownScale(math.nan, math.nan, 0, area, math.nan, 0.0)
    if area <= 0:
        return nan
    ladder = _SIGMA_LADDER
    cache = {}

    def at(i):
        if i not in cache:
            mon.check()
            sig_px = ladder[i] / cc
            n = 0
            for t in tiles:
                n += _maxima(smooth_chm(t, 6.0 * sig_px), min_height, _SCALE_WINDOW * sig_px,
                             count_only=True)
            sp = math.sqrt(area / max(n, 1))
            cache[i] = (kappa * sp - ladder[i], n, sp)
        return cache[i]

    def bisect(a, b):
        while b - a > 1:
            m = (a + b) // 2
            if at(m)[0] > 0:
                a = m
            else:
                b = m
        return a, b

    def up_to_crossing(i):        # from a sigma below the fixed point up to the crossing
        while i + 2 < len(ladder) and at(i + 2)[0] > 0:
            i += 2
        return bisect(i, min(i + 2, len(ladder) - 1))

    def pick(a, b):
        return a if abs(at(a)[0]) <= abs(at(b)[0]) else b

    def stable(i):                # the count holds over half an octave above the crossing
        j = min(i + _SCALE_STABLE_STEPS, len(ladder) - 1)
        return at(j)[1] >= _SCALE_STABLE_RATIO * at(i)[1]

    i = int(np.searchsorted(ladder, 0.5))
    if at(i)[0] > 0:
        a, b = up_to_crossing(i)
    else:
        while i - 2 >= 0 and at(i - 2)[0] <= 0:
            i -= 2
        a, b = bisect(max(i - 2, 0), i)
    i = pick(a, b)
    if blob_scale > 0 and at(b)[0] <= 0 and not stable(i):
        # a crossing where the count still falls fast is a finer scale (the fronds of a
        # regular ring of arches): the next crossing whose count holds, if there is one
        k = i + _SCALE_STABLE_STEPS
        while k < len(ladder) and ladder[k] <= _SCALE_MAX_SIGMA:
            while k < len(ladder) - 1 and ladder[k] <= _SCALE_MAX_SIGMA and at(k)[0] <= 0:
                k += 1
            if ladder[k] > _SCALE_MAX_SIGMA or at(k)[0] <= 0:
                break
            a2, b2 = up_to_crossing(k)
            if at(b2)[0] > 0 or ladder[b2] > _SCALE_MAX_SIGMA:
                break
            i2 = pick(a2, b2)
            if stable(i2):
                a, b, i = a2, b2, i2
                break
            k = i2 + _SCALE_STABLE_STEPS
    if at(b)[0] > 0 or ladder[b] > _SCALE_MAX_SIGMA:
        # no crossing before the count collapses (interlocking crowns whose maxima thin
        # out as fast as sigma grows): the spacing of the maxima at a fixed 0.83 m
        i = int(np.argmin(np.abs(ladder - _SCALE_FALLBACK_SIGMA)))
    _, n, spacing = at(i)
    mon.step(0.8)
    if n < _SCALE_MIN_MAXIMA:
        return CrownScale(math.nan, math.nan, int(n), area, math.nan, 0.0)
    # crown size against height: the pouring segments of the counted maxima at the fixed
    # point (their area is the crown's where crowns stand apart, and shrinks with the crown
    # where they touch); sqrt(area) by height class, scaled so that its median is s
    sizes, hs, smoothed = [], [], []
    for t in tiles:
        sm = smooth_chm(t, 6.0 * ladder[i] / cc)
        smoothed.append(sm)
        seg, _, tv, _ = pour(sm, min_height, top_radius=_SCALE_WINDOW * ladder[i] / cc)
        if len(tv):
            area_c = np.bincount(seg.ravel(), minlength=len(tv) + 1)[1:]
            sizes.append(np.sqrt(area_c.astype(np.float64)) * cc)
            hs.append(tv)
    intercept, slope = spacing, 0.0
    if sizes:
        sizes, hs = np.concatenate(sizes), np.concatenate(hs)
    if len(hs) >= 25:
        sizes *= spacing / max(float(np.median(sizes)), 1e-9)
        edges = np.quantile(hs, np.linspace(0, 1, 6))
        bh, bs = [], []
        for j in range(5):
            sel = (hs >= edges[j]) & (hs <= edges[j + 1])
            if sel.sum() >= 5:
                bh.append(float(np.median(hs[sel])))
                bs.append(float(np.median(sizes[sel])))
        if len(bh) >= 3 and np.ptp(bh) > 0:
            slope = max(float(np.polyfit(bh, bs, 1)[0]), 0.0)
            intercept = float(np.median(np.asarray(bs) - slope * np.asarray(bh)))
    first = float(spacing)
    if blob_scale > 0:
        sp = first
        for _ in range(_BLOB_ITERATIONS):
            mon.check()
            nb = _blob_count(tiles, cc, blob_scale * sp, min_height)
            new = math.sqrt(area / max(nb, 1))
            done = abs(new - sp) <= _BLOB_TOLERANCE * sp
            sp = new
            if done or sp < _BLOB_RANGE[0] * first:
                break
        if done and _BLOB_RANGE[0] * first <= sp <= _BLOB_RANGE[1] * first:
            f_s = sp / first
            spacing, intercept = sp, intercept * f_s
            slope *= f_s
    nn = _neighbour_distance(smoothed, ladder[i] / cc, min_height, cc)
    if _SCALE_NN_FACTOR * nn > spacing:          # gaps between the crowns: area under-counts
        spacing, intercept, slope = _scaled(_SCALE_NN_FACTOR * nn / spacing, spacing, intercept, slope)
    lat_spacing = math.nan
    if lattice:
        mon.check()
        lat = planting_lattice(tiles, cc, spacing, min_height)
        near = lat is not None and lat.spacing <= _LATTICE_MAX_RAISE * spacing
        if lat is not None:
            lat_spacing = lat.spacing
            if spacing < lat.spacing <= _LATTICE_MAX_RAISE * spacing:   # the area per position
                spacing, intercept, slope = _scaled(lat.spacing / spacing, spacing, intercept, slope)
        if blob_scale > 0 and not near:     # no grid, or one far above s: the fronds' scale?
            wide = _wider_lattice(tiles, cc, spacing, min_height, blob_scale, lat, mon)
            if wide is not None:
                # the height relation was measured on the fronds: the grid alone sets the scale
                lat_spacing = wide
                spacing, intercept, slope = wide, wide, 0.0
    mon.report(1.0)
    return CrownScale(spacing=float(spacing), probe_sigma=float(ladder[i]), n_maxima=int(n),
                      canopy_area=area, intercept=intercept, slope=slope,
                      first_spacing=first, lattice_spacing=float(lat_spacing))


def _blob_count(tiles, cc, sigma, min_height):
    """Number of :func:`blob_markers` at ``sigma`` (m) over the estimator's tiles of ``cc`` m cells."""
    return sum(len(blob_markers(t, GridSpec(0.0, 0.0, cc, t.shape[1], t.shape[0]), sigma,
                                min_height)[0]) for t in tiles)


def _wider_lattice(tiles, cc, spacing, min_height, blob_scale, lat, mon):
    """A planting grid far above ``spacing`` that the crown blobs confirm, or None.

    Parameters
    ----------
    tiles : list of ndarray
        The estimator's CHM tiles (cells of ``cc`` m, NaN = nodata).
    cc : float
        Their cell size (m).
    spacing : float
        The spacing so far (m).
    min_height : float
    blob_scale : float
        The blob markers' scale as a fraction of a spacing (``marker_scale``).
    lat : Lattice or None
        The first search's grid.
    mon : progress monitor

    Returns
    -------
    float or None
        The grid's spacing (square root of its area per position, m).

    Notes
    -----
    The candidates, each only when its shortest vector is longer than :data:`_LATTICE_FAR`
    times ``spacing``: ``lat``, then the first grid found by searching again from each of
    :data:`_LATTICE_WIDER` times ``spacing``.  A grid's second shell lies at about twice its
    spacing, and the autocorrelation can return it as the grid (the first search on a close
    planting with gaps and broadleaf trees, or a search from 2 ``spacing`` that cuts off the
    vectors just under ``spacing``).  A candidate is confirmed when the blob markers at
    ``blob_scale`` times its spacing number :data:`_LATTICE_BLOBS` per grid position: one
    blob per crown on the grid, not several per crown (fronds).  The positions are counted
    over the canopy's support (cells within half a grid spacing of a cell at or above
    ``min_height``), so that bare margins, roads and fallow blocks in the raster do not dilute
    the count.
    """
    from scipy import ndimage

    def far(g):       # shortest vector beyond the second shell of a grid at ``spacing``
        return g is not None and min(math.hypot(*g.v1), math.hypot(*g.v2)) > _LATTICE_FAR * spacing

    def confirmed(g):
        mon.check()
        r = max(1, int(round(0.5 * g.spacing / cc)))
        yy, xx = np.mgrid[-r:r + 1, -r:r + 1]
        disc = (xx * xx + yy * yy) <= r * r
        support = 0
        for t in tiles:
            with np.errstate(invalid="ignore"):
                tall = t >= min_height
            support += int(np.count_nonzero(ndimage.binary_dilation(tall, structure=disc)
                                            & np.isfinite(t)))
        nb = _blob_count(tiles, cc, blob_scale * g.spacing, min_height)
        positions = support * cc * cc / (g.spacing * g.spacing)
        return positions > 0 and _LATTICE_BLOBS[0] <= nb / positions <= _LATTICE_BLOBS[1]

    if far(lat) and confirmed(lat):
        return float(lat.spacing)
    for k in _LATTICE_WIDER:
        mon.check()
        found = planting_lattice(tiles, cc, k * spacing, min_height)
        if far(found):
            return float(found.spacing) if confirmed(found) else None
    return None


def blob_markers(chm: np.ndarray, grid: GridSpec, sigma: float, min_height: float = 3.5):
    """Crown markers: maxima of the scale-normalised Laplacian-of-Gaussian blob response.

    The response ``-sigma^2 (nabla^2 G_sigma * CHM)`` (metres) is positive
    over a blob of about ``sqrt(2) sigma`` radius; at the crown scale it
    integrates a whole crown (arches round a central pit, a narrow spear on
    top) into one maximum, and two touching crowns whose union is elongated
    into two.  It is computed on a block-mean copy of about ``sigma / 4``
    cells (a few smoothings of a small raster).  A marker is a cell of
    positive response that is the highest within ``sigma``, over a CHM cell
    at or above ``min_height``.

    Parameters
    ----------
    chm : ndarray of shape ``grid.shape``
        Canopy height (m), NaN = nodata (counted as 0 m).
    grid : GridSpec
    sigma : float
        Blob scale (m).
    min_height : float

    Returns
    -------
    rows, cols : ndarray of int64
        The markers' cells in ``chm``.
    """
    from scipy import ndimage

    cell = float(grid.cell)
    empty = (np.zeros(0, np.int64), np.zeros(0, np.int64))
    if not (sigma > 0 and math.isfinite(sigma)):
        return empty
    f = max(1, int(round(sigma / 4.0 / cell)))
    c = _block_mean(np.asarray(chm, dtype=np.float32), f)
    valid = np.isfinite(c)
    sp = sigma / (cell * f)
    resp = ndimage.gaussian_laplace(np.where(valid, c, 0).astype(np.float32), sp, mode="nearest")
    resp *= np.float32(-sp * sp)
    resp[~valid] = -np.inf
    w = max(_BLOB_WINDOW * sp, 1.0)
    # the highest within the disc of radius w: a local maximum of the 3 x 3 (or, for w
    # below sqrt 2, the 4-) neighbourhood that no cell of its disc exceeds (the disc is
    # tested at the candidates only, which is much faster than a disc maximum filter)
    near = np.ones((3, 3), bool) if w >= math.sqrt(2.0) else ndimage.generate_binary_structure(2, 1)
    peak = (resp >= ndimage.maximum_filter(resp, footprint=near, mode="constant", cval=-np.inf)) \
        & (resp > 0)
    pr, pc = np.nonzero(peak)
    if len(pr):
        higher = _window_suppressed(resp, pr, pc, resp[pr, pc].astype(np.float64), w)
        peak[pr[higher], pc[higher]] = False
    lab, n = ndimage.label(peak, structure=np.ones((3, 3), bool))
    if n == 0:
        return empty
    rc = np.asarray(ndimage.center_of_mass(peak, lab, np.arange(1, n + 1))).reshape(-1, 2)
    r = np.clip(((rc[:, 0] + 0.5) * f).astype(np.int64), 0, grid.height - 1)
    q = np.clip(((rc[:, 1] + 0.5) * f).astype(np.int64), 0, grid.width - 1)
    h = np.asarray(chm)[r, q]
    with np.errstate(invalid="ignore"):
        ok = np.isfinite(h) & (h >= min_height)
    return r[ok], q[ok]


def _index_dtype(n):
    return np.int32 if n < 2 ** 31 - 1 else np.int64


def pour(smoothed: np.ndarray, min_height: float, min_prominence: float = 0.0,
         merge_distance: float = 0.0, merge_prominence: float = 0.0,
         top_radius=0.0, progress=None, is_cancelled=None, shape_merge=None,
         floor=None, markers=None):
    """Segment a (smoothed) CHM by pouring from its maxima.

    Parameters
    ----------
    smoothed : ndarray of shape ``(H, W)``, float32
        NaN = nodata.
    min_height : float
        Cells below are in no segment; maxima below are no tops.
    min_prominence : float
        Merge a segment into its neighbour when its top rises less than this
        above the saddle between them.
    merge_distance, merge_prominence : float
        Tops closer than ``merge_distance`` (pixels) to a higher top are
        merged unless their saddle is deeper than ``merge_prominence``.
    top_radius : float or callable
        Top window radius in pixels, or a function of the tops' smoothed
        heights (array) returning radii (a height-dependent window); 0 = off.
    shape_merge : tuple (max_area, max_elongation, max_prominence) or None
        Shape merging: a top less than ``max_prominence`` above its saddle is
        merged when the union has at most ``max_area`` cells (a number, or a
        function of the higher top's smoothed height) and an elongation of
        at most ``max_elongation``.
    floor : float, optional
        Cells from this height up (at most ``min_height``) belong to the
        segments, so that the parts of a low crown above ``min_height`` stay
        connected through its lower fronds; maxima below ``min_height`` are
        merged into a higher neighbour or dropped.  Default: ``min_height``.
    markers : tuple (rows, cols) of int arrays, optional
        Crown markers (:func:`blob_markers`): a segment holding one is
        marked, and no merge of two marked groups is made.

    Returns
    -------
    segments : ndarray (H, W) int32
        1..n, 0 = none.
    top_rc : ndarray (n, 2) float64
        Top positions in pixel coordinates (row, col of the pixel centre is
        ``i + 0.5, j + 0.5``), with sub-pixel refinement.
    top_value : ndarray (n,) float64
        Smoothed height of each top.
    n_merged : int
    """
    from scipy import ndimage

    mon = as_monitor(progress, is_cancelled)
    s = np.asarray(smoothed, dtype=np.float32)
    H, W = s.shape
    n = H * W
    itype = _index_dtype(n + W + 2)
    floor = min_height if floor is None else min(float(floor), min_height)
    with np.errstate(invalid="ignore"):
        active = np.isfinite(s) & (s >= floor)
    if not active.any():
        return (np.zeros((H, W), np.int32), np.zeros((0, 2)), np.zeros(0), 0)

    # -- steepest ascent ---------------------------------------------------------
    P = np.full((H + 2, W + 2), -np.inf, dtype=np.float32)
    P[1:-1, 1:-1] = np.where(active, s, -np.inf)
    centre = P[1:-1, 1:-1]
    best = np.zeros((H, W), dtype=np.float32)
    dirn = np.full((H, W), -1, dtype=np.int8)
    with np.errstate(invalid="ignore"):
        for k, (dr, dc) in enumerate(_OFFSETS):
            nb = P[1 + dr:1 + dr + H, 1 + dc:1 + dc + W]
            slope = nb - centre
            if dr and dc:
                slope *= np.float32(1 / math.sqrt(2))
            upd = slope > best
            best[upd] = slope[upd]
            dirn[upd] = k
            del slope, upd
            mon.step(0.02 * (k + 1))
    del best
    dirn[~active] = -1
    sinks = active & (dirn < 0)
    mon.step(0.2)

    # -- plateaus: connected sinks (equal height); flats with an exit drain -------
    struct = np.ones((3, 3), dtype=bool)
    comp, n_comp = ndimage.label(sinks, structure=struct)
    exit_of = np.full(n_comp + 1, -1, dtype=np.int64)
    ascending = active & ~sinks
    A = np.zeros((H + 2, W + 2), dtype=bool)
    A[1:-1, 1:-1] = ascending
    flat_idx = np.arange(n, dtype=np.int64).reshape(H, W)
    for dr, dc in _OFFSETS:
        nb_val = P[1 + dr:1 + dr + H, 1 + dc:1 + dc + W]
        nb_asc = A[1 + dr:1 + dr + H, 1 + dc:1 + dc + W]
        hit = sinks & nb_asc & (nb_val == centre)
        if hit.any():
            r, c = np.nonzero(hit)
            lab = comp[r, c]
            exit_of[lab] = flat_idx[r + dr, c + dc]  # any exit will do
    del A, flat_idx
    is_top_comp = exit_of < 0
    is_top_comp[0] = False
    mon.step(0.3)

    # -- parent pointers ------------------------------------------------------------
    offs = np.array([dr * W + dc for dr, dc in _OFFSETS], dtype=np.int64)
    parent = np.full(n, -1, dtype=itype)
    act_idx = np.flatnonzero(active.ravel()).astype(itype)
    d = dirn.ravel()[act_idx]
    up = d >= 0
    parent[act_idx[up]] = (act_idx[up] + offs[d[up]]).astype(itype)
    del d, up, dirn
    sink_idx = np.flatnonzero(sinks.ravel())
    sink_comp = comp.ravel()[sink_idx]
    # representative pixel of each component: its first pixel
    rep = np.full(n_comp + 1, -1, dtype=np.int64)
    first = np.unique(sink_comp, return_index=True)
    rep[first[0]] = sink_idx[first[1]]
    target = np.where(is_top_comp[sink_comp], rep[sink_comp], exit_of[sink_comp])
    parent[sink_idx] = target.astype(itype)
    del target
    mon.step(0.35)

    # -- pointer jumping --------------------------------------------------------------
    p = parent[act_idx]
    for _ in range(64):
        q = parent[p]
        if np.array_equal(q, p):
            break
        parent[act_idx] = q
        p = q
        mon.check()
    del q
    mon.step(0.5)

    # root -> top id
    top_comps = np.flatnonzero(is_top_comp)
    n_tops = len(top_comps)
    comp_to_top = np.zeros(n_comp + 1, dtype=np.int32)
    comp_to_top[top_comps] = np.arange(1, n_tops + 1, dtype=np.int32)
    seg = np.zeros(n, dtype=np.int32)
    seg[act_idx] = comp_to_top[comp.ravel()[p]]
    del p, parent, act_idx
    seg = seg.reshape(H, W)

    # top values and positions (plateau centroid; parabola for single cells)
    top_value = s.ravel()[rep[top_comps]].astype(np.float64)
    sink_top = comp_to_top[sink_comp]
    keep = sink_top > 0
    sr, sc = np.divmod(sink_idx[keep], W)
    lab = sink_top[keep]
    cnt = np.bincount(lab, minlength=n_tops + 1)[1:]
    mr = np.bincount(lab, weights=sr, minlength=n_tops + 1)[1:] / np.maximum(cnt, 1)
    mc = np.bincount(lab, weights=sc, minlength=n_tops + 1)[1:] / np.maximum(cnt, 1)
    top_rc = np.column_stack([mr + 0.5, mc + 0.5])
    single = cnt == 1
    if single.any():
        top_rc[single] += _parabola_offsets(P, mr[single].astype(np.int64),
                                            mc[single].astype(np.int64))
    del comp, sinks, sink_idx, sink_comp
    mon.step(0.6)

    # -- prominence merge ------------------------------------------------------------
    n_merged = 0
    suppressed = None
    if n_tops > 1 and (callable(top_radius) or top_radius > 0):
        tr, tc = np.divmod(rep[top_comps], W)
        suppressed = _window_suppressed(s, tr, tc, top_value, top_radius)
    low = top_value < min_height          # maxima of the floor cells only
    if low.any():
        suppressed = low if suppressed is None else suppressed | low
    marked = None
    if markers is not None and n_tops > 1:
        mr, mc = markers
        ids = seg[np.asarray(mr, dtype=np.int64), np.asarray(mc, dtype=np.int64)]
        marked = np.zeros(n_tops, dtype=bool)
        marked[ids[ids > 0] - 1] = True
        if low.any():
            marked &= ~low                # floor maxima always join a neighbour
    if ((max(min_prominence, merge_prominence if merge_distance > 0 else 0) > 0
         or shape_merge is not None or suppressed is not None and suppressed.any())
            and n_tops > 1):
        seg, top_rc, top_value, n_merged = _merge_by_prominence(
            seg, centre, top_rc, top_value, min_prominence, merge_distance, merge_prominence,
            suppressed, shape_merge, marked)
    low = top_value < min_height
    if low.any():                         # low segments without a higher neighbour: no tree
        lut = np.zeros(len(top_value) + 1, dtype=np.int32)
        keep = np.flatnonzero(~low)
        lut[keep + 1] = np.arange(1, len(keep) + 1, dtype=np.int32)
        seg = lut[seg]
        top_rc, top_value = top_rc[keep], top_value[keep]
    mon.report(1.0)
    return seg, top_rc, top_value, n_merged


def _window_suppressed(s, tr, tc, top_value, top_radius):
    """Tops with a higher smoothed cell within their top window (boolean, shape (n,)).

    Only the tops are tested, by gathering their disc neighbourhoods (no full
    filter); a height-dependent window groups the tops by radius (half pixels).
    """
    H, W = s.shape
    n = len(tr)
    if callable(top_radius):
        radius = np.round(2.0 * np.asarray(top_radius(top_value), dtype=np.float64)) / 2.0
    else:
        radius = np.full(n, float(top_radius))
    suppressed = np.zeros(n, dtype=bool)
    for rad in np.unique(radius):
        if not rad > 0:
            continue
        sel = np.flatnonzero(radius == rad)
        k = int(math.ceil(rad))
        yy, xx = np.mgrid[-k:k + 1, -k:k + 1]
        disc = ((yy * yy + xx * xx) <= rad * rad) & ((yy != 0) | (xx != 0))
        dy, dx = yy[disc], xx[disc]
        if len(dy) == 0:                # a window under one cell: no neighbour to be higher
            continue
        chunk = max(1, 4_000_000 // len(dy))
        for a in range(0, len(sel), chunk):
            sub = sel[a:a + chunk]
            rr = tr[sub, None] + dy[None, :]
            cc = tc[sub, None] + dx[None, :]
            ok = (rr >= 0) & (rr < H) & (cc >= 0) & (cc < W)
            vals = np.where(ok, s[np.clip(rr, 0, H - 1), np.clip(cc, 0, W - 1)], -np.inf)
            with np.errstate(invalid="ignore"):
                suppressed[sub] = np.nanmax(np.where(np.isnan(vals), -np.inf, vals),
                                            axis=1) > s[tr[sub], tc[sub]]
    return suppressed


def _parabola_offsets(P, r, c):
    """Sub-pixel offsets (drow, dcol) of single-cell maxima, in [-0.5, 0.5]."""
    r1, c1 = r + 1, c + 1  # padded indices
    z0 = P[r1, c1].astype(np.float64)
    out = np.zeros((len(r), 2))
    for axis, (a, b) in enumerate((((r1 - 1, c1), (r1 + 1, c1)), ((r1, c1 - 1), (r1, c1 + 1)))):
        za = P[a].astype(np.float64)
        zb = P[b].astype(np.float64)
        denom = za - 2 * z0 + zb
        ok = np.isfinite(za) & np.isfinite(zb) & (denom < 0)
        off = np.zeros(len(r))
        off[ok] = 0.5 * (za[ok] - zb[ok]) / denom[ok]
        out[:, axis] = np.clip(off, -0.5, 0.5)
    return out


def _segment_moments(seg, n):
    """Per-segment cell count and sums of r, c, r², c², rc (shape (n + 1, 6), row 0 unused).

    Large rasters (over 4 million cells) use every second row and column, the
    sums scaled back to full-resolution cells (enough for a shape test).
    """
    step = 2 if seg.size > 4_000_000 else 1
    if step > 1:
        m = _segment_moments(np.ascontiguousarray(seg[::step, ::step]), n)
        f = float(step * step)
        m[:, 0] *= f
        m[:, 1:3] *= f * step
        m[:, 3:] *= f * step * step
        return m
    flat = seg.ravel()
    idx = np.flatnonzero(flat)
    lab = flat[idx]
    r, c = np.divmod(idx, seg.shape[1])
    r = r.astype(np.float64)
    c = c.astype(np.float64)
    out = np.empty((n + 1, 6))
    for k, w in enumerate((None, r, c, r * r, c * c, r * c)):
        out[:, k] = np.bincount(lab, weights=w, minlength=n + 1)
    return out


def _round_enough(m, max_area, max_elong):
    """Whether moments ``m`` (count, sums of r, c, r², c², rc) describe one round crown."""
    a = m[0]
    if a > max_area:
        return False
    if a < 3:
        return True
    mr, mc = m[1] / a, m[2] / a
    vrr = m[3] / a - mr * mr
    vcc = m[4] / a - mc * mc
    vrc = m[5] / a - mr * mc
    half = 0.5 * (vrr + vcc)
    d = math.sqrt(max(half * half - (vrr * vcc - vrc * vrc), 0.0))
    return (half + d) <= max_elong * max_elong * max(half - d, 1e-9)


def _merge_by_prominence(seg, s, top_rc, top_value, tol, near=0.0, near_tol=0.0, suppressed=None,
                         shape=None, marked=None):
    """Merge segments whose top rises less than ``tol`` above their saddle.

    Tops closer than ``near`` pixels to the higher top use ``near_tol``.  With
    ``shape = (max_area, max_elongation, max_prominence)`` a top less than
    ``max_prominence`` above the saddle is also merged when the union is
    one round crown (:func:`_round_enough`).  With ``marked`` (boolean per
    top) no merge of two marked groups is made, by the prominence, the
    window or the shape (a young palm on the skirt of a taller neighbour
    rises only centimetres above the saddle, but it is a blob of its own);
    a merged group is marked when either part was.
    """
    H, W = seg.shape
    n_tops = len(top_value)
    keys, sads = [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        if dc >= 0:
            a = seg[:H - dr, :W - dc]
            b = seg[dr:, dc:]
            sa = s[:H - dr, :W - dc]
            sb = s[dr:, dc:]
        else:
            a = seg[:H - dr, 1:]
            b = seg[dr:, :W - 1]
            sa = s[:H - dr, 1:]
            sb = s[dr:, :W - 1]
        m = (a != b) & (a > 0) & (b > 0)
        if not m.any():
            continue
        la, lb = a[m].astype(np.int64), b[m].astype(np.int64)
        lo, hi = np.minimum(la, lb), np.maximum(la, lb)
        keys.append(lo * (n_tops + 1) + hi)
        sads.append(np.minimum(sa[m], sb[m]))
    if not keys:
        return seg, top_rc, top_value, 0
    key = np.concatenate(keys)
    sad = np.concatenate(sads).astype(np.float64)
    order = np.lexsort((sad, key))
    key, sad = key[order], sad[order]
    last = np.empty(len(key), dtype=bool)
    last[:-1] = key[1:] != key[:-1]
    last[-1] = True
    key, sad = key[last], sad[last]
    lo, hi = np.divmod(key, n_tops + 1)
    low_top = np.minimum(top_value[lo - 1], top_value[hi - 1])
    big_tol = max(tol, near_tol) if near > 0 else tol
    if shape is not None:
        big_tol = max(big_tol, shape[2])
    cand = low_top - sad < big_tol
    if suppressed is not None:
        sup = np.concatenate([[False], suppressed])
        low = np.where(top_value[lo - 1] <= top_value[hi - 1], lo, hi)
        cand |= sup[low] | sup[lo] | sup[hi]
    if not cand.any():
        return seg, top_rc, top_value, 0
    lo, hi, sad = lo[cand], hi[cand], sad[cand]
    order = np.argsort(-sad, kind="stable")
    root = list(range(n_tops + 1))
    peak = [math.inf] + top_value.tolist()
    sup = [False] + (suppressed.tolist() if suppressed is not None else [False] * n_tops)
    mk = [False] + (marked.tolist() if marked is not None else [False] * n_tops)

    def find(i):
        while root[i] != i:
            root[i] = root[root[i]]
            i = root[i]
        return i

    if shape is not None:
        mom = list(_segment_moments(seg, n_tops))
        max_area, max_elong, max_prom = shape
        # the area limit may depend on the height of the (higher) top
        area_of = ([math.inf] + np.broadcast_to(
            np.asarray(max_area(top_value) if callable(max_area) else max_area, dtype=np.float64),
            (n_tops,)).tolist())
    merged = 0
    # Python loop over the few candidate saddles only (not over cells).
    for a, b, h in zip(lo[order].tolist(), hi[order].tolist(), sad[order].tolist()):
        ra, rb = find(a), find(b)
        if ra == rb:
            continue
        if peak[ra] < peak[rb] or (peak[ra] == peak[rb] and ra > rb):
            ra, rb = rb, ra  # ra: the higher group
        t = tol
        if near > 0 and near_tol > tol:
            dr = top_rc[ra - 1, 0] - top_rc[rb - 1, 0]
            dc = top_rc[ra - 1, 1] - top_rc[rb - 1, 1]
            if dr * dr + dc * dc < near * near:
                t = near_tol
        two = mk[ra] and mk[rb]           # two blobs: two crowns, however shallow the saddle
        if two:
            continue
        ok = peak[rb] - h < t or sup[rb]
        if not ok and shape is not None and peak[rb] - h < max_prom:
            ok = _round_enough(mom[ra] + mom[rb], area_of[ra], max_elong)
        if ok:
            root[rb] = ra
            mk[ra] = mk[ra] or mk[rb]
            if shape is not None:
                mom[ra] = mom[ra] + mom[rb]
            merged += 1
    if not merged:
        return seg, top_rc, top_value, 0
    roots = np.array([find(i) for i in range(n_tops + 1)], dtype=np.int64)
    uniq = np.unique(roots[1:])
    new_id = np.zeros(n_tops + 1, dtype=np.int32)
    new_id[uniq] = np.arange(1, len(uniq) + 1, dtype=np.int32)
    lut = new_id[roots]
    lut[0] = 0
    seg = lut[seg]
    return seg, top_rc[uniq - 1], top_value[uniq - 1], merged


def _circular_neighbour_median(r, k=2):
    """Median of the ``2k`` circular neighbours (excluding self) along axis 1."""
    nbs = [np.roll(r, s, axis=1) for s in range(-k, k + 1) if s != 0]
    return np.median(np.stack(nbs, axis=0), axis=0)


def _border_angles(r, cos_a, sin_a):
    """Angle (degrees) at each border point between its two neighbours."""
    px = r * cos_a
    py = r * sin_a
    v1x = np.roll(px, 1, axis=1) - px
    v1y = np.roll(py, 1, axis=1) - py
    v2x = np.roll(px, -1, axis=1) - px
    v2y = np.roll(py, -1, axis=1) - py
    dot = v1x * v2x + v1y * v2y
    norm = np.hypot(v1x, v1y) * np.hypot(v2x, v2y)
    with np.errstate(invalid="ignore", divide="ignore"):
        c = np.clip(dot / norm, -1, 1)
    ang = np.degrees(np.arccos(c))
    return np.where(norm > 0, ang, 180.0)


def correct_rays(radii: np.ndarray, radius_tolerance: float = 0.35,
                 min_border_angle: float = 60.0, passes: int = 2):
    """Correct outlying crown border points (ray lengths).

    Parameters
    ----------
    radii : ndarray of shape ``(n, R)``
        Ray lengths of ``n`` trees, rays at angles ``2 pi j / R``.
    radius_tolerance : float
        A ray is an outlier when it deviates from the median of its four
        circular neighbours *and* from the tree's median ray by more than
        this fraction of the tree's median ray.
    min_border_angle : float
        ... or when the angle at its border point between the neighbouring
        border points is sharper than this (degrees).
    passes : int

    Returns
    -------
    radii : ndarray (n, R)
        Corrected (outliers set to the median of their neighbours).
    changed : ndarray (n, R), bool
    """
    r = np.array(radii, dtype=np.float64, copy=True)
    changed = np.zeros(r.shape, dtype=bool)
    if r.size == 0:
        return r, changed
    R = r.shape[1]
    ang = 2 * np.pi * np.arange(R) / R
    cos_a, sin_a = np.cos(ang)[None, :], np.sin(ang)[None, :]
    for _ in range(passes):
        typ = np.median(r, axis=1, keepdims=True)
        nb = _circular_neighbour_median(r)
        tol = radius_tolerance * typ
        dev = (np.abs(r - nb) > tol) & (np.abs(r - typ) > tol)
        sharp = _border_angles(r, cos_a, sin_a) < min_border_angle
        bad = dev | (sharp & (np.abs(r - nb) > 0.1 * typ))
        if not bad.any():
            break
        r[bad] = nb[bad]
        changed |= bad
    return r, changed


def _cast_rays(seg, s, top_rc, ids, params, cell, mon):
    """Ray lengths (pixels) and saddle cuts for every tree."""
    H, W = seg.shape
    R = int(params.n_rays)
    step = 0.5
    rmax = params.max_crown_radius / cell
    S = max(1, int(math.ceil(rmax / step)))
    t = step * np.arange(1, S + 1)
    ang = 2 * np.pi * np.arange(R) / R
    drow, dcol = -np.sin(ang), np.cos(ang)
    n = len(ids)
    radii = np.empty((n, R))
    cut = np.zeros((n, R), dtype=bool)
    chunk = max(1, 3_000_000 // (R * S))
    kk = np.arange(S)
    for a in range(0, n, chunk):
        b = min(n, a + chunk)
        rr = top_rc[a:b, 0, None, None] + drow[None, :, None] * t[None, None, :]
        cc = top_rc[a:b, 1, None, None] + dcol[None, :, None] * t[None, None, :]
        ri = np.floor(rr).astype(np.int64)
        ci = np.floor(cc).astype(np.int64)
        del rr, cc
        inb = (ri >= 0) & (ri < H) & (ci >= 0) & (ci < W)
        np.clip(ri, 0, H - 1, out=ri)
        np.clip(ci, 0, W - 1, out=ci)
        inside = inb & (seg[ri, ci] == ids[a:b, None, None])
        prof = s[ri, ci].astype(np.float64)
        del ri, ci, inb
        outside = ~inside
        k_exit = np.where(outside.any(axis=2), np.argmax(outside, axis=2), S)
        before = kk[None, None, :] < k_exit[..., None]
        prof = np.where(before, prof, np.inf)
        cm = np.minimum.accumulate(prof, axis=2)
        with np.errstate(invalid="ignore"):  # inf - inf beyond the exit
            exceed = before & (prof - cm > params.saddle_rise)
        has_cut = exceed.any(axis=2)
        k_cut = np.where(has_cut, np.argmax(exceed, axis=2), S)
        masked = np.where(kk[None, None, :] < k_cut[..., None], prof, np.inf)
        j_sad = np.argmin(masked, axis=2)
        r_exit = np.where(k_exit >= S, t[-1],
                          np.where(k_exit == 0, 0.5 * step, t[np.maximum(k_exit, 1) - 1] + 0.5 * step))
        r_cut = t[j_sad]
        radii[a:b] = np.where(has_cut, np.minimum(r_cut, r_exit), r_exit)
        cut[a:b] = has_cut
        mon.step(b / n)
    np.minimum(radii, rmax, out=radii)
    return radii, cut


def _clip_segments(seg, top_rc, radii_px, mon):
    """Drop segment cells outside their tree's (corrected) polygon."""
    H, W = seg.shape
    n, R = radii_px.shape
    out = seg.copy()
    flat_out = out.ravel()
    idx = np.flatnonzero(seg.ravel())
    rmin2 = (np.min(radii_px, axis=1) + 0.5) ** 2
    chunk = 4_000_000
    for a in range(0, len(idx), chunk):
        sub = idx[a:a + chunk]
        lab = flat_out[sub].astype(np.int64) - 1
        r, c = np.divmod(sub, W)
        dy = (top_rc[lab, 0] - (r + 0.5)).astype(np.float32)  # north positive
        dx = ((c + 0.5) - top_rc[lab, 1]).astype(np.float32)
        d2 = dx * dx + dy * dy
        far = np.flatnonzero(d2 > rmin2[lab])  # cells inside the inscribed circle stay
        if len(far):
            lab_f = lab[far]
            phi = np.mod(np.arctan2(dy[far], dx[far]), 2 * np.pi) * (R / (2 * np.pi))
            j0 = np.floor(phi).astype(np.int64) % R
            f = phi - np.floor(phi)
            j1 = (j0 + 1) % R
            rlim = (1 - f) * radii_px[lab_f, j0] + f * radii_px[lab_f, j1]
            drop = np.sqrt(d2[far]) > rlim + 0.5
            flat_out[sub[far[drop]]] = 0
        mon.step(min(1.0, (a + chunk) / max(len(idx), 1)))
    return out


def _label_max(values, labels, n):
    """Maximum of ``values`` per label 1..n (``-inf`` for an empty label)."""
    flat = labels.ravel()
    idx = np.flatnonzero(flat)
    lab = flat[idx]
    if n < 65535:  # a stable sort of 16-bit keys is a radix sort: linear time
        lab = lab.astype(np.uint16)
    order = np.argsort(lab, kind="stable")
    lab = lab[order]
    vals = values.ravel()[idx[order]].astype(np.float64)
    out = np.full(n, -np.inf)
    if len(lab):
        starts = np.flatnonzero(np.r_[True, lab[1:] != lab[:-1]])
        out[lab[starts].astype(np.int64) - 1] = np.maximum.reduceat(vals, starts)
    return out


def _segment_components(idx, lab, H, W):
    """Connected parts (8-neighbours of the same segment) of the cells ``idx`` (flat indices
    into an ``H x W`` raster, sorted) with segment labels ``lab``: one id per cell (ids are
    arbitrary and not consecutive; only their equality means anything).

    The connected parts of all the cells (a raster labelling) are the answer wherever a part
    holds one segment; the few parts where two segments' cells touch are split by a graph
    of their same-segment neighbours.
    """
    from scipy import ndimage

    img = np.zeros(H * W, dtype=np.int32)           # segment ids fit (pour's int32 raster)
    img[idx] = lab
    img = img.reshape(H, W)
    parts, n_parts = ndimage.label(img > 0, structure=np.ones((3, 3), bool))
    mixed = np.zeros(n_parts + 1, dtype=bool)
    for a, b, pa in ((img[:, :-1], img[:, 1:], parts[:, :-1]), (img[:-1, :], img[1:, :], parts[:-1, :]),
                     (img[:-1, :-1], img[1:, 1:], parts[:-1, :-1]), (img[:-1, 1:], img[1:, :-1], parts[:-1, 1:])):
        mixed[pa[(a > 0) & (b > 0) & (a != b)]] = True
    comp = parts.ravel()[idx].astype(np.int64)
    sel = np.flatnonzero(mixed[comp])
    if len(sel):
        comp[sel] = n_parts + 1 + _segment_graph_components(idx[sel], lab[sel], H, W)
    return comp


def _segment_graph_components(idx, lab, H, W):
    """:func:`_segment_components` by a graph of same-segment 8-neighbours (ids from 0)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    pos = np.full(H * W, -1, dtype=np.int64)
    pos[idx] = np.arange(len(idx))
    r, c = np.divmod(idx, W)
    rows, cols = [], []
    for dr, dc in ((0, 1), (1, -1), (1, 0), (1, 1)):     # each neighbour pair once
        rr, cc = r + dr, c + dc
        inside = (rr < H) & (cc >= 0) & (cc < W)
        j = np.full(len(idx), -1, dtype=np.int64)
        j[inside] = pos[rr[inside] * W + cc[inside]]
        ok = j >= 0
        ok[ok] = lab[j[ok]] == lab[ok]
        rows.append(np.flatnonzero(ok))
        cols.append(j[ok])
    rows, cols = np.concatenate(rows), np.concatenate(cols)
    graph = coo_matrix((np.ones(len(rows), np.int8), (rows, cols)), shape=(len(idx), len(idx)))
    return connected_components(graph, directed=False)[1]


def _top_centroids(seg, s, top_rc, top_value, depth):
    """Centroid (pixel coordinates) of each segment's cells within ``depth`` of its top.

    Falls back to the top itself when the centroid lies outside the segment
    (a crescent-shaped top region).
    """
    H, W = seg.shape
    n = len(top_value)
    flat = seg.ravel()
    idx = np.flatnonzero(flat)
    lab = flat[idx]
    near = s.ravel()[idx] >= (top_value[lab - 1] - depth)
    idx, lab = idx[near], lab[near]
    if len(idx):
        # only the part of the top region around the highest cell: two tops of one segment
        # (palms merged across a shallow saddle) would put the tree between them
        comp = _segment_components(idx, lab, H, W)
        vals = s.ravel()[idx]
        o = np.lexsort((-vals, lab))                  # per segment, its highest near cell first
        first = np.r_[True, lab[o][1:] != lab[o][:-1]]
        top_comp = np.zeros(n + 1, dtype=comp.dtype)
        top_comp[lab[o][first]] = comp[o][first]
        keep = comp == top_comp[lab]
        idx, lab = idx[keep], lab[keep]
    r, c = np.divmod(idx, W)
    cnt = np.bincount(lab, minlength=n + 1)[1:].astype(np.float64)
    mr = np.bincount(lab, weights=r + 0.5, minlength=n + 1)[1:] / np.maximum(cnt, 1)
    mc = np.bincount(lab, weights=c + 0.5, minlength=n + 1)[1:] / np.maximum(cnt, 1)
    out = top_rc.copy()
    ok = cnt > 0
    ri = np.clip(np.floor(mr).astype(np.int64), 0, H - 1)
    ci = np.clip(np.floor(mc).astype(np.int64), 0, W - 1)
    ok &= seg[ri, ci] == np.arange(1, n + 1)
    out[ok, 0] = mr[ok]
    out[ok, 1] = mc[ok]
    return out


def _fallback_scale(params: PouringParams, scale: Optional[CrownScale]) -> Optional[CrownScale]:
    """The crown scale, or ``default_spacing`` when it could not be estimated."""
    if scale is None or scale.valid:
        return scale
    sp = float(params.default_spacing)
    return CrownScale(spacing=sp, probe_sigma=params.scale_kappa * sp, n_maxima=scale.n_maxima,
                      canopy_area=scale.canopy_area, intercept=sp, slope=0.0)


def resolve_params(params: PouringParams, scale: Optional[CrownScale], cell: float):
    """The concrete values for a scene: smoothing (px), top window, max crown radius (m).

    Returns ``(smoothing_px, top_radius, max_crown_radius)``: the Gaussian
    window in pixels of ``cell`` metres; ``top_radius`` is a function of the
    smoothed top height (pixels) for a height-dependent window, else a
    number of pixels.  Without a crown scale (None), the automatic values
    fall back to the fixed ones (2.75 m, ``top_radius``, 7 m).
    """
    ok = scale is not None and scale.valid
    if params.smoothing_window > 0:
        size = float(params.smoothing_window) / cell
    elif ok:
        size = max(1.0, 6.0 * params.smoothing_scale * scale.spacing / cell)
    else:
        size = FIXED_PARAMS.smoothing_window / cell
    if params.top_window > 0 and ok:
        w = float(params.top_window)

        def top(h):
            return w * scale.spacing_at(h) / cell
    else:
        top = params.top_radius / cell
    if params.max_crown_radius > 0:
        rmax = float(params.max_crown_radius)
    else:
        rmax = max(3.0, float(scale.spacing)) if ok else 7.0
    return size, top, rmax


def detect_trees(chm: np.ndarray, grid: GridSpec, params: PouringParams = PouringParams(),
                 progress=None, is_cancelled=None, dtm: Optional[np.ndarray] = None
                 ) -> TreeDetection:
    """Detect trees and delineate crowns on a canopy height model.

    Parameters
    ----------
    chm : ndarray of shape ``grid.shape``
        Canopy height (m), NaN = nodata.
    grid : GridSpec
        Its grid (cell size in metres).
    params : PouringParams
    progress, is_cancelled : callable, optional
    dtm : ndarray of shape ``grid.shape``, optional
        The terrain (m) under the CHM.  When given, the tree positions are
        the centres of the top regions on the surface ``CHM + DTM``, so that
        a slope does not shift the tops downhill; segmentation and heights
        still come from the CHM.

    Returns
    -------
    TreeDetection
        With zero trees when no tree reaches ``min_height`` (not an error).

    Raises
    ------
    InputError
        For a CHM without valid cells or bad parameters.
    """

    mon = as_monitor(progress, is_cancelled)
    chm = np.asarray(chm, dtype=np.float32)
    if chm.shape != grid.shape:
        raise InputError(f"The CHM has shape {chm.shape} but its grid is {grid.shape}.")
    if dtm is not None and np.shape(dtm) != grid.shape:
        raise InputError(f"The DTM has shape {np.shape(dtm)} but the CHM's grid is {grid.shape}.")
    valid = np.isfinite(chm)
    if not valid.any():
        raise InputError(
            "The canopy height model has no valid cell (all nodata). Check the raster, "
            "or recompute it with 'grove:canopyheight'.")
    del valid
    scale = None
    if params.automatic and params.crown_scale is not None:
        scale = _fallback_scale(params, params.crown_scale)
    elif params.automatic:
        scale = _fallback_scale(params, estimate_crown_scale(
            chm, grid, params.min_height, params.scale_kappa, mon.sub(0.0, 0.08),
            blob_scale=params.marker_scale))
    markers = None      # they do not depend on the smoothing: found once for every candidate
    if params.marker_scale > 0 and scale is not None and scale.valid:
        markers = blob_markers(chm, grid, params.marker_scale * scale.spacing, params.min_height)
    mon.check()
    tops = None
    estimated = scale is not None and scale.estimated      # the choice and the gaps: not on an assumed spacing
    if params.smoothing_window == 0 and params.smoothing_choices and estimated:
        if math.isfinite(scale.smoothing_scale):
            params = replace(params, smoothing_scale=float(scale.smoothing_scale))
        else:
            tops = _choose_smoothing(chm, grid, params, scale, dtm, markers, mon.sub(0.08, 0.6))
            params = replace(params, smoothing_scale=tops.smoothing_scale)
            scale = replace(scale, smoothing_scale=tops.smoothing_scale)
    if tops is None:
        tops = _find_tops(chm, grid, params, scale, dtm, markers, mon.sub(0.08, 0.6))
    if params.gap_distance > 0 and estimated:
        tops = _gap_tops(tops, chm, grid, scale.spacing, params.gap_distance, params.min_height)
    mon.check()
    det = _crowns(tops, chm, grid, params, scale, mon.sub(0.6, 1.0))
    mon.report(1.0)
    return det


@dataclass
class _Tops:
    """The tops of a detection before its crowns (pixel units, ordered north to south)."""

    seg: np.ndarray            # (H, W) int32 pouring segment per cell, 0 = none
    top_rc: np.ndarray         # (n, 2) position (row, col) of each tree
    top_value: np.ndarray      # (n,) smoothed height of each top
    orphan: np.ndarray         # (n,) bool: the top is a marker (blob or gap), not a maximum
    gap: np.ndarray            # (n,) bool: the top was added in a gap (gap_distance)
    smoothed: np.ndarray       # (H, W) the smoothed CHM
    size: float                # smoothing window (px)
    rmax: float                # longest ray (m)
    smoothing_scale: float
    n_merged: int = 0
    n_markers: int = 0

    def xy(self, grid: GridSpec) -> np.ndarray:
        """(n, 2) map positions of the tops."""
        return np.column_stack([grid.xmin + self.top_rc[:, 1] * grid.cell,
                                grid.ymax - self.top_rc[:, 0] * grid.cell])


def _ordered(seg, top_rc, *per_top):
    """The tops relabelled north to south, then west to east: ``seg, top_rc`` and each
    array of ``per_top`` (one value per top) in the new order."""
    n = len(top_rc)
    order = np.lexsort((top_rc[:, 1], top_rc[:, 0]))
    if np.array_equal(order, np.arange(n)):
        return (seg, top_rc) + per_top
    lut = np.zeros(n + 1, dtype=np.int32)
    lut[order + 1] = np.arange(1, n + 1, dtype=np.int32)
    return (lut[seg], top_rc[order]) + tuple(a[order] for a in per_top)


def _find_tops(chm, grid, params, scale, dtm, markers, mon) -> _Tops:
    """The tops and their positions at one smoothing (the first part of :func:`detect_trees`);
    ``markers`` are the blob markers (:func:`blob_markers`) or None."""
    cell = float(grid.cell)
    size, top_radius, rmax = resolve_params(params, scale, cell)
    smoothed = smooth_chm(chm, size)
    mon.step(0.04)
    shape = None
    if params.shape_merge > 0 and scale is not None and scale.valid:
        beta = params.shape_merge

        def max_area(h):  # cells; larger for the taller crowns when s grows with height
            return beta * (scale.spacing_at(h) / cell) ** 2

        shape = (max_area, params.max_elongation, params.shape_merge_prominence)
    seg, top_rc, top_value, n_merged = pour(smoothed, params.min_height, params.min_prominence,
                                            params.merge_distance / cell, params.merge_prominence,
                                            top_radius, mon.sub(0.04, 0.85), shape_merge=shape,
                                            markers=markers)
    n_markers = 0 if markers is None else len(markers[0])
    if params.low_top_depth > 0:
        seg, top_rc, top_value = _low_tops(chm, smoothed, seg, top_rc, top_value, params,
                                           top_radius, shape, markers, cell, mon.sub(0.85, 0.95))
    mon.check()
    if params.fragment_area > 0 and scale is not None and scale.valid and len(top_value) > 1:
        sp = scale.spacing / cell
        seg, top_rc, top_value, joined = _absorb_fragments(
            seg, top_rc, top_value, params.fragment_area * sp * sp, params.fragment_distance * sp)
        n_merged += joined
    if params.min_top_distance > 0 and scale is not None and scale.valid and len(top_value) > 1:
        seg, top_rc, top_value, joined = _merge_close_tops(
            seg, top_rc, top_value, lambda h: params.min_top_distance * scale.spacing_at(h) / cell)
        n_merged += joined
    orphan = np.zeros(len(top_value), dtype=bool)
    if params.orphan_distance > 0 and markers is not None and len(top_value):
        seg, top_rc, top_value, orphan = _orphan_tops(
            seg, smoothed, top_rc, top_value, markers, params.orphan_distance * scale.spacing / cell,
            params.orphan_drop)
    n = len(top_value)
    if n:
        seg, top_rc, top_value, orphan = _ordered(seg, top_rc, top_value, orphan)
    if n and params.top_depth > 0:
        marker_rc = top_rc[orphan]
        if dtm is None:
            top_rc = _top_centroids(seg, smoothed, top_rc, top_value, params.top_depth)
        else:
            surf = smoothed + smooth_chm(np.asarray(dtm, dtype=np.float32), size)
            surf_top = _label_max(np.where(np.isfinite(surf), surf, -np.inf), seg, n)
            top_rc = _top_centroids(seg, surf, top_rc, surf_top, params.top_depth)
            del surf
        top_rc[orphan] = marker_rc        # an orphan's top region is its segment's upper edge
    mon.report(1.0)
    return _Tops(seg=seg, top_rc=np.asarray(top_rc, dtype=np.float64).reshape(-1, 2),
                 top_value=np.asarray(top_value, dtype=np.float64), orphan=orphan,
                 gap=np.zeros(n, dtype=bool),
                 smoothed=smoothed, size=float(size), rmax=float(rmax),
                 smoothing_scale=float(params.smoothing_scale), n_merged=int(n_merged),
                 n_markers=int(n_markers))


def _crowns(tops: _Tops, chm, grid, params, scale, mon) -> TreeDetection:
    """The crowns of ``tops`` by rays, and the detection (the second part of :func:`detect_trees`)."""
    cell = float(grid.cell)
    seg, top_rc, top_value, orphan, smoothed = (tops.seg, tops.top_rc, tops.top_value,
                                                tops.orphan, tops.smoothed)
    n = len(top_value)
    R = int(params.n_rays)
    if n == 0:
        empty = np.zeros(0)
        return TreeDetection(
            tree_id=np.zeros(0, np.int32), x=empty, y=empty, height=empty, top_smoothed=empty,
            crown_area=empty, crown_diameter=empty, crowns=np.zeros((0, R, 2)),
            radii=np.zeros((0, R)), corrected=np.zeros((0, R), bool),
            segments=np.zeros(grid.shape, np.int32), smoothed=smoothed, grid=grid, n_merged=0,
            n_markers=tops.n_markers, smoothing_window_used=tops.size * cell, crown_scale=scale,
            gap=np.zeros(0, dtype=bool))
    ids = np.arange(1, n + 1, dtype=np.int32)
    rmax = tops.rmax
    ray_params = params if rmax == params.max_crown_radius else _with_radius(params, rmax)
    radii_px, cut = _cast_rays(seg, smoothed, top_rc, ids, ray_params, cell, mon.sub(0.0, 0.4))
    if params.ray_correction:
        radii_px2, changed = correct_rays(radii_px, params.radius_tolerance,
                                          params.min_border_angle)
        changed |= cut
    else:
        # without correction the border is the first exit from the segment
        radii_px2, changed = radii_px, np.zeros(radii_px.shape, bool)
    share = seg
    seg = _clip_segments(seg, top_rc, radii_px2, mon.sub(0.4, 0.9))

    heights = _label_max(np.where(np.isfinite(chm), chm, -np.inf), seg, n)
    tr = np.clip(np.floor(top_rc[:, 0]).astype(np.int64), 0, grid.height - 1)
    tc = np.clip(np.floor(top_rc[:, 1]).astype(np.int64), 0, grid.width - 1)
    at_top = chm[tr, tc].astype(np.float64)
    heights = np.where(np.isfinite(heights), heights, at_top)
    if orphan.any():   # its crown is cut short towards the taller neighbour, its top near the marker
        heights[orphan] = _near_max(chm, share, top_rc[orphan], np.flatnonzero(orphan) + 1,
                                    _ORPHAN_HEIGHT_RADIUS * scale.spacing / cell, heights[orphan])
    del share

    ang = 2 * np.pi * np.arange(R) / R
    radii_m = radii_px2 * cell
    x = grid.xmin + top_rc[:, 1] * cell
    y = grid.ymax - top_rc[:, 0] * cell
    crowns = np.empty((n, R, 2))
    crowns[..., 0] = x[:, None] + radii_m * np.cos(ang)[None, :]
    crowns[..., 1] = y[:, None] + radii_m * np.sin(ang)[None, :]
    area = 0.5 * math.sin(2 * math.pi / R) * np.sum(radii_m * np.roll(radii_m, -1, axis=1), axis=1)
    mon.report(1.0)
    return TreeDetection(
        tree_id=ids, x=x, y=y, height=heights, top_smoothed=top_value,
        crown_area=area, crown_diameter=2 * np.sqrt(area / np.pi), crowns=crowns,
        radii=radii_m, corrected=changed, segments=seg, smoothed=smoothed, grid=grid,
        n_merged=int(tops.n_merged), n_markers=int(tops.n_markers),
        smoothing_window_used=float(tops.size * cell), crown_scale=scale,
        n_orphans=int(orphan.sum() - tops.gap.sum()), gap=tops.gap)


#: an orphan's height: the highest CHM cell of its share of the segment within this many crown
#: spacings of its marker (tuning seeds: p90 |dh| of the orphans 1.6-1.9 m -> 0.95 m)
_ORPHAN_HEIGHT_RADIUS = 0.2


def _near_max(chm, seg, rc, ids, radius, default):
    """The highest CHM cell of each segment within ``radius`` pixels of ``rc``."""
    H, W = seg.shape
    out = np.array(default, dtype=np.float64)
    w = int(math.ceil(radius))
    for k, (r, c) in enumerate(rc):
        r0, c0 = int(r), int(c)
        sl = (slice(max(0, r0 - w), min(H, r0 + w + 1)), slice(max(0, c0 - w), min(W, c0 + w + 1)))
        rr, cc = np.mgrid[sl[0], sl[1]]
        ok = (seg[sl] == ids[k]) & ((rr + 0.5 - r) ** 2 + (cc + 0.5 - c) ** 2 <= radius ** 2)
        v = np.where(ok & np.isfinite(chm[sl]), chm[sl], -np.inf)
        if np.isfinite(v.max()):
            out[k] = float(v.max())
    return out


def _low_tops(chm, smoothed, seg, top_rc, top_value, params, top_radius, shape, markers, cell,
              progress=None):
    """Add the low crowns of a second pour from ``min_height - low_top_depth`` (see
    :class:`PouringParams`); returns ``seg, top_rc, top_value`` with the new tops appended."""
    low = params.min_height - params.low_top_depth
    with np.errstate(invalid="ignore"):
        # the second pour can add a tree only where a cell outside every crown is both in its
        # range and at least min_height high unsmoothed: most scenes have none
        if not ((seg == 0) & (smoothed >= low) & (chm >= params.min_height)).any():
            return seg, top_rc, top_value
    seg2, rc2, v2, _ = pour(smoothed, low, params.min_prominence, params.merge_distance / cell,
                            params.merge_prominence, top_radius, progress, shape_merge=shape,
                            markers=markers)
    if not len(v2):
        return seg, top_rc, top_value
    r = np.clip(rc2[:, 0].astype(np.int64), 0, seg.shape[0] - 1)
    c = np.clip(rc2[:, 1].astype(np.int64), 0, seg.shape[1] - 1)
    outside = seg[r, c] == 0
    part = np.where(seg == 0, seg2, 0)
    n2 = len(v2)
    high = _label_max(np.where(np.isfinite(chm), chm, -np.inf), part, n2)
    take = np.flatnonzero(outside & (high >= params.min_height))
    if not len(take):
        return seg, top_rc, top_value
    n = len(top_value)
    lut = np.zeros(n2 + 1, dtype=seg.dtype)
    lut[take + 1] = np.arange(n + 1, n + 1 + len(take), dtype=seg.dtype)
    seg = np.where(seg == 0, lut[part], seg).astype(seg.dtype)
    return seg, np.vstack([top_rc, rc2[take]]), np.r_[top_value, v2[take]]


def _merge_close_tops(seg, top_rc, top_value, limit_px):
    """Join every top that lies closer than ``limit_px(h)`` (pixels, ``h`` the lower top's
    smoothed height) to a higher top into the highest of its group; returns n joined."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    n = len(top_value)
    lim = np.broadcast_to(np.asarray(limit_px(top_value), dtype=np.float64), (n,))
    pairs = cKDTree(top_rc).query_pairs(float(lim.max()), output_type="ndarray")
    if len(pairs):
        i, j = pairs[:, 0], pairs[:, 1]
        low = np.where(top_value[i] < top_value[j], i, j)
        pairs = pairs[np.hypot(*(top_rc[i] - top_rc[j]).T) < lim[low]]
    if not len(pairs):
        return seg, top_rc, top_value, 0
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, comp = connected_components(graph, directed=False)
    order = np.lexsort((-top_value, comp))               # per group, its highest top first
    first = np.r_[True, comp[order][1:] != comp[order][:-1]]
    highest = np.empty(comp.max() + 1, dtype=np.int64)
    highest[comp[order][first]] = order[first]
    return _join_tops(seg, top_rc, top_value, highest[comp])


def _join_tops(seg, top_rc, top_value, root):
    """Hand every top's cells to top ``root[i]`` (a top that keeps its own has ``root[i] == i``)
    and drop the joined tops; returns ``seg, top_rc, top_value, n joined``."""
    n = len(top_value)
    keep = root == np.arange(n)
    new_id = np.zeros(n, dtype=np.int32)
    new_id[keep] = np.arange(1, keep.sum() + 1, dtype=np.int32)
    lut = np.r_[0, new_id[root]].astype(np.int32)
    return lut[seg], top_rc[keep], top_value[keep], int(n - keep.sum())


#: the coverage score (:func:`coverage_score`): canopy farther than this many crown spacings
#: from every tree is uncovered (on a square grid every crown cell lies within 0.71 s of its
#: own tree, on a triangular one within 0.58 s; a missed tree leaves a gap of about 1 s) ...
_VOID_DISTANCE = 0.7
#: ... counted as a gap when a connected area of it covers this many squared spacings ...
_VOID_AREA = 0.02
#: ... on a copy of the CHM of cells of about this many metres, farther than one spacing
#: from its edges (trees beyond the edge are not in it)
_VOID_CELL = 0.5
#: ... and two trees closer than this many spacings are one crown split in two ...
_CLOSE_DISTANCE = 0.5
#: ... which weighs half a gap (chosen on the plantation family's tuning scenes, session 19)
_CLOSE_WEIGHT = 0.5
#: another smoothing scale replaces ``smoothing_scale`` only when its coverage score is lower
#: by this fraction of ``smoothing_scale``'s or more (in a poor scene every scale leaves many
#: gaps, and small differences between them are noise)
_CHOICE_MARGIN = 0.2


def coverage_score(det: "TreeDetection", chm: np.ndarray, spacing: float,
                   min_height: float = 3.5) -> float:
    """How badly a detection covers its canopy: gaps plus half the split crowns (lower is better).

    A gap is a connected area of canopy (CHM at or above ``min_height``, on
    a copy of about 0.5 m cells, more than one ``spacing`` inside the
    raster) farther than 0.7 ``spacing`` from every tree and of at least
    0.02 ``spacing**2``: a tree missed there, whose neighbours are a
    spacing away.  A split crown is a tree whose nearest tree is closer than
    0.5 ``spacing``.  No reference is needed, so the score can choose
    between detections of the same canopy (``PouringParams.smoothing_choices``).

    Parameters
    ----------
    det : TreeDetection
        Trees detected on ``chm`` (its grid, metres).
    chm : ndarray of shape ``det.grid.shape``
        Canopy height (m), NaN = nodata.
    spacing : float
        Crown spacing (m).
    min_height : float
        Lowest canopy (m) that should hold a tree, as the detection's
        ``min_height``.

    Returns
    -------
    float
        ``gaps + 0.5 * split_crowns``.
    """
    return _coverage(np.column_stack([det.x, det.y]), det.grid, chm, spacing, min_height)


def _coverage(xy, g, chm, spacing, min_height):
    """:func:`coverage_score` of the (n, 2) tree positions ``xy`` on grid ``g``."""
    from scipy import ndimage
    from scipy.spatial import cKDTree

    sp = float(spacing)
    tree = cKDTree(xy) if len(xy) else None
    close = 0
    if len(xy) > 1:
        close = int(np.count_nonzero(tree.query(xy, 2)[0][:, 1] < _CLOSE_DISTANCE * sp))
    step = max(1, int(round(_VOID_CELL / g.cell)))
    c = np.asarray(chm)[::step, ::step]
    with np.errstate(invalid="ignore"):
        rows, cols = np.nonzero(c >= min_height)
    px = g.xmin + (cols * step + 0.5) * g.cell
    py = g.ymax - (rows * step + 0.5) * g.cell
    x1, y0 = g.xmin + g.width * g.cell, g.ymax - g.height * g.cell
    inner = (px > g.xmin + sp) & (px < x1 - sp) & (py < g.ymax - sp) & (py > y0 + sp)
    if tree is not None:
        far = tree.query(np.column_stack([px, py]))[0] > _VOID_DISTANCE * sp
    else:
        far = np.ones(len(px), dtype=bool)
    void = np.zeros(c.shape, dtype=bool)
    void[rows[inner & far], cols[inner & far]] = True
    lab, n = ndimage.label(void)
    gaps = 0
    if n:
        area = np.bincount(lab.ravel(), minlength=n + 1)[1:] * (step * g.cell) ** 2
        gaps = int(np.count_nonzero(area >= _VOID_AREA * sp * sp))
    return gaps + _CLOSE_WEIGHT * close


def _choose_smoothing(chm, grid, params, scale, dtm, markers, mon) -> _Tops:
    """The tops at ``smoothing_scale`` and at each of ``smoothing_choices``: those kept
    (``smoothing_scale``'s unless another covers the canopy clearly better).  Only the tops
    are found for each scale; :func:`detect_trees` draws the crowns of the kept ones."""
    base_k = float(params.smoothing_scale)
    ks = [base_k] + sorted({float(k) for k in params.smoothing_choices} - {base_k})
    base = best = None
    for i, k in enumerate(ks):
        tops = _find_tops(chm, grid, replace(params, smoothing_scale=k), scale, dtm, markers,
                          mon.sub(i / len(ks), (i + 1) / len(ks)))
        score = _coverage(tops.xy(grid), grid, chm, scale.spacing, params.min_height)
        if base is None:
            base = (score, tops)
        elif best is None or (score, abs(k - base_k), k) < best[0]:
            best = ((score, abs(k - base_k), k), tops)
        del tops
    mon.report(1.0)
    if best is not None and best[0][0] < base[0] and best[0][0] <= (1 - _CHOICE_MARGIN) * base[0]:
        return best[1]
    return base[1]


def _orphan_tops(seg, s, top_rc, top_value, markers, max_dist, min_drop):
    """Markers farther than ``max_dist`` pixels from every top, and more than ``min_drop``
    (m) below the top of the segment that holds them, become tops of their own.

    The segment that holds such a marker is shared between its top and its
    new tops, each cell going to the nearest.  Returns ``seg, top_rc,
    top_value, orphan`` (``orphan`` marks the new tops, appended at the end).
    """
    from scipy.spatial import cKDTree

    n = len(top_value)
    mr, mc = (np.asarray(v, dtype=np.int64) for v in markers)
    none = np.zeros(n, dtype=bool)
    if not len(mr):
        return seg, top_rc, top_value, none
    host = seg[mr, mc]
    pos = np.column_stack([mr + 0.5, mc + 0.5])
    dist = cKDTree(top_rc).query(pos)[0]
    hv = np.where(host > 0, top_value[np.maximum(host, 1) - 1], np.inf)
    with np.errstate(invalid="ignore"):
        low = hv - s[mr, mc] > min_drop
    cand = np.flatnonzero((host > 0) & (dist > max_dist) & low)
    if not len(cand):
        return seg, top_rc, top_value, none
    # the highest first; a candidate within max_dist of an accepted one stays a part of it
    cand = cand[np.argsort(-s[mr[cand], mc[cand]], kind="stable")]
    near = cKDTree(pos[cand]).query_ball_point(pos[cand], max_dist)
    out = np.zeros(len(cand), dtype=bool)
    taken = []
    for i in range(len(cand)):
        if not out[i]:
            taken.append(cand[i])
            out[near[i]] = True
    taken = np.asarray(taken, dtype=np.int64)
    seg = _share_segments(seg.copy(), top_rc, host[taken], pos[taken],
                          np.arange(n + 1, n + 1 + len(taken), dtype=seg.dtype))
    top_rc = np.vstack([top_rc, pos[taken]])
    top_value = np.r_[top_value, s[mr[taken], mc[taken]].astype(np.float64)]
    orphan = np.r_[none, np.ones(len(taken), dtype=bool)]
    return seg, top_rc, top_value, orphan


#: gap tops (``PouringParams.gap_distance``), in crown spacings: the light smoothing of the
#: CHM on which a gap's top is found, the window it must top, how far inside the raster it
#: must lie, the radius of its top region and how close two gap tops may be; and the depth
#: (m) of its top region.  Chosen on the 1075 family scenes of seeds 1-9, 104-118 and 300-315
#: (session 20); see docs/accuracy.md.
_GAP_SIGMA = 0.03
_GAP_WINDOW = 0.2
_GAP_EDGE = 0.5
_GAP_TOP_RADIUS = 0.35
_GAP_SEPARATION = 0.5
_GAP_TOP_DEPTH = 1.5


def _gap_tops(tops: _Tops, chm, grid, spacing, factor, min_height) -> _Tops:
    """Trees added in the gaps of a detection (``PouringParams.gap_distance``).

    A gap is a connected area of canopy (cells at or above ``min_height``,
    8-connected, at full resolution) farther than ``factor * spacing`` from
    every tree and of at least ``_VOID_AREA * spacing**2``: the kind of gap
    :func:`coverage_score` counts (at 0.7 spacings, on 0.5 m cells, away
    from the raster's edges).
    Its highest cell on the CHM smoothed with sigma ``_GAP_SIGMA`` spacings
    becomes a tree when nothing within ``_GAP_WINDOW`` spacings is higher
    (a top of its own, not the flank of a tree beside the gap) and it lies
    at least ``_GAP_EDGE`` spacings inside the raster; a gap top within
    ``_GAP_SEPARATION`` spacings of a higher one is dropped.  The tree's
    position is the centroid of the cells within ``_GAP_TOP_RADIUS``
    spacings (a disc) of its top, no higher than it and at most
    ``_GAP_TOP_DEPTH`` m below it, that connect to it.  The segment holding
    the top is shared with its tree by distance; a gap outside every
    segment becomes the new tree's segment.
    """
    from scipy import ndimage

    cell = float(grid.cell)
    H, W = grid.shape
    sp = float(spacing) / cell                                  # pixels
    c0 = np.where(np.isfinite(chm), chm, 0.0).astype(np.float32)
    canopy = c0 >= min_height
    if len(tops.top_value):
        free = np.ones((H, W), dtype=bool)
        free[np.clip(tops.top_rc[:, 0].astype(np.int64), 0, H - 1),
             np.clip(tops.top_rc[:, 1].astype(np.int64), 0, W - 1)] = False
        void = canopy & (ndimage.distance_transform_edt(free) > factor * sp)
        del free
    else:
        void = canopy
    lab, n = ndimage.label(void, structure=np.ones((3, 3)))
    del void, canopy
    if not n:
        return tops
    area = np.bincount(lab.ravel(), minlength=n + 1)
    light = ndimage.gaussian_filter(c0, _GAP_SIGMA * sp)
    peaks = ndimage.maximum_position(light, lab, np.arange(1, n + 1))
    w = max(1, int(round(_GAP_WINDOW * sp)))
    yy, xx = np.mgrid[-w:w + 1, -w:w + 1]
    disc = yy * yy + xx * xx <= w * w
    R = int(round(_GAP_TOP_RADIUS * sp))
    edge = _GAP_EDGE * sp
    cand = []
    for i, (r, c) in enumerate(peaks, start=1):
        if area[i] < _VOID_AREA * sp * sp:
            continue
        if r < edge or c < edge or r >= H - edge or c >= W - edge:
            continue
        r0, r1, q0, q1 = max(0, r - w), min(H, r + w + 1), max(0, c - w), min(W, c + w + 1)
        window = disc[r0 - r + w:r1 - r + w, q0 - c + w:q1 - c + w]
        if light[r, c] < light[r0:r1, q0:q1][window].max():
            continue
        r0, r1, q0, q1 = max(0, r - R), min(H, r + R + 1), max(0, c - R), min(W, c + R + 1)
        box = light[r0:r1, q0:q1]
        dr, dc = np.ogrid[r0 - r:r1 - r, q0 - c:q1 - c]
        near, _ = ndimage.label((dr * dr + dc * dc <= R * R) & (box >= light[r, c] - _GAP_TOP_DEPTH)
                                & (box <= light[r, c]))       # a disc; a taller flank is not its top
        rr, cc = np.nonzero(near == near[r - r0, c - q0])
        cand.append((float(light[r, c]), rr.mean() + r0 + 0.5, cc.mean() + q0 + 0.5, r, c, i))
    cand.sort(key=lambda t: -t[0])
    taken = []
    for t in cand:
        if all((t[1] - u[1]) ** 2 + (t[2] - u[2]) ** 2 > (_GAP_SEPARATION * sp) ** 2 for u in taken):
            taken.append(t)
    if not taken:
        return tops
    k = len(tops.top_value)
    seg = tops.seg.copy()
    pos = np.array([[t[1], t[2]] for t in taken])
    host = np.array([seg[t[3], t[4]] for t in taken], dtype=np.int64)
    new_ids = np.arange(k + 1, k + 1 + len(taken), dtype=seg.dtype)
    outside = np.flatnonzero(host == 0)
    boxes = ndimage.find_objects(lab) if len(outside) else []
    for j in outside:                      # a gap outside every segment: its free cells
        sl = boxes[taken[j][5] - 1]
        sub = seg[sl]
        sub[(lab[sl] == taken[j][5]) & (sub == 0)] = new_ids[j]
    inside = host > 0
    if inside.any():
        seg = _share_segments(seg, tops.top_rc, host[inside], pos[inside], new_ids[inside])
    top_rc = np.vstack([tops.top_rc, pos])
    top_value = np.r_[tops.top_value, [tops.smoothed[t[3], t[4]] for t in taken]]
    orphan = np.r_[tops.orphan, np.ones(len(taken), dtype=bool)]
    gap = np.r_[tops.gap, np.ones(len(taken), dtype=bool)]
    seg, top_rc, top_value, orphan, gap = _ordered(seg, top_rc, top_value.astype(np.float64), orphan,
                                                   gap)
    return replace(tops, seg=seg, top_rc=top_rc, top_value=top_value, orphan=orphan, gap=gap)


def _share_segments(seg, top_rc, host, pos, new_ids):
    """Each segment in ``host`` shared by distance between its top and the new tops ``pos``
    (pixel units) that it holds, which take the labels ``new_ids``; ``seg`` is changed."""
    from scipy import ndimage

    boxes = ndimage.find_objects(seg)
    for sid in np.unique(host):
        mine = host == sid
        sl = boxes[sid - 1]
        sub = seg[sl]
        inside = sub == sid
        rr, cc = np.nonzero(inside)
        rr = rr + 0.5 + sl[0].start
        cc = cc + 0.5 + sl[1].start
        centres = np.vstack([top_rc[sid - 1], pos[mine]])
        d2 = (rr[:, None] - centres[None, :, 0]) ** 2 + (cc[:, None] - centres[None, :, 1]) ** 2
        labels = np.r_[np.array([sid], dtype=seg.dtype), new_ids[mine]]
        sub[inside] = labels[np.argmin(d2, axis=1)]
    return seg


def _absorb_fragments(seg, top_rc, top_value, max_area, max_dist):
    """Join small crowns to a nearby higher, larger crown (pixel units); returns n joined."""
    from scipy.spatial import cKDTree

    n = len(top_value)
    area = np.bincount(seg.ravel(), minlength=n + 1)[1:]
    small = np.flatnonzero(area < max_area)
    big = np.flatnonzero(area >= max_area)
    if small.size == 0 or big.size == 0:
        return seg, top_rc, top_value, 0
    dist, j = cKDTree(top_rc[big]).query(top_rc[small], k=min(4, big.size),
                                           distance_upper_bound=max_dist)
    dist, j = np.atleast_2d(dist.T).T, np.atleast_2d(j.T).T
    target = np.full(small.size, -1)
    for k in range(j.shape[1]):  # the nearest higher one among the 4 nearest
        ok = np.isfinite(dist[:, k]) & (target < 0)
        cand = big[np.minimum(j[ok, k], big.size - 1)]
        higher = top_value[cand] > top_value[small[ok]]
        idx = np.flatnonzero(ok)[higher]
        target[idx] = cand[higher]
    join = target >= 0
    if not join.any():
        return seg, top_rc, top_value, 0
    root = np.arange(n)
    root[small[join]] = target[join]          # a fragment joins a large crown, which stays
    return _join_tops(seg, top_rc, top_value, root)


def _with_radius(params, rmax):
    from dataclasses import replace

    return replace(params, max_crown_radius=rmax)


def detect_trees_raster(path: str, band: int = 1, params: PouringParams = PouringParams(),
                        progress=None, is_cancelled=None):
    """:func:`detect_trees` on a canopy height raster, in the units of its CRS.

    The raster's cells and heights are converted to metres (a CRS measured
    in feet, heights in its vertical unit), the trees detected in metres and
    placed back in the raster's coordinates (:meth:`TreeDetection.in_crs`).

    Returns
    -------
    detection : TreeDetection
    crs_wkt : str

    Raises
    ------
    InputError
        An unusable raster (:func:`~grove.core.io.raster.read_height_grid`)
        or a geographic CRS.
    """
    chm, grid, wkt = read_height_grid(path, band)
    units = crs_units(wkt or None, "canopy height model")
    if not units.metric:
        chm = chm * np.float32(units.vertical)
        grid = units.grid_to_metres(grid)
    det = detect_trees(chm, grid, params, progress=progress, is_cancelled=is_cancelled)
    return det.in_crs(units), wkt
