"""Where runs execute: a local process pool or a Ray cluster, each run with a fixed number of
torch threads (a run's numbers depend on its threads, never on how many run at once)."""

from __future__ import annotations

import logging
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from typing import Any

from fltp.model import require_extra

EXECUTORS = ("local", "ray")


def set_threads(threads: int) -> None:
    import torch

    os.environ["OMP_NUM_THREADS"] = str(threads)
    torch.set_num_threads(threads)


class LocalExecutor:
    """``workers`` runs at once on this machine, each with ``threads`` torch threads; one
    worker runs here in this process (no start-up cost)."""

    def __init__(self, workers: int = 1, threads: int = 1) -> None:
        self.workers = max(1, int(workers))
        self.threads = max(1, int(threads))

    def map(self, fn: Callable[[Any], dict[str, Any]], tasks: Sequence[Any]) -> Iterator[dict[str, Any]]:
        """Results as they finish (any order)."""
        if self.workers == 1 or len(tasks) <= 1:
            set_threads(self.threads)
            for task in tasks:
                yield fn(task)
            return
        import multiprocessing as mp

        with ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"), initializer=set_threads,
                                 initargs=(self.threads,)) as pool:
            futures = [pool.submit(fn, task) for task in tasks]
            for future in as_completed(futures):
                yield future.result()


class RayExecutor:
    """Runs as Ray tasks of ``threads`` CPUs each, on the cluster at ``RAY_ADDRESS`` or on a
    local Ray started here. The study folder must be on a file system every node sees."""

    def __init__(self, threads: int = 1, address: str | None = None) -> None:
        require_extra("ray", "flower", "--executor ray")
        import ray

        self.ray = ray
        self.threads = max(1, int(threads))
        os.environ.setdefault("RAY_ACCEL_ENV_VAR_OVERRIDE_ON_ZERO", "0")  # no GPUs asked for: keep the env as it is
        if not ray.is_initialized():
            ray.init(address=address or os.environ.get("RAY_ADDRESS") or None, include_dashboard=False,
                     log_to_driver=False, logging_level=logging.WARNING)

    def map(self, fn: Callable[[Any], dict[str, Any]], tasks: Sequence[Any]) -> Iterator[dict[str, Any]]:
        ray = self.ray
        remote = ray.remote(num_cpus=self.threads)(_threaded)
        pending = [remote.remote(fn, self.threads, task) for task in tasks]
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            yield ray.get(done[0])


def _threaded(fn: Callable[[Any], dict[str, Any]], threads: int, task: Any) -> dict[str, Any]:
    set_threads(threads)
    return fn(task)


def make_executor(kind: str, workers: int, threads: int | None = None) -> LocalExecutor | RayExecutor:
    """An executor of ``workers`` runs at once; ``threads`` per run (default: the cores shared
    out, 1 on Ray). Study runs set their own threads from the spec on top of this."""
    if kind not in EXECUTORS:
        raise ValueError(f"--executor {kind!r}: choose local or ray")
    if threads is None:
        threads = max(1, (os.cpu_count() or 1) // max(1, workers)) if kind == "local" else 1
    return LocalExecutor(workers, threads) if kind == "local" else RayExecutor(threads)
