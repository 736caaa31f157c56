"""The Flower runtime: delivers the server's tasks as Flower messages over a ``Grid``.

The server (:mod:`fltp.fl.engine.server`) decides; this runtime only moves messages. Three kinds
go to a SuperNode, each answered by the ClientApp in :mod:`fltp.fl.experiments.flower_app.client_app`:

* ``query.info`` (the hello): the node names the client it serves, its partition id (if
  any) and its size K_c. :class:`FlowerPool` asks every node at the start of each round,
  so the server samples over client ids in a fixed order (never over Flower node ids,
  which are random 64-bit integers) and sees datasets that grow between rounds;
* ``query.values``: ALFLTP's value phase (a :class:`~fltp.fl.engine.messages.QueryTask`);
* ``train``: one local update (a :class:`~fltp.fl.engine.messages.TrainTask`).

On the wire a task is a ``ConfigRecord`` ("task") plus the global weights as an
``ArrayRecord`` ("arrays", shared by every message of a phase, so a SuperLink stores
them once); a reply is a ``ConfigRecord`` ("reply") plus, for training, the new weights
("weights") or, where the task asks for compression, the client's encoded update
("update": the codec's payload arrays as they are, :mod:`fltp.fl.engine.compression`). The
ClientApp keeps its top-k residual in its ``context.state``, which the SuperNode (or the
simulation) carries from one message of a run to the next.
Seeds are 63-bit and fit Flower's signed 64-bit integers; node ids never enter a record.

Failures: a message the Grid does not accept (an unknown or departed node is dropped
without a word), an error reply (the node went offline, the ClientApp raised) and a reply
that has not come back in time each become a :class:`~fltp.fl.engine.messages.Failure` of that
client ("error" or "timeout"), so the round goes on without it, as in-process.
"""

from __future__ import annotations

import json
import logging
import math
import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from ...clients import ClientData
from ...messages import Failure, QueryReply, QueryTask, SecureRound, TrainReply, TrainTask
from ...secagg import SecAggConfig
from ...types import StateDict
from .wire import (
    DEFAULT_GRACE,
    INFO,
    TRAIN,
    VALUES,
    WIRE_FORMAT,
    check_format,
    payload_bytes,
    reply_from,
    task_config,
    weights_record,
)

log = logging.getLogger(__name__)

@dataclass(frozen=True)
class NodeInfo:
    """What a node says in reply to the hello: the client it serves."""

    client_id: str
    num_scenes: int
    partition_id: int | None = None  # None: the node's data is not a numbered partition
    source: str = ""  # where its data comes from, e.g. "partition", "ego", "shards"
    versions: Mapping[str, str] = field(default_factory=dict)

    def config(self) -> dict[str, Any]:
        return {
            "format": WIRE_FORMAT, "client-id": self.client_id, "num-scenes": int(self.num_scenes),
            "partition-id": -1 if self.partition_id is None else int(self.partition_id),
            "source": self.source, "versions": json.dumps(dict(self.versions), sort_keys=True),
        }

    @classmethod
    def from_config(cls, cfg: Mapping[str, Any]) -> NodeInfo:
        check_format(cfg, "hello reply")
        pid = int(cfg["partition-id"])
        return cls(
            str(cfg["client-id"]), int(cfg["num-scenes"]), None if pid < 0 else pid, str(cfg.get("source", "")),
            json.loads(str(cfg.get("versions") or "{}")),
        )


# --- the clients the server sees -----------------------------------------------------------


@dataclass(frozen=True)
class RemoteClient:
    """A client whose data stays on its SuperNode: an id, its size this round, its node."""

    client_id: str
    num_scenes: int
    node_id: int  # the Flower node id (random; only for addressing, never for choosing)
    partition_id: int | None = None

    def scenes(self) -> Sequence[Any]:
        raise RuntimeError(f"client {self.client_id!r}: its scenes stay on its SuperNode (node {self.node_id})")


def pool_order(client: RemoteClient) -> tuple[int, int, str]:
    """The order clients are offered to the strategy: numbered partitions by partition id
    (the order of an in-process client list built by partition id), then the others by id."""
    if client.partition_id is None:
        return (1, 0, client.client_id)
    return (0, client.partition_id, client.client_id)


class FlowerPool:
    """The clients the SuperNodes serve, asked afresh (the hello) every ``every`` rounds.

    Satisfies :class:`~fltp.fl.engine.clients.ClientPool`. Nodes that do not answer the hello in
    time are not available until the next hello. ``every=1`` (default) follows datasets
    that grow and nodes that come and go round by round; ``every=0`` asks once (the first
    round this process runs), which saves a message per node per round (in a deployment,
    a ClientApp process start each) when the federation is fixed.
    """

    def __init__(self, runtime: FlowerRuntime, every: int = 1) -> None:
        if every < 0:
            raise ValueError(f"every must be >= 0, got {every}")
        self.runtime = runtime
        self.every = int(every)
        self._asked: int | None = None  # the round of the last hello
        self._clients: list[RemoteClient] = []

    def _due(self, round_num: int) -> bool:
        if self._asked is None:
            return True
        if self.every == 0 or round_num == self._asked:
            return False
        return round_num - self._asked >= self.every or round_num < self._asked

    def available(self, round_num: int) -> Sequence[ClientData]:
        if self._due(round_num):
            self._clients = self.runtime.discover(round_num)
            self._asked = round_num
        return list(self._clients)  # type: ignore[arg-type]


# --- the runtime ---------------------------------------------------------------------------


@dataclass
class ExchangeStats:
    """Counters over a run (for benchmarks and logs)."""

    sent: int = 0
    replies: int = 0
    dropped: int = 0  # not accepted by the Grid
    errors: int = 0  # error replies
    timeouts: int = 0  # no reply in time
    seconds: float = 0.0  # wall time spent in exchanges
    # the arrays of the messages as Flower carries them: their bytes, and their serialized
    # bytes (.npy headers included); a record shared by a phase's messages counts per message
    array_bytes_sent: int = 0
    array_bytes_received: int = 0
    wire_bytes_sent: int = 0
    wire_bytes_received: int = 0

    def count(self, message: Any, sent: bool) -> None:
        """Add the arrays of ``message`` (a task pushed or a reply pulled)."""
        raw = wire = 0
        for record in message.content.array_records.values():
            r, w = payload_bytes(record)
            raw, wire = raw + r, wire + w
        if sent:
            self.array_bytes_sent += raw
            self.wire_bytes_sent += wire
        else:
            self.array_bytes_received += raw
            self.wire_bytes_received += wire


#: seconds the hello waits for its replies where the run sets no task limit (fl.timeout)
DEFAULT_HELLO_TIMEOUT = 60.0
#: seconds the hello waits for a node that missed an earlier one while others answered
MISSED_HELLO_WAIT = 1.0


class FlowerRuntime:
    """Delivers tasks to SuperNodes over a Flower ``Grid``; one reply or Failure per task,
    in task order (satisfies :class:`~fltp.fl.engine.runtimes.Runtime`).

    ``grid``: the Grid the ServerApp's main was given. ``model``: an opaque model
    description sent with every task (the ClientApp builds its working model from it).
    ``poll_interval``: seconds between pulls for replies at first; while none arrives the
    wait grows by half up to ``max_poll_interval`` (a long local update then costs two
    pulls a second, not ten; a longer wait would be added to every round's time).
    ``reply_timeout``: seconds to
    wait for a task that carries no limit of its own (None: until the SuperLink reports
    the node gone or the message's TTL runs out). ``grace``: seconds a reply may arrive
    after its task's own limit; the wait counts from the push, so it also covers a task
    queued for a free ClientApp (simulation with more selected clients than CPUs: raise
    ``grace`` there, or the late ones are timeouts). ``hello_timeout``: seconds to wait
    for the hello replies. A node that misses a hello that others answered, or lets a task
    time out, is then waited for ``MISSED_HELLO_WAIT`` seconds at most at the hello, until it
    answers again: the SuperLink keeps a dead node's id for a while (a restarted SuperNode
    registers under a new one), so a node killed at any moment holds up one round, while a
    slow one can still come back.
    """

    def __init__(
        self,
        grid: Any,
        *,
        model: str = "",
        poll_interval: float = 0.1,
        max_poll_interval: float = 0.5,
        reply_timeout: float | None = 3600.0,
        grace: float = DEFAULT_GRACE,
        hello_timeout: float = DEFAULT_HELLO_TIMEOUT,
    ) -> None:
        if poll_interval <= 0:
            raise ValueError(f"poll_interval must be > 0, got {poll_interval}")
        self.grid = grid
        self.model = model
        self.poll_interval = float(poll_interval)
        self.max_poll_interval = max(float(max_poll_interval), self.poll_interval)
        self.reply_timeout = reply_timeout
        self.grace = float(grace)
        self.hello_timeout = float(hello_timeout)
        self.stats = ExchangeStats()
        self.infos: dict[int, NodeInfo] = {}  # node id -> last hello reply
        self.missed: set[int] = set()  # node ids that missed a hello: waited for briefly (MISSED_HELLO_WAIT)

    # --- nodes and clients ---

    def node_ids(self) -> list[int]:
        return sorted(int(n) for n in self.grid.get_node_ids())

    def wait_for_nodes(self, min_nodes: int, timeout: float = 120.0) -> list[int]:
        """Block until at least ``min_nodes`` nodes are connected; their ids."""
        deadline = time.monotonic() + timeout
        while True:
            ids = self.node_ids()
            if len(ids) >= min_nodes:
                return ids
            if time.monotonic() > deadline:
                raise TimeoutError(f"only {len(ids)} of {min_nodes} SuperNodes connected within {timeout:g} s")
            time.sleep(min(1.0, self.poll_interval * 5))

    def pool(self, every: int = 1) -> FlowerPool:
        """The clients, asked with a hello every ``every`` rounds (0: once)."""
        return FlowerPool(self, every)

    def discover(self, round_num: int) -> list[RemoteClient]:
        """Ask every connected node which client it serves; the clients in pool order."""
        from flwr.app import ConfigRecord, Message, RecordDict

        nodes = self.node_ids()
        self.missed &= set(nodes)  # ids the SuperLink has dropped are forgotten
        ttl = self.hello_timeout + self.grace
        msgs = [
            Message(RecordDict({"task": ConfigRecord({"format": WIRE_FORMAT, "round": int(round_num)})}), node, INFO,
                    ttl=ttl, group_id=f"{round_num}-info")
            for node in nodes
        ]
        limits = [min(self.hello_timeout, MISSED_HELLO_WAIT) if n in self.missed else self.hello_timeout for n in nodes]
        settled = dict(self.exchange(msgs, limits))
        answered = any(outcome == "reply" for outcome, _ in settled.values())
        clients: dict[str, RemoteClient] = {}
        for i, node in enumerate(nodes):
            outcome, msg = settled[i]
            if outcome != "reply":
                if answered and node not in self.missed:  # others answered: it is gone or stuck
                    log.warning("round %d: node %d did not answer the hello (%s); from now on it is waited for "
                                "%g s at most until it answers", round_num, node, msg, MISSED_HELLO_WAIT)
                    self.missed.add(node)
                elif not answered:
                    log.warning("round %d: node %d did not answer the hello (%s)", round_num, node, msg)
                continue
            self.missed.discard(node)
            try:
                info = NodeInfo.from_config(msg.content["reply"])
            except (KeyError, TypeError, ValueError) as exc:
                log.warning("round %d: node %d sent an unreadable hello reply (%s)", round_num, node, exc)
                continue
            self.infos[node] = info
            if info.client_id in clients:
                other = clients[info.client_id].node_id
                raise RuntimeError(
                    f"client {info.client_id!r} is served by two SuperNodes ({other} and {node}); "
                    "give each SuperNode its own data in its node config"
                )
            clients[info.client_id] = RemoteClient(info.client_id, info.num_scenes, node, info.partition_id)
        return sorted(clients.values(), key=pool_order)

    # --- the Runtime interface ---

    def query(
        self, weights: StateDict, tasks: Sequence[QueryTask], clients: Mapping[str, ClientData]
    ) -> Iterator[QueryReply | Failure]:
        return self._deliver(VALUES, weights, tasks, clients)  # type: ignore[return-value]

    def train(
        self, weights: StateDict, tasks: Sequence[TrainTask], clients: Mapping[str, ClientData]
    ) -> Iterator[TrainReply | Failure]:
        return self._deliver(TRAIN, weights, tasks, clients)  # type: ignore[return-value]

    def train_secure(
        self, weights: StateDict, tasks: Sequence[TrainTask], clients: Mapping[str, ClientData], config: SecAggConfig
    ) -> SecureRound:
        """Deliver train tasks through Flower's SecAgg+: the server gets only the mean update
        (see :mod:`fltp.fl.engine.runtimes.flower.secagg`)."""
        from .secagg import train_secure

        return train_secure(self, weights, tasks, clients, config)

    def close(self) -> None:
        """Nothing to release: the Grid belongs to the ServerApp."""

    # --- internals ---

    def _limit(self, task: TrainTask | QueryTask) -> float | None:
        if task.timeout:
            return float(task.timeout) + self.grace
        return self.reply_timeout

    def _deliver(
        self, kind: str, weights: StateDict, tasks: Sequence[Any], clients: Mapping[str, ClientData]
    ) -> Iterator[Any]:
        if not tasks:
            return
        from flwr.app import ConfigRecord, Message, RecordDict

        arrays = weights_record(weights)  # one record for every message of the phase
        msgs: list[Any] = []
        limits: list[float | None] = []
        early: dict[int, Failure] = {}
        for i, task in enumerate(tasks):
            client = clients.get(task.client_id)
            node = getattr(client, "node_id", None)
            if not isinstance(node, int):
                early[i] = Failure(task.client_id, "error", "client is not served by any SuperNode this round")
                msgs.append(None)
                limits.append(None)
                continue
            limit = self._limit(task)
            ttl = (limit + self.grace) if limit else None
            content = RecordDict({"arrays": arrays, "task": ConfigRecord(task_config(task, self.model))})
            msgs.append(Message(content, node, kind, ttl=ttl, group_id=str(task.round)))
            limits.append(limit)
        sendable = [i for i, m in enumerate(msgs) if m is not None]
        outcomes = self.exchange([msgs[i] for i in sendable], [limits[i] for i in sendable])
        # yield in task order, as soon as the task and those before it are settled
        pos = {i: k for k, i in enumerate(sendable)}
        results: dict[int, Any] = {}
        for i, task in enumerate(tasks):
            if i in early:
                yield early[i]
                continue
            while pos[i] not in results:
                k, outcome = next(outcomes)
                results[k] = outcome
                if outcome[0] == "timeout":  # dead or stuck: the next hello waits for it briefly only
                    self.missed.add(int(msgs[sendable[k]].metadata.dst_node_id))
            yield self._decode(task, *results.pop(pos[i]))
        for _ in outcomes:  # nothing is left; this closes the exchange (and its timing)
            pass

    def _decode(self, task: Any, outcome: str, msg: Any) -> Any:
        if outcome != "reply":
            return Failure(task.client_id, outcome, msg)  # type: ignore[arg-type]
        try:
            cfg = msg.content["reply"]
            reply = reply_from(cfg, msg.content.get("weights"), msg.content.get("update"))
        except (KeyError, TypeError, ValueError) as exc:
            return Failure(task.client_id, "error", f"unreadable reply: {type(exc).__name__}: {exc}")
        if reply.client_id != task.client_id:
            return Failure(task.client_id, "error", f"reply names client {reply.client_id!r}")
        want = TrainReply if isinstance(task, TrainTask) else QueryReply
        if not isinstance(reply, (want, Failure)):
            return Failure(task.client_id, "error", f"expected a {want.__name__}, got {type(reply).__name__}")
        return reply

    def exchange(self, msgs: Sequence[Any], limits: Sequence[float | None]) -> Iterator[tuple[int, tuple[str, Any]]]:
        """Push ``msgs``, then pull until each has a reply, an error or has run out of time.

        Yields ``(index, (outcome, payload))`` as each settles, where outcome is "reply"
        (payload: the reply message), "error" or "timeout" (payload: the reason). Every
        index is yielded exactly once.
        """
        if not msgs:
            return
        t0 = time.monotonic()
        self.stats.sent += len(msgs)
        try:
            pushed = list(self.grid.push_messages(msgs))
        except Exception as exc:  # noqa: BLE001 - the SuperLink refused the whole push: every task fails
            self.stats.dropped += len(msgs)
            for i in range(len(msgs)):
                yield i, ("error", f"could not send: {type(exc).__name__}: {exc}")
            return
        accepted = {p for p in pushed if p}
        waiting: dict[str, int] = {}  # message id -> index
        for i, m in enumerate(msgs):
            mid = m.metadata.message_id
            if mid and mid in accepted:
                waiting[mid] = i
                self.stats.count(m, sent=True)
            else:
                self.stats.dropped += 1
                yield i, ("error", f"not delivered: node {m.metadata.dst_node_id} is unknown to the SuperLink or gone")
        deadlines = {
            mid: (t0 + limits[i]) if limits[i] else math.inf for mid, i in waiting.items()
        }
        wait = self.poll_interval
        try:
            while waiting:
                try:
                    replies = list(self.grid.pull_messages(list(waiting)))
                except Exception as exc:  # noqa: BLE001 - a failed pull is retried until the deadline
                    log.warning("pulling replies failed (%s: %s); retrying", type(exc).__name__, exc)
                    replies = []
                for reply in replies:
                    mid = reply.metadata.reply_to_message_id
                    i = waiting.pop(mid, None)
                    if i is None:
                        continue
                    if reply.has_error():
                        self.stats.errors += 1
                        err = reply.error
                        yield i, ("error", f"Flower error {err.code}: {err.reason}")
                    else:
                        self.stats.replies += 1
                        self.stats.count(reply, sent=False)
                        yield i, ("reply", reply)
                now = time.monotonic()
                for mid in [m for m, d in deadlines.items() if m in waiting and now > d]:
                    i = waiting.pop(mid)
                    self.stats.timeouts += 1
                    yield i, ("timeout", f"no reply within {limits[i]:g} s")
                if waiting:
                    wait = self.poll_interval if replies else min(wait * 1.5, self.max_poll_interval)
                    nearest = min(deadlines[m] for m in waiting) - time.monotonic()
                    time.sleep(max(1e-3, min(wait, nearest)))
        finally:
            self.stats.seconds += time.monotonic() - t0
