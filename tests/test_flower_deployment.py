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

from fltp.fl import read_manifest, read_rounds
from flower_support import (
    bin_path,
    flower_env,
    free_port,
    run_bounded,
    start,
    stop,
    tail,
    wait_for_port,
    write_node_keys,
    write_tls,
)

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
