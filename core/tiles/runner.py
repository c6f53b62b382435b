"""Running tile jobs on Dask (``dask.distributed``): local cores or an existing cluster.

:func:`connect` gives a ``distributed.Client``: of a ``LocalCluster`` of
``workers`` processes with one thread each (the user's own cores; the
default), or of the scheduler at ``scheduler`` (``tcp://host:8786``).
Before any work it checks that every worker imports the same
``grove.core`` and sees the input files and the output folder (a cluster
needs a shared file system mounted at the same paths).

:func:`run_jobs` submits one task per tile and gathers the results as
they complete (progress per tile; cancelling cancels the futures).  A
tile whose task raises is retried once (``retries``); a tile whose worker
dies is given to another worker by the scheduler (up to its
``allowed-failures``).  A tile that still fails is reported by name with
its reason; the other tiles' results are kept.  Jobs write a marker when
their outputs are complete, so a rerun on the same output folder skips
the finished tiles (:func:`grove.core.tiles.jobs.done_summary`).
"""

from __future__ import annotations

import logging
import os
import sys
import time
import uuid
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence

from ..errors import CancelledError, InputError
from ..progress import as_monitor

__all__ = ["ClusterParams", "RunResult", "connect", "run_jobs", "worker_memory_limit",
           "DASK_HINT", "dask_available", "python_executable"]

#: how to get Dask when it is missing
DASK_HINT = ("Processing in tiles needs the Python packages 'dask' and 'distributed'. Install them "
             "into QGIS's Python with 'python3 -m pip install dask distributed' (on Windows in the "
             "OSGeo4W Shell), then restart QGIS.")


def dask_available() -> bool:
    """Whether ``dask.distributed`` can be imported."""
    try:
        import distributed  # noqa: F401
    except Exception:
        return False
    return True


@dataclass(frozen=True)
class ClusterParams:
    """Where the tiles run.

    Attributes
    ----------
    workers : int
        Worker processes of the local cluster (one thread each); 0 = the
        number of cores.  Ignored with ``scheduler``.
    scheduler : str
        Address of a running Dask scheduler, e.g. ``tcp://scheduler.example.org:8786``;
        empty = a local cluster on this machine.
    memory_limit : float
        Memory each local worker may use, bytes; 0 = the machine's memory
        shared by the workers (Dask's ``'auto'``).
    retries : int
        Times a failing tile is tried again (default 1).
    connect_timeout : float
        Seconds to wait for the scheduler at ``scheduler`` (default 20).
    """

    workers: int = 0
    scheduler: str = ""
    memory_limit: float = 0.0
    retries: int = 1
    connect_timeout: float = 20.0

    def __post_init__(self):
        if int(self.workers) != self.workers or self.workers < 0:
            raise InputError(f"WORKERS must be a whole number, 0 (all cores) or more (got {self.workers}).")
        object.__setattr__(self, "workers", int(self.workers))
        if not (self.connect_timeout > 0):
            raise InputError(f"The scheduler timeout must be a positive number of seconds (got "
                             f"{self.connect_timeout}).")
        s = (self.scheduler or "").strip()
        if s and "://" not in s:
            s = "tcp://" + s
        object.__setattr__(self, "scheduler", s)
        if self.memory_limit < 0:
            raise InputError("The memory limit per worker must be 0 (automatic) or more bytes.")
        if self.retries < 0:
            raise InputError("The number of retries must be 0 or more.")

    @property
    def n_workers(self) -> int:
        return self.workers or max(1, os.cpu_count() or 1)


@dataclass
class RunResult:
    """What :func:`run_jobs` did.

    Attributes
    ----------
    summaries : dict
        Tile name -> the job's summary (finished and skipped tiles).
    failed : dict
        Tile name -> why it failed (after its retry).
    skipped : list of str
        Tiles done by an earlier run (not run again).
    seconds : float
    """

    summaries: Dict[str, dict] = field(default_factory=dict)
    failed: Dict[str, str] = field(default_factory=dict)
    skipped: List[str] = field(default_factory=list)
    seconds: float = 0.0


_PYTHON = []


def _same_python(path: str) -> bool:
    """Whether ``path`` runs this Python: the same version and the same standard library."""
    import subprocess

    if not (path and os.path.isfile(path) and os.access(path, os.X_OK)):
        return False
    try:
        out = subprocess.run([path, "-c", "import os, sys; print(sys.version); "
                              "print(os.path.dirname(os.__file__))"],
                             capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.SubprocessError):
        return False
    lines = out.stdout.strip().splitlines()
    here = [sys.version.strip(), os.path.dirname(os.__file__)]
    return len(lines) >= 2 and lines[0].strip() == here[0] and \
        os.path.normcase(os.path.realpath(lines[-1].strip())) == os.path.normcase(os.path.realpath(here[1]))


def python_executable() -> Optional[str]:
    """The Python interpreter for worker processes when ``sys.executable`` is not this Python.

    Inside QGIS ``sys.executable`` is the QGIS program or whatever
    ``python3`` comes first on the PATH (an embedded interpreter guesses),
    which would start QGIS, or another Python, for every worker; this finds
    the interpreter whose standard library QGIS embeds (beside
    ``os.__file__``), checked to be the same version.  Returns None when
    ``sys.executable`` is right (checked once per process).
    """
    if _PYTHON:
        return _PYTHON[0]
    found = None
    if not _same_python(sys.executable):
        v = sys.version_info
        stdlib = os.path.dirname(os.__file__)             # <prefix>/lib/python3.x or <prefix>\Lib
        prefixes = [os.path.dirname(os.path.dirname(stdlib)), os.path.dirname(stdlib),
                    sys.base_exec_prefix, sys.exec_prefix, sys.prefix]
        names = [f"python{v.major}.{v.minor}", f"python{v.major}", "python"]
        candidates = []
        for prefix in prefixes:
            for folder in (os.path.join(prefix, "bin"), prefix):
                for name in names:
                    for suffix in ("", ".exe"):
                        path = os.path.join(folder, name + suffix)
                        if path not in candidates:
                            candidates.append(path)
        found = next((p for p in candidates if _same_python(p)), None)
    _PYTHON.append(found)
    return found


def _grove_root() -> str:
    """The folder holding the ``grove`` package (what workers need on their path)."""
    here = os.path.dirname(os.path.abspath(__file__))          # .../grove/core/tiles
    return os.path.dirname(os.path.dirname(os.path.dirname(here)))


def _core_version() -> str:
    """``grove.core.__version__`` (the package is imported: this module is part of it)."""
    return getattr(sys.modules[__name__.rsplit(".", 2)[0]], "__version__", "")


def _probe(paths):
    """Run on each worker: Grove's version, and which of ``paths`` it cannot see."""
    return {"version": _core_version(), "missing": [p for p in paths if not os.path.exists(p)],
            "python": sys.version.split()[0]}


def connect(cluster: ClusterParams, check_paths: Sequence[str] = (), log: Callable = None):
    """A ``distributed.Client`` for ``cluster``, its workers checked.

    Parameters
    ----------
    cluster : ClusterParams
    check_paths : sequence of str
        Paths every worker must see (the inputs, the output folder).
    log : callable, optional
        Receives one line of text about the cluster.

    Returns
    -------
    (client, local_cluster or None)
        Close both when done (:func:`close`).

    Raises
    ------
    InputError
        Dask missing, the scheduler unreachable, a worker without
        ``grove.core`` or not seeing the files.
    """
    if not dask_available():
        raise InputError(DASK_HINT)
    import dask
    from distributed import Client, LocalCluster

    local = None
    if cluster.scheduler:
        try:
            client = Client(cluster.scheduler, timeout=f"{cluster.connect_timeout:g}s")
        except Exception as exc:
            raise InputError(
                f"The Dask scheduler at '{cluster.scheduler}' could not be reached ({exc}). Check "
                "the address (tcp://host:8786), that 'dask scheduler' runs there and that this "
                "computer may connect to it; leave SCHEDULER empty to use this computer's "
                "cores.") from exc
        try:
            client.wait_for_workers(1, timeout=60)
        except Exception as exc:
            client.close()
            raise InputError(f"The Dask scheduler at '{cluster.scheduler}' has no worker. Start "
                             "workers with 'dask worker <address>' first.") from exc
    else:
        exe = python_executable()
        if exe:
            import multiprocessing

            multiprocessing.set_executable(exe)
        root = _grove_root()
        # spawned workers get this process's sys.path; PYTHONPATH covers any other start method
        env_path = os.environ.get("PYTHONPATH", "")
        if root not in env_path.split(os.pathsep):
            os.environ["PYTHONPATH"] = root + (os.pathsep + env_path if env_path else "")
        kwargs = {"memory_limit": int(cluster.memory_limit) if cluster.memory_limit else "auto",
                  # the compiled kernels' threads: the cores shared by the workers, not each all
                  "env": {"NUMBA_NUM_THREADS": str(max(1, (os.cpu_count() or 1) // cluster.n_workers))}}
        # without Dask's MALLOC_TRIM_THRESHOLD_=65536: see jobs.keep_large_arrays_mapped
        environ = {k: v for k, v in (dask.config.get("distributed.nanny.pre-spawn-environ",
                                                     None) or {}).items()
                   if k != "MALLOC_TRIM_THRESHOLD_"}
        with dask.config.set({"distributed.worker.daemon": False,
                              "distributed.admin.system-monitor.gil.enabled": False,
                              "distributed.nanny.pre-spawn-environ": environ}):
            try:
                local = LocalCluster(n_workers=cluster.n_workers, threads_per_worker=1,
                                     processes=True, dashboard_address=":0",
                                     silence_logs=logging.ERROR, **kwargs)
                client = Client(local)
            except Exception as exc:
                if local is not None:
                    local.close()
                raise InputError(f"The local Dask cluster could not be started ({exc}).") from exc
    try:
        probes = client.run(_probe, list(check_paths))
    except Exception as exc:
        close(client, local)
        raise InputError(
            "The Dask workers cannot import Grove's core (grove.core): " + str(exc) + ". Every "
            "worker needs it: put the folder holding the 'grove' plugin folder on the workers' "
            "PYTHONPATH (e.g. PYTHONPATH=/path/to/plugins dask worker tcp://...), and install "
            "numpy, scipy, laspy, lazrs and numba there (see docs/guide_large_areas.md).") from exc
    version = _core_version()
    for worker, info in probes.items():
        if info["version"] != version:
            close(client, local)
            raise InputError(f"The Dask worker {worker} has Grove {info['version']}, this QGIS has "
                             f"{version}. Install the same Grove on every worker.")
        if info["missing"]:
            close(client, local)
            raise InputError(
                f"The Dask worker {worker} cannot see '{info['missing'][0]}'. With a cluster, the "
                "inputs and the output folder must be on a file system every worker mounts at "
                "the same path.")
    if log is not None:
        where = cluster.scheduler or "this computer"
        log(f"Dask: {len(probes)} worker(s) on {where}, "
            f"{worker_memory_limit(client) / 1024 ** 3:.1f} GiB each.")
    return client, local


def close(client, local) -> None:
    """Close a client and the local cluster it was given by :func:`connect`."""
    try:
        client.close()
    except Exception:  # pragma: no cover
        pass
    if local is not None:
        try:
            local.close()
        except Exception:  # pragma: no cover
            pass


def worker_memory_limit(client) -> float:
    """The smallest memory limit of the client's workers, bytes (``inf`` when unlimited)."""
    info = client.scheduler_info(n_workers=-1) if _takes_n_workers(client) else client.scheduler_info()
    limits = [w.get("memory_limit") or 0 for w in info.get("workers", {}).values()]
    limits = [v for v in limits if v]
    return float(min(limits)) if limits else float("inf")


def worker_count(client) -> int:
    """The number of the client's workers (at least 1)."""
    info = client.scheduler_info(n_workers=-1) if _takes_n_workers(client) else client.scheduler_info()
    return max(len(info.get("workers", {})), 1)


def _takes_n_workers(client) -> bool:
    import inspect

    try:
        return "n_workers" in inspect.signature(client.scheduler_info).parameters
    except (TypeError, ValueError):  # pragma: no cover
        return False


def _reason(exc) -> str:
    name = type(exc).__name__
    if name == "KilledWorker":
        return ("its worker died while running it, on every try (out of memory? use a smaller "
                "TILE_SIZE or fewer WORKERS)")
    text = str(exc).strip() or name
    return text if name in ("InputError", "MemoryBudgetError", "GroveError") else f"{name}: {text}"


def run_tasks(client, tasks: Dict[str, tuple], retries: int = 1, progress=None, is_cancelled=None,
              on_result: Callable = None, on_submit: Callable = None):
    """Submit ``{name: (function, argument, *after)}`` and gather them as they complete.

    ``after`` are futures the task waits for (their results are passed on); a
    task that fails because one of them failed (its worker died) runs once
    more without them.  ``on_submit()`` is called once all are submitted
    (to queue other work behind them).

    Returns
    -------
    (results, failed) : dict, dict
        Name -> the function's result, name -> the reason it failed.
    """
    from distributed import wait

    mon = as_monitor(progress, is_cancelled)
    run_id = uuid.uuid4().hex[:8]
    futures, plain, waits = {}, {}, {}
    for name, (func, arg, *after) in tasks.items():
        fut = client.submit(func, arg, *after, key=f"grove-{name}-{run_id}", retries=retries, pure=False)
        futures[fut] = name
        if after:
            waits[fut], plain[name] = after, (func, arg)
    if on_submit is not None:
        on_submit()
    results, failed = {}, {}
    pending = set(futures)
    total = max(len(futures), 1)
    try:
        while pending:
            if mon.cancelled():
                raise CancelledError.of("cancelled")
            try:
                done, pending = wait(list(pending), timeout=0.2, return_when="FIRST_COMPLETED")
            except TimeoutError:        # nothing finished within the timeout
                continue
            pending = set(pending)
            for fut in done:
                name = futures[fut]
                if fut.status == "finished":
                    results[name] = fut.result()
                    if on_result is not None:
                        on_result(name, results[name])
                elif fut.status == "cancelled":
                    failed[name] = "cancelled"
                elif fut in waits and any(getattr(w, "status", "") == "error" for w in waits[fut]):
                    # what it waited for failed, not the task: once more on its own
                    func, arg = plain.pop(name)
                    del waits[fut]
                    again = client.submit(func, arg, key=f"grove-{name}-{run_id}-again",
                                          retries=retries, pure=False)
                    futures[again] = name
                    pending.add(again)
                else:
                    failed[name] = _reason(fut.exception())
                    if on_result is not None:
                        on_result(name, None)
            mon.report((len(results) + len(failed)) / total)
    except BaseException:
        client.cancel(list(futures))
        raise
    finally:
        for fut in futures:
            fut.release()
    return results, failed


def run_jobs(jobs: Sequence, cluster: ClusterParams = ClusterParams(), client=None, progress=None,
             is_cancelled=None, log: Callable = None, check_paths: Sequence[str] = (),
             done_before: int = 0, waits: Optional[Dict[str, object]] = None) -> RunResult:
    """Run tile jobs (:mod:`.jobs`) on Dask; finished tiles of an earlier run are skipped.

    Parameters
    ----------
    jobs : sequence of GroundJob, OrchardJob or PalmJob
    cluster : ClusterParams
        Used when ``client`` is None.
    client : distributed.Client, optional
        An existing client (its cluster is left running).
    progress, is_cancelled : callable, optional
        Progress per tile.
    log : callable, optional
        Receives lines of text (tiles done, failed).
    done_before : int
        Tiles of the same run finished before these jobs (counted in the log's
        "Tile ... done (k of n)").
    waits : dict, optional
        Tile name -> a future its job waits for (the palm tiles' canopies,
        :func:`.jobs.run_canopy`).

    Returns
    -------
    RunResult
    """
    from .jobs import done_summary, run_job

    mon = as_monitor(progress, is_cancelled)
    t0 = time.perf_counter()
    result = RunResult()
    todo = []
    for job in jobs:
        summary = done_summary(job.paths["marker"], job.signature)
        if summary is not None:
            result.summaries[job.tile.name] = dict(summary, tile=job.tile.name, skipped=True)
            result.skipped.append(job.tile.name)
        else:
            todo.append(job)
    if result.skipped and log is not None:
        log(f"{len(result.skipped)} tile(s) were finished by an earlier run and are kept.")
    if not todo:
        result.seconds = time.perf_counter() - t0
        return result
    own = client is None
    local = None
    if own:
        client, local = connect(cluster, check_paths, log)
    try:
        index_dir = os.path.join(todo[0].folder, ".grove-tiles", "index")
        bad_files = _index_files(client, todo, index_dir, cluster.retries, mon.sub(0.0, 0.1), log)
        tasks = {}
        for job in todo:
            bad = [f for f in job.tile.files if f.path in bad_files]
            if bad:
                result.failed[job.tile.name] = (f"the input file '{bad[0].path}' could not be read: "
                                                f"{bad_files[bad[0].path]}")
                continue
            wait_for = (waits or {}).get(job.tile.name)
            tasks[job.tile.name] = (run_job, job) if wait_for is None else (run_job, job, wait_for)
        n = len(tasks) + done_before
        count = [done_before]

        def tell(name, res):
            count[0] += 1
            if log is not None and res is not None:
                log(f"Tile {name} done ({count[0]} of {n}).")

        done, failed = run_tasks(client, tasks, cluster.retries, mon.sub(0.1, 1.0), on_result=tell)
        result.summaries.update(done)
        result.failed.update(failed)
    finally:
        if own:
            close(client, local)
    if log is not None:
        for name, why in result.failed.items():
            log(f"Tile {name} failed: {why}")
    result.seconds = time.perf_counter() - t0
    return result


def _index_one(args):
    from .reading import ensure_block_index

    f, index_dir = args
    ensure_block_index(f, index_dir)
    return f.path


def _index_files(client, jobs, index_dir, retries, mon, log) -> Dict[str, str]:
    """Make the block indexes of the files tiles read only in part; ``{path: reason}`` of bad files."""
    from .reading import _index_path

    need = {}
    for job in jobs:
        x0, y0, x1, y1 = job.buffered_crs
        for f in job.tile.files:
            if f.copc or f.path in need:
                continue
            if f.mins[0] >= x0 and f.maxs[0] <= x1 and f.mins[1] >= y0 and f.maxs[1] <= y1:
                continue
            if os.path.exists(_index_path(index_dir, f)):
                continue
            need[f.path] = f
    if not need:
        mon.report(1.0)
        return {}
    if log is not None:
        log(f"Indexing {len(need)} file(s) (the blocks that tiles read from their neighbours).")
    tasks = {f"index-{i}": (_index_one, (f, index_dir)) for i, f in enumerate(need.values())}
    names = {f"index-{i}": f.path for i, f in enumerate(need.values())}
    _done, failed = run_tasks(client, tasks, retries, mon)
    return {names[k]: v for k, v in failed.items()}
