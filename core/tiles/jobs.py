"""One job per workflow: the single-cloud verb on a buffered tile, results kept for its core.

Each job reads the points of its tile's buffered box (:func:`.reading.read_box`),
runs exactly the single-cloud code on them and keeps what the tile owns:

* :class:`GroundJob` -- :func:`grove.core.ground.classify_cloud`; the
  classified points of the core as ``<tile>.laz`` and, optionally, the
  cloth surface sampled at the cell centres of the core's DTM cells;
* :class:`OrchardJob` -- :func:`grove.core.occupancy.orchard_map`; the
  counts ``n``, ``k`` of the core's map cells (the posterior needs the
  estate-wide prior, so the maps are written by :func:`finish_occupancy`
  once every tile is counted);
* :class:`PalmJob` -- :func:`grove.core.trees.palm_inventory_cloud`; the
  trees whose top lies in the core, each with its whole crown (a crown
  reaching into the buffer is kept whole by the tile owning its top, so
  each tree is counted once), and the core's CHM.

Jobs are plain picklable objects: :func:`run_job` runs one anywhere (a
Dask worker, a test).  Every output is written atomically, and last a
marker ``.grove-tiles/<tile>.json`` holding the job's signature and its
summary: a tile is done when its marker is (:func:`done_summary`).
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import asdict, dataclass, is_dataclass
from typing import Optional, Tuple

import numpy as np

from ..errors import InputError
from ..io.las import atomic_output
from ..io.raster import GridSpec
from .reading import ALL, COORDINATES, read_box
from .tiling import Tile

__all__ = ["GroundJob", "OrchardJob", "PalmJob", "run_job", "run_canopy", "done_summary", "finish_occupancy",
           "MARKERS", "signature_of", "tile_paths", "core_grid"]

#: the folder of the markers and block indexes, inside the output folder
MARKERS = ".grove-tiles"


def _jsonable(value):
    if is_dataclass(value):
        return {k: _jsonable(v) for k, v in asdict(value).items()}
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in sorted(value.items())}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.floating,)):
        return float(value)
    return value if isinstance(value, (str, int, float, bool, type(None))) else repr(value)


def signature_of(*parts) -> str:
    """A fingerprint of parameters and inputs (sha1 of their JSON)."""
    text = json.dumps(_jsonable(list(parts)), sort_keys=True)
    return hashlib.sha1(text.encode("utf-8")).hexdigest()


def core_grid(tile: Tile, cell: float) -> GridSpec:
    """The grid of ``cell`` metres covering the tile's core exactly (metres)."""
    x0, y0, x1, y1 = tile.core
    w = int(round((x1 - x0) / cell))
    h = int(round((y1 - y0) / cell))
    return GridSpec(float(x0), float(y1), float(cell), w, h)


def _window(values: np.ndarray, grid: GridSpec, target: GridSpec, fill) -> np.ndarray:
    """``values`` on ``grid`` cut (and padded with ``fill``) to ``target`` (same cell, aligned)."""
    out = np.full(target.shape, fill, dtype=values.dtype)
    c0 = int(round((target.xmin - grid.xmin) / grid.cell))
    r0 = int(round((grid.ymax - target.ymax) / grid.cell))
    sr0, sc0 = max(r0, 0), max(c0, 0)
    sr1, sc1 = min(r0 + target.height, grid.height), min(c0 + target.width, grid.width)
    if sr1 > sr0 and sc1 > sc0:
        out[sr0 - r0:sr1 - r0, sc0 - c0:sc1 - c0] = values[sr0:sr1, sc0:sc1]
    return out


def tile_paths(folder: str, kind: str, tile_name: str) -> dict:
    """Where a tile's outputs of ``kind`` ('ground', 'orchard', 'palm') go."""
    m = os.path.join(folder, MARKERS)
    out = {"marker": os.path.join(m, f"{tile_name}.json")}
    if kind == "ground":
        out["cloud"] = os.path.join(folder, f"{tile_name}.laz")
        out["dtm"] = os.path.join(folder, "dtm", f"{tile_name}.tif")
    elif kind == "orchard":
        out["counts_npz"] = os.path.join(m, "counts", f"{tile_name}.npz")
        out["occupancy"] = os.path.join(folder, "occupancy", f"{tile_name}.tif")
        out["counts"] = os.path.join(folder, "counts", f"{tile_name}.tif")
        out["ros"] = os.path.join(folder, "ros", f"{tile_name}.yaml")
    elif kind == "palm":
        out["trees"] = os.path.join(m, "trees", f"{tile_name}.npz")
        out["chm"] = os.path.join(folder, "chm", f"{tile_name}.tif")
    return out


def done_summary(marker: str, signature: str) -> Optional[dict]:
    """The summary of a finished tile whose marker has ``signature``, else None."""
    try:
        with open(marker, encoding="utf-8") as fh:
            data = json.load(fh)
    except (OSError, ValueError):
        return None
    if data.get("signature") != signature:
        return None
    return data.get("summary")


def write_marker(path: str, signature: str, summary: dict) -> None:
    """Write a done-marker: ``signature`` and ``summary`` (read back by :func:`done_summary`)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with atomic_output(path, suffix=".json") as tmp:
        with open(tmp, "w", encoding="utf-8") as fh:
            json.dump({"signature": signature, "summary": _jsonable(summary)}, fh)


def _save_npz(path: str, **arrays) -> None:
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with atomic_output(path, suffix=".npz") as tmp:
        with open(tmp, "wb") as fh:
            np.savez_compressed(fh, **arrays)


def _core_mask(x, y, box):
    return (x >= box[0]) & (x < box[2]) & (y >= box[1]) & (y < box[3])


@dataclass(frozen=True)
class _Job:
    """What every job has: the tile, the output folder and the job's signature."""

    tile: Tile
    folder: str
    signature: str
    #: metres per horizontal / vertical CRS unit (1 for metric CRSs)
    horizontal: float = 1.0
    #: the estate's smallest x, y, z in metres: the tiles' cloths lie on one lattice
    anchor: Optional[Tuple[float, float, float]] = None

    kind = ""

    @property
    def paths(self) -> dict:
        return tile_paths(self.folder, self.kind, self.tile.name)

    @property
    def core_crs(self):
        return tuple(v / self.horizontal for v in self.tile.core)

    @property
    def buffered_crs(self):
        return tuple(v / self.horizontal for v in self.tile.buffered)

    def read(self, fields):
        return read_box(self.tile.files, self.buffered_crs, fields,
                        index_dir=os.path.join(self.folder, MARKERS, "index"),
                        origin=self.core_crs[:2])


@dataclass(frozen=True)
class GroundJob(_Job):
    """Ground classification of one tile (:func:`grove.core.ground.classify_cloud`)."""

    csf: object = None
    dtm: bool = False
    kind = "ground"

    def run(self) -> dict:
        from ..ground import classify_cloud
        from ..io.las import write_cloud
        from ..io.raster import write_geotiff

        cloud = self.read(ALL)
        summary = {"points": 0, "ground": 0, "offground": 0, "excluded": 0, "read": 0}
        if cloud is None:
            return summary
        summary["read"] = cloud.n
        xyz = cloud.xyz(local=False)
        keep = _core_mask(xyz[:, 0], xyz[:, 1], self.core_crs)
        del xyz
        if not keep.any():               # points in the buffer only: nothing of this tile's own
            return summary
        done = classify_cloud(cloud, self.csf, anchor=self.anchor)
        paths = self.paths
        n = int(np.count_nonzero(keep))
        summary.update(points=n, ground=int(np.count_nonzero(done.ground & keep)),
                       excluded=int(np.count_nonzero(~done.included & keep)))
        summary["offground"] = n - summary["ground"] - summary["excluded"]
        if n:
            write_cloud(cloud.subset(keep), paths["cloud"])
        if self.dtm:
            units, origin = done.units, done.origin
            res = float(done.surface.resolution)
            grid = core_grid(self.tile, res)                      # metres
            cx, cy = grid.centres()
            gx, gy = np.meshgrid(cx - origin[0], cy - origin[1])
            heights = done.surface.height_at(gx.ravel(), gy.ravel()).reshape(grid.shape)
            band = units.heights_from_metres(np.asarray(heights + origin[2], dtype=np.float32))
            os.makedirs(os.path.dirname(paths["dtm"]), exist_ok=True)
            from ..ground.cloud import SURFACE_NODATA

            write_geotiff(paths["dtm"], [band.astype(np.float32)], units.grid_from_metres(grid),
                          cloud.crs, nodata=SURFACE_NODATA, band_names=["cloth height"])
        return summary


@dataclass(frozen=True)
class OrchardJob(_Job):
    """The orchard map's counts of one tile (:func:`grove.core.occupancy.orchard_map`)."""

    params: object = None
    kind = "orchard"

    def run(self) -> dict:
        from ..classes import noise_mask
        from ..occupancy import orchard_map

        cloud = self.read(COORDINATES)
        summary = {"points": 0, "cells": 0, "c_off": 0, "c_ground": 0, "n": 0, "k": 0,
                   "counted": 0, "ground": 0, "removed": 0, "read": 0}
        grid = core_grid(self.tile, self.params.cell_size)
        if cloud is None:
            zeros = np.zeros(grid.shape, dtype=np.uint32)
            _save_npz(self.paths["counts_npz"], n=zeros, k=zeros,
                      grid=np.array([grid.xmin, grid.ymax, grid.cell, grid.width, grid.height]))
            return summary
        summary["read"] = cloud.n
        crs = cloud.crs
        ignore = noise_mask(cloud.classification, cloud.withheld)
        xyz, origin = cloud.xyz_metres()
        abs_x = xyz[:, 0] + origin[0]
        abs_y = xyz[:, 1] + origin[1]
        own = _core_mask(abs_x, abs_y, self.tile.core)
        del abs_x, abs_y, cloud
        if not own.any():
            zeros = np.zeros(grid.shape, dtype=np.uint32)
            _save_npz(self.paths["counts_npz"], n=zeros, k=zeros,
                      grid=np.array([grid.xmin, grid.ymax, grid.cell, grid.width, grid.height]))
            return summary
        result = orchard_map(xyz, origin, self.params, ignore=ignore, crs=crs, consume=True,
                             lattice=self.anchor)
        del xyz
        # the core's cells and a ring of one cell around them, from the buffer: the
        # neighbourhood prior of a cell on the core's edge needs its neighbours' counts
        halo = GridSpec(grid.xmin - grid.cell, grid.ymax + grid.cell, grid.cell,
                        grid.width + 2, grid.height + 2)
        n_halo = _window(np.asarray(result.map.n, dtype=np.uint32), result.map.grid, halo, 0)
        k_halo = _window(np.asarray(result.map.k, dtype=np.uint32), result.map.grid, halo, 0)
        n, k = n_halo[1:-1, 1:-1], k_halo[1:-1, 1:-1]
        counted = result.counted & own
        summary.update(
            points=int(np.count_nonzero(own)), cells=int(np.count_nonzero(n)),
            c_off=int(np.count_nonzero(k)), c_ground=int(np.count_nonzero(n > k)),
            n=int(n.sum(dtype=np.int64)), k=int(k.sum(dtype=np.int64)),
            counted=int(np.count_nonzero(counted)),
            ground=int(np.count_nonzero(result.ground & own)),
            removed=int(np.count_nonzero(own & ~result.counted & ~ignore)),
            low_vegetation=int(np.count_nonzero(result.low & own)) if result.low.size else 0)
        _save_npz(self.paths["counts_npz"], n=n, k=k, n_halo=n_halo, k_halo=k_halo,
                  grid=np.array([grid.xmin, grid.ymax, grid.cell, grid.width, grid.height]))
        return summary


@dataclass(frozen=True)
class PalmJob(_Job):
    """The palm inventory of one tile (:func:`grove.core.trees.palm_inventory_cloud`).

    In two steps that can run apart: :meth:`canopy` (read, voxel filter,
    ground, canopy height model; :func:`~grove.core.trees.palm_canopy_cloud`)
    and the trees on it (:func:`~grove.core.trees.palm_trees`).  The
    canopies of some tiles are computed (:func:`run_canopy`) while the
    fullest tile sets the estate's crown scale, and kept in the folder
    until their tile's trees are found.
    """

    params: object = None
    model_path: Optional[str] = None
    chm: bool = False
    kind = "palm"

    @property
    def canopy_path(self) -> str:
        return os.path.join(self.folder, MARKERS, "canopy", f"{self.tile.name}.npz")

    def canopy(self):
        """``(canopy, info)``: the tile's PalmCanopy (None without points in its core) and
        ``info`` = points, read, crs."""
        from ..trees import palm_canopy_cloud

        cloud = self.read(COORDINATES)
        info = {"points": 0, "read": 0, "crs": None}
        if cloud is not None:
            xy = cloud.xyz(local=False)
            info["points"] = int(np.count_nonzero(_core_mask(xy[:, 0], xy[:, 1], self.core_crs)))
            info.update(read=cloud.n, crs=cloud.crs)
            del xy
        if cloud is None or info["points"] == 0:
            return None, info
        model = None
        if self.model_path:
            from ..classify import load_model

            model = load_model(self.model_path)
        return palm_canopy_cloud(cloud, self.params, model=model, anchor=self.anchor), info

    def save_canopy(self) -> dict:
        """Compute the canopy and keep it in the folder for :meth:`run`; its info."""
        canopy, info = self.canopy()
        if canopy is None:
            return dict(info, crs=None, canopy=False)
        # the job's signature holds the run's parameters but not the crown scale, which the
        # canopy does not depend on
        arrays = {"signature": np.array(self.signature), "crs": np.array(info["crs"] or ""),
                  "info": np.array(json.dumps({k: info[k] for k in ("points", "read")})),
                  "meta": np.array(json.dumps({
                      "terrain_check": bool(canopy.terrain_check), "ground_source": canopy.ground_source,
                      "n_input": int(canopy.n_input), "n_used": int(canopy.n_used),
                      "notes": list(canopy.notes), "checked": canopy.checked is not None}))}
        for prefix, model in (("chm_", canopy.chm), ("checked_", canopy.checked)):
            if model is None:
                continue
            g = model.grid
            arrays.update({prefix + "grid": np.array([g.xmin, g.ymax, g.cell, g.width, g.height]),
                           prefix + "dtm": model.dtm, prefix + "dsm": model.dsm,
                           prefix + "chm": model.chm, prefix + "footprint": model.footprint,
                           prefix + "counts": np.array([model.n_ground, model.n_surface, model.n_filled])})
        os.makedirs(os.path.dirname(self.canopy_path), exist_ok=True)
        with atomic_output(self.canopy_path, suffix=".npz") as tmp:
            with open(tmp, "wb") as fh:
                np.savez(fh, **arrays)          # read back once, soon: not worth compressing
        return dict(info, crs=None, canopy=True)

    def canopy_kept(self) -> bool:
        """Whether :meth:`save_canopy` kept this run's canopy of the tile."""
        try:
            with np.load(self.canopy_path, allow_pickle=False) as z:
                return str(z["signature"]) == self.signature
        except (OSError, KeyError, ValueError):
            return False

    def _kept_canopy(self):
        """The canopy :meth:`save_canopy` kept for this run, or None."""
        from ..trees import PalmCanopy
        from ..trees.chm import CanopyHeightModel

        try:
            with np.load(self.canopy_path, allow_pickle=False) as z:
                if str(z["signature"]) != self.signature:
                    return None
                meta = json.loads(str(z["meta"]))
                info = json.loads(str(z["info"]))
                info["crs"] = str(z["crs"]) or None
                models = {}
                for prefix in ("chm_", "checked_"):
                    if prefix + "grid" not in z.files:
                        continue
                    g = z[prefix + "grid"]
                    counts = z[prefix + "counts"]
                    models[prefix] = CanopyHeightModel(
                        grid=GridSpec(float(g[0]), float(g[1]), float(g[2]), int(g[3]), int(g[4])),
                        dtm=z[prefix + "dtm"], dsm=z[prefix + "dsm"], chm=z[prefix + "chm"],
                        footprint=z[prefix + "footprint"], n_ground=int(counts[0]),
                        n_surface=int(counts[1]), n_filled=int(counts[2]))
            canopy = PalmCanopy(chm=models["chm_"], checked=models.get("checked_"),
                                terrain_check=bool(meta["terrain_check"]),
                                ground_source=meta["ground_source"], n_input=int(meta["n_input"]),
                                n_used=int(meta["n_used"]), notes=tuple(meta["notes"]))
        except (OSError, KeyError, ValueError):
            return None
        return canopy, info

    def run(self) -> dict:
        from ..io.crs import units as crs_units
        from ..io.raster import HEIGHT_NODATA, write_height_raster
        from ..trees import palm_trees

        kept = None
        if os.path.exists(self.canopy_path):
            kept = self._kept_canopy()
            if kept is None:                    # another run's, or damaged: not used, not kept
                os.remove(self.canopy_path)
        canopy, info = kept if kept is not None else self.canopy()
        summary = {"points": info["points"], "trees": 0, "read": info["read"], "ground_source": "",
                   "canopy_kept": kept is not None}
        if canopy is None:
            empty = np.zeros(0)
            _save_npz(self.paths["trees"], x=empty, y=empty, height=empty, crown_area=empty,
                      crown_diameter=empty, crowns=np.zeros((0, self.params.pouring.n_rays, 2)),
                      corrected=np.zeros(0, np.int32), local_id=np.zeros(0, np.int32))
            return summary
        crs = info["crs"]
        result = palm_trees(canopy, self.params).in_crs(crs_units(crs, "point cloud"))
        del canopy
        det = result.trees
        own = _core_mask(det.x, det.y, self.core_crs)
        idx = np.flatnonzero(own)
        _save_npz(self.paths["trees"], x=det.x[idx], y=det.y[idx], height=det.height[idx],
                  crown_area=det.crown_area[idx], crown_diameter=det.crown_diameter[idx],
                  crowns=det.crowns[idx], corrected=det.corrected[idx].sum(axis=1).astype(np.int32),
                  local_id=det.tree_id[idx])
        scale = det.crown_scale
        summary.update(trees=int(idx.size), ground_source=result.ground_source,
                       gap_tops=0 if det.gap is None else int(det.gap[idx].sum()),
                       notes=list(result.notes),
                       terrain_dropped=int(np.count_nonzero(_core_mask(
                           result.dropped_xy[:, 0], result.dropped_xy[:, 1], self.core_crs))),
                       terrain_checked=(None if np.isnan(result.terrain_checked)
                                        else float(result.terrain_checked)),
                       crown_scale=asdict(scale) if scale is not None and scale.valid else None)
        if self.chm:
            g = result.chm.grid
            target = core_grid(self.tile, self.params.resolution).scaled(1.0 / self.horizontal) \
                if self.horizontal != 1.0 else core_grid(self.tile, self.params.resolution)
            values = _window(np.asarray(result.chm.chm, dtype=np.float32), g, target, np.float32(np.nan))
            os.makedirs(os.path.dirname(self.paths["chm"]), exist_ok=True)
            write_height_raster(self.paths["chm"], values, target, crs, "canopy height")
            summary["chm_nodata"] = HEIGHT_NODATA
        if kept is not None:
            os.remove(self.canopy_path)
        return summary


#: glibc's mallopt parameters, and the thresholds a worker started with
#: MALLOC_TRIM_THRESHOLD_ gets instead (about where glibc's own adaptive ones settle)
_M_TRIM_THRESHOLD, _M_MMAP_THRESHOLD = -1, -3
_TRIM, _MMAP = 64 * 1024 ** 2, 32 * 1024 ** 2
_MALLOC_DONE = []


def keep_large_arrays_mapped() -> bool:
    """Undo ``MALLOC_TRIM_THRESHOLD_`` in this worker process (glibc only); True if it did.

    Dask's nanny starts every worker with ``MALLOC_TRIM_THRESHOLD_=65536``, which fixes
    glibc's thresholds low: each freed block goes back to the system and each large
    temporary array is mapped and faulted in anew, and a palm tile took 1.7 times as long
    (benchmarks/tiles_scale.py).  Grove's local clusters start their workers without it
    (:func:`.runner.connect`); on the workers of another cluster the first job sets the
    thresholds once, to 32 MiB (mapping) and 64 MiB (trimming).
    """
    if _MALLOC_DONE or "MALLOC_TRIM_THRESHOLD_" not in os.environ:
        return bool(_MALLOC_DONE and _MALLOC_DONE[0])
    done = False
    try:
        import ctypes
        import ctypes.util

        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = getattr(libc, "mallopt", None)
        if mallopt is not None:
            done = bool(mallopt(_M_MMAP_THRESHOLD, _MMAP)) and bool(mallopt(_M_TRIM_THRESHOLD, _TRIM))
    except (OSError, AttributeError):  # pragma: no cover - not glibc
        done = False
    _MALLOC_DONE.append(done)
    return done


def run_job(job, *after) -> dict:
    """Run ``job`` unless its marker says it is done; return its summary.

    The summary carries ``"tile"`` (the tile's name), ``"skipped"``
    (True when it was done before) and ``"seconds"`` (the job's time).
    ``after`` are results of tasks it waited for (a :func:`run_canopy` of
    its tile), not used.
    """
    keep_large_arrays_mapped()
    paths = job.paths
    summary = done_summary(paths["marker"], job.signature)
    if summary is not None:
        summary = dict(summary, tile=job.tile.name, skipped=True)
        return summary
    import time

    t0 = time.perf_counter()
    summary = job.run()
    # a canopy computed ahead of the job counts as the job's time
    ahead = sum(float(a.get("seconds", 0.0)) for a in after if isinstance(a, dict) and a.get("canopy"))
    summary["seconds"] = time.perf_counter() - t0 + (ahead if summary.get("canopy_kept") else 0.0)
    write_marker(paths["marker"], job.signature, summary)
    return dict(summary, tile=job.tile.name, skipped=False)


def run_canopy(job: PalmJob) -> dict:
    """Compute and keep the canopy of a palm tile (:meth:`PalmJob.save_canopy`); never fails.

    Returns ``{"tile", "canopy", "seconds"}``; ``canopy`` False when the tile is done
    already, has no points of its own, or the canopy failed (its :func:`run_job`
    then computes it, and reports the error).
    """
    import time

    keep_large_arrays_mapped()
    t0 = time.perf_counter()
    out = {"tile": job.tile.name, "canopy": False}
    try:
        if done_summary(job.paths["marker"], job.signature) is None and not job.canopy_kept():
            out["canopy"] = bool(job.save_canopy().get("canopy"))
    except Exception as exc:  # noqa: BLE001 - the tile's own job runs it again and reports it
        out["error"] = f"{type(exc).__name__}: {exc}"
    out["seconds"] = time.perf_counter() - t0
    return out


def finish_occupancy(folder: str, tile_name: str, prior, crs, horizontal: float = 1.0,
                     counts: bool = False, ros=None, neighbourhood: float = 0.0) -> dict:
    """Write one tile's occupancy map (and counts, ROS map) with the estate-wide ``prior``.

    Parameters
    ----------
    folder : str
    tile_name : str
    prior : BetaPrior
        The prior of the whole estate (the data-driven prior sums over all tiles).
    crs : str or None
    horizontal : float
        Metres per CRS unit (the grid is stored in metres).
    counts : bool
        Also write the counts raster (n, k, posterior std).
    ros : (free, occupied) thresholds or None
        Also write a ROS map of the tile.
    neighbourhood : float
        Strength of the neighbourhood prior (``OrchardMapParams.neighbourhood_used``;
        0 = off); the cells on the core's edge see their neighbours in the ring
        of counts the job kept from the buffer.

    Returns
    -------
    dict
        The paths written, by kind.
    """
    from ..io.raster import write_geotiff
    from ..occupancy import posterior_mean, posterior_std
    from ..occupancy.posterior import neighbourhood_posterior_mean, neighbourhood_posterior_std

    paths = tile_paths(folder, "orchard", tile_name)
    try:
        data = np.load(paths["counts_npz"])
    except (OSError, ValueError) as exc:
        raise InputError(f"The counts of tile {tile_name} are missing or damaged in "
                         f"'{folder}' ({exc}); run the tiles again.") from exc
    n, k = data["n"], data["k"]
    g = data["grid"]
    grid = GridSpec(float(g[0]), float(g[1]), float(g[2]), int(g[3]), int(g[4]))
    if horizontal != 1.0:
        grid = grid.scaled(1.0 / horizontal)
    out = {}
    if not n.any():
        return out
    if neighbourhood > 0 and "n_halo" in data:
        n_h, k_h = data["n_halo"], data["k_halo"]
        n_h[1:-1, 1:-1], k_h[1:-1, 1:-1] = n, k

        def mean_of():
            return neighbourhood_posterior_mean(n_h, k_h, prior.alpha, prior.beta,
                                                neighbourhood)[1:-1, 1:-1]

        def std_of():
            return neighbourhood_posterior_std(n_h, k_h, prior.alpha, prior.beta,
                                               neighbourhood)[1:-1, 1:-1]
    else:
        def mean_of():
            return posterior_mean(n, k, prior.alpha, prior.beta)

        def std_of():
            return posterior_std(n, k, prior.alpha, prior.beta)
    mean = mean_of()
    for key in ("occupancy",) + (("counts",) if counts else ()):
        os.makedirs(os.path.dirname(paths[key]), exist_ok=True)
    write_geotiff(paths["occupancy"], [mean], grid, crs, nodata=float("nan"),
                  band_names=["occupancy (posterior mean)"], predictor=False)
    out["occupancy"] = paths["occupancy"]
    if counts:
        std = std_of()
        write_geotiff(paths["counts"], [n.astype(np.float32), k.astype(np.float32), std], grid, crs,
                      nodata=float("nan"), band_names=["n (points)", "k (off-ground points)",
                                                       "posterior std"], predictor=False)
        out["counts"] = paths["counts"]
    if ros is not None:
        from ..occupancy import write_ros_map

        os.makedirs(os.path.dirname(paths["ros"]), exist_ok=True)
        metric = grid.scaled(horizontal) if horizontal != 1.0 else grid
        yaml_path, pgm_path = write_ros_map(paths["ros"], mean, metric, ros[0], ros[1], crs)
        out["ros"] = yaml_path
    return out
