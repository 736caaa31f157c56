from functools import partial

import pytest
from fltp.fl.engine.clients import (
    ClientData,
    InMemoryClient,
    LazyClient,
    PooledClient,
    ShardClient,
    StaticPool,
    as_pool,
    client_infos,
    fingerprint,
)
from fltp.model import save_scenes, synthetic_scenes


def test_client_kinds(tmp_path, scenes):
    mem = InMemoryClient("a", scenes[:3])
    lazy = LazyClient("b", 2, partial(list, scenes[3:6]))
    save_scenes(tmp_path / "s0.npz", scenes[:2])
    save_scenes(tmp_path / "s1.npz", scenes[2:5])
    shard = ShardClient("c", [tmp_path / "s0.npz", tmp_path / "s1.npz"])
    for c in (mem, lazy, shard):
        assert isinstance(c, ClientData)
    assert (mem.num_scenes, lazy.num_scenes, shard.num_scenes) == (3, 2, 5)
    assert [s.scene_id for s in lazy.scenes()] == [s.scene_id for s in scenes[3:5]]
    assert [s.scene_id for s in shard.scenes()] == [s.scene_id for s in scenes[:5]]
    pooled = PooledClient("all", [mem, lazy, shard])
    assert pooled.num_scenes == 10 and len(pooled.scenes()) == 10
    mem.add(scenes[3:4])
    assert mem.num_scenes == 4


def test_lazy_client_checks_its_size(scenes):
    with pytest.raises(ValueError, match="expected 5"):
        LazyClient("x", 5, partial(list, scenes[:2])).scenes()


def test_pool_availability_and_infos(scenes):
    clients = [InMemoryClient("a", scenes[:2]), InMemoryClient("b", []), InMemoryClient("c", scenes[:1])]
    pool = StaticPool(clients, availability=lambda r, cid: r != 2 or cid != "a")
    assert [c.client_id for c in pool.available(2)] == ["b", "c"]
    assert [i.client_id for i in client_infos(pool.available(1))] == ["a", "c"]  # empty clients cannot train
    assert as_pool(clients).available(1)[0].client_id == "a"
    assert as_pool(pool) is pool
    with pytest.raises(ValueError, match="unique"):
        StaticPool([InMemoryClient("a"), InMemoryClient("a")])


def test_fingerprint_changes_with_the_data():
    a = InMemoryClient("a", synthetic_scenes(2, seed=1, agents=(2, 3), lane_vectors=(10, 20)))
    f1 = fingerprint(client_infos([a]), ["v1"])
    assert f1 == fingerprint(client_infos([a]), ["v1"])
    assert f1 != fingerprint(client_infos([a]), ["v2"])
