from collections import OrderedDict

import pytest
import torch
from fltp.fl.engine.aggregation import (
    WeightedMean,
    aggregation_weights,
    check_update,
    state_bytes,
    weighted_average,
)


def _w(value, counter=0):
    return OrderedDict(a=torch.full((2, 3), float(value)), b=torch.tensor([value, -value], dtype=torch.float32),
                       n=torch.tensor(counter))


def test_weighted_average_is_k_weighted():
    out = weighted_average([(_w(1.0, 7), 1), (_w(2.0), 2), (_w(4.0), 7)])
    expected = (1 * 1 + 2 * 2 + 7 * 4) / 10
    assert torch.allclose(out["a"], torch.full((2, 3), expected))
    assert torch.allclose(out["b"], torch.tensor([expected, -expected]))
    assert out["a"].dtype == torch.float32
    assert int(out["n"]) == 7  # non-float tensors come from the first reply


def test_single_update_is_returned_unchanged():
    w = OrderedDict(a=torch.randn(5, 4))
    assert torch.equal(weighted_average([(w, 3)])["a"], w["a"])


def test_aggregation_weights():
    assert aggregation_weights({"x": 1, "y": 3}) == {"x": 0.25, "y": 0.75}
    with pytest.raises(ValueError):
        aggregation_weights({"x": 0})


def test_weighted_mean_rejects_empty_and_nonpositive():
    m = WeightedMean()
    with pytest.raises(ValueError):
        m.result()
    with pytest.raises(ValueError):
        m.add(_w(1.0), 0)


def test_check_update():
    ref = _w(1.0)
    assert check_update(ref, _w(2.0)) is None
    bad = _w(2.0)
    bad["a"][0, 0] = float("nan")
    assert check_update(ref, bad).startswith("nonfinite")
    bad = _w(2.0)
    bad["a"] = torch.zeros(3, 2)
    assert check_update(ref, bad).startswith("shape")
    bad = _w(2.0)
    del bad["b"]
    assert check_update(ref, bad).startswith("shape")
    bad = _w(2.0)
    bad["b"] = bad["b"].double()
    assert check_update(ref, bad).startswith("shape")
    assert check_update(ref, "not weights").startswith("shape")


def test_check_update_allows_infinite_masks_the_reference_has():
    ref = OrderedDict(mask=torch.tensor([0.0, float("-inf")]))
    assert check_update(ref, OrderedDict(mask=torch.tensor([0.0, float("-inf")]))) is None
    assert check_update(ref, OrderedDict(mask=torch.tensor([float("-inf"), float("-inf")]))).startswith("nonfinite")
    assert check_update(ref, OrderedDict(mask=torch.tensor([0.0, float("nan")]))).startswith("nonfinite")
    out = weighted_average([(ref, 1), (OrderedDict(mask=torch.tensor([2.0, float("-inf")])), 3)])
    assert out["mask"][0] == 1.5 and out["mask"][1] == float("-inf")


def test_state_bytes():
    assert state_bytes(_w(1.0)) == 6 * 4 + 2 * 4 + 8
