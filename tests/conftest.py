import pytest
import torch

torch.set_num_threads(2)


@pytest.fixture(scope="session")
def scenes():
    from fltp.model import synthetic_scenes

    return synthetic_scenes(8, seed=3)
