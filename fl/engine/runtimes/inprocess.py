"""The in-process runtime: clients run one after another in this process, or in a pool of
worker processes (``workers=N``).

Memory stays flat in the number of clients: one working model per process (built once by
``model_factory`` and overwritten with the sent weights for every task), and client data
is read only when the client runs (lazy clients load it then).

Clients that compress their uploads (``[fl] compression``) encode them here, on the
clients' side of the runtime, after their handler ran (:func:`~fltp.fl.engine.messages.encode_reply`);
the top-k residuals each client keeps for its next round are held by the runtime, which plays
the clients, and handed to the server's checkpoint (:meth:`InProcessRuntime.client_state`),
so a resumed run continues with the clients' memory where an uninterrupted one would.

Timeouts: every task carries its limit. The local update checks it before each step and
stops (cooperative); a reply that took longer than its limit is discarded either way. A
task that has not answered ``grace`` seconds after its limit is given up on: here, it runs
in a thread that is abandoned with its working model (the next task builds a fresh one);
with workers, its pool is terminated and restarted (the other tasks then in flight are
re-run; they are seeded, so their results do not change).
"""

from __future__ import annotations

import io
import logging
import multiprocessing as mp
import pickle
import queue
import threading
import time
import traceback
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import replace
from typing import Any

import torch
from torch import nn

from ..clients import ClientData
from ..compression import Residual
from ..local_update import ClientTimeout
from ..messages import (
    Failure,
    QueryReply,
    QueryTask,
    TrainReply,
    TrainTask,
    encode_reply,
    handle_query,
    handle_train,
)
from ..types import StateDict

log = logging.getLogger(__name__)

ModelFactory = Callable[[], nn.Module]
Handler = Callable[[nn.Module, StateDict, ClientData, Any], Any]


def call_client(fn: Handler, model: nn.Module, weights: StateDict, client: ClientData | None, task: Any) -> Any:
    """Run one task's handler, turning every way it can go wrong into a :class:`Failure`."""
    t0 = time.monotonic()
    if client is None:
        return Failure(task.client_id, "error", "client is not available to the runtime")
    try:
        reply = fn(model, weights, client, task)
    except ClientTimeout as exc:
        return Failure(task.client_id, "timeout", str(exc), time.monotonic() - t0)
    except Exception as exc:  # a client's failure must not stop the round
        tb = traceback.extract_tb(exc.__traceback__)
        where = f" at {tb[-1].name}:{tb[-1].lineno}" if tb else ""
        return Failure(task.client_id, "error", f"{type(exc).__name__}: {exc}{where}", time.monotonic() - t0)
    seconds = time.monotonic() - t0
    if task.timeout and seconds > task.timeout:
        return Failure(task.client_id, "timeout", f"took {seconds:.2f} s, limit {task.timeout:g} s", seconds)
    if getattr(reply, "client_id", None) != task.client_id:
        return Failure(task.client_id, "error", f"reply names client {getattr(reply, 'client_id', None)!r}")
    return reply


def _to_bytes(weights: StateDict) -> bytes:
    buf = io.BytesIO()
    torch.save(dict(weights), buf)
    return buf.getvalue()


def _from_bytes(data: bytes) -> dict:
    return torch.load(io.BytesIO(data), map_location="cpu", weights_only=True)


# --- worker processes -------------------------------------------------------------------

_WORKER_MODEL: nn.Module | None = None
_STARTED: Any = None  # queue of (token, start time) so the parent times tasks from their start


def _worker_init(model_factory: ModelFactory, threads: int, started: Any) -> None:
    global _WORKER_MODEL, _STARTED
    torch.set_num_threads(threads)
    _WORKER_MODEL = model_factory()
    _STARTED = started


def _worker_call(token: int, weights_bytes: bytes, payload: bytes) -> bytes:
    _STARTED.put((token, time.monotonic()))
    fn, client, task = pickle.loads(payload)
    assert _WORKER_MODEL is not None
    reply = call_client(fn, _WORKER_MODEL, _from_bytes(weights_bytes), client, task)
    if isinstance(reply, TrainReply):
        reply = replace(reply, weights=_to_bytes(reply.weights))  # type: ignore[arg-type]
    return pickle.dumps(reply)


def _decode(data: bytes) -> Any:
    reply = pickle.loads(data)
    if isinstance(reply, TrainReply) and isinstance(reply.weights, bytes):
        from collections import OrderedDict

        reply = replace(reply, weights=OrderedDict(_from_bytes(reply.weights)))
    return reply


class InProcessRuntime:
    """Runs tasks here (``workers=0``) or in ``workers`` spawned processes.

    ``train_fn``/``query_fn`` are the client handlers (default :func:`handle_train`,
    :func:`handle_query`); tests swap in fault injectors. With workers, ``model_factory``,
    the handlers and the clients must be picklable.
    """

    def __init__(
        self,
        model_factory: ModelFactory,
        workers: int = 0,
        train_fn: Handler = handle_train,
        query_fn: Handler = handle_query,
        threads_per_worker: int | None = None,
        grace: float = 5.0,
    ) -> None:
        if workers < 0:
            raise ValueError(f"workers must be >= 0, got {workers}")
        self.model_factory = model_factory
        self.workers = int(workers)
        self.train_fn = train_fn
        self.query_fn = query_fn
        self.threads_per_worker = threads_per_worker or max(1, torch.get_num_threads() // max(1, workers))
        self.grace = float(grace)
        self._model: nn.Module | None = None
        self._pool: Any = None
        self._started: Any = None
        self._token = 0
        self.residuals: dict[str, Residual] = {}  # each client's top-k memory, by client id

    # --- the Runtime interface ---

    def query(
        self, weights: StateDict, tasks: Sequence[QueryTask], clients: Mapping[str, ClientData]
    ) -> Iterator[QueryReply | Failure]:
        return self._run(self.query_fn, weights, tasks, clients)

    def train(
        self, weights: StateDict, tasks: Sequence[TrainTask], clients: Mapping[str, ClientData]
    ) -> Iterator[TrainReply | Failure]:
        for task, reply in zip(tasks, self._run(self.train_fn, weights, tasks, clients)):
            yield self._encode(weights, task, reply)

    def client_state(self) -> dict[str, Any]:
        """What the clients keep between rounds (their top-k residuals), for a checkpoint."""
        return {"residuals": {c: dict(r) for c, r in self.residuals.items()}}

    def load_client_state(self, state: Mapping[str, Any]) -> None:
        """Give the clients the memory :meth:`client_state` saved (empty: a fresh run)."""
        self.residuals = {c: dict(r) for c, r in state.get("residuals", {}).items()}

    def close(self) -> None:
        if self._pool is not None:
            self._pool.terminate()
            self._pool.join()
            self._pool = None
            self._started.close()
            self._started = None
        self._model = None

    def __enter__(self) -> InProcessRuntime:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- internals ---

    def _encode(self, weights: StateDict, task: TrainTask, reply: Any) -> Any:
        reply, kept = encode_reply(reply, weights, task, self.residuals.get(task.client_id))
        if kept is not None:
            self.residuals[task.client_id] = kept
        return reply

    def _run(self, fn: Handler, weights: StateDict, tasks: Sequence[Any], clients: Mapping[str, ClientData]) -> Iterator[Any]:
        if not tasks:
            return iter(())
        if self.workers == 0:
            return self._run_here(fn, weights, tasks, clients)
        return self._run_pool(fn, weights, tasks, clients)

    def _run_here(self, fn: Handler, weights: StateDict, tasks: Sequence[Any], clients: Mapping[str, ClientData]) -> Iterator[Any]:
        for task in tasks:
            if self._model is None:
                self._model = self.model_factory()
            client = clients.get(task.client_id)
            if not task.timeout:
                yield call_client(fn, self._model, weights, client, task)
                continue
            # with a limit, the task runs in a thread so that one which never returns (stuck
            # in its data loading, say) cannot stall the round: it is abandoned together with
            # its working model, and the next task gets a fresh model
            box: list[Any] = []
            thread = threading.Thread(
                target=lambda m=self._model, c=client, t=task: box.append(call_client(fn, m, weights, c, t)),
                name=f"fltp-client-{task.client_id}", daemon=True,
            )
            t0 = time.monotonic()
            thread.start()
            thread.join(task.timeout + self.grace)
            if box:
                yield box[0]
            else:
                log.warning("client %s has not returned %.1f s after its limit; abandoning it", task.client_id, self.grace)
                self._model = None
                yield Failure(
                    task.client_id, "timeout",
                    f"no answer {task.timeout + self.grace:g} s after it started; abandoned", time.monotonic() - t0,
                )

    def _start_pool(self) -> None:
        ctx = mp.get_context("spawn")
        self._started = ctx.Queue()
        self._pool = ctx.Pool(
            self.workers, initializer=_worker_init, initargs=(self.model_factory, self.threads_per_worker, self._started)
        )

    def _restart_pool(self) -> None:
        self.close()
        self._start_pool()

    def _run_pool(self, fn: Handler, weights: StateDict, tasks: Sequence[Any], clients: Mapping[str, ClientData]) -> Iterator[Any]:
        if self._pool is None:
            self._start_pool()
        weights_bytes = _to_bytes(weights)
        results: dict[int, Any] = {}
        pending = list(range(len(tasks)))
        inflight: dict[int, Any] = {}  # task index -> AsyncResult
        tokens: dict[int, int] = {}  # submission token -> task index
        started: dict[int, float] = {}  # task index -> when a worker began it
        done = 0
        while done < len(tasks):
            while pending and len(inflight) < self.workers:
                i = pending.pop(0)
                client = clients.get(tasks[i].client_id)
                if client is None:
                    results[i] = Failure(tasks[i].client_id, "error", "client is not available to the runtime")
                    continue
                try:
                    payload = pickle.dumps((fn, client, tasks[i]))
                except Exception as exc:
                    results[i] = Failure(tasks[i].client_id, "error", f"cannot send to a worker: {exc}")
                    continue
                self._token += 1
                tokens[self._token] = i
                inflight[i] = self._pool.apply_async(_worker_call, (self._token, weights_bytes, payload))
            while done in results:
                yield results.pop(done)
                done += 1
            if done >= len(tasks):
                break
            progressed = False
            kill = False
            while True:
                try:
                    token, at = self._started.get_nowait()
                except queue.Empty:
                    break
                if token in tokens and tokens[token] in inflight:
                    started[tokens[token]] = at
            for i, ar in list(inflight.items()):
                if ar.ready():
                    try:
                        results[i] = _decode(ar.get())
                    except Exception as exc:
                        results[i] = Failure(tasks[i].client_id, "error", f"worker failed: {type(exc).__name__}: {exc}")
                    del inflight[i]
                    progressed = True
                elif tasks[i].timeout and i in started and time.monotonic() - started[i] > tasks[i].timeout + self.grace:
                    results[i] = Failure(
                        tasks[i].client_id, "timeout",
                        f"no answer {tasks[i].timeout + self.grace:g} s after it started; worker stopped",
                        time.monotonic() - started[i],
                    )
                    del inflight[i]
                    kill = progressed = True
            if kill:
                log.warning("restarting the worker pool after a client timed out")
                pending = sorted(inflight) + pending
                inflight.clear()
                started.clear()
                self._restart_pool()
            if not progressed and inflight:
                next(iter(inflight.values())).wait(0.02)
