"""Client selection strategies, one small class per file, built by name from a config.

Adding one: subclass :class:`Strategy`, set ``name``, implement ``select_train`` (and
``select_candidates`` for a value query phase), decorate with :func:`register`, and import
the module here.
"""

from .alfltp import ALFLTP, rank_by_value
from .base import VALUE_KINDS, Strategy, size_proportional
from .epistemic import Epistemic
from .fixed import Fixed
from .fltp import FLTP
from .loss_softmax import LossSoftmax
from .oort import Oort
from .power_of_choice import PowerOfChoice
from .registry import (
    build_strategy,
    register,
    register_alias,
    strategy_class,
    strategy_names,
    strategy_parameters,
)
from .uniform import Uniform

__all__ = [
    "ALFLTP",
    "FLTP",
    "VALUE_KINDS",
    "Epistemic",
    "Fixed",
    "LossSoftmax",
    "Oort",
    "PowerOfChoice",
    "Strategy",
    "Uniform",
    "build_strategy",
    "rank_by_value",
    "register",
    "register_alias",
    "size_proportional",
    "strategy_class",
    "strategy_names",
    "strategy_parameters",
]
