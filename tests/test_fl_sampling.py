import numpy as np
import pytest
from fltp.fl.engine.sampling import (
    inclusion_probabilities,
    num_to_select,
    sample_without_replacement,
)

WORKED = 0.1 + 0.2 * 0.1 / 0.8 + 0.7 * 0.1 / 0.3  # the paper's example for client 1


def test_worked_example_exact():
    k = num_to_select(2 / 3, 3)
    assert k == 2
    p = inclusion_probabilities([1, 2, 7], k)
    assert p[0] == pytest.approx(WORKED, abs=1e-12)
    assert p.sum() == pytest.approx(2.0)
    # client 2: 0.2 + 0.1 * 0.2 / 0.9 + 0.7 * 0.2 / 0.3
    assert p[1] == pytest.approx(0.2 + 0.1 * 0.2 / 0.9 + 0.7 * 0.2 / 0.3)


def test_worked_example_empirical():
    rng = np.random.default_rng(0)
    n = 40_000
    counts = np.zeros(3)
    for _ in range(n):
        for i in sample_without_replacement([1, 2, 7], 2, rng):
            counts[i] += 1
    expected = inclusion_probabilities([1, 2, 7], 2)
    se = np.sqrt(expected * (1 - expected) / n)
    assert np.all(np.abs(counts / n - expected) < 4 * se)
    assert abs(counts[0] / n - WORKED) < 4 * se[0]


def test_inclusion_probabilities_larger_population_matches_simulation():
    w = [3, 1, 4, 1, 5, 9, 2]
    exact = inclusion_probabilities(w, 3)
    rng = np.random.default_rng(1)
    n = 20_000
    counts = np.zeros(len(w))
    for _ in range(n):
        counts[sample_without_replacement(w, 3, rng)] += 1
    assert np.allclose(counts / n, exact, atol=0.02)


def test_draws_are_distinct_and_zero_weights_come_last():
    rng = np.random.default_rng(2)
    for _ in range(200):
        got = sample_without_replacement([0, 5, 0, 1], 3, rng)
        assert len(set(got)) == 3
        assert set(got[:2]) == {1, 3}


def test_sampling_rejects_bad_inputs():
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError):
        sample_without_replacement([1, 2], 3, rng)
    with pytest.raises(ValueError):
        sample_without_replacement([1, -1], 1, rng)


@pytest.mark.parametrize(
    "fraction,count,expected",
    [(0.1, 100, 10), (0.29, 100, 29), (0.7, 10, 7), (2 / 3, 3, 2), (0.1, 5, 1), (1.0, 4, 4), (0.5, 0, 0)],
)
def test_num_to_select(fraction, count, expected):
    assert num_to_select(fraction, count) == expected
