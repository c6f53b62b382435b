"""Ground classification: the Cloth Simulation Filter, an adaptive filter, heights above ground.

- :func:`classify_ground` (``xyz, CSF()`` or ``xyz, AdaptiveGround()``): one verb
  for both algorithms;
- :class:`CSF`: the official library's filter, label for label, also as a staged
  API (:func:`simulate_cloth`, :func:`smooth_cloth`, :func:`cloth_heights`);
- :class:`AdaptiveGround`: an SMRF-style progressive morphological filter with
  one default parameter set for lidar and photogrammetry (:mod:`.adaptive`);
- :func:`classify_cloud`: the same on a :class:`~grove.core.io.PointCloud`
  in place, with noise and withheld points left out;
- :func:`height_filter`, :func:`gross_low_outliers`: heights above a surface;
- :class:`NodeSurface`: the grid of nodes that a cloth (:class:`ClothSurface`) and the
  adaptive terrain (:class:`TerrainSurface`) share.
"""

from .adaptive import AdaptiveGround, AdaptiveGroundResult, TerrainSurface, classify_ground_adaptive
from .classify import GROUND_ALGORITHMS, classify_ground
from .cloud import CloudGround, classify_cloud, write_surface
from .csf import (
    CSF,
    Cloth,
    ClothSurface,
    GroundResult,
    cloth_height_pair,
    cloth_heights,
    estimate_cloth_memory,
    simulate_cloth,
    smooth_cloth,
)
from .heights import (
    HeightFilterResult,
    check_height_bounds,
    gross_low_outliers,
    height_filter,
    height_filter_cloud,
)
from .surface import NodeSurface

__all__ = [
    "AdaptiveGround", "AdaptiveGroundResult", "TerrainSurface", "classify_ground_adaptive",
    "GROUND_ALGORITHMS", "CloudGround", "classify_cloud", "write_surface", "NodeSurface",
    "CSF", "Cloth", "ClothSurface", "GroundResult", "classify_ground", "cloth_height_pair",
    "cloth_heights", "estimate_cloth_memory", "simulate_cloth", "smooth_cloth",
    "HeightFilterResult", "check_height_bounds", "gross_low_outliers", "height_filter", "height_filter_cloud",
]
