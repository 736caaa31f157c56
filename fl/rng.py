"""Randomness as a pure function of (seed, round, ...), so a resumed run needs no pickled RNG.

Every random choice of the server loop draws from a generator built here from the run's
seed, the round and a named stream (``"candidates"``, ``"train"``); every client-round's
local update seeds torch from (seed, round, client id). Starting at round r therefore
reproduces exactly what an uninterrupted run does at round r.
"""

from __future__ import annotations

import hashlib

import numpy as np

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
