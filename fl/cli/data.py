"""``fltp argoverse prepare|partition|reproduce`` and ``fltp av2 prepare|partition``: cache
Argoverse v1.1 or Argoverse 2 as scenes, split a cache over clients, and run the paper's
experiments on v1.1 (``reproduce`` in :mod:`fltp.fl.cli.reproduce`)."""

from __future__ import annotations

import argparse
import logging

from ..experiments.data import av2
from ..experiments.data.argoverse import SPLIT_DIRS, prepare
from ..experiments.data.av2_map import LANE_TYPES
from ..experiments.data.cache import (
    DEFAULT_SHARD_SIZE,
    PrepareReport,
    cache_index,
    read_cache_manifest,
)
from ..experiments.data.partition import make_partition, reshard_by_client, write_partition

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
    _add_prepare_options(p)
    p.add_argument("--map-dir", default=None, help="folder of the v1.1 map files (default: ROOT/map_files)")
    p.set_defaults(func=_prepare)

    _add_partition(sub, "argoverse", "by city (the paper's 50 + 50 clients)", "--clients-per-city 50")

    from .reproduce import register as register_reproduce

    register_reproduce(sub)

    parser = subparsers.add_parser(
        "av2",
        help="prepare Argoverse 2 scenes and client partitions",
        description="Preprocess Argoverse 2 motion-forecasting scenarios into cached HiVT scenes of 50 observed "
        "and 60 future steps, and partition a cache over federated clients.",
    )
    sub = parser.add_subparsers(dest="av2_command", metavar="ACTION", required=True)
    p = sub.add_parser(
        "prepare",
        help="preprocess a split into scene shards (resumable)",
        description="Preprocess one split (ROOT/SPLIT/<scenario_id>/) into shards of 50 + 60 step scenes under "
        "--out, for a model with [model] preset = \"hivt64-av2\". Rerunning the same command resumes.",
        epilog="example: fltp av2 prepare data/av2 --split train --out cache/av2-train --workers 8",
    )
    p.add_argument("root", help="dataset root holding train/, val/ and test/ scenario folders")
    p.add_argument("--split", default="train", choices=av2.SPLITS)
    _add_prepare_options(p)
    p.add_argument("--lane-types", default=",".join(LANE_TYPES),
                   help=f"comma-separated lane types that become lane vectors (default: {','.join(LANE_TYPES)})")
    p.set_defaults(func=_prepare_av2)
    _add_partition(sub, "av2", "by city (AV2's six)", "--num-clients 60 --proportional")


def _add_prepare_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", required=True, help="cache folder (one split per folder)")
    p.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    p.add_argument("--shard-size", type=int, default=DEFAULT_SHARD_SIZE, help="scenes per shard file")
    p.add_argument("--on-error", choices=["raise", "skip"], default="raise",
                   help="stop at a bad file (raise) or log, count and skip it (skip)")
    p.add_argument("--limit", type=int, default=None, help="only the first N files (for a trial)")


def _add_partition(sub: argparse._SubParsersAction, command: str, city: str, example: str) -> None:
    q = sub.add_parser(
        "partition",
        help="split a prepared cache over clients and write the manifest",
        description=f"Assign the cached scenes to clients: {city}, IID, or Dirichlet(alpha) over the city, "
        "deterministically from --seed.",
        epilog=f"example: fltp {command} partition cache/train --scheme city {example} --seed 0 "
        "--out cache/train/partition-city.json",
    )
    q.add_argument("cache", help=f"a folder written by 'fltp {command} prepare'")
    q.add_argument("--scheme", choices=["city", "iid", "dirichlet"], default="city")
    q.add_argument("--clients-per-city", type=int, default=50, help="clients per city (scheme city)")
    q.add_argument("--proportional", action="store_true",
                   help="scheme city: --num-clients in all, each city's share of them as of its scenes (at least one)")
    q.add_argument("--num-clients", type=int, default=100, help="clients (schemes iid, dirichlet; city with --proportional)")
    q.add_argument("--alpha", type=float, default=0.5, help="Dirichlet concentration (scheme dirichlet)")
    q.add_argument("--seed", type=int, default=0)
    q.add_argument("--out", required=True, help="partition manifest (JSON) to write")
    q.add_argument("--by-client", default=None, metavar="DIR",
                   help="also copy the scenes into a cache with one client per shard at DIR")
    q.set_defaults(func=_partition)


def _prepare(args: argparse.Namespace) -> int:
    return _print_report(prepare(
        args.root, args.split, args.out, workers=args.workers, shard_size=args.shard_size, on_error=args.on_error,
        map_dir=args.map_dir, progress=not getattr(args, "quiet", False), limit=args.limit,
    ))


def _prepare_av2(args: argparse.Namespace) -> int:
    return _print_report(av2.prepare(
        args.root, args.split, args.out, workers=args.workers, shard_size=args.shard_size, on_error=args.on_error,
        lane_types=[t.strip() for t in args.lane_types.split(",") if t.strip()],
        progress=not getattr(args, "quiet", False), limit=args.limit,
    ))


def _print_report(report: PrepareReport) -> int:
    print(
        f"{report.split}: {report.scenes} scenes in {report.shards_done} shard(s) under {report.cache_dir} "
        f"({report.shards_reused} reused), {len(report.skipped)} skipped, "
        f"{report.seconds:.1f} s on {report.workers} worker(s)"
    )
    return 0


def _partition(args: argparse.Namespace) -> int:
    records = cache_index(args.cache, require_complete=True)
    partition = make_partition(records, args.scheme, seed=args.seed, clients_per_city=args.clients_per_city,
                               num_clients=args.num_clients, alpha=args.alpha, proportional=args.proportional)
    write_partition(args.out, partition, split=read_cache_manifest(args.cache)["split"])
    sizes = sorted(partition.sizes().values())
    print(f"{args.scheme}: {len(records)} scenes over {len(sizes)} clients (sizes {sizes[0]}-{sizes[-1]}) -> {args.out}")
    if args.by_client:
        reshard_by_client(partition, args.cache, args.by_client)
        print(f"one shard set per client under {args.by_client}")
    return 0
