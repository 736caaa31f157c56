"""Randomness as a pure function of (seed, round, ...), so a resumed run needs no pickled RNG.

Every random choice of the server loop draws from a generator built here from the run's
seed, the round and a named stream (``"candidates"``, ``"train"``); every client-round's
local update seeds torch from (seed, round, client id). Starting at round r therefore
reproduces exactly what an uninterrupted run does at round r. The global generators' states
are still checkpointed (for code outside the loop), as tensors and plain numbers.
"""

from __future__ import annotations

import hashlib
import random
from collections.abc import Mapping
from typing import Any

import numpy as np
import torch

_MASK63 = (1 << 63) - 1


def _digest(*parts: object) -> int:
    text = "\x1f".join(str(p) for p in parts).encode()
    return int.from_bytes(hashlib.blake2b(text, digest_size=8).digest(), "little") & _MASK63


def derive_seed(seed: int, round_num: int, *names: object) -> int:
    """A 63-bit seed for (seed, round, names...); stable across processes and Python versions
    (unlike ``hash``, which is salted per process)."""
    return _digest("fltp", int(seed), int(round_num), *names)


def round_rng(seed: int, round_num: int, stream: str) -> np.random.Generator:
    """The generator of one named stream in one round."""
    return np.random.default_rng(derive_seed(seed, round_num, "stream", stream))


def client_seed(seed: int, round_num: int, client_id: str) -> int:
    """The torch seed of one client's local update in one round."""
    return derive_seed(seed, round_num, "client", client_id)


def client_draw(seed: int, round_num: int, stream: str, client_id: str) -> float:
    """A uniform number in [0, 1) that depends only on (seed, round, stream, client): a
    client's fate in a round (e.g. not answering) is the same whichever strategy runs."""
    return derive_seed(seed, round_num, "draw", stream, client_id) / float(1 << 63)


def global_rng_state() -> dict[str, Any]:
    """torch's, numpy's and Python's global RNG states as tensors and plain types, so a
    checkpoint holding them loads with ``torch.load(weights_only=True)`` (nothing pickled)."""
    legacy = np.random.get_state(legacy=False)
    state: dict[str, Any] = {
        "torch": torch.get_rng_state(),
        "numpy": {
            "bit_generator": str(legacy["bit_generator"]),
            "key": torch.from_numpy(np.asarray(legacy["state"]["key"], dtype=np.int64)),
            "pos": int(legacy["state"]["pos"]),
            "has_gauss": int(legacy["has_gauss"]),
            "gauss": float(legacy["gauss"]),
        },
        "python": _plain(random.getstate()),
    }
    if torch.cuda.is_available():
        state["cuda"] = torch.cuda.get_rng_state_all()
    return state


def set_global_rng_state(state: Mapping[str, Any]) -> None:
    """Restore what :func:`global_rng_state` returned."""
    if "torch" in state:
        torch.set_rng_state(state["torch"])
    if "numpy" in state:
        s = state["numpy"]
        np.random.set_state({
            "bit_generator": s["bit_generator"],
            "state": {"key": np.asarray(s["key"].numpy(), dtype=np.uint32), "pos": int(s["pos"])},
            "has_gauss": int(s["has_gauss"]),
            "gauss": float(s["gauss"]),
        })
    if "python" in state:
        version, internal, gauss = state["python"]
        random.setstate((version, tuple(internal), gauss))
    if "cuda" in state and torch.cuda.is_available():
        torch.cuda.set_rng_state_all(state["cuda"])


def _plain(value: Any) -> Any:
    """Tuples as lists, recursively (``weights_only`` loading reads both; lists stay lists)."""
    if isinstance(value, tuple):
        return [_plain(v) for v in value]
    return value
