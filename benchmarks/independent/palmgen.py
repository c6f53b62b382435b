"""Independent synthetic generator of UAV point clouds of oil-palm plantations.

Written for an independent check of Grove's palm inventory; it shares no code
or geometry with Grove's own scene generator.

Usage
-----
    from palmgen import SceneParams, generate, write_las
    p = SceneParams(seed=1, density=60)
    xyz, cls, truth = generate(p)          # local coords, origin at (0, 0)
    write_las("scene.las", xyz, cls, p)    # LAS 1.4, EPSG:32648, offset by p.origin

Model of the scene (all lengths in metres)
------------------------------------------
* Terrain: z = base + slope plane + sum of 3 random sinusoid bumps.
* Planting grid: triangular (rows offset by half a spacing, row distance
  s*sqrt(3)/2) or square, spacing s, random azimuth and offset, positions
  jittered; a fraction of palms missing.
* Palm: vertical trunk (cylinder) to the stem top at height hs; crown of
  n fronds in phyllotaxis (golden angle).  Each frond is a rachis arc that
  starts at the stem top with elevation theta0 (young fronds steep, old fronds
  low) and bends downward at constant curvature (drooping tip); leaflets span a
  width w(t) = W sin(pi t)^0.6 across the rachis and hang down at the sides.
  Frond lengths are scaled so that the 90th percentile of the horizontal reach
  equals the crown radius.  Optional spear: a narrow vertical cone of unopened
  fronds at the centre.
* Heights: smooth field (linear trend + low-frequency wave) plus tree noise.
* Ground cover: grass (patchy, 0-grass_h m) and a few shrubs (half ellipsoids).
* Sensor: surfaces are sampled densely (candidate points), then a z-buffer
  on 0.2 m cells keeps points within 0.25 m of the top surface; points below
  survive with probability `penetration` (lidar ~0.2, photogrammetry ~0.03),
  leaflet porosity removes a share of frond points; the result is thinned to
  `density` points/m^2 over the scene, Gaussian noise is added, and a small
  fraction of outliers near the surface.

Truth (per palm whose stem lies inside the scene):
  x, y (stem top, absolute), h_top (highest point of the palm's own geometry
  above the terrain at the stem), h_stem (stem top above terrain),
  crown_r, has_spear, plus id, and h_chm: the highest point of the palm's crown
  above the terrain directly below that point (what a CHM measures; on a slope
  it exceeds h_top where downhill fronds hang over lower ground).
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

GOLDEN = np.pi * (3 - np.sqrt(5))


@dataclass
class SceneParams:
    seed: int = 0                 # RNG seed (everything derives from it)
    size: float = 70.0            # scene side (m), square scene [0,size]^2
    origin: tuple = (600000.0, 150000.0, 20.0)   # added on write (EPSG:32648)
    # planting grid
    grid: str = "triangular"      # "triangular" | "square"
    spacing: float = 9.0          # 7.5 - 10 m
    azimuth: float | None = None  # deg; None = random in [0, 180)
    jitter: float = 0.3           # sd of position jitter (m), 0 - 0.6
    missing: float = 0.04         # fraction of missing palms, 0 - 0.1
    # crowns
    crown_d: tuple = (7.0, 9.0)   # crown diameter range (m), within 6 - 12
    n_fronds: tuple = (20, 36)    # fronds per palm, within 15 - 40
    frond_width: tuple = (0.9, 1.5)  # leaf width W (m)
    bend_deg: tuple = (70, 110)   # total downward bend of a rachis (deg)
    spear_prob: float = 0.0       # probability that a palm shows a spear, 0 - 1
    spear_len: tuple = (1.2, 2.5)  # spear height above stem top (m)
    porosity: float = 0.25        # share of frond candidate points removed, 0 - 0.6
    # heights (stem top above ground)
    h_mean: float = 10.0          # 5 - 20 minus crown rise
    h_trend: float = 2.0          # half range of the linear trend across the scene (m)
    h_wave: float = 0.8           # amplitude of a low-frequency wave (m)
    h_noise: float = 0.6          # sd of tree-to-tree noise (m)
    # terrain
    slope_deg: float = 0.0        # 0 - 20 deg, direction random
    relief: float = 0.5           # amplitude of sinusoid relief (m), 0 - 3
    # ground cover
    grass_cover: float = 0.6      # share of the ground with grass, 0 - 1
    grass_h: float = 0.35         # max grass height (m), 0 - 0.6
    n_shrubs: int = 10            # shrubs 0.5 - 2 m tall
    # sensor
    density: float = 60.0         # final points per m^2, 30 - 300
    cand_density: float = 260.0   # candidate points per m^2 of surface
    penetration: float = 0.15     # survival of points below the top surface
    noise: float = 0.05           # sd of xyz noise (m)
    outliers: float = 2e-4        # fraction of outliers (within +-1.5 m of the surface)
    # mixed-age extension (val_scenes.py only; None = the first probe's generator, identical output)
    # dict: young_dir_deg (direction of the normal of the block boundary, deg), young_offset (m,
    # boundary passes through centre + offset*normal; palms with (p - c).n > offset are young),
    # young_h_mean, young_h_trend, young_h_wave, young_h_noise, young_h_clip (lo, hi),
    # young_crown_d (lo, hi), adult_h_clip (lo, hi).  The adult block uses the main h_* and crown_d.
    mix: dict | None = None

    def describe(self) -> dict:
        return dataclasses.asdict(self)


# ---------------------------------------------------------------- terrain
class Terrain:
    def __init__(self, p: SceneParams, rng):
        a = np.deg2rad(rng.uniform(0, 360))
        g = np.tan(np.deg2rad(p.slope_deg))
        self.gx, self.gy = g * np.cos(a), g * np.sin(a)
        self.bumps = []
        for _ in range(3):
            k = 2 * np.pi / rng.uniform(25, 70)
            d = rng.uniform(0, 2 * np.pi)
            self.bumps.append((p.relief / 3 * rng.uniform(0.6, 1.4), k * np.cos(d),
                               k * np.sin(d), rng.uniform(0, 2 * np.pi)))
        self.c = p.size / 2

    def z(self, x, y):
        z = self.gx * (x - self.c) + self.gy * (y - self.c)
        for amp, kx, ky, ph in self.bumps:
            z = z + amp * np.sin(kx * x + ky * y + ph)
        return z


# ---------------------------------------------------------------- grid
def planting_grid(p: SceneParams, rng):
    az = np.deg2rad(rng.uniform(0, 180) if p.azimuth is None else p.azimuth)
    s = p.spacing
    L = p.size * 1.6
    n = int(L / s) + 2
    pts = []
    if p.grid == "triangular":
        dy = s * np.sqrt(3) / 2
        for j in range(-n, n + 1):
            for i in range(-n, n + 1):
                pts.append((i * s + (j % 2) * s / 2, j * dy))
    else:
        for j in range(-n, n + 1):
            for i in range(-n, n + 1):
                pts.append((i * s, j * s))
    pts = np.array(pts, float) + rng.uniform(0, s, 2)
    c, sn = np.cos(az), np.sin(az)
    R = np.array([[c, -sn], [sn, c]])
    pts = pts @ R.T + p.size / 2
    m = 8.0  # margin: palms just outside the scene still shade into it
    keep = (pts[:, 0] > -m) & (pts[:, 0] < p.size + m) & (pts[:, 1] > -m) & (pts[:, 1] < p.size + m)
    pts = pts[keep]
    pts = pts + rng.normal(0, p.jitter, pts.shape)
    pts = pts[rng.random(len(pts)) >= p.missing]
    return pts


# ---------------------------------------------------------------- palm parts
def _frond_points(rng, base, phi, theta0, bend, L, W, dens, porosity):
    """Points of one frond: rachis arc from base, azimuth phi, start elevation theta0."""
    ns = 64
    s = np.linspace(0, L, ns)
    kappa = bend / L
    ang = theta0 - kappa * s
    ds = L / (ns - 1)
    horiz = np.concatenate([[0], np.cumsum(np.cos(ang[:-1]) * ds)])
    vert = np.concatenate([[0], np.cumsum(np.sin(ang[:-1]) * ds)])
    area = L * W * 0.6
    n = rng.poisson(dens * area * (1 - porosity))
    if n == 0:
        return np.empty((0, 3))
    # t proportional to width profile (rejection)
    t = rng.random(n * 3)
    wprof = np.sin(np.pi * t) ** 0.6
    t = t[rng.random(n * 3) < wprof][:n]
    w = W * np.sin(np.pi * t) ** 0.6
    v = rng.uniform(-0.5, 0.5, len(t)) * w
    si = t * (ns - 1)
    h = np.interp(si, np.arange(ns), horiz)
    z = np.interp(si, np.arange(ns), vert)
    # leaflets hang down at the sides (about 30 deg), more towards the tip
    z = z - np.abs(v) * (0.45 + 0.4 * t)
    c, sn = np.cos(phi), np.sin(phi)
    x = base[0] + h * c - v * sn
    y = base[1] + h * sn + v * c
    return np.column_stack([x, y, base[2] + z])


def _reach(theta0, bend, L):
    ns = 64
    s = np.linspace(0, L, ns)
    ang = theta0 - bend / L * s
    ds = L / (ns - 1)
    return np.sum(np.cos(ang[:-1]) * ds)


def palm_points(rng, p: SceneParams, x, y, zg, hs, R, spear: bool):
    n = int(rng.integers(p.n_fronds[0], p.n_fronds[1] + 1))
    base = np.array([x, y, zg + hs])
    rank = np.arange(n) / max(n - 1, 1)          # 0 youngest (top) .. 1 oldest
    theta0 = np.deg2rad(78 - 95 * rank + rng.normal(0, 6, n))
    bend = np.deg2rad(rng.uniform(*p.bend_deg, n)) * (0.6 + 0.6 * rank)
    Lrel = rng.uniform(0.85, 1.1, n) * (0.75 + 0.35 * np.sin(np.pi * np.clip(rank * 1.2, 0, 1)))
    reach = np.array([_reach(a, b, l) for a, b, l in zip(theta0, bend, Lrel)])
    scale = R / np.quantile(reach, 0.9)
    Ls = Lrel * scale
    phi0 = rng.uniform(0, 2 * np.pi)
    W = rng.uniform(*p.frond_width)
    pts = []
    for i in range(n):
        phi = phi0 + i * GOLDEN + rng.normal(0, 0.08)
        pts.append(_frond_points(rng, base, phi, theta0[i], bend[i], Ls[i],
                                 W * rng.uniform(0.85, 1.15), p.cand_density, p.porosity))
    if spear:
        hsp = rng.uniform(*p.spear_len)
        m = rng.poisson(p.cand_density * 2 * np.pi * 0.2 * hsp * 0.5 + 30)
        u = rng.random(m)
        r = 0.22 * (1 - u) + 0.03
        a = rng.uniform(0, 2 * np.pi, m)
        pts.append(np.column_stack([x + r * np.cos(a), y + r * np.sin(a), base[2] + u * hsp]))
    # frond-base stubs around the stem top (petiole bases)
    m = rng.poisson(p.cand_density * 1.2)
    r = rng.uniform(0, 0.7, m)
    a = rng.uniform(0, 2 * np.pi, m)
    pts.append(np.column_stack([x + r * np.cos(a), y + r * np.sin(a), base[2] - 0.4 + rng.random(m) * 0.6]))
    crown = np.vstack(pts)
    # trunk
    tr = rng.uniform(0.3, 0.45)
    m = rng.poisson(p.cand_density * 2 * np.pi * tr * hs * 0.5)
    a = rng.uniform(0, 2 * np.pi, m)
    zz = rng.uniform(0, hs, m)
    trunk = np.column_stack([x + tr * np.cos(a), y + tr * np.sin(a), zg + zz])
    return crown, trunk


# ---------------------------------------------------------------- scene
def is_young(p: SceneParams, xy):
    """Mixed-age scenes: True where a stem position (local coords) lies in the young block."""
    xy = np.atleast_2d(np.asarray(xy, float))
    a = np.deg2rad(p.mix["young_dir_deg"])
    d = (xy[:, 0] - p.size / 2) * np.cos(a) + (xy[:, 1] - p.size / 2) * np.sin(a)
    return d > p.mix["young_offset"]


def generate(p: SceneParams):
    """Return (xyz local, classification uint8, truth structured dict of arrays)."""
    rng = np.random.default_rng(p.seed)
    S = p.size
    ter = Terrain(p, rng)
    pos = planting_grid(p, rng)
    # heights: smooth field + noise
    ta = rng.uniform(0, 2 * np.pi)
    wk = 2 * np.pi / rng.uniform(60, 120)
    wa = rng.uniform(0, 2 * np.pi)
    u = ((pos[:, 0] - S / 2) * np.cos(ta) + (pos[:, 1] - S / 2) * np.sin(ta)) / (S / 2)
    hs = (p.h_mean + p.h_trend * u
          + p.h_wave * np.sin(wk * (pos[:, 0] * np.cos(wa) + pos[:, 1] * np.sin(wa)))
          + rng.normal(0, p.h_noise, len(pos)))
    hs = np.clip(hs, 2.5, 19.0)
    R = rng.uniform(*p.crown_d, len(pos)) / 2
    if p.mix is not None:
        young = is_young(p, pos)
        mx = p.mix
        hy = (mx["young_h_mean"] + mx["young_h_trend"] * u
              + mx["young_h_wave"] * np.sin(wk * (pos[:, 0] * np.cos(wa) + pos[:, 1] * np.sin(wa)))
              + rng.normal(0, mx["young_h_noise"], len(pos)))
        hs = np.where(young, np.clip(hy, *mx["young_h_clip"]), np.clip(hs, *mx["adult_h_clip"]))
        Ry = rng.uniform(*mx["young_crown_d"], len(pos)) / 2
        R = np.where(young, Ry, R)
    spear = rng.random(len(pos)) < p.spear_prob

    parts, labels, owner = [], [], []
    truth = []
    for k, (x, y) in enumerate(pos):
        zg = ter.z(x, y)
        crown, trunk = palm_points(rng, p, x, y, zg, hs[k], R[k], spear[k])
        parts += [crown, trunk]
        labels += [np.full(len(crown), 1, np.uint8), np.full(len(trunk), 1, np.uint8)]
        owner += [np.full(len(crown), k), np.full(len(trunk), k)]
        hchm = np.max(crown[:, 2] - ter.z(crown[:, 0], crown[:, 1]))
        truth.append((k, x, y, crown[:, 2].max() - zg, hs[k], R[k], spear[k], hchm))
    # ground, grass
    ng = rng.poisson(p.cand_density * S * S)
    gx, gy = rng.uniform(0, S, ng), rng.uniform(0, S, ng)
    gz = ter.z(gx, gy)
    # patchy grass field from random cosines
    f = np.zeros(ng)
    for _ in range(6):
        kk = 2 * np.pi / rng.uniform(4, 15)
        d = rng.uniform(0, 2 * np.pi)
        f += np.cos(kk * (gx * np.cos(d) + gy * np.sin(d)) + rng.uniform(0, 6.3))
    thr = np.quantile(f, 1 - p.grass_cover) if p.grass_cover > 0 else np.inf
    grass = f > thr
    gh = np.where(grass, p.grass_h * rng.uniform(0.3, 1.0, ng), 0.0)
    parts.append(np.column_stack([gx, gy, gz]))
    labels.append(np.full(ng, 2, np.uint8))
    owner.append(np.full(ng, -1))
    ngr = int(grass.sum())
    parts.append(np.column_stack([gx[grass] + rng.normal(0, 0.05, ngr), gy[grass] + rng.normal(0, 0.05, ngr),
                                  gz[grass] + gh[grass]]))
    labels.append(np.full(ngr, 1, np.uint8))
    owner.append(np.full(ngr, -2))
    # shrubs
    for _ in range(p.n_shrubs):
        cx, cy = rng.uniform(0, S, 2)
        rr = rng.uniform(0.5, 1.5)
        hh = rng.uniform(0.5, 2.0)
        m = rng.poisson(p.cand_density * np.pi * rr * rr * 1.5)
        a = rng.uniform(0, 2 * np.pi, m)
        q = np.sqrt(rng.random(m))
        x = cx + rr * q * np.cos(a)
        y = cy + rr * q * np.sin(a)
        z = ter.z(x, y) + hh * np.sqrt(np.clip(1 - q * q, 0, 1)) * rng.uniform(0.6, 1.0, m)
        parts.append(np.column_stack([x, y, z]))
        labels.append(np.full(m, 1, np.uint8))
        owner.append(np.full(m, -3))
    xyz = np.vstack(parts)
    cls = np.concatenate(labels)
    own = np.concatenate(owner)
    inside = (xyz[:, 0] >= 0) & (xyz[:, 0] < S) & (xyz[:, 1] >= 0) & (xyz[:, 1] < S)
    xyz, cls, own = xyz[inside], cls[inside], own[inside]
    # visibility: z-buffer on 0.2 m cells
    c = 0.2
    ix = (xyz[:, 0] / c).astype(np.int64)
    iy = (xyz[:, 1] / c).astype(np.int64)
    nx = int(np.ceil(S / c)) + 1
    key = iy * nx + ix
    zmax = np.full(nx * nx, -np.inf)
    np.maximum.at(zmax, key, xyz[:, 2])
    depth = zmax[key] - xyz[:, 2]
    keep_p = np.where(depth < 0.25, 1.0, p.penetration * np.exp(-np.maximum(depth - 0.25, 0) / 6.0))
    keep = rng.random(len(xyz)) < keep_p
    xyz, cls, own = xyz[keep], cls[keep], own[keep]
    # thin to the requested density
    n_out = int(p.density * S * S)
    if n_out < len(xyz):
        sel = rng.choice(len(xyz), n_out, replace=False)
        sel.sort()
        xyz, cls, own = xyz[sel], cls[sel], own[sel]
    xyz = xyz + rng.normal(0, p.noise, xyz.shape)
    # outliers
    no = rng.binomial(len(xyz), p.outliers)
    if no:
        j = rng.choice(len(xyz), no, replace=False)
        xyz[j, 2] += rng.uniform(-1.5, 1.5, no)
        cls[j] = 1
    xyz[:, 0] = np.clip(xyz[:, 0], 0, S - 1e-3)
    xyz[:, 1] = np.clip(xyz[:, 1], 0, S - 1e-3)
    t = np.array(truth, dtype=[("id", int), ("x", float), ("y", float), ("h_top", float),
                               ("h_stem", float), ("crown_r", float), ("spear", bool), ("h_chm", float)])
    t = t[(t["x"] >= 0) & (t["x"] < S) & (t["y"] >= 0) & (t["y"] < S)]
    return xyz, cls, t


WKT_32648 = None


def write_las(path, xyz, cls, p: SceneParams, all_class1=False):
    import laspy
    from pyproj import CRS
    hdr = laspy.LasHeader(point_format=6, version="1.4")
    o = np.asarray(p.origin, float)
    hdr.offsets = o
    hdr.scales = np.array([0.001, 0.001, 0.001])
    try:
        hdr.add_crs(CRS.from_epsg(32648))
    except Exception:  # no PROJ database: write the WKT by hand
        from laspy.vlrs.known import WktCoordinateSystemVlr
        hdr.vlrs.append(WktCoordinateSystemVlr(_wkt32648()))
        hdr.global_encoding.wkt = True
    las = laspy.LasData(hdr)
    las.x = xyz[:, 0] + o[0]
    las.y = xyz[:, 1] + o[1]
    las.z = xyz[:, 2] + o[2]
    las.classification = np.ones(len(xyz), np.uint8) if all_class1 else cls
    las.return_number = np.ones(len(xyz), np.uint8)
    las.number_of_returns = np.ones(len(xyz), np.uint8)
    las.write(path)


def _wkt32648():
    return ('PROJCS["WGS 84 / UTM zone 48N",GEOGCS["WGS 84",DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563,'
            'AUTHORITY["EPSG","7030"]],AUTHORITY["EPSG","6326"]],PRIMEM["Greenwich",0,AUTHORITY["EPSG","8901"]],'
            'UNIT["degree",0.0174532925199433,AUTHORITY["EPSG","9122"]],AUTHORITY["EPSG","4326"]],'
            'PROJECTION["Transverse_Mercator"],PARAMETER["latitude_of_origin",0],PARAMETER["central_meridian",105],'
            'PARAMETER["scale_factor",0.9996],PARAMETER["false_easting",500000],PARAMETER["false_northing",0],'
            'UNIT["metre",1,AUTHORITY["EPSG","9001"]],AXIS["Easting",EAST],AXIS["Northing",NORTH],'
            'AUTHORITY["EPSG","32648"]]')
