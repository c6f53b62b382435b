"""Independent synthetic generator of UAV (photogrammetric) point clouds of
orchards, vineyards and berry fields, with obstacle truth for ground robots.

Written for an independent probe of Grove; it shares no code with Grove.

Scene model
-----------
Local frame: x in [0, width], y in [0, length] (metres); the written LAS adds
the absolute origin ``origin`` (EPSG:32633, UTM 33N).  Rows run at azimuth
``row_azimuth_deg`` from the +y axis, between two headlands of
``headland`` m at y = 0 and y = length.  A track with two wheel ruts runs
across the southern headland.

Plants are unions of ellipsoids (semi-axes a across the row, b along it, c
vertical), truncated by the ground, plus vertical cylinders (trunks, posts,
stakes):

* ``vineyard``: trellis posts every 5-6 m (dia 8-12 cm, 1.8-2.1 m; end posts
  13-15 cm), vine trunks every ~1.1 m (dia 4-7 cm) up to the cordon at
  0.6-0.8 m, a narrow canopy wall above it (width ``canopy_width``,
  top ``plant_height``).  Missing vines leave gaps.  Wires are NOT modelled
  (not in the points, not in the truth).
* ``hedgerow``: continuous hedge (chain of overlapping ellipsoids every
  0.3 m, skirt 0.05-0.3 m above ground, plus a lower, fuller layer), with
  gaps of 1-3 m.
* ``berry``: individual bushes (2-4 ellipsoids each, domes down to the
  ground), spacing 0.8-1.5 m, with missing bushes.
* ``young_trees``: thin trunks (dia 3-8 cm) to a crown base of 0.6-1.2 m,
  crowns of 1-3 ellipsoids, a bamboo stake (dia 2.5 cm) beside ~half of them.

Ground: plane of slope ``slope`` (rise/run, 0-0.15) towards
``slope_azimuth_deg`` plus gentle relief (sum of 3 sines, amplitude
``relief`` m, wavelengths 12-40 m) plus 1 cm micro-relief.  Surface is bare
soil or mown grass (0-6 cm); ``weed_alleys`` (share of alleys, 0-1) hold
weed / tall-grass patches covering ``weed_cover`` (0-1) of those alleys, of
height ``weed_height`` (0.2-0.8 m; local height 0.7-1.0 x that).
``weed_model`` 'rough' spreads weed points over Beta(4, 1.5) x the local
height with 15 % of the ground seen through; 'smooth' puts them on a
matched surface at 0.85-1.0 x the local height with 3 % ground seen.

Sampling (UAV photogrammetry-like), nominal density ``density`` pts/m^2
(400-3000):

* nadir: every exposed upper surface is sampled at ``density`` per m^2 of
  horizontal area (canopy tops, weed tops, ground); 8 % of canopy top points
  penetrate the foliage (depth ~ Exp(0.1 m));
* oblique: surfaces facing sideways get ``side_ratio`` (0.3) x density per
  m^2 of surface, scaled by sqrt(1 - nz^2), fading to 0 for surfaces facing
  more than 30 deg downward; trunks/posts their lateral area at that rate
  (x0.6 under a canopy);
* ground under a canopy footprint is kept with probability ``p_under``
  (by plant type: hedgerow 0.05, berry 0.10, vineyard 0.35, young trees
  0.35); ground under trunks/posts is removed; in weeds 15 % of the ground
  is seen, and side/trunk points lower than the local weed top are removed
  with probability 0.7;
* noise: N(0, ``noise_z``) vertical (0.02-0.03 m), N(0, ``noise_xy``)
  horizontal (0.015 m); 0.01 % outliers with +-0.5 m.

Truth
-----
``truth.npz`` next to the LAS:

* ``cat1`` (uint8, 1 cm raster, row 0 = south edge y=0, col 0 = x=0):
  0 free, 1 canopy footprint (vertical projection of the ellipsoid union at
  its widest, above ground), 2 trunk, 3 post / stake.  **Obstacle** =
  cat1 > 0: a ground robot cannot drive through any plant part, post, trunk
  or stake (crowns at 0.6-1.2 m are assumed lower than the robot).
* 5 cm rasters (row 0 = south, same origin): ``surf5`` (0 bare soil,
  1 mown grass, 2 weeds, 3 track), ``weed_h5`` (local weed height, m),
  ``top5`` (highest plant material above ground, m), ``bot5`` (lowest plant
  material above ground, m; inf where none), ``ground5`` (ground elevation,
  local), ``slope5`` (local ground slope, rise/run).
* Two truths: ``T_strict`` = cat1 > 0 (all weeds/grass driveable, the
  primary truth) and ``T_weed06`` = T_strict plus weed cells whose local
  weed height exceeds 0.6 m (tall weeds as obstacles).  Scoring rasterises
  them to 5 cm with the "any part touched" rule.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, asdict, field

import numpy as np
from scipy import ndimage

CRS_EPSG = 32633


@dataclass
class SceneParams:
    """Parameters of one scene (ranges are the intended ones)."""
    name: str = "scene"
    seed: int = 1
    kind: str = "vineyard"            # vineyard | hedgerow | berry | young_trees
    width: float = 30.0               # m (x)
    length: float = 40.0              # m (y)
    origin: tuple = (500000.0, 5400000.0, 300.0)   # multiples of 0.05 in x, y
    headland: float = 3.0             # m at both ends of the rows
    row_spacing: float = 3.0          # m, 2-5
    row_azimuth_deg: float = 0.0      # deg from +y, 0-30
    plant_height: float = 1.8         # m, 0.6-3 (mean; +-15 % per plant)
    canopy_width: float = 0.6         # m, 0.4-2 (mean; +-15 % per plant)
    gap_rate: float = 0.08            # share of missing plants / hedge gaps, 0-0.2
    slope: float = 0.0                # rise/run, 0-0.15
    slope_azimuth_deg: float = 30.0   # downhill direction, deg from +x
    relief: float = 0.0               # m amplitude of gentle relief, 0-0.5
    surface: str = "grass"            # grass (mown, 0-6 cm) | soil
    weed_alleys: float = 0.0          # share of alleys with weeds, 0-1
    weed_cover: float = 0.6           # cover of weedy alleys, 0-1
    weed_height: float = 0.4          # m, 0.2-0.8
    weed_model: str = "rough"         # rough: points spread Beta(4,1.5) x height, 15 % ground seen;
                                      # smooth: a matched surface at 0.85-1.0 x height, 3 % ground seen
    density: float = 1500.0           # nadir pts/m^2, 400-3000
    side_ratio: float = 0.3           # oblique density on vertical faces / density
    noise_z: float = 0.025            # m, 0.02-0.03
    noise_xy: float = 0.015           # m
    outlier_rate: float = 1e-4


P_UNDER = {"hedgerow": 0.05, "berry": 0.10, "vineyard": 0.35, "young_trees": 0.35}


# ----------------------------------------------------------------- terrain
class Terrain:
    def __init__(self, p: SceneParams, rng):
        self.p = p
        az = math.radians(p.slope_azimuth_deg)
        # elevation decreases towards azimuth (downhill)
        self.gx = -p.slope * math.cos(az)
        self.gy = -p.slope * math.sin(az)
        self.waves = []
        for _ in range(3):
            lam = rng.uniform(12, 40)
            th = rng.uniform(0, math.pi)
            ph = rng.uniform(0, 2 * math.pi)
            amp = p.relief * rng.uniform(0.5, 1.0) / 1.5
            self.waves.append((2 * math.pi / lam * math.cos(th), 2 * math.pi / lam * math.sin(th), ph, amp))
        # micro-relief on a 0.25 m lattice (bilinear)
        self.mstep = 0.25
        nx = int(p.width / self.mstep) + 3
        ny = int(p.length / self.mstep) + 3
        self.micro = ndimage.gaussian_filter(rng.normal(0, 1, (ny, nx)), 1.0)
        self.micro *= 0.01 / max(self.micro.std(), 1e-9)

    def z(self, x, y):
        x = np.asarray(x, float)
        y = np.asarray(y, float)
        z = self.gx * x + self.gy * y
        for kx, ky, ph, amp in self.waves:
            z = z + amp * np.sin(kx * x + ky * y + ph)
        fx = np.clip(x / self.mstep, 0, self.micro.shape[1] - 1.001)
        fy = np.clip(y / self.mstep, 0, self.micro.shape[0] - 1.001)
        z = z + ndimage.map_coordinates(self.micro, [fy, fx], order=1, mode="nearest")
        return z

    def grad(self, x, y):
        gx = np.full_like(np.asarray(x, float), self.gx)
        gy = np.full_like(np.asarray(y, float), self.gy)
        for kx, ky, ph, amp in self.waves:
            c = amp * np.cos(kx * x + ky * y + ph)
            gx = gx + c * kx
            gy = gy + c * ky
        return gx, gy


# ----------------------------------------------------------------- plants
@dataclass
class Blobs:
    """Ellipsoids: centre (x, y, zc above local ground), semi-axes a (across), b (along), c."""
    x: list = field(default_factory=list)
    y: list = field(default_factory=list)
    zc: list = field(default_factory=list)
    a: list = field(default_factory=list)
    b: list = field(default_factory=list)
    c: list = field(default_factory=list)

    def add(self, x, y, zc, a, b, c):
        self.x.append(x); self.y.append(y); self.zc.append(zc)
        self.a.append(a); self.b.append(b); self.c.append(c)

    def arrays(self):
        return {k: np.asarray(getattr(self, k), float) for k in ("x", "y", "zc", "a", "b", "c")}


@dataclass
class Cyls:
    """Vertical cylinders: centre (x, y), radius r, height h above ground, kind 2 trunk / 3 post."""
    x: list = field(default_factory=list)
    y: list = field(default_factory=list)
    r: list = field(default_factory=list)
    h: list = field(default_factory=list)
    kind: list = field(default_factory=list)

    def add(self, x, y, r, h, kind):
        self.x.append(x); self.y.append(y); self.r.append(r); self.h.append(h); self.kind.append(kind)


def _rows(p: SceneParams):
    """Row lines: list of (x_at_mid, direction unit vector) and the along-row parameter range."""
    th = math.radians(p.row_azimuth_deg)
    d = np.array([math.sin(th), math.cos(th)])
    n = np.array([math.cos(th), -math.sin(th)])   # across-row unit vector
    # row centres along the across direction through the scene centre
    cx, cy = p.width / 2, p.length / 2
    half = 0.5 * (abs(p.width * n[0]) + abs(p.length * n[1]))
    offs = np.arange(-half + 0.7, half - 0.69, p.row_spacing)
    offs = offs - (offs.mean() if len(offs) else 0)
    rows = []
    for o in offs:
        rows.append((np.array([cx, cy]) + o * n, d, n))
    return rows


def _row_points(p, start, d, step, rng, jitter=0.0):
    """Positions along a row, inside the planted area (headlands and 0.4 m side margins excluded)."""
    tmax = math.hypot(p.width, p.length)
    t = np.arange(-tmax / 2, tmax / 2, step)
    t = t + rng.uniform(0, step)
    if jitter:
        t = t + rng.normal(0, jitter, t.shape)
    xy = start[None, :] + t[:, None] * d[None, :]
    ok = ((xy[:, 0] > 0.4) & (xy[:, 0] < p.width - 0.4)
          & (xy[:, 1] > p.headland + 0.5) & (xy[:, 1] < p.length - p.headland - 0.5))
    return xy[ok], t[ok]


def make_plants(p: SceneParams, rng):
    blobs, cyls = Blobs(), Cyls()
    H, W = p.plant_height, p.canopy_width
    for start, d, n in _rows(p):
        if p.kind == "vineyard":
            posts, tp = _row_points(p, start, d, rng.uniform(5.0, 6.0), rng)
            if len(posts) == 0:
                continue
            # end posts: extremities of the row's planted part
            for i, (px, py) in enumerate(posts):
                end = i in (0, len(posts) - 1)
                r = rng.uniform(0.065, 0.075) if end else rng.uniform(0.04, 0.06)
                cyls.add(px, py, r, rng.uniform(1.8, 2.1) if not end else 2.1, 3)
            vines, tv = _row_points(p, start, d, 1.1, rng, jitter=0.05)
            keep = (tv > tp.min() + 0.4) & (tv < tp.max() - 0.4)
            vines, tv = vines[keep], tv[keep]
            alive = rng.random(len(vines)) > p.gap_rate
            cordon = rng.uniform(0.6, 0.8)
            for (vx, vy), ok in zip(vines, alive):
                if not ok:
                    continue
                hh = H * rng.uniform(0.9, 1.1)
                ww = W * rng.uniform(0.85, 1.15)
                cyls.add(vx, vy, rng.uniform(0.02, 0.035), cordon + 0.1, 2)
                # canopy wall above the cordon: chain of ellipsoids along the row
                bot = cordon + rng.uniform(-0.05, 0.1)
                c = max((hh - bot) / 2, 0.15)
                for s in np.arange(-0.55, 0.56, 0.28):
                    ox = vx + s * d[0] + rng.normal(0, 0.03) * n[0]
                    oy = vy + s * d[1] + rng.normal(0, 0.03) * n[1]
                    blobs.add(ox, oy, bot + c + rng.normal(0, 0.04), ww / 2 * rng.uniform(0.8, 1.0),
                              rng.uniform(0.3, 0.4), c * rng.uniform(0.85, 1.0))
        elif p.kind == "hedgerow":
            pts, t = _row_points(p, start, d, 0.3, rng)
            if len(pts) == 0:
                continue
            # gaps: random 1-3 m stretches
            ngap = rng.poisson(p.gap_rate * (t.max() - t.min()) / 2.0)
            gaps = [(g, g + rng.uniform(1.0, 3.0)) for g in rng.uniform(t.min(), t.max(), ngap)]
            # smooth along-row variation of height and width
            m = len(t)
            hv = ndimage.gaussian_filter1d(rng.normal(0, 1, m), 4)
            wv = ndimage.gaussian_filter1d(rng.normal(0, 1, m), 4)
            hv = 1 + 0.12 * hv / max(hv.std(), 1e-9)
            wv = 1 + 0.12 * wv / max(wv.std(), 1e-9)
            hv, wv = np.clip(hv, 0.75, 1.25), np.clip(wv, 0.75, 1.25)
            for (bx, by), tt, fh, fw in zip(pts, t, hv, wv):
                if any(g0 <= tt <= g1 for g0, g1 in gaps):
                    continue
                hh, ww = H * fh, W * fw
                skirt = rng.uniform(0.05, 0.3)
                # lower, fuller layer so that the hedge is not undercut too much
                cl = 0.3 * (hh - skirt)
                blobs.add(bx, by, skirt + cl, ww / 2 * rng.uniform(0.75, 0.85), rng.uniform(0.3, 0.45), cl)
                for _ in range(2):
                    off = rng.normal(0, 0.06 * ww)
                    c = (hh - skirt) / 2
                    blobs.add(bx + off * n[0], by + off * n[1], skirt + c + rng.normal(0, 0.03),
                              ww / 2 * rng.uniform(0.8, 0.95), rng.uniform(0.3, 0.45), c * rng.uniform(0.9, 1.0))
        elif p.kind == "berry":
            pts, t = _row_points(p, start, d, rng.uniform(0.9, 1.3), rng, jitter=0.12)
            for bx, by in pts:
                if rng.random() < p.gap_rate:
                    continue
                hh, ww = H * rng.uniform(0.8, 1.2), W * rng.uniform(0.8, 1.2)
                for _ in range(rng.integers(2, 5)):
                    ox, oy = rng.normal(0, 0.12 * ww, 2)
                    a = ww / 2 * rng.uniform(0.6, 0.85)
                    c = hh * rng.uniform(0.5, 0.6)
                    zc = hh - c
                    blobs.add(bx + ox, by + oy, zc, a, a * rng.uniform(0.8, 1.2), c)
        elif p.kind == "young_trees":
            pts, t = _row_points(p, start, d, rng.uniform(1.6, 2.4), rng, jitter=0.08)
            for bx, by in pts:
                if rng.random() < p.gap_rate:
                    continue
                hh = H * rng.uniform(0.8, 1.2)
                ww = W * rng.uniform(0.8, 1.2)
                base = min(rng.uniform(0.6, 1.2), 0.6 * hh)
                cyls.add(bx, by, rng.uniform(0.015, 0.04), base + 0.15, 2)
                if rng.random() < 0.5:
                    cyls.add(bx + 0.06 * n[0], by + 0.06 * n[1], 0.0125, min(hh * 0.8, 1.8), 3)
                c = (hh - base) / 2
                for _ in range(rng.integers(1, 4)):
                    ox, oy = rng.normal(0, 0.08 * ww, 2)
                    a = ww / 2 * rng.uniform(0.75, 1.0)
                    blobs.add(bx + ox, by + oy, base + c + rng.normal(0, 0.05 * c), a, a * rng.uniform(0.85, 1.15),
                              c * rng.uniform(0.8, 1.0))
        else:
            raise ValueError(p.kind)
    return blobs, cyls


# ----------------------------------------------------------------- helpers
def _local(blob, x, y, th):
    """Coordinates of (x, y) in a blob's frame (u across, v along the rows)."""
    dx, dy = x - blob[0], y - blob[1]
    c, s = math.cos(th), math.sin(th)
    u = dx * c - dy * s     # across (n = (cos, -sin))
    v = dx * s + dy * c     # along  (d = (sin, cos))
    return u, v


def _footprint_axes(zc, c):
    """Horizontal semi-axis factor of the above-ground part of an ellipsoid centred zc above ground."""
    if zc >= 0:
        return 1.0
    return math.sqrt(max(1 - (zc / c) ** 2, 0.0))


# ----------------------------------------------------------------- generator
def generate(p: SceneParams, outdir: str):
    import os
    os.makedirs(outdir, exist_ok=True)
    rng = np.random.default_rng(p.seed)
    ter = Terrain(p, rng)
    blobs, cyls = make_plants(p, rng)
    B = blobs.arrays()
    th = math.radians(p.row_azimuth_deg)
    cth, sth = math.cos(th), math.sin(th)
    D = p.density
    W, L = p.width, p.length
    R1 = 0.01
    nx1, ny1 = int(round(W / R1)), int(round(L / R1))
    cat1 = np.zeros((ny1, nx1), np.uint8)
    R5 = 0.05
    nx5, ny5 = int(round(W / R5)), int(round(L / R5))
    top5 = np.zeros((ny5, nx5), np.float32)
    bot5 = np.full((ny5, nx5), np.inf, np.float32)

    # ---- surfaces and weeds on the 5 cm grid
    xc5 = (np.arange(nx5) + 0.5) * R5
    yc5 = (np.arange(ny5) + 0.5) * R5
    X5, Y5 = np.meshgrid(xc5, yc5)
    ground5 = ter.z(X5, Y5).astype(np.float32)
    gx5, gy5 = ter.grad(X5, Y5)
    slope5 = np.hypot(gx5, gy5).astype(np.float32)
    surf5 = np.full((ny5, nx5), 1 if p.surface == "grass" else 0, np.uint8)
    # track across the southern headland (y 0.6-3.0 m) with two ruts
    track = (Y5 > 0.4) & (Y5 < min(p.headland, 3.0) - 0.2)
    surf5[track] = 3
    weed_h5 = np.zeros((ny5, nx5), np.float32)
    rows = _rows(p)
    if p.weed_alleys > 0 and len(rows) > 1:
        nvec = rows[0][2]
        across = X5 * nvec[0] + Y5 * nvec[1]
        offs = sorted(float(r[0] @ nvec) for r in rows)
        nal = len(offs) - 1
        k = max(1, int(round(p.weed_alleys * nal)))
        chosen = rng.choice(nal, size=k, replace=False)
        field_ = ndimage.gaussian_filter(rng.normal(0, 1, (ny5, nx5)), 20)   # sigma 1 m
        field_ = (field_ - field_.mean()) / field_.std()
        hvar = ndimage.gaussian_filter(rng.normal(0, 1, (ny5, nx5)), 6)
        hvar = (hvar - hvar.min()) / (np.ptp(hvar) + 1e-9)
        inplant = (Y5 > p.headland) & (Y5 < L - p.headland)
        for ai in chosen:
            inal = (across > offs[ai] + 0.15) & (across < offs[ai + 1] - 0.15) & inplant
            if not inal.any():
                continue
            thr = np.quantile(field_[inal], 1 - p.weed_cover)
            w = inal & (field_ >= thr)
            surf5[w] = 2
            weed_h5[w] = p.weed_height * (0.7 + 0.3 * hvar[w])

    # ---- truth rasters: canopy footprints (1 cm) and heights (5 cm)
    for i in range(len(B["x"])):
        bx, by, zc, a, b, c = (B[k][i] for k in ("x", "y", "zc", "a", "b", "c"))
        f = _footprint_axes(zc, c)
        rr = max(a, b) * f + 0.02
        i0, i1 = max(int((bx - rr) / R1), 0), min(int((bx + rr) / R1) + 1, nx1)
        j0, j1 = max(int((by - rr) / R1), 0), min(int((by + rr) / R1) + 1, ny1)
        if i0 >= i1 or j0 >= j1:
            continue
        xs = (np.arange(i0, i1) + 0.5) * R1
        ys = (np.arange(j0, j1) + 0.5) * R1
        XX, YY = np.meshgrid(xs, ys)
        u, v = _local((bx, by), XX, YY, th)
        q = (u / a) ** 2 + (v / b) ** 2
        inside = q <= f * f
        sub = cat1[j0:j1, i0:i1]
        sub[inside & (sub == 0)] = 1
        # heights on the 5 cm grid (sample at 5 cm centres)
        k0, k1 = max(int((bx - rr) / R5), 0), min(int((bx + rr) / R5) + 1, nx5)
        l0, l1 = max(int((by - rr) / R5), 0), min(int((by + rr) / R5) + 1, ny5)
        xs5 = (np.arange(k0, k1) + 0.5) * R5
        ys5 = (np.arange(l0, l1) + 0.5) * R5
        XX5, YY5 = np.meshgrid(xs5, ys5)
        u5, v5 = _local((bx, by), XX5, YY5, th)
        q5 = 1 - (u5 / a) ** 2 - (v5 / b) ** 2
        ok = q5 > 0
        s = c * np.sqrt(np.clip(q5, 0, 1))
        tz = np.where(ok, zc + s, 0)
        bz = np.where(ok, np.maximum(zc - s, 0), np.inf)
        top5[l0:l1, k0:k1] = np.maximum(top5[l0:l1, k0:k1], tz)
        bot5[l0:l1, k0:k1] = np.minimum(bot5[l0:l1, k0:k1], bz)
    for x, y, r, h, kd in zip(cyls.x, cyls.y, cyls.r, cyls.h, cyls.kind):
        i0, i1 = max(int((x - r) / R1) - 1, 0), min(int((x + r) / R1) + 2, nx1)
        j0, j1 = max(int((y - r) / R1) - 1, 0), min(int((y + r) / R1) + 2, ny1)
        xs = (np.arange(i0, i1) + 0.5) * R1
        ys = (np.arange(j0, j1) + 0.5) * R1
        XX, YY = np.meshgrid(xs, ys)
        inside = (XX - x) ** 2 + (YY - y) ** 2 <= r * r
        sub = cat1[j0:j1, i0:i1]
        sub[inside] = kd
        k, l = int(x / R5), int(y / R5)
        if 0 <= k < nx5 and 0 <= l < ny5:
            top5[l, k] = max(top5[l, k], h)
            bot5[l, k] = 0.0

    def cat_at(x, y):
        i = np.clip((x / R1).astype(np.int64), 0, nx1 - 1)
        j = np.clip((y / R1).astype(np.int64), 0, ny1 - 1)
        return cat1[j, i]

    def at5(arr, x, y):
        i = np.clip((x / R5).astype(np.int64), 0, nx5 - 1)
        j = np.clip((y / R5).astype(np.int64), 0, ny5 - 1)
        return arr[j, i]

    parts = []     # (x, y, z, label) label: 0 ground, 1 grass/weed, 2 canopy, 3 trunk/post

    wsmooth = ndimage.gaussian_filter(rng.random((ny5, nx5)), 2)
    wsmooth = (wsmooth - wsmooth.min()) / (np.ptp(wsmooth) + 1e-9)
    # ---- ground layer (nadir)
    n = rng.poisson(D * W * L)
    x = rng.uniform(0, W, n)
    y = rng.uniform(0, L, n)
    g = ter.z(x, y)
    cat = cat_at(x, y)
    keep = np.where(cat == 1, rng.random(n) < P_UNDER[p.kind], cat == 0)
    s5 = at5(surf5, x, y)
    wh = at5(weed_h5, x, y)
    z = g.copy()
    lab = np.zeros(n, np.uint8)
    grass = s5 == 1
    z[grass] += rng.uniform(0, 0.06, grass.sum())
    lab[grass] = 1
    # ruts in the track: two 0.4 m wide, 8 cm deep wheel tracks along x
    trk = s5 == 3
    yt = y[trk]
    ymid = 0.5 * (0.4 + min(p.headland, 3.0) - 0.2)
    rut = (np.abs(yt - (ymid - 0.75)) < 0.2) | (np.abs(yt - (ymid + 0.75)) < 0.2)
    z[np.flatnonzero(trk)[rut]] -= 0.08
    weed = s5 == 2
    seen_ground = rng.random(n) < (0.15 if p.weed_model == "rough" else 0.03)
    wtop = weed & ~seen_ground
    if p.weed_model == "rough":
        q = rng.beta(4.0, 1.5, wtop.sum())
    else:
        q = 0.85 + 0.15 * at5(wsmooth, x[wtop], y[wtop])
    z[wtop] += wh[wtop] * q
    lab[weed] = 1
    parts.append((x[keep], y[keep], z[keep], lab[keep]))

    # ---- canopy: nadir tops + oblique sides
    cx, cy, czc, ca, cb, cc = B["x"], B["y"], B["zc"], B["a"], B["b"], B["c"]
    if len(cx):
        from scipy.spatial import cKDTree
        tree = cKDTree(np.c_[cx, cy])
        rmax = float(np.max(np.maximum(ca, cb)))
    for i in range(len(cx)):
        a, b, c, zc = ca[i], cb[i], cc[i], czc[i]
        # nadir top: uniform over the ellipse footprint
        m = rng.poisson(D * math.pi * a * b)
        r = np.sqrt(rng.random(m))
        phi = rng.uniform(0, 2 * math.pi, m)
        u, v = a * r * np.cos(phi), b * r * np.sin(phi)
        w = c * np.sqrt(np.clip(1 - r * r, 0, 1))
        zt = zc + w
        pen = rng.random(m) < 0.08
        zt[pen] -= rng.exponential(0.1, pen.sum())
        pen_ok = zt >= zc - w
        u, v, zt = u[pen_ok], v[pen_ok], zt[pen_ok]
        # oblique sides: area-uniform points on the ellipsoid, thinned by facing
        pmax = max(b * c, a * c, a * b)
        ms = rng.poisson(p.side_ratio * D * 4 * math.pi * pmax)
        sv = rng.normal(0, 1, (ms, 3))
        sv /= np.linalg.norm(sv, axis=1, keepdims=True)
        dA = np.sqrt((sv[:, 0] * b * c) ** 2 + (sv[:, 1] * a * c) ** 2 + (sv[:, 2] * a * b) ** 2)
        nrm = np.c_[sv[:, 0] / a, sv[:, 1] / b, sv[:, 2] / c]
        nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
        nz = nrm[:, 2]
        face = np.sqrt(np.clip(1 - nz * nz, 0, 1)) * np.clip(1 + nz / 0.5, 0, 1)
        acc = rng.random(ms) < (dA / pmax) * face
        us, vs, zs = a * sv[acc, 0], b * sv[acc, 1], zc + c * sv[acc, 2]
        uu = np.r_[u, us]
        vv = np.r_[v, vs]
        zz = np.r_[zt, zs]
        side = np.r_[np.zeros(len(u), bool), np.ones(len(us), bool)]
        # back to scene frame
        px = cx[i] + uu * cth + vv * sth
        py = cy[i] - uu * sth + vv * cth
        ok = (px >= 0) & (px < W) & (py >= 0) & (py < L) & (zz >= 0)
        # occlusion: not inside any other ellipsoid
        for j in tree.query_ball_point([cx[i], cy[i]], max(a, b) + rmax + 0.05):
            if j == i or not ok.any():
                continue
            du, dv = _local((cx[j], cy[j]), px, py, th)
            qq = (du / ca[j]) ** 2 + (dv / cb[j]) ** 2 + ((zz - czc[j]) / cc[j]) ** 2
            ok &= qq > 0.98
        px, py, zz, side = px[ok], py[ok], zz[ok], side[ok]
        gz = ter.z(px, py)
        # sides hidden in weeds
        hid = side & (zz < at5(weed_h5, px, py)) & (rng.random(len(px)) < 0.7)
        keep = ~hid
        parts.append((px[keep], py[keep], gz[keep] + zz[keep], np.full(keep.sum(), 2, np.uint8)))

    # ---- trunks, posts, stakes
    for x0, y0, r, h, kd in zip(cyls.x, cyls.y, cyls.r, cyls.h, cyls.kind):
        m = rng.poisson(p.side_ratio * D * 2 * math.pi * r * h)
        phi = rng.uniform(0, 2 * math.pi, m)
        zz = rng.uniform(0, h, m)
        px, py = x0 + r * np.cos(phi), y0 + r * np.sin(phi)
        mt = rng.poisson(D * math.pi * r * r)
        rt = r * np.sqrt(rng.random(mt))
        pt = rng.uniform(0, 2 * math.pi, mt)
        px = np.r_[px, x0 + rt * np.cos(pt)]
        py = np.r_[py, y0 + rt * np.sin(pt)]
        zz = np.r_[zz, np.full(mt, h)]
        ok = (px >= 0) & (px < W) & (py >= 0) & (py < L)
        # hidden inside a canopy ellipsoid, or thinned below a canopy
        if len(cx):
            under = np.zeros(len(px), bool)
            for j in tree.query_ball_point([x0, y0], rmax + r + 0.05):
                du, dv = _local((cx[j], cy[j]), px, py, th)
                qq = (du / ca[j]) ** 2 + (dv / cb[j]) ** 2 + ((zz - czc[j]) / cc[j]) ** 2
                ok &= qq > 0.98
                under |= (du / ca[j]) ** 2 + (dv / cb[j]) ** 2 < 1
            ok &= ~(under & (rng.random(len(px)) < 0.4))
        hid = (zz < at5(weed_h5, px, py)) & (rng.random(len(px)) < 0.7)
        ok &= ~hid
        gz = ter.z(px[ok], py[ok])
        parts.append((px[ok], py[ok], gz + zz[ok], np.full(ok.sum(), 3, np.uint8)))

    X = np.concatenate([q[0] for q in parts])
    Y = np.concatenate([q[1] for q in parts])
    Z = np.concatenate([q[2] for q in parts])
    LAB = np.concatenate([q[3] for q in parts])
    N = len(X)
    X = X + rng.normal(0, p.noise_xy, N)
    Y = Y + rng.normal(0, p.noise_xy, N)
    Z = Z + rng.normal(0, p.noise_z, N)
    out = rng.random(N) < p.outlier_rate
    Z[out] += rng.uniform(-0.5, 0.5, out.sum())
    X = np.clip(X, 0, W - 1e-3)
    Y = np.clip(Y, 0, L - 1e-3)
    perm = rng.permutation(N)
    X, Y, Z, LAB = X[perm], Y[perm], Z[perm], LAB[perm]

    _write_las(os.path.join(outdir, "scene.las"), X + p.origin[0], Y + p.origin[1], Z + p.origin[2], LAB)
    np.savez_compressed(os.path.join(outdir, "truth.npz"), cat1=cat1, surf5=surf5, weed_h5=weed_h5,
                        top5=top5, bot5=bot5, ground5=ground5, slope5=slope5,
                        origin=np.asarray(p.origin), res1=R1, res5=R5)
    meta = asdict(p)
    meta.update(points=int(N), blobs=int(len(cx)), cylinders=int(len(cyls.x)),
                points_per_m2=float(N / (W * L)),
                obstacle_share=float((cat1 > 0).mean()),
                label_counts={int(k): int(v) for k, v in zip(*np.unique(LAB, return_counts=True))})
    with open(os.path.join(outdir, "meta.json"), "w") as f:
        json.dump(meta, f, indent=1)
    return meta


def _write_las(path, x, y, z, lab):
    import laspy
    from osgeo import osr
    srs = osr.SpatialReference()
    srs.ImportFromEPSG(CRS_EPSG)
    wkt = srs.ExportToWkt()
    hdr = laspy.LasHeader(point_format=6, version="1.4")
    hdr.offsets = [np.floor(x.min()), np.floor(y.min()), np.floor(z.min())]
    hdr.scales = [0.001, 0.001, 0.001]
    hdr.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(wkt))
    hdr.global_encoding.wkt = True
    las = laspy.LasData(hdr)
    las.x, las.y, las.z = x, y, z
    las.classification = np.ones(len(x), np.uint8)        # unclassified: no truth leaks into the file
    las.user_data = np.zeros(len(x), np.uint8)
    las.write(path)
    # truth point labels kept separately (not in the LAS)
    np.save(path[:-4] + "_labels.npy", lab)
