"""A warm SuperExec for a SuperNode started with ``--isolation process``.

Flower 1.42 runs every ClientApp message in a new ``flwr-clientapp`` process (the
SuperNode's own SuperExec starts one per message in ``subprocess`` isolation), and that
process spends seconds importing torch, fltp and flwr and then as long again on torch's
first backward pass and optimiser step (lazy imports and set-up that every later step
skips). In ``process`` isolation the SuperNode leaves launching to an executor outside it:
this one is Flower's own SuperExec loop (``run_superexec``, its task acquisition and exec
plugin) with one executor swapped in, which forks each task's process from a parent that
has already imported everything and trained a throw-away model once. Each message still
runs in a process of its own, through Flower's ``run_clientapp``, as in ``subprocess``
isolation; only the start-up is gone.

    flower-supernode --isolation process --port 9094 ...
    python -m fltp.fl.experiments.flower_app.executor --runtime-api-address 127.0.0.1:9094 --insecure

``FLWR_SUPEREXEC_TASK_POLL_INTERVAL`` (Flower's, seconds) sets how often it asks for a
task; this module's default is 0.05 instead of Flower's 1.0. Relies on flwr 1.42's
SuperExec internals (the package pins ``flwr<1.43``).
"""

from __future__ import annotations

import argparse
import os
from typing import Any

#: seconds between task requests (Flower's default is 1 s: a second of latency per message)
POLL_INTERVAL = "0.05"


class ForkExecutor:
    """Flower's executor interface (``SubprocessExecutor``'s methods): ClientApp tasks run in
    a forked child that calls ``run_clientapp``; other task types fall back to Flower's
    subprocess executor."""

    def __init__(self) -> None:
        from flwr.supercore.superexec.executor.subprocess_executor import SubprocessExecutor

        self._fallback = SubprocessExecutor()
        self._children: set[int] = set()

    def get_eligible_capacity(self, supported_task_types: set[Any], **kwargs: Any) -> tuple[set[Any], set[str]]:
        return self._fallback.get_eligible_capacity(supported_task_types, **kwargs)

    def wait_for_capacity(self, task_type: Any = None, **kwargs: Any) -> None:
        self._fallback.wait_for_capacity(task_type, **kwargs)

    def launch(self, spec: Any) -> Any:
        from flwr.supercore.constant import TaskType
        from flwr.supercore.superexec.executor import LaunchResult

        if spec.task_type != TaskType.CLIENT_APP:
            return self._fallback.launch(spec)
        pid = os.fork()
        if pid == 0:  # the child: one message, then exit (run_clientapp ends with flwr_exit)
            code = 1
            try:
                from flwr.supercore.tls import validate_and_resolve_root_certificates
                from flwr.supernode.runtime.run_clientapp import run_clientapp

                run_clientapp(
                    runtime_api_address=spec.runtime_api_address, token=spec.token, insecure=spec.insecure,
                    certificates=validate_and_resolve_root_certificates(spec.root_certificates_path, spec.insecure),
                    parent_pid=spec.parent_pid, runtime_dependency_install=spec.runtime_dependency_install,
                )
                code = 0
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else 1
            finally:
                os._exit(code)
        self._children.add(pid)
        return LaunchResult.accepted()

    def reconcile(self) -> None:
        """Reap the children that have finished (called every loop of the SuperExec)."""
        for pid in list(self._children):
            done, _ = os.waitpid(pid, os.WNOHANG)
            if done:
                self._children.discard(pid)

    def close(self) -> None:
        self._fallback.close()


def warm_up() -> None:
    """Import what every ClientApp process would and run one local update and one value
    query of a small HiVT on generated scenes, so the children inherit torch set up. On one
    thread: the children start their own thread pools after the fork."""
    import fltp.fl.experiments.flower_app.client_app  # noqa: F401
    import flwr.supernode.runtime.run_clientapp  # noqa: F401
    import torch
    from fltp.fl.engine.config import FederatedConfig
    from fltp.fl.engine.local_update import client_values, local_update
    from fltp.fl.experiments.flower_app.models import build_model, model_spec
    from fltp.model import synthetic_scenes

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    model = build_model(model_spec("hivt", embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1,
                                   num_modes=2))
    scenes = synthetic_scenes(2, seed=0)
    config = FederatedConfig(epochs=1, batch_size=2, progress=False).local_update()
    local_update(model, model.state_dict(), scenes, config, seed=0)
    client_values(model, None, scenes, batch_size=2)
    torch.set_num_threads(threads)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runtime-api-address", required=True, help="the SuperNode's Runtime API (host:port)")
    parser.add_argument("--insecure", action="store_true", help="connect to the Runtime API without TLS")
    parser.add_argument("--root-certificates", default=None, help="PEM file of the Runtime API's CA")
    args = parser.parse_args(argv)
    os.environ.setdefault("FLWR_SUPEREXEC_TASK_POLL_INTERVAL", POLL_INTERVAL)
    warm_up()
    from flwr.supercore.superexec import run_superexec as superexec

    superexec.get_executor = lambda *a, **k: ForkExecutor()  # the one part swapped in
    superexec.run_superexec(runtime_api_address=args.runtime_api_address, insecure=args.insecure,
                            root_certificates_path=args.root_certificates)


if __name__ == "__main__":
    main()
