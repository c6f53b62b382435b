"""Trees: canopy height models, detection by pouring, the palm inventory, matching.

- :mod:`.chm`: :func:`canopy_height_model` (DTM, DSM, CHM);
- :mod:`.pouring`: :func:`detect_trees` (pouring with ray-based crown correction) and
  :func:`coverage_score` (how well trees cover their canopy, which chooses the palms' smoothing);
- :mod:`.lattice`: :func:`planting_lattice`, the planting grid that sets a plantation's crown spacing;
- :mod:`.palms`: :func:`palm_inventory`, the whole chain from a cloud;
- :mod:`.matching`: :func:`match_trees`, detection accuracy against reference trees.
"""

from .chm import (
    CanopyHeightModel,
    CanopyHeightParams,
    canopy_height_cloud,
    canopy_height_model,
    fill_gaps,
    interpolate_ground,
    rasterize_max,
    remove_spikes,
    terrain_on,
)
from .lattice import Lattice, planting_lattice
from .matching import (
    STATUS_COLOURS,
    STATUS_COMMISSION,
    STATUS_DETECTED,
    STATUS_OMISSION,
    MatchResult,
    greedy_match,
    match_trees,
)
from .palms import (
    PalmCanopy,
    PalmInventoryParams,
    PalmInventoryResult,
    checked_ground,
    palm_canopy,
    palm_canopy_cloud,
    palm_inventory,
    palm_inventory_cloud,
    palm_trees,
)
from .pouring import (
    PALM_PARAMS,
    PouringParams,
    TreeDetection,
    correct_rays,
    coverage_score,
    detect_trees,
    detect_trees_raster,
    pour,
    smooth_chm,
    smoothing_sigma,
)

__all__ = [
    "CanopyHeightModel", "CanopyHeightParams", "canopy_height_cloud", "canopy_height_model", "fill_gaps",
    "interpolate_ground", "rasterize_max", "remove_spikes", "terrain_on",
    "STATUS_COLOURS", "STATUS_COMMISSION", "STATUS_DETECTED", "STATUS_OMISSION", "MatchResult",
    "greedy_match", "match_trees",
    "Lattice", "planting_lattice",
    "PalmCanopy", "PalmInventoryParams", "PalmInventoryResult", "checked_ground", "palm_canopy", "palm_canopy_cloud",
    "palm_inventory", "palm_inventory_cloud", "palm_trees",
    "PALM_PARAMS", "PouringParams", "TreeDetection", "correct_rays", "coverage_score", "detect_trees",
    "detect_trees_raster", "pour",
    "smooth_chm", "smoothing_sigma",
]
