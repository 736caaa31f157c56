"""Learning-rate schedules mapped onto rounds x local epochs.

The official HiVT anneals AdamW's learning rate with a cosine over its training epochs
(``CosineAnnealingLR`` stepped once per epoch). A federated run has R rounds of E local
epochs each, so local epoch e of round r is global epoch g = (r - 1) E + e of R E in all;
every client trained in round r runs its E epochs at the rates of g = (r - 1) E ... r E - 1.
An optional linear warm-up covers the first ``warmup_rounds`` rounds. The rates depend only
on (config, round), so a resumed run uses the same ones as an uninterrupted run.

``constant`` keeps the paper's fixed rate. With ``cosine``, resuming with a larger
``rounds`` stretches the rest of the schedule: the run then differs from one started with
the larger ``rounds``.
"""

from __future__ import annotations

import math
from typing import Final

SCHEDULES: Final = ("constant", "cosine")


def epoch_learning_rates(
    schedule: str, lr: float, lr_min: float, rounds: int, epochs: int, warmup_rounds: int, round_num: int
) -> tuple[float, ...]:
    """The learning rate of each local epoch of round ``round_num`` (1-based)."""
    if schedule not in SCHEDULES:
        raise ValueError(f"[fl] lr_schedule {schedule!r} is not one of {', '.join(SCHEDULES)}")
    total = rounds * epochs
    warm = min(warmup_rounds, rounds) * epochs
    rates = []
    for g in range((round_num - 1) * epochs, round_num * epochs):
        if g < warm:
            rates.append(lr * (g + 1) / warm)
        elif schedule == "cosine":
            progress = min(1.0, (g - warm) / max(1, total - warm))
            rates.append(lr_min + (lr - lr_min) * 0.5 * (1.0 + math.cos(math.pi * progress)))
        else:
            rates.append(lr)
    return tuple(rates)
