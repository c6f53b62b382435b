"""grove.core occupancy maths: prior, posterior, counting, grid snapping, ROS export.

Every expected number here is computed by hand (in the comments) or by an
independent formulation in the test, not by the code under test.
"""

import math
import os

import numpy as np
import pytest
from grove import core, synthetic

# ---------------------------------------------------------------------------
# data-driven prior
# ---------------------------------------------------------------------------

def test_data_driven_prior_hand_computed():
    # 6 cells, one empty.  C = 5 observed cells.
    # cell:      a  b  c  d  e  f
    n = np.array([4, 2, 3, 1, 5, 0])
    k = np.array([4, 1, 0, 0, 2, 0])
    # off-ground cells (k > 0): a, b, e -> C_o = 3;  ground cells (n - k > 0): b, c, d, e -> C_g = 4
    prior = core.occupancy.data_driven_prior(n, k)
    assert prior.alpha == pytest.approx(3 / 5)
    assert prior.beta == pytest.approx(4 / 5)
    assert prior.mean == pytest.approx(3 / 7)
    assert prior.strength == pytest.approx(7 / 5)
    assert prior.kind == "data"


def test_data_driven_prior_is_the_density_weighted_binomial_reading():
    """The prior equals the method's sentence written out term by term."""
    rng = np.random.default_rng(3)
    n = rng.poisson(3.0, 5000)
    k = rng.binomial(n, 0.3)
    n[:700] = 0
    k[:700] = 0
    observed = n > 0
    C = observed.sum()
    N_o, N_g = k.sum(), (n - k).sum()
    nbar = (N_o + N_g) / C                     # average points per cell
    p_off = N_o / (N_o + N_g)                  # binomial share of off-ground points
    rho_o = N_o / np.count_nonzero(k)          # density of the off-ground cloud, points per cell
    rho_g = N_g / np.count_nonzero(n - k)      # density of the ground cloud
    alpha = nbar * p_off / rho_o
    beta = nbar * (1 - p_off) / rho_g
    prior = core.occupancy.data_driven_prior(n, k)
    assert prior.alpha == pytest.approx(alpha, rel=1e-12)
    assert prior.beta == pytest.approx(beta, rel=1e-12)


def test_data_driven_prior_ignores_sampling_density():
    """Doubling the density of one surface does not move the prior."""
    n = np.array([3, 3, 2, 2, 2, 2])
    k = np.array([3, 3, 0, 0, 0, 0])
    p1 = core.occupancy.data_driven_prior(n, k)
    n2 = np.where(k > 0, 2 * n, n)
    p2 = core.occupancy.data_driven_prior(n2, np.where(k > 0, 2 * k, k))
    assert (p1.alpha, p1.beta) == (p2.alpha, p2.beta) == (2 / 6, 4 / 6)


def test_data_driven_prior_empty_partial_cloud_is_floored():
    prior = core.occupancy.data_driven_prior(np.array([2, 3, 0, 1]), np.array([0, 0, 0, 0]))
    assert prior.alpha == pytest.approx(1 / 3)   # floored at one cell
    assert prior.beta == pytest.approx(3 / 3)


def test_data_driven_prior_needs_observed_cells():
    with pytest.raises(core.InputError, match="No cell"):
        core.occupancy.data_driven_prior(np.zeros(4, int), np.zeros(4, int))


def test_uniform_and_manual_priors():
    assert core.occupancy.resolve_prior("uniform") == core.BetaPrior(1.0, 1.0, "uniform")
    assert core.occupancy.resolve_prior("manual", alpha=0.3, beta=2).alpha == 0.3
    for bad in (0, -1, float("nan"), float("inf")):
        with pytest.raises(core.InputError, match="alpha must be greater than 0"):
            core.occupancy.resolve_prior("manual", alpha=bad, beta=1)
        with pytest.raises(core.InputError, match="beta must be greater than 0"):
            core.occupancy.resolve_prior("manual", alpha=1, beta=bad)


# ---------------------------------------------------------------------------
# posterior
# ---------------------------------------------------------------------------

def test_posterior_mean_hand_computed():
    # alpha = 0.5, beta = 0.75 -> alpha + beta = 1.25
    n = np.array([[0, 1, 1], [4, 10, 2]])
    k = np.array([[0, 1, 0], [3, 10, 1]])
    e = core.occupancy.posterior_mean(n, k, 0.5, 0.75)
    assert e.dtype == np.float32
    assert math.isnan(e[0, 0])                         # unknown, never 0 or 1
    assert e[0, 1] == pytest.approx(1.5 / 2.25)        # (0.5 + 1) / (1.25 + 1) = 0.6667
    assert e[0, 2] == pytest.approx(0.5 / 2.25)        # 0.2222
    assert e[1, 0] == pytest.approx(3.5 / 5.25)        # 0.6667
    assert e[1, 1] == pytest.approx(10.5 / 11.25)      # 0.9333
    assert e[1, 2] == pytest.approx(1.5 / 3.25)        # 0.4615


def test_posterior_damps_sparse_cells_towards_prior():
    """E = w k/n + (1 - w) m with w = n / (n + a + b): few points stay near the prior mean."""
    a, b = 0.4, 0.9
    m = a / (a + b)
    n = np.arange(1, 41)
    for frac in (0.0, 1.0):
        k = np.round(frac * n).astype(int)
        e = core.occupancy.posterior_mean(n, k, a, b).astype(np.float64)
        w = n / (n + a + b)
        np.testing.assert_allclose(e, w * k / n + (1 - w) * m, rtol=1e-6)
        dist = np.abs(e - frac)
        assert np.all(np.diff(dist) < 0)        # more points -> closer to the data
    # one off-ground point cannot make a cell as certain as 20 of them
    one = core.occupancy.posterior_mean(np.array([1]), np.array([1]), a, b)[0]
    many = core.occupancy.posterior_mean(np.array([20]), np.array([20]), a, b)[0]
    assert one == pytest.approx(1.4 / 2.3) and one < 0.61 < 0.95 < many   # 20.4 / 21.3 = 0.958


def test_posterior_std_matches_beta_distribution():
    from scipy import stats

    n = np.array([0, 1, 5, 12, 100])
    k = np.array([0, 0, 2, 12, 37])
    a, b = 0.6, 0.8
    s = core.occupancy.posterior_std(n, k, a, b)
    assert math.isnan(s[0])
    expect = [stats.beta(a + kk, b + nn - kk).std() for nn, kk in zip(n[1:], k[1:])]
    np.testing.assert_allclose(s[1:], expect, rtol=1e-6)
    # by hand, uniform prior, n = 2, k = 1: Beta(2, 2), var = 4 / (16 * 5) = 0.05
    assert core.occupancy.posterior_std(np.array([2]), np.array([1]), 1, 1)[0] == pytest.approx(math.sqrt(0.05))


# ---------------------------------------------------------------------------
# counting
# ---------------------------------------------------------------------------

def test_counter_hand_counts():
    grid = core.GridSpec(10.0, 12.0, 1.0, 3, 2)       # x 10..13, y 10..12, row 0 = north
    c = core.occupancy.OccupancyCounter(grid)
    x = np.array([10.5, 10.2, 12.9, 11.0, 12.99, 13.5])
    y = np.array([11.5, 11.1, 10.2, 10.0, 10.0, 11.0])
    off = np.array([True, False, True, False, False, True])
    c.add(x, y, off)
    assert c.n.tolist() == [[2, 0, 0], [0, 1, 2]]
    assert c.k.tolist() == [[1, 0, 0], [0, 0, 1]]
    assert c.outside == 1 and c.points == 5


def test_counter_chunks_equal_reference_both_paths():
    rng = np.random.default_rng(0)
    grid = core.GridSpec(0.0, 100.0, 0.05, 2000, 2000)
    x = rng.uniform(0, 100, 300_000)
    y = rng.uniform(0, 100, 300_000)
    off = rng.random(300_000) < 0.4
    # reference with np.add.at
    col = np.floor(x / 0.05).astype(int)
    row = np.floor((100 - y) / 0.05).astype(int)
    ref_n = np.zeros((2000, 2000), np.int64)
    ref_k = np.zeros((2000, 2000), np.int64)
    np.add.at(ref_n, (row, col), 1)
    np.add.at(ref_k, (row[off], col[off]), 1)
    # sparse chunks (np.unique path) and spatially coherent chunks (bincount path)
    c = core.occupancy.OccupancyCounter(grid)
    for s in range(0, x.size, 1000):
        c.add(x[s:s + 1000], y[s:s + 1000], off[s:s + 1000])
    order = np.argsort(row * 2000 + col)
    c2 = core.occupancy.OccupancyCounter(grid)
    for s in range(0, x.size, 50_000):
        i = order[s:s + 50_000]
        c2.add(x[i], y[i], off[i])
    for cc in (c, c2):
        np.testing.assert_array_equal(cc.n, ref_n)
        np.testing.assert_array_equal(cc.k, ref_k)


def test_grid_snapped_to_cell_multiples_and_tiles_align():
    g1 = core.occupancy.occupancy_grid_spec(500000.013, 5400000.031, 500010.0, 5400010.0, 0.05)
    g2 = core.occupancy.occupancy_grid_spec(500007.777, 5400003.3, 500020.0, 5400020.0, 0.05)
    for g in (g1, g2):
        assert g.xmin / 0.05 == pytest.approx(round(g.xmin / 0.05), abs=1e-6)
        assert g.ymax / 0.05 == pytest.approx(round(g.ymax / 0.05), abs=1e-6)
    assert g1.xmin == pytest.approx(500000.0) and g1.ymax == pytest.approx(5400010.0)
    # a column of one tile is a column of the other, shifted by a whole number of cells
    shift = (g2.xmin - g1.xmin) / 0.05
    assert shift == pytest.approx(round(shift), abs=1e-6)


def test_points_of_two_tiles_land_in_the_same_cells():
    rng = np.random.default_rng(5)
    x = rng.uniform(0, 20, 20000) + 600000
    y = rng.uniform(0, 20, 20000) + 4100000
    off = rng.random(20000) < 0.5
    whole = core.occupancy_grid(x, y, off, 0.05)
    west = x < 600010
    a = core.occupancy_grid(x[west], y[west], off[west], 0.05)
    b = core.occupancy_grid(x[~west], y[~west], off[~west], 0.05)
    for part in (a, b):
        c0 = round((part.grid.xmin - whole.grid.xmin) / 0.05)
        r0 = round((whole.grid.ymax - part.grid.ymax) / 0.05)
        h, w = part.grid.shape
        np.testing.assert_array_equal(whole.n[r0:r0 + h, c0:c0 + w][part.n > 0], part.n[part.n > 0])


def test_cell_size_and_budget_refusals():
    for bad in (0.0, -0.05, float("nan")):
        with pytest.raises(core.InputError, match="cell size must be greater than 0"):
            core.occupancy.occupancy_grid_spec(0, 0, 10, 10, bad)
    # 10 km at 5 cm = 200001 x 200001 cells: refused with the size
    with pytest.raises(core.MemoryBudgetError) as err:
        core.occupancy.occupancy_grid_spec(0, 0, 10000, 10000, 0.05)
    msg = str(err.value)
    assert "200,001" in msg.replace("200001", "200,001") and "GiB" in msg and "cell size" in msg


def test_occupancy_grid_errors_no_ground_and_empty():
    x = np.array([0.0, 1.0, 2.0])
    with pytest.raises(core.InputError, match="no ground points"):
        core.occupancy_grid(x, x, np.ones(3, bool), 0.5)
    with pytest.raises(core.InputError, match="filtered out"):
        core.occupancy_grid(np.empty(0), np.empty(0), np.empty(0, bool), 0.5)


def test_occupancy_map_numbers():
    x = np.array([0.01, 0.02, 0.03, 0.07, 0.12])
    y = np.array([0.04, 0.04, 0.04, 0.04, 0.04])
    off = np.array([True, True, False, False, True])
    m = core.occupancy_grid(x, y, off, 0.05)
    # grid x 0..0.15 (3 columns), y 0..0.05 (1 row): n = [3, 1, 1], k = [2, 0, 1]
    assert m.grid.shape == (1, 3)
    assert m.n.tolist() == [[3, 1, 1]] and m.k.tolist() == [[2, 0, 1]]
    # C = 3, C_o = 2 (cells 0, 2), C_g = 2 (cells 0, 1)
    assert (m.prior.alpha, m.prior.beta) == pytest.approx((2 / 3, 2 / 3))
    e = m.mean()
    np.testing.assert_allclose(e[0], [(2 / 3 + 2) / (4 / 3 + 3), (2 / 3) / (4 / 3 + 1),
                                      (2 / 3 + 1) / (4 / 3 + 1)], rtol=1e-6)
    assert m.coverage == 1.0 and m.cells == 3


# ---------------------------------------------------------------------------
# ROS export
# ---------------------------------------------------------------------------

def _read_pgm(path):
    data = open(path, "rb").read()
    tokens, pos = [], 0
    while len(tokens) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        tokens.append(data[pos:end])
        pos = end
    pos += 1  # the single whitespace after maxval
    assert tokens[0] == b"P5" and tokens[3] == b"255"
    w, h = int(tokens[1]), int(tokens[2])
    return np.frombuffer(data[pos:], dtype=np.uint8).reshape(h, w)


def _read_yaml(path):
    out = {}
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if line:
            key, value = line.split(":", 1)
            out[key.strip()] = value.strip()
    return out


def test_ros_trinary_values():
    e = np.array([[np.nan, 0.0, 0.1959, 0.196], [0.5, 0.65, 0.6501, 1.0]], dtype=np.float32)
    t = core.occupancy.ros_trinary(e, 0.196, 0.65)
    assert t.tolist() == [[205, 254, 254, 205], [205, 205, 0, 0]]
    # map_server reads (255 - v) / 255 and classifies it back identically
    p = (255 - t.astype(float)) / 255
    assert np.all(p[t == 0] > 0.65) and np.all(p[t == 254] < 0.196)
    assert np.all((p[t == 205] >= 0.196) & (p[t == 205] <= 0.65))


def test_write_ros_map_files(tmp_path):
    grid = core.GridSpec(500000.0, 5400000.15, 0.05, 4, 3)
    e = np.array([[0.9, 0.1, np.nan, 0.5],
                  [0.0, 0.0, 0.0, 0.0],
                  [1.0, 1.0, 0.3, 0.01]], dtype=np.float32)
    yaml_path, pgm_path = core.occupancy.write_ros_map(str(tmp_path / "map.yaml"), e, grid, 0.196, 0.65,
                                             crs="EPSG:32632")
    assert os.path.basename(pgm_path) == "map.pgm"
    img = _read_pgm(pgm_path)
    # row 0 of the image is the northern row, as in the GeoTIFF
    assert img.tolist() == [[0, 254, 205, 205], [254, 254, 254, 254], [0, 0, 205, 254]]
    y = _read_yaml(yaml_path)
    assert y["image"] == "map.pgm" and y["mode"] == "trinary" and y["negate"] == "0"
    assert float(y["resolution"]) == 0.05
    origin = [float(v) for v in y["origin"].strip("[]").split(",")]
    assert origin == pytest.approx([500000.0, 5400000.0, 0.0])     # lower-left corner
    assert float(y["occupied_thresh"]) == 0.65 and float(y["free_thresh"]) == 0.196
    assert "EPSG:32632" in open(yaml_path).read()
    assert sorted(os.listdir(tmp_path)) == ["map.pgm", "map.yaml"]   # no temporary files left


def test_ros_map_refusals(tmp_path):
    grid = core.GridSpec(0.0, 1.0, 0.5, 2, 2)
    e = np.zeros((2, 2), np.float32)
    with pytest.raises(core.InputError, match="folder .* does not exist"):
        core.occupancy.write_ros_map(str(tmp_path / "missing" / "map.yaml"), e, grid)
    with pytest.raises(core.InputError, match="free threshold .* lower than the occupied"):
        core.occupancy.write_ros_map(str(tmp_path / "map.yaml"), e, grid, 0.7, 0.65)
    with pytest.raises(core.InputError, match="free threshold .* lower than the occupied"):
        core.occupancy.check_ros_thresholds(0.5, 0.5)
    with pytest.raises(core.InputError, match=".yaml"):
        core.occupancy.check_ros_output(str(tmp_path / "map.png"))
    assert os.listdir(tmp_path) == []


# ---------------------------------------------------------------------------
# height filter and threshold sweep
# ---------------------------------------------------------------------------

def test_height_filter_masks():
    h = np.array([-0.5, -0.2, -0.19, 0.0, 6.0, 6.01, np.nan])
    r = core.height_filter(h, -0.2, 6.0)
    assert r.below.tolist() == [True, False, False, False, False, False, False]
    assert r.above.tolist() == [False, False, False, False, False, True, False]
    assert r.kept_count == 5 and r.removed_count == 2
    with pytest.raises(core.InputError, match="lower than the maximum"):
        core.height_filter(h, 1.0, 1.0)


@pytest.mark.parametrize("criterion", ["f1", "balanced"])
def test_best_threshold_against_brute_force(criterion):
    rng = np.random.default_rng(2)
    v = np.round(rng.random(2000), 2).astype(np.float32)
    truth = rng.random(2000) < v            # noisy but informative
    v[:50] = np.nan
    res = core.evaluation.occupancy_best_threshold(v, truth, criterion=criterion)
    best = None
    ok = np.isfinite(v)
    for t in np.unique(v[ok]):
        pred = v[ok] >= t
        tp = np.sum(pred & truth[ok])
        fp = np.sum(pred & ~truth[ok])
        prec, rec = tp / (tp + fp), tp / truth[ok].sum()
        score = 2 * prec * rec / (prec + rec) if criterion == "f1" else min(prec, rec)
        if best is None or score > best[0] + 1e-12:
            best = (score, t, prec, rec)
    assert res["threshold"] == pytest.approx(best[1])
    assert (res["precision"], res["recall"]) == pytest.approx(best[2:])
    fixed = core.evaluation.occupancy_best_threshold(v, truth, threshold=best[1])
    assert (fixed["precision"], fixed["recall"]) == pytest.approx(best[2:]) and fixed["cells"] == 1950


def test_compact_rows_in_place_equals_fancy_indexing():
    from grove.core.occupancy.orchard import _compact_rows

    rng = np.random.default_rng(9)
    a = rng.random((10_000, 3))
    mask = rng.random(10_000) < 0.6
    expect = a[mask].copy()
    got = _compact_rows(a, mask, block=777)
    assert np.shares_memory(got, a)
    np.testing.assert_array_equal(got, expect)


def test_gross_low_outliers():
    rng = np.random.default_rng(4)
    n = 200_000
    xyz = np.column_stack([rng.uniform(0, 100, n), rng.uniform(0, 100, n), np.zeros(n)])
    xyz[:, 2] = 0.3 * xyz[:, 0] + rng.normal(0, 0.05, n)     # a 30 % slope: 3 m per 10 m cell
    xyz[:, 2][rng.random(n) < 0.2] += rng.uniform(0, 4, int(np.sum(rng.random(n) < 0.2)))[:1]  # some bushes
    bad = rng.choice(n, 25, replace=False)
    xyz[bad, 2] -= 40.0
    low = core.ground.gross_low_outliers(xyz, depth=5.0)
    assert set(np.flatnonzero(low)) == set(bad)
    assert not core.ground.gross_low_outliers(xyz, depth=0).any()


def test_one_simulation_gives_plain_and_smoothed_cloth_of_classify_ground():
    """The fine pass's two cloths equal classify_ground without and with slope smoothing."""
    from grove.core.occupancy.orchard import _cloth_pass

    rng = np.random.default_rng(8)
    n = 40_000
    x, y = rng.uniform(0, 30, n), rng.uniform(0, 20, n)
    z = 0.05 * x + rng.normal(0, 0.02, n)
    z[(x > 10) & (x < 22)] += 0.3                      # a raised flat patch (tall grass)
    z[(x - 5) ** 2 + (y - 10) ** 2 < 1.0] += 1.0       # a bush
    xyz = np.column_stack([x, y, z])
    csf = core.CSF.from_scene(1, cloth_resolution=0.5, class_threshold=0.2)
    h_plain, h_smooth, plain, smooth = _cloth_pass(xyz, csf, core.Monitor(), smoothed=True)
    a = core.classify_ground(xyz, csf)
    b = core.classify_ground(xyz, core.CSF.from_scene(1, cloth_resolution=0.5, class_threshold=0.2,
                                                      slope_smoothing=True))
    assert not np.array_equal(a.cloth.heights, b.cloth.heights)      # smoothing did something
    np.testing.assert_array_equal(h_plain, a.height.astype(np.float32))
    np.testing.assert_array_equal(h_smooth, b.height.astype(np.float32))
    np.testing.assert_array_equal(plain.heights, a.cloth.heights)
    np.testing.assert_array_equal(smooth.heights, b.cloth.heights)


def test_fast_rasterisation_and_bbox_equal_the_cloth_simulation():
    import grove.core.ground.csf as csf
    from grove.core._compiled.blocks import bbox
    from grove.core.occupancy.orchard import _cloth_pass

    rng = np.random.default_rng(11)
    n = 50_003
    xyz = np.column_stack([rng.uniform(0, 30, n), rng.uniform(0, 20, n), rng.normal(0, 1, n)])
    xyz[:400] = xyz[400:800]                                  # exact ties: the first point wins
    xyz[800:1200, :2] = xyz[800:1200, :2] * 0.1 + 35          # sparse corner: nodes without candidates
    mn, mx = bbox(xyz)
    np.testing.assert_array_equal(mn, xyz.min(axis=0))
    np.testing.assert_array_equal(mx, xyz.max(axis=0))
    chunk = csf._CHUNK
    try:
        csf._CHUNK = 6000
        for res in (2.0, 0.5, 0.3):
            ox, oy, nx, ny = csf._cloth_geometry(mn, mx, res)
            keys = csf._node_keys(xyz, ox, oy, res, nx, ny)
            col = np.minimum(((xyz[:, 0] - ox) / res + 0.5).astype(int), nx - 1)
            row = np.minimum(((xyz[:, 1] - oy) / res + 0.5).astype(int), ny - 1)
            np.testing.assert_array_equal(keys, row * nx + col)
        c = core.CSF.from_scene(2, cloth_resolution=1.0)
        h, _, cloth, _ = _cloth_pass(xyz, c, core.Monitor())
        ref = core.classify_ground(xyz, c)
        np.testing.assert_array_equal(h, ref.height.astype(np.float32))
        np.testing.assert_array_equal(cloth.heights, ref.cloth.heights)
    finally:
        csf._CHUNK = chunk


def test_under_obstacles_hand_made():
    """Ground points 0.5 m or more below an off-ground point of their own cell count as off-ground."""
    from grove.core.occupancy.orchard import _under_obstacles

    flat = np.array([0, 0, 0, 1, 1, 2, 2, 2, 3])
    z = np.array([0.0, 0.6, 0.1, 0.0, 0.3, 0.2, 1.0, 0.9, 0.0])
    off = np.array([False, True, False, False, True, False, True, True, False])
    under = _under_obstacles(flat, z, off, 5, 0.5)
    # cell 0: 0.0 is 0.6 below the off point, 0.1 only 0.5 below -> both (<= gap)
    # cell 1: 0.0 is only 0.3 below; cell 2: 0.2 is 0.8 below the highest (1.0); cell 3: no off point
    assert under.tolist() == [True, False, True, False, False, True, False, False, False]
    # many off-ground points per cell: the maximum is found whatever their order
    rng = np.random.default_rng(0)
    flat = rng.integers(0, 50, 20000)
    z = rng.random(20000) * 2
    off = rng.random(20000) < 0.3
    top = np.full(50, -np.inf)
    np.maximum.at(top, flat[off], z[off])
    expect = ~off & (z <= top[flat].astype(np.float32) - np.float32(0.5))
    np.testing.assert_array_equal(_under_obstacles(flat, z, off, 50, 0.5), expect)


def test_column_rule_switch_is_validated():
    p = core.OrchardMapParams()
    assert p.column_gap == 0.2
    with pytest.raises(core.InputError, match="column gap"):
        core.OrchardMapParams(column_gap=-1)


def test_obstacle_sides_hand_made():
    """The side rule on a 5 x 3 grid, every case computed by hand."""
    from grove.core import GridSpec
    from grove.core.occupancy.orchard import _obstacle_sides

    grid = GridSpec(0.0, 0.15, 0.05, 5, 3)          # flat index = row * 5 + column
    # cell 6 (row 1, col 1): an obstacle cell, top 1.0; cell 7: half off -> also one, top 0.6
    flat = np.array([6, 6, 5, 5, 5, 0, 7, 7, 2, 9, 5])
    height = np.array([1.0, 0.9, 0.4, 0.1, 0.35, 0.95, 0.5, 0.6, 0.3, 0.3, 0.4], np.float32)
    above = np.array([0.5, 0.4, 0.05, -0.25, 0.15, 0.1, 0.1, 0.3, -0.2, -0.2, 0.05], np.float32)
    off = np.array([1, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0], bool)
    inside = np.ones(flat.size, bool)
    inside[10] = False
    got = _obstacle_sides(flat, inside, height, above, ~off, grid, 0.1, 0.15, 0.3)
    # 2: beside cell 6 (1.0 - 0.4 >= 0.1), 0.4 m up, the cloth 0.35 m above the ground -> side
    # 3: only 0.1 m above the ground; 4: the cloth only 0.2 m above the ground
    # 5: cell 0's top (0.95) is within 0.1 of cell 6's; 6: in an obstacle cell itself
    # 8: cell 2 lies beside cells 6 and 7 -> side; 9: cell 9 has no obstacle cell beside it
    # 10: outside the grid
    assert got.tolist() == [False, False, True, False, False, False, False, False, True, False, False]
    assert not _obstacle_sides(flat, inside, height, above, ~off, grid, 0.75, 0.15, 0.3)[8]   # 0.7 below
    p = core.OrchardMapParams()
    assert (p.side_step, p.side_height, p.side_climb) == (0.1, 0.15, 0.3)
    with pytest.raises(core.InputError, match="side step must be 0 m or more"):
        core.OrchardMapParams(side_step=-0.1)
    with pytest.raises(core.InputError, match="side climb"):
        core.OrchardMapParams(side_climb=float("nan"))


def test_bush_cells_centre_and_touched_rules():
    from grove.core import GridSpec

    scene = synthetic.make_orchard(synthetic.OrchardScene(size_x=12, size_y=12, density=50), seed=1)
    o = scene.truth.origin
    grid = GridSpec(o[0], o[1] + 12, 0.05, 240, 240)
    centre = scene.truth.bush_cells(grid, "centre")
    touched = scene.truth.bush_cells(grid)
    xs, ys = grid.centres()
    X, Y = np.meshgrid(xs, ys)
    np.testing.assert_array_equal(centre, scene.truth.bush_mask(X, Y))
    assert centre.any() and np.all(touched >= centre)
    extra = touched & ~centre
    assert extra.any()
    # every extra cell really holds a bit of a bush: a fine sample inside it hits one
    r, c = np.nonzero(extra)
    k = np.linspace(-0.5, 0.5, 11)[1:-1] * grid.cell
    hit = np.zeros(r.size, bool)
    for dx in k:
        for dy in k:
            hit |= scene.truth.bush_mask(xs[c] + dx, ys[r] + dy)
    assert hit.mean() > 0.95
