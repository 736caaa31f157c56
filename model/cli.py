"""``fltp model import-hivt``: convert an official HiVT checkpoint to fltp's format."""

from __future__ import annotations

import argparse
import logging

log = logging.getLogger(__name__)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "model",
        help="HiVT model utilities",
        description="Utilities for fltp's HiVT model.",
    )
    sub = parser.add_subparsers(dest="model_command", metavar="ACTION", required=True)
    p = sub.add_parser(
        "import-hivt",
        help="convert an official HiVT (PyTorch Lightning) checkpoint",
        description="Read an official HiVT checkpoint (its state_dict and hyper_parameters; "
        "PyTorch Lightning need not be installed) and write it as an fltp model file.",
        epilog="example: fltp model import-hivt HiVT-64/checkpoints/epoch=63-step=411903.ckpt models/hivt64.pt",
    )
    p.add_argument("ckpt", metavar="CKPT", help="official checkpoint (.ckpt)")
    p.add_argument("out", metavar="OUT", help="fltp model file to write")
    p.set_defaults(func=_import_hivt)


def _import_hivt(args: argparse.Namespace) -> int:
    from .checkpoint import import_hivt_checkpoint, save

    model, config = import_hivt_checkpoint(args.ckpt)
    save(model, args.out)
    print(f"{args.out}: HiVT embed_dim={config.embed_dim}, {model.num_parameters:,} parameters")
    return 0
