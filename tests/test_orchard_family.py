"""Orchard scene family, neighbourhood prior, plane detrend (QGIS-free)."""

import numpy as np
import pytest
from grove import core, synthetic
from grove.core.evaluation import occupancy_best_threshold
from grove.core.ground.heights import ground_plane
from grove.core.occupancy import posterior as occ
from grove.core.occupancy.posterior import (
    data_driven_prior,
    neighbourhood_posterior_mean,
    neighbourhood_posterior_std,
    posterior_mean,
)

# --------------------------------------------------------------------------- family

def test_family_members_are_reproducible_and_in_range():
    for i, name in enumerate(synthetic.ORCHARD_FAMILY):
        a = synthetic.orchard_family_member(name, 5)
        assert a == synthetic.orchard_family_member(i, 5)          # by name or index
        assert a != synthetic.orchard_family_member(name, 6)
        assert 30 <= a.size_x <= 36 and 30 <= a.size_y <= 36
        assert 400 <= a.density <= 3000
        assert 2.4 <= a.row_spacing_min <= a.row_spacing_max <= 4.5
        assert 0.8 <= a.bush_height_mean <= 2.5
        assert a.tall_grass_height <= 0.6
    p = synthetic.orchard_family_member("slope", 2, density=600, size_x=20.0)
    assert p.density == 600 and p.size_x == 20 and 12 <= p.slope <= 25
    # the layout does not depend on the density
    lo = synthetic.make_orchard(synthetic.orchard_family_member("gappy", 1, density=200), seed=1)
    hi = synthetic.make_orchard(synthetic.orchard_family_member("gappy", 1, density=400), seed=1)
    assert np.array_equal(lo.truth.bushes["x"], hi.truth.bushes["x"])


@pytest.mark.parametrize("member, message", [("nope", "Unknown orchard family member"),
                                             (99, "index must be in 0-")])
def test_family_bad_member(member, message):
    with pytest.raises(core.InputError, match=message):
        synthetic.orchard_family_member(member, 0)


def test_new_scene_parameters_are_validated():
    with pytest.raises(core.InputError, match="tall_grass_rows"):
        synthetic.OrchardScene(tall_grass_rows=1.5)
    with pytest.raises(core.InputError, match="bush_porosity"):
        synthetic.OrchardScene(bush_porosity=0.9)


def test_grass_alleys_and_see_through_walls():
    base = dict(size_x=24, size_y=24, density=300, tall_grass_fraction=0.0, hole_fraction=0.0)
    plain = synthetic.make_orchard(synthetic.OrchardScene(**base), seed=2)
    assert not np.any(plain.labels == 4)
    grassy = synthetic.make_orchard(synthetic.OrchardScene(tall_grass_rows=0.5, **base), seed=2)
    tall = grassy.labels == 4
    assert 0.05 < tall.mean() < 0.5
    # the grass lies in strips along the rows: across-row positions cluster, along-row ones do not
    loc = grassy.xyz[tall, :2] - grassy.origin[:2] - 12.0
    across = loc @ grassy.truth.across
    assert np.ptp(across) < 24 and np.array_equal(grassy.truth.tall_grass_mask(*grassy.xyz[tall, :2].T),
                                                   np.ones(tall.sum(), bool))
    hag = grassy.truth.height_above_ground(grassy.xyz[tall])
    assert 0.1 < np.median(hag) < 0.4
    porous = synthetic.make_orchard(synthetic.OrchardScene(bush_porosity=0.5, **base), seed=2)
    inside = porous.truth.bush_mask(porous.xyz[:, 0], porous.xyz[:, 1])
    ground_in_bush = inside & np.isin(porous.labels, (2, 3))
    opaque_in_bush = plain.truth.bush_mask(plain.xyz[:, 0], plain.xyz[:, 1]) & np.isin(plain.labels, (2, 3))
    assert ground_in_bush.sum() > 5 * max(opaque_in_bush.sum(), 1)
    low_bush = (porous.labels == 5) & (porous.truth.height_above_ground(porous.xyz) < 0.5 * 1.27)
    assert low_bush.sum() > 0


# --------------------------------------------------------------------------- neighbourhood prior

def _brute(n, k, a, b, s):
    h, w = n.shape
    out = np.full(n.shape, np.nan)
    for i in range(h):
        for j in range(w):
            if n[i, j] == 0:
                continue
            sl = (slice(max(i - 1, 0), i + 2), slice(max(j - 1, 0), j + 2))
            nn = n[sl].sum() - n[i, j]
            kk = k[sl].sum() - k[i, j]
            m = (a + kk) / (a + b + nn)
            out[i, j] = (s * m + k[i, j]) / (s + n[i, j])
    return out


def test_neighbourhood_mean_matches_the_formula(monkeypatch):
    rng = np.random.default_rng(1)
    n = rng.poisson(1.5, (23, 17))
    k = rng.binomial(n, 0.4)
    monkeypatch.setattr(occ, "_NB_ROWS", 5)       # several row blocks
    got = neighbourhood_posterior_mean(n, k, 0.6, 0.8, 1.5)
    want = _brute(n, k, 0.6, 0.8, 1.5)
    assert np.array_equal(np.isnan(got), n == 0)
    np.testing.assert_allclose(got[n > 0], want[n > 0], rtol=1e-6)
    sd = neighbourhood_posterior_std(n, k, 0.6, 0.8, 1.5)
    assert np.array_equal(np.isnan(sd), n == 0) and np.all(sd[n > 0] > 0)


def test_neighbourhood_map_and_params():
    n = np.array([[3, 3, 3], [3, 1, 3], [3, 3, 0]], dtype=np.uint32)
    k = np.array([[3, 3, 3], [3, 0, 3], [3, 3, 0]], dtype=np.uint32)
    prior = data_driven_prior(n, k)
    m = core.OccupancyMap(core.GridSpec(0.0, 0.15, 0.05, 3, 3), n, k, prior)
    plain = m.mean()
    np.testing.assert_allclose(plain, posterior_mean(n, k, prior.alpha, prior.beta))
    from dataclasses import replace
    nb = replace(m, neighbourhood=1.0).mean()
    # the lone ground point among bush cells reads as occupied rather than free
    assert nb[1, 1] > plain[1, 1] + 0.05 and np.isnan(nb[2, 2])
    np.testing.assert_allclose(nb[0, 0], plain[0, 0], atol=0.05)
    with pytest.raises(core.InputError, match="neighbourhood strength"):
        core.OrchardMapParams(neighbourhood=-1)
    with pytest.raises(core.InputError, match="greater than 0"):
        neighbourhood_posterior_mean(n, k, 0.5, 0.5, 0.0)
    p = core.OrchardMapParams()
    assert p.neighbourhood_used == 3.0 and p.detrend_used
    q = core.OrchardMapParams(refine=False)
    assert q.neighbourhood_used == 0.0 and not q.detrend_used


# --------------------------------------------------------------------------- detrend

def test_ground_plane_under_bushes():
    s = synthetic.make_orchard(synthetic.OrchardScene(size_x=30, size_y=30, density=200, slope=20,
                                            slope_azimuth=30, terrain_relief=0.0), seed=4)
    a, b, _c = ground_plane(s.xyz - s.xyz.min(axis=0))
    # falling towards azimuth 30 degrees at 20 %: gradient -0.2 * (sin 30, cos 30)
    assert a == pytest.approx(-0.1, abs=0.01) and b == pytest.approx(-0.1732, abs=0.01)


def test_orchard_map_detrend_leaves_input_and_flat_sites_alone():
    s = synthetic.make_orchard(synthetic.OrchardScene(size_x=24, size_y=24, density=400, slope=22,
                                            terrain_relief=0.5), seed=1)
    origin = np.floor(s.xyz.min(axis=0))
    xyz = s.xyz - origin
    before = xyz.copy()
    on = core.orchard_map(xyz, origin, core.OrchardMapParams(), keep_heights=True)
    assert np.array_equal(xyz, before)
    off = core.orchard_map(xyz, origin, core.OrchardMapParams(detrend=False))
    truth = s.truth.bush_cells(on.map.grid)
    p_on = occupancy_best_threshold(on.map.mean(), truth)
    p_off = occupancy_best_threshold(off.map.mean(), s.truth.bush_cells(off.map.grid))
    assert min(p_on["precision"], p_on["recall"]) >= min(p_off["precision"], p_off["recall"]) - 0.005
    # heights stay heights above the ground (not above the tilted plane)
    hag = s.truth.height_above_ground(s.xyz)
    ground = on.ground & np.isin(s.labels, (2, 3))
    assert np.median(np.abs(on.height[ground] - hag[ground])) < 0.05
    flat = synthetic.make_orchard(synthetic.OrchardScene(size_x=20, size_y=20, density=300, terrain_relief=0.0),
                             seed=2)
    o = np.floor(flat.xyz.min(axis=0))
    a = core.orchard_map(flat.xyz - o, o, core.OrchardMapParams()).map
    b = core.orchard_map(flat.xyz - o, o, core.OrchardMapParams(detrend=False)).map
    assert np.array_equal(a.k, b.k)          # a tilt below 2 % is left alone


# --------------------------------------------------------------------------- obstacle sides

def test_side_rule_on_low_bushes_in_tall_grass():
    """Low bushes (0.8-1.1 m) in 0.45-0.6 m grass: the side rule gives back their rims.

    The family's worst member (``low_grassy``, seed 100, which no default was
    chosen on) at 1500 points/m^2, under the default neighbourhood prior:
    min(P, R) at the best threshold 0.887 without the rule, 0.914 with it
    (0.896 and 0.928 while the fine cloth ran over the elevations, before
    ``flatten``); the points it turns off-ground are mostly the bushes' own.
    """
    p = synthetic.orchard_family_member("low_grassy", 100, density=1500)
    s = synthetic.make_orchard(p, seed=100)
    origin = np.floor(s.xyz.min(axis=0))
    xyz = s.xyz - origin
    scores, ground = {}, {}
    for step in (0.0, 0.1):
        res = core.orchard_map(xyz, origin, core.OrchardMapParams(side_step=step))
        best = occupancy_best_threshold(res.map.mean(), s.truth.bush_cells(res.map.grid, "touched"))
        scores[step] = min(best["precision"], best["recall"])
        ground[step] = res.ground
    print(f"\nlow_grassy seed 100, 1500/m^2: min(P, R) {scores[0.0]:.4f} without the side rule, "
          f"{scores[0.1]:.4f} with it")
    assert scores[0.1] >= 0.905 and scores[0.1] >= scores[0.0] + 0.02       # measured 0.914, +0.026
    turned = ground[0.0] & ~ground[0.1]
    assert not np.any(ground[0.1] & ~ground[0.0])          # the rule only adds off-ground points
    bush = np.count_nonzero(s.labels[turned] == 5) / np.count_nonzero(turned)
    print(f"{np.count_nonzero(turned)} points turned off-ground, {bush:.1%} of them bush")
    assert bush >= 0.75                                                    # measured 0.819


# --------------------------------------------------------------------------- rolling ground

def test_fine_cloth_over_heights_on_rolling_ground():
    """``rolling`` seed 2 (a tuning seed): 10 m of relief in waves, 600 points/m^2.

    Over the elevations the fine cloth starts as one flat sheet at the lowest kept
    point, bridges the hollows and cuts the crests: measured min(P, R) 0.770 at the
    best threshold. Over the heights above the band's ground (the default,
    ``flatten``) it meets a flat cloud: 0.985. (The low-vegetation rule, measured
    off for the flat cloth here, gives back much of it there: 0.962, since the
    ground it calls obstacles lies low above the band's ground.)
    """
    p = synthetic.orchard_family_member("rolling", 2, density=600)
    assert 4 <= p.terrain_relief <= 12 and p.slope <= 8
    s = synthetic.make_orchard(p, seed=2)
    origin = np.floor(s.xyz.min(axis=0))
    xyz = s.xyz - origin
    assert core.OrchardMapParams().flatten_used and not core.OrchardMapParams(refine=False).flatten_used
    score = {}
    for flatten in (True, False):
        params = core.OrchardMapParams(flatten=flatten,
                                       **({} if flatten else {"min_obstacle_height": 0.0}))
        res = core.orchard_map(xyz, origin, params, keep_heights=True)
        best = occupancy_best_threshold(res.map.mean(), s.truth.bush_cells(res.map.grid, "touched"))
        score[flatten] = min(best["precision"], best["recall"])
        if flatten:
            # heights stay heights above the ground
            g = res.ground & np.isin(s.labels, (2, 3))
            hag = s.truth.height_above_ground(s.xyz[g])
            assert np.median(np.abs(res.height[g] - hag)) < 0.05
    print(f"\nrolling seed 2, 600/m^2: min(P, R) {score[True]:.4f} over heights, {score[False]:.4f} flat")
    assert score[True] >= 0.97 and score[False] <= 0.8          # measured 0.985 and 0.770
    # points left out of the cloths (withheld, here every 20th) still get heights above the
    # fine cloth over the heights: measured |error| median 0.018 m, p95 0.059 m for the ground among them
    left = np.zeros(len(s), bool)
    left[::20] = True
    res = core.orchard_map(xyz, origin, core.OrchardMapParams(), ignore=left, keep_heights=True)
    g = left & res.kept & np.isin(s.labels, (2, 3))
    assert g.sum() > 1000
    err = np.abs(res.height[g] - s.truth.height_above_ground(s.xyz[g]))
    assert np.median(err) < 0.05 and np.percentile(err, 95) < 0.12


def _weeds_bush_post(seed=5):
    """12 x 8 m at 1500 points/m²: rough weeds 0-0.45 m over x 1-5 m (75 % cover), a 0.95 m dome
    bush (radius 0.8 m) at (8.5, 4), a 0.1 m post 1.5 m tall at (10.5, 2), bare ground elsewhere."""
    from tilefactory import weeds_and_bushes

    rng = np.random.default_rng(seed)
    n = 12 * 8 * 1500
    xy = rng.uniform([0, 0], [12, 8], (n, 2))
    z = weeds_and_bushes(np.zeros(n), (xy[:, 0] > 1) & (xy[:, 0] < 5),
                         np.hypot(xy[:, 0] - 8.5, xy[:, 1] - 4.0), rng)
    post = (np.abs(xy[:, 0] - 10.5) < 0.05) & (np.abs(xy[:, 1] - 2.0) < 0.05)
    z[post] = rng.uniform(0, 1.5, int(post.sum()))
    z += 0.01 * rng.standard_normal(n)
    return np.column_stack([xy, z])


def test_low_vegetation_is_driveable_and_bushes_rims_and_posts_stay_obstacles():
    """MIN_OBSTACLE_HEIGHT: weeds under 0.55 m read driveable; the bush, its rim and a post do not.

    Measured: with the rule off (the method's), 33 % of the weed cells have E > 0.5 and their
    median E is 0.18; with the default (0.55 m within 0.4 m) none and 0.0003. The bush's cells
    within 0.6 m (median 0.986), its rim 0.6-0.75 m out (99 % above 0.5) and the post (0.80)
    are the same either way.
    """
    origin = np.array([500000.0, 4000000.0, 100.0])
    xyz = _weeds_bush_post()
    out = {}
    ground, n_low = {}, {}
    for h in (None, 0.0):
        res = core.orchard_map(xyz, origin, core.OrchardMapParams(min_obstacle_height=h))
        m = res.map
        ground[h], n_low[h] = res.ground, res.low_vegetation
        e, g = m.mean(), m.grid
        rows, cols = np.mgrid[0:g.height, 0:g.width]
        cx = g.xmin - origin[0] + (cols + 0.5) * g.cell
        cy = g.ymax - origin[1] - (rows + 0.5) * g.cell
        rc = np.hypot(cx - 8.5, cy - 4.0)
        weeds = (cx > 1.5) & (cx < 4.5) & (cy > 0.5) & (cy < 7.5)
        out[h] = dict(weeds=np.nanmean(e[weeds] > 0.5), bush=np.nanmedian(e[rc < 0.6]),
                      rim=np.nanmean(e[(rc > 0.6) & (rc < 0.75)] > 0.5),
                      post=np.nanmax(e[(np.abs(cx - 10.5) < 0.05) & (np.abs(cy - 2.0) < 0.05)]))
    assert out[0.0]["weeds"] > 0.2 and out[None]["weeds"] == 0.0
    # the points it turned (measured 22,228) all lie in the weed strip, and it turns none back
    turned = ground[None] & ~ground[0.0]
    assert turned.sum() == n_low[None] > 15000 and n_low[0.0] == 0
    assert ((xyz[turned, 0] > 1) & (xyz[turned, 0] < 5)).all() and not (ground[0.0] & ~ground[None]).any()
    for h in out:
        assert out[h]["bush"] > 0.95 and out[h]["rim"] > 0.95 and out[h]["post"] > 0.7


def test_low_vegetation_rule_equals_a_brute_force_count_and_works_without_flatten():
    """_low_vegetation against a per-point loop; with FLATTEN off the rule still clears the weeds."""
    from grove.core.io.raster import GridSpec
    from grove.core.occupancy.orchard import _low_vegetation

    rng = np.random.default_rng(3)
    g = GridSpec(0.0, 2.0, 0.1, 20, 20)
    n = 3000
    flat = rng.integers(0, g.width * g.height, n).astype(np.int32)
    inside = rng.random(n) > 0.05
    height = rng.uniform(0, 0.54, n).astype(np.float32)
    height[rng.random(n) < 0.004] = 0.9                  # a few tall points: about half the cells reach one
    height[rng.random(n) < 0.01] = 0.55                  # exactly the height counts as tall
    height[rng.random(n) < 0.01] = np.nan
    got = _low_vegetation(flat, inside, height, g, 0.55, 0.2)
    rows, cols = np.divmod(flat, g.width)
    tall = inside & (height >= 0.55)
    want = np.zeros(n, bool)
    for i in np.flatnonzero(inside):
        near = tall & (np.abs(rows - rows[i]) <= 2) & (np.abs(cols - cols[i]) <= 2)
        want[i] = not near.any()
    np.testing.assert_array_equal(got, want)
    assert 0.1 < got.mean() < 0.9 and not got[~inside].any()
    origin = np.array([500000.0, 4000000.0, 100.0])
    xyz = _weeds_bush_post()
    for flatten in (False, True):
        m = core.orchard_map(xyz, origin, core.OrchardMapParams(flatten=flatten)).map
        e, gr = m.mean(), m.grid
        cx = gr.xmin - origin[0] + (np.arange(gr.width) + 0.5) * gr.cell
        weeds = (cx > 1.5) & (cx < 4.5)
        assert np.nanmean(e[5:-5, weeds] > 0.5) == 0.0


def test_low_vegetation_parameters():
    assert core.OrchardMapParams().min_obstacle_height_used == 0.55
    assert core.OrchardMapParams(refine=False).min_obstacle_height_used == 0.0
    assert core.OrchardMapParams(refine=False, min_obstacle_height=0.3).min_obstacle_height_used == 0.3
    with pytest.raises(core.InputError, match="minimum obstacle height must be 0 m"):
        core.OrchardMapParams(min_obstacle_height=-0.1)
    with pytest.raises(core.InputError, match="below MAX_HEIGHT, or to 0"):
        core.OrchardMapParams(min_obstacle_height=6.0)
    # the default height too: a band lower than it would make every point ground
    with pytest.raises(core.InputError, match=r"\(0.55 m\) must lie below the maximum height \(0.5 m\)"):
        core.OrchardMapParams(max_height=0.5)
    assert core.OrchardMapParams(max_height=0.5, min_obstacle_height=0).min_obstacle_height_used == 0
    assert core.OrchardMapParams(max_height=0.5, refine=False).max_height == 0.5
    with pytest.raises(core.InputError, match="obstacle radius.*default is 0.4 m"):
        core.OrchardMapParams(obstacle_radius=float("nan"))
