"""Palm inventory on members of the plantation family that are not the demo scene (issue 14).

Seed 300 (neither a tuning seed, 1-3, nor a validation seed, 104-106), 72 m scenes,
the truth's ground classes; matched within 2 m against every tree (palms and broadleaf).
Measured: MA 1.0 for all five, 0.986 for the visible spear; positions 0.09-0.23 m.
docs/accuracy.md has the whole family over the validation seeds.
"""

import numpy as np
import pytest
from grove import core
from grove.synthetic import scenes as syn


def _inventory(member, density, seed=300):
    p = syn.plantation_member(member, seed, density=density, size=72.0)
    scene = syn.make_plantation(p, seed=seed)
    classes = np.where(scene.labels == 2, 2, 1).astype(np.uint8)
    res = core.palm_inventory(scene.xyz - scene.origin, classes, core.PalmInventoryParams(),
                              origin=scene.origin)
    t = scene.truth.trees
    return res, core.match_trees(np.c_[t["x"], t["y"]], np.c_[res.trees.x, res.trees.y], 2.0,
                                 np.asarray(t["height"], float), res.trees.height)


@pytest.mark.parametrize("member, density", [
    ("spear", 30),            # a narrow spear as the highest point, at the lowest density
    ("arches", 30),           # frond arches: the highest points off the crown centre
    ("touching", 60),         # crowns wider than the spacing
    ("sizes", 150),           # crowns 5-12 m in one scene
    ("spear_visible", 60),    # the plantation: a visible spear, touching crowns
])
def test_family_member_accuracy(member, density):
    res, m = _inventory(member, density)
    print(f"\n{member} at {density}/m²: {m.n_reference} trees, MA {m.mapping_accuracy:.3f}, "
          f"position {m.mean_dpos:.2f} m, |dh| {m.mean_abs_dh:.2f} m, "
          f"smoothing {res.trees.smoothing_window_used:.2f} m, spacing {res.trees.crown_scale.spacing:.2f} m")
    assert m.n_reference > 50
    assert m.mapping_accuracy >= 0.95
    assert m.mean_dpos <= 0.35
    assert m.mean_abs_dh <= 0.5


def test_the_smoothing_follows_the_crowns():
    """Bigger crowns, more smoothing: the window used is reported and grows with the spacing."""
    small, _ = _inventory("separated", 60)       # crowns 5-7 m
    large, _ = _inventory("touching", 60)        # crowns 10-35 % wider than 6-8 m spacing
    for res in (small, large):
        s = res.trees.crown_scale.spacing
        assert res.trees.smoothing_window_used == pytest.approx(6 * 0.12 * s, rel=0.01)
    assert 4.0 < small.trees.crown_scale.spacing < 12.0
