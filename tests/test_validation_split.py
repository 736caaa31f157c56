"""The validation egos of a recording: the hashed share, topped up to a minimum."""

from fltp.fl.experiments.experiment import _rank, drawn_for_validation, held_out_egos


def test_the_share_alone_when_it_holds_enough_egos():
    sizes = {f"veh{i}": 5 for i in range(200)}
    held = held_out_egos(sizes, 0.25, seed=0, minimum=2)
    assert held == {e for e in sizes if drawn_for_validation(e, 0.25, 0)}
    assert 30 < len(held) < 70


def test_a_fleet_whose_hashes_miss_the_share_still_holds_out_the_minimum():
    # eight egos none of which falls into a 5% share under this seed
    seed = next(s for s in range(1000) if not any(drawn_for_validation(f"e{i}", 0.05, s) for i in range(8)))
    sizes = {f"e{i}": 3 for i in range(8)}
    held = held_out_egos(sizes, 0.05, seed, minimum=2)
    by_draw = sorted(sizes, key=lambda e: _rank(e, seed))
    assert held == set(by_draw[:2])  # the two lowest draws: stable for the seed
    assert held_out_egos(sizes, 0.05, seed, minimum=2) == held


def test_egos_without_scenes_do_not_count_toward_the_minimum():
    sizes = {f"e{i}": (0 if i % 2 else 4) for i in range(10)}
    seed = next(s for s in range(1000) if not any(drawn_for_validation(e, 0.01, s) for e in sizes))
    held = held_out_egos(sizes, 0.01, seed, minimum=3)
    assert len(held) == 3 and all(sizes[e] > 0 for e in held)


def test_no_validation_share_holds_out_nobody():
    assert held_out_egos({"a": 3, "b": 4}, 0.0, seed=0, minimum=2) == set()
