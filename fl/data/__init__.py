"""Argoverse v1.1 data for federated training: the map reader and lane query, the HiVT
preprocessing into cached scene shards, and the client partitions (by city, IID, Dirichlet).

The flow, from Python (the ``fltp argoverse prepare|partition`` commands do the same)::

    prepare("data/argoverse", "train", "cache/train", workers=8)       # resumable
    partition = make_partition(cache_index("cache/train"), "city", seed=0, clients_per_city=50)
    write_partition("cache/train/partition-city.json", partition)
    clients = load_partition("cache/train/partition-city.json", "cache/train")  # id -> scenes

or, one client at a time from a cache with one shard set per client::

    reshard_by_client(partition, "cache/train", "cache/train-by-client")
    for client_id, data in open_partition(partition, "cache/train-by-client").items():
        scenes = data.load()
"""

from .argoverse import (
    ArgoverseDataError,
    PrepareReport,
    SceneRecord,
    cache_index,
    iter_cached,
    prepare,
    read_manifest,
    read_sequence,
    scene_from_csv,
    split_files,
)
from .argoverse_map import (
    CITY_IDS,
    CityMap,
    MapError,
    hallucinated_boxes,
    load_city_map,
    load_maps,
    read_vector_map,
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
    "CITY_IDS", "ArgoverseDataError", "CityMap", "ClientData", "ClientSpec", "MapError", "Partition",
    "PrepareReport", "SceneRecord", "cache_index", "hallucinated_boxes", "iter_cached", "iter_clients",
    "load_city_map", "load_maps", "load_partition", "make_partition", "open_partition", "partition_by_city",
    "partition_dirichlet", "partition_iid", "prepare", "read_manifest", "read_partition", "read_sequence",
    "read_vector_map", "reshard_by_client", "scene_from_csv", "split_files", "write_partition",
]
