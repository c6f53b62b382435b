"""Scenes cut into 2 x 2 files for the tile tests, and comparisons of tiled and single results."""

import os

import numpy as np

#: the seams of the 2 x 2 files, from the scene's south-west corner (m): through crowns and rows
SEAM = (61.3, 58.7)


def write_split(scene, folder, whole, seam=SEAM, classify_truth=False):
    """Write ``scene`` whole to ``whole`` and cut into four files ``p<row><col>.laz`` in ``folder``."""
    from grove.synthetic import Scene, write_scene_las

    os.makedirs(folder, exist_ok=True)
    write_scene_las(scene, whole, classify_truth=classify_truth)
    ox, oy = scene.origin[0], scene.origin[1]
    cx, cy = ox + seam[0], oy + seam[1]
    x, y = scene.xyz[:, 0], scene.xyz[:, 1]
    for j, south in enumerate((True, False)):
        for i, west in enumerate((True, False)):
            m = ((x < cx) if west else (x >= cx)) & ((y < cy) if south else (y >= cy))
            part = Scene(scene.xyz[m], scene.labels[m], None if scene.rgb is None else scene.rgb[m],
                         scene.instance[m], scene.truth, scene.crs, scene.kind)
            write_scene_las(part, os.path.join(folder, f"p{j}{i}.laz"), classify_truth=classify_truth)
    return folder


def point_keys(xyz):
    """An int64 key per point from its millimetre coordinates (x, y, z)."""
    k = np.round(np.asarray(xyz) * 1000).astype(np.int64)
    return (k[:, 0] * 1_000_003 + k[:, 1]) * 1_000_033 + k[:, 2]


def raster_agreement(single, single_grid, path, atol=0.0, band=1):
    """Share of the mosaic's data cells (of ``band``) equal (within ``atol``) to ``single`` on the same cells.

    ``single`` is north-up on ``single_grid`` (a GridSpec); cells that are
    nodata in both count as equal, cells nodata in one only as different.
    """
    from grove.core.io import read_raster

    values, gt, _wkt = read_raster(path, band)
    g = single_grid
    c0 = int(round((gt[0] - g.xmin) / g.cell))
    r0 = int(round((g.ymax - gt[3]) / g.cell))
    h, w = values.shape
    sr0, sc0 = max(r0, 0), max(c0, 0)
    sr1, sc1 = min(r0 + h, g.height), min(c0 + w, g.width)
    a = np.asarray(single, dtype=np.float64)[sr0:sr1, sc0:sc1]
    b = values[sr0 - r0:sr1 - r0, sc0 - c0:sc1 - c0]
    data = np.isfinite(a) | np.isfinite(b)
    same = (np.isnan(a) & np.isnan(b)) | (np.abs(a - b) <= atol)
    return float(np.count_nonzero(same & data)) / max(int(np.count_nonzero(data)), 1), int(data.sum())


def weeds_and_bushes(z, band, r, rng):
    """In place on heights ``z`` (N,): rough weeds 0-0.45 m tall (75 % cover) where ``band``,
    then 0.95 m dome bushes (radius 0.8 m) where the distance ``r`` (N,) to a bush centre is under
    0.8 m (the weed and bush scenes of the orchard tests)."""
    weeds = band & (rng.random(z.size) < 0.75)
    z[weeds] = rng.uniform(0.0, 0.45, int(weeds.sum()))
    bush = r < 0.8
    z[bush] = 0.9 * np.sqrt(1 - (r[bush] / 0.8) ** 2) + 0.05
    return z


def weeds_orchard(size=(36.0, 24.0), density=600, seed=5, x0=500000.0, y0=5400000.0):
    """Rows of 0.95 m dome bushes (radius 0.8 m, every 6 m across, 4 m along) with rough weeds
    0-0.45 m tall (75 % cover) in the alleys between x = 1-4 m of every 6 m; ``(N, 3)`` absolute."""
    rng = np.random.default_rng(seed)
    n = int(size[0] * size[1] * density)
    xy = rng.uniform((0.0, 0.0), size, (n, 2))
    u = xy[:, 0] % 6.0
    z = weeds_and_bushes(np.zeros(n), (u > 1.0) & (u < 4.0), np.hypot(u - 5.0, (xy[:, 1] % 4.0) - 2.0), rng)
    z += 100.0 + 0.01 * rng.standard_normal(n)
    return np.column_stack([xy[:, 0] + x0, xy[:, 1] + y0, z])


def write_xyz_split(xyz, folder, whole, seam):
    """Unclassified points (EPSG:32632) to ``whole`` and cut at ``seam`` (from the south-west
    corner, m) into four files ``p<row><col>.laz`` in ``folder``."""
    import laspy
    from osgeo import osr

    srs = osr.SpatialReference()
    srs.ImportFromEPSG(32632)
    wkt = srs.ExportToWkt()

    def write(pts, path):
        header = laspy.LasHeader(point_format=6, version="1.4")
        header.scales = np.array([0.001, 0.001, 0.001])
        header.offsets = np.floor(xyz.min(axis=0))
        las = laspy.LasData(header)
        las.x, las.y, las.z = pts[:, 0], pts[:, 1], pts[:, 2]
        las.classification = np.ones(len(pts), np.uint8)
        las.header.vlrs.append(laspy.vlrs.known.WktCoordinateSystemVlr(wkt))
        las.header.global_encoding.wkt = True
        las.write(path)

    os.makedirs(folder, exist_ok=True)
    write(xyz, whole)
    cx, cy = np.floor(xyz[:, 0].min()) + seam[0], np.floor(xyz[:, 1].min()) + seam[1]
    for j, south in enumerate((True, False)):
        for i, west in enumerate((True, False)):
            m = ((xyz[:, 0] < cx) if west else (xyz[:, 0] >= cx)) & ((xyz[:, 1] < cy) if south else (xyz[:, 1] >= cy))
            write(xyz[m], os.path.join(folder, f"p{j}{i}.laz"))
    return folder
