"""Client partitions: counts, determinism, manifests, and loading clients from a cache."""

from __future__ import annotations

import json
from collections import Counter

import numpy as np
import pytest
import torch
from argoverse_fixtures import make_dataset
from fltp.fl.experiments.data import SceneRecord, cache_index, prepare
from fltp.fl.experiments.data.partition import (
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


def _records(pit=1003, mia=1170):
    ids = [(f"{k}", "PIT") for k in range(pit)] + [(f"{pit + k}", "MIA") for k in range(mia)]
    return [SceneRecord(sid, city, f"s{k // 500}.npz", k % 500) for k, (sid, city) in enumerate(ids)]


def _check_cover(partition, records):
    ids = [s for c in partition.clients for s in c.scene_ids]
    assert len(ids) == len(set(ids)) == len(records)
    assert set(ids) == {r.scene_id for r in records}


def test_city_partition_is_the_papers_split():
    records = _records()
    p = partition_by_city(records, clients_per_city=50, seed=7)
    _check_cover(p, records)
    assert len(p.clients) == 100
    city_of = {r.scene_id: r.city for r in records}
    for city, total in (("PIT", 1003), ("MIA", 1170)):
        mine = [c for c in p.clients if c.client_id.startswith(city)]
        assert len(mine) == 50 and all(c.city == city for c in mine)
        assert all(city_of[s] == city for c in mine for s in c.scene_ids)
        sizes = [len(c) for c in mine]
        assert sum(sizes) == total and max(sizes) - min(sizes) <= 1
    assert p.client_ids()[:2] == ["MIA-00", "MIA-01"]
    # deterministic from the seed, and not from the records' order
    again = partition_by_city(list(reversed(records)), clients_per_city=50, seed=7)
    assert again.clients == p.clients
    assert partition_by_city(records, clients_per_city=50, seed=8).clients != p.clients
    with pytest.raises(ValueError, match="fewer than --clients-per-city"):
        partition_by_city(_records(pit=10, mia=100), clients_per_city=20)


def test_iid_partition():
    records = _records()
    p = partition_iid(records, num_clients=30, seed=1)
    _check_cover(p, records)
    sizes = [len(c) for c in p.clients]
    assert len(sizes) == 30 and max(sizes) - min(sizes) <= 1
    assert any(c.city is None for c in p.clients)  # clients mix the cities
    assert partition_iid(records, num_clients=30, seed=1) == p


def test_dirichlet_partition_skews_labels():
    records = _records()
    p = partition_dirichlet(records, num_clients=20, alpha=0.1, seed=3)
    _check_cover(p, records)
    assert min(len(c) for c in p.clients) >= 1
    assert partition_dirichlet(records, num_clients=20, alpha=0.1, seed=3) == p
    pit_share = [c.cities.get("PIT", 0) / len(c) for c in p.clients]
    assert np.mean([s < 0.1 or s > 0.9 for s in pit_share]) > 0.5  # most clients nearly one city
    mild = partition_dirichlet(records, num_clients=20, alpha=100.0, seed=3)
    assert np.mean([abs(c.cities.get("PIT", 0) / len(c) - 0.46) < 0.15 for c in mild.clients]) > 0.8
    labels = {r.scene_id: str(int(r.scene_id) % 3) for r in records}
    _check_cover(partition_dirichlet(records, 10, 1.0, seed=0, labels=labels), records)
    with pytest.raises(ValueError, match="raise alpha"):
        partition_dirichlet(_records(pit=5, mia=5), num_clients=9, alpha=0.01, min_size=1, max_tries=5)


def test_manifest_round_trip(tmp_path):
    p = make_partition(_records(), "city", seed=2, clients_per_city=5)
    write_partition(tmp_path / "p.json", p)
    assert read_partition(tmp_path / "p.json") == p
    doc = json.loads((tmp_path / "p.json").read_text())
    assert doc["format"] == "fltp-partition-v1" and doc["scheme"] == "city" and doc["seed"] == 2
    assert {c["id"]: c["city"] for c in doc["clients"]}["PIT-03"] == "PIT"
    assert sum(c["num_scenes"] for c in doc["clients"]) == 2173
    assert not [f for f in tmp_path.iterdir() if f.name != "p.json"]  # no temporary left behind
    with pytest.raises(FileNotFoundError, match="fltp argoverse partition"):
        read_partition(tmp_path / "missing.json")


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    root = make_dataset(tmp_path_factory.mktemp("argoverse"), {"train": 16}, tracks=(3, 8))
    out = tmp_path_factory.mktemp("cache")
    prepare(root, "train", out, workers=1, shard_size=5, progress=False)
    return out


def test_load_partition_from_the_cache(cache, tmp_path):
    p = make_partition(cache_index(cache), "city", seed=0, clients_per_city=3)
    write_partition(tmp_path / "p.json", p)
    clients = load_partition(tmp_path / "p.json", cache)
    assert list(clients) == p.client_ids()
    for spec in p.clients:
        assert [s.scene_id for s in clients[spec.client_id]] == list(spec.scene_ids)
        assert Counter(s.source for s in clients[spec.client_id]) == Counter(spec.cities)
    lazy = open_partition(p, cache)
    first = p.client_ids()[0]
    assert len(lazy[first]) == len(p[first])
    assert [s.scene_id for s in lazy[first].load()] == list(p[first].scene_ids)

    by_client = reshard_by_client(p, cache, tmp_path / "by-client", shard_size=2)
    again = open_partition(p, by_client)
    for cid, data in again.items():
        assert all(name.startswith(cid) for name in data.shards)
        for a, b in zip(data.load(), clients[cid]):
            assert a.scene_id == b.scene_id and torch.equal(a.positions, b.positions)
            assert torch.equal(a.lane_actor_index, b.lane_actor_index)
    assert not (by_client / ".fragments").exists()
    assert len(cache_index(by_client, require_complete=True)) == 16


def test_partition_must_match_the_cache(cache, tmp_path):
    p = partition_iid(_records(pit=3, mia=3), num_clients=2)
    with pytest.raises(ValueError, match="is not in the cache"):
        load_partition(p, cache)
