"""Independent pieces of work fanned out over Ray workers, results back in submission order.

Episodes are independent given their seeds, so :func:`kinocatch.runtime.episodes.run_episodes`
splits them into chunks and hands the chunks to :func:`map_chunks`.  What travels:

* the method as a :class:`Recipe`: a module-level function and its (picklable) arguments that
  rebuild it in the worker from the committed artifacts on disk (paths and params, never the
  models themselves).  A worker builds each recipe once and keeps it for the later chunks;
* per chunk, a module-level function and its keyword arguments (seeds, throw overrides, an
  env wrapper); what it returns comes back;
* the method's per-episode logs named in its ``log_attrs`` (dotted attribute paths of lists,
  e.g. ``plan_ms`` or ``planner.solve_times_ms``): each chunk's new entries come back and are
  appended to the caller's method in chunk order, so code that reads them afterwards sees
  what an in-process run would have left there.

Ray starts on the first fan-out of a process (``ray.init`` with the ``RAY_ADDRESS``
environment variable, Ray's own convention: unset, a local Ray on this machine's cores; set,
the cluster it names) and its workers stay up until the process ends.  A worker's exception is
re-raised here (with the worker's traceback in its message) and stops the call: no partial
result is ever returned.  A worker *process* that dies (killed, out of memory, its node lost)
is another matter: Ray restarts the actor and runs its chunk again (``compute.worker_restarts``
times, Ray's ``max_restarts`` / ``max_task_retries``); chunks are seeded, so the rows are the
same as a clean run's.  Ray is shut down when the process exits (``atexit``), so no Ray
process outlives the stage that started it.
"""

from __future__ import annotations

import atexit
import contextlib
import functools
import hashlib
import logging
import math
import os
import pickle
import platform
import signal
import threading
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from threadpoolctl import threadpool_limits
from tqdm.auto import tqdm

from kinocatch.params import ComputeParams

ADDRESS_ENV = "RAY_ADDRESS"


@dataclass(frozen=True)
class Recipe:
    """How a worker rebuilds an object: ``fn(*args)``; ``fn`` must be importable by name."""

    fn: Callable[..., Any]
    args: tuple = ()

    def build(self):
        return self.fn(*self.args)

    def key(self) -> str:
        """A digest of the pickled recipe (raises ``TypeError`` if it cannot travel)."""
        try:
            blob = pickle.dumps(self)
        except (pickle.PicklingError, TypeError, AttributeError) as err:
            raise TypeError(f"recipe {self.fn!r} cannot be sent to a worker: {err}") from err
        return hashlib.sha256(blob).hexdigest()


def get_path(obj, dotted: str):
    """``obj.a.b`` for ``dotted = "a.b"``."""
    return functools.reduce(getattr, dotted.split("."), obj)


def local_cores() -> int:
    """CPU cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def cpu_model() -> str:
    """The CPU's model name (Linux ``/proc/cpuinfo``), else the platform's processor string."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def machine_info() -> dict:
    """What a benchmark's results file records of the machine it ran on."""
    return {
        "cpu": cpu_model(),
        "cpus": local_cores(),
        "platform": platform.platform(),
        "python": platform.python_version(),
    }


def resolve_workers(cfg: ComputeParams) -> int:
    """``compute.workers``, or this machine's cores, or the cluster's CPUs under RAY_ADDRESS."""
    if cfg.workers is not None:
        return int(cfg.workers)
    if os.environ.get(ADDRESS_ENV):
        _init_ray(None)
        import ray  # noqa: PLC0415

        return max(1, int(ray.cluster_resources().get("CPU", 1)))
    return local_cores()


@contextlib.contextmanager
def single_threaded():
    """One BLAS and one torch thread inside the block (restored after).

    Also a decorator.  Methods are built and episodes run like this in process and on every
    worker alike: a matrix product split over a different number of threads rounds
    differently, and the rows must not depend on where they were computed.
    """
    import torch  # noqa: PLC0415

    n = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        with threadpool_limits(limits=1):
            yield
    finally:
        torch.set_num_threads(n)


def chunk_size(total: int, workers: int, per_worker: int = 8) -> int:
    """Largest chunk of episodes: about ``per_worker`` chunks for each worker."""
    return max(1, math.ceil(total / (workers * per_worker)))


# --------------------------------------------------------------------------------------------
# the worker
# --------------------------------------------------------------------------------------------
class _Worker:
    """One Ray actor: builds recipes once, runs chunks with them (one CPU, one torch thread)."""

    def __init__(self):
        os.environ.setdefault("MUJOCO_GL", "egl")
        self._built: dict[str, Any] = {}

    def run(self, key: str, recipe: Recipe, log_attrs: tuple, fn: Callable, kwargs: dict):
        with single_threaded():
            obj = self._built.get(key)
            if obj is None:
                obj = self._built[key] = recipe.build()
            start = {a: len(get_path(obj, a)) for a in log_attrs}
            out = fn(obj, **kwargs)
        logs = {a: list(get_path(obj, a)[n:]) for a, n in start.items()}
        return out, logs


_POOL: dict[str, Any] = {"actors": []}  # the process's Ray actors (started on first use)


def _exit_on_sigterm(signum, frame):
    raise SystemExit(128 + signum)


def _shutdown_ray() -> None:
    """Stop the workers and, for a local Ray, every process it started (at exit)."""
    import ray  # noqa: PLC0415

    if ray.is_initialized():
        _POOL["actors"] = []
        ray.shutdown()


def _init_ray(n_cpus: int | None) -> None:
    import ray  # noqa: PLC0415

    if not ray.is_initialized():
        _start_ray(n_cpus)
    if not _POOL.get("exit_handlers"):  # once per process, whoever started Ray
        _POOL["exit_handlers"] = True
        atexit.register(_shutdown_ray)
        # a stage stopped with SIGTERM (not only Ctrl-C) runs the exit handlers too; set
        # after ray.init, whose own handler only prints a stack dump and dies
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGTERM, _exit_on_sigterm)


def _start_ray(n_cpus: int | None) -> None:
    import ray  # noqa: PLC0415

    address = os.environ.get(ADDRESS_ENV) or None
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")  # no usage-stats notice
    # no task-event reporting (the dashboard's task list, which is off): its buffer's flush is
    # what a driver's shutdown waited on until the kernel manager sent SIGTERM
    os.environ.setdefault("RAY_task_events_report_interval_ms", "0")
    ray.init(
        address=address,
        num_cpus=None if address else max(n_cpus or 1, local_cores()),
        include_dashboard=False,
        logging_level=logging.ERROR,
        log_to_driver=True,
    )


def _actors(n: int, restarts: int = 3) -> list:
    """``n`` actors (at most one per CPU Ray has: more would wait for a CPU forever), each
    restarted up to ``restarts`` times if its process dies, its tasks retried as often."""
    import ray  # noqa: PLC0415

    _init_ray(n)
    n = max(1, min(n, int(ray.cluster_resources().get("CPU", 1))))
    actors = _POOL["actors"]
    if len(actors) != n or _POOL.get("restarts") != restarts:
        for a in actors:
            ray.kill(a)
        remote = ray.remote(num_cpus=1, max_restarts=restarts, max_task_retries=restarts)(_Worker)
        actors = _POOL["actors"] = [remote.remote() for _ in range(n)]
        _POOL["restarts"] = restarts
    return actors


# --------------------------------------------------------------------------------------------
# the map
# --------------------------------------------------------------------------------------------
def map_chunks(
    obj,
    recipe: Recipe,
    fn: Callable,
    chunks: Sequence[dict],
    sizes: Sequence[int],
    workers: int,
    progress: bool = True,
    desc: str | None = None,
    restarts: int = 3,
) -> list:
    """``[fn(rebuilt obj, **chunk) for chunk in chunks]`` on ``workers`` Ray workers.

    Chunks go to whichever worker is free; the results come back in the order of ``chunks``
    and the new entries of ``obj``'s ``log_attrs`` are appended to ``obj`` in that order.
    ``sizes`` (episodes per chunk) advance the progress bar.
    """
    import ray  # noqa: PLC0415

    key = recipe.key()
    log_attrs = tuple(getattr(obj, "log_attrs", ()))
    actors = _actors(workers, restarts)
    recipe_ref, fn_ref = ray.put(recipe), ray.put(fn)
    results: list = [None] * len(chunks)
    logs: list = [None] * len(chunks)
    pending: dict = {}  # future -> (chunk index, actor)
    todo = list(range(len(chunks)))[::-1]
    bar = tqdm(total=int(sum(sizes)), desc=desc, disable=not progress)
    try:
        for a in actors:
            if todo:
                i = todo.pop()
                pending[a.run.remote(key, recipe_ref, log_attrs, fn_ref, chunks[i])] = (i, a)
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            i, a = pending.pop(done[0])
            results[i], logs[i] = ray.get(done[0])  # a worker's error is raised here
            bar.update(sizes[i])
            if todo:
                j = todo.pop()
                pending[a.run.remote(key, recipe_ref, log_attrs, fn_ref, chunks[j])] = (j, a)
    except BaseException:
        for f in pending:
            ray.cancel(f)
        raise
    finally:
        bar.close()
    for entry in logs:
        for attr, items in entry.items():
            get_path(obj, attr).extend(items)
    return results
