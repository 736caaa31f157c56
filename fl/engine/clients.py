"""Clients and the population they come from.

A client is an id, a local dataset of scenes that may grow between rounds, and its size K_c
at the time of a round. :class:`ClientData` is the protocol every data source implements
(Argoverse city partitions, SUMO egos); :class:`ClientPool` gives the clients available in a
round (SUMO egos leave and join). The server only ever sees :class:`ClientInfo` (id and
size) when it selects; scenes are read by the runtime that trains the client.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol, runtime_checkable

from fltp.model import Scene


@runtime_checkable
class ClientData(Protocol):
    """One client's local dataset.

    ``num_scenes`` is K_c now; ``scenes()`` returns the scenes (the first ``num_scenes`` of
    them are the round's dataset if the set grows while a round runs). Implementations may
    load lazily; they must be picklable to run in worker processes.
    """

    @property
    def client_id(self) -> str: ...

    @property
    def num_scenes(self) -> int: ...

    def scenes(self) -> Sequence[Scene]: ...


@dataclass(frozen=True)
class ClientInfo:
    """What a selection strategy sees of a client: its id and its size K_c this round."""

    client_id: str
    num_scenes: int


class InMemoryClient:
    """A client whose scenes are held in memory (tests, benchmarks, small partitions).
    ``add`` appends scenes, so the dataset can grow between rounds."""

    def __init__(self, client_id: str, scenes: Iterable[Scene] = ()) -> None:
        self._id = str(client_id)
        self._scenes = list(scenes)

    @property
    def client_id(self) -> str:
        return self._id

    @property
    def num_scenes(self) -> int:
        return len(self._scenes)

    def scenes(self) -> Sequence[Scene]:
        return list(self._scenes)

    def add(self, scenes: Iterable[Scene]) -> None:
        self._scenes.extend(scenes)

    def __repr__(self) -> str:
        return f"InMemoryClient({self._id!r}, {self.num_scenes} scenes)"


class LazyClient:
    """A client whose scenes are built on demand by ``loader`` (not kept between calls), with
    a known size. ``loader`` must be picklable for worker processes (a top-level function or
    a ``functools.partial`` of one)."""

    def __init__(self, client_id: str, num_scenes: int, loader: Callable[[], Sequence[Scene]]) -> None:
        self._id = str(client_id)
        self._n = int(num_scenes)
        self._loader = loader

    @property
    def client_id(self) -> str:
        return self._id

    @property
    def num_scenes(self) -> int:
        return self._n

    def scenes(self) -> Sequence[Scene]:
        scenes = list(self._loader())
        if len(scenes) < self._n:
            raise ValueError(f"client {self._id!r}: loader gave {len(scenes)} scenes, expected {self._n}")
        return scenes[: self._n]

    def __repr__(self) -> str:
        return f"LazyClient({self._id!r}, {self._n} scenes)"


class ShardClient:
    """A client whose dataset is a list of scene shards (``fltp.model.save_scenes`` files),
    read when the client trains. The size is counted once from the shards' headers."""

    def __init__(self, client_id: str, paths: Sequence[str | os.PathLike[str]]) -> None:
        self._id = str(client_id)
        self._paths = [Path(p) for p in paths]
        self._n: int | None = None

    @property
    def client_id(self) -> str:
        return self._id

    @property
    def num_scenes(self) -> int:
        if self._n is None:
            from fltp.model import load_batch

            self._n = sum(load_batch(p).num_scenes for p in self._paths)
        return self._n

    def scenes(self) -> Sequence[Scene]:
        from fltp.model import load_scenes

        return [s for p in self._paths for s in load_scenes(p)]


class PooledClient:
    """Every scene of several clients as one (the centralised baseline)."""

    def __init__(self, client_id: str, clients: Sequence[ClientData]) -> None:
        self._id = str(client_id)
        self._clients = list(clients)

    @property
    def client_id(self) -> str:
        return self._id

    @property
    def num_scenes(self) -> int:
        return sum(c.num_scenes for c in self._clients)

    def scenes(self) -> Sequence[Scene]:
        return [s for c in self._clients for s in list(c.scenes())[: c.num_scenes]]


@runtime_checkable
class ClientPool(Protocol):
    """The population: which clients can take part in a round (with their current data).

    ``available(r)`` is called once at the start of round r. A pool whose population or
    data change over rounds may also define ``state_dict()``/``load_state_dict(state)``;
    the server then keeps that state in its checkpoints and restores it on resume.
    """

    def available(self, round_num: int) -> Sequence[ClientData]: ...


class StaticPool:
    """A fixed list of clients, each available in a round unless ``availability(round, id)``
    says otherwise."""

    def __init__(
        self,
        clients: Sequence[ClientData],
        availability: Callable[[int, str], bool] | None = None,
    ) -> None:
        ids = [c.client_id for c in clients]
        if len(set(ids)) != len(ids):
            dup = sorted({i for i in ids if ids.count(i) > 1})
            raise ValueError(f"client ids must be unique; repeated: {dup[:5]}")
        self._clients = list(clients)
        self._availability = availability

    @property
    def clients(self) -> list[ClientData]:
        return list(self._clients)

    def available(self, round_num: int) -> Sequence[ClientData]:
        if self._availability is None:
            return list(self._clients)
        return [c for c in self._clients if self._availability(round_num, c.client_id)]


def as_pool(clients: ClientPool | Sequence[ClientData]) -> ClientPool:
    """A pool from a pool or from a plain list of clients."""
    if isinstance(clients, ClientPool) and not isinstance(clients, (list, tuple)):
        return clients
    return StaticPool(list(clients))  # type: ignore[arg-type]


def client_infos(clients: Sequence[ClientData]) -> list[ClientInfo]:
    """Id and size of each client with data (clients with no scenes cannot train and are left
    out of selection)."""
    infos = [ClientInfo(c.client_id, int(c.num_scenes)) for c in clients]
    return [i for i in infos if i.num_scenes > 0]


def fingerprint(infos: Sequence[ClientInfo], validation_ids: Sequence[str], extra: Mapping[str, str] | None = None) -> str:
    """A short hash of the client ids, sizes and validation scene ids (the run's data)."""
    h = hashlib.sha256()
    for info in sorted(infos, key=lambda i: i.client_id):
        h.update(f"{info.client_id}:{info.num_scenes};".encode())
    h.update(b"|")
    for sid in validation_ids:
        h.update(f"{sid};".encode())
    for k, v in sorted((extra or {}).items()):
        h.update(f"|{k}={v}".encode())
    return h.hexdigest()[:16]


def scene_digests(scenes: Iterable[Scene]) -> set[str]:
    """Content hashes of scenes (where the ego stood, when, and every track), so that two
    datasets can be checked for shared scenes whatever their scene ids say."""
    out = set()
    for scene in scenes:
        h = hashlib.sha1(usedforsecurity=False)
        h.update(scene.origin.numpy().tobytes())
        h.update(f"{scene.theta:.6f}:{scene.timestamp:.3f}".encode())
        h.update(scene.positions.numpy().tobytes())
        h.update(scene.padding_mask.numpy().tobytes())
        out.add(h.hexdigest())
    return out


#: the share of a validation set that may coincide with a pretraining set: two fleets of one
#: scenario record identical scenes where vehicles wait at the same signals at the same time
#: (a red light's queue does not move); more than this and the sets are not disjoint
SHARED_SCENE_TOLERANCE = 0.01


def shared_scenes(pretraining: set[str], validation: set[str], where: str) -> int:
    """How many scene digests ``pretraining`` shares with ``validation``; more than
    :data:`SHARED_SCENE_TOLERANCE` of the validation set raises, naming ``where``."""
    shared = len(pretraining & validation)
    if shared > SHARED_SCENE_TOLERANCE * len(validation):
        raise ValueError(f"{where}: the pretraining set shares {shared} of {len(validation)} validation scenes "
                         f"(more than {SHARED_SCENE_TOLERANCE:.0%}); pretrain on a disjoint fleet (another "
                         "seed_offset, scenario or dir)")
    return shared
