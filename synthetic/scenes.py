"""Synthetic UAV photogrammetric point clouds of orchards and plantations.

There is no public UAV structure-from-motion cloud of orchards or palm
plantations with per-point truth, so Grove's tests, demo and benchmarks run
on scenes made here.  The scenes imitate what photogrammetry delivers, not
what a laser scanner would:

- **surface points only** -- the cloud is the top/outer envelope seen from
  above and obliquely: canopy tops and some canopy sides, *no* ground under
  bushes or crowns (occluded), very few stem points;
- noise of ~1.5-2 cm on open ground and more (3.5-6 cm, partly into the
  foliage) on vegetation;
- patchy density (+-30 %) and holes (low-texture patches of a few metres
  with no points at all);
- a few isolated low (below the terrain) and high (in the air) outliers;
- grass: short grass on much of the open ground, tall grass (up to 0.4 m) in
  part of an orchard.

Everything is vectorised numpy (no per-point Python loop).  The scene layout
(terrain, rows, bushes, palms, ...) is drawn first from
``np.random.default_rng(seed)``; points are then sampled tile by tile, each
tile from its own generator seeded by ``(seed, tile row, tile column)``, so
a scene is reproducible for a given seed and tile size, and a 100-million
point scene can be streamed to a LAZ file in bounded memory
(:func:`iter_orchard_tiles`, :func:`write_orchard_tiled`).

How the surface is made: points are drawn uniformly in ``x, y`` (Poisson,
``density`` points per m^2 of horizontal area on average, after patchy
thinning), and take ``z`` from the *highest* surface at that position
(terrain + grass, or the canopy of the bush / palm / tree / shrub whose top
is highest there, evaluated analytically) plus noise.  Extra points on the
sides of bushes and tree crowns (oblique views) and on stems are added; the
nadir density is lowered by their expected number so the total count stays
close to ``density x area``.

Truth classes
-------------
The per-point truth label (``Scene.labels``, written to the LAS extra
dimension ``TruthClass``) follows the ASPRS codes where they exist.

Orchard (:data:`ORCHARD_CLASSES`)::

    2   ground (bare soil)
    3   grass: short grass, a few cm (ground for terrain and driving)
    4   tall grass, up to 0.4 m (driveable but off the ground geometrically)
    5   bush / canopy (hedgerow bushes)
    7   low outlier (below the terrain)
    18  high outlier (in the air)

Plantation (:data:`PLANTATION_CLASSES`)::

    2   ground
    3   low vegetation: ground cover (<0.3 m) and undergrowth shrubs (0.5-2 m)
    4   broadleaf trees (other tall vegetation)
    5   palms (crowns and the few stem points)
    7   low outlier
    18  high outlier

``Scene.instance`` (``TruthInstance`` when written) is the bush id
(orchard) or tree id (plantation) of each point, ``-1`` for none.

Coordinates are projected (default ``EPSG:32632``, origin ``x=500000,
y=5400000, z=250``) so that callers exercise UTM-sized numbers.
"""

from __future__ import annotations

import math
import os
import re
import struct
from dataclasses import dataclass, field
from typing import Dict, Iterator, List, Optional, Tuple

import numpy as np

from ..core.errors import InputError, MemoryBudgetError
from ..core.io.crs import crs_to_wkt
from ..core.io.las import write_records
from ..core.progress import as_monitor

__all__ = [
    "ORCHARD_CLASSES",
    "PLANTATION_CLASSES",
    "TRUTH_CODES",
    "TRUTH_DIMENSION",
    "CROWN_SHAPES",
    "EXTRA_CROWN_SHAPES",
    "PLANTATION_FAMILY",
    "FAMILY_DENSITIES",
    "plantation_member",
    "INSTANCE_DIMENSION",
    "OrchardScene",
    "ORCHARD_FAMILY",
    "orchard_family_member",
    "PlantationScene",
    "OrchardTruth",
    "PlantationTruth",
    "Scene",
    "make_orchard",
    "iter_orchard_tiles",
    "make_plantation",
    "iter_plantation_tiles",
    "write_scene_las",
    "write_orchard_tiled",
    "write_plantation_tiled",
]

# ---------------------------------------------------------------------------
# Constants
# ---------------------------------------------------------------------------

_GROUND, _GRASS, _TALL, _BUSH = 2, 3, 4, 5
_LOWVEG, _BROADLEAF, _PALM = 3, 4, 5
_OUT_LOW, _OUT_HIGH = 7, 18

#: Truth classes of orchard scenes (code -> name).
ORCHARD_CLASSES: Dict[int, str] = {
    2: "ground", 3: "grass", 4: "tall grass", 5: "bush",
    7: "low outlier", 18: "high outlier",
}
#: Truth classes of plantation scenes (code -> name).
PLANTATION_CLASSES: Dict[int, str] = {
    2: "ground", 3: "low vegetation", 4: "broadleaf", 5: "palm",
    7: "low outlier", 18: "high outlier",
}
#: Name -> code for both scene kinds.
TRUTH_CODES: Dict[str, int] = {
    "ground": 2, "grass": 3, "low_vegetation": 3, "tall_grass": 4, "broadleaf": 4,
    "bush": 5, "palm": 5, "outlier_low": 7, "outlier_high": 18,
}
#: LAS extra dimension (uint8) holding the truth class.
TRUTH_DIMENSION = "TruthClass"
#: LAS extra dimension (int32) holding the truth instance (bush / tree id).
INSTANCE_DIMENSION = "TruthInstance"

#: Crown shapes of generated palms (:attr:`PlantationScene.crown_shapes`).
CROWN_SHAPES: Tuple[str, ...] = ("arches", "domed", "flat", "spear", "asymmetric")
#: Crown shapes a scene may also ask for, outside the typical draws of the family
#: (:func:`plantation_member` draws from :data:`CROWN_SHAPES` only, so that adding a
#: shape here leaves every member's draws unchanged).
EXTRA_CROWN_SHAPES: Tuple[str, ...] = ("spear_visible",)

_DEFAULT_ORIGIN = (500000.0, 5400000.0, 250.0)
_DEFAULT_CRS = "EPSG:32632"
_TARGET_TILE_POINTS = 3_000_000


def _check(ok: bool, message: str) -> None:
    if not ok:
        raise InputError(message)


def _check_common(p) -> None:
    _check(p.size_x > 0 and p.size_y > 0 and math.isfinite(p.size_x) and math.isfinite(p.size_y),
           f"The scene size must be positive (got {p.size_x} x {p.size_y} m).")
    _check(p.size_x * p.size_y <= 1e8,
           f"The scene of {p.size_x:g} x {p.size_y:g} m is larger than 100 km^2; use a smaller size.")
    _check(p.density > 0 and math.isfinite(p.density),
           f"The density must be a positive number of points per m^2 (got {p.density}).")
    _check(len(p.origin) == 3 and all(math.isfinite(v) for v in p.origin),
           f"The origin must be three finite numbers x, y, z (got {p.origin}).")
    _check(0 <= p.hole_fraction < 0.5, "hole_fraction must be in [0, 0.5).")
    _check(0 <= p.density_variation <= 0.7, "density_variation must be in [0, 0.7].")
    _check(0 <= p.outlier_fraction <= 0.05, "outlier_fraction must be in [0, 0.05].")
    _check(p.ground_noise >= 0 and p.vegetation_noise >= 0, "Noise levels must be >= 0.")
    _check(p.terrain_relief >= 0, "terrain_relief must be >= 0 m.")
    _check(abs(p.slope) <= 100, "slope is in percent and must be within [-100, 100].")
    _check(isinstance(p.crs, str) and p.crs.strip() != "", "crs must be a string such as 'EPSG:32632'.")


# ---------------------------------------------------------------------------
# Parameters
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class OrchardScene:
    """Parameters of a hedgerow orchard scene (apple / vine-like bush rows).

    Attributes
    ----------
    size_x, size_y : float
        Extent in metres (east, north).
    density : float
        Mean number of points per m^2 of horizontal area (all classes).
    origin : tuple of 3 float
        Absolute coordinates of the scene's south-west corner (and the
        terrain's mean height).
    crs : str
        ``'EPSG:<code>'`` or WKT.
    row_azimuth : float
        Compass bearing of the rows, degrees clockwise from north.
    row_spacing_min, row_spacing_max : float
        Each row's distance to the previous one is uniform in this range.
    bush_spacing : float
        Mean centre-to-centre distance of bushes along a row.
    bush_overlap : float
        Bush length along the row divided by its spacing (>1: the bushes
        merge into a hedge with notches).
    bush_height_mean, bush_height_sd, bush_width_mean, bush_width_sd : float
        Distribution of bush height (top above ground) and width (across
        the row); neighbouring bushes are correlated.
    missing_bush_fraction : float
        Fraction of bush positions left empty (gaps in the rows).
    headland : float
        Free margin at the row ends and along the scene's edge.
    terrain_relief : float
        Rough peak-to-peak terrain undulation (m) over ~100 m.
    slope, slope_azimuth : float
        Mean slope in percent, falling towards ``slope_azimuth`` (degrees).
    bare_fraction : float
        Fraction of open ground that is bare soil (class 2); the rest is
        short grass (class 3).
    short_grass_height : float
        Maximum height of short grass (m).
    tall_grass_fraction, tall_grass_height : float
        Fraction of the field covered by the tall-grass patch(es) and the
        grass's maximum height there (class 4).
    tall_grass_rows : float
        Fraction of the alleys (the strips between neighbouring rows) that
        are overgrown with tall grass from end to end, in addition to the
        patches (0 by default).  In each such alley the grass reaches to
        between 0.3 and 0.75 bush widths (``bush_width_mean``) of the two
        row axes, drawn per side: sometimes under the edge of the bushes
        (grass against the wall), sometimes leaving a bare strip.  Its
        height rises from the strip's edges over 0.3 m to
        ``tall_grass_height`` (with the same +-15 % variation as the patches).
    bush_porosity : float
        Chance (0 by default) that a nadir ray through the outline of a
        bush's footprint passes the outer foliage (0.4 times that at the
        bush's centre, linear in between): "sparse" see-through walls.  Half
        of the rays that pass reach the ground under the bush (classes 2-4,
        as open ground there), the other half stop on inner branches at 15-90 %
        of the canopy's height (class 5).  The footprint stays an obstacle.
    ground_noise, vegetation_noise : float
        Standard deviation (m) of the surface noise.
    side_visibility : float
        Density of points on bush sides relative to ``density``.
    hole_fraction, density_variation : float
        Area fraction without points, and relative density variation.
    outlier_fraction : float
        Fraction of points turned into low / high outliers (half each).
    colours : bool
        Whether to make RGB colours.
    """

    size_x: float = 100.0
    size_y: float = 100.0
    density: float = 2500.0
    origin: Tuple[float, float, float] = _DEFAULT_ORIGIN
    crs: str = _DEFAULT_CRS
    row_azimuth: float = 12.0
    row_spacing_min: float = 2.4
    row_spacing_max: float = 4.1
    bush_spacing: float = 1.2
    bush_overlap: float = 1.2
    bush_height_mean: float = 1.27
    bush_height_sd: float = 0.21
    bush_width_mean: float = 1.10
    bush_width_sd: float = 0.23
    missing_bush_fraction: float = 0.06
    headland: float = 4.0
    terrain_relief: float = 1.0
    slope: float = 0.0
    slope_azimuth: float = 0.0
    bare_fraction: float = 0.3
    short_grass_height: float = 0.06
    tall_grass_fraction: float = 0.2
    tall_grass_height: float = 0.4
    tall_grass_rows: float = 0.0
    bush_porosity: float = 0.0
    ground_noise: float = 0.015
    vegetation_noise: float = 0.035
    side_visibility: float = 0.3
    hole_fraction: float = 0.03
    density_variation: float = 0.3
    outlier_fraction: float = 2e-4
    colours: bool = True

    def __post_init__(self):
        _check_common(self)
        _check(0.5 <= self.row_spacing_min <= self.row_spacing_max,
               "Row spacing must satisfy 0.5 <= row_spacing_min <= row_spacing_max (m).")
        _check(self.bush_spacing > 0.2, "bush_spacing must be more than 0.2 m.")
        _check(0.3 <= self.bush_overlap <= 3, "bush_overlap must be in [0.3, 3].")
        _check(self.bush_height_mean > 0.2 and self.bush_height_sd >= 0,
               "bush_height_mean must exceed 0.2 m and bush_height_sd be >= 0.")
        _check(self.bush_width_mean > 0.2 and self.bush_width_sd >= 0,
               "bush_width_mean must exceed 0.2 m and bush_width_sd be >= 0.")
        _check(self.bush_width_mean + 3 * self.bush_width_sd < self.row_spacing_min * 1.5,
               "The bushes are wider than the row spacing; lower bush_width_mean or widen the rows.")
        _check(0 <= self.missing_bush_fraction < 1, "missing_bush_fraction must be in [0, 1).")
        _check(self.headland >= 0, "headland must be >= 0 m.")
        _check(0 <= self.bare_fraction <= 1, "bare_fraction must be in [0, 1].")
        _check(0 <= self.tall_grass_fraction <= 1, "tall_grass_fraction must be in [0, 1].")
        _check(0 < self.short_grass_height <= 0.15, "short_grass_height must be in (0, 0.15] m.")
        _check(0.1 <= self.tall_grass_height <= 1.0, "tall_grass_height must be in [0.1, 1] m.")
        _check(0 <= self.tall_grass_rows <= 1,
               f"tall_grass_rows is the fraction of overgrown alleys and must be in [0, 1] "
               f"(got {self.tall_grass_rows}).")
        _check(0 <= self.bush_porosity <= 0.8,
               f"bush_porosity must be in [0, 0.8] (got {self.bush_porosity}); 0 gives opaque walls.")
        _check(0 <= self.side_visibility <= 1, "side_visibility must be in [0, 1].")


#: The orchard scene family (:func:`orchard_family_member`): member -> what it stresses.
ORCHARD_FAMILY: Dict[str, str] = {
    "standard": "the default orchard: 1.0-1.5 m hedges, tall-grass patches and a few grassy alleys",
    "dense_hedge": "continuous, opaque 1.4-2.5 m hedges (overlap 1.3-1.8), rows 2.8-4.5 m apart",
    "sparse_bushes": "separate 0.8-1.6 m bushes with gaps between them and see-through foliage",
    "low_grassy": "low 0.8-1.1 m bushes, narrow rows, 0.45-0.6 m tall grass in half the alleys",
    "tall_wide": "tall 1.8-2.5 m, wide bushes on rows 3.5-4.5 m apart, grass patches",
    "gappy": "rows with 20-35 % of the bushes missing, often in runs, tall grass in the gaps",
    "slope": "a 12-25 % slope with 2-4 m of relief, tall-grass alleys",
    "rolling": "rolling ground: 4-12 m of relief in waves 25-250 m long (local slopes up to about "
               "40 %) on a mean tilt under 8 %, tall-grass patches and alleys",
}

# member -> parameter ranges: (lo, hi) is drawn uniformly, anything else is taken as is
_COMMON_FAMILY = {
    "row_azimuth": (0.0, 180.0), "headland": (2.0, 3.5), "terrain_relief": (0.3, 1.5),
    "slope": (0.0, 4.0), "slope_azimuth": (0.0, 360.0), "bush_height_sd": (0.08, 0.2),
    "bush_width_sd": (0.08, 0.18), "missing_bush_fraction": (0.03, 0.1),
    "tall_grass_fraction": (0.0, 0.15), "tall_grass_height": (0.3, 0.45), "tall_grass_rows": 0.0,
    "bush_porosity": (0.0, 0.05), "side_visibility": (0.2, 0.4), "bush_overlap": (1.05, 1.35),
}
_FAMILY_RANGES: Dict[str, Dict[str, object]] = {
    "standard": dict(row_spacing_min=(2.4, 2.8), row_spacing_max=(3.4, 4.1),
                     bush_height_mean=(1.0, 1.5), bush_width_mean=(0.9, 1.2),
                     tall_grass_fraction=(0.15, 0.3), tall_grass_rows=(0.1, 0.3)),
    "dense_hedge": dict(row_spacing_min=(2.8, 3.4), row_spacing_max=(3.8, 4.5),
                        bush_height_mean=(1.4, 2.5), bush_width_mean=(1.0, 1.5),
                        bush_overlap=(1.3, 1.8), bush_porosity=0.0, side_visibility=(0.3, 0.5)),
    "sparse_bushes": dict(row_spacing_min=(2.4, 2.8), row_spacing_max=(3.0, 3.6),
                          bush_height_mean=(0.8, 1.6), bush_width_mean=(0.6, 1.0),
                          bush_overlap=(0.6, 0.95), bush_porosity=(0.15, 0.35),
                          missing_bush_fraction=(0.05, 0.15), tall_grass_rows=(0.0, 0.25)),
    "low_grassy": dict(row_spacing_min=(2.4, 2.6), row_spacing_max=(2.8, 3.2),
                       bush_height_mean=(0.8, 1.1), bush_height_sd=(0.05, 0.1),
                       bush_width_mean=(0.6, 0.9), tall_grass_rows=(0.4, 0.6),
                       tall_grass_height=(0.45, 0.6), tall_grass_fraction=(0.05, 0.2)),
    "tall_wide": dict(row_spacing_min=(3.5, 3.9), row_spacing_max=(4.1, 4.5),
                      bush_height_mean=(1.8, 2.5), bush_height_sd=(0.1, 0.25),
                      bush_width_mean=(1.3, 1.8), tall_grass_fraction=(0.15, 0.3),
                      tall_grass_height=(0.35, 0.55)),
    "gappy": dict(row_spacing_min=(2.4, 3.0), row_spacing_max=(3.4, 4.2),
                  bush_height_mean=(0.9, 1.8), bush_width_mean=(0.8, 1.3),
                  missing_bush_fraction=(0.2, 0.35), tall_grass_fraction=(0.2, 0.35),
                  tall_grass_height=(0.4, 0.55), tall_grass_rows=(0.1, 0.3)),
    "slope": dict(row_spacing_min=(2.4, 3.0), row_spacing_max=(3.4, 4.5),
                  bush_height_mean=(1.0, 2.0), bush_width_mean=(0.8, 1.3),
                  slope=(12.0, 25.0), terrain_relief=(2.0, 4.0), tall_grass_rows=(0.2, 0.4),
                  tall_grass_height=(0.35, 0.5)),
    "rolling": dict(row_spacing_min=(2.4, 3.0), row_spacing_max=(3.4, 4.5),
                    bush_height_mean=(0.9, 2.0), bush_width_mean=(0.8, 1.3),
                    slope=(0.0, 8.0), terrain_relief=(4.0, 12.0), tall_grass_fraction=(0.1, 0.25),
                    tall_grass_rows=(0.1, 0.3), tall_grass_height=(0.35, 0.5)),
}
_FAMILY_DENSITY = (400.0, 3000.0)
_FAMILY_SIZE = (30.0, 36.0)


def orchard_family_member(member, seed: int, density: float | None = None,
                          **overrides) -> OrchardScene:
    """The parameters of one scene of the orchard family (:data:`ORCHARD_FAMILY`).

    Every member draws its parameters uniformly from its own ranges (see
    ``_FAMILY_RANGES`` in the source): row spacing 2.4-4.5 m, mean bush
    height 0.8-2.5 m, dense (overlapping, opaque) and sparse (separate,
    see-through) walls, tall grass in patches and along whole alleys (up to
    0.6 m), gaps in the rows, slopes up to 25 %, rolling ground with up to
    12 m of relief.  The scene is 30-36 m on
    each side (a few seconds per map); the density is log-uniform in
    400-3000 points per m^2 unless given.  The layout does not depend on
    the density, so one ``(member, seed)`` at several densities gives the
    same orchard sampled more or less densely.  Make the scene with
    ``make_orchard(orchard_family_member(member, seed), seed)``.

    Parameters
    ----------
    member : str or int
        A key of :data:`ORCHARD_FAMILY` or its index in that order.
    seed : int
        Non-negative; the same ``(member, seed)`` always gives the same
        parameters.
    density : float, optional
        Points per m^2 (overrides the drawn one).
    **overrides
        Any other :class:`OrchardScene` field, taken as given.

    Returns
    -------
    OrchardScene

    Examples
    --------
    >>> p = orchard_family_member("low_grassy", 3, density=600)
    >>> (p.density, 0.8 <= p.bush_height_mean <= 1.1, p.tall_grass_rows >= 0.4)
    (600.0, True, True)
    """
    names = list(ORCHARD_FAMILY)
    if isinstance(member, (int, np.integer)) and not isinstance(member, bool):
        _check(0 <= int(member) < len(names),
               f"The family member index must be in 0-{len(names) - 1} (got {member}).")
        name = names[int(member)]
    else:
        name = str(member)
        _check(name in _FAMILY_RANGES,
               f"Unknown orchard family member '{member}'; use one of {', '.join(names)}.")
    seed = _seed_of(seed)
    rng = np.random.default_rng([seed, 104729, names.index(name)])
    ranges = dict(_COMMON_FAMILY)
    ranges.update(_FAMILY_RANGES[name])
    values = {}
    for key in sorted(ranges):                       # a fixed order: reproducible draws
        r = ranges[key]
        values[key] = float(rng.uniform(*r)) if isinstance(r, tuple) else r
    lo, hi = _FAMILY_DENSITY
    drawn = float(math.exp(rng.uniform(math.log(lo), math.log(hi))))
    values["density"] = drawn if density is None else float(density)
    values["size_x"] = float(rng.uniform(*_FAMILY_SIZE))
    values["size_y"] = float(rng.uniform(*_FAMILY_SIZE))
    values.update(overrides)
    return OrchardScene(**values)


@dataclass(frozen=True)
class PlantationScene:
    """Parameters of an oil / date palm plantation scene.

    Attributes
    ----------
    size_x, size_y, density, origin, crs
        As in :class:`OrchardScene` (density is lower for plantations,
        which are flown higher).
    spacing : float
        Side of the triangular planting grid (m).
    grid_azimuth : float
        Bearing of the planting rows (degrees clockwise from north).
    missing_palm_fraction : float
        Fraction of grid positions without a palm.
    palm_height_min, palm_height_max : float
        Range of palm heights (highest crown point above terrain).
    crown_diameter_min, crown_diameter_max : float
        Range of crown diameters (twice the longest frond's reach).
    fronds_min, fronds_max : int
        Number of fronds per crown.
    max_tilt : float
        Largest stem tilt (degrees); tilts are half-normal, displacing the crown.
    broadleaf_fraction : float
        Area fraction of the patch of broadleaf trees (class 4).
    broadleaf_height_min, broadleaf_height_max : float
        Range of broadleaf tree heights.
    shrub_density : float
        Undergrowth shrubs per hectare.
    shrub_height_min, shrub_height_max : float
        Range of shrub heights.
    cover_fraction : float
        Fraction of the floor with low ground cover (class 3, < 0.3 m).
    terrain_relief, slope, slope_azimuth, ground_noise, vegetation_noise,
    side_visibility, hole_fraction, density_variation, outlier_fraction,
    colours
        As in :class:`OrchardScene`.
    stem_visibility : float
        Density of points on stems relative to ``density`` (few points).
    crown_shapes : tuple of str
        Crown shapes of the palms (:data:`CROWN_SHAPES`); each palm takes
        one of them at random (equal odds).  Default ``('arches',)``: the
        drooping fronds whose arches, 1.5-2.5 m from the centre, are the
        crown's highest points.  ``'domed'``: drooping fronds under a
        central dome (the top at the centre); ``'flat'``: near-horizontal
        fronds round a flat central plateau 2-4 m across; ``'spear'``:
        arches with a narrow central spear (0.25-0.45 m radius) rising
        0.5-1.5 m above them; ``'asymmetric'``: the fronds of one side
        reach 15-30 % further on the same curve (drooping lower at the
        tips), so that the crown's footprint lies off the stem's axis
        while its top stays over it (the truth stays at the crown centre,
        where the fronds leave the stem).  ``'spear_visible'``
        (:data:`EXTRA_CROWN_SHAPES`): a visible bundle of young fronds
        0.3-0.8 m across with a blunt top, 0.5-1.5 m above the fronds, is
        the crown's highest point; the open fronds spread from its base
        (their arches 0.5-1.5 m from the centre) and droop gently (0.2-1 m
        to their tips), so that touching crowns meet high.
    crown_tilt : bool
        The crown's plane leans with the stem (fronds on the lean side
        lower, those opposite higher); default False (crowns level).
    height_blocks : float
        Side (m) of square planting blocks along the planting grid, each
        of one age (its mean palm height uniform in the height range);
        0 (default): the age varies smoothly over about 40 m.
    tree_height_sd : float or None
        Tree-to-tree standard deviation of palm heights (m) about the age
        trend; ``None`` (default): 8 % of half the height range.
    broadleaf_scatter : float
        Fraction of the planting positions that hold a broadleaf tree
        (class 4) instead of a palm, scattered among the palms (0-0.3,
        default 0).
    cover_height : float
        Largest height (m) of the ground cover (class 3): 0.3 (default)
        for a low cover, up to 2 for tall grass and ferns.
    """

    size_x: float = 200.0
    size_y: float = 200.0
    density: float = 200.0
    origin: Tuple[float, float, float] = _DEFAULT_ORIGIN
    crs: str = _DEFAULT_CRS
    spacing: float = 8.5
    grid_azimuth: float = 20.0
    missing_palm_fraction: float = 0.07
    palm_height_min: float = 4.0
    palm_height_max: float = 18.0
    crown_diameter_min: float = 6.0
    crown_diameter_max: float = 11.0
    fronds_min: int = 15
    fronds_max: int = 30
    max_tilt: float = 6.0
    broadleaf_fraction: float = 0.15
    broadleaf_height_min: float = 5.0
    broadleaf_height_max: float = 12.0
    shrub_density: float = 40.0
    shrub_height_min: float = 0.5
    shrub_height_max: float = 2.0
    cover_fraction: float = 0.35
    terrain_relief: float = 2.0
    slope: float = 0.0
    slope_azimuth: float = 0.0
    ground_noise: float = 0.02
    vegetation_noise: float = 0.06
    side_visibility: float = 0.25
    stem_visibility: float = 0.04
    hole_fraction: float = 0.04
    density_variation: float = 0.3
    outlier_fraction: float = 2e-4
    colours: bool = True
    crown_shapes: Tuple[str, ...] = ("arches",)
    crown_tilt: bool = False
    height_blocks: float = 0.0
    tree_height_sd: Optional[float] = None
    broadleaf_scatter: float = 0.0
    cover_height: float = 0.3

    def __post_init__(self):
        _check_common(self)
        _check(self.spacing >= 3, "spacing must be at least 3 m.")
        _check(0 <= self.missing_palm_fraction < 1, "missing_palm_fraction must be in [0, 1).")
        _check(2.5 <= self.palm_height_min <= self.palm_height_max <= 40,
               "Palm heights must satisfy 2.5 <= palm_height_min <= palm_height_max <= 40 m.")
        _check(2 <= self.crown_diameter_min <= self.crown_diameter_max <= 20,
               "Crown diameters must satisfy 2 <= crown_diameter_min <= crown_diameter_max <= 20 m.")
        _check(3 <= self.fronds_min <= self.fronds_max <= 60,
               "Frond counts must satisfy 3 <= fronds_min <= fronds_max <= 60.")
        _check(0 <= self.max_tilt <= 30, "max_tilt must be in [0, 30] degrees.")
        _check(0 <= self.broadleaf_fraction <= 0.8, "broadleaf_fraction must be in [0, 0.8].")
        _check(2 <= self.broadleaf_height_min <= self.broadleaf_height_max <= 40,
               "Broadleaf heights must satisfy 2 <= min <= max <= 40 m.")
        _check(self.shrub_density >= 0, "shrub_density must be >= 0 per hectare.")
        _check(0.1 <= self.shrub_height_min <= self.shrub_height_max <= 5,
               "Shrub heights must satisfy 0.1 <= min <= max <= 5 m.")
        _check(0 <= self.cover_fraction <= 1, "cover_fraction must be in [0, 1].")
        _check(0 <= self.side_visibility <= 1 and 0 <= self.stem_visibility <= 1,
               "side_visibility and stem_visibility must be in [0, 1].")
        shapes = (self.crown_shapes,) if isinstance(self.crown_shapes, str) else self.crown_shapes
        _check(len(tuple(shapes)) > 0
               and all(c in CROWN_SHAPES + EXTRA_CROWN_SHAPES for c in shapes),
               f"crown_shapes must be a non-empty tuple of "
               f"{', '.join(CROWN_SHAPES + EXTRA_CROWN_SHAPES)} "
               f"(got {self.crown_shapes!r}).")
        object.__setattr__(self, "crown_shapes", tuple(shapes))
        _check(self.height_blocks == 0 or 5 <= self.height_blocks <= 1000,
               "height_blocks must be 0 (smooth ages) or a block side of 5-1000 m.")
        _check(self.tree_height_sd is None or 0 <= self.tree_height_sd <= 10,
               "tree_height_sd must be None (8 % of half the height range) or 0-10 m.")
        _check(0 <= self.broadleaf_scatter <= 0.3, "broadleaf_scatter must be in [0, 0.3].")
        _check(0.05 <= self.cover_height <= 2.0, "cover_height must be in [0.05, 2] m.")


# ---------------------------------------------------------------------------
# Smooth random fields
# ---------------------------------------------------------------------------

def _spectral_noise(rng, shape, cell, corr) -> np.ndarray:
    """Periodic Gaussian random field, zero mean, unit sd, shape ``shape`` (float32)."""
    ny, nx = shape
    white = rng.standard_normal(shape)
    spec = np.fft.rfft2(white)
    ky = np.fft.fftfreq(ny, d=cell)[:, None]
    kx = np.fft.rfftfreq(nx, d=cell)[None, :]
    spec *= np.exp(-2.0 * (math.pi * corr) ** 2 * (kx * kx + ky * ky))
    f = np.fft.irfft2(spec, s=shape)
    f -= f.mean()
    sd = f.std()
    if sd > 0:
        f /= sd
    return f.astype(np.float32)


def _bilinear_index(x, y, x0, y0, cell, nx, ny):
    """Flat indices of the 4 neighbours and the fractions, for a grid of ``ny x nx`` nodes."""
    fx = np.subtract(x, x0, dtype=np.float64)
    fx *= 1.0 / cell
    fy = np.subtract(y, y0, dtype=np.float64)
    fy *= 1.0 / cell
    ix = fx.astype(np.int64)
    np.minimum(ix, nx - 2, out=ix)
    np.maximum(ix, 0, out=ix)
    iy = fy.astype(np.int64)
    np.minimum(iy, ny - 2, out=iy)
    np.maximum(iy, 0, out=iy)
    fx -= ix
    np.minimum(fx, 1.0, out=fx)
    np.maximum(fx, 0.0, out=fx)
    fy -= iy
    np.minimum(fy, 1.0, out=fy)
    np.maximum(fy, 0.0, out=fy)
    iy *= nx
    iy += ix
    i01 = iy + 1
    i10 = iy + nx
    i11 = i10 + 1
    return (iy, i01, i10, i11), fx, fy


def _bilinear(values, idx, tx, ty):
    """Bilinear interpolation of a flat grid ``values`` (see :func:`_bilinear_index`)."""
    a = values.take(idx[0])
    b = values.take(idx[1])
    b -= a
    b *= tx
    a += b
    c = values.take(idx[2])
    d = values.take(idx[3])
    d -= c
    d *= tx
    c += d
    c -= a
    c *= ty
    a += c
    return a


class _Fields:
    """Several smooth random fields on one grid, evaluated bilinearly.

    ``__call__(x, y)`` returns float32 of shape ``(N, C)`` for local
    coordinates of shape ``(N,)``.
    """

    def __init__(self, rng, x0, y0, x1, y1, cell, corrs):
        self.x0, self.y0, self.cell = float(x0), float(y0), float(cell)
        self.nx = int(math.ceil((x1 - x0) / cell)) + 2
        self.ny = int(math.ceil((y1 - y0) / cell)) + 2
        grid = np.empty((self.ny, self.nx, len(corrs)), np.float32)
        for c, corr in enumerate(corrs):
            grid[:, :, c] = _spectral_noise(rng, (self.ny, self.nx), cell, corr)
        self.grid = grid
        self.chan = [np.ascontiguousarray(grid[:, :, c]).ravel() for c in range(len(corrs))]

    def index(self, x, y):
        """Interpolation index for local ``x, y`` (shared with :class:`_Terrain` on this grid)."""
        idx, tx, ty = _bilinear_index(x, y, self.x0, self.y0, self.cell, self.nx, self.ny)
        return idx, tx, ty, tx.astype(np.float32), ty.astype(np.float32)

    def at(self, index, channels=None):
        """Channel values, float32 of shape ``(N, C)``, at a precomputed :meth:`index`."""
        idx, _tx, _ty, tx, ty = index
        chans = range(len(self.chan)) if channels is None else channels
        out = np.empty((idx[0].size, len(chans)), np.float32)
        for k, c in enumerate(chans):
            out[:, k] = _bilinear(self.chan[c], idx, tx, ty)
        return out

    def __call__(self, x, y, channels=None):
        return self.at(self.index(x, y), channels)

    def inside_values(self, x0, y0, x1, y1):
        """Grid values whose cells lie in the box, shape ``(M, C)`` (for quantiles)."""
        i0 = int(max(0, math.floor((x0 - self.x0) / self.cell)))
        i1 = int(min(self.nx, math.ceil((x1 - self.x0) / self.cell) + 1))
        j0 = int(max(0, math.floor((y0 - self.y0) / self.cell)))
        j1 = int(min(self.ny, math.ceil((y1 - self.y0) / self.cell) + 1))
        return self.grid[j0:j1, i0:i1].reshape(-1, self.grid.shape[2])


class _Texture:
    """A periodic tile of fine noise mapped to ``[0, 1]`` (foliage clumps)."""

    def __init__(self, rng, cell, corr, n=256):
        f = _spectral_noise(rng, (n, n), cell, corr)
        self.tile = np.clip(0.5 + 0.25 * f, 0.0, 1.0).astype(np.float32)
        self.n, self.cell = n, float(cell)

    def __call__(self, x, y):
        fx = np.asarray(x) / self.cell
        fy = np.asarray(y) / self.cell
        ixf = np.floor(fx)
        iyf = np.floor(fy)
        tx = (fx - ixf).astype(np.float32)
        ty = (fy - iyf).astype(np.float32)
        n = self.n
        ix = ixf.astype(np.int64) % n
        iy = iyf.astype(np.int64) % n
        ix1 = (ix + 1) % n
        iy1 = (iy + 1) % n
        t = self.tile
        v0 = t[iy, ix] * (1 - tx) + t[iy, ix1] * tx
        v1 = t[iy1, ix] * (1 - tx) + t[iy1, ix1] * tx
        return v0 * (1 - ty) + v1 * ty


class _Terrain:
    """Smooth terrain: a mean slope plus a few long plane waves.

    The analytic surface is tabulated on the fields' grid (0.4-1 m) over
    the scene and interpolated bilinearly (error about 1 mm or less);
    points outside the grid use the analytic formula.  ``__call__(x, y)`` takes local
    coordinates of shape ``(N,)`` and returns absolute heights ``(N,)``.
    """

    def __init__(self, rng, size_x, size_y, z0, relief, slope, slope_azimuth, fields, waves=7):
        lam = np.exp(rng.uniform(math.log(25.0), math.log(250.0), waves))
        theta = rng.uniform(0, 2 * math.pi, waves)
        self.phase = rng.uniform(0, 2 * math.pi, waves)
        amp = lam ** 0.8
        amp *= (relief / 4.0) / math.sqrt(float(np.sum(amp ** 2)) / 2.0)
        self.amp = amp
        self.kx = 2 * math.pi / lam * np.cos(theta)
        self.ky = 2 * math.pi / lam * np.sin(theta)
        az = math.radians(slope_azimuth)
        s = slope / 100.0
        self.gx, self.gy = -s * math.sin(az), -s * math.cos(az)
        self.cx, self.cy = size_x / 2.0, size_y / 2.0
        self.z0 = float(z0)
        self.x0, self.y0, self.cell = fields.x0, fields.y0, fields.cell
        self.nx, self.ny = fields.nx, fields.ny
        self.x1 = self.x0 + (self.nx - 1) * self.cell
        self.y1 = self.y0 + (self.ny - 1) * self.cell
        gx = self.x0 + self.cell * np.arange(self.nx)
        gy = self.y0 + self.cell * np.arange(self.ny)
        X, Y = np.meshgrid(gx, gy)
        self.grid = self.exact(X.ravel(), Y.ravel())

    def exact(self, x, y):
        """The analytic terrain at local ``x, y`` (arrays of shape (N,))."""
        x = np.asarray(x, np.float64)
        y = np.asarray(y, np.float64)
        z = self.z0 + self.gx * (x - self.cx) + self.gy * (y - self.cy)
        z = np.array(z, dtype=np.float64, copy=True)
        t = np.empty_like(z)
        for a, kx, ky, ph in zip(self.amp, self.kx, self.ky, self.phase):
            np.multiply(x, kx, out=t)
            t += ky * y
            t += ph
            np.cos(t, out=t)
            t *= a
            z += t
        return z

    def at(self, index, x, y):
        """Heights at a precomputed :meth:`_Fields.index` of the points ``x, y``."""
        idx, tx, ty = index[:3]
        z = _bilinear(self.grid, idx, tx, ty)
        out = (x < self.x0) | (x > self.x1) | (y < self.y0) | (y > self.y1)
        if out.any():
            z[out] = self.exact(x[out], y[out])
        return z

    def __call__(self, x, y):
        x = np.asarray(x, np.float64)
        y = np.asarray(y, np.float64)
        idx = _bilinear_index(x, y, self.x0, self.y0, self.cell, self.nx, self.ny)
        return self.at(idx, x, y)


# ---------------------------------------------------------------------------
# Spatial buckets of objects
# ---------------------------------------------------------------------------

class _Buckets:
    """Objects listed per grid cell; ``lookup(x, y)`` gives ``(N, K)`` candidate ids (-1 padded)."""

    def __init__(self, bx0, by0, bx1, by1, x0, y0, x1, y1, cell):
        self.x0, self.y0, self.cell = float(x0), float(y0), float(cell)
        self.nx = max(1, int(math.ceil((x1 - x0) / cell)))
        self.ny = max(1, int(math.ceil((y1 - y0) / cell)))
        n = len(bx0)
        if n == 0:
            self.table = np.full((self.nx * self.ny, 1), -1, np.int32)
            return
        i0 = np.clip(np.floor((bx0 - self.x0) / cell), 0, self.nx - 1).astype(np.int64)
        i1 = np.clip(np.floor((bx1 - self.x0) / cell), 0, self.nx - 1).astype(np.int64)
        j0 = np.clip(np.floor((by0 - self.y0) / cell), 0, self.ny - 1).astype(np.int64)
        j1 = np.clip(np.floor((by1 - self.y0) / cell), 0, self.ny - 1).astype(np.int64)
        sx = i1 - i0 + 1
        sy = j1 - j0 + 1
        span = sx * sy
        obj = np.repeat(np.arange(n, dtype=np.int64), span)
        start = np.cumsum(span) - span
        k = np.arange(obj.size, dtype=np.int64) - start[obj]
        cells = (j0[obj] + k // sx[obj]) * self.nx + (i0[obj] + k % sx[obj])
        order = np.argsort(cells, kind="stable")
        cells, obj = cells[order], obj[order]
        counts = np.bincount(cells, minlength=self.nx * self.ny)
        first = np.cumsum(counts) - counts
        rank = np.arange(cells.size) - first[cells]
        table = np.full((self.nx * self.ny, max(1, int(counts.max()))), -1, np.int32)
        table[cells, rank] = obj
        self.table = table

    def lookup(self, x, y):
        ix = np.clip(((np.asarray(x) - self.x0) / self.cell).astype(np.int64), 0, self.nx - 1)
        iy = np.clip(((np.asarray(y) - self.y0) / self.cell).astype(np.int64), 0, self.ny - 1)
        return self.table[iy * self.nx + ix]


# ---------------------------------------------------------------------------
# Blobs: superellipsoid canopies (bushes, broadleaf crowns, shrubs)
# ---------------------------------------------------------------------------

_K_POLY = 64
_TAPER = 0.12


def _harmonic(h, c, s):
    """Radius modulation ``1 + sum h_k (cos k theta, sin k theta)`` for k = 2, 3, 4."""
    c2 = c * c
    s2 = s * s
    m = 1.0 + h[..., 0] * (c2 - s2) + h[..., 1] * (2 * c * s)
    m += h[..., 2] * (c * (4 * c2 - 3)) + h[..., 3] * (s * (3 - 4 * s2))
    m += h[..., 4] * (8 * c2 * c2 - 8 * c2 + 1) + h[..., 5] * (4 * c * s * (c2 - s2))
    return m


class _Blobs:
    """Irregular superellipsoid canopies.

    In a blob's frame ``(u, v)`` (``u`` along ``alpha``), normalised
    coordinates ``U = u / ra, V = v / rb`` give the footprint radius
    ``r = (|U|^p + |V|^p)^(1/p) / m(theta)`` (``m``: harmonics 2-4), so the
    footprint is ``r < 1``.  The canopy spans ``bottom`` to
    ``bottom + c_low`` (the equator, where the footprint is widest) to
    ``H = bottom + c_low + c_up``; the top surface is
    ``bottom + c_low + c_up (1 - r^q)^(1/q) (1 - tex T(x, y) r)`` whose
    maximum ``H`` is at the centre.  Below the equator photogrammetry sees
    a near-vertical wall (the footprint outline, tapering by ``_TAPER``
    towards ``bottom``), never the underside; side points cover the wall's
    upper ``side_low`` fraction and the steep upper sides.  Heights are relative to the local
    terrain (``zref is None``) or to a fixed base height ``zref`` (rigid
    trees).
    """

    def __init__(self, cx, cy, alpha, length, width, p, q, bottom, c_low, c_up, harm,
                 tex_amp, texture, domain, cell, zref=None, side_low=1.0):
        self.cx = np.asarray(cx, np.float64)
        self.cy = np.asarray(cy, np.float64)
        n = self.cx.size
        self.n = n
        self.ca = np.cos(alpha)
        self.sa = np.sin(alpha)
        self.p = np.asarray(p, np.float64)
        self.q = np.asarray(q, np.float64)
        self.harm = np.asarray(harm, np.float64).reshape(n, 6)
        self.bottom = np.asarray(bottom, np.float64)
        self.c_low = np.asarray(c_low, np.float64)
        self.c_up = np.asarray(c_up, np.float64)
        self.height = self.bottom + self.c_low + self.c_up
        self.tex_amp = np.broadcast_to(np.asarray(tex_amp, np.float64), (n,)).copy()
        self.texture = texture
        self.zref = None if zref is None else np.asarray(zref, np.float64)
        self.side_low = float(side_low)
        # normalised footprint polygon -> scale so extents equal length x width
        th = np.linspace(0, 2 * math.pi, _K_POLY, endpoint=False)
        ct, st = np.cos(th)[None, :], np.sin(th)[None, :]
        rho = _harmonic(self.harm[:, None, :], ct, st) / (
            np.abs(ct) ** self.p[:, None] + np.abs(st) ** self.p[:, None]) ** (1 / self.p[:, None])
        U, V = rho * ct, rho * st
        self.ra = np.asarray(length, np.float64) / np.maximum(U.max(1) - U.min(1), 1e-9)
        self.rb = np.asarray(width, np.float64) / np.maximum(V.max(1) - V.min(1), 1e-9)
        u = U * self.ra[:, None]
        v = V * self.rb[:, None]
        self.poly_x = self.cx[:, None] + u * self.ca[:, None] - v * self.sa[:, None]
        self.poly_y = self.cy[:, None] + u * self.sa[:, None] + v * self.ca[:, None]
        seg = np.hypot(np.diff(self.poly_x, axis=1, append=self.poly_x[:, :1]),
                       np.diff(self.poly_y, axis=1, append=self.poly_y[:, :1]))
        self.perimeter = seg.sum(1)
        margin = 0.01 + 0.02 * np.maximum(self.ra, self.rb)
        self.bx0 = self.poly_x.min(1) - margin
        self.bx1 = self.poly_x.max(1) + margin
        self.by0 = self.poly_y.min(1) - margin
        self.by1 = self.poly_y.max(1) + margin
        self.buckets = _Buckets(self.bx0, self.by0, self.bx1, self.by1, *domain, cell)

    # -- geometry -------------------------------------------------------------
    def _r(self, i, x, y):
        dx = x - self.cx[i]
        dy = y - self.cy[i]
        ca, sa = self.ca[i], self.sa[i]
        U = (dx * ca + dy * sa) / self.ra[i]
        V = (dy * ca - dx * sa) / self.rb[i]
        rho = np.hypot(U, V)
        rho = np.maximum(rho, 1e-12)
        p = self.p[i]
        n = (np.abs(U) ** p + np.abs(V) ** p) ** (1.0 / p)
        return n / _harmonic(self.harm[i], U / rho, V / rho)

    def _profile(self, i, r):
        q = self.q[i]
        return np.maximum(1.0 - np.minimum(r, 1.0) ** q, 0.0) ** (1.0 / q)

    def _candidates(self, x, y):
        """Yield ``(sel, ids)`` pairs of point indices and blob ids within bounding boxes."""
        if self.n == 0 or len(x) == 0:
            return
        cand = self.buckets.lookup(x, y)
        for k in range(cand.shape[1]):
            ids = cand[:, k]
            sel = np.flatnonzero(ids >= 0)
            if sel.size == 0:
                break
            i = ids[sel]
            xs, ys = x[sel], y[sel]
            ok = (xs > self.bx0[i]) & (xs < self.bx1[i]) & (ys > self.by0[i]) & (ys < self.by1[i])
            yield sel[ok], i[ok]

    def top(self, x, y, g):
        """Highest canopy surface over points.

        Parameters
        ----------
        x, y : ndarray of shape (N,)
            Local coordinates.
        g : ndarray of shape (N,)
            Terrain height at the points.

        Returns
        -------
        z : ndarray of shape (N,), float64
            Absolute height of the top surface, ``-inf`` outside all blobs.
        ids : ndarray of shape (N,), int32
            Blob id, ``-1`` outside.
        """
        n = len(x)
        best = np.full(n, -np.inf)
        bid = np.full(n, -1, np.int32)
        for sel, i in self._candidates(x, y):
            xs, ys = x[sel], y[sel]
            r = self._r(i, xs, ys)
            inside = r < 1.0
            sel, i, r, xs, ys = sel[inside], i[inside], r[inside], xs[inside], ys[inside]
            if sel.size == 0:
                continue
            tex = self.texture(xs, ys) if self.texture is not None else 0.0
            z = self.bottom[i] + self.c_low[i] + self.c_up[i] * self._profile(i, r) * (
                1.0 - self.tex_amp[i] * tex * r)
            z += g[sel] if self.zref is None else self.zref[i]
            better = z > best[sel]
            best[sel[better]] = z[better]
            bid[sel[better]] = i[better]
        return best, bid

    def inside(self, x, y, z, g, own):
        """Boolean ``(N,)``: points inside the volume of a blob other than ``own``."""
        out = np.zeros(len(x), bool)
        for sel, i in self._candidates(x, y):
            keep = i != own[sel]
            sel, i = sel[keep], i[keep]
            if sel.size == 0:
                continue
            r = self._r(i, x[sel], y[sel])
            prof = self._profile(i, r)
            base = g[sel] if self.zref is None else self.zref[i]
            zz = z[sel] - base
            eq = self.bottom[i] + self.c_low[i]
            e = np.minimum((eq - zz) / self.c_low[i], 1.0)        # depth below the equator
            wall = (zz <= eq) & (zz >= self.bottom[i]) & (r < 1.0 - _TAPER * e)
            hit = wall | ((r < 1.0) & (zz > eq) & (zz < eq + self.c_up[i] * prof))
            out[sel[hit]] = True
        return out

    def side_points(self, ids, visibility_density, rng, terrain):
        """Points on the steep sides (oblique views) of blobs ``ids``.

        Parameters
        ----------
        ids : ndarray of shape (M,)
            Blobs to sample.
        visibility_density : float
            Expected points per m^2 of side surface.

        Returns
        -------
        x, y, z : ndarray of shape (P,)
            Local ``x, y`` and absolute ``z`` (no noise yet).
        owner : ndarray of shape (P,), int32
            Blob id of each point.
        """
        ids = np.asarray(ids, np.int64)
        counts = rng.poisson(visibility_density * self.side_area(ids))
        owner = np.repeat(ids, counts).astype(np.int32)
        m = owner.size
        if m == 0:
            e = np.empty(0)
            return e, e, e, owner
        i = owner
        e = rng.uniform(-self.side_low, 0.35, m)   # -1 bottom, 0 equator, >0 upper sides
        th = rng.uniform(0, 2 * math.pi, m)
        ct, st = np.cos(th), np.sin(th)
        p = self.p[i]
        rho = _harmonic(self.harm[i], ct, st) / (np.abs(ct) ** p + np.abs(st) ** p) ** (1 / p)
        q = self.q[i]
        shrink = np.where(e < 0, 1.0 - _TAPER * np.abs(e),
                          (1.0 - np.abs(e) ** q) ** (1.0 / q))
        rho *= shrink
        u = rho * ct * self.ra[i]
        v = rho * st * self.rb[i]
        x = self.cx[i] + u * self.ca[i] - v * self.sa[i]
        y = self.cy[i] + u * self.sa[i] + v * self.ca[i]
        zrel = self.bottom[i] + self.c_low[i] + np.where(e < 0, self.c_low[i], self.c_up[i]) * e
        base = terrain(x, y) if self.zref is None else self.zref[i]
        return x, y, base + zrel, owner

    def side_area(self, ids=None):
        """Area (m^2) of the sides sampled by :meth:`side_points`, shape (M,)."""
        ids = slice(None) if ids is None else ids
        return self.perimeter[ids] * (self.side_low * self.c_low[ids] + 0.35 * self.c_up[ids])

    def mask(self, x, y):
        """Boolean ``(N,)``: inside any footprint."""
        out = np.zeros(len(x), bool)
        for sel, i in self._candidates(x, y):
            out[sel[self._r(i, x[sel], y[sel]) < 1.0]] = True
        return out


# ---------------------------------------------------------------------------
# Palms
# ---------------------------------------------------------------------------

class _Palms:
    """Palm crowns of drooping fronds plus a central core of spear leaves.

    Frond ``j`` of palm ``i`` leaves the stem top at azimuth ``az`` with the
    axis profile ``z(s) = t0 s - kappa s^2`` over the horizontal distance
    ``s`` in ``[0, reach]`` (rises, then droops); leaflets give it a width
    ``w(s)`` (a bare petiole near the stem) and droop sideways.  Between
    fronds, near the crown edge, the ground is visible.  The core is
    ``core_h (1 - (rho / core_r)^core_p)`` (``core_p`` 2: a paraboloid; 1-1.5
    a spear; 6-8 a flat top).  A leaning crown (``lean``, the tangent of
    the tilt times its direction's ``(cos, sin)``, shape ``(n, 2)``) adds
    ``-lean . (x - cx, y - cy)`` to the whole crown.
    """

    def __init__(self, cx, cy, ztop, az, t0, kappa, reach, wmax, nf, phi0, core_r, core_h,
                 domain, cell, core_p=None, lean=None):
        self.cx, self.cy, self.ztop = cx, cy, ztop
        self.n = cx.size
        self.F = az.shape[1] if az.ndim == 2 else 1
        self.az, self.t0, self.kappa, self.reach, self.wmax = (
            a.reshape(-1) for a in (az, t0, kappa, reach, wmax))
        self.nf, self.phi0 = nf, phi0
        self.core_r, self.core_h = core_r, core_h
        self.core_p = None if core_p is None or np.all(core_p == 2.0) else np.asarray(core_p)
        self.lean = None if lean is None or not np.any(lean) else np.asarray(lean, np.float64)
        self.R = reach.max(axis=1) if self.n else np.zeros(0)
        self.buckets = _Buckets(cx - self.R, cy - self.R, cx + self.R, cy + self.R, *domain, cell)

    def top(self, x, y):
        """Highest crown surface: absolute ``z`` ``(N,)`` (``-inf`` outside) and palm ids ``(N,)``."""
        n = len(x)
        best = np.full(n, -np.inf)
        bid = np.full(n, -1, np.int32)
        if self.n == 0 or n == 0:
            return best, bid
        cand = self.buckets.lookup(x, y)
        two_pi = 2 * math.pi
        for k in range(cand.shape[1]):
            ids = cand[:, k]
            sel = np.flatnonzero(ids >= 0)
            if sel.size == 0:
                break
            i = ids[sel]
            dx = x[sel] - self.cx[i]
            dy = y[sel] - self.cy[i]
            rho = np.hypot(dx, dy)
            ok = rho < self.R[i]
            sel, i, dx, dy, rho = sel[ok], i[ok], dx[ok], dy[ok], rho[ok]
            if sel.size == 0:
                continue
            phi = np.arctan2(dy, dx)
            nf = self.nf[i]
            # crown core (spear leaves and frond bases)
            if self.core_p is None:
                zc = np.where(rho < self.core_r[i],
                              self.core_h[i] * (1.0 - (rho / self.core_r[i]) ** 2), -np.inf)
            else:
                zc = np.where(rho < self.core_r[i], self.core_h[i] * (
                    1.0 - np.minimum(rho / self.core_r[i], 1.0) ** self.core_p[i]), -np.inf)
            zloc = zc
            j0 = np.round(((phi - self.phi0[i]) % two_pi) * nf / two_pi).astype(np.int64)
            for dj in (-2, -1, 0, 1, 2):
                j = (j0 + dj) % nf
                f = i.astype(np.int64) * self.F + j
                d = (phi - self.az[f] + math.pi) % two_pi - math.pi
                s = rho * np.cos(d)
                lat = np.abs(rho * np.sin(d))
                reach = self.reach[f]
                frac = s / reach
                w = self.wmax[f] * np.sin(math.pi * np.clip((frac - 0.15) / 0.85, 0.0, 1.0)) ** 0.7
                half = np.maximum(0.5 * w, 0.07)
                hit = (s > 0) & (frac <= 1.0) & (lat <= half)
                zf = self.t0[f] * s - self.kappa[f] * s * s - lat * (0.2 + 0.5 * frac)
                zloc = np.where(hit & (zf > zloc), zf, zloc)
            z = self.ztop[i] + zloc
            if self.lean is not None:
                z -= self.lean[i, 0] * dx + self.lean[i, 1] * dy
            better = z > best[sel]
            best[sel[better]] = z[better]
            bid[sel[better]] = i[better]
        return best, bid


def _frond_apex(t0, kappa, reach):
    """Highest point (m above the stem top) of fronds ``t0 s - kappa s^2``, ``s`` in [0, reach]."""
    apex_s = t0 / (2 * kappa)
    return np.where(apex_s < reach, np.where(t0 > 0, t0 * t0 / (4 * kappa), 0.0),
                    t0 * reach - kappa * reach ** 2)


def _stem_points(bx, by, bz, tx, ty, tz, radius, counts, rng, ids):
    """Points on straight (tilted) stems from base ``b`` to top ``t``; arrays of shape (P,)."""
    owner = np.repeat(np.asarray(ids, np.int64), counts)
    k = np.repeat(np.arange(len(counts)), counts)
    m = owner.size
    t = rng.random(m) ** 0.8
    th = rng.uniform(0, 2 * math.pi, m)
    r = radius[k]
    x = bx[k] + t * (tx[k] - bx[k]) + r * np.cos(th)
    y = by[k] + t * (ty[k] - by[k]) + r * np.sin(th)
    z = bz[k] + t * (tz[k] - bz[k])
    return x, y, z, owner.astype(np.int32)


# ---------------------------------------------------------------------------
# Truth and scene containers
# ---------------------------------------------------------------------------

class _TruthTerrain:
    """The true terrain of a scene's truth (``origin`` and the scene model ``_model``)."""

    def _local(self, x, y):
        return (np.asarray(x, np.float64) - self.origin[0]).ravel(), \
               (np.asarray(y, np.float64) - self.origin[1]).ravel()

    def ground_z(self, x, y) -> np.ndarray:
        """True terrain height at absolute ``x, y`` (same shape as ``x``)."""
        shape = np.shape(x)
        return self._model.terrain(*self._local(x, y)).reshape(shape)

    def height_above_ground(self, xyz) -> np.ndarray:
        """``z - ground_z(x, y)`` for points of shape (N, 3) -> (N,)."""
        xyz = np.asarray(xyz, np.float64)
        return xyz[:, 2] - self.ground_z(xyz[:, 0], xyz[:, 1])


@dataclass(frozen=True)
class OrchardTruth(_TruthTerrain):
    """What an orchard scene really contains (absolute coordinates throughout).

    Attributes
    ----------
    crs : str
    origin : ndarray of shape (3,)
        The scene's south-west corner and mean terrain height.
    bounds : tuple of 4 float
        ``(xmin, ymin, xmax, ymax)``.
    bushes : dict of str -> ndarray of shape (B,)
        ``bush_id``, ``x``, ``y`` (centre), ``height`` (top above ground),
        ``width`` (across the row), ``length`` (along the row), ``row``.
    footprints : list of ndarray of shape (K, 2)
        Bush footprint polygons (open rings, counter-clockwise), index =
        bush id.  Use them (or :meth:`bush_mask`) as obstacle truth.
    rows : dict of str -> ndarray
        ``start``, ``end`` of shape (R, 2): row axis end points;
        ``offset`` (R,): across-row position of each row axis (m, along
        ``across``); ``spacing`` (R-1,): distance to the previous row.
    row_direction, across : ndarray of shape (2,)
        Unit vectors along and across the rows.
    classes : dict
        :data:`ORCHARD_CLASSES`.
    """

    crs: str
    origin: np.ndarray
    bounds: Tuple[float, float, float, float]
    bushes: Dict[str, np.ndarray]
    footprints: List[np.ndarray]
    rows: Dict[str, np.ndarray]
    row_direction: np.ndarray
    across: np.ndarray
    classes: Dict[int, str]
    _model: object = field(repr=False, compare=False)

    def bush_mask(self, x, y) -> np.ndarray:
        """Boolean (same shape as ``x``): inside a bush footprint (obstacle)."""
        shape = np.shape(x)
        return self._model.bushes.mask(*self._local(x, y)).reshape(shape)

    def bush_cells(self, grid, rule: str = "touched", sub: int = 5) -> np.ndarray:
        """Obstacle truth of the cells of a grid (``GridSpec``), boolean ``(height, width)``.

        ``rule='centre'``: a cell is an obstacle when its centre lies inside a
        bush footprint.  ``rule='touched'`` (default): when any part of it
        does -- the conservative rasterisation of obstacles for a ground
        robot (GDAL's ``ALL_TOUCHED``), evaluated on ``sub`` x ``sub``
        sub-cell centres (1 cm at 5 cm cells): a cell half covered by a bush
        wall is not driveable.  Only cells next to a centre-rule obstacle
        cell are supersampled (footprints are much larger than cells).
        """
        if rule not in ("centre", "touched"):
            raise ValueError("rule must be 'centre' or 'touched'")
        xs, ys = grid.centres()
        out = np.zeros((ys.size, xs.size), bool)
        for r0 in range(0, ys.size, 512):                 # row blocks: bounded memory
            X, Y = np.meshgrid(xs, ys[r0:r0 + 512])
            out[r0:r0 + 512] = self.bush_mask(X, Y)
        if rule == "centre":
            return out
        near = out.copy()                                  # 8-neighbours of obstacle cells
        near[1:] |= out[:-1]
        near[:-1] |= out[1:]
        near[:, 1:] |= near[:, :-1].copy()
        near[:, :-1] |= near[:, 1:].copy()
        rr, cc = np.nonzero(near & ~out)
        if rr.size:
            cx, cy = xs[cc], ys[rr]
            hit = np.zeros(rr.size, bool)
            offs = ((np.arange(sub) + 0.5) / sub - 0.5) * grid.cell
            for dx in offs:
                for dy in offs:
                    todo = ~hit
                    hit[todo] = self.bush_mask(cx[todo] + dx, cy[todo] + dy)
            out[rr[hit], cc[hit]] = True
        return out

    def tall_grass_mask(self, x, y) -> np.ndarray:
        """Boolean (same shape as ``x``): inside the tall-grass patch (bushes or not)."""
        shape = np.shape(x)
        return self._model.tall_mask(*self._local(x, y)).reshape(shape)

    def grid(self, cell: float = 0.5):
        """Truth rasters on a grid snapped to ``cell``.

        Returns
        -------
        grid : GridSpec
        ground : ndarray of shape (height, width), float64
            Terrain height at cell centres.
        bushes : ndarray of shape (height, width), bool
            Cell centre inside a bush footprint.
        """
        from ..core.io.raster import snapped_grid
        g = snapped_grid(*self.bounds, cell, bytes_per_cell=9, what="truth grid")
        xs, ys = g.centres()
        X, Y = np.meshgrid(xs, ys)
        return g, self.ground_z(X, Y), self.bush_mask(X, Y)


@dataclass(frozen=True)
class PlantationTruth(_TruthTerrain):
    """What a plantation scene really contains (absolute coordinates).

    Attributes
    ----------
    crs, origin, bounds, classes
        As in :class:`OrchardTruth` (classes: :data:`PLANTATION_CLASSES`).
    trees : dict of str -> ndarray of shape (T,)
        ``tree_id``, ``x``, ``y`` (crown centre / top seen from above, after
        tilt), ``height`` (highest crown point above the terrain at
        ``x, y``), ``crown_diameter``, ``species`` (``'palm'`` or
        ``'broadleaf'``), ``stem_x``, ``stem_y`` (stem base), ``tilt``
        (degrees), ``shape`` (the crown shape, ``'broadleaf'`` for broadleaf
        trees).  Palms come first; the id is the point instance.
    shrubs : dict of str -> ndarray of shape (S,)
        ``x``, ``y``, ``height``, ``diameter``.
    broadleaf_patch : ndarray of shape (K, 2)
        Outline of the broadleaf patch (empty when there is none).
    """

    crs: str
    origin: np.ndarray
    bounds: Tuple[float, float, float, float]
    trees: Dict[str, np.ndarray]
    shrubs: Dict[str, np.ndarray]
    broadleaf_patch: np.ndarray
    classes: Dict[int, str]
    _model: object = field(repr=False, compare=False)

    def tree_at(self, x, y) -> np.ndarray:
        """Int32 (same shape as ``x``): id of the tree crown seen from above, -1 for none."""
        shape = np.shape(x)
        xl, yl = self._local(x, y)
        return self._model.crown_top(xl, yl)[1].reshape(shape)

    def tree_rows(self) -> List[dict]:
        """The tree table as a list of dicts (CSV-ready)."""
        t = self.trees
        return [{"tree_id": int(t["tree_id"][k]), "x": float(t["x"][k]), "y": float(t["y"][k]),
                 "height": float(t["height"][k]), "crown_diameter": float(t["crown_diameter"][k]),
                 "species": str(t["species"][k])} for k in range(len(t["tree_id"]))]


@dataclass(frozen=True)
class Scene:
    """A synthetic point cloud with its truth.

    Attributes
    ----------
    xyz : ndarray of shape (N, 3), float64
        Absolute projected coordinates.
    labels : ndarray of shape (N,), uint8
        Truth class (see :data:`ORCHARD_CLASSES`, :data:`PLANTATION_CLASSES`).
    rgb : ndarray of shape (N, 3), uint16, or None
        16-bit colours (8-bit values times 257).
    instance : ndarray of shape (N,), int32
        Bush / tree id, -1 for none.
    truth : OrchardTruth or PlantationTruth
    crs : str
    kind : str
        ``'orchard'`` or ``'plantation'``.
    """

    xyz: np.ndarray
    labels: np.ndarray
    rgb: np.ndarray | None
    instance: np.ndarray
    truth: object
    crs: str
    kind: str

    def __len__(self) -> int:
        return int(self.labels.shape[0])

    @property
    def origin(self) -> np.ndarray:
        """The scene origin, shape (3,)."""
        return self.truth.origin

    @property
    def classes(self) -> Dict[int, str]:
        return self.truth.classes


# ---------------------------------------------------------------------------
# Shared sampling machinery
# ---------------------------------------------------------------------------

def _palette(entries):
    pal = np.full((256, 3), 128.0, np.float32)
    for code, rgb in entries.items():
        pal[code] = rgb
    return pal


_ORCHARD_PALETTE = _palette({2: (132, 108, 82), 3: (98, 128, 62), 4: (150, 152, 88),
                             5: (62, 102, 46), 7: (90, 90, 90), 18: (200, 200, 205)})
_PLANTATION_PALETTE = _palette({2: (140, 112, 84), 3: (92, 124, 60), 4: (48, 94, 42),
                                5: (86, 118, 56), 7: (90, 90, 90), 18: (200, 200, 205)})


class _Model:
    """Layout shared by both scene kinds: terrain, density/hole fields, tiling."""

    kind = ""
    classes: Dict[int, str] = {}
    palette = _ORCHARD_PALETTE

    def _init_common(self, p, rng, field_cell, corrs):
        # coarser fields for very large scenes (at most ~8 million grid cells)
        field_cell = max(field_cell, math.sqrt(p.size_x * p.size_y / 8e6))
        self.p = p
        self.W, self.H = float(p.size_x), float(p.size_y)
        self.origin = np.array(p.origin, np.float64)
        pad = 2.0
        self.domain = (-pad, -pad, self.W + pad, self.H + pad)
        self.fields = _Fields(rng, -pad, -pad, self.W + pad, self.H + pad, field_cell,
                              (3.0, 1.0) + tuple(corrs))
        self.terrain = _Terrain(rng, self.W, self.H, p.origin[2], p.terrain_relief,
                                p.slope, p.slope_azimuth, self.fields)
        vals = self.fields.inside_values(0, 0, self.W, self.H)
        self.hole_thr = (np.quantile(vals[:, 1], 1 - p.hole_fraction)
                         if p.hole_fraction > 0 else np.inf)
        keep = self._keep_prob(vals[:, 0], vals[:, 1])
        self.keep_max = float(1 + 1.7 * p.density_variation) if p.density_variation > 0 else 1.0
        self.keep_mean = max(float(keep.mean()), 1e-3)
        self._boost = self.keep_max / self.keep_mean
        self.tint_seed = int(rng.integers(2 ** 31))
        return vals

    def _keep_prob(self, f0, f1):
        p = self.p
        k = np.clip(1.0 + p.density_variation * f0, 0.3, 1.0 + 1.7 * p.density_variation)
        return np.where(f1 > self.hole_thr, 0.0, k)

    def _accept(self, x, y, rng):
        f = self.fields(x, y, channels=[0, 1])
        prob = self._keep_prob(f[:, 0], f[:, 1]) / self.keep_max
        return rng.random(len(x)) < prob

    def _nadir(self, box, rng, density):
        """Uniform points in a box, cell by cell (serpentine order), after patchy thinning."""
        x0, y0, x1, y1 = box
        w, h = x1 - x0, y1 - y0
        target = min(max(math.sqrt(16.0 / density), 0.25), 4.0)
        nx = max(1, int(round(w / target)))
        ny = max(1, int(round(h / target)))
        cw, ch = w / nx, h / ny
        col = np.tile(np.arange(nx, dtype=np.float64), (ny, 1))
        col[1::2] = col[1::2, ::-1]
        cx = x0 + col.ravel() * cw
        cy = y0 + np.repeat(np.arange(ny, dtype=np.float64), nx) * ch
        # intensity from the (smooth) density field at cell centres; holes are cut per point
        k = self._keep_prob(self.fields(cx + 0.5 * cw, cy + 0.5 * ch, channels=[0])[:, 0], -np.inf)
        counts = rng.poisson(density / self.keep_mean * cw * ch * k)
        x = np.repeat(cx, counts)
        y = np.repeat(cy, counts)
        m = x.size
        u = rng.random(m)
        u *= cw
        x += u
        rng.random(m, out=u)
        u *= ch
        y += u
        if np.isfinite(self.hole_thr):
            keep = self.fields(x, y, channels=[1])[:, 0] <= self.hole_thr
            x, y = x[keep], y[keep]
        return x, y

    def tiles(self, tile_size):
        if tile_size is None:
            tile_size = min(max(math.sqrt(_TARGET_TILE_POINTS / self.p.density), 10.0), 1000.0)
        _check(tile_size > 0, f"The tile size must be positive (got {tile_size}).")
        nx = max(1, int(math.ceil(self.W / tile_size - 1e-9)))
        ny = max(1, int(math.ceil(self.H / tile_size - 1e-9)))
        for j in range(ny):
            for i in range(nx):
                yield (j, i), (i * tile_size, j * tile_size,
                               min((i + 1) * tile_size, self.W), min((j + 1) * tile_size, self.H))

    def _outliers(self, z, g, lab, inst, rng, high_range):
        n = len(z)
        k = int(rng.poisson(self.p.outlier_fraction * n)) if n else 0
        if k == 0:
            return
        idx = np.unique(rng.integers(0, n, k))
        low = rng.random(idx.size) < 0.5
        il, ih = idx[low], idx[~low]
        z[il] = g[il] - rng.uniform(0.3, 3.0, il.size)
        lab[il] = _OUT_LOW
        z[ih] = z[ih] + rng.uniform(*high_range, ih.size)
        lab[ih] = _OUT_HIGH
        inst[idx] = -1

    def _tints(self, n):
        """Per-object colour factors, shape (n, 3), float32 (reproducible)."""
        rng = np.random.default_rng(self.tint_seed)
        return (0.86 + 0.28 * rng.random((max(n, 1), 3))).astype(np.float32)

    def _colours(self, lab, inst, side, rng):
        n = len(lab)
        if not self.p.colours:
            return None
        col = self.palette[lab]
        bright = rng.random(n, dtype=np.float32)
        bright *= 0.36
        bright += 0.82
        bright[side] *= 0.8
        col *= bright[:, None]
        has = np.flatnonzero(inst >= 0)
        if has.size:
            col[has] *= self.tint[inst[has]]
        out = np.flatnonzero(lab >= _OUT_LOW)
        if out.size:
            col[out] = (60 + 140 * rng.random(out.size, dtype=np.float32))[:, None]
        np.minimum(col, 255.0, out=col)
        col *= 257.0
        return col.astype(np.uint16)

    def _finish(self, x, y, z, lab, inst, side, g, rng, high_range):
        self._outliers(z, g, lab, inst, rng, high_range)
        rgb = self._colours(lab, inst, side, rng)
        xyz = np.empty((len(x), 3), np.float64)
        xyz[:, 0] = x + self.origin[0]
        xyz[:, 1] = y + self.origin[1]
        xyz[:, 2] = z
        return Scene(xyz, lab, rgb, inst, self.truth, self.p.crs, self.kind)


def _ar_normal(rng, n, rho=0.6):
    """Unit normal sequence with correlation ``rho`` between neighbours (shape (n,))."""
    if n <= 0:
        return np.zeros(0)
    e = rng.standard_normal(n + 2)
    # moving average with kernel [a, 1, a]: lag-1 correlation 2a / (1 + 2a^2) = rho (rho <= 0.7)
    rho = min(rho, 0.7)
    a = (1.0 - math.sqrt(1.0 - 2.0 * rho * rho)) / (2.0 * rho) if rho > 0 else 0.0
    k = np.array([a, 1.0, a])
    s = np.convolve(e, k, mode="valid")
    return s / math.sqrt(float(np.sum(k * k)))


def _truncnorm(rng, n, mean, sd, lo, hi):
    v = mean + sd * _ar_normal(rng, n)
    return np.clip(v, lo, hi)


def _side_survival(blobs, terrain, rng, sample=200):
    """Fraction of side points of ``blobs`` not hidden inside a neighbour (estimated)."""
    if blobs.n == 0:
        return 1.0
    ids = rng.choice(blobs.n, min(sample, blobs.n), replace=False)
    dens = 1000.0 / max(float(np.mean(blobs.side_area(ids))), 1e-6)
    x, y, z, own = blobs.side_points(ids, dens, rng, terrain)
    if x.size == 0:
        return 1.0
    return float(1.0 - blobs.inside(x, y, z, terrain(x, y), own).mean())


# ---------------------------------------------------------------------------
# Orchard
# ---------------------------------------------------------------------------

class _OrchardModel(_Model):
    kind = "orchard"
    classes = ORCHARD_CLASSES
    palette = _ORCHARD_PALETTE
    # field channels after density (0) and holes (1)
    _BARE, _SHORT, _TALL, _TALLH = 2, 3, 4, 5

    def __init__(self, p: OrchardScene, seed: int):
        rng = np.random.default_rng(seed)
        vals = self._init_common(p, rng, 0.4, (3.0, 0.8, 12.0, 2.0))
        self.bare_thr = np.quantile(vals[:, self._BARE], 1 - p.bare_fraction) if p.bare_fraction > 0 \
            else np.inf
        if p.tall_grass_fraction >= 1:
            self.tall_thr = -np.inf
        elif p.tall_grass_fraction <= 0:
            self.tall_thr = np.inf
        else:
            self.tall_thr = float(np.quantile(vals[:, self._TALL], 1 - p.tall_grass_fraction))
        self.texture = _Texture(rng, 0.04, 0.07)
        self._layout(rng)
        self._build_truth()
        self.tint = self._tints(self.bushes.n)

    # -- layout -------------------------------------------------------------
    def _layout(self, rng):
        p = self.p
        az = math.radians(p.row_azimuth)
        d = np.array([math.sin(az), math.cos(az)])      # along the rows
        nrm = np.array([math.cos(az), -math.sin(az)])   # across
        self.d, self.nrm = d, nrm
        corners = np.array([[0, 0], [self.W, 0], [0, self.H], [self.W, self.H]], float)
        c = np.array([self.W / 2, self.H / 2])
        v = (corners - c) @ nrm
        hl = p.headland
        vmin, vmax = v.min() + hl * 0.5, v.max() - hl * 0.5
        n_max = int((vmax - vmin) / p.row_spacing_min) + 2
        gaps = rng.uniform(p.row_spacing_min, p.row_spacing_max, n_max)
        offs = vmin + rng.uniform(0.3, 1.0) * p.row_spacing_min + np.concatenate([[0], np.cumsum(gaps[1:])])
        offs = offs[offs <= vmax]
        # intersect each row line c + o*nrm + t*d with the box shrunk by the headland
        lo = np.array([hl, hl])
        hi = np.array([self.W - hl, self.H - hl])
        tmin = np.full(offs.size, -np.inf)
        tmax = np.full(offs.size, np.inf)
        for k in range(2):
            base = c[k] + offs * nrm[k]
            if abs(d[k]) < 1e-12:
                bad = (base < lo[k]) | (base > hi[k])
                tmin[bad], tmax[bad] = np.inf, -np.inf
            else:
                t1, t2 = (lo[k] - base) / d[k], (hi[k] - base) / d[k]
                tmin = np.maximum(tmin, np.minimum(t1, t2))
                tmax = np.minimum(tmax, np.maximum(t1, t2))
        ok = (tmax - tmin > 3.0) & bool(np.all(hi - lo > 1.0))
        offs, tmin, tmax = offs[ok], tmin[ok], tmax[ok]
        self.row_offset, self.row_t0, self.row_t1 = offs, tmin, tmax
        # bushes along each row
        cx, cy, row, alongs = [], [], [], []
        for r in range(offs.size):
            L = tmax[r] - tmin[r]
            nb = int(L / p.bush_spacing) + 3
            steps = p.bush_spacing * rng.uniform(0.85, 1.15, nb)
            t = tmin[r] + 0.5 * steps[0] + np.concatenate([[0], np.cumsum(steps[1:])])
            t = t[t <= tmax[r] - 0.3 * p.bush_spacing]
            lateral = rng.normal(0, 0.04, t.size)
            pos = c[None, :] + (offs[r] + lateral)[:, None] * nrm[None, :] + t[:, None] * d[None, :]
            cx.append(pos[:, 0])
            cy.append(pos[:, 1])
            row.append(np.full(t.size, r))
            alongs.append(t)
        cx, cy, row = (np.concatenate(a) if a else np.zeros(0) for a in (cx, cy, row))
        row = row.astype(np.int64)
        nb = cx.size
        # gaps: missing bushes, sometimes in runs
        miss = rng.random(nb) < p.missing_bush_fraction * 0.7
        run = np.roll(miss, 1) & (rng.random(nb) < 0.45) & (np.roll(row, 1) == row)
        miss |= run
        keep = ~miss
        cx, cy, row = cx[keep], cy[keep], row[keep]
        nb = cx.size
        self.row = row
        H = _truncnorm(rng, nb, p.bush_height_mean, p.bush_height_sd,
                       max(0.25, p.bush_height_mean - 2.8 * p.bush_height_sd),
                       p.bush_height_mean + 2.8 * p.bush_height_sd)
        Wd = _truncnorm(rng, nb, p.bush_width_mean, p.bush_width_sd,
                        max(0.25, p.bush_width_mean - 2.8 * p.bush_width_sd),
                        p.bush_width_mean + 2.8 * p.bush_width_sd)
        Ln = p.bush_spacing * p.bush_overlap * rng.uniform(0.85, 1.15, nb)
        bottom = rng.uniform(0.0, 0.08, nb) * H
        c_low = (H - bottom) * rng.uniform(0.38, 0.5, nb)
        c_up = H - bottom - c_low
        harm = rng.normal(0, 1, (nb, 6)) * np.array([0.05, 0.05, 0.04, 0.04, 0.03, 0.03])
        alpha = math.atan2(d[1], d[0]) + rng.normal(0, 0.05, nb)
        self.bushes = _Blobs(cx, cy, alpha, Ln, Wd, rng.uniform(2.0, 3.2, nb), rng.uniform(1.8, 2.6, nb),
                             bottom, c_low, c_up, harm, 0.08, self.texture, self.domain, 1.0)
        # expected extra (side) points per m^2, removed from the nadir density
        side_area = float(np.sum(self.bushes.side_area()))
        self.side_density = p.side_visibility * p.density
        survive = _side_survival(self.bushes, self.terrain, rng)
        extra = self.side_density * side_area * survive / (self.W * self.H)
        self.nadir_density = max(p.density - extra, 0.5 * p.density)
        self.alleys = self._grass_alleys(rng, offs, tmin, tmax) if p.tall_grass_rows > 0 else None

    def _grass_alleys(self, rng, offs, tmin, tmax):
        """The overgrown alleys: across-row ranges ``lo, hi`` and along-row ranges ``t0, t1``, shape (A,)."""
        p = self.p
        na = offs.size - 1
        if na < 1:
            return None
        k = min(na, max(1, int(round(p.tall_grass_rows * na))))
        pick = np.sort(rng.choice(na, k, replace=False))
        margin = rng.uniform(0.3, 0.75, (k, 2)) * p.bush_width_mean
        lo = offs[pick] + margin[:, 0]
        hi = offs[pick + 1] - margin[:, 1]
        t0 = np.minimum(tmin[pick], tmin[pick + 1])
        t1 = np.maximum(tmax[pick], tmax[pick + 1])
        ok = hi > lo + 0.2
        return (lo[ok], hi[ok], t0[ok], t1[ok]) if ok.any() else None

    def _alley_grass(self, x, y):
        """Inside an overgrown alley (bool, shape (N,)) and the height ramp there (0-1, float32)."""
        n = len(x)
        inside = np.zeros(n, bool)
        ramp = np.zeros(n, np.float32)
        if self.alleys is None or n == 0:
            return inside, ramp
        lo, hi, t0, t1 = self.alleys
        dx = np.asarray(x, np.float64) - self.W / 2
        dy = np.asarray(y, np.float64) - self.H / 2
        v = dx * self.nrm[0] + dy * self.nrm[1]
        t = dx * self.d[0] + dy * self.d[1]
        a = np.clip(np.searchsorted(lo, v) - 1, 0, lo.size - 1)   # the strips are sorted, disjoint
        edge = np.minimum(np.minimum(v - lo[a], hi[a] - v), np.minimum(t - t0[a], t1[a] - t))
        inside = edge > 0
        ramp[inside] = np.minimum(edge[inside] / 0.3, 1.0)
        return inside, ramp

    def _build_truth(self):
        b = self.bushes
        o = self.origin
        uv_d = self.d
        # extents along / across rows from the polygons
        pu = (b.poly_x * uv_d[0] + b.poly_y * uv_d[1])
        pv = (b.poly_x * self.nrm[0] + b.poly_y * self.nrm[1])
        bushes = {
            "bush_id": np.arange(b.n, dtype=np.int32),
            "x": b.cx + o[0], "y": b.cy + o[1],
            "height": b.height.copy(),
            "width": pv.max(1) - pv.min(1),
            "length": pu.max(1) - pu.min(1),
            "row": self.row.astype(np.int32),
        }
        foot = [np.column_stack([b.poly_x[k] + o[0], b.poly_y[k] + o[1]]) for k in range(b.n)]
        c = np.array([self.W / 2, self.H / 2])
        start = c + self.row_offset[:, None] * self.nrm + self.row_t0[:, None] * self.d + o[:2]
        end = c + self.row_offset[:, None] * self.nrm + self.row_t1[:, None] * self.d + o[:2]
        rows = {"start": start, "end": end, "offset": self.row_offset.copy(),
                "spacing": np.diff(self.row_offset)}
        self.truth = OrchardTruth(self.p.crs, o.copy(), (o[0], o[1], o[0] + self.W, o[1] + self.H),
                                  bushes, foot, rows, self.d.copy(), self.nrm.copy(),
                                  dict(ORCHARD_CLASSES), self)

    def tall_mask(self, x, y):
        patch = self.fields(x, y, channels=[self._TALL])[:, 0] > self.tall_thr
        return patch | self._alley_grass(x, y)[0] if self.alleys is not None else patch

    # -- sampling -----------------------------------------------------------
    def sample(self, box, rng) -> Scene:
        p = self.p
        x, y = self._nadir(box, rng, self.nadir_density)
        n = x.size
        index = self.fields.index(x, y)
        g = self.terrain.at(index, x, y)
        ztop, inst = self.bushes.top(x, y, g)
        veg = inst >= 0
        if p.bush_porosity > 0 and veg.any():
            # see-through walls: some rays pass the outer foliage, to the ground or inner branches
            vi = np.flatnonzero(veg)
            r = np.minimum(self.bushes._r(inst[vi], x[vi], y[vi]), 1.0)
            passes = rng.random(vi.size) < p.bush_porosity * (0.4 + 0.6 * r)
            to_ground = passes & (rng.random(vi.size) < 0.5)
            inner = vi[passes & ~to_ground]
            ztop[inner] = g[inner] + rng.uniform(0.15, 0.9, inner.size) * (ztop[inner] - g[inner])
            through = vi[to_ground]
            veg[through] = False
            inst[through] = -1
        z = np.empty(n)
        lab = np.empty(n, np.uint8)
        nv = int(veg.sum())
        sv = p.vegetation_noise
        z[veg] = ztop[veg] + rng.normal(0, sv, nv) - rng.exponential(sv, nv) * (rng.random(nv) < 0.35)
        lab[veg] = _BUSH
        og = np.flatnonzero(~veg)
        f = self.fields.at(index, channels=[self._BARE, self._SHORT, self._TALL, self._TALLH])[og]
        del index
        gg = g[og]
        m = og.size
        tall = f[:, 2] > self.tall_thr
        ramp = np.clip((f[:, 2] - self.tall_thr) / 0.5, 0.0, 1.0)
        if self.alleys is not None:
            in_alley, alley_ramp = self._alley_grass(x[og], y[og])
            tall |= in_alley
            np.maximum(ramp, alley_ramp, out=ramp)
        bare = (f[:, 0] > self.bare_thr) & ~tall
        h_tall = p.tall_grass_height * np.clip(0.55 + 0.15 * f[:, 3] + 0.3 * ramp, 0.3, 1.0)
        h_short = p.short_grass_height * np.clip(0.6 + 0.3 * f[:, 1], 0.2, 1.0)
        u = rng.random(m)
        zg = np.where(tall, h_tall * (0.7 + 0.3 * u), np.where(bare, 0.0, h_short * (0.5 + 0.5 * u)))
        zg += rng.normal(0, 1, m) * np.where(tall, 1.5 * p.ground_noise,
                                             np.where(bare, p.ground_noise, 1.2 * p.ground_noise))
        # tall grass cannot exceed its height: reflect the noise below it
        over = tall & (zg > h_tall)
        zg[over] = 2 * h_tall[over] - zg[over]
        z[og] = gg + zg
        lab[og] = np.where(tall, _TALL, np.where(bare, _GROUND, _GRASS))
        side = np.zeros(n, bool)
        # side points of bushes whose box meets this tile
        b = self.bushes
        x0, y0, x1, y1 = box
        ids = np.flatnonzero((b.bx1 > x0) & (b.bx0 < x1) & (b.by1 > y0) & (b.by0 < y1))
        if ids.size and self.side_density > 0:
            sx, sy, sz, sid = b.side_points(ids, self.side_density * self._boost, rng, self.terrain)
            keep = (sx >= x0) & (sx < x1) & (sy >= y0) & (sy < y1)
            sx, sy, sz, sid = sx[keep], sy[keep], sz[keep], sid[keep]
            keep = self._accept(sx, sy, rng)
            sx, sy, sz, sid = sx[keep], sy[keep], sz[keep], sid[keep]
            sg = self.terrain(sx, sy)
            keep = ~b.inside(sx, sy, sz, sg, sid)
            sx, sy, sz, sid, sg = sx[keep], sy[keep], sz[keep], sid[keep], sg[keep]
            k = sx.size
            sz = np.maximum(sz + rng.normal(0, sv, k), sg + 0.01)
            x = np.concatenate([x, sx])
            y = np.concatenate([y, sy])
            z = np.concatenate([z, sz])
            g = np.concatenate([g, sg])
            lab = np.concatenate([lab, np.full(k, _BUSH, np.uint8)])
            inst = np.concatenate([inst, sid])
            side = np.concatenate([side, np.ones(k, bool)])
        return self._finish(x, y, z, lab, inst, side, g, rng, (1.0, 25.0))


# ---------------------------------------------------------------------------
# Plantation
# ---------------------------------------------------------------------------

class _PlantationModel(_Model):
    kind = "plantation"
    classes = PLANTATION_CLASSES
    palette = _PLANTATION_PALETTE
    _COVER, _COVERH, _AGE = 2, 3, 4

    def __init__(self, p: PlantationScene, seed: int):
        rng = np.random.default_rng(seed)
        # The family's extra axes (shapes, blocks, scattered trees) draw from a second
        # stream, so that a scene without them is the same as before they existed.
        self.rng_x = np.random.default_rng([seed, 0x9A1])
        self.block_seed = int(self.rng_x.integers(2 ** 31))
        vals = self._init_common(p, rng, 1.0, (5.0, 1.5, 40.0))
        self.cover_thr = (np.quantile(vals[:, self._COVER], 1 - p.cover_fraction)
                          if p.cover_fraction > 0 else np.inf)
        self.texture_bl = _Texture(rng, 0.1, 0.35)
        self.texture_sh = _Texture(rng, 0.05, 0.12)
        self._layout(rng)
        self.tint = self._tints(self.palms.n + self.broadleaf.n)

    # -- layout -------------------------------------------------------------
    def _patch_radius(self, th):
        return self.patch_r * _harmonic(self.patch_h, np.cos(th), np.sin(th))

    def _in_patch(self, x, y):
        if self.patch_r <= 0:
            return np.zeros(np.shape(x), bool)
        dx, dy = x - self.patch_c[0], y - self.patch_c[1]
        return np.hypot(dx, dy) < self._patch_radius(np.arctan2(dy, dx))

    def _layout(self, rng):
        p = self.p
        W, H = self.W, self.H
        # broadleaf patch: an irregular disc in one part of the scene
        self.patch_r = math.sqrt(p.broadleaf_fraction * W * H / math.pi)
        self.patch_h = rng.normal(0, 1, 6) * np.array([0.12, 0.12, 0.06, 0.06, 0.04, 0.04])
        corner = rng.integers(4)
        fx = 0.2 if corner % 2 == 0 else 0.8
        fy = 0.2 if corner // 2 == 0 else 0.8
        self.patch_c = np.array([fx * W, fy * H]) + rng.normal(0, 0.03, 2) * [W, H]
        # palms on a triangular grid
        s = p.spacing
        dyr = s * math.sqrt(3) / 2
        R = math.hypot(W, H) / 2 + s
        ni, nj = int(R / dyr) + 1, int(R / s) + 2
        ii, jj = np.meshgrid(np.arange(-ni, ni + 1), np.arange(-nj, nj + 1), indexing="ij")
        u = (jj * s + (ii % 2) * s / 2 + rng.uniform(0, s)).ravel()
        v = (ii * dyr + rng.uniform(0, dyr)).ravel()
        ga = math.radians(p.grid_azimuth)
        along = np.array([math.sin(ga), math.cos(ga)])
        acr = np.array([math.cos(ga), -math.sin(ga)])
        bx = W / 2 + u * along[0] + v * acr[0] + rng.normal(0, 0.2, u.size)
        by = H / 2 + u * along[1] + v * acr[1] + rng.normal(0, 0.2, u.size)
        margin = 1.5
        ok = (bx > margin) & (bx < W - margin) & (by > margin) & (by < H - margin)
        ok &= rng.random(bx.size) >= p.missing_palm_fraction
        ok &= ~self._in_patch(bx, by)
        bx, by, u, v = bx[ok], by[ok], u[ok], v[ok]
        # broadleaf trees scattered among the palms, on planting positions
        scatter = self.rng_x.random(bx.size) < p.broadleaf_scatter
        self.scatter_xy = (bx[scatter], by[scatter], u[scatter], v[scatter])
        keep = ~scatter
        self._make_palms(rng, bx[keep], by[keep], u[keep], v[keep])
        self._make_broadleaf(rng)
        self._make_shrubs(rng)
        self._build_truth()
        # extra points (sides, stems) taken off the nadir density
        area = W * H
        self.side_density = p.side_visibility * p.density
        self.stem_density = p.stem_visibility * p.density
        bl = self.broadleaf
        sh = self.shrubs
        side_area = float(np.sum(bl.side_area())) * _side_survival(bl, self.terrain, rng) + \
            float(np.sum(sh.side_area())) * _side_survival(sh, self.terrain, rng)
        stem_area = float(np.sum(2 * math.pi * self.stem_r * self.stem_len)) + \
            float(np.sum(2 * math.pi * self.bl_stem_r * bl.bottom))
        extra = (self.side_density * side_area + self.stem_density * stem_area) / area
        self.nadir_density = max(p.density - extra, 0.5 * p.density)

    def _height_trend(self, bx, by, u, v):
        """Mean palm height (m) of the planting age at positions of shape (n,)."""
        p = self.p
        lo, hi = p.palm_height_min + 0.2, p.palm_height_max - 0.2
        mid, half = (lo + hi) / 2, (hi - lo) / 2
        if p.height_blocks <= 0:
            age = self.fields(bx, by, channels=[self._AGE])[:, 0].astype(np.float64)
            return mid + 0.75 * half * np.tanh(age)
        # square blocks along the planting grid, one age (mean height) each, drawn
        # from the block's own generator (independent of the order of the calls)
        bs = float(p.height_blocks)
        ku = np.floor(np.asarray(u) / bs).astype(np.int64) + 2 ** 20
        kv = np.floor(np.asarray(v) / bs).astype(np.int64) + 2 ** 20
        out = np.empty(ku.size)
        for k, (a, b) in enumerate(zip(ku.tolist(), kv.tolist())):
            out[k] = np.random.default_rng([self.block_seed, a, b]).uniform(lo, hi)
        return out

    def _make_palms(self, rng, bx, by, u, v):
        p = self.p
        rx = self.rng_x
        n = bx.size
        F = int(p.fronds_max)
        lo, hi = p.palm_height_min + 0.2, p.palm_height_max - 0.2
        half = (hi - lo) / 2
        gauss = rng.standard_normal(n)
        sd = 0.08 * half if p.tree_height_sd is None else float(p.tree_height_sd)
        target = np.clip(self._height_trend(bx, by, u, v) + sd * gauss, lo, hi)
        frac_h = (target - p.palm_height_min) / max(p.palm_height_max - p.palm_height_min, 1e-9)
        dspan = p.crown_diameter_max - p.crown_diameter_min
        D = np.clip(p.crown_diameter_min + dspan * (0.25 + 0.5 * frac_h) + rng.normal(0, 0.18 * dspan, n),
                    p.crown_diameter_min, p.crown_diameter_max)
        nf = rng.integers(p.fronds_min, p.fronds_max + 1, n)
        phi0 = rng.uniform(0, 2 * math.pi, n)
        j = np.arange(F)[None, :]
        valid = j < nf[:, None]
        step = 2 * math.pi / nf[:, None]
        az = phi0[:, None] + j * step + rng.normal(0, 0.08, (n, F)) * step
        a = rng.random((n, F))                               # 0 young/upright .. 1 old/drooping
        # crown shapes (second stream; every draw made for every palm, used or not)
        shape = np.asarray(p.crown_shapes)[rx.integers(len(p.crown_shapes), size=n)]
        psi = rx.uniform(0, 2 * math.pi, n)                   # asymmetry: the long side
        ecc = rx.uniform(0.15, 0.30, n)
        u_core = rx.random((4, n))
        is_ = {k: shape == k for k in CROWN_SHAPES + EXTRA_CROWN_SHAPES}
        toward = np.cos(az - psi[:, None])                    # +1 on the long side
        if is_["domed"].any():
            a = np.where(is_["domed"][:, None], 0.55 + 0.45 * a, a)
        t0 = np.tan(np.radians(65.0 - 50.0 * a))
        flat = is_["flat"][:, None]
        if flat.any():
            t0 = np.where(flat, np.tan(np.radians(4.0 + 8.0 * a)), t0)
        rel = (0.78 + 0.22 * a) * rng.uniform(0.92, 1.0, (n, F))
        rel = np.where(valid, rel, 0.0)
        rel /= rel.max(1, keepdims=True)
        reach = np.where(valid, rel * (D / 2)[:, None], 1e-3)
        stem_est = np.maximum(target - 2.0, 1.0)
        z_tip = (0.6 - 3.6 * a) * (D / 9.0)[:, None] + rng.normal(0, 0.15, (n, F))
        if flat.any():
            z_tip = np.where(flat, (-0.1 - 0.5 * a) * (D / 9.0)[:, None] + 0.3 * (z_tip - (
                0.6 - 3.6 * a) * (D / 9.0)[:, None]), z_tip)
        z_tip = np.maximum(z_tip, -0.5 * stem_est[:, None])
        kappa = np.maximum((t0 * reach - z_tip) / reach ** 2, 1e-3)
        sv = is_["spear_visible"][:, None]
        if sv.any():
            # the youngest fronds are the spear bundle; the open ones arch 0.5-1.5 m from
            # the centre (further for the younger ones) and droop gently to their tips
            s_apex = 0.5 + 1.0 * (1.0 - a)
            drop = (0.2 + 0.8 * a) * (D / 9.0)[:, None]
            k_sv = drop / np.maximum(reach - s_apex, 0.5) ** 2
            kappa = np.where(sv, k_sv, kappa)
            t0 = np.where(sv, 2.0 * k_sv * s_apex, t0)
        if is_["asymmetric"].any():
            # the fronds of the long side follow the same curve further out (lower tips)
            reach = np.where(is_["asymmetric"][:, None] & valid,
                             reach * (1.0 + ecc[:, None] * toward), reach)
        apex = np.where(valid, _frond_apex(t0, kappa, reach), -np.inf)
        core_r = rng.uniform(0.8, 1.2, n)
        core_h = rng.uniform(0.5, 0.9, n)
        core_p = np.full(n, 2.0)
        top_f = np.maximum(apex.max(1), 0.0) if n else np.zeros(0)
        for name, r_c, h_c, p_c in (
                # narrow spear leaves above the arches
                ("spear", 0.25 + 0.2 * u_core[0], top_f + 0.5 + 1.0 * u_core[1], 1.5),
                # a dome over drooping fronds: the top at the centre
                ("domed", (0.28 + 0.1 * u_core[0]) * D / 2, top_f + 0.4 + 0.5 * u_core[1], 2.0),
                # a flat plateau 0.2-0.4 D across, a little above the level fronds
                ("flat", (0.10 + 0.10 * u_core[0]) * D, top_f + 0.05 + 0.15 * u_core[1], 8.0),
                # a bundle of young fronds 0.3-0.8 m across with a blunt, visible top
                ("spear_visible", 0.15 + 0.25 * u_core[0], top_f + 0.5 + 1.0 * u_core[1],
                 3.0 + 2.0 * u_core[2])):
            m = is_[name]
            if m.any():
                core_r = np.where(m, r_c, core_r)
                core_h = np.where(m, h_c, core_h)
                core_p = np.where(m, p_c, core_p)
        rise = np.maximum(apex.max(1), core_h)
        wmax = rng.uniform(1.1, 1.7, (n, F)) * (D / 9.0)[:, None]
        az = np.where(valid, az, 1e3)                         # far away: never hit
        # stems: tilt displaces the crown
        tilt = np.minimum(np.abs(rng.normal(0, p.max_tilt / 2.5, n)), p.max_tilt)
        tdir = rng.uniform(0, 2 * math.pi, n)
        hs = np.maximum(target - rise, 1.0)                   # vertical stem height
        disp = hs * np.tan(np.radians(tilt))
        cx = bx + disp * np.cos(tdir)
        cy = by + disp * np.sin(tdir)
        gb = self.terrain(bx, by)
        ztop = gb + hs
        lean = None
        if p.crown_tilt and n:
            # the crown's plane leans with the stem: its highest point moves away from the lean
            tt = np.tan(np.radians(tilt))
            lean = np.column_stack([tt * np.cos(tdir), tt * np.sin(tdir)])
            t_eff = t0 - tt[:, None] * np.cos(az - tdir[:, None])
            apex_t = np.where(valid, _frond_apex(t_eff, kappa, reach), -np.inf)
            rr = np.linspace(0.0, 1.0, 65)[None, :] * core_r[:, None]
            core_t = np.max(core_h[:, None] * (1 - (rr / core_r[:, None]) ** core_p[:, None])
                            + tt[:, None] * rr, axis=1)
            rise = np.maximum(apex_t.max(1), core_t)
        self.palm_height = ztop + rise - self.terrain(cx, cy)
        self.palm_D = 2 * reach.max(1) if n else np.zeros(0)
        self.palm_tilt = tilt
        self.palm_shape = shape
        self.stem_base = (bx, by, gb)
        self.stem_top = (cx, cy, ztop - 0.3)
        self.stem_r = rng.uniform(0.3, 0.45, n)
        self.stem_len = hs / np.maximum(np.cos(np.radians(tilt)), 1e-3)
        self.palms = _Palms(cx, cy, ztop, az, t0, kappa, reach, wmax, nf, phi0, core_r, core_h,
                            self.domain, 3.0, core_p=core_p, lean=lean)

    def _make_broadleaf(self, rng):
        p = self.p
        if self.patch_r > 0:
            sp = 7.0
            r = self.patch_r * 1.3
            gx, gy = np.meshgrid(np.arange(-r, r, sp), np.arange(-r, r, sp))
            x = self.patch_c[0] + gx.ravel() + rng.uniform(-2, 2, gx.size)
            y = self.patch_c[1] + gy.ravel() + rng.uniform(-2, 2, gx.size)
            ok = self._in_patch(x, y) & (rng.random(x.size) > 0.12)
            ok &= (x > 1.5) & (x < self.W - 1.5) & (y > 1.5) & (y < self.H - 1.5)
            x, y = x[ok], y[ok]
        else:
            x = y = np.zeros(0)
        H = rng.uniform(p.broadleaf_height_min, p.broadleaf_height_max, x.size)
        att = self._broadleaf_attributes(rng, H)
        sx, sy, su, sv = self.scatter_xy
        if sx.size:
            # trees among the palms: about as tall as the palms of their block
            rx = self.rng_x
            hs = np.clip(self._height_trend(sx, sy, su, sv) * rx.uniform(0.75, 1.15, sx.size),
                         3.0, 40.0)
            sat = self._broadleaf_attributes(rx, hs)
            x, y, H = np.concatenate([x, sx]), np.concatenate([y, sy]), np.concatenate([H, hs])
            att = {k: np.concatenate([att[k], sat[k]]) for k in att}
        zref = self.terrain(x, y)
        self.broadleaf = _Blobs(x, y, att["alpha"], att["D"], att["width"], att["p"], att["q"],
                                att["bottom"], att["c_low"], att["c_up"], att["harm"], 0.12,
                                self.texture_bl, self.domain, 3.0, zref=zref, side_low=0.5)
        self.bl_stem_r = att["stem_r"]

    @staticmethod
    def _broadleaf_attributes(rng, H):
        """Crown attributes of broadleaf trees of heights ``H`` (n,): dict of (n,) arrays."""
        n = H.size
        D = np.clip(1.5 + 0.5 * H + rng.normal(0, 0.8, n), 3.0, 10.0)
        c_up = D / 2 * rng.uniform(0.5, 0.75, n)
        c_low = D / 2 * rng.uniform(0.3, 0.5, n)
        room = np.maximum(H - 1.0, 0.5)
        scale = np.minimum(1.0, room / (c_up + c_low))
        c_up, c_low = c_up * scale, c_low * scale
        bottom = H - c_up - c_low
        harm = rng.normal(0, 1, (n, 6)) * np.array([0.07, 0.07, 0.05, 0.05, 0.04, 0.04])
        out = {"D": D, "c_up": c_up, "c_low": c_low, "bottom": bottom, "harm": harm}
        out["alpha"] = rng.uniform(0, math.pi, n)
        out["width"] = D * rng.uniform(0.85, 1.0, n)
        out["p"] = rng.uniform(1.8, 2.3, n)
        out["q"] = rng.uniform(1.6, 2.2, n)
        out["stem_r"] = rng.uniform(0.12, 0.25, n)
        return out

    def _make_shrubs(self, rng):
        p = self.p
        n = int(rng.poisson(p.shrub_density * self.W * self.H / 1e4))
        x = rng.uniform(1.0, self.W - 1.0, n)
        y = rng.uniform(1.0, self.H - 1.0, n)
        H = rng.uniform(p.shrub_height_min, p.shrub_height_max, n)
        D = np.clip(H * rng.uniform(0.8, 1.6, n), 0.6, 3.0)
        bottom = rng.uniform(0.0, 0.05, n) * H
        c_low = (H - bottom) * rng.uniform(0.35, 0.5, n)
        c_up = H - bottom - c_low
        harm = rng.normal(0, 1, (n, 6)) * np.array([0.08, 0.08, 0.06, 0.06, 0.04, 0.04])
        self.shrubs = _Blobs(x, y, rng.uniform(0, math.pi, n), D, D * rng.uniform(0.7, 1.0, n),
                             rng.uniform(1.8, 2.4, n), rng.uniform(1.6, 2.2, n), bottom, c_low, c_up,
                             harm, 0.12, self.texture_sh, self.domain, 2.0)

    def _build_truth(self):
        o = self.origin
        pl, bl, sh = self.palms, self.broadleaf, self.shrubs
        npalm = pl.n
        self.bl_offset = npalm
        species = np.array(["palm"] * npalm + ["broadleaf"] * bl.n, dtype="<U9")
        bl_diam = 0.5 * (bl.poly_x.max(1) - bl.poly_x.min(1) + bl.poly_y.max(1) - bl.poly_y.min(1)) \
            if bl.n else np.zeros(0)
        trees = {
            "tree_id": np.arange(npalm + bl.n, dtype=np.int32),
            "x": np.concatenate([pl.cx, bl.cx]) + o[0],
            "y": np.concatenate([pl.cy, bl.cy]) + o[1],
            "height": np.concatenate([self.palm_height, bl.height]),
            "crown_diameter": np.concatenate([self.palm_D, bl_diam]),
            "species": species,
            "stem_x": np.concatenate([self.stem_base[0], bl.cx]) + o[0],
            "stem_y": np.concatenate([self.stem_base[1], bl.cy]) + o[1],
            "tilt": np.concatenate([self.palm_tilt, np.zeros(bl.n)]),
            "shape": np.concatenate([self.palm_shape.astype("<U10"),
                                     np.full(bl.n, "broadleaf", dtype="<U10")]),
        }
        shrubs = {"x": sh.cx + o[0], "y": sh.cy + o[1], "height": sh.height.copy(),
                  "diameter": 0.5 * (sh.poly_x.max(1) - sh.poly_x.min(1) + sh.poly_y.max(1)
                                     - sh.poly_y.min(1)) if sh.n else np.zeros(0)}
        if self.patch_r > 0:
            th = np.linspace(0, 2 * math.pi, 96, endpoint=False)
            rr = self._patch_radius(th)
            patch = np.column_stack([self.patch_c[0] + rr * np.cos(th) + o[0],
                                     self.patch_c[1] + rr * np.sin(th) + o[1]])
        else:
            patch = np.zeros((0, 2))
        self.truth = PlantationTruth(self.p.crs, o.copy(), (o[0], o[1], o[0] + self.W, o[1] + self.H),
                                     trees, shrubs, patch, dict(PLANTATION_CLASSES), self)

    def crown_top(self, x, y):
        """Top crown surface of palms and broadleaf: z ``(N,)`` and tree id ``(N,)``."""
        g = self.terrain(x, y)
        zp, ip = self.palms.top(x, y)
        zb, ib = self.broadleaf.top(x, y, g)
        use_b = zb > zp
        z = np.where(use_b, zb, zp)
        ids = np.where(use_b, ib + self.bl_offset, ip).astype(np.int32)
        ids[~np.isfinite(z) | (z <= g)] = -1
        return z, ids

    # -- sampling -----------------------------------------------------------
    def sample(self, box, rng) -> Scene:
        p = self.p
        x, y = self._nadir(box, rng, self.nadir_density)
        n = x.size
        index = self.fields.index(x, y)
        g = self.terrain.at(index, x, y)
        f = self.fields.at(index, channels=[self._COVER, self._COVERH])
        del index
        cover = f[:, 0] > self.cover_thr
        h_cov = np.where(cover, 0.05 + 0.25 * np.clip(0.5 + 0.3 * f[:, 1], 0.0, 1.0), 0.0)
        if p.cover_height != 0.3:
            h_cov *= p.cover_height / 0.3
        z = g + h_cov * rng.random(n) ** 0.5 + rng.normal(0, p.ground_noise, n) * np.where(cover, 1.5, 1.0)
        lab = np.where(cover, _LOWVEG, _GROUND).astype(np.uint8)
        inst = np.full(n, -1, np.int32)
        sv = p.vegetation_noise
        ztop = np.maximum(z, g + h_cov)
        for obj, code, offset in ((self.shrubs, _LOWVEG, None), (self.broadleaf, _BROADLEAF, self.bl_offset),
                                  (self.palms, _PALM, 0)):
            zo, io = obj.top(x, y) if obj is self.palms else obj.top(x, y, g)
            win = zo > ztop
            k = int(win.sum())
            if k == 0:
                continue
            ztop[win] = zo[win]
            z[win] = zo[win] + rng.normal(0, sv, k) - rng.exponential(sv, k) * (rng.random(k) < 0.35)
            lab[win] = code
            inst[win] = -1 if offset is None else io[win] + offset
        side = np.zeros(n, bool)
        x0, y0, x1, y1 = box
        parts = []
        # sides of broadleaf crowns and shrubs
        for obj, code, offset in ((self.broadleaf, _BROADLEAF, self.bl_offset), (self.shrubs, _LOWVEG, None)):
            ids = np.flatnonzero((obj.bx1 > x0) & (obj.bx0 < x1) & (obj.by1 > y0) & (obj.by0 < y1))
            if ids.size == 0 or self.side_density <= 0:
                continue
            sx, sy, sz, sid = obj.side_points(ids, self.side_density * self._boost, rng, self.terrain)
            parts.append((sx, sy, sz, sid, code, offset, obj))
        # stems of palms and broadleaf trees
        for bx_, by_, bz_, tx_, ty_, tz_, rad, length, code, offset in (
                (*self.stem_base, *self.stem_top, self.stem_r, self.stem_len, _PALM, 0),
                (self.broadleaf.cx, self.broadleaf.cy, self.broadleaf.zref, self.broadleaf.cx,
                 self.broadleaf.cy, self.broadleaf.zref + self.broadleaf.bottom, self.bl_stem_r,
                 self.broadleaf.bottom, _BROADLEAF, self.bl_offset)):
            ids = np.flatnonzero((np.maximum(bx_, tx_) + 1 > x0) & (np.minimum(bx_, tx_) - 1 < x1)
                                 & (np.maximum(by_, ty_) + 1 > y0) & (np.minimum(by_, ty_) - 1 < y1))
            if ids.size == 0 or self.stem_density <= 0:
                continue
            counts = rng.poisson(self.stem_density * self._boost * 2 * math.pi * rad[ids] * length[ids])
            sx, sy, sz, sid = _stem_points(bx_[ids], by_[ids], bz_[ids], tx_[ids], ty_[ids], tz_[ids],
                                           rad[ids], counts, rng, ids)
            parts.append((sx, sy, sz, sid, code, offset, None))
        xs, ys, zs, gs, labs, insts = [x], [y], [z], [g], [lab], [inst]
        for sx, sy, sz, sid, code, offset, obj in parts:
            keep = (sx >= x0) & (sx < x1) & (sy >= y0) & (sy < y1)
            sx, sy, sz, sid = sx[keep], sy[keep], sz[keep], sid[keep]
            keep = self._accept(sx, sy, rng)
            sx, sy, sz, sid = sx[keep], sy[keep], sz[keep], sid[keep]
            sg = self.terrain(sx, sy)
            if obj is not None:
                keep = ~obj.inside(sx, sy, sz, sg, sid)
                # sides under a taller crown (palm, or a tree over a shrub) are hidden
                cover = self.palms.top(sx, sy)[0]
                if obj is self.shrubs:
                    cover = np.maximum(cover, self.broadleaf.top(sx, sy, sg)[0])
                keep &= cover < sz
                sx, sy, sz, sid, sg = sx[keep], sy[keep], sz[keep], sid[keep], sg[keep]
            k = sx.size
            xs.append(sx)
            ys.append(sy)
            zs.append(np.maximum(sz + rng.normal(0, sv, k), sg + 0.01))
            gs.append(sg)
            labs.append(np.full(k, code, np.uint8))
            insts.append(np.full(k, -1, np.int32) if offset is None else (sid + offset).astype(np.int32))
        side = np.concatenate([side] + [np.ones(a.size, bool) for a in xs[1:]])
        x, y, z, g = (np.concatenate(a) for a in (xs, ys, zs, gs))
        lab, inst = np.concatenate(labs), np.concatenate(insts)
        return self._finish(x, y, z, lab, inst, side, g, rng, (2.0, 30.0))


# ---------------------------------------------------------------------------
# Public generators
# ---------------------------------------------------------------------------

def _seed_of(seed) -> int:
    _check(seed is not None and int(seed) >= 0 and int(seed) == seed,
           f"The seed must be a non-negative integer (got {seed!r}).")
    return int(seed)


def _iter_tiles(model, seed, tile_size, mon=None):
    tiles = list(model.tiles(tile_size))
    for k, ((j, i), box) in enumerate(tiles):
        if mon is not None:
            mon.step(k / len(tiles))
        rng = np.random.default_rng([seed, 1, j, i])
        yield model.sample(box, rng)
    if mon is not None:
        mon.report(1.0)


def _check_size(p, max_points, stream):
    expected = p.density * p.size_x * p.size_y
    if max_points is not None and expected > max_points:
        raise MemoryBudgetError(
            f"The scene would have about {expected:,.0f} points, more than max_points="
            f"{max_points:,} kept in memory (~36 bytes per point). Stream it to a file with "
            f"{stream}, or raise max_points.")


def _concat(model, chunks) -> Scene:
    chunks = list(chunks)
    xyz = np.concatenate([c.xyz for c in chunks]) if chunks else np.zeros((0, 3))
    for c in chunks:
        object.__setattr__(c, "xyz", None)  # free as we go
    labels = np.concatenate([c.labels for c in chunks])
    inst = np.concatenate([c.instance for c in chunks])
    rgb = np.concatenate([c.rgb for c in chunks]) if model.p.colours else None
    return Scene(xyz, labels, rgb, inst, model.truth, model.p.crs, model.kind)


def iter_orchard_tiles(params: OrchardScene | None = None, seed: int = 0,
                       tile_size: float | None = None) -> Iterator[Scene]:
    """Generate an orchard scene tile by tile (bounded memory, for 100M points).

    Parameters
    ----------
    params : OrchardScene, optional
        Defaults to ``OrchardScene()``.
    seed : int
        The layout depends only on ``seed``; the points on ``seed`` and
        ``tile_size``.
    tile_size : float, optional
        Tile side in metres (default: about 3 million points per tile).

    Yields
    ------
    Scene
        One chunk per tile (row by row from the south-west), all sharing
        the same ``truth``.  Concatenated, they equal :func:`make_orchard`
        with the same ``tile_size``.
    """
    model = _OrchardModel(params or OrchardScene(), _seed_of(seed))
    yield from _iter_tiles(model, int(seed), tile_size)


def make_orchard(params: OrchardScene | None = None, seed: int = 0,
                 tile_size: float | None = None, max_points: int | None = 80_000_000,
                 progress=None, is_cancelled=None) -> Scene:
    """Make a hedgerow orchard scene in memory.

    Parameters
    ----------
    params : OrchardScene, optional
    seed : int
    tile_size : float, optional
        See :func:`iter_orchard_tiles`.
    max_points : int or None
        Refuse (:class:`MemoryBudgetError`) scenes expected to have more
        points; stream those with :func:`write_orchard_tiled`.
    progress, is_cancelled : callable, optional
        See :mod:`grove.core.progress`.

    Returns
    -------
    Scene
        ``xyz`` of shape (N, 3) with N close to ``density * size_x *
        size_y``; ``truth`` is an :class:`OrchardTruth`.

    Examples
    --------
    >>> s = make_orchard(OrchardScene(size_x=20, size_y=20, density=200), seed=1)
    >>> sorted(set(s.labels.tolist())) <= [2, 3, 4, 5, 7, 18]
    True
    """
    mon = as_monitor(progress, is_cancelled)
    params = params or OrchardScene()
    _check_size(params, max_points, "write_orchard_tiled")
    model = _OrchardModel(params, _seed_of(seed))
    return _concat(model, _iter_tiles(model, int(seed), tile_size, mon))


def iter_plantation_tiles(params: PlantationScene | None = None, seed: int = 0,
                          tile_size: float | None = None) -> Iterator[Scene]:
    """Generate a plantation scene tile by tile; see :func:`iter_orchard_tiles`."""
    model = _PlantationModel(params or PlantationScene(), _seed_of(seed))
    yield from _iter_tiles(model, int(seed), tile_size)


def make_plantation(params: PlantationScene | None = None, seed: int = 0,
                    tile_size: float | None = None, max_points: int | None = 80_000_000,
                    progress=None, is_cancelled=None) -> Scene:
    """Make a palm plantation scene in memory (arguments as :func:`make_orchard`).

    Returns
    -------
    Scene
        ``truth`` is a :class:`PlantationTruth` whose ``trees`` table has
        the palms and broadleaf trees.

    Examples
    --------
    >>> s = make_plantation(PlantationScene(size_x=30, size_y=30, density=20), seed=1)
    >>> s.truth.trees['species'][0]
    'palm'
    """
    mon = as_monitor(progress, is_cancelled)
    params = params or PlantationScene()
    _check_size(params, max_points, "write_plantation_tiled")
    model = _PlantationModel(params, _seed_of(seed))
    return _concat(model, _iter_tiles(model, int(seed), tile_size, mon))


# ---------------------------------------------------------------------------
# The plantation family (validation scenes)
# ---------------------------------------------------------------------------

#: Point densities (points per m^2) at which the family is evaluated.
FAMILY_DENSITIES: Tuple[int, ...] = (30, 60, 150, 400, 1000)

#: Members of the plantation family: name -> what it stresses.  Every member
#: draws a typical plantation (below) and pushes one axis to its extreme;
#: ``'mixed'`` draws every axis over its whole range.  New members are appended (a
#: member's index seeds its draws).
PLANTATION_FAMILY: Dict[str, str] = {
    "arches": "drooping frond arches, the highest points 1.5-2.5 m off the crown centre",
    "domed": "domed crowns, the top at the centre",
    "flat": "flat-topped crowns: a plateau 0.2-0.4 D across over level fronds",
    "spear": "a narrow central spear 0.5-1.5 m above the arches as the highest point",
    "asymmetric": "fronds reaching 15-30 % further on one side (a lopsided footprint)",
    "touching": "crowns 10-35 % wider than the 6-8 m spacing (interlocking fronds)",
    "separated": "crowns 5-7 m across at 8.5-10 m spacing (ground between the crowns)",
    "tilted": "stems leaning up to 10-15 degrees, the crowns leaning with them",
    "steep": "terrain slope 15-25 degrees, relief 2-4 m",
    "undergrowth": "shrubs 1-2 m at 300-800 per ha and grass or ferns up to 1-2 m",
    "gaps": "10-15 % missing palms, 5-10 % broadleaf trees among them and a broadleaf patch",
    "holes": "photogrammetric holes over 6-12 % of the area",
    "blocks": "planting blocks 20-40 m across of 4.5-25 m palms, tree-to-tree sd 0.5-1 m",
    "mixed": "every axis over its whole range, several crown shapes in one scene",
    "sizes": "crowns 5-12 m in one scene (growing with the palm's height), 8-10 m spacing",
    "spear_visible": "a visible spear 0.3-0.8 m across, 0.5-1.5 m above fronds arching near "
                     "the centre, as the highest point; crowns 6.4-11 m at 8.5 m (touching)",
}


def plantation_member(member, seed: int, density: float = 60.0, size: float = 72.0,
                      **overrides) -> PlantationScene:
    """The scene parameters of one member of the plantation family.

    Every member starts from a *typical* plantation drawn from ``seed``:
    spacing 7-9.5 m, crowns 0.85-1.15 x the spacing (within 5-12 m, a
    range of +-1 m), palm heights from 5-12 m over a span of 3-8 m (half
    the scenes in planting blocks 25-45 m across), tree-to-tree height sd
    0.2-0.6 m, one crown shape of :data:`CROWN_SHAPES`, stem tilt up to
    0-6 degrees (crowns leaning with the stem in half the scenes), slope
    0-8 degrees, relief 0.5-3 m, 0-80 shrubs per ha, ground cover 10-50 %
    up to 0.1-0.5 m, 0-8 % missing palms, 0-3 % broadleaf trees among the
    palms, 1-4 % holes.  The member then pushes its own axis to the
    extreme (:data:`PLANTATION_FAMILY`).  Over the family the axes span:
    density 30-1000 points/m^2 (``density``), crowns 5-12 m (within one
    scene in ``'sizes'``), spacing
    6-10 m, the five crown shapes, tilt 0-15 degrees, heights 4.5-30 m,
    slope 0-25 degrees, undergrowth and grass 0-2 m, 0-15 % missing palms,
    0-10 % scattered broadleaf trees (plus a patch of 5-10 % of the area),
    0-12 % holes.

    Parameters
    ----------
    member : str or int
        A key of :data:`PLANTATION_FAMILY` or its index in that order.
    seed : int
        Draws the member's parameters (pass the same seed to
        :func:`make_plantation` for the scene itself).
    density : float
        Points per m^2 (see :data:`FAMILY_DENSITIES`).
    size : float
        Side of the square scene (m); 60-100 m keeps scenes small.
    **overrides
        Fields of :class:`PlantationScene` to set after the draw.

    Returns
    -------
    PlantationScene

    Examples
    --------
    >>> p = plantation_member("spear", seed=7, density=60)
    >>> p.crown_shapes, p.density
    (('spear',), 60.0)
    """
    names = list(PLANTATION_FAMILY)
    if isinstance(member, (int, np.integer)) and not isinstance(member, bool):
        _check(0 <= int(member) < len(names),
               f"The family has members 0-{len(names) - 1} (got {member}).")
        member = names[int(member)]
    _check(member in PLANTATION_FAMILY,
           f"Unknown family member {member!r}; use one of {', '.join(names)}.")
    k = names.index(member)
    r = np.random.default_rng([_seed_of(seed), k, 0xFA])
    U = r.uniform
    full = member == "mixed"
    spacing = U(6.0, 10.0) if full else U(7.0, 9.5)
    d_mid = spacing * (U(0.7, 1.35) if full else U(0.85, 1.15))
    d_half = 1.0
    h_lo = U(4.5, 12.0)
    h_hi = h_lo + U(3.0, 8.0)
    blocks = U(25.0, 45.0) if r.random() < 0.5 else 0.0
    shapes = (CROWN_SHAPES[int(r.integers(len(CROWN_SHAPES)))],)
    if full:
        m = int(r.integers(2, len(CROWN_SHAPES) + 1))
        shapes = tuple(sorted(r.choice(CROWN_SHAPES, m, replace=False).tolist(),
                              key=CROWN_SHAPES.index))
    tilt = U(0.0, 15.0) if full else U(0.0, 6.0)
    crown_tilt = bool(r.random() < 0.5)
    slope_deg = U(0.0, 25.0) if full else U(0.0, 8.0)
    relief = U(0.5, 4.0) if full else U(0.5, 3.0)
    shrubs = U(0.0, 800.0) if full else U(0.0, 80.0)
    shrub_lo = 0.5
    cover_f = U(0.0, 0.9) if full else U(0.1, 0.5)
    cover_h = U(0.1, 2.0) if full else U(0.1, 0.5)
    missing = U(0.0, 0.15) if full else U(0.0, 0.08)
    scatter = U(0.0, 0.10) if full else U(0.0, 0.03)
    patch = U(0.0, 0.10) if full else 0.0
    holes = U(0.0, 0.12) if full else U(0.01, 0.04)
    sd = U(0.2, 1.0) if full else U(0.2, 0.6)
    azimuth = U(0.0, 180.0)
    slope_az = U(0.0, 360.0)
    extra = r.random(4)                        # reserved for the member's own axis
    if member in CROWN_SHAPES:
        shapes = (member,)
    elif member == "touching":
        spacing = 6.0 + 2.0 * extra[0]
        d_mid = spacing * (1.1 + 0.25 * extra[1])
        d_half = 0.7
    elif member == "separated":
        spacing = 8.5 + 1.5 * extra[0]
        d_mid, d_half = 6.0, 1.0
    elif member == "tilted":
        tilt, crown_tilt = 10.0 + 5.0 * extra[0], True
    elif member == "steep":
        slope_deg, relief = 15.0 + 10.0 * extra[0], 2.0 + 2.0 * extra[1]
    elif member == "undergrowth":
        shrubs, shrub_lo = 300.0 + 500.0 * extra[0], 1.0
        cover_f, cover_h = 0.6 + 0.3 * extra[1], 1.0 + 1.0 * extra[2]
    elif member == "gaps":
        missing = 0.10 + 0.05 * extra[0]
        scatter = 0.05 + 0.05 * extra[1]
        patch = 0.05 + 0.05 * extra[2]
    elif member == "holes":
        holes = 0.06 + 0.06 * extra[0]
    elif member == "sizes":
        spacing = 8.0 + 2.0 * extra[0]
        d_mid, d_half = 8.5, 3.5
        h_lo, h_hi = 5.0 + 3.0 * extra[1], 15.0 + 6.0 * extra[2]
    elif member == "spear_visible":
        shapes = ("spear_visible",)
        spacing = 8.5
        d_mid, d_half = 9.4, 2.6       # visible crowns (~80 % of the reach) 6.4-11 m
    elif member == "blocks":
        blocks = 20.0 + 20.0 * extra[0]
        h_lo, h_hi = 4.5 + 1.5 * extra[1], 18.0 + 7.0 * extra[2]
        sd = 0.5 + 0.5 * extra[3]
    d_mid = min(max(d_mid, 5.0 + d_half), 12.0 - d_half)
    params = dict(
        size_x=float(size), size_y=float(size), density=float(density), spacing=spacing,
        grid_azimuth=azimuth, missing_palm_fraction=missing,
        palm_height_min=h_lo, palm_height_max=min(h_hi, 30.0),
        crown_diameter_min=d_mid - d_half, crown_diameter_max=d_mid + d_half,
        max_tilt=tilt, crown_tilt=crown_tilt, broadleaf_fraction=patch,
        broadleaf_scatter=scatter, shrub_density=shrubs, shrub_height_min=shrub_lo,
        shrub_height_max=2.0, cover_fraction=cover_f, cover_height=cover_h,
        terrain_relief=relief, slope=100.0 * math.tan(math.radians(slope_deg)),
        slope_azimuth=slope_az, hole_fraction=holes, crown_shapes=shapes,
        height_blocks=blocks, tree_height_sd=sd)
    if member == "spear_visible":      # full crowns: many broad fronds
        params.update(fronds_min=28, fronds_max=40)
    params.update(overrides)
    return PlantationScene(**params)


# ---------------------------------------------------------------------------
# LAS output
# ---------------------------------------------------------------------------

_WKT_START = ("PROJCS", "GEOGCS", "GEOCCS", "COMPD_CS", "PROJCRS", "GEOGCRS", "GEODCRS",
              "COMPOUNDCRS", "VERT_CS", "LOCAL_CS", "ENGCRS")


def _epsg_code(crs: str) -> int | None:
    s = crs.strip()
    m = re.fullmatch(r"(?i)epsg:(\d+)", s)
    if m:
        return int(m.group(1))
    found = re.findall(r'(?:AUTHORITY|ID)\[\s*"EPSG"\s*,\s*"?(\d+)"?\s*\]', s)
    if found:
        return int(found[-1])
    return None


def _crs_wkt(crs: str) -> str:
    """WKT1 for ``crs`` (WKT passed through, 'EPSG:<code>' through GDAL)."""
    s = crs.strip()
    if s.upper().startswith(_WKT_START):
        return s
    wkt = crs_to_wkt(s)
    if not wkt:
        raise InputError(f"The CRS '{crs}' is not understood. Give it as 'EPSG:<code>' or as WKT.")
    return wkt


def _geokey_vlr(laspy, crs: str):
    code = _epsg_code(crs)
    if code is None:
        raise InputError(
            f"The CRS '{crs}' has no EPSG code, which LAS point format 0-5 needs (GeoTIFF keys). "
            "Use point format 7 (WKT) or give the CRS as 'EPSG:<code>'.")
    geographic = 4000 <= code < 5000
    keys = [(1024, 0, 1, 2 if geographic else 1), (1025, 0, 1, 1),
            (2048 if geographic else 3072, 0, 1, code)]
    if not geographic:
        keys.append((3076, 0, 1, 9001))
    data = struct.pack("<4H", 1, 1, 0, len(keys)) + b"".join(struct.pack("<4H", *k) for k in keys)
    return laspy.VLR(user_id="LASF_Projection", record_id=34735,
                     description="GeoTIFF GeoKeyDirectoryTag", record_data=data)


def _las_header(crs, origin, point_format, with_instance):
    import laspy
    _check(point_format in (1, 2, 3, 6, 7, 8),
           f"Point format {point_format} is not offered; use 7 (LAS 1.4) or 3 (LAS 1.2).")
    version = "1.4" if point_format >= 6 else "1.2"
    header = laspy.LasHeader(version=version, point_format=point_format)
    header.scales = np.array([0.001, 0.001, 0.001])
    header.offsets = np.floor(np.asarray(origin, np.float64))
    header.add_extra_dim(laspy.ExtraBytesParams(name=TRUTH_DIMENSION, type=np.uint8,
                                                description="Synthetic truth class"))
    if with_instance:
        header.add_extra_dim(laspy.ExtraBytesParams(name=INSTANCE_DIMENSION, type=np.int32,
                                                    description="Synthetic truth object id"))
    if point_format >= 6:
        header.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(_crs_wkt(crs)))
        header.global_encoding.wkt = True
    else:
        header.vlrs.append(_geokey_vlr(laspy, crs))
    header.generating_software = "Grove synthetic scene"
    header.system_identifier = "Grove make_scene"
    return header


def _record(header, chunk: Scene, classify_truth, with_instance):
    import laspy
    n = len(chunk)
    rec = laspy.ScaleAwarePointRecord.zeros(n, header=header)
    for k, name in enumerate("XYZ"):
        v = np.round((chunk.xyz[:, k] - header.offsets[k]) / header.scales[k])
        if v.size and (v.min() < -2 ** 31 or v.max() >= 2 ** 31):
            raise InputError("The scene's coordinates are too far from its origin for LAS; "
                             "use a smaller scene.")
        rec[name] = v.astype(np.int32)
    rec["return_number"] = np.ones(n, np.uint8)
    rec["number_of_returns"] = np.ones(n, np.uint8)
    rec["classification"] = chunk.labels if classify_truth else np.zeros(n, np.uint8)
    rec[TRUTH_DIMENSION] = chunk.labels
    if with_instance:
        rec[INSTANCE_DIMENSION] = chunk.instance
    if chunk.rgb is not None and "red" in rec.point_format.dimension_names:
        rec["red"], rec["green"], rec["blue"] = chunk.rgb[:, 0], chunk.rgb[:, 1], chunk.rgb[:, 2]
    return rec


def _write_chunks(path, header, chunks, classify_truth, with_instance, mon):
    records = ((_record(header, chunk, classify_truth, with_instance), fraction)
               for chunk, fraction in chunks)
    return write_records(path, header, records, progress=mon)


def write_scene_las(scene: Scene, path: str, point_format: int = 7, classify_truth: bool = False,
                    with_instance: bool = False, progress=None, is_cancelled=None) -> str:
    """Write a scene to LAS/LAZ atomically (LAZ when ``path`` ends in .laz).

    Parameters
    ----------
    scene : Scene
    path : str
    point_format : int
        7 (LAS 1.4, CRS as a WKT VLR) or 3 (LAS 1.2, CRS as GeoTIFF keys).
        Both carry RGB.
    classify_truth : bool
        Set ``classification`` to the truth class; otherwise it is 0
        (unclassified), as straight out of photogrammetry.
    with_instance : bool
        Also store the bush / tree id in the int32 extra dimension
        :data:`INSTANCE_DIMENSION`.

    Notes
    -----
    Scales are 0.001 m, offsets the scene origin (whole metres); the truth
    class is always in the uint8 extra dimension :data:`TRUTH_DIMENSION`.
    Returns the absolute path.
    """
    mon = as_monitor(progress, is_cancelled)
    header = _las_header(scene.crs, scene.origin, point_format, with_instance)
    n = len(scene)
    step = 4_000_000

    def chunks():
        for a in range(0, max(n, 1), step):
            b = min(a + step, n)
            part = Scene(scene.xyz[a:b], scene.labels[a:b],
                         None if scene.rgb is None else scene.rgb[a:b],
                         scene.instance[a:b], scene.truth, scene.crs, scene.kind)
            yield part, a / max(n, 1)

    return _write_chunks(path, header, chunks(), classify_truth, with_instance, mon)


def _write_tiled(model, seed, path, tile_size, point_format, classify_truth, with_instance,
                 progress, is_cancelled):
    mon = as_monitor(progress, is_cancelled)
    header = _las_header(model.p.crs, model.origin, point_format, with_instance)
    tiles = list(model.tiles(tile_size))

    def chunks():
        for k, ((j, i), box) in enumerate(tiles):
            mon.check()
            yield model.sample(box, np.random.default_rng([seed, 1, j, i])), k / len(tiles)

    _write_chunks(path, header, chunks(), classify_truth, with_instance, mon)
    return model.truth


def write_orchard_tiled(params: OrchardScene | None, seed: int, path: str,
                        tile_size: float | None = None, point_format: int = 7,
                        classify_truth: bool = False, with_instance: bool = False,
                        progress=None, is_cancelled=None) -> OrchardTruth:
    """Stream an orchard scene, tile by tile, to a LAS/LAZ file (bounded memory).

    The points are those of :func:`iter_orchard_tiles` with the same
    arguments; see :func:`write_scene_las` for the file layout.  Returns
    the scene's truth.
    """
    model = _OrchardModel(params or OrchardScene(), _seed_of(seed))
    return _write_tiled(model, int(seed), os.fspath(path), tile_size, point_format, classify_truth,
                        with_instance, progress, is_cancelled)


def write_plantation_tiled(params: PlantationScene | None, seed: int, path: str,
                           tile_size: float | None = None, point_format: int = 7,
                           classify_truth: bool = False, with_instance: bool = False,
                           progress=None, is_cancelled=None) -> PlantationTruth:
    """Stream a plantation scene to a LAS/LAZ file; see :func:`write_orchard_tiled`."""
    model = _PlantationModel(params or PlantationScene(), _seed_of(seed))
    return _write_tiled(model, int(seed), os.fspath(path), tile_size, point_format, classify_truth,
                        with_instance, progress, is_cancelled)
