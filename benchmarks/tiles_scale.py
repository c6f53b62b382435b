#!/usr/bin/env python3
"""Whole estates in tiles: throughput, memory and overhead against the single-cloud algorithm.

1. **Estate**: a generated plantation (``grove.synthetic``) of ``--points``
   points in ``--files`` LAZ files, streamed tile by tile (each file one
   generator tile, so the layout is continuous across the files and memory
   stays bounded); generated once and reused (``estate/complete.json``).
2. **Single cloud**: the single-cloud verb (``palm_inventory_cloud`` /
   ``classify_cloud`` / ``orchard_map_file``) on the core of the estate's
   fullest tile, in a subprocess (three runs timed after a warm-up that compiles
   the kernels; peak RSS from ``wait4``), before and after the tiled run: the
   reference is the median of the six, and their range is reported (on a
   shared machine one run of a few seconds varied 1.8× between runs).
3. **Tiled**: the tiled workflow over the whole estate on a LocalCluster of
   ``--workers`` workers (one thread each), default tile size and buffer:
   wall time, points per second per worker, the peak RSS of every worker,
   the points read per point owned (buffer re-reads), the per-tile times.
4. **Projection** for 10^9 and 10^10 points on N workers from the measured
   per-worker throughput (tiles are independent; the file system is assumed
   not to be the bottleneck).

Usage::

    nice -n 10 .venv/bin/python benchmarks/tiles_scale.py                      # 300M points, 36 files
    .venv/bin/python benchmarks/tiles_scale.py --points 2e7 --files 16          # a quick look
    .venv/bin/python benchmarks/tiles_scale.py --workflow ground --generate-only

Results: a Markdown table on stdout and ``<folder>/tiles_scale_<workflow>.json``.
"""

import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

SINGLE = r"""
import json, os, resource, sys, time
from grove import core
from grove.core import ground, occupancy, trees
path, workflow = {path!r}, {workflow!r}
def run():
    t = time.perf_counter()
    if workflow == "palm":
        cloud = core.read_cloud(path, coordinates_only=True)     # as grove:palminventory reads
        n = cloud.n
        trees.palm_inventory_cloud(cloud, trees.PalmInventoryParams())
    elif workflow == "ground":
        cloud = core.read_cloud(path)
        n = cloud.n
        ground.classify_cloud(cloud, core.CSF())
    else:
        res, _ = occupancy.orchard_map_file(path, occupancy.OrchardMapParams())
        n = int(res.counted.size)
    return n, time.perf_counter() - t
run()                      # warm-up: compiles the kernels
runs = [run() for _ in range(3)]
n, seconds = runs[0][0], sorted(r[1] for r in runs)[1]
print(json.dumps({{"points": n, "seconds": seconds, "all": [r[1] for r in runs],
                  "maxrss": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024}}))
"""


def generate(folder, points, files, density, seed, workflow):
    """The estate's LAZ files (skipped when complete); returns their paths."""
    from grove.synthetic import (
        OrchardScene,
        PlantationScene,
        iter_orchard_tiles,
        iter_plantation_tiles,
        write_scene_las,
    )

    done = os.path.join(folder, "complete.json")
    if os.path.exists(done):
        with open(done) as fh:
            info = json.load(fh)
        if info.get("points_asked") == points and info.get("files_asked") == files:
            return info
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    side = math.sqrt(points / density)
    n = max(1, int(math.ceil(math.sqrt(files))))
    size = side / n
    if workflow == "orchard":
        params = OrchardScene(size_x=side, size_y=side, density=density)
        chunks = iter_orchard_tiles(params, seed, tile_size=size)
    else:
        params = PlantationScene(size_x=side, size_y=side, density=density)
        chunks = iter_plantation_tiles(params, seed, tile_size=size)
    t0 = time.perf_counter()
    written, total = [], 0
    for k, chunk in enumerate(chunks):
        path = os.path.join(folder, f"estate_{k:03d}.laz")
        write_scene_las(chunk, path)
        written.append(path)
        total += len(chunk)
        print(f"  generated {path} ({len(chunk):,} points, {total:,} so far, "
              f"{time.perf_counter() - t0:.0f} s)", flush=True)
    info = {"points_asked": points, "files_asked": files, "points": total, "files": len(written),
            "side_m": side, "file_m": size, "density": density, "seconds": time.perf_counter() - t0}
    with open(done, "w") as fh:
        json.dump(info, fh)
    return info


def single_cloud(path, workflow, workers):
    """The single-cloud verb on ``path`` in a subprocess with a worker's threads.

    A local worker has one thread, ``NUMBA_NUM_THREADS`` = cores / workers for the
    compiled kernels and one BLAS thread (Dask's worker environment); the reference gets
    the same, so "per worker / single" compares like with like.
    """
    code = SINGLE.format(path=path, workflow=workflow)
    threads = str(max(1, (os.cpu_count() or 1) // workers))
    env = dict(os.environ, NUMBA_NUM_THREADS=threads, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1",
               OPENBLAS_NUM_THREADS="1")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    if proc.returncode:
        raise RuntimeError(proc.stderr[-3000:])
    return json.loads(proc.stdout.strip().splitlines()[-1])


def one_tile(estate, folder, workflow, tile_size, buffer):
    """The points of the core of the estate's fullest tile (default tiling) as a LAZ file.

    The fullest, not the middle one: with tiles aligned to multiples of the tile size,
    the middle tile of the list can be a thin edge tile, whose few points make the
    single-cloud rate unrepresentative.
    """
    from grove.core import occupancy, trees, write_cloud
    from grove.core.tiles import DEFAULT_BUFFER, Tiling, auto_tile_size, make_tiles, read_box, read_catalog

    cat = read_catalog(estate)
    buffer = DEFAULT_BUFFER if buffer is None else buffer
    if workflow == "palm":
        p = trees.PalmInventoryParams()
        cells, quantum = (p.resolution, 2.0), (p.resolution, p.voxel_size)
    elif workflow == "ground":
        cells, quantum = (0.0, 2.0), (2.0,)
    else:
        p = occupancy.OrchardMapParams()
        cells, quantum = (p.cell_size, p.fine_resolution), (p.cell_size, p.coarse_resolution, p.fine_resolution)
    size = tile_size or auto_tile_size(workflow, cat.density, buffer, cells, quantum)
    tiles = make_tiles(cat, Tiling(size, buffer, quantum))
    mid = max(tiles, key=lambda t: t.expected_points)
    path = os.path.join(folder, f"one_tile_{workflow}_{size:g}m_{buffer:g}m.laz")  # per tiling
    if not os.path.exists(path):
        write_cloud(read_box(mid.files, mid.core), path)
    return path


def _maxrss():
    import resource as r

    return r.getrusage(r.RUSAGE_SELF).ru_maxrss * 1024


def tiled(estate, out, workflow, workers, tile_size, buffer):
    from grove.core import tiles
    from grove.core.tiles.runner import close

    client, local = tiles.connect(tiles.ClusterParams(workers=workers))
    try:
        limit = tiles.runner.worker_memory_limit(client)
        t0 = time.perf_counter()
        kw = dict(tile_size=tile_size, client=client, log=lambda s: print("  " + s, flush=True))
        if buffer is not None:
            kw["buffer"] = buffer
        if workflow == "palm":
            res = tiles.palm_inventory_tiles(estate, out, **kw)
        elif workflow == "ground":
            res = tiles.ground_tiles(estate, out, **kw)
        else:
            res = tiles.orchard_map_tiles(estate, out, output=os.path.join(out, "occupancy.vrt"), **kw)
        wall = time.perf_counter() - t0
        rss = client.run(_maxrss)
    finally:
        close(client, local)
    s = list(res.summaries.values())
    return {"wall": wall, "tiles": len(res.tiles), "tile_size": res.tile_size, "buffer": res.buffer,
            "points": res.points, "read": sum(v.get("read", 0) for v in s),
            "job_seconds": sum(v.get("seconds", 0) for v in s),
            "tile_seconds_max": max(v.get("seconds", 0) for v in s),
            "tile_points_max": max(v.get("read", 0) for v in s),
            "worker_maxrss": sorted(rss.values()), "worker_limit": limit, "extra": {
                k: v for k, v in res.extra.items() if isinstance(v, (int, float, str, list))}}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--points", type=float, default=3e8)
    ap.add_argument("--files", type=int, default=36)
    ap.add_argument("--density", type=float, default=200.0, help="points per m² (default 200)")
    ap.add_argument("--workflow", choices=("palm", "ground", "orchard"), default="palm")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--tile-size", type=float, default=0.0, help="0 = automatic (the default)")
    ap.add_argument("--buffer", type=float, default=None, help="default: the workflow's default")
    ap.add_argument("--folder", default="/tmp/grove-tiles-scale")
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--generate-only", action="store_true")
    ap.add_argument("--skip-single", action="store_true")
    args = ap.parse_args()

    estate = os.path.join(args.folder, f"estate_{args.workflow if args.workflow == 'orchard' else 'palm'}")
    print(f"Estate: {args.points:,.0f} points in {args.files} files at {args.density:g} points/m²")
    gen = generate(estate, int(args.points), args.files, args.density, args.seed, args.workflow)
    print(f"  {gen['points']:,} points in {gen['files']} files of {gen['file_m']:.0f} m "
          f"({gen['seconds']:.0f} s to generate)")
    if args.generate_only:
        return
    single = None
    if not args.skip_single:
        middle = one_tile(estate, args.folder, args.workflow, args.tile_size, args.buffer)
        print(f"Single cloud: {args.workflow} on the core of one tile ({os.path.basename(middle)})")
        single = single_cloud(middle, args.workflow, args.workers)
        print(f"  {single['points']:,} points in {single['seconds']:.1f} s, peak "
              f"{single['maxrss'] / 1024 ** 3:.2f} GiB")
    out = os.path.join(args.folder, f"out_{args.workflow}")
    shutil.rmtree(out, ignore_errors=True)
    print(f"Tiled: {args.workflow} on {args.workers} workers")
    run = tiled(estate, out, args.workflow, args.workers, args.tile_size, args.buffer)
    if single:
        after = single_cloud(middle, args.workflow, args.workers)
        times = sorted(single["all"] + after["all"])
        single = dict(single, seconds=0.5 * (times[2] + times[3]), all=times,
                      maxrss=max(single["maxrss"], after["maxrss"]))
        print(f"  single cloud after the tiled run: {', '.join(f'{t:.1f}' for t in after['all'])} s")
    tp_worker = run["points"] / run["wall"] / args.workers
    tp_jobs = run["points"] / run["job_seconds"]
    load = os.getloadavg()
    report = {"workflow": args.workflow, "estate": gen, "single": single, "tiled": run,
              "throughput_per_worker": tp_worker, "throughput_in_jobs": tp_jobs,
              "read_per_point": run["read"] / max(run["points"], 1), "loadavg": load,
              "cpus": os.cpu_count()}
    if single:
        report["single_throughput"] = single["points"] / single["seconds"]
        report["ratio"] = tp_worker / report["single_throughput"]
        # the work a worker does: points read (buffer included) per second of its jobs
        report["ratio_read"] = run["read"] / run["job_seconds"] / report["single_throughput"]
    proj = {}
    for total in (1e9, 1e10):
        for workers in (2, 8, 32, 128):
            proj[f"{total:.0e} points, {workers} workers"] = total / (tp_worker * workers) / 3600
    report["projection_hours"] = proj
    with open(os.path.join(args.folder, f"tiles_scale_{args.workflow}.json"), "w") as fh:
        json.dump(report, fh, indent=1)

    gib = 1024 ** 3
    print()
    print(f"| {args.workflow} | value |")
    print("|---|---|")
    print(f"| estate | {gen['points']:,} points, {gen['files']} files, {gen['side_m']:.0f} m square |")
    print(f"| tiles | {run['tiles']} of {run['tile_size']:g} m, buffer {run['buffer']:g} m |")
    print(f"| wall time ({args.workers} workers) | {run['wall']:.0f} s |")
    print(f"| throughput per worker | {tp_worker:,.0f} points/s (in the jobs {tp_jobs:,.0f}) |")
    if single:
        fast, slow = (single["points"] / t for t in (single["all"][0], single["all"][-1]))
        print(f"| single cloud ({single['points']:,} points) | {report['single_throughput']:,.0f} points/s "
              f"(median of 6, range {slow:,.0f}-{fast:,.0f}), peak {single['maxrss'] / gib:.2f} GiB |")
        print(f"| per worker / single | {report['ratio']:.0%} |")
        print(f"| in the jobs, per point read / single | {report['ratio_read']:.0%} |")
    print(f"| points read per point kept (buffer) | {report['read_per_point']:.2f} |")
    print(f"| peak RSS per worker | {', '.join(f'{v / gib:.2f}' for v in run['worker_maxrss'])} GiB "
          f"(largest tile {run['tile_points_max']:,} points, {run['tile_seconds_max']:.0f} s) |")
    print(f"| load average during the run | {load[0]:.1f} on {os.cpu_count()} cores |")
    for k, v in proj.items():
        print(f"| projected: {k} | {v:.1f} h |")


if __name__ == "__main__":
    main()
