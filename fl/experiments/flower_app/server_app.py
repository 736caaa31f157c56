"""The fltp ServerApp: the very same server loop, delivered over Flower.

Its main builds a :class:`~fltp.fl.engine.runtimes.flower.runtime.FlowerRuntime` on the Grid it is
given, waits for ``min-nodes`` SuperNodes, and calls :func:`fltp.fl.run_federated` with
the runtime's pool: the same :class:`~fltp.fl.FederatedConfig`, strategy objects, local
update and run directory (``rounds.csv``, ``manifest.json``, checkpoints, resume) as an
in-process run.

The run config (``[tool.flwr.app.config]``, or ``flwr run --run-config``), flat keys:

=========================  ==============================================================
``run-dir``                the run directory (absolute: the ServerApp may run elsewhere)
``resume``                 continue the run in ``run-dir`` (default false)
``min-nodes``              SuperNodes to wait for before round 1 (default 1)
``node-wait``              seconds to wait for them (default 120)
``fl-config``              a TOML file whose ``[fl]`` table is the base config (optional)
``fl.<field>``             a :class:`~fltp.fl.FederatedConfig` field (``-`` or ``_``),
                           e.g. ``fl.strategy``, ``fl.rounds``; ``fl.strategy-params.<k>``,
                           ``fl.aggregation-params.<k>``, ``fl.server-optimizer-params.<k>``;
                           ``fl.privacy.<k>``: an ``[fl.privacy]`` key, e.g. ``fl.privacy.clip``;
                           ``fl.privacy.value-range = "lo,hi"`` (a run config has no arrays)
                           ``fl.secagg.<k>``: an ``[fl.secagg]`` key, e.g. ``fl.secagg.enabled``
``model.name``             ``hivt`` (default) or ``tiny``; ``model.preset`` (``hivt64``);
                           ``model.<field>``: a HiVTConfig field, e.g. ``model.embed-dim``
``validation.shards``      comma-separated scene shards to evaluate the global model on
``validation.synthetic``   or that many generated scenes (``validation.seed``)
``hello-every``            ask the nodes which client they serve every k rounds (default
                           1; 0 = once, for a fixed federation: saves a message per node)
``poll-interval``          seconds between pulls for replies (default 0.1)
``reply-timeout``          seconds to wait for a task without a limit (default 3600)
``reply-grace``            seconds a reply may come after its task's ``timeout`` (default
                           30; it also covers a task queued for a free ClientApp)
``tracking.<k>``           a ``[tracking]`` key (``tracking.tensorboard``, ``tracking.mlflow``,
                           ...): the rounds to TensorBoard or MLflow (needs fltp[tracking])
``hello-timeout``          seconds to wait for the hello replies (default ``fl.timeout``,
                           or 60 without one); a node that missed one while others answered
                           is then waited for 1 s at most, until it answers again
=========================  ==============================================================

Keys the nodes share (``synthetic-scenes``, ``partition-file``, ...) may sit here too;
see :mod:`.data`.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

from fltp.fl.engine.config import FederatedConfig
from fltp.fl.engine.runtimes.flower.runtime import DEFAULT_HELLO_TIMEOUT, FlowerRuntime
from fltp.fl.engine.server import Validation
from fltp.fl.experiments.run_dir import RunManifest, write_manifest
from fltp.fl.experiments.tracking import Tracker, TrackingConfig, check_tracking
from fltp.fl.experiments.training import RunResult, run_federated
from fltp.model import Scene, load_scenes, synthetic_scenes
from flwr.app import Context
from flwr.serverapp import Grid, ServerApp

from .data import SYNTHETIC_KWARGS
from .models import model_factory, model_spec

log = logging.getLogger(__name__)

_TOP_KEYS = {
    "run-dir", "resume", "min-nodes", "node-wait", "fl-config", "hello-every", "poll-interval", "reply-timeout",
    "reply-grace", "hello-timeout",
    "partition-file", "cache-dir", "synthetic-scenes", "synthetic-seed",
}


#: the [fl] tables of parameters a run config sets key by key (``fl.<table>.<k>``)
PARAM_TABLES = ("strategy_params", "aggregation_params", "server_optimizer_params")

def _field(key: str) -> str:
    return key.replace("-", "_")


def _bounds(value: str) -> list[float] | str:
    """``"lo,hi"`` as [lo, hi]; a string that is not numbers is left for ``[fl.privacy]``'s
    one-line error."""
    try:
        return [float(part) for part in value.split(",")]
    except ValueError:
        return value


def settings_from_run_config(run_config: Mapping[str, Any]) -> dict[str, Any]:
    """The keyword arguments of :func:`serve` a run config describes; unknown keys raise."""
    fl: dict[str, Any] = {}
    params: dict[str, dict[str, Any]] = {name: {} for name in PARAM_TABLES}
    privacy: dict[str, Any] = {}
    secagg: dict[str, Any] = {}
    model: dict[str, Any] = {}
    val: dict[str, Any] = {}
    tracking: dict[str, Any] = {}
    for key, value in run_config.items():
        head, _, rest = key.partition(".")
        if head == "fl" and rest:
            table, _, sub = rest.partition(".")
            if _field(table) in PARAM_TABLES and sub:
                params[_field(table)][sub] = value
            elif rest.startswith("privacy."):
                name = _field(rest.split(".", 1)[1])
                privacy[name] = _bounds(value) if name == "value_range" and isinstance(value, str) else value
            elif rest.startswith("secagg."):
                secagg[_field(rest.split(".", 1)[1])] = value
            else:
                fl[_field(rest)] = value
        elif head == "model" and rest:
            model[_field(rest)] = value
        elif head == "validation" and rest:
            val[rest] = value
        elif head == "tracking" and rest:
            tracking[_field(rest)] = value
        elif key not in _TOP_KEYS:
            raise ValueError(f"run config: unknown key {key!r} (see fltp.fl.experiments.flower_app.server_app)")
    base = FederatedConfig()
    if run_config.get("fl-config"):
        base = FederatedConfig.from_toml(str(run_config["fl-config"]))
    for table, values in params.items():
        if values:
            fl[table] = {**getattr(base, table), **values}
    if privacy:
        fl["privacy"] = {**base.to_dict()["privacy"], **privacy}
    if secagg:
        fl["secagg"] = {**base.to_dict()["secagg"], **secagg}
    config = base.merged(fl)
    name = str(model.pop("name", "hivt"))
    preset = model.pop("preset", None)
    spec = model_spec(name, preset=preset, **model)
    if not run_config.get("run-dir"):
        raise ValueError("run config: 'run-dir' is required (where rounds.csv and checkpoints go)")
    return {
        "config": config,
        "run_dir": str(run_config["run-dir"]),
        "model": spec,
        "validation": validation_from(val),
        "min_nodes": int(run_config.get("min-nodes", 1)),
        "node_wait": float(run_config.get("node-wait", 120.0)),
        "resume": bool(run_config.get("resume", False)),
        "hello_every": int(run_config.get("hello-every", 1)),
        "poll_interval": float(run_config.get("poll-interval", 0.1)),
        "reply_timeout": float(run_config.get("reply-timeout", 3600.0)) or None,
        "reply_grace": float(run_config.get("reply-grace", 30.0)),
        **({"hello_timeout": float(run_config["hello-timeout"])} if "hello-timeout" in run_config else {}),
        **({"tracking": TrackingConfig.from_dict(tracking)} if tracking else {}),
    }


def validation_from(val: Mapping[str, Any]) -> list[Scene] | None:
    unknown = set(val) - {"shards", "synthetic", "seed"}
    if unknown:
        raise ValueError(f"run config: unknown key(s) {sorted('validation.' + k for k in unknown)}")
    if val.get("shards"):
        return [s for p in str(val["shards"]).split(",") if p.strip() for s in load_scenes(p.strip())]
    if val.get("synthetic"):
        return synthetic_scenes(int(val["synthetic"]), seed=int(val.get("seed", 999)), **SYNTHETIC_KWARGS)
    return None


def serve(
    grid: Grid,
    *,
    config: FederatedConfig,
    run_dir: str | Path,
    model: str,
    validation: Validation = None,
    min_nodes: int = 1,
    node_wait: float = 120.0,
    resume: bool = False,
    hello_every: int = 1,
    poll_interval: float = 0.1,
    reply_timeout: float | None = 3600.0,
    reply_grace: float = 30.0,
    hello_timeout: float | None = None,
    callbacks: Sequence[Any] = (),
    on_start: Callable[[], None] | None = None,
    tracking: TrackingConfig | None = None,
) -> RunResult:
    """Run (or resume) a federated training over ``grid``; see :func:`fltp.fl.run_federated`
    (``on_start`` too: called once every check has passed, before the first write).
    ``tracking``: the run config's ``tracking.*`` keys (a deployment's [tracking])."""
    tracker = None
    if tracking is not None and tracking.enabled:
        check_tracking(tracking)
        tracker = Tracker(tracking, run_dir, {"fl": config.to_dict(), "model": model})
        callbacks = [*callbacks, tracker]
    runtime = FlowerRuntime(
        grid, model=model, poll_interval=poll_interval, reply_timeout=reply_timeout, grace=reply_grace,
        hello_timeout=hello_timeout if hello_timeout is not None else (config.timeout or DEFAULT_HELLO_TIMEOUT),
    )
    nodes = runtime.wait_for_nodes(min_nodes, node_wait)
    log.info("%d SuperNodes connected", len(nodes))
    result = run_federated(
        config, runtime.pool(hello_every), validation, run_dir, model_factory(model), resume, runtime=runtime, callbacks=callbacks,
        on_start=on_start,
    )
    manifest = RunManifest.read(run_dir)
    manifest.extra["runtime"] = {
        "name": "flower",
        "clients": {i.client_id: {"partition_id": i.partition_id, "source": i.source, **dict(i.versions)}
                    for i in runtime.infos.values()},
        "messages": vars(runtime.stats),
    }
    write_manifest(run_dir, manifest)
    if tracker is not None:
        tracker.finish(result.history)
    return result


def make_server_app(results: list[RunResult] | None = None, **settings: Any) -> ServerApp:
    """A ServerApp that runs :func:`serve` with ``settings`` (instead of the run config);
    the result is appended to ``results`` (Python use: the ServerApp then runs in this
    process, e.g. in :func:`fltp.fl.experiments.flower_app.simulation.simulate`)."""
    server_app = ServerApp()

    @server_app.main()
    def main(grid: Grid, context: Context) -> None:
        result = serve(grid, **settings)
        if results is not None:
            results.append(result)

    return server_app


#: the ServerApp ``flwr run`` loads (``fltp.fl.experiments.flower_app.server_app:app``)
app = ServerApp()


@app.main()
def main(grid: Grid, context: Context) -> None:
    fltp_log = logging.getLogger("fltp")
    if not fltp_log.handlers:
        handler = logging.StreamHandler()
        handler.setFormatter(logging.Formatter("%(levelname)s %(name)s: %(message)s"))
        fltp_log.addHandler(handler)
        fltp_log.setLevel(logging.INFO)
    serve(grid, **settings_from_run_config(context.run_config))
