"""grove.synthetic: generated UAV point clouds of orchards and plantations, and forest CHMs, with truth.

Used by the demo, the tests and the benchmarks; no Processing algorithm
needs it, so ``import grove.core`` never imports it and ``make package``
leaves it out of the plugin zip.  See :mod:`.scenes` for how the scenes
imitate photogrammetric clouds.
"""

from .forests import FOREST_FAMILY, ForestCHM, forest_member
from .scenes import (
    FAMILY_DENSITIES,
    INSTANCE_DIMENSION,
    ORCHARD_CLASSES,
    ORCHARD_FAMILY,
    PLANTATION_CLASSES,
    PLANTATION_FAMILY,
    TRUTH_CODES,
    TRUTH_DIMENSION,
    OrchardScene,
    OrchardTruth,
    PlantationScene,
    PlantationTruth,
    Scene,
    iter_orchard_tiles,
    iter_plantation_tiles,
    make_orchard,
    make_plantation,
    orchard_family_member,
    plantation_member,
    write_orchard_tiled,
    write_plantation_tiled,
    write_scene_las,
)

__all__ = [
    "FAMILY_DENSITIES", "PLANTATION_FAMILY", "plantation_member", "ORCHARD_FAMILY", "orchard_family_member",
    "INSTANCE_DIMENSION", "ORCHARD_CLASSES", "PLANTATION_CLASSES", "TRUTH_CODES", "TRUTH_DIMENSION",
    "OrchardScene", "OrchardTruth", "PlantationScene", "PlantationTruth", "Scene",
    "iter_orchard_tiles", "iter_plantation_tiles", "make_orchard", "make_plantation",
    "write_orchard_tiled", "write_plantation_tiled", "write_scene_las",
    "FOREST_FAMILY", "ForestCHM", "forest_member",
]
