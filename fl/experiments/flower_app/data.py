"""Which client a SuperNode serves: its data, chosen by the node config.

One of (node config first, then the run config for the keys a whole federation shares):

* ``ego-dir = "DIR"``: one SUMO ego's recorded dataset (``fltp simulate --out``), opened
  afresh for every message, so K_c follows the recording as it grows; client id = the ego;
* ``shards = "a.npz,b.npz"`` (comma-separated scene shards, ``fltp.model.save_scenes``
  files), with an optional ``client-id`` (default: the first shard's name);
* ``partition-id = N`` with ``partition-file`` (a partition manifest,
  ``fltp.fl.experiments.data.partition``) and ``cache-dir`` (its scene cache): the partition's N-th
  client (or ``client-id = "PIT-03"`` to name it);
* ``partition-id = N`` with ``synthetic-scenes = K``: generated scenes, client ``cN`` with
  ``K + N % 3`` scenes from seed ``synthetic-seed + N`` (tests, benchmarks, demos).

Flower's simulation gives every virtual node ``partition-id`` and ``num-partitions``; the
shared keys then come from the run config.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from fltp.fl.engine.clients import ClientData, InMemoryClient, ShardClient
from fltp.model import Scene, synthetic_scenes

#: keys a run config may set for every node of a federation
SHARED_KEYS = ("partition-file", "cache-dir", "synthetic-scenes", "synthetic-seed")
#: scene sizes of generated clients (small: tests run them on two cores)
SYNTHETIC_KWARGS: Mapping[str, Any] = {"agents": (3, 8), "lane_vectors": (20, 60)}


def synthetic_client(partition_id: int, base_scenes: int = 4, seed: int = 0) -> InMemoryClient:
    """The generated client a node with ``partition-id`` serves (the in-process twin of a
    synthetic SuperNode)."""
    n = int(base_scenes) + int(partition_id) % 3
    return InMemoryClient(f"c{partition_id}", synthetic_scenes(n, seed=int(seed) + int(partition_id), **SYNTHETIC_KWARGS))


def synthetic_clients(num_clients: int, base_scenes: int = 4, seed: int = 0) -> list[InMemoryClient]:
    return [synthetic_client(i, base_scenes, seed) for i in range(num_clients)]


class EgoClient:
    """A recorded SUMO ego's dataset, re-read on every access (it may still be growing)."""

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        self._dataset()  # fail early on a bad folder

    def _dataset(self) -> Any:
        from fltp.cosim.dataset import LocalDataset

        return LocalDataset.open(self.root)

    @property
    def client_id(self) -> str:
        return str(self._dataset().id)

    @property
    def num_scenes(self) -> int:
        return int(self._dataset().num_scenes)

    def scenes(self) -> Sequence[Scene]:
        return self._dataset().scenes()


class PartitionClient:
    """One client of a partition manifest, read from its scene cache when it trains."""

    def __init__(self, data: Any) -> None:
        self._data = data  # fltp.fl.experiments.data.partition.ClientData

    @property
    def client_id(self) -> str:
        return str(self._data.client_id)

    @property
    def num_scenes(self) -> int:
        return len(self._data)

    def scenes(self) -> Sequence[Scene]:
        return self._data.load()


def _get(key: str, node: Mapping[str, Any], run: Mapping[str, Any]) -> Any:
    if key in node:
        return node[key]
    if key in SHARED_KEYS:
        return run.get(key)
    return None


def describe(node_config: Mapping[str, Any]) -> str:
    keys = ", ".join(f"{k}={v!r}" for k, v in sorted(node_config.items()))
    return keys or "(empty)"


def client_from_config(
    node_config: Mapping[str, Any], run_config: Mapping[str, Any] | None = None
) -> tuple[ClientData, int | None, str]:
    """The client a node serves: (data, partition id or None, source kind)."""
    run = dict(run_config or {})
    node = dict(node_config)
    ego = _get("ego-dir", node, run)
    if ego:
        return EgoClient(str(ego)), None, "ego"
    shards = _get("shards", node, run)
    if shards:
        paths = [p.strip() for p in str(shards).split(",") if p.strip()]
        if not paths:
            raise ValueError("node config 'shards' names no files")
        missing = [p for p in paths if not Path(p).is_file()]
        if missing:
            raise FileNotFoundError(f"node config 'shards': no such file(s): {', '.join(missing)}")
        cid = _get("client-id", node, run) or Path(paths[0]).stem
        return ShardClient(str(cid), paths), None, "shards"
    pid_raw = _get("partition-id", node, run)
    pid = None if pid_raw is None else int(pid_raw)
    partition_file = _get("partition-file", node, run)
    if partition_file:
        from fltp.fl.experiments.data.partition import open_partition, read_partition

        cache_dir = _get("cache-dir", node, run)
        if not cache_dir:
            raise ValueError("node config: 'partition-file' needs 'cache-dir' (the partition's scene cache)")
        partition = read_partition(str(partition_file))
        cid = _get("client-id", node, run)
        if cid is None:
            if pid is None:
                raise ValueError("node config: 'partition-file' needs 'partition-id' or 'client-id'")
            if not 0 <= pid < len(partition.clients):
                raise ValueError(f"node config: partition-id {pid} is not in [0, {len(partition.clients)})")
            cid = partition.clients[pid].client_id
        else:
            ids = [c.client_id for c in partition.clients]
            if cid not in ids:
                raise ValueError(f"node config: client-id {cid!r} is not in {partition_file}")
            pid = ids.index(str(cid))
        data = open_partition(partition, str(cache_dir))[str(cid)]
        return PartitionClient(data), pid, "partition"
    synthetic = _get("synthetic-scenes", node, run)
    if synthetic and pid is not None:
        seed = int(_get("synthetic-seed", node, run) or 0)
        return synthetic_client(pid, int(synthetic), seed), pid, "synthetic"
    raise ValueError(
        "the node config names no data: set 'ego-dir', 'shards', or 'partition-id' with 'partition-file' "
        f"and 'cache-dir' (or 'synthetic-scenes'); got {describe(node)}"
    )
