"""Running the designs of a sweep: in-process, or in Dask tasks kept in a moving window.

``workers=0`` runs in-process with no Dask at all (debugging, profiling); ``scheduler``
connects a :class:`distributed.Client` to an existing cluster; otherwise a loopback
:class:`distributed.LocalCluster` with ``workers`` (default: all cores) single-threaded
worker processes is started and closed around the sweep. Its workers start as Dask starts
them by default (``spawn``): with ``forkserver`` (Dask preloads itself, NumPy and pandas in
the server) one ``run_named_sweep`` with two workers took 4.11 s instead of 3.54 s (fresh
processes, medians of 3, 2 cores, 2026-12-24), as the server imports Dask before any worker
forks where spawned workers import it side by side; it paid only for many clusters in one
process (the sweep tests, eight clusters: 20.4 s instead of 26.0 s).

Designs are grouped into tasks of ``batch_size`` designs; by default the size adapts so
that a task holds about :data:`TARGET_TASK_SECONDS` of work (one design per task for an
expensive objective, hundreds for a cheap one, where the ~ms scheduling cost per task would
dominate).

Failures and retries
    An exception raised by the evaluator is retried ``retries`` times inside the task (not
    for a :class:`~suspension_lib.params.ParameterError`: that is deterministic) and then
    reported ``failed`` with its message; the other designs go on. The serial and the
    distributed paths run the same task function (:func:`evaluate_batch`), so they produce
    the same rows, failures included. A task that fails as a whole (an exception escaping
    the task function) is retried ``retries`` times by Dask (``client.submit(...,
    retries=retries)``); a worker that dies has its tasks rescheduled by the scheduler, and
    a task that keeps killing workers (``distributed.scheduler.allowed-failures``) is
    reported ``failed`` with the ``KilledWorker`` message. A task that finished but whose
    result cannot be fetched (its worker died between the two, and Dask's own
    rescheduling of the lost result raised) is submitted again, up to ``retries`` times,
    before its designs are reported ``failed`` with that message: the evaluator's own
    exceptions never escape the task function, so an exception there is the cluster's.

A scheduler that cannot be reached, or that goes away during the sweep, is not a result of
the designs: :func:`connect` and :func:`execute` raise :class:`ExecutionError` (a
:class:`RuntimeError`; the command line exits 1 on it), after the finished rows were
recorded. :func:`connect` is called before anything is written, so a scheduler that is not
there leaves no file behind.

The evaluator is shipped to the workers pickled, by reference for a module-level function
(or a :func:`functools.partial` of one), so the workers must be able to import its module.
"""

from __future__ import annotations

import inspect
import json
import math
import os
import time
import uuid
from collections import deque
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import contextmanager
from typing import Any

from suspension_lib.params import ParameterError, SystemParams
from suspension_lib.sweep.journal import RESERVED_COLUMNS, STATUS_FAILED, STATUS_OK

Evaluator = Callable[..., Mapping[str, float]]
"""``fn(system: SystemParams, **options) -> {field: float}``, the objective first."""

Record = Callable[[int, str, str, dict[str, float]], None]
"""``record(design_id, status, error, values)``: called once per finished design."""

BASE_KEYWORD = "base"
"""An evaluator parameter of this name receives the parameter set's unscaled system."""

TARGET_TASK_SECONDS = 0.25
"""Work per Dask task aimed at by the adaptive batch size (seconds of evaluator time)."""

MAX_BATCH = 512
"""Largest adaptive batch (designs per task)."""

SCHEDULER_TIMEOUT_S = 10.0
"""How long :func:`connect` tries to reach a ``scheduler`` address before giving up, s."""

WORKER_ENV: dict[str, str] = {"NUMBA_NUM_THREADS": "1"}
"""Environment of the LocalCluster's worker processes: one core each, so numba's
``parallel=True`` kernels do not oversubscribe the machine (Dask already sets
``OMP_NUM_THREADS`` and friends to 1)."""


class ExecutionError(RuntimeError):
    """The designs could not be run: no scheduler at the address, or it went away mid-sweep.

    A failure of the machinery, not of the designs nor of the input (the command line exits 1).
    """


def one_line(exc: BaseException) -> str:
    """An exception as one line, ``Type: message`` (the ``error`` column of a failed row).

    Examples
    --------
    >>> one_line(ValueError("first\\nsecond"))
    'ValueError: first | second'
    """
    text = " | ".join(line.strip() for line in str(exc).splitlines() if line.strip())
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__


def _clean_values(result: Any) -> dict[str, float]:
    if not isinstance(result, Mapping):
        raise ParameterError(
            f"the objective must return a dict of floats (got {type(result).__name__})"
        )
    out: dict[str, float] = {}
    for name, value in result.items():
        if not isinstance(name, str) or not name or name in RESERVED_COLUMNS:
            raise ParameterError(f"{name!r}: not a valid field name of an objective")
        try:
            out[name] = float(value)
        except (TypeError, ValueError):
            raise ParameterError(f"{name}: the objective returned a non-number {value!r}") from None
    return out


def _evaluate_one(
    fn: Evaluator, system: SystemParams, options: Mapping[str, Any], retries: int
) -> tuple[str, str, dict[str, float]]:
    for attempt in range(retries + 1):
        try:
            return STATUS_OK, "", _clean_values(fn(system, **options))
        except ParameterError as exc:  # deterministic: no retry
            return STATUS_FAILED, one_line(exc), {}
        except Exception as exc:  # noqa: BLE001 - any evaluator failure is a result
            if attempt == retries:
                return STATUS_FAILED, one_line(exc), {}
    raise AssertionError("unreachable")  # pragma: no cover


def evaluate_batch(
    fn: Evaluator,
    batch: Sequence[tuple[int, SystemParams]],
    options: Mapping[str, Any],
    retries: int,
) -> tuple[list[tuple[int, str, str, dict[str, float]]], float]:
    """Evaluate designs one after the other (the body of one Dask task).

    Parameters
    ----------
    fn : callable
        The evaluator.
    batch : sequence of (int, SystemParams)
        ``design_id`` and the validated system of each design.
    options : mapping
        Keyword options of the evaluator.
    retries : int
        Extra attempts for a design whose evaluation raises (not a ``ParameterError``).

    Returns
    -------
    rows : list of (design_id, status, error, values)
    seconds : float
        Wall time spent in the batch.

    Examples
    --------
    >>> from suspension_lib import params
    >>> system = params.load("optf").system
    >>> def broken(system):
    ...     raise ValueError("no")
    >>> rows, _ = evaluate_batch(broken, [(3, system)], {}, retries=1)
    >>> rows
    [(3, 'failed', 'ValueError: no', {})]
    """
    start = time.perf_counter()
    rows = [
        (design_id, *_evaluate_one(fn, system, options, retries)) for design_id, system in batch
    ]
    return rows, time.perf_counter() - start


class _BatchSizer:
    """Designs per task: fixed, or adapted to about TARGET_TASK_SECONDS of work."""

    def __init__(self, fixed: int | None, nthreads: int) -> None:
        self.fixed = fixed
        self.nthreads = max(1, nthreads)
        self.designs = 0
        self.seconds = 0.0

    def observe(self, designs: int, seconds: float) -> None:
        self.designs += designs
        self.seconds += seconds

    def next(self, remaining: int) -> int:
        if self.fixed:
            return self.fixed
        if self.designs == 0:
            return 1
        per_design = self.seconds / self.designs
        size = MAX_BATCH if per_design <= 0 else int(TARGET_TASK_SECONDS / per_design)
        tail = math.ceil(remaining / (2 * self.nthreads))  # keep every worker busy at the end
        return max(1, min(size, MAX_BATCH, tail))


def _run_serial(
    fn: Evaluator,
    items: Sequence[tuple[int, SystemParams]],
    options: Mapping[str, Any],
    retries: int,
    record: Record,
) -> None:
    for item in items:
        rows, _ = evaluate_batch(fn, [item], options, retries)
        for row in rows:
            record(*row)


def _scheduler_call(fn: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
    """``fn(*args, **kwargs)`` on the client; a lost connection becomes ExecutionError."""
    try:
        return fn(*args, **kwargs)
    except (OSError, TimeoutError) as exc:  # CommClosedError is an OSError
        raise ExecutionError(
            f"the Dask scheduler went away ({one_line(exc)}); the finished designs are in "
            "the results file; rerun with --resume to compute the others"
        ) from None


def _run_dask(
    client: Any,
    fn: Evaluator,
    items: Sequence[tuple[int, SystemParams]],
    options: Mapping[str, Any],
    retries: int,
    batch_size: int | None,
    objective: str,
    record: Record,
) -> None:
    from distributed import as_completed

    nthreads = max(1, sum(_scheduler_call(client.nthreads).values()))
    sizer = _BatchSizer(batch_size, nthreads)
    queue = deque(items)
    token = uuid.uuid4().hex[:8]
    window = 4 * nthreads if batch_size is None else len(items)
    running: dict[Any, list[tuple[int, SystemParams]]] = {}

    refetches: dict[int, int] = {}  # first design of a batch -> times submitted again

    def submit(batch: list[tuple[int, SystemParams]] | None = None) -> Any:
        if batch is None:
            size = sizer.next(len(queue))
            batch = [queue.popleft() for _ in range(min(size, len(queue)))]
        ids = f"{batch[0][0]}" if len(batch) == 1 else f"{batch[0][0]}-{batch[-1][0]}"
        if batch[0][0] in refetches:
            ids += f"-again{refetches[batch[0][0]]}"
        future = _scheduler_call(
            client.submit,
            evaluate_batch,
            fn,
            batch,
            dict(options),
            retries,
            key=f"sweep-{objective}-design-{ids}-{token}",
            pure=False,
            retries=retries,
        )
        running[future] = batch
        return future

    first = [submit() for _ in range(min(window, len(queue)))]
    completed = as_completed(first)
    try:
        for future in completed:
            status = future.status
            if status == "finished":
                batch = running.pop(future)
                try:  # waits if the result was lost with its worker meanwhile (recomputed)
                    rows, seconds = future.result()
                except Exception as exc:  # noqa: BLE001 - the cluster's, not the evaluator's
                    lead = batch[0][0]
                    if refetches.get(lead, 0) < retries:
                        refetches[lead] = refetches.get(lead, 0) + 1
                        future.release()
                        completed.add(submit(batch))
                        continue
                    rows = [(i, STATUS_FAILED, one_line(exc), {}) for i, _ in batch]
                    seconds = 0.0
                sizer.observe(len(batch), seconds)
                for row in rows:
                    record(*row)
            elif status == "error":
                batch = running.pop(future)
                message = one_line(future.exception())
                for design_id, _ in batch:
                    record(design_id, STATUS_FAILED, message, {})
            elif status == "cancelled":  # the scheduler or this client went away
                raise ExecutionError(
                    f"the Dask scheduler lost task {future.key} (the finished designs are "
                    "in the results file); rerun with --resume to compute the others"
                )
            else:  # "lost": its result died with a worker before we fetched it; recomputed
                completed.add(future)
                continue
            future.release()
            while queue and len(running) < window:
                completed.add(submit())
    finally:
        if running:
            try:
                client.cancel(list(running))
            except (OSError, TimeoutError, RuntimeError):  # the scheduler is gone already
                pass


def _client_for(workers: int | None, scheduler: str | None) -> tuple[Any, Any]:
    from distributed import Client, LocalCluster

    if scheduler is not None:
        try:
            return Client(scheduler, timeout=f"{SCHEDULER_TIMEOUT_S}s"), None
        except ValueError as exc:  # not an address
            raise ParameterError(f"--scheduler: {scheduler}: {one_line(exc)}") from None
        except (OSError, RuntimeError) as exc:  # refused, timed out, gone
            raise ExecutionError(
                f"--scheduler: cannot connect to {scheduler} within {SCHEDULER_TIMEOUT_S:g} s "
                f"({one_line(exc)}); nothing was computed or written"
            ) from None
    try:
        cluster = LocalCluster(
            n_workers=workers or os.cpu_count() or 1,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
            env=dict(WORKER_ENV),
        )
    except (OSError, RuntimeError) as exc:
        raise ExecutionError(f"the local Dask cluster did not start ({one_line(exc)})") from None
    try:
        return Client(cluster), cluster
    except BaseException:
        cluster.close()
        raise


@contextmanager
def connect(workers: int | None = None, scheduler: str | None = None) -> Iterator[Any]:
    """The Dask client of a sweep (``None`` for ``workers=0``), closed on the way out.

    Parameters
    ----------
    workers, scheduler : optional
        As for :func:`execute`.

    Yields
    ------
    distributed.Client or None

    Raises
    ------
    ExecutionError
        When the scheduler cannot be reached or the local cluster does not start.
    ParameterError
        When ``scheduler`` is not an address.

    Examples
    --------
    >>> with connect(workers=0) as client:
    ...     print(client)
    None
    """
    if workers == 0:
        yield None
        return
    client, cluster = _client_for(workers, scheduler)
    try:
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def call_options(
    name: str, fn: Evaluator, system: SystemParams, options: Mapping[str, Any]
) -> dict[str, Any]:
    """Check the options against ``fn``'s signature; add ``base`` when ``fn`` takes it.

    Parameters
    ----------
    name : str
        The objective's name (for the messages).
    fn : callable
        The evaluator.
    system : SystemParams
        The parameter set's unscaled system (given as ``base`` when ``fn`` takes it).
    options : mapping
        The user's options (JSON values).

    Returns
    -------
    dict
        The keyword arguments of every call of ``fn``.

    Raises
    ------
    ParameterError
        On non-JSON options, a ``base`` option, or options ``fn`` does not take.

    Examples
    --------
    >>> from suspension_lib import params
    >>> system = params.load("optf").system
    >>> def u(system, base, scale=1.0):
    ...     return {"objective": scale}
    >>> sorted(call_options("u", u, system, {"scale": 2.0}))
    ['base', 'scale']
    """
    try:
        json.dumps(dict(options))
    except (TypeError, ValueError):
        raise ParameterError(f"{name}: objective options must be JSON values") from None
    if BASE_KEYWORD in options:
        raise ParameterError(
            f"{BASE_KEYWORD}: set by the sweep (the parameter set's unscaled system), not an option"
        )
    call = dict(options)
    try:
        signature = inspect.signature(fn)
    except (TypeError, ValueError):  # pragma: no cover - builtins
        return call
    if BASE_KEYWORD in signature.parameters:
        call[BASE_KEYWORD] = system
    try:
        signature.bind(system, **call)
    except TypeError as exc:
        raise ParameterError(f"{name}: bad objective options {dict(options)} ({exc})") from None
    return call


def execute(
    fn: Evaluator,
    items: Sequence[tuple[int, SystemParams]],
    options: Mapping[str, Any],
    retries: int,
    record: Record,
    workers: int | None = None,
    scheduler: str | None = None,
    batch_size: int | None = None,
    label: str = "sweep",
    client: Any = None,
) -> None:
    """Evaluate every ``(design_id, system)`` of ``items`` and ``record`` each result.

    Parameters
    ----------
    fn : callable
        The evaluator (module-level, or a :func:`functools.partial` of one, for Dask).
    items : sequence of (int, SystemParams)
        The designs to compute.
    options : mapping
        Keyword arguments of ``fn`` (:func:`call_options`).
    retries : int
        Extra attempts for a design whose evaluation raises, and for a failed task.
    record : callable
        ``record(design_id, status, error, values)``, in completion order.
    workers, scheduler : optional
        ``workers=0``: in this process; ``scheduler``: an existing Dask cluster; otherwise a
        LocalCluster with ``workers`` processes (default one per core).
    batch_size : int, optional
        Designs per Dask task (default: adaptive).
    label : str
        Part of the Dask task keys (the objective's name).
    client : distributed.Client, optional
        An open client (:func:`connect`), used instead of ``workers`` and ``scheduler``.

    Raises
    ------
    ExecutionError
        The scheduler could not be reached or went away (the finished designs were
        recorded).

    Examples
    --------
    >>> from suspension_lib import params
    >>> rows = []
    >>> system = params.load("optf").system
    >>> execute(lambda s: {"m": s.mass_kg}, [(0, system)], {}, 0,
    ...         lambda *row: rows.append(row), workers=0)
    >>> rows[0][:2]
    (0, 'ok')
    """
    if not items:
        return
    if client is None and workers == 0:
        _run_serial(fn, items, options, retries, record)
        return
    if client is not None:
        _run_dask(client, fn, items, options, retries, batch_size, label, record)
        return
    with connect(workers, scheduler) as own:
        _run_dask(own, fn, items, options, retries, batch_size, label, record)
