"""A training recipe under which a small HiVT learns SUMO traffic within minutes on a CPU.

Chosen by measurement (``tools/bench_learning.py``; docs/benchmarks.md has the numbers):

* a small HiVT (32 wide, 2 temporal layers, 1 global layer): on 2 cores it takes several
  times more optimiser steps per minute than HiVT-64, and within minutes steps matter more
  than width;
* the official schedule, cosine annealing of AdamW's rate, over rounds x local epochs
  (:mod:`fltp.fl.engine.lr_schedule`), after one round of warm-up, from a peak of 3e-3 with batches of
  16 scenes;
* ten times that rate on the location output layer (``output_lr_scale``): without it the
  model spends its first thousands of steps predicting too short (see
  :func:`fltp.fl.engine.local_update.make_optimizer`);
* dropout 0.1 where a client runs E epochs over one ego's few scenes (federated and
  local-only runs), none for the centralised baseline over the pooled data: there the model
  underfits within minutes: over seeds 0-2 the centralised run of 6 epochs ended at
  0.51-0.68x constant velocity's minFDE without dropout (median 0.61x) against 0.56-0.81x
  with it, while FLTP went the other way, 0.70-0.96x (median 0.73x) with dropout,
  0.67-0.88x (median 0.88x) without; 8 epochs without dropout (what the faster training
  step buys in the same minutes) ended at 0.46-0.50x.

Nothing here changes HiVT itself: official weights load and predict as before.
"""

from __future__ import annotations

from typing import Any, Final

#: the small HiVT's [model] fields
SMALL_MODEL: Final[dict[str, Any]] = {
    "embed_dim": 32, "num_heads": 4, "num_temporal_layers": 2, "num_global_layers": 1, "dropout": 0.1,
}
#: the centralised baseline's [model] fields: the small HiVT without dropout
CENTRALISED_MODEL: Final[dict[str, Any]] = {**SMALL_MODEL, "dropout": 0.0}
#: the [fl] fields of the recipe (rounds, f1, f2 and epochs are the caller's)
FAST_TRAINING: Final[dict[str, Any]] = {
    "batch_size": 16, "lr": 3e-3, "lr_schedule": "cosine", "warmup_rounds": 1, "output_lr_scale": 10.0,
    "weight_decay": 1e-4,
}
#: the [fl] fields that adapt a pretrained model ([fl] init): a tenth of the peak, no warm-up
#: and no boost of the output layer, which the pretraining has grown already. Measured on the
#: demo's fleet from a model pretrained on another (seed 0): FedAvg over a tenth or more of
#: the egos at 1e-4 to 3e-4 with E = 1 ended 1-2% above its start after 6 rounds, with E = 4
#: at 3e-4 1% below it; the centralised run at 3e-4 6% below
ADAPTATION: Final[dict[str, Any]] = {**FAST_TRAINING, "lr": 3e-4, "warmup_rounds": 0, "output_lr_scale": 1.0}
#: the [model] fields of adapting runs: the pretraining's (no dropout); dropout switched on
#: for the adaptation alone moved the model away from its start (+4% minFDE in 6 rounds)
ADAPTED_MODEL: Final[dict[str, Any]] = CENTRALISED_MODEL
