"""What the palm-inventory benchmarks share: the plugin on the path, their scene options, the scenes.

``terrain_check.py`` and ``smoothing_choice.py`` time two settings of ``grove.core.palm_inventory``
on the same plantations of the family (seed 300: neither a tuning nor a validation seed).
"""

from __future__ import annotations

import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                ".build", "plugins"))

#: the family seed of the benchmarks' scenes
SEED = 300


def scene_options(ap, members, density):
    """Add ``--members``, ``--density`` and ``--repeat`` to an ``argparse`` parser."""
    ap.add_argument("--members", default=members, help="family members, comma separated")
    ap.add_argument("--density", type=float, default=density, help="points per m²")
    ap.add_argument("--repeat", type=int, default=3, help="runs of each setting (the median is kept)")


def family_scene(member, density, size=72.0, classified=False):
    """``(scene, xyz, classes)``: a family plantation, its points from the scene's origin and its
    classes (the truth's ground classes with ``classified``, else none)."""
    from grove.synthetic import make_plantation, plantation_member

    scene = make_plantation(plantation_member(member, SEED, density=density, size=size), seed=SEED)
    cls = (np.where(scene.labels == 2, 2, 1) if classified else np.zeros(len(scene))).astype(np.uint8)
    return scene, scene.xyz - scene.origin, cls
