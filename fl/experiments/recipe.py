"""A training recipe under which a small HiVT learns SUMO traffic within minutes on a CPU.

Chosen by measurement (``tools/bench_learning.py``; the figures are in docs/configs.md and
docs/benchmarks.md):

* a small HiVT (32 wide, 2 temporal layers, 1 global layer): within minutes on a CPU,
  optimiser steps matter more than width, and the small model takes several times more;
* the official schedule, cosine annealing of AdamW's rate over rounds x local epochs
  (:mod:`fltp.fl.engine.lr_schedule`), after one round of warm-up, from a peak of 3e-3 with
  batches of 16 scenes;
* ten times that rate on the location output layer (``output_lr_scale``): without it the
  model spends its first thousands of steps predicting too short (see
  :func:`fltp.fl.engine.local_update.make_optimizer`);
* dropout 0.1 where a client runs E epochs over one ego's few scenes (federated and
  local-only runs), none for the centralised baseline over the pooled data, which underfits
  within minutes rather than overfits.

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
#: and no boost of the output layer, which the pretraining has grown already (a higher rate
#: moves the model away from its start faster than a few rounds bring it back)
ADAPTATION: Final[dict[str, Any]] = {**FAST_TRAINING, "lr": 3e-4, "warmup_rounds": 0, "output_lr_scale": 1.0}
#: the [model] fields of adapting runs: the pretraining's (no dropout); dropout switched on
#: for the adaptation alone moves the model away from its start
ADAPTED_MODEL: Final[dict[str, Any]] = CENTRALISED_MODEL
