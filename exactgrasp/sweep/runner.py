"""Run a sweep on a Dask cluster and write its rows as they finish (docs/sweep.md).

:func:`plan_units` turns a catalogue, the mu values and the tasks into units
of work, leaving out every row whose key is already in the output;
:func:`run_sweep` sends them to a Dask cluster (a local one over all cores by
default, or an existing one by its scheduler address), collects the results
with ``as_completed`` and writes them in small batches through
:class:`~exactgrasp.sweep.store.ResultStore`.  A failure of the cluster
itself for one unit (a worker lost three times, say) is written as an
``error`` row for that unit, so a sweep always ends with one row per
(part, mu, task).
"""
from __future__ import annotations

import logging
import os
import time
from dataclasses import dataclass, field
from fractions import Fraction

from .. import __version__
from .catalogue import Entry
from .store import ResultStore
from .tasks import MU_INDEPENDENT, Status, Unit, run_unit, task_key

__all__ = ["plan_units", "run_sweep", "map_on_cluster", "SweepSummary", "FLUSH_ROWS", "FLUSH_SECONDS"]

#: a batch is written when it has this many rows ...
FLUSH_ROWS = 200
#: ... or when its oldest row has waited this long (seconds)
FLUSH_SECONDS = 1.0


@dataclass
class SweepSummary:
    """What a sweep did: rows written by status, rows skipped (already in
    the output), duplicate parts run once, wall time."""

    total: int = 0
    skipped: int = 0
    duplicates: int = 0
    written: dict = field(default_factory=lambda: {s.value: 0 for s in Status})
    seconds: float = 0.0
    files: int = 0

    @property
    def done(self) -> int:
        return sum(self.written.values())


def plan_units(entries, mus, tasks, done_keys=frozenset(), timeout=None, version=__version__):
    """(units to run, rows skipped, duplicate parts) for a catalogue."""
    units, skipped, seen, dups = [], 0, set(), 0
    for e in entries:
        assert isinstance(e, Entry)
        ident = task_key(e.filename, e.data, "", "", version)
        if ident in seen:
            dups += 1
            continue
        seen.add(ident)
        for task in tasks:
            groups = [list(mus)] if task in MU_INDEPENDENT else [[m] for m in mus]
            for group in groups:
                keys = [task_key(e.filename, e.data, str(m), task, version) for m in group]
                todo = [(m, k) for m, k in zip(group, keys) if k not in done_keys]
                skipped += len(group) - len(todo)
                if todo:
                    units.append(Unit(e.label, e.filename, e.data, task, [str(m) for m, _ in todo],
                                      [k for _, k in todo], timeout))
    return units, skipped, dups


def _failed_rows(unit: Unit, message: str) -> list:
    return [{"part": unit.label, "mu": mu, "task": unit.task, "status": Status.ERROR.value,
             "error": " ".join(message.split()), "seconds": 0.0, "result": "", "key": key}
            for mu, key in zip(unit.mus, unit.keys)]


def _client(workers=None, scheduler=None):
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout="20s"), None
        except (OSError, ValueError) as e:
            from ..errors import ExactGraspError

            raise ExactGraspError(f"--scheduler {scheduler}: cannot connect to the Dask scheduler ({e})") from None
    n = workers or os.cpu_count() or 1
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=logging.ERROR)
    return Client(cluster), cluster


def run_sweep(entries, mus, tasks, out, workers=None, scheduler=None, timeout=None, on_progress=None) -> SweepSummary:
    """Run every (part, mu, task) of the catalogue not yet in ``out``.

    ``mus`` are exact rationals, ``tasks`` names from
    :data:`~exactgrasp.sweep.tasks.TASKS`; ``on_progress(summary)`` is called
    after each result."""
    store = ResultStore(out)
    t0 = time.monotonic()
    mus = [Fraction(m) for m in mus]
    units, skipped, dups = plan_units(entries, mus, tasks, store.keys(), timeout)
    summary = SweepSummary(total=sum(len(u.keys) for u in units), skipped=skipped, duplicates=dups)
    if on_progress:
        on_progress(summary)
    if not units:
        summary.seconds = time.monotonic() - t0
        return summary
    from distributed import as_completed

    import threading

    client, cluster = _client(workers, scheduler)
    lock, stop = threading.Lock(), threading.Event()
    buffer, oldest = [], None

    def flush(force=False):
        # with the lock held: write the batch when it is big or old enough
        nonlocal buffer, oldest
        if buffer and (force or len(buffer) >= FLUSH_ROWS or time.monotonic() - oldest >= FLUSH_SECONDS):
            store.write(buffer)
            summary.files += 1
            buffer, oldest = [], None

    def flusher():  # rows never wait for the next result to be written
        while not stop.wait(0.2):
            with lock:
                flush()

    thread = threading.Thread(target=flusher, name="exactgrasp-sweep-writer", daemon=True)
    thread.start()
    try:
        by_key = {f"exactgrasp-sweep-{u.key}": u for u in units}
        futures = client.map(run_unit, list(by_key.values()), key=list(by_key), pure=False)
        for fut in as_completed(futures):
            unit = by_key[fut.key]
            try:
                rows = fut.result()
            except Exception as e:  # the cluster lost the unit: an error row, not a lost run
                rows = _failed_rows(unit, f"the cluster could not run the task ({type(e).__name__}: {e})")
            fut.release()
            with lock:
                for r in rows:
                    summary.written[r["status"]] += 1
                buffer += rows
                oldest = oldest or time.monotonic()
                flush()
            if on_progress:
                on_progress(summary)
    finally:
        stop.set()
        thread.join()
        with lock:
            flush(force=True)
        client.close()
        if cluster is not None:
            cluster.close()
    summary.seconds = time.monotonic() - t0
    return summary


def _call_forked(fn, item, timeout):
    from .tasks import run_forked, warm_up

    warm_up()
    return run_forked(lambda: {"status": Status.OK.value, "value": fn(item), "error": ""}, timeout)


def map_on_cluster(fn, items, workers=None, scheduler=None, timeout=None):
    """``fn(item)`` for every item on a Dask cluster, each in a forked child
    under ``timeout`` seconds; yields ``(index, status, value_or_error)`` as
    they finish (status a :class:`~exactgrasp.sweep.tasks.Status` value).

    For the scripts of proofs/ (``--workers N``): ``fn`` must be picklable by
    cloudpickle (a module-level function of the script is) and its result
    picklable."""
    from distributed import as_completed

    items = list(items)
    client, cluster = _client(workers, scheduler)
    try:
        futures = [client.submit(_call_forked, fn, item, timeout, pure=False) for item in items]
        index = {f.key: i for i, f in enumerate(futures)}
        for fut in as_completed(futures):
            try:
                got = fut.result()
            except Exception as e:  # the cluster lost it
                got = {"status": Status.ERROR.value, "error": f"the cluster could not run it ({type(e).__name__}: {e})"}
            fut.release()
            if got["status"] == Status.OK.value:
                yield index[fut.key], got["status"], got["value"]
            else:
                yield index[fut.key], got["status"], got.get("error", "")
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
