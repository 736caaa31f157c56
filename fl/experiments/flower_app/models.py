"""The model both sides build: a small JSON description instead of a Python factory.

The ServerApp sends the description with every task, so a SuperNode needs no model
settings of its own: ``{"name": "hivt", "params": {...HiVTConfig fields...}}`` or
``{"name": "tiny", "params": {...TinyPredictor arguments...}}`` (the test stand-in).
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from functools import partial
from typing import Any

from torch import nn

MODEL_NAMES = ("hivt", "tiny")


def model_spec(name: str = "hivt", preset: str | None = None, **params: Any) -> str:
    """The description (canonical JSON) of a model; ``preset`` names a HiVT preset
    ("hivt64", "hivt128") whose fields ``params`` override."""
    if name not in MODEL_NAMES:
        raise ValueError(f"unknown model {name!r}; choose from {', '.join(MODEL_NAMES)}")
    if preset is not None:
        if name != "hivt":
            raise ValueError("a preset applies to the hivt model only")
        from fltp.model.hivt import HiVTConfig

        params = {**HiVTConfig.preset(preset).to_dict(), **params}
    spec = json.dumps({"name": name, "params": params}, sort_keys=True)
    build_model(spec)  # validates
    return spec


def build_model(spec: str | Mapping[str, Any]) -> nn.Module:
    """The module a description names (fresh parameters; the weights come with a task)."""
    data = json.loads(spec) if isinstance(spec, str) else dict(spec)
    name, params = data.get("name"), dict(data.get("params", {}))
    if name == "hivt":
        from fltp.model.hivt import HiVT, HiVTConfig

        return HiVT(HiVTConfig.from_dict(params))
    if name == "tiny":
        from fltp.fl.engine.testing import TinyPredictor

        return TinyPredictor(**params)
    raise ValueError(f"unknown model {name!r} in model description; choose from {', '.join(MODEL_NAMES)}")


def model_factory(spec: str) -> Callable[[], nn.Module]:
    """A picklable factory for :func:`fltp.fl.run_federated`."""
    return partial(build_model, spec)
