"""``fltp argoverse prepare|partition|reproduce``: cache Argoverse v1.1 as scenes, split it over
clients, and run the paper's experiments on it (``reproduce`` lives in :mod:`fltp.fl.reproduce`)."""

from __future__ import annotations

import argparse
import logging

from .argoverse import DEFAULT_SHARD_SIZE, SPLIT_DIRS, cache_index, prepare, read_manifest
from .partition import make_partition, reshard_by_client, write_partition

log = logging.getLogger(__name__)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "argoverse",
        help="prepare Argoverse v1.1 scenes and client partitions",
        description="Preprocess Argoverse v1.1 forecasting sequences into cached HiVT scenes, "
        "and partition a cache over federated clients.",
    )
    sub = parser.add_subparsers(dest="argoverse_command", metavar="ACTION", required=True)

    p = sub.add_parser(
        "prepare",
        help="preprocess a split into scene shards (resumable)",
        description="Preprocess one split as HiVT does into shards of scenes under --out. "
        "Rerunning the same command resumes an interrupted run.",
        epilog="example: fltp argoverse prepare data/argoverse --split train --out cache/train --workers 8",
    )
    p.add_argument("root", help="dataset root holding train/, val/, test_obs/ and map_files/")
    p.add_argument("--split", default="train", choices=sorted(SPLIT_DIRS))
    p.add_argument("--out", required=True, help="cache folder (one split per folder)")
    p.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    p.add_argument("--shard-size", type=int, default=DEFAULT_SHARD_SIZE, help="scenes per shard file")
    p.add_argument("--map-dir", default=None, help="folder of the v1.1 map files (default: ROOT/map_files)")
    p.add_argument("--on-error", choices=["raise", "skip"], default="raise",
                   help="stop at a bad file (raise) or log, count and skip it (skip)")
    p.add_argument("--limit", type=int, default=None, help="only the first N files (for a trial)")
    p.set_defaults(func=_prepare)

    q = sub.add_parser(
        "partition",
        help="split a prepared cache over clients and write the manifest",
        description="Assign the cached scenes to clients: by city (the paper's 50 + 50 clients), "
        "IID, or Dirichlet(alpha) over the city, deterministically from --seed.",
        epilog="example: fltp argoverse partition cache/train --scheme city --clients-per-city 50 --seed 0 "
        "--out cache/train/partition-city.json",
    )
    q.add_argument("cache", help="a folder written by 'fltp argoverse prepare'")
    q.add_argument("--scheme", choices=["city", "iid", "dirichlet"], default="city")
    q.add_argument("--clients-per-city", type=int, default=50, help="clients per city (scheme city)")
    q.add_argument("--num-clients", type=int, default=100, help="clients (schemes iid, dirichlet)")
    q.add_argument("--alpha", type=float, default=0.5, help="Dirichlet concentration (scheme dirichlet)")
    q.add_argument("--seed", type=int, default=0)
    q.add_argument("--out", required=True, help="partition manifest (JSON) to write")
    q.add_argument("--by-client", default=None, metavar="DIR",
                   help="also copy the scenes into a cache with one client per shard at DIR")
    q.set_defaults(func=_partition)

    from ..reproduce import register as register_reproduce

    register_reproduce(sub)


def _prepare(args: argparse.Namespace) -> int:
    report = prepare(
        args.root, args.split, args.out, workers=args.workers, shard_size=args.shard_size, on_error=args.on_error,
        map_dir=args.map_dir, progress=not getattr(args, "quiet", False), limit=args.limit,
    )
    print(
        f"{report.split}: {report.scenes} scenes in {report.shards_done} shard(s) under {report.cache_dir} "
        f"({report.shards_reused} reused), {len(report.skipped)} skipped, "
        f"{report.seconds:.1f} s on {report.workers} worker(s)"
    )
    return 0


def _partition(args: argparse.Namespace) -> int:
    records = cache_index(args.cache, require_complete=True)
    partition = make_partition(records, args.scheme, seed=args.seed, clients_per_city=args.clients_per_city,
                               num_clients=args.num_clients, alpha=args.alpha)
    write_partition(args.out, partition, split=read_manifest(args.cache)["split"])
    sizes = sorted(partition.sizes().values())
    print(f"{args.scheme}: {len(records)} scenes over {len(sizes)} clients (sizes {sizes[0]}-{sizes[-1]}) -> {args.out}")
    if args.by_client:
        reshard_by_client(partition, args.cache, args.by_client)
        print(f"one shard set per client under {args.by_client}")
    return 0
