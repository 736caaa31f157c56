"""A catalogue of bad inputs: each is refused with exit code 2, one line naming the file or key,
and leaves every file already on disk as it was (hashed before and after).

The inputs are what a user meets: typos in configs, folders that are not run directories,
resumes with another config, truncated or crafted checkpoints, broken shards and recordings,
bad Argoverse files, a second writer, a full disk.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import torch
from argoverse_fixtures import make_dataset, write_csv
from fltp.fl.cli.main import main
from fltp.fl.engine.checkpoint import (
    CHECKPOINT_FORMAT,
    checkpoint_path,
    load_checkpoint,
    save_checkpoint,
)
from fltp.model import HiVT, HiVTConfig, save_model, save_scenes, synthetic_scenes

SMALL_MODEL = ["--set", "model.embed_dim=16", "--set", "model.num_heads=2", "--set", "model.num_temporal_layers=1",
               "--set", "model.num_global_layers=1"]
TINY = [
    "--set", "data.clients=3", "--set", "data.scenes_min=2", "--set", "data.scenes_max=4",
    "--set", "data.validation_scenes=4", *SMALL_MODEL,
    "--set", "fl.rounds=1", "--set", "fl.f1=0.5", "--set", "fl.epochs=1", "--set", "fl.batch_size=4",
    "--set", "fl.progress=false",
]


def _tree(root: Path) -> dict[str, str]:
    """Every file under ``root`` (hidden ones included) -> its sha256."""
    return {
        str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(root.rglob("*")) if p.is_file()
    }


def refused(root: Path, capsys, args: list[str], *needles: str, new_files: bool = False) -> str:
    """Run ``fltp ARGS``: exit code 2, one ``fltp: error:`` line holding every needle, and no
    file under ``root`` changed (nor added, unless ``new_files``)."""
    before = _tree(root)
    capsys.readouterr()
    assert main(["--quiet", *args]) == 2
    err = capsys.readouterr().err.strip()
    lines = [line for line in err.splitlines() if line.startswith("fltp: error:")]
    assert len(lines) == 1 and "Traceback" not in err, err
    for needle in needles:
        assert needle in lines[0], (needle, lines[0])
    after = _tree(root)
    if new_files:
        after = {k: v for k, v in after.items() if k in before}
    assert after == before, sorted(set(after.items()) ^ set(before.items()))
    return lines[0]


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> Path:
    """A finished one-round run to copy from."""
    run = tmp_path_factory.mktemp("finished") / "run"
    assert main(["--quiet", "train", "--out", str(run), *TINY]) == 0
    return run


@pytest.fixture
def run(finished, tmp_path) -> Path:
    """A private copy of the finished run."""
    copy = tmp_path / "run"
    shutil.copytree(finished, copy)
    return copy


# ---------------------------------------------------------------- configs


@pytest.mark.parametrize(
    "override, needle",
    [
        ("fl.roundz=3", "'rounds'"),
        ("flx.rounds=3", "'fl'"),
        ("data.clients=0", "[data] clients"),
        ("data.scenes_min=9", "scenes_min (9)"),
        ("fl.rounds=0", "[fl] rounds"),
        ("fl.f1=1.5", "[fl] f1"),
        ('model.preset="hivt65"', "'hivt64'"),
        ('data.source="sumo"', "needs dir"),
        ('fl.device="tpu"', "tpu"),
        ('runtime="flower-simulaton"', "'flower-simulation'"),
        ("fl.rounds", "expected key=value"),
        ("model.embed_dims=8", "'embed_dim'"),
    ],
    ids=lambda v: v if "=" in v or "." in v else None,
)
def test_bad_config_value(tmp_path, capsys, override, needle):
    out = tmp_path / "out"
    refused(tmp_path, capsys, ["train", "--out", str(out), *TINY, "--set", override], needle)
    assert not out.exists()


def test_malformed_and_missing_config_files(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[fl\nrounds = 3")
    refused(tmp_path, capsys, ["train", str(bad), "--out", str(tmp_path / "o")], "bad.toml", "not valid TOML")
    refused(tmp_path, capsys, ["train", str(tmp_path / "absent.toml"), "--out", str(tmp_path / "o")], "absent.toml")
    assert not (tmp_path / "o").exists()


def test_a_missing_recording(tmp_path, capsys):
    refused(tmp_path, capsys, ["train", "--out", str(tmp_path / "o"), *TINY, "--set", 'data.source="sumo"',
                               "--set", f'data.dir="{tmp_path / "norec"}"'], "norec")
    assert not (tmp_path / "o").exists()


def test_a_broken_fleet_manifest(tmp_path, capsys):
    rec = tmp_path / "rec"
    rec.mkdir()
    (rec / "fleet.json").write_text("{not json")
    refused(tmp_path, capsys, ["train", "--out", str(tmp_path / "o"), *TINY, "--set", 'data.source="sumo"',
                               "--set", f'data.dir="{rec}"'], "fleet.json")
    refused(tmp_path, capsys, ["evaluate", "nothing-here", "--data", str(rec)], "nothing-here")


# ---------------------------------------------------------------- output folders


def test_simulate_into_an_existing_recording_touches_nothing(tmp_path, capsys):
    rec = tmp_path / "rec"
    (rec / "veh1").mkdir(parents=True)
    (rec / "fleet.json").write_text("{}")
    (rec / "veh1" / "dataset.json").write_text("{}")
    refused(tmp_path, capsys, ["simulate", "grid", "--egos", "2", "--duration", "5", "--out", str(rec)],
            str(rec), "not an empty folder")


def _hold_lock(folder: Path) -> subprocess.Popen:
    """Another fltp process holding ``folder``'s lock (a lock is re-entrant within a process)."""
    holder = subprocess.Popen(
        [sys.executable, "-c", textwrap.dedent(f"""
            import time
            from fltp.model.locks import exclusive_lock
            with exclusive_lock({str(folder)!r}):
                print("held", flush=True)
                time.sleep(60)
        """)],
        stdout=subprocess.PIPE, text=True,
    )
    assert holder.stdout.readline().strip() == "held"
    return holder


def test_a_second_simulate_into_a_recording_folder_is_refused(tmp_path, capsys):
    rec = tmp_path / "rec"
    rec.mkdir()
    holder = _hold_lock(rec)  # a simulate recording into it, before its first write
    try:
        refused(tmp_path, capsys, ["simulate", "grid", "--egos", "2", "--duration", "5", "--out", str(rec)],
                f"process {holder.pid}", "in use")
    finally:
        holder.kill()
        holder.wait()


def test_report_out_takes_an_empty_folder_or_its_own_report_only(run, tmp_path, capsys):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.md").write_text("my notes\n")
    refused(tmp_path, capsys, ["report", str(run), "--out", str(mine)], str(mine), "notes.md", "neither empty")
    (mine / "notes.md").rename(mine / "report.md")  # a report.md that fltp did not write
    refused(tmp_path, capsys, ["report", str(run), "--out", str(mine)], str(mine), "report.md")
    report = tmp_path / "report"
    assert main(["--quiet", "report", str(run), "--out", str(report)]) == 0
    assert main(["--quiet", "report", str(run), "--out", str(report)]) == 0  # its own earlier report: rewritten
    assert {p.name for p in report.iterdir()} == {"report.md", "summary.csv", "plots"}


def test_a_flower_simulation_refused_by_its_server_writes_nothing(tmp_path, capsys):
    pytest.importorskip("flwr")
    out = tmp_path / "sim"
    refused(tmp_path, capsys, ["train", "--out", str(out), *TINY, "--set", 'runtime="flower-simulation"',
                               "--set", f'fl.init="{tmp_path / "missing.pt"}"'], "missing.pt", "[fl] init")
    assert not out.exists()


def test_out_on_a_users_folder_touches_nothing(tmp_path, capsys):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "config.toml").write_text("# my own notes\n")
    (mine / "report.md").write_text("my report\n")
    refused(tmp_path, capsys, ["train", "--out", str(mine), *TINY], str(mine), "not an fltp run directory")
    assert sorted(p.name for p in mine.iterdir()) == ["config.toml", "report.md"]


def test_online_out_on_an_existing_recording_touches_nothing(tmp_path, capsys):
    rec = tmp_path / "rec"
    (rec / "ego0").mkdir(parents=True)
    (rec / "fleet.json").write_text('{"format": "x"}')
    (rec / "ego0" / "dataset.json").write_text("{}")
    refused(tmp_path, capsys, ["run", "--out", str(rec), *SMALL_MODEL, "--set", 'data.source="sumo-online"',
                               "--set", 'cosim.scenario="grid"'], "not an fltp run directory")


def test_out_on_an_existing_run_says_resume(run, tmp_path, capsys):
    refused(tmp_path, capsys, ["train", "--out", str(run), *TINY], "already holds a run", f"--resume {run}")


def test_out_is_a_file_or_under_a_file(tmp_path, capsys):
    (tmp_path / "afile").write_text("x")
    refused(tmp_path, capsys, ["train", "--out", str(tmp_path / "afile"), *TINY], "afile", "not a folder")
    refused(tmp_path, capsys, ["train", "--out", str(tmp_path / "afile" / "run"), *TINY], "afile")


def test_online_bad_cosim_keys(tmp_path, capsys):
    base = ["run", "--out", str(tmp_path / "o"), *SMALL_MODEL, "--set", 'data.source="sumo-online"']
    refused(tmp_path, capsys, [*base, "--set", 'cosim.scenaro="grid"'], "'scenario'")
    refused(tmp_path, capsys, [*base, "--set", "cosim.egos=3"], "[cosim] needs scenario")
    refused(tmp_path, capsys, [*base, "--set", 'cosim.scenario="atlantis"'], "unknown scenario 'atlantis'")
    refused(tmp_path, capsys, [*base, "--set", f'cosim.scenario="{tmp_path / "no.sumocfg"}"'], "no.sumocfg")
    assert not (tmp_path / "o").exists()


# ---------------------------------------------------------------- resuming


def test_resume_of_a_folder_that_is_no_run(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    refused(tmp_path, capsys, ["train", "--resume", str(tmp_path / "empty")], "no config.toml")


@pytest.mark.parametrize(
    "override, needle",
    [("model.dropout=0.3", "model.dropout"), ("data.seed=5", "data.seed"), ("fl.lr=0.1", "fl.lr"),
     ('name="other"', "name ("), ('fl.strategy="uniform"', "fl.strategy")],
)
def test_resume_with_another_config_changes_nothing(run, tmp_path, capsys, override, needle):
    refused(tmp_path, capsys, ["train", "--resume", str(run), "--set", override], "cannot resume", needle)
    # and the run still resumes as it was
    assert main(["--quiet", "train", "--resume", str(run), "--set", "fl.rounds=2"]) == 0


def test_resume_without_its_checkpoint_does_not_start_over(run, tmp_path, capsys):
    checkpoint_path(run).unlink()
    refused(tmp_path, capsys, ["train", "--resume", str(run)], "last.pt", "missing")


def test_resume_on_other_data(run, tmp_path, capsys):
    manifest = run / "manifest.json"
    manifest.write_text(manifest.read_text().replace('"fingerprint": "', '"fingerprint": "0'))
    refused(tmp_path, capsys, ["train", "--resume", str(run), "--set", "fl.rounds=2"], "different data", "fingerprint")


def test_a_second_writer_is_named_and_refused(run, tmp_path, capsys):
    holder = _hold_lock(run)
    try:
        refused(tmp_path, capsys, ["train", "--resume", str(run), "--set", "fl.rounds=2"], f"process {holder.pid}", "in use")
        refused(tmp_path, capsys, ["train", "--out", str(run), *TINY], f"process {holder.pid}")
    finally:
        holder.kill()
        holder.wait()
    assert main(["--quiet", "train", "--resume", str(run), "--set", "fl.rounds=2"]) == 0


def test_stale_temp_files_are_removed_on_resume(run):
    stale = run / "checkpoints" / ".last.pt.abc123.tmp"
    stale.write_bytes(b"half a checkpoint")
    assert main(["--quiet", "train", "--resume", str(run), "--set", "fl.rounds=2"]) == 0
    assert not stale.exists()


ONLINE = ["--set", 'data.source="sumo-online"', "--set", "data.validation_fraction=0.25", "--set", 'cosim.scenario="grid"',
          "--set", "cosim.egos=5", "--set", "cosim.stride=2.0", "--set", "cosim.warmup=30.0", *SMALL_MODEL,
          "--set", "fl.rounds=1", "--set", "fl.epochs=1", "--set", "fl.batch_size=8", "--set", "fl.progress=false"]


def test_online_resume_with_another_cosim_leaves_the_recording(tmp_path, capsys):
    out = tmp_path / "online"
    assert main(["--quiet", "run", "--out", str(out), *ONLINE]) == 0
    assert list((out / "fleet").glob("*/dataset.json"))
    refused(tmp_path, capsys, ["run", "--resume", str(out), "--set", "cosim.seed=3"], "cosim.seed")
    refused(tmp_path, capsys, ["run", "--resume", str(out), "--set", "cosim.egos=6"], "cosim.egos")
    refused(tmp_path, capsys, ["run", "--out", str(out), *ONLINE], "already holds a run")


# ---------------------------------------------------------------- checkpoints


class _Evil:
    def __init__(self, marker: Path) -> None:
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def test_a_crafted_run_checkpoint_runs_no_code(run, tmp_path, capsys):
    marker = tmp_path / "pwned"
    torch.save({"format": CHECKPOINT_FORMAT, "weights": _Evil(marker)}, checkpoint_path(run))
    refused(tmp_path, capsys, ["evaluate", str(run), "--data", "synthetic:2"], "last.pt", "does not load")
    refused(tmp_path, capsys, ["train", "--resume", str(run), "--set", "fl.rounds=2"], "last.pt")
    assert not marker.exists()


def test_a_truncated_run_checkpoint(run, tmp_path, capsys):
    ckpt = checkpoint_path(run)
    ckpt.write_bytes(ckpt.read_bytes()[:1000])
    refused(tmp_path, capsys, ["evaluate", str(run), "--data", "synthetic:2"], "last.pt", "truncated")
    refused(tmp_path, capsys, ["train", "--resume", str(run), "--set", "fl.rounds=2"], "last.pt", "truncated")


def test_a_run_checkpoint_with_nan_weights(run, tmp_path, capsys):
    state = load_checkpoint(checkpoint_path(run))
    name = next(k for k, v in state["weights"].items() if v.is_floating_point())
    state["weights"][name] = torch.full_like(state["weights"][name], float("nan"))
    save_checkpoint(checkpoint_path(run), {k: v for k, v in state.items() if k != "format"})
    refused(tmp_path, capsys, ["evaluate", str(run), "--data", "synthetic:2"], "last.pt", "NaN", name)


def test_a_checkpoint_of_another_format(run, tmp_path, capsys):
    torch.save({"format": "something-else", "weights": {}}, checkpoint_path(run))
    refused(tmp_path, capsys, ["evaluate", str(run), "--data", "synthetic:2"], "last.pt", "something-else")


def test_a_model_file_with_nan_weights(tmp_path, capsys):
    model = HiVT(HiVTConfig(embed_dim=16, num_heads=2, num_temporal_layers=1, num_global_layers=1))
    with torch.no_grad():
        next(model.parameters()).fill_(float("inf"))
    save_model(model, tmp_path / "model.pt")
    refused(tmp_path, capsys, ["evaluate", str(tmp_path / "model.pt"), "--data", "synthetic:2"], "model.pt", "NaN or inf")


def test_crafted_and_truncated_official_checkpoints(tmp_path, capsys):
    marker = tmp_path / "pwned"
    torch.save({"state_dict": _Evil(marker), "hyper_parameters": {"embed_dim": 16}}, tmp_path / "evil.ckpt")
    refused(tmp_path, capsys, ["model", "import-hivt", str(tmp_path / "evil.ckpt"), str(tmp_path / "o.pt")], "evil.ckpt")
    (tmp_path / "cut.ckpt").write_bytes((tmp_path / "evil.ckpt").read_bytes()[:200])
    refused(tmp_path, capsys, ["model", "import-hivt", str(tmp_path / "cut.ckpt"), str(tmp_path / "o.pt")], "cut.ckpt")
    assert not marker.exists() and not (tmp_path / "o.pt").exists()


def test_a_target_that_is_neither_run_nor_checkpoint(tmp_path, capsys):
    refused(tmp_path, capsys, ["evaluate", str(tmp_path / "nowhere"), "--data", "synthetic:2"], "nowhere")


# ---------------------------------------------------------------- scene data


def test_truncated_and_foreign_shards(run, tmp_path, capsys):
    good = tmp_path / "good.npz"
    save_scenes(good, synthetic_scenes(2, seed=1))
    (tmp_path / "cut.npz").write_bytes(good.read_bytes()[:300])
    refused(tmp_path, capsys, ["evaluate", str(run), "--data", str(tmp_path / "cut.npz")], "cut.npz", "truncated")
    import numpy as np

    np.savez(tmp_path / "foreign.npz", header=np.array('{"format": "other"}'))
    refused(tmp_path, capsys, ["evaluate", str(run), "--data", str(tmp_path / "foreign.npz")], "foreign.npz")
    (tmp_path / "noshards").mkdir()
    refused(tmp_path, capsys, ["evaluate", str(run), "--data", str(tmp_path / "noshards")], "noshards", "no scene shards")


# ---------------------------------------------------------------- Argoverse


@pytest.fixture
def argo(tmp_path) -> Path:
    return make_dataset(tmp_path / "argo", {"train": 4})


def test_argoverse_missing_split_and_maps(argo, tmp_path, capsys):
    refused(tmp_path, capsys, ["argoverse", "prepare", str(argo), "--split", "val", "--out", str(tmp_path / "c")],
            "val/data", "split folder not found")
    refused(tmp_path, capsys, ["argoverse", "prepare", str(argo), "--map-dir", str(tmp_path / "nomaps"),
                               "--out", str(tmp_path / "c")], "nomaps")


def test_argoverse_a_bad_file_keeps_the_shards_good_scenes(argo, tmp_path, capsys):
    data = argo / "train" / "data"
    bad = data / "zzz.csv"
    write_csv(bad, [(0.0, "x", "AV", 1.0, 2.0, "PIT")])
    line = refused(tmp_path, capsys, ["argoverse", "prepare", str(argo), "--workers", "1", "--out", str(tmp_path / "c")],
                   "zzz.csv", "other 4 scenes are kept", new_files=True)
    assert "--on-error skip" in line
    # the good scenes are on disk; skip mode reuses them without redoing the shard
    assert main(["--quiet", "argoverse", "prepare", str(argo), "--workers", "1", "--on-error", "skip",
                 "--out", str(tmp_path / "c")]) == 0


def test_argoverse_a_shard_whose_only_scene_is_bad_says_nothing_was_kept(tmp_path, capsys):
    argo = make_dataset(tmp_path / "argo", {"train": 0})
    write_csv(argo / "train" / "data" / "1.csv", [(0.0, "x", "AV", 1.0, 2.0, "PIT")])
    line = refused(tmp_path, capsys, ["argoverse", "prepare", str(argo), "--workers", "1", "--out", str(tmp_path / "c")],
                   "1.csv", "nothing of that shard was written", new_files=True)
    assert "kept in" not in line and not list((tmp_path / "c").rglob("*.npz"))


def test_argoverse_partition_of_a_foreign_cache(tmp_path, capsys):
    cache = tmp_path / "cache"
    cache.mkdir()
    (cache / "manifest.json").write_text('{"format": "other"}')
    refused(tmp_path, capsys, ["argoverse", "partition", str(cache), "--out", str(tmp_path / "p.json")],
            "manifest.json", "'format'")


# ---------------------------------------------------------------- the disk


def test_a_full_disk_is_one_line_not_a_torch_error(tmp_path):
    """A file size limit makes every write past 64 kB fail as a full disk would (EFBIG);
    the checkpoint write must report it as an OS error naming the file."""
    script = textwrap.dedent(f"""
        import resource, signal, sys
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (64 * 1024, 64 * 1024))
        from fltp.fl.cli.main import main
        sys.exit(main(["--quiet", "train", "--out", {str(tmp_path / "run")!r}, *{TINY!r}, "--set", "model.embed_dim=32"]))
    """)
    proc = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300, check=False)
    assert proc.returncode == 2, proc.stderr[-2000:]
    assert "enforce fail" not in proc.stderr and "Traceback" not in proc.stderr
    assert proc.stderr.startswith(f"fltp: error: {tmp_path / 'run'}") and "size limit" in proc.stderr, proc.stderr


def test_sumo_loads_without_a_warning():
    """libsumo warns on import when pyarrow is not the Arrow it was built against (every fltp
    command that loads SUMO after pyarrow would print it): the pinned pair is silent."""
    out = subprocess.run([sys.executable, "-c", "import pyarrow, libsumo"], capture_output=True, text=True, check=True)
    assert out.stdout == "" and "Warning" not in out.stderr, out.stdout + out.stderr
