"""Argoverse v1.1 and Argoverse 2 data for federated training: the map readers and lane
queries, the HiVT preprocessing into cached scene shards (:mod:`.cache`, shared by both),
and the client partitions (by city, IID, Dirichlet).

The flow, from Python (the ``fltp argoverse prepare|partition`` commands do the same)::

    prepare("data/argoverse", "train", "cache/train", workers=8)       # resumable
    partition = make_partition(cache_index("cache/train"), "city", seed=0, clients_per_city=50)
    write_partition("cache/train/partition-city.json", partition)
    clients = load_partition("cache/train/partition-city.json", "cache/train")  # id -> scenes

Argoverse 2 is the same with :func:`fltp.fl.experiments.data.av2.prepare` (``fltp av2 prepare|partition``)::

    av2.prepare("data/av2", "train", "cache/av2-train", workers=8)     # 50 + 60 step scenes

or, one client at a time from a cache with one shard set per client::

    reshard_by_client(partition, "cache/train", "cache/train-by-client")
    for client_id, data in open_partition(partition, "cache/train-by-client").items():
        scenes = data.load()
"""

from . import av2
from .argoverse import ArgoverseDataError, prepare, read_sequence, scene_from_csv, split_files
from .argoverse_map import (
    CITY_IDS,
    CityMap,
    MapError,
    hallucinated_boxes,
    load_city_map,
    load_maps,
    read_vector_map,
)
from .av2 import Av2DataError, read_scenario, scene_from_scenario
from .av2_map import Av2MapError, LogMap, read_log_map
from .cache import (
    PrepareReport,
    SceneRecord,
    SourceDataError,
    cache_index,
    iter_cached,
    read_cache_manifest,
)
from .partition import (
    ClientData,
    ClientSpec,
    Partition,
    iter_clients,
    load_partition,
    make_partition,
    open_partition,
    partition_by_city,
    partition_dirichlet,
    partition_iid,
    read_partition,
    reshard_by_client,
    write_partition,
)

__all__ = [
    "CITY_IDS",
    "ArgoverseDataError",
    "Av2DataError",
    "Av2MapError",
    "CityMap",
    "ClientData",
    "ClientSpec",
    "LogMap",
    "MapError",
    "Partition",
    "PrepareReport",
    "SceneRecord",
    "SourceDataError",
    "av2",
    "cache_index",
    "hallucinated_boxes",
    "iter_cached",
    "iter_clients",
    "load_city_map",
    "load_maps",
    "load_partition",
    "make_partition",
    "open_partition",
    "partition_by_city",
    "partition_dirichlet",
    "partition_iid",
    "prepare",
    "read_log_map",
    "read_cache_manifest",
    "read_partition",
    "read_scenario",
    "read_sequence",
    "read_vector_map",
    "reshard_by_client",
    "scene_from_csv",
    "scene_from_scenario",
    "split_files",
    "write_partition",
]
