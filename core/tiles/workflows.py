"""The three tiled workflows: ground, orchard map, palm inventory over a whole estate.

Each verb reads the catalog's headers, lays the tiles (:mod:`.tiling`),
checks the memory a tile needs against the workers' limit, runs one job
per tile on Dask (:mod:`.runner`, :mod:`.jobs`) and merges the tiles
(:mod:`.merge`).  The output folder is resumable: a rerun with the same
inputs and parameters redoes only the tiles that are missing; a folder
holding another run's tiles is refused.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence

import numpy as np

from ..errors import InputError, MemoryBudgetError
from ..io.crs import units as crs_units
from ..io.las import atomic_output
from ..progress import as_monitor
from .catalog import Catalog, read_catalog
from .jobs import (
    MARKERS,
    GroundJob,
    OrchardJob,
    PalmJob,
    done_summary,
    signature_of,
    tile_paths,
    write_marker,
)
from .runner import ClusterParams, close, connect, run_jobs, run_tasks, worker_count, worker_memory_limit
from .tiling import Tiling, make_tiles, snap_length

__all__ = ["TilesResult", "TilesFailed", "ground_tiles", "orchard_map_tiles", "palm_inventory_tiles",
           "estimate_tile_memory", "auto_tile_size", "DEFAULT_BUFFER", "TILE_BUDGET",
           "minimum_buffer"]

#: the default buffer (m): see docs/guide_large_areas.md ("The buffer")
DEFAULT_BUFFER = 30.0
#: the memory one tile may need when TILE_SIZE is automatic (bytes)
TILE_BUDGET = 2 * 1024 ** 3
#: bytes of working memory per point of a buffered tile, and per raster cell / cloth particle
#: (palm: 170 since the compiled voxel filter and box reads; a 9.5M-point tile of an
#: unclassified estate peaked at 1.77 GiB per worker, benchmarks/tiles_scale.py, where 200
#: estimated 2.09 and 170 estimates 1.83)
_PER_POINT = {"ground": 160, "orchard": 150, "palm": 170}
#: without numba the palm chain's numpy voxel filter and box reads need more (session 20's
#: 2.28 GiB for a 10.4M-point tile)
_PER_POINT_NUMPY = {"ground": 160, "orchard": 150, "palm": 200}


def _per_point(kind: str) -> float:
    """Bytes per point of ``kind``, by whether the compiled kernels will run."""
    from .._compiled import jit

    return (_PER_POINT if jit.expected() else _PER_POINT_NUMPY)[kind]
_PER_CELL = {"ground": 0, "orchard": 28, "palm": 90}
_PER_PARTICLE = 448
_FIXED = 256 * 1024 ** 2


@dataclass
class TilesResult:
    """What a tiled workflow did.

    Attributes
    ----------
    folder : str
        The output folder (per-tile outputs, resumable).
    tiles : list of str
        The tiles' names, north to south, west to east.
    tile_size, buffer : float
        As used (m, snapped).
    points : int
        Points in the tiles' cores (each input point once).
    summaries : dict
        Tile name -> what its job reported.
    skipped : list of str
        Tiles finished by an earlier run.
    outputs : dict
        Output kind -> path (mosaics) or list of paths.
    extra : dict
        Workflow-specific totals (ground points, prior, tree count, ...).
    seconds : float
    crs : str or None
        The inputs' CRS.
    """

    folder: str
    tiles: List[str]
    tile_size: float
    buffer: float
    points: int = 0
    summaries: Dict[str, dict] = field(default_factory=dict)
    skipped: List[str] = field(default_factory=list)
    outputs: Dict[str, object] = field(default_factory=dict)
    extra: Dict[str, object] = field(default_factory=dict)
    seconds: float = 0.0
    crs: Optional[str] = None

    def total(self, key: str) -> int:
        return int(sum(s.get(key, 0) or 0 for s in self.summaries.values()))


class TilesFailed(InputError):
    """Some tiles failed (named, with their reason); the others are kept in the output folder."""

    def __init__(self, failed: Dict[str, str], result: TilesResult):
        lines = [f"{name}: {why}" for name, why in sorted(failed.items())]
        shown = "; ".join(lines[:5]) + (f"; and {len(lines) - 5} more" if len(lines) > 5 else "")
        super().__init__(
            f"{len(failed)} of {len(result.tiles)} tile(s) failed after a retry: {shown}. The other "
            f"tiles are kept in '{result.folder}': run the algorithm again with the same output "
            "folder to redo only the missing tiles (after fixing or removing a damaged input).")
        self.failed = dict(failed)
        self.result = result


def minimum_buffer(kind: str, params) -> float:
    """The buffer (m) below which a workflow's results change near the seams.

    ``ground`` and ``orchard``: 10 cloth cells of the (coarse) cloth, at
    least 20 m (CSF's edge effects); ``palm``: the largest crown (twice
    ``max_crown_radius``, or twice the default spacing when it is
    automatic) plus half the smoothing window and the top window (the
    automatic ones at ``default_spacing``), at least 20 m when the ground
    comes from a cloth simulation.
    """
    if kind == "ground":
        return max(20.0, 10 * params.cloth_resolution)
    if kind == "orchard":
        return max(20.0, 10 * params.coarse_resolution)
    p = params.pouring
    s = p.default_spacing
    radius = p.max_crown_radius if p.max_crown_radius > 0 else max(3.0, s)
    window = p.smoothing_window if p.smoothing_window > 0 else \
        6 * max((p.smoothing_scale,) + tuple(p.smoothing_choices)) * s     # the widest choice
    top = p.top_window * s if p.top_window > 0 else p.top_radius
    gaps = (p.gap_distance + 0.5) * s if p.gap_distance > 0 else 0.0   # trees that close a gap
    return max(20.0, 2 * radius + 0.5 * window + top, gaps)


def estimate_tile_memory(kind: str, points: float, side: float, cells: Sequence[float]) -> float:
    """Bytes a worker needs for a buffered tile of ``points`` points and ``side`` metres.

    ``cells`` are the workflow's raster cell and cloth resolution (m); the
    estimate is a sum of per-point, per-cell and per-particle costs measured
    on generated scenes (benchmarks/tiles_scale.py) plus a fixed overhead.
    """
    area = side * side
    raster, cloth = cells
    mem = _FIXED + _per_point(kind) * points + _PER_PARTICLE * area / (cloth * cloth)
    if raster:
        mem += _PER_CELL[kind] * area / (raster * raster)
    return float(mem)


def auto_tile_size(kind: str, density: float, buffer: float, cells: Sequence[float],
                   quantum_cells: Sequence[float], budget: float = TILE_BUDGET) -> float:
    """The largest tile size (m) whose buffered tile fits ``budget`` (at ``density`` points/m²)."""
    lo, hi = 0.0, 20000.0
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        side = mid + 2 * buffer
        if estimate_tile_memory(kind, density * side * side, side, cells) <= budget:
            lo = mid
        else:
            hi = mid
    size = max(lo, buffer, 10.0)
    size = min(size, 2000.0)
    q = snap_length(1e-9, quantum_cells)
    return max(q, math.floor(size / q) * q)


def _manifest_check(folder: str, kind: str, signature: str) -> None:
    """Refuse a folder holding the tiles of another run; record this run's signature."""
    os.makedirs(os.path.join(folder, MARKERS), exist_ok=True)
    path = os.path.join(folder, MARKERS, "run.json")
    if os.path.exists(path):
        try:
            with open(path, encoding="utf-8") as fh:
                old = json.load(fh)
        except (OSError, ValueError):
            old = {}
        if old.get("signature") not in (None, signature):
            raise InputError(
                f"The output folder '{folder}' holds the tiles of another run ({old.get('kind')}, "
                "other inputs, parameters or tiling, or an older Grove). Choose an empty folder, or delete it to "
                "start again; with the same inputs and parameters a run resumes where it stopped.")
    with atomic_output(path, suffix=".json") as tmp:
        with open(tmp, "w", encoding="utf-8") as fh:
            json.dump({"kind": kind, "signature": signature}, fh)


def _check_folder(folder: str) -> str:
    if not folder:
        raise InputError("No output folder was given. Choose an empty folder for the tiles.")
    folder = os.path.abspath(folder)
    parent = os.path.dirname(folder)
    if not os.path.isdir(folder):
        if not os.path.isdir(parent):
            raise InputError.of("missing_folder", folder=parent)
        os.makedirs(folder, exist_ok=True)
    if not os.access(folder, os.W_OK | os.X_OK):
        raise InputError.of("readonly_folder", folder=folder)
    return folder


#: in every run's signature, per kind of run: a folder that older tiles' code began is refused as
#: another run's, not completed with tiles of another method (2: the cloths on the estate's
#: lattice, 2026-12-21; palms 3: their blob markers without a top become trees; palms 4: the
#: closest tops of two trees; orchard 3 and palms 5: the adaptive ground's edge planes next to
#: the edges, and the orchard's fine cloth over the heights)
_METHOD = {"ground": 2, "orchard": 3, "palm": 5}


def _prepare(kind, inputs, folder, tile_size, buffer, raster_cell, cloth_cell, quantum_cells,
             params_sig, mon):
    """Catalog, units, tiling and the run signature (nothing written but the folder)."""
    folder = _check_folder(folder)
    catalog = inputs if isinstance(inputs, Catalog) else read_catalog(inputs, progress=mon)
    units = crs_units(catalog.crs, "point cloud")
    f = units.horizontal
    for c in catalog.files:
        if os.path.commonpath([os.path.abspath(c.path), folder]) == folder:
            raise InputError(f"The input '{c.path}' lies in the output folder '{folder}'. Choose an "
                             "output folder apart from the inputs.")
    if tile_size in (None, 0):
        density = catalog.density / (f * f)
        tile_size = auto_tile_size(kind, density, buffer, (raster_cell, cloth_cell), quantum_cells)
    tiling = Tiling(float(tile_size), float(buffer), tuple(quantum_cells))
    tiles = make_tiles(catalog, tiling, f)
    if not tiles:
        raise InputError("The inputs hold no points inside any tile. Check the files' headers.")
    sig = signature_of(kind, params_sig, tiling, [c.token for c in catalog.files], _METHOD[kind])
    return folder, catalog, units, tiling, tiles, sig


def _anchor(catalog, units):
    """The estate's smallest x, y, z in metres (from the headers): every tile's cloth lies on
    the lattice of cloth nodes of one run over the estate, and starts at its height."""
    return tuple(float(v) for v in units.to_metres(np.array(catalog.mins, dtype=np.float64)))


def _check_memory(kind, tiles, tiling, limit, cells):
    worst = max(tiles, key=lambda t: t.expected_points)
    side = tiling.tile_size + 2 * tiling.buffer
    need = estimate_tile_memory(kind, worst.expected_points, side, cells)
    if need > 0.9 * limit:
        per_point = need / max(worst.expected_points, 1.0)
        fit = math.sqrt(max(0.6 * limit / per_point, 1.0) / max(worst.expected_points / side ** 2, 1e-9))
        raise MemoryBudgetError(
            f"A tile of {tiling.tile_size:g} m with its {tiling.buffer:g} m buffer holds about "
            f"{worst.expected_points:,.0f} points (tile {worst.name}) and needs about "
            f"{need / 1024 ** 3:.1f} GiB, more than the {limit / 1024 ** 3:.1f} GiB each Dask worker "
            f"may use. Use a smaller TILE_SIZE (about {max(fit - 2 * tiling.buffer, 10):.0f} m or "
            "less; 0 chooses one), fewer WORKERS, or workers with more memory.")
    return need


def _run(kind, jobs, tiles, tiling, folder, cluster, client, cells, mon, log, check_paths,
         after=None, crs=None, first=None, waits=None):
    """Run ``jobs`` and gather a :class:`TilesResult` over ``tiles``.

    ``first`` holds the summaries of tiles already run in this run (the palm
    inventory's fullest tile, which sets the estate's crown scale); ``waits``
    the futures of canopies computed meanwhile (tile name -> future).
    """
    own = client is None
    local = None
    if own:
        client, local = connect(cluster, check_paths, log)
    try:
        need = _check_memory(kind, tiles, tiling, worker_memory_limit(client), cells)
        if log is not None:
            log(f"{len(tiles)} tile(s) of {tiling.tile_size:g} m with a {tiling.buffer:g} m buffer; "
                f"about {need / 1024 ** 3:.2f} GiB per tile at most.")
        run = run_jobs(jobs, cluster, client=client, progress=mon.sub(0.0, 0.9 if after else 1.0),
                       log=log, done_before=len(first or {}), waits=waits)
        summaries = dict(first or {}, **run.summaries)
        summaries = {t.name: summaries[t.name] for t in tiles if t.name in summaries}
        result = TilesResult(folder=folder, tiles=[t.name for t in tiles], tile_size=tiling.tile_size,
                             buffer=tiling.buffer, summaries=summaries, skipped=run.skipped,
                             seconds=run.seconds + sum(float(v.get("seconds", 0.0))
                                                       for v in (first or {}).values()),
                             crs=crs)
        result.points = result.total("points")
        if run.failed:
            raise TilesFailed(run.failed, result)
        if after is not None:
            after(client, result, mon.sub(0.9, 1.0))
        return result
    finally:
        if own:
            close(client, local)


def _mosaic(path, rasters, nodata, mon):
    from .merge import write_mosaic

    rasters = [r for r in rasters if os.path.exists(r)]
    return write_mosaic(path, rasters, nodata, progress=mon)


def ground_tiles(inputs, folder: str, csf=None, tile_size: float = 0.0,
                 buffer: float = DEFAULT_BUFFER, cluster: ClusterParams = ClusterParams(),
                 dtm: Optional[str] = None, client=None, progress=None, is_cancelled=None,
                 log: Callable = None) -> TilesResult:
    """Ground classification (:func:`grove.core.ground.classify_cloud`) of an estate in tiles.

    Parameters
    ----------
    inputs : str, list or Catalog
        A folder, files, or a :class:`~.catalog.Catalog`.
    folder : str
        Output folder: one classified LAZ per tile (``<x>_<y>.laz``, the
        core's points only), ``dtm/<x>_<y>.tif`` with ``dtm``; resumable.
    csf : CSF
        Parameters of the cloth simulation (default ``CSF()``).
    tile_size : float
        Side of a tile (m); 0 = the largest that fits :data:`TILE_BUDGET`.
    buffer : float
        Buffer around each tile (m).
    cluster : ClusterParams
    dtm : str, optional
        The DTM mosaic (.vrt or .tif): the cloth at the centres of cells of
        the cloth resolution, snapped to multiples of it.
    client : distributed.Client, optional
    progress, is_cancelled, log : callable, optional

    Returns
    -------
    TilesResult
        ``extra``: ``ground``, ``offground``, ``excluded`` point counts.

    Raises
    ------
    TilesFailed
        Some tiles failed (named); the others are kept.
    """
    from ..ground import CSF

    mon = as_monitor(progress, is_cancelled)
    csf = csf or CSF()
    res = csf.cloth_resolution
    folder, catalog, units, tiling, tiles, sig = _prepare(
        "ground", inputs, folder, tile_size, buffer, 0.0, res, (res,), csf, mon.sub(0.0, 0.02))
    _manifest_check(folder, "ground", sig)
    anchor = _anchor(catalog, units)
    jobs = [GroundJob(tile=t, folder=folder, signature=signature_of(sig, t.name, bool(dtm)),
                      horizontal=units.horizontal, anchor=anchor, csf=csf, dtm=bool(dtm))
            for t in tiles]
    paths = [c.path for c in catalog.files] + [folder]

    def after(client, result, sub):
        if dtm:
            result.outputs["dtm"] = _mosaic(dtm, [tile_paths(folder, "ground", n)["dtm"]
                                                  for n in result.tiles], None, sub)

    result = _run("ground", jobs, tiles, tiling, folder, cluster, client, (0.0, res),
                  mon.sub(0.02, 1.0), log, paths, after if dtm else None, catalog.crs)
    result.outputs["clouds"] = [p for p in (tile_paths(folder, "ground", n)["cloud"] for n in result.tiles)
                                if os.path.exists(p)]
    result.extra.update(ground=result.total("ground"), offground=result.total("offground"),
                        excluded=result.total("excluded"))
    return result


def _finish_one(args):
    from .jobs import finish_occupancy

    return finish_occupancy(*args)


def orchard_map_tiles(inputs, folder: str, params=None, tile_size: float = 0.0,
                      buffer: float = DEFAULT_BUFFER, cluster: ClusterParams = ClusterParams(),
                      output: Optional[str] = None, counts: Optional[str] = None, ros=None,
                      client=None, progress=None, is_cancelled=None,
                      log: Callable = None) -> TilesResult:
    """The orchard map (:func:`grove.core.occupancy.orchard_map`) of an estate in tiles.

    Each tile counts ``n`` and ``k`` in its core's cells; the data-driven
    prior is then taken over the counts of every tile (it counts observed
    cells, cells with off-ground and cells with ground points, which add up
    over tiles), so the mosaic is the map one run over the whole estate
    would give where the buffer suffices.

    Parameters
    ----------
    inputs, folder, tile_size, buffer, cluster, client, progress, is_cancelled, log
        As :func:`ground_tiles`.
    params : OrchardMapParams
    output : str
        The occupancy mosaic (.vrt or .tif).
    counts : str, optional
        The counts mosaic (n, k, posterior std).
    ros : (free, occupied) or None
        Also write a ROS map per tile (``ros/<x>_<y>.yaml``).

    Returns
    -------
    TilesResult
        ``extra``: ``prior`` (BetaPrior), ``counted``, ``removed``, ``ground``, ``cells``.
    """
    from ..occupancy import PRIOR_DATA, OrchardMapParams, resolve_prior
    from ..occupancy.posterior import data_driven_prior_of_cells

    mon = as_monitor(progress, is_cancelled)
    params = params or OrchardMapParams()
    cells = (params.cell_size, params.coarse_resolution, params.fine_resolution)
    folder, catalog, units, tiling, tiles, sig = _prepare(
        "orchard", inputs, folder, tile_size, buffer, params.cell_size, params.fine_resolution,
        cells, params, mon.sub(0.0, 0.02))
    _manifest_check(folder, "orchard", sig)
    anchor = _anchor(catalog, units)
    jobs = [OrchardJob(tile=t, folder=folder, signature=signature_of(sig, t.name),
                       horizontal=units.horizontal, anchor=anchor, params=params) for t in tiles]
    paths = [c.path for c in catalog.files] + [folder]

    def after(client, result, sub):
        s = result.summaries.values()
        observed = sum(v.get("cells", 0) for v in s)
        if observed == 0:
            raise InputError("No map cell holds a point: every point was filtered out. Check the "
                             "height bounds and the classes.")
        if params.prior == PRIOR_DATA:
            # the data-driven prior counts cells, which add up over the tiles' cores:
            # C observed, C_o with off-ground, C_g with ground points
            prior = data_driven_prior_of_cells(observed, sum(v.get("c_off", 0) for v in s),
                                               sum(v.get("c_ground", 0) for v in s))
        else:
            prior = resolve_prior(params.prior, alpha=params.alpha, beta=params.beta)
        result.extra["prior"] = prior
        result.extra["cells"] = observed
        tasks = {f"finish-{n}": (_finish_one, (folder, n, prior, catalog.crs, units.horizontal,
                                               bool(counts), ros, params.neighbourhood_used))
                 for n in result.tiles}
        done, failed = run_tasks(client, tasks, cluster.retries, sub.sub(0.0, 0.6))
        if failed:
            raise TilesFailed({k[len("finish-"):]: v for k, v in failed.items()}, result)
        occ = [tile_paths(folder, "orchard", n)["occupancy"] for n in result.tiles]
        result.outputs["occupancy"] = _mosaic(output, occ, float("nan"), sub.sub(0.6, 0.8)) \
            if output else [p for p in occ if os.path.exists(p)]
        if counts:
            cnt = [tile_paths(folder, "orchard", n)["counts"] for n in result.tiles]
            result.outputs["counts"] = _mosaic(counts, cnt, float("nan"), sub.sub(0.8, 1.0))
        if ros is not None:
            result.outputs["ros"] = sorted(d["ros"] for d in done.values() if "ros" in d)

    result = _run("orchard", jobs, tiles, tiling, folder, cluster, client,
                  (params.cell_size, params.fine_resolution), mon.sub(0.02, 1.0), log, paths, after,
                  catalog.crs)
    result.extra.update(counted=result.total("counted"), removed=result.total("removed"),
                        ground=result.total("ground"), low_vegetation=result.total("low_vegetation"))
    return result


def palm_inventory_tiles(inputs, folder: str, params=None, model_path: Optional[str] = None,
                         tile_size: float = 0.0, buffer: float = DEFAULT_BUFFER,
                         cluster: ClusterParams = ClusterParams(), chm: Optional[str] = None,
                         client=None, progress=None, is_cancelled=None,
                         log: Callable = None) -> TilesResult:
    """The palm inventory (:func:`grove.core.trees.palm_inventory_cloud`) of an estate in tiles.

    A tree belongs to the tile whose core holds its top and keeps its whole
    crown from that tile (the buffer holds the rest of it), so each tree is
    counted once; :func:`.merge.iter_trees` gives the trees with ids unique
    across the estate.

    Parameters
    ----------
    inputs, folder, tile_size, buffer, cluster, client, progress, is_cancelled, log
        As :func:`ground_tiles`.
    params : PalmInventoryParams
    model_path : str, optional
        A trained classifier (:func:`grove.core.load_model`), read by each worker.
    chm : str, optional
        The canopy height mosaic (.vrt or .tif).

    Returns
    -------
    TilesResult
        ``extra``: ``trees`` (the count), ``ground_sources`` (set).
    """
    from ..trees import PalmInventoryParams

    mon = as_monitor(progress, is_cancelled)
    params = params or PalmInventoryParams()
    from ..trees.palms import ground_algorithm

    ground = params.ground if params.ground is not None else ground_algorithm(params.ground_method)
    # the ground's grid (the cloth, or the adaptive filter's cells) sets the buffer check
    csf_res = float(getattr(ground, "cloth_resolution", getattr(ground, "cell", 2.0)))
    cells = (params.resolution, params.voxel_size or params.resolution)
    model_sig = None
    if model_path:
        model_path = os.path.abspath(model_path)
        st = os.stat(model_path)
        model_sig = (model_path, st.st_size, st.st_mtime)
    folder, catalog, units, tiling, tiles, sig = _prepare(
        "palm", inputs, folder, tile_size, buffer, params.resolution, csf_res, cells,
        (params, model_sig), mon.sub(0.0, 0.02))
    _manifest_check(folder, "palm", sig)
    own = client is None
    local = None
    if own:
        client, local = connect(cluster, [c.path for c in catalog.files] + [folder]
                                + ([model_path] if model_path else []), log)
    try:
        return _palm_run(params, model_path, chm, folder, catalog, units, tiling, tiles, sig,
                         csf_res, cluster, client, mon, log)
    finally:
        if own:
            close(client, local)


def _canopies_ahead(client, tiles, fullest, job_of, retries, log):
    """Submit :func:`.jobs.run_canopy` for up to twice as many tiles as there are other workers,
    the fullest first; ``job_of(tile)`` makes a tile's job; tile name -> future."""
    import uuid

    from .jobs import run_canopy

    run_id = uuid.uuid4().hex[:8]
    n = 2 * (worker_count(client) - 1)
    rest = sorted((t for t in tiles if t.name != fullest.name), key=lambda t: -t.expected_points)[:n]
    ahead = {}
    for t in rest:
        ahead[t.name] = client.submit(run_canopy, job_of(t), key=f"grove-canopy-{t.name}-{run_id}",
                                      retries=retries, pure=False)
    if ahead and log is not None:
        log(f"Canopies of {len(ahead)} tile(s) computed while tile {fullest.name} sets the crown scale.")
    return ahead


def _palm_run(params, model_path, chm, folder, catalog, units, tiling, tiles, sig, csf_res,
              cluster, client, mon, log):
    ahead = {}                  # the canopies computed ahead (tile name -> future)
    try:
        return _palm_steps(params, model_path, chm, folder, catalog, units, tiling, tiles, sig,
                           csf_res, cluster, client, mon, log, ahead)
    except BaseException:
        client.cancel(list(ahead.values()))
        raise
    finally:
        for fut in ahead.values():
            fut.release()


def _palm_steps(params, model_path, chm, folder, catalog, units, tiling, tiles, sig, csf_res,
                cluster, client, mon, log, ahead):
    _check_memory("palm", tiles, tiling, worker_memory_limit(client), (params.resolution, csf_res))
    anchor = _anchor(catalog, units)

    def job_of(tile, params=params):
        return PalmJob(tile=tile, folder=folder, signature=signature_of(sig, tile.name, bool(chm)),
                       horizontal=units.horizontal, anchor=anchor, params=params,
                       model_path=model_path, chm=bool(chm))

    first = {}
    given = params.pouring.crown_scale
    # a given crown scale still leaves the smoothing to choose (NaN): the fullest tile chooses it
    # for every tile, as it estimates the scale when none is given
    estimated = params.pouring.automatic and bool(tiles) and (
        given is None or (bool(params.pouring.smoothing_choices) and params.pouring.smoothing_window == 0
                          and not math.isfinite(given.smoothing_scale)))
    if estimated:
        # one crown scale for the estate, so that the smoothing and the windows agree on both
        # sides of every seam: the fullest tile runs first, on its own estimate (its canopy
        # height model, buffer included), and hands that estimate to every other tile; it is
        # kept in the output folder, so that a rerun of the same run does not estimate it again
        from dataclasses import replace

        from ..trees.pouring import CrownScale
        from .jobs import run_job

        marker = os.path.join(folder, MARKERS, "crown_scale.json")
        kept = done_summary(marker, sig)
        fullest = max(tiles, key=lambda t: t.expected_points)
        fields = None
        if kept is not None:
            fields = kept.get("crown_scale")
        else:
            job = job_of(fullest)
            # meanwhile the other workers compute the canopies of the next fullest tiles (the
            # canopy does not depend on the crown scale); their tiles' jobs find them kept. They
            # are submitted after the fullest tile's job, which so takes the first free worker.

            def canopies_ahead():
                ahead.update(_canopies_ahead(client, tiles, fullest, job_of, cluster.retries, log))

            results, failed = run_tasks(client, {fullest.name: (run_job, job)}, cluster.retries,
                                        mon.sub(0.0, 0.1), on_submit=canopies_ahead)
            summary = results.get(fullest.name)
            if summary is None:                   # it runs again below, and is reported there
                if log is not None:
                    log(f"Tile {fullest.name} failed before the others ({failed.get(fullest.name)}); "
                        "every tile estimates its own crown scale.")
            else:
                if not summary.get("skipped"):    # run now, not kept from an interrupted run
                    first[fullest.name] = summary
                fields = summary.get("crown_scale")
                write_marker(marker, sig, {"crown_scale": fields})
                if log is not None:
                    log(f"Tile {fullest.name} done first: it sets the estate's crown scale.")
        scale = CrownScale.from_dict(fields) if fields else None
        mon.report(0.1)
        if scale is not None:
            params = replace(params, pouring=replace(params.pouring, crown_scale=scale))
            if log is not None:
                chosen = (f", smoothing {scale.smoothing_scale:g} crown spacings"
                          if math.isfinite(scale.smoothing_scale) else "")
                log(f"crown spacing {scale.spacing:.2f} m{chosen} ("
                    + ("kept from the first run" if kept is not None else
                       f"estimated on tile {fullest.name}") + "), used by every tile")
    jobs = [job_of(t, params) for t in tiles if t.name not in first]
    paths = [c.path for c in catalog.files] + [folder] + ([model_path] if model_path else [])

    def after(client, result, sub):
        if chm:
            from ..io.raster import HEIGHT_NODATA

            result.outputs["chm"] = _mosaic(chm, [tile_paths(folder, "palm", n)["chm"]
                                                  for n in result.tiles], HEIGHT_NODATA, sub)

    result = _run("palm", jobs, tiles, tiling, folder, cluster, client, (params.resolution, csf_res),
                  mon.sub(0.1 if estimated else 0.02, 1.0), log, paths, after if chm else None,
                  catalog.crs, first=first, waits=ahead)
    result.extra["trees"] = result.total("trees")
    result.extra["gap_tops"] = result.total("gap_tops")
    result.extra["crown_scale"] = params.pouring.crown_scale
    checked = [(v.get("terrain_checked"), v.get("read", 0)) for v in result.summaries.values()
               if v.get("terrain_checked") is not None]
    if checked:
        share = sum(c * n for c, n in checked) / max(sum(n for _, n in checked), 1)
        result.extra["terrain_checked"] = share
        result.extra["terrain_dropped"] = result.total("terrain_dropped")
        if log is not None and (share > 0.01 or result.extra["terrain_dropped"]):
            log(f"The cloth lay more than 1 m below the checked terrain on {share:.0%} of the tiles' "
                "area (steep slopes): the palm heights and the canopy height mosaic are measured "
                f"against the checked terrain ({result.extra['terrain_dropped']} tops below the "
                "minimum height on it were dropped).")
    result.extra["ground_sources"] = sorted({s.get("ground_source") for s in result.summaries.values()
                                             if s.get("ground_source")})
    return result
