import pytest
import torch

torch.set_num_threads(2)


@pytest.fixture(scope="session")
def scenes():
    from fltp.model import synthetic_scenes

    return synthetic_scenes(8, seed=3)


@pytest.fixture(scope="session")
def fleet():
    """Six clients of different sizes (3..8 scenes, as lists of scenes) and a validation set."""
    from fltp.model import synthetic_scenes

    clients = [synthetic_scenes(3 + i, seed=100 + i, agents=(3, 8), lane_vectors=(20, 60)) for i in range(6)]
    val = synthetic_scenes(6, seed=999, agents=(3, 8), lane_vectors=(20, 60))
    return clients, val
