"""Progress and cancellation plumbing shared by all core functions.

Core functions that take time accept two optional keyword arguments:

``progress``
    ``Callable[[float], None]`` called with a percentage in ``[0, 100]``.
``is_cancelled``
    ``Callable[[], bool]``; when it returns ``True`` the function raises
    :class:`~grove.core.CancelledError` at its next check point (checked at
    least every few hundred milliseconds of work).

:class:`Monitor` bundles the two and maps sub-steps onto ranges of the
overall percentage, so that nested steps report one monotonic progress.
"""

from __future__ import annotations

from typing import Callable, Optional

from .errors import CancelledError

ProgressCallback = Optional[Callable[[float], None]]
CancelCallback = Optional[Callable[[], bool]]


class Monitor:
    """Report progress into the range ``[start, stop]`` of a parent callback.

    Parameters
    ----------
    progress : callable or None
        Receives percentages in ``[0, 100]`` of the *overall* job.
    is_cancelled : callable or None
        Returns ``True`` when the job should stop.
    start, stop : float
        The part of the overall percentage this monitor reports into.

    Examples
    --------
    >>> seen = []
    >>> m = Monitor(seen.append)
    >>> m.report(0.5)          # fraction of this monitor's range
    >>> sub = m.sub(0.5, 1.0)  # second half
    >>> sub.report(0.5)
    >>> seen
    [50.0, 75.0]
    """

    __slots__ = ("_progress", "_is_cancelled", "start", "stop")

    def __init__(self, progress: ProgressCallback = None,
                 is_cancelled: CancelCallback = None,
                 start: float = 0.0, stop: float = 100.0):
        self._progress = progress
        self._is_cancelled = is_cancelled
        self.start = float(start)
        self.stop = float(stop)

    def report(self, fraction: float) -> None:
        """Report that ``fraction`` (0–1) of this monitor's range is done."""
        if self._progress is not None:
            f = min(max(float(fraction), 0.0), 1.0)
            self._progress(self.start + (self.stop - self.start) * f)

    def cancelled(self) -> bool:
        """Return whether cancellation was requested."""
        return bool(self._is_cancelled is not None and self._is_cancelled())

    def check(self) -> None:
        """Raise :class:`CancelledError` if cancellation was requested."""
        if self.cancelled():
            raise CancelledError("Cancelled by the user.")

    def step(self, fraction: float) -> None:
        """``check()`` then ``report(fraction)``: the usual loop call."""
        self.check()
        self.report(fraction)

    def sub(self, a: float, b: float) -> "Monitor":
        """A monitor for the sub-range ``[a, b]`` (fractions of this one)."""
        span = self.stop - self.start
        return Monitor(self._progress, self._is_cancelled,
                       self.start + span * a, self.start + span * b)


def run_polled(func, mon: Monitor, poll: float = 0.05):
    """``func()`` on a worker thread, with ``mon`` checked every ``poll`` seconds.

    For one long call into C code that releases the GIL for most of its
    work and has no check points of its own (a Delaunay triangulation): a
    cancel raises :class:`~grove.core.CancelledError` within ``poll``
    seconds of the moment the call lets other threads run (qhull keeps the
    GIL while it hands its result back to Python, about 2 s for 2 million
    points), and the worker finishes in the background, using its core and
    memory until then, with its result dropped.  An exception of ``func``
    is raised again here.
    """
    import threading

    box = {}

    def work():
        try:
            box["value"] = func()
        except BaseException as exc:  # noqa: BLE001 (raised again on the caller's thread)
            box["error"] = exc

    thread = threading.Thread(target=work, name="grove-polled", daemon=True)
    thread.start()
    while thread.is_alive():
        thread.join(poll)
        mon.check()
    if "error" in box:
        raise box["error"]
    return box["value"]


def as_monitor(progress: ProgressCallback = None,
               is_cancelled: CancelCallback = None) -> Monitor:
    """Wrap the two optional callbacks (or pass a :class:`Monitor` through)."""
    if isinstance(progress, Monitor):
        return progress
    return Monitor(progress, is_cancelled)
