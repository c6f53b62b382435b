"""The orchard-map recipe of the paper scripted with the official CSF library (PyPI ``cloth-simulation-filter``).

The reference Grove's orchard map is compared with, in the benchmarks
(``benchmarks/orchard_vs_reference.py``) and the tests
(``tests/test_orchard_map.py``): coarse CSF (relief, 2 m), signed heights
above the exported cloth (bilinear, as CSF classifies), the band -0.2 m to
6 m, fine CSF (0.5 m, 0.2 m threshold), counts per cell and the posterior
mean under the *naive* prior (alpha, beta = the mean off-ground and ground
counts per observed cell).
"""

import os
import sys
from contextlib import contextmanager

import numpy as np

__all__ = ["official_cloth", "bilinear", "official_offground", "naive_prior_mean", "quiet_stdout"]


@contextmanager
def quiet_stdout():
    """The official CSF library prints its progress on file descriptor 1: send it to /dev/null."""
    sys.stdout.flush()
    null = os.open(os.devnull, os.O_WRONLY)
    saved = os.dup(1)
    os.dup2(null, 1)
    try:
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(null)


def official_cloth(xyz, resolution, rigidness, threshold=0.5):
    """Run the official CSF and return its cloth nodes as a (ny, nx) height grid + origin."""
    import CSF

    csf = CSF.CSF()
    csf.params.cloth_resolution = resolution
    csf.params.rigidness = rigidness
    csf.params.class_threshold = threshold
    csf.params.bSloopSmooth = False
    csf.params.interations = 500
    csf.params.time_step = 0.65
    csf.setPointCloud(xyz)
    with quiet_stdout():
        nodes = np.asarray(csf.do_cloth_export(), dtype=np.float64).reshape(-1, 3)
    ys = nodes[:, 1]
    nx = int(np.argmax(ys != ys[0])) if np.any(ys != ys[0]) else len(ys)
    grid = nodes[:, 2].reshape(-1, nx)
    return grid, nodes[0, 0], nodes[0, 1], nodes[1, 0] - nodes[0, 0]


def bilinear(grid, x0, y0, step, x, y):
    ny, nx = grid.shape
    fx = (x - x0) / step
    fy = (y - y0) / step
    i = np.clip(np.floor(fx).astype(np.int64), 0, nx - 2)
    j = np.clip(np.floor(fy).astype(np.int64), 0, ny - 2)
    tx, ty = fx - i, fy - j
    return (grid[j, i] * (1 - tx) * (1 - ty) + grid[j, i + 1] * tx * (1 - ty)
            + grid[j + 1, i] * (1 - tx) * ty + grid[j + 1, i + 1] * tx * ty)


def official_offground(xyz_abs, cell=0.05, rigidness=2):
    """The reference recipe (official CSF, paper's rule) on points in memory: per-point off mask."""
    import CSF

    origin = np.floor(xyz_abs.min(axis=0))
    xyz = xyz_abs - origin
    grid, gx, gy, step = official_cloth(xyz, 2.0, rigidness)
    h = xyz[:, 2] - bilinear(grid, gx, gy, step, xyz[:, 0], xyz[:, 1])
    keep = (h >= -0.2) & (h <= 6.0)
    kept = np.ascontiguousarray(xyz[keep])
    csf = CSF.CSF()
    csf.params.cloth_resolution = 0.5
    csf.params.rigidness = rigidness
    csf.params.class_threshold = 0.2
    csf.params.bSloopSmooth = False
    csf.setPointCloud(kept)
    ground, off_idx = CSF.VecInt(), CSF.VecInt()
    with quiet_stdout():
        csf.do_filtering(ground, off_idx, False)
    off = np.zeros(len(kept), dtype=bool)
    off[np.asarray(off_idx, dtype=np.int64)] = True
    return keep, off


def naive_prior_mean(m):
    """Posterior mean under the naive prior: alpha, beta = mean k and n - k per observed cell."""
    from grove import core

    obs = m.n > 0
    a = float(m.k[obs].mean())
    b = float((m.n - m.k)[obs].mean())
    return core.occupancy.posterior_mean(m.n, m.k, a, b)
