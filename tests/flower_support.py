"""Shared pieces of the Flower tests (no tests here): a clean environment, bounded child processes."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path


def flower_env(home: Path) -> dict[str, str]:
    """The environment for Flower commands: no telemetry, a private FLWR_HOME."""
    env = dict(os.environ)
    env.update({"FLWR_TELEMETRY_ENABLED": "0", "FLWR_HOME": str(home), "PYTHONUNBUFFERED": "1"})
    home.mkdir(parents=True, exist_ok=True)
    return env


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except (ProcessLookupError, PermissionError):
        return False
    return True


def stop(proc: subprocess.Popen, grace: float = 5.0) -> None:
    """Stop a child we started and every process of its group (it was started in a
    session of its own, so the group holds only what it started)."""
    import time

    pgid = proc.pid
    if _group_alive(pgid):
        os.killpg(pgid, signal.SIGTERM)
    try:
        proc.wait(grace)
    except subprocess.TimeoutExpired:
        pass
    deadline = time.monotonic() + grace
    while _group_alive(pgid) and time.monotonic() < deadline:
        time.sleep(0.2)
    if _group_alive(pgid):
        try:
            os.killpg(pgid, signal.SIGKILL)
        except ProcessLookupError:
            pass
    if proc.poll() is None:
        proc.wait(grace)


def run_bounded(cmd: Sequence[str], env: dict[str, str], timeout: float, log: Path, cwd: Path | None = None) -> int:
    """Run ``cmd`` to completion within ``timeout`` seconds (output to ``log``); on time
    out, stop it and its process group and fail with the log's tail."""
    with open(log, "wb") as out:
        proc = subprocess.Popen(list(cmd), env=env, stdout=out, stderr=subprocess.STDOUT, cwd=cwd, start_new_session=True)
        try:
            return proc.wait(timeout)
        except subprocess.TimeoutExpired:
            stop(proc)
            raise AssertionError(f"{cmd[0]} ran past {timeout:g} s:\n{tail(log)}") from None
        finally:
            stop(proc)


def start(cmd: Sequence[str], env: dict[str, str], log: Path, cwd: Path | None = None) -> subprocess.Popen:
    with open(log, "wb") as out:  # the child keeps its own copy of the descriptor
        return subprocess.Popen(list(cmd), env=env, stdout=out, stderr=subprocess.STDOUT, cwd=cwd, start_new_session=True)


def tail(log: Path, chars: int = 4000) -> str:
    try:
        return log.read_text(errors="replace")[-chars:]
    except OSError:
        return "(no log)"


def python() -> str:
    return sys.executable


def bin_path(name: str) -> str:
    """A console script of the running environment."""
    return str(Path(sys.executable).with_name(name))


def free_port() -> int:
    """A TCP port free on 127.0.0.1 right now."""
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def write_tls(folder: Path) -> dict[str, Path]:
    """A throw-away CA and a server certificate for 127.0.0.1/localhost (PEM files)."""
    import datetime
    import ipaddress

    from cryptography import x509
    from cryptography.hazmat.primitives import hashes, serialization
    from cryptography.hazmat.primitives.asymmetric import ec
    from cryptography.x509.oid import NameOID

    folder.mkdir(parents=True, exist_ok=True)
    now = datetime.datetime.now(datetime.timezone.utc)

    def name(cn: str) -> x509.Name:
        return x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, cn)])

    ca_key = ec.generate_private_key(ec.SECP384R1())
    ca = (
        x509.CertificateBuilder().subject_name(name("fltp test CA")).issuer_name(name("fltp test CA"))
        .public_key(ca_key.public_key()).serial_number(x509.random_serial_number())
        .not_valid_before(now - datetime.timedelta(minutes=5)).not_valid_after(now + datetime.timedelta(days=1))
        .add_extension(x509.BasicConstraints(ca=True, path_length=None), critical=True)
        .add_extension(x509.KeyUsage(digital_signature=True, content_commitment=False, key_encipherment=False,
                                     data_encipherment=False, key_agreement=False, key_cert_sign=True, crl_sign=True,
                                     encipher_only=False, decipher_only=False), critical=True)
        .sign(ca_key, hashes.SHA256())
    )
    key = ec.generate_private_key(ec.SECP384R1())
    cert = (
        x509.CertificateBuilder().subject_name(name("127.0.0.1")).issuer_name(ca.subject)
        .public_key(key.public_key()).serial_number(x509.random_serial_number())
        .not_valid_before(now - datetime.timedelta(minutes=5)).not_valid_after(now + datetime.timedelta(days=1))
        .add_extension(x509.SubjectAlternativeName([x509.DNSName("localhost"),
                                                    x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]), critical=False)
        .add_extension(x509.BasicConstraints(ca=False, path_length=None), critical=True)
        .sign(ca_key, hashes.SHA256())
    )
    paths = {"ca": folder / "ca.crt", "cert": folder / "server.pem", "key": folder / "server.key"}
    paths["ca"].write_bytes(ca.public_bytes(serialization.Encoding.PEM))
    paths["cert"].write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    paths["key"].write_bytes(
        key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8, serialization.NoEncryption())
    )
    return paths


def write_node_keys(folder: Path, name: str) -> tuple[Path, Path]:
    """A SuperNode's authentication key pair (EC P-384, OpenSSH format): (private, public)."""
    from cryptography.hazmat.primitives import serialization
    from cryptography.hazmat.primitives.asymmetric import ec

    folder.mkdir(parents=True, exist_ok=True)
    key = ec.generate_private_key(ec.SECP384R1())
    private, public = folder / name, folder / f"{name}.pub"
    private.write_bytes(
        key.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.OpenSSH, serialization.NoEncryption())
    )
    private.chmod(0o600)
    public.write_bytes(key.public_key().public_bytes(serialization.Encoding.OpenSSH, serialization.PublicFormat.OpenSSH))
    return private, public


def wait_for_port(port: int, timeout: float, proc: subprocess.Popen | None = None) -> None:
    """Wait until something listens on 127.0.0.1:``port``."""
    import socket
    import time

    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc is not None and proc.poll() is not None:
            raise AssertionError(f"process exited with {proc.returncode} before listening on {port}")
        with socket.socket() as s:
            s.settimeout(0.5)
            if s.connect_ex(("127.0.0.1", port)) == 0:
                return
        time.sleep(0.3)
    raise AssertionError(f"nothing listens on 127.0.0.1:{port} after {timeout:g} s")


# --- secure aggregation: the plain run's round and the bound SecAgg+ keeps to ---------------


def plain_round(cfg, clients, weights, round_num, selected, factory):
    """What plain FedAvg makes of round ``round_num`` from ``weights``: each selected
    client's local update, seeded as the server seeds it, and their K_c-weighted mean
    (returns the mean and the client replies)."""
    from fltp.fl.engine.aggregation import weighted_average
    from fltp.fl.engine.messages import TrainTask, handle_train
    from fltp.fl.engine.rng import client_seed

    by_id = {c.client_id: c for c in clients}
    model = factory()
    replies = [
        handle_train(model, weights, by_id[c], TrainTask(round_num, c, by_id[c].num_scenes,
                                                         client_seed(cfg.seed, round_num, c), cfg.local_update(round_num)))
        for c in selected
    ]
    return weighted_average((r.weights, r.num_scenes) for r in replies), replies


def secagg_bound(returned, clipping_range, quantization_range, *, selected=None, senders=None):
    """The most SecAgg+ may move a value of the round's mean, worked out here on its own:
    a client sends a_c * Δ_c with a_c = K_c / M (M: the power of two at least the largest
    ``selected`` K_c, so a_c is exact for a power-of-two Q), stochastically rounded to one
    of Q levels over [-C, C], i.e. off by less than 2C / Q; the ``senders`` clients' sum
    (default: the returned ones) is off by less than that many steps, and the mean is the
    sum over Σ a_c of the ``returned``. (A float32 rounding of the result comes on top.)"""
    m = 1
    while m < max(selected or returned):
        m *= 2
    n = len(returned) if senders is None else senders
    return n * (2.0 * clipping_range / quantization_range) / (sum(returned) / m)


def max_excess(got, ref, bound):
    """The largest |got - ref| beyond ``bound`` plus one float32 rounding of each value
    (<= 0: within it), and the largest |got - ref| itself."""
    excess, largest = float("-inf"), 0.0
    for name, r in ref.items():
        diff = (got[name].double() - r.double()).abs()
        ulp = got[name].double().abs().maximum(r.double().abs()) * 2.0**-23
        excess = max(excess, float((diff - bound - ulp).max()))
        largest = max(largest, float(diff.max()))
    return excess, largest
