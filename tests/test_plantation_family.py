"""Palm inventory on members of the plantation family that are not the demo scene (issue 14).

Seed 300 (neither a tuning seed, 1-9 and 104-118, nor a validation seed, 119-121), 72 m scenes,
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
        k = res.trees.crown_scale.smoothing_scale    # chosen among 0.09-0.12 spacings
        assert 0.09 <= k <= 0.12
        assert res.trees.smoothing_window_used == pytest.approx(6 * k * s, rel=0.01)
    assert 4.0 < small.trees.crown_scale.spacing < 12.0


def _unclassified(member, density, seed=300, **kw):
    p = syn.plantation_member(member, seed, density=density, size=72.0)
    scene = syn.make_plantation(p, seed=seed)
    res = core.palm_inventory(scene.xyz - scene.origin, np.zeros(len(scene), np.uint8),
                              core.PalmInventoryParams(**kw), origin=scene.origin)
    t = scene.truth.trees
    return res, core.match_trees(np.c_[t["x"], t["y"]], np.c_[res.trees.x, res.trees.y], 2.0,
                                 np.asarray(t["height"], float), res.trees.height)


@pytest.mark.parametrize("member", ["steep", "touching"])
def test_the_terrain_check_corrects_the_heights_on_slopes_and_nothing_else(member):
    """An unclassified cloud: the paper's cloth classifies the ground and the palms are found on
    its canopy heights; the heights are measured against the cloth's terrain raised towards the
    terrain checked with the adaptive filter.  On a 15-25 degree slope the cloth hangs metres
    below the ground (measured on seed 300 at 30 points/m²: mean |dh| 8.02 m without the check,
    0.57 m with it, 0.42 m with the true ground classes: the rest is the downhill fronds, whose
    canopy height exceeds the palm's), and one top found on the hanging cloth's heights is
    bare ground (checked height below 3.5 m): dropped, MA 0.985 -> 1.000.  Under interlocking
    crowns (where the adaptive filter alone can take low crowns for ground) little changes
    (0.13 m -> 0.11 m).  The positions of the palms never change."""
    off, m_off = _unclassified(member, 30, terrain_check=False)
    on, m_on = _unclassified(member, 30)
    print(f"\n{member}: MA {m_off.mapping_accuracy:.3f} -> {m_on.mapping_accuracy:.3f}, |dh| "
          f"{m_off.mean_abs_dh:.2f} m -> {m_on.mean_abs_dh:.2f} m, cloth >1 m low on "
          f"{on.terrain_checked:.0%}, {on.terrain_dropped} dropped")
    assert on.ground_source == off.ground_source == "csf"
    before = {(round(x, 6), round(y, 6)) for x, y in zip(off.trees.x, off.trees.y)}
    after = {(round(x, 6), round(y, 6)) for x, y in zip(on.trees.x, on.trees.y)}
    assert after <= before and len(before) - len(after) == on.terrain_dropped
    assert np.array_equal(on.trees.tree_id, np.arange(1, len(on.trees) + 1))
    assert set(np.unique(on.trees.segments)) <= set(range(len(on.trees) + 1))
    assert m_on.mapping_accuracy >= m_off.mapping_accuracy >= 0.9
    assert np.isnan(off.terrain_checked)
    if member == "steep":
        assert m_off.mean_abs_dh > 3.0 and m_on.mean_abs_dh <= 0.7
        assert on.terrain_checked > 0.5 and on.terrain_dropped >= 1
        assert on.trees.height.min() >= 3.5
        # the canopy height model returned is the checked one: the heights are its crown tops
        assert float(np.nanmax(on.chm.chm)) < float(np.nanmax(off.chm.chm)) - 3.0
    else:
        assert on.terrain_checked < 0.05 and on.terrain_dropped == 0
        assert m_on.mean_abs_dh <= 0.2


def test_checked_ground_keeps_terrain_and_drops_crowns():
    """Hand-made: cloth ground at the origin; an adaptive point may rise 0.5 m + 0.8 per metre."""
    from grove.core.trees.palms import checked_ground

    xyz = np.array([[0.2, 0.2, 10.0],     # cloth ground
                    [3.2, 0.2, 12.8],     # 3 m away, 2.8 m up: 0.5 + 0.8 * 3 = 2.9 -> kept
                    [3.2, 0.2, 13.0],     # 3.0 m up -> dropped (a crown)
                    [30.2, 0.2, 40.0],    # nothing of the cloth within 10 m -> kept
                    [1.2, 0.2, 9.0]])     # below the cloth's point -> kept
    cloth = np.array([True, False, False, False, False])
    adaptive = np.array([False, True, True, True, True])
    assert checked_ground(xyz, cloth, adaptive).tolist() == [True, True, False, True, True]
    assert checked_ground(xyz, cloth, np.zeros(5, bool)).tolist() == cloth.tolist()


def test_terrain_on_is_the_models_own_dtm_step_and_the_ramp_raises_by_hand():
    """``terrain_on`` with the model's own ground points gives back its DTM exactly; the
    heights' terrain is raised by diff * w, w from 0 at 0.3 m to 1 at 1 m (hand values)."""
    from grove.core.trees import CanopyHeightParams, canopy_height_model, terrain_on
    from grove.core.trees.palms import _checked_model

    rng = np.random.default_rng(5)
    xy = rng.uniform(0, 30, (6000, 2))
    ground = rng.random(6000) < 0.5
    z = np.where(ground, 0.02 * xy[:, 0], 0.02 * xy[:, 0] + rng.uniform(2, 9, 6000))
    xyz = np.column_stack([xy, z])
    params = CanopyHeightParams(resolution=0.5)
    m = canopy_height_model(xyz, np.where(ground, 2, 1), params)
    again = terrain_on(m, xyz, ground, params)
    assert np.array_equal(np.isnan(again), np.isnan(m.dtm))
    assert np.array_equal(again[m.footprint], m.dtm[m.footprint])

    cloth = m.dtm.copy()
    cells = np.argwhere(m.footprint)[:5]
    checked = cloth.copy()
    for (r, c), d in zip(cells, (0.2, 0.3, 0.65, 1.0, 2.0)):
        checked[r, c] = cloth[r, c] + d
    out = _checked_model(m, checked)
    raised = [float(out.dtm[r, c] - cloth[r, c]) for r, c in cells]
    assert raised == pytest.approx([0.0, 0.0, 0.65 * 0.5, 1.0, 2.0], abs=1e-5)
    r, c = cells[4]
    assert out.chm[r, c] == pytest.approx(max(m.dsm[r, c] - cloth[r, c] - 2.0, 0.0), abs=1e-5)
    assert np.all(np.isnan(out.chm[~m.footprint])) and np.nanmin(out.chm) >= 0


def test_the_smoothing_is_chosen_per_scene_where_one_scale_loses_palms():
    """Interlocking crowns (seed 314, 60 points/m², 116 trees): at sigma 0.12 s two trees go
    missing and one detection is a commission; 0.09-0.11 s cover the canopy better (coverage
    scores 1 against 2), 0.11 wins the tie as the nearest to 0.12, and the choice needs no
    reference trees.  Measured without the gap tops (GAP_DISTANCE 0): 114 of 116 matched, MA
    0.974, with 0.12 alone (SMOOTHING_CHOICES empty); 115 of 116 and no commission, MA 0.991,
    with the choice.  With the defaults the gap tops add the last palm: 116 of 116."""
    from dataclasses import replace

    no_gaps = replace(core.PALM_PARAMS, gap_distance=0.0)
    one = core.PalmInventoryParams(pouring=replace(no_gaps, smoothing_choices=()))
    p = syn.plantation_member("touching", 314, density=60, size=72.0)
    scene = syn.make_plantation(p, seed=314)
    classes = np.where(scene.labels == 2, 2, 1).astype(np.uint8)
    t = scene.truth.trees
    ref = np.c_[t["x"], t["y"]]
    out = {}
    for name, params in (("one", one), ("choice", core.PalmInventoryParams(pouring=no_gaps)),
                         ("default", core.PalmInventoryParams())):
        res = core.palm_inventory(scene.xyz - scene.origin, classes, params, origin=scene.origin)
        out[name] = (res.trees, core.match_trees(ref, np.c_[res.trees.x, res.trees.y], 2.0), res.chm)
    single, chosen = out["one"], out["choice"]
    assert np.isnan(single[0].crown_scale.smoothing_scale)        # no choice made
    assert chosen[0].crown_scale.smoothing_scale == 0.11
    s = chosen[0].crown_scale.spacing
    assert chosen[0].smoothing_window_used == pytest.approx(6 * 0.11 * s)
    counts = [(m.n_reference, m.n_detected, m.detected) for m in (single[1], chosen[1])]
    assert counts[1] == (116, 115, 115)                           # one omission, no commission
    default = out["default"]
    assert (default[1].n_detected, default[1].detected, default[0].n_gaps) == (116, 116, 1)
    assert default[0].crown_scale.smoothing_scale == 0.11           # the gap tops follow the choice
    assert counts[0][2] < counts[1][2] and single[1].mapping_accuracy < chosen[1].mapping_accuracy - 0.01
    # handed the chosen scale (as the tiles hand on the estate's), a detection uses it directly
    from grove.core.trees import pouring

    chm = chosen[2]
    again = pouring.detect_trees(chm.chm, chm.grid, replace(no_gaps, crown_scale=chosen[0].crown_scale),
                                 dtm=chm.dtm)
    assert again.smoothing_window_used == pytest.approx(chosen[0].smoothing_window_used)
    assert again.crown_scale.smoothing_scale == 0.11 and len(again) == len(chosen[0])
