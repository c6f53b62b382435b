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
