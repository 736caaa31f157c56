"""A loopback deployment: a SuperLink and two SuperNodes on 127.0.0.1, with TLS and
SuperNode authentication, each SuperNode serving one client by its node config; the
app is submitted with ``flwr run`` and trains a tiny HiVT for two rounds."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pytest

pytest.importorskip("flwr")

from flower_support import (
    bin_path,
    flower_env,
    free_port,
    max_excess,
    python,
    run_bounded,
    secagg_bound,
    start,
    stop,
    tail,
    wait_for_port,
    write_node_keys,
    write_tls,
)
from fltp.fl import read_manifest, read_rounds

pytestmark = pytest.mark.slow

APP = Path(__file__).resolve().parents[1] / "examples" / "flower"
ROUNDS = 2


def _env(tmp_path: Path) -> dict[str, str]:
    env = flower_env(tmp_path / "flwr-home")
    # the console scripts of this environment (the SuperLink starts flower-superexec)
    env["PATH"] = os.pathsep.join([str(Path(bin_path("flwr")).parent), env.get("PATH", "")])
    return env


def _connection(env: dict[str, str], port: int, ca: Path) -> None:
    (Path(env["FLWR_HOME"]) / "config.toml").write_text(
        '[superlink]\ndefault = "loopback"\n\n'
        f'[superlink.loopback]\naddress = "127.0.0.1:{port}"\nroot-certificates = "{ca}"\n'
    )


def test_tls_authenticated_deployment_on_loopback(tmp_path):
    env = _env(tmp_path)
    tls = write_tls(tmp_path / "tls")
    port = free_port()
    _connection(env, port, tls["ca"])
    procs = []
    try:
        superlink = start(
            [bin_path("flower-superlink"), "--host", "127.0.0.1", "--port", str(port),
             "--ssl-ca-certfile", str(tls["ca"]), "--ssl-certfile", str(tls["cert"]), "--ssl-keyfile", str(tls["key"]),
             "--enable-supernode-auth", "--disable-runtime-dependency-installation"],
            env, tmp_path / "superlink.log",
        )
        procs.append(superlink)
        wait_for_port(port, 60, superlink)

        keys = [write_node_keys(tmp_path / "keys", f"node{i}") for i in range(3)]
        for i, (_, public) in enumerate(keys[:2]):  # node2's key stays unregistered
            rc = run_bounded([bin_path("flwr"), "supernode", "register", str(public), "loopback"], env, 60,
                             tmp_path / f"register{i}.log")
            assert rc == 0, tail(tmp_path / f"register{i}.log")

        for i, (private, _) in enumerate(keys):
            node = start(
                [bin_path("flower-supernode"), "--superlink", f"127.0.0.1:{port}", "--root-certificates", str(tls["ca"]),
                 "--auth-supernode-private-key", str(private), "--port", str(free_port()),
                 "--node-config", f"partition-id={i} synthetic-scenes=2",
                 "--max-retries", "3", "--max-wait-time", "20"],
                env, tmp_path / f"supernode{i}.log",
            )
            procs.append(node)

        run_dir = tmp_path / "run"
        overrides = f'run-dir="{run_dir}" fl.rounds={ROUNDS} min-nodes=2 node-wait=90.0 fl.eval-every={ROUNDS}'
        rc = run_bounded([bin_path("flwr"), "run", str(APP), "loopback", "--run-config", overrides, "--stream"],
                         env, 150, tmp_path / "run.log")
        assert rc == 0, tail(tmp_path / "run.log")
        deadline = time.monotonic() + 30  # the run's last files land as the ServerApp exits
        while time.monotonic() < deadline and not (run_dir / "manifest.json").exists():
            time.sleep(0.5)
        assert (run_dir / "rounds.csv").exists(), tail(tmp_path / "run.log") + tail(tmp_path / "superlink.log")
        rounds = read_rounds(run_dir)
        assert list(rounds["round"]) == list(range(ROUNDS + 1))
        for _, row in rounds.iloc[1:].iterrows():
            assert row["num_available"] == 2  # the unregistered SuperNode never joined
            assert row["selected"] and row["returned"] == row["selected"] and row["failures"] == {}
            assert set(row["selected"]) <= {"c0", "c1"}
        assert rounds.iloc[ROUNDS]["val_nll"] == rounds.iloc[ROUNDS]["val_nll"]  # evaluated (not NaN)
        manifest = read_manifest(run_dir)
        assert manifest["runtime"]["name"] == "flower"
        assert sorted(manifest["runtime"]["clients"]) == ["c0", "c1"]
        assert (run_dir / "checkpoints" / "last.pt").exists()
        rejected = procs[3]  # node2: its key was never registered
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and rejected.poll() is None:
            time.sleep(0.5)
        assert rejected.poll() not in (None, 0), tail(tmp_path / "supernode2.log")
    finally:
        for proc in reversed(procs):
            stop(proc)
    assert json.dumps(manifest)  # the manifest is plain JSON (no node ids as floats)


def _insecure_superlink(tmp_path: Path, env: dict[str, str], procs: list) -> int:
    """A SuperLink on loopback without TLS, the default connection of ``flwr run``; its port."""
    port = free_port()
    (Path(env["FLWR_HOME"]) / "config.toml").write_text(
        f'[superlink]\ndefault = "local"\n\n[superlink.local]\naddress = "127.0.0.1:{port}"\ninsecure = true\n')
    procs.append(start([bin_path("flower-superlink"), "--insecure", "--host", "127.0.0.1", "--port", str(port),
                        "--disable-runtime-dependency-installation"], env, tmp_path / "superlink.log"))
    wait_for_port(port, 60, procs[-1])
    return port


def _warm_node(tmp_path: Path, env: dict[str, str], port: int, i: int, procs: list) -> tuple:
    """SuperNode ``i`` by fltp's launcher with its warm executor (it answers within a second,
    not after a ClientApp's start-up): the two processes, also appended to ``procs``."""
    api = free_port()
    node = start([python(), "-m", "fltp.fl.experiments.flower_app.supernode", "--insecure", "--superlink",
                  f"127.0.0.1:{port}", "--port", str(api), "--isolation", "process",
                  "--node-config", f"partition-id={i} synthetic-scenes=2"], env, tmp_path / f"node{i}.log")
    procs.append(node)
    wait_for_port(api, 60, node)
    executor = start([python(), "-m", "fltp.fl.experiments.flower_app.executor", "--runtime-api-address",
                      f"127.0.0.1:{api}", "--insecure"], env, tmp_path / f"executor{i}.log")
    procs.append(executor)
    return node, executor


def test_warm_executor_deployment_equals_the_inprocess_run(tmp_path):
    """SuperNodes started by fltp's launcher (Flower's SuperNode with shorter idle waits) in
    ``--isolation process``, served by fltp's warm executor (each message in a process
    forked from a warmed-up parent), with int8 uploads encoded by the ClientApp, give the
    in-process run's selections, byte counts and, to rounding, its weights; a SecAgg+ round
    on the same federation gives the plain round's weights within the quantisation bound. (Top-k would
    turn the deployment's rounding differences into different picks among near-tied
    entries, each one Adam step, 1e-3, off; the simulation test covers its residuals.)"""
    from fltp.fl import FederatedConfig, run_federated
    from fltp.fl.engine.checkpoint import checkpoint_path, load_checkpoint
    from fltp.fl.experiments.flower_app.data import synthetic_clients
    from fltp.fl.experiments.flower_app.models import model_factory, model_spec

    env = _env(tmp_path)
    procs: list = []
    try:
        port = _insecure_superlink(tmp_path, env, procs)
        for i in range(2):
            _warm_node(tmp_path, env, port, i, procs)
        run_dir = tmp_path / "run"
        overrides = (f'run-dir="{run_dir}" fl.rounds={ROUNDS} min-nodes=2 hello-every=0 fl.eval-every=0 '
                     'fl.compression="int8"')
        rc = run_bounded([bin_path("flwr"), "run", str(APP), "local", "--run-config", overrides, "--stream"],
                         env, 240, tmp_path / "run.log")
        assert rc == 0, tail(tmp_path / "run.log") + tail(tmp_path / "executor0.log")
        # one round with both clients (SecAgg+ needs two), plain and through SecAgg+: the same
        # ClientApp processes, so their difference is SecAgg+'s alone
        secure_dir, plain_dir = tmp_path / "secure", tmp_path / "plain"
        for folder, secagg in ((plain_dir, "false"), (secure_dir, "true")):
            overrides = (f'run-dir="{folder}" fl.rounds=1 fl.f1=1.0 min-nodes=2 hello-every=0 fl.eval-every=0 '
                         f'fl.secagg.enabled={secagg} fl.secagg.clipping-range=1.0')
            rc = run_bounded([bin_path("flwr"), "run", str(APP), "local", "--run-config", overrides, "--stream"],
                             env, 120, tmp_path / f"{folder.name}.log")
            assert rc == 0, tail(tmp_path / f"{folder.name}.log") + tail(tmp_path / "executor0.log")
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and not all((d / "manifest.json").exists()
                                                      for d in (run_dir, plain_dir, secure_dir)):
            time.sleep(0.5)
    finally:
        for proc in reversed(procs):
            stop(proc)
    got = read_rounds(run_dir)
    assert list(got["round"]) == list(range(1, ROUNDS + 1)) and all(r == s for r, s in zip(got["returned"], got["selected"]))
    # the example app's config: alfltp-nll, f1 0.5, f2 1.0, one epoch of batch 4, seed 0, a small HiVT
    cfg = FederatedConfig(strategy="alfltp-nll", rounds=ROUNDS, f1=0.5, f2=1.0, epochs=1, batch_size=4, eval_every=0,
                          progress=False, seed=0, compression="int8")
    model = model_spec("hivt", embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1, num_modes=2)
    ref = run_federated(cfg, synthetic_clients(2, 2), None, tmp_path / "inprocess", model_factory(model))
    cols = ["selected", "upload_bytes", "download_bytes"]
    assert read_rounds(tmp_path / "inprocess")[cols].equals(got[cols])
    weights = load_checkpoint(checkpoint_path(run_dir))["weights"]
    # a deployment's ClientApp processes round differently from this process at the 1e-4 level
    # (the same with Flower's own subprocess isolation); a lost or doubled update is far off
    diff = max(float((ref.weights[k].double() - weights[k].double()).abs().max()) for k in ref.weights)
    assert diff < 1e-3

    # SecAgg+: the plain round's selection, and its weights within the quantisation bound
    secure = read_rounds(secure_dir).iloc[0]
    assert secure["returned"] == secure["selected"] and set(secure["selected"]) == {"c0", "c1"}
    assert secure["failures"] == {} and read_rounds(plain_dir).iloc[0]["selected"] == secure["selected"]
    bound = secagg_bound(secure["selected_sizes"], 1.0, 2**22)
    excess, largest = max_excess(load_checkpoint(checkpoint_path(secure_dir))["weights"],
                                 load_checkpoint(checkpoint_path(plain_dir))["weights"], bound)
    assert excess <= 0 < largest, (excess, largest, bound)


def _wait_for_round(run_dir: Path, round_num: int, timeout: float, log: Path) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if (run_dir / "rounds.csv").exists() and round_num in set(read_rounds(run_dir)["round"]):
            return
        time.sleep(0.2)
    raise AssertionError(f"round {round_num} not in {run_dir / 'rounds.csv'} within {timeout:g} s:\n{tail(log)}")


def test_a_supernode_killed_before_the_hello_or_while_training_costs_one_round_at_most(tmp_path):
    """Three SuperNodes; one is killed once round 1 is in (so before or during round 2's
    hello), another once round 3 is in (so during round 4's hello or training). Each kill
    holds its round for ``fl.timeout`` + ``reply-grace`` at most, the rounds after it are not
    held by the dead node, and the run finishes every round."""
    import signal

    timeout, grace = 15.0, 3.0
    env = _env(tmp_path)
    procs: list = []
    try:
        port = _insecure_superlink(tmp_path, env, procs)
        nodes = [_warm_node(tmp_path, env, port, i, procs) for i in range(3)]
        run_dir, log = tmp_path / "run", tmp_path / "run.log"
        overrides = (f'run-dir="{run_dir}" fl.rounds=5 fl.f1=1.0 fl.f2=1.0 min-nodes=3 fl.eval-every=0 '
                     f'fl.timeout={timeout} reply-grace={grace}')
        run = start([bin_path("flwr"), "run", str(APP), "local", "--run-config", overrides, "--stream"], env, log)
        procs.append(run)
        for after, (node, executor) in ((1, nodes[2]), (3, nodes[1])):
            _wait_for_round(run_dir, after, 180, log)
            for proc in (node, executor):
                os.killpg(proc.pid, signal.SIGKILL)
        assert run.wait(180) == 0, tail(log)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and read_manifest(run_dir).get("status") != "finished":
            time.sleep(0.5)
    finally:
        for proc in reversed(procs):
            stop(proc)
    rounds = read_rounds(run_dir)
    assert list(rounds["round"]) == [1, 2, 3, 4, 5] and read_manifest(run_dir)["status"] == "finished"
    seconds = dict(zip(rounds["round"], rounds["seconds"]))
    table = rounds[["round", "num_available", "selected", "returned", "failures", "seconds"]].to_string()
    slack = 10.0  # a loaded machine's own delays
    assert max(seconds[2], seconds[4]) <= timeout + grace + slack, table
    assert max(seconds[3], seconds[5]) < timeout, table  # the dead nodes were not waited for again
    assert rounds.iloc[4]["num_available"] == 1 and rounds.iloc[4]["returned"] == ["c0"], table
