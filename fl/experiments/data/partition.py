"""Client partitions of a scene cache: by city (the paper's), IID, or Dirichlet over a label.

A partition is a list of clients, each with an id, its scene ids and their city counts. It is
written as a JSON manifest (atomically) that any run can reuse, and opened against a scene
cache (:mod:`.argoverse`) as per-client scene lists, eagerly (:func:`load_partition`) or one
client at a time (:func:`open_partition`). :func:`reshard_by_client` rewrites a cache so
that each shard holds one client's scenes, after which loading a client reads only its own
one or two files. Every scheme is a pure function of the scene list and the seed.

The paper's split (``scheme="city"``): each city's training scenes shuffled and dealt into
``clients_per_city`` near-equal parts (sizes differ by at most one), so 50 PIT plus 50 MIA
clients; client ids are ``{CITY}-{k:02d}``. The cities are whatever the cache holds (v1.1's
two, AV2's six); for unequal cities the clients can instead follow each city's share.
"""

from __future__ import annotations

import hashlib
import json
import logging
import shutil
from collections import Counter
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Final, Literal

import numpy as np
from fltp.model import Scene, atomic_write_text, load_batch, save_scenes

from .cache import (
    CACHE_FORMAT,
    DEFAULT_SHARD_SIZE,
    MANIFEST_NAME,
    SceneRecord,
    cache_index,
    read_cache_manifest,
    read_format_json,
    write_cache_manifest,
)

log = logging.getLogger(__name__)

PARTITION_FORMAT: Final = "fltp-partition-v1"
Scheme = Literal["city", "iid", "dirichlet"]


@dataclass(frozen=True)
class ClientSpec:
    """One client of a partition."""

    client_id: str
    scene_ids: tuple[str, ...]
    cities: Mapping[str, int]  # city -> number of scenes

    @property
    def city(self) -> str | None:
        """The client's city when all its scenes share one, else None."""
        return next(iter(self.cities)) if len(self.cities) == 1 else None

    def __len__(self) -> int:
        return len(self.scene_ids)


@dataclass(frozen=True)
class Partition:
    scheme: str
    seed: int
    params: Mapping[str, Any]
    clients: tuple[ClientSpec, ...]
    split: str = "train"

    def client_ids(self) -> list[str]:
        return [c.client_id for c in self.clients]

    def sizes(self) -> dict[str, int]:
        return {c.client_id: len(c) for c in self.clients}

    def __getitem__(self, client_id: str) -> ClientSpec:
        for c in self.clients:
            if c.client_id == client_id:
                return c
        raise KeyError(f"no client {client_id!r} in this partition")


def _client(client_id: str, ids: Sequence[str], city_of: Mapping[str, str]) -> ClientSpec:
    counts = Counter(city_of[i] for i in ids)
    return ClientSpec(client_id, tuple(ids), dict(sorted(counts.items())))


def _records_by_id(records: Sequence[SceneRecord]) -> tuple[list[str], dict[str, str]]:
    ids = sorted(r.scene_id for r in records)  # the shuffles start from a fixed order
    if len(set(ids)) != len(ids):
        raise ValueError("partition: scene ids must be unique")
    return ids, {r.scene_id: r.city for r in records}


def proportional_counts(sizes: Mapping[str, int], total: int) -> dict[str, int]:
    """``total`` clients spread over the cities in proportion to their scene counts, at least
    one each (largest remainders; ties to the larger city, then by name)."""
    if total < len(sizes):
        raise ValueError(f"partition: {total} clients cannot cover {len(sizes)} cities with one client each")
    n = sum(sizes.values())
    quota = {c: total * k / n for c, k in sizes.items()}
    counts = {c: max(1, int(q)) for c, q in quota.items()}
    order = sorted(sizes, key=lambda c: (-(quota[c] - int(quota[c])), -sizes[c], c))
    while sum(counts.values()) < total:
        for c in order:
            if sum(counts.values()) == total:
                break
            counts[c] += 1
    while sum(counts.values()) > total:  # the one-client floor overshot: take from the largest quotas
        c = max((c for c in counts if counts[c] > 1), key=lambda c: (counts[c] - quota[c], c))
        counts[c] -= 1
    return counts


def partition_by_city(
    records: Sequence[SceneRecord], clients_per_city: int = 50, seed: int = 0, num_clients: int | None = None
) -> Partition:
    """The paper's split: per city, the scenes shuffled and dealt into near-equal parts;
    ``clients_per_city`` parts in every city, or, with ``num_clients``, that many clients in
    all, spread over the cities in proportion to their scenes (:func:`proportional_counts`:
    AV2's six cities are of unequal size)."""
    if clients_per_city < 1:
        raise ValueError(f"clients_per_city must be >= 1, got {clients_per_city}")
    ids, city_of = _records_by_id(records)
    cities = sorted(set(city_of.values()))
    sizes = Counter(city_of.values())
    per_city = (proportional_counts({c: sizes[c] for c in cities}, num_clients) if num_clients is not None
                else dict.fromkeys(cities, clients_per_city))
    clients = []
    for k, city in enumerate(cities):
        mine = np.array([i for i in ids if city_of[i] == city], dtype=object)
        if len(mine) < per_city[city]:
            wanted = (f"its {per_city[city]} of --num-clients {num_clients} (proportional)" if num_clients is not None
                      else f"--clients-per-city {clients_per_city}")
            raise ValueError(f"partition: {city} has {len(mine)} scenes, fewer than {wanted}")
        rng = np.random.default_rng([seed, k])
        for c, part in enumerate(np.array_split(mine[rng.permutation(len(mine))], per_city[city])):
            clients.append(_client(f"{city}-{c:02d}", list(part), city_of))
    params = {"clients_per_city": clients_per_city} if num_clients is None else {"num_clients": num_clients, "proportional": True}
    return Partition("city", seed, params, tuple(clients))


def partition_iid(records: Sequence[SceneRecord], num_clients: int, seed: int = 0) -> Partition:
    """All scenes shuffled and dealt into ``num_clients`` near-equal parts."""
    if num_clients < 1:
        raise ValueError(f"num_clients must be >= 1, got {num_clients}")
    ids, city_of = _records_by_id(records)
    if len(ids) < num_clients:
        raise ValueError(f"partition: {len(ids)} scenes, fewer than {num_clients} clients")
    order = np.array(ids, dtype=object)[np.random.default_rng(seed).permutation(len(ids))]
    clients = [_client(f"client-{c:03d}", list(p), city_of) for c, p in enumerate(np.array_split(order, num_clients))]
    return Partition("iid", seed, {"num_clients": num_clients}, tuple(clients))


def partition_dirichlet(
    records: Sequence[SceneRecord],
    num_clients: int,
    alpha: float,
    seed: int = 0,
    labels: Mapping[str, str] | None = None,
    min_size: int = 1,
    max_tries: int = 1000,
) -> Partition:
    """Label skew: per label, shares over the clients drawn from Dirichlet(alpha), redrawn
    until every client holds at least ``min_size`` scenes. ``labels`` maps scene id to label
    (default: the city)."""
    if num_clients < 1 or alpha <= 0:
        raise ValueError(f"need num_clients >= 1 and alpha > 0, got {num_clients} and {alpha}")
    ids, city_of = _records_by_id(records)
    labels = dict(labels) if labels is not None else city_of
    missing = [i for i in ids if i not in labels]
    if missing:
        raise ValueError(f"partition: scene {missing[0]!r} (and {len(missing) - 1} more) has no label")
    rng = np.random.default_rng(seed)
    classes = sorted({labels[i] for i in ids})
    by_class = {c: np.array([i for i in ids if labels[i] == c], dtype=object) for c in classes}
    for _ in range(max_tries):
        parts: list[list[str]] = [[] for _ in range(num_clients)]
        for c in classes:
            members = by_class[c][rng.permutation(len(by_class[c]))]
            shares = rng.dirichlet(np.full(num_clients, alpha))
            cuts = (np.cumsum(shares)[:-1] * len(members)).astype(int)
            for k, chunk in enumerate(np.split(members, cuts)):
                parts[k] += list(chunk)
        if min(len(p) for p in parts) >= min_size:
            break
    else:
        raise ValueError(
            f"partition: no Dirichlet({alpha}) draw in {max_tries} gave every one of {num_clients} clients "
            f"{min_size} scene(s); raise alpha or lower the number of clients"
        )
    clients = [_client(f"client-{k:03d}", p, city_of) for k, p in enumerate(parts)]
    return Partition("dirichlet", seed, {"num_clients": num_clients, "alpha": alpha, "min_size": min_size}, tuple(clients))


def make_partition(
    records: Sequence[SceneRecord],
    scheme: Scheme,
    seed: int = 0,
    clients_per_city: int = 50,
    num_clients: int = 100,
    alpha: float = 0.5,
    proportional: bool = False,
) -> Partition:
    """One of the schemes by name (the CLI's entry point); ``proportional`` makes the city
    scheme spread ``num_clients`` over the cities by their share of the scenes."""
    if scheme == "city":
        return partition_by_city(records, clients_per_city, seed, num_clients if proportional else None)
    if scheme == "iid":
        return partition_iid(records, num_clients, seed)
    if scheme == "dirichlet":
        return partition_dirichlet(records, num_clients, alpha, seed)
    raise ValueError(f"unknown partition scheme {scheme!r}; choose city, iid or dirichlet")


# ---------------------------------------------------------------- manifests


def write_partition(path: str | Path, partition: Partition, split: str | None = None) -> None:
    """Write the partition as a JSON manifest (atomically)."""
    head = {
        "format": PARTITION_FORMAT,
        "scheme": partition.scheme,
        "seed": partition.seed,
        "params": dict(partition.params),
        "split": split or partition.split,
    }
    clients = [
        json.dumps({"id": c.client_id, "city": c.city, "cities": dict(c.cities), "num_scenes": len(c),
                    "scene_ids": list(c.scene_ids)})
        for c in partition.clients
    ]
    # one line per client keeps a 200,000-scene manifest readable and diffable
    text = json.dumps(head, indent=1)[:-2] + ',\n "clients": [\n  ' + ",\n  ".join(clients) + "\n ]\n}\n"
    atomic_write_text(path, text)


def read_partition(path: str | Path) -> Partition:
    """A partition manifest written by :func:`write_partition`."""
    path = Path(path)
    doc = read_format_json(
        path, PARTITION_FORMAT,
        missing=f"no partition manifest; make one with 'fltp argoverse partition CACHE --out {path}'",
        redo="write the partition again",
    )
    clients = tuple(ClientSpec(c["id"], tuple(c["scene_ids"]), dict(c["cities"])) for c in doc["clients"])
    return Partition(doc["scheme"], int(doc["seed"]), dict(doc["params"]), clients, doc.get("split", "train"))


# ---------------------------------------------------------------- loading clients


def _as_partition(partition: Partition | str | Path) -> Partition:
    return partition if isinstance(partition, Partition) else read_partition(partition)


def _locate(partition: Partition, cache_dir: str | Path) -> dict[str, SceneRecord]:
    where = {r.scene_id: r for r in cache_index(cache_dir)}
    for c in partition.clients:
        for sid in c.scene_ids:
            if sid not in where:
                raise ValueError(
                    f"{Path(cache_dir)}: scene {sid!r} of client {c.client_id} is not in the cache; "
                    "prepare the same split the partition was made from"
                )
    return where


def _load(records: Sequence[SceneRecord], cache_dir: Path) -> list[Scene]:
    """The scenes at ``records``, in their order, reading each shard once."""
    by_shard: dict[str, list[int]] = {}
    for k, r in enumerate(records):
        by_shard.setdefault(r.shard, []).append(k)
    out: list[Scene | None] = [None] * len(records)
    for shard, ks in by_shard.items():
        scenes = load_batch(cache_dir / shard).split()
        for k in ks:
            out[k] = scenes[records[k].row]
    return out  # type: ignore[return-value]


def load_partition(partition: Partition | str | Path, cache_dir: str | Path) -> dict[str, list[Scene]]:
    """Every client's scenes (client id -> scenes in manifest order), each shard read once."""
    partition, cache_dir = _as_partition(partition), Path(cache_dir)
    where = _locate(partition, cache_dir)
    flat = [where[s] for c in partition.clients for s in c.scene_ids]
    scenes = iter(_load(flat, cache_dir))
    return {c.client_id: [next(scenes) for _ in c.scene_ids] for c in partition.clients}


@dataclass(frozen=True)
class ClientData:
    """One client's scenes, read from the cache on :meth:`load` (not kept)."""

    spec: ClientSpec
    cache_dir: Path
    records: tuple[SceneRecord, ...] = field(repr=False)

    @property
    def client_id(self) -> str:
        return self.spec.client_id

    @property
    def shards(self) -> list[str]:
        return sorted({r.shard for r in self.records})

    def __len__(self) -> int:
        return len(self.records)

    def load(self) -> list[Scene]:
        return _load(self.records, self.cache_dir)


def open_partition(partition: Partition | str | Path, cache_dir: str | Path) -> dict[str, ClientData]:
    """Client id -> :class:`ClientData` that reads its scenes when asked (see
    :func:`reshard_by_client` for a cache where that reads only the client's own shards)."""
    partition, cache_dir = _as_partition(partition), Path(cache_dir)
    where = _locate(partition, cache_dir)
    return {c.client_id: ClientData(c, cache_dir, tuple(where[s] for s in c.scene_ids)) for c in partition.clients}


def reshard_by_client(
    partition: Partition | str | Path, cache_dir: str | Path, out_dir: str | Path, shard_size: int = DEFAULT_SHARD_SIZE
) -> Path:
    """Copy the partition's scenes into a new cache whose shards each hold one client's scenes
    (``{client}-{k:03d}.npz``, in manifest order), so that loading a client reads only those.

    Two passes with bounded memory: each source shard is read once and its scenes are parked
    per client in fragments; then each client's fragments become its shards. The new cache
    has the same manifest format, so :func:`open_partition` and :func:`load_partition` take
    it in place of the old one. A finished copy is left as it is.
    """
    partition, cache_dir, out_dir = _as_partition(partition), Path(cache_dir), Path(out_dir)
    source = read_cache_manifest(cache_dir)
    plan = f"by-client:{source['plan']}:{shard_size}:" + _digest(partition)
    if (out_dir / MANIFEST_NAME).is_file() and read_cache_manifest(out_dir).get("plan") == plan:
        return out_dir
    where = _locate(partition, cache_dir)
    owner = {sid: c.client_id for c in partition.clients for sid in c.scene_ids}
    frag_dir = out_dir / ".fragments"
    shutil.rmtree(frag_dir, ignore_errors=True)
    by_shard: dict[str, list[str]] = {}
    for sid in owner:
        by_shard.setdefault(where[sid].shard, []).append(sid)
    fragments: dict[str, list[Path]] = {}
    for shard, sids in sorted(by_shard.items()):
        scenes = {s.scene_id: s for s in load_batch(cache_dir / shard).split()}
        per_client: dict[str, list[Scene]] = {}
        for sid in sids:
            per_client.setdefault(owner[sid], []).append(scenes[sid])
        for cid, part in per_client.items():
            path = frag_dir / f"{cid}--{shard}"
            save_scenes(path, part)
            fragments.setdefault(cid, []).append(path)
    manifest: dict[str, Any] = {"format": CACHE_FORMAT, "split": source["split"], "plan": plan,
                                "shard_size": shard_size, "files": source["files"], "shards": {}}
    for c in partition.clients:
        have = {s.scene_id: s for f in fragments.get(c.client_id, []) for s in load_batch(f).split()}
        scenes = [have[sid] for sid in c.scene_ids]
        for k in range(0, len(scenes), shard_size):
            name, part = f"{c.client_id}-{k // shard_size:03d}.npz", scenes[k : k + shard_size]
            save_scenes(out_dir / name, part)
            manifest["shards"][name] = {"file": name, "scenes": [[s.scene_id, s.source] for s in part], "skipped": {}}
    manifest["shards_expected"] = len(manifest["shards"])
    write_cache_manifest(out_dir, manifest)
    shutil.rmtree(frag_dir, ignore_errors=True)
    return out_dir


def _digest(partition: Partition) -> str:
    h = hashlib.sha256()
    for c in partition.clients:
        h.update(c.client_id.encode() + b"\0" + "\0".join(c.scene_ids).encode() + b"\1")
    return h.hexdigest()[:16]


def iter_clients(partition: Partition | str | Path, cache_dir: str | Path) -> Iterator[tuple[str, list[Scene]]]:
    """(client id, scenes) one client at a time."""
    for cid, client in open_partition(partition, cache_dir).items():
        yield cid, client.load()
