"""Types the engine's modules share."""

from __future__ import annotations

from collections.abc import Mapping

from torch import Tensor

#: a model's weights (or an update of them) by parameter name
StateDict = Mapping[str, Tensor]
