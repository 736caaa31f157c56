"""Run-directory safety: the folder lock, file modes, checkpoints without pickled objects,
the resume comparison over all tables, and refusals that leave the disk as it was."""

from __future__ import annotations

import os
import random
import subprocess
import sys
import textwrap

import numpy as np
import pytest
import torch
from fltp.fl.engine.checkpoint import RunDirError, load_checkpoint, save_checkpoint
from fltp.fl.engine.rng import global_rng_state, set_global_rng_state
from fltp.fl.experiments.run_dir import check_out_dir, config_changes, open_run_dir
from fltp.model import atomic_write_text, save_scenes, synthetic_scenes
from fltp.model.locks import LOCK_FILE, FolderLocked, exclusive_lock, is_locked_here, probe_lock
from fltp.model.scene_io import remove_stale_temp_files


def _hold_in_child(folder):
    proc = subprocess.Popen(
        [sys.executable, "-c", textwrap.dedent(f"""
            import time
            from fltp.model.locks import exclusive_lock
            with exclusive_lock({str(folder)!r}, "study directory"):
                print("held", flush=True)
                time.sleep(60)
        """)],
        stdout=subprocess.PIPE, text=True,
    )
    assert proc.stdout.readline().strip() == "held"
    return proc


def test_the_lock_excludes_other_processes_and_is_released_by_a_kill(tmp_path):
    holder = _hold_in_child(tmp_path)
    try:
        with (pytest.raises(FolderLocked, match=f"study directory is in use by fltp process {holder.pid}"),
              exclusive_lock(tmp_path, "study directory")):
            pass
        with pytest.raises(FolderLocked, match=str(holder.pid)):
            probe_lock(tmp_path)
    finally:
        holder.kill()
        holder.wait()
    with exclusive_lock(tmp_path) as path:  # SIGKILL released it
        assert path.read_text().strip() == str(os.getpid()) and is_locked_here(tmp_path)
        with exclusive_lock(tmp_path):  # re-entrant within the process
            pass
        assert is_locked_here(tmp_path)
    assert not is_locked_here(tmp_path)


def test_a_refused_start_removes_the_folders_it_made(tmp_path):
    out = tmp_path / "a" / "b"
    with pytest.raises(ValueError, match="boom"), open_run_dir(out, resume=False):
        assert out.is_dir()
        raise ValueError("boom")
    assert not (tmp_path / "a").exists()


def test_out_folder_rules(tmp_path):
    check_out_dir(tmp_path / "new", resume=False)
    (tmp_path / "empty").mkdir()
    check_out_dir(tmp_path / "empty", resume=False)
    (tmp_path / "user").mkdir()
    (tmp_path / "user" / "notes.txt").write_text("mine")
    with pytest.raises(RunDirError, match="not an fltp run directory"):
        check_out_dir(tmp_path / "user", resume=False)
    with pytest.raises(RunDirError, match="no config.toml"):
        check_out_dir(tmp_path / "user", resume=True)


def test_a_start_killed_before_its_first_file_leaves_a_folder_a_new_run_takes(tmp_path):
    killed = tmp_path / "killed"  # SIGKILLed while writing config.toml: the lock and a half file
    killed.mkdir()
    (killed / LOCK_FILE).write_text("12345\n")
    (killed / ".config.toml.i_24jakt.tmp").write_text("[fl]\nrou")
    with open_run_dir(killed, resume=False) as out:
        assert sorted(p.name for p in out.iterdir()) == [LOCK_FILE]  # the half file removed under the lock
    theirs = tmp_path / "theirs"  # the same name pattern without fltp's lock file is somebody's file
    theirs.mkdir()
    (theirs / ".draft.txt.tmp").write_text("mine")
    with pytest.raises(RunDirError, match="not empty and not an fltp run directory"):
        check_out_dir(theirs, resume=False)
    (killed / "notes.txt").write_text("mine")
    with pytest.raises(RunDirError, match="not empty and not an fltp run directory"):
        check_out_dir(killed, resume=False)


@pytest.mark.parametrize("umask", [0o022, 0o002, 0o077])
def test_atomic_writes_honour_the_umask(tmp_path, umask):
    old = os.umask(umask)
    try:
        atomic_write_text(tmp_path / "a.txt", "x")
        save_scenes(tmp_path / "s.npz", synthetic_scenes(1, seed=0))
        with open(tmp_path / "plain.txt", "w") as f:
            f.write("x")
    finally:
        os.umask(old)
    want = (tmp_path / "plain.txt").stat().st_mode & 0o777
    assert want == 0o666 & ~umask
    for name in ("a.txt", "s.npz"):
        assert (tmp_path / name).stat().st_mode & 0o777 == want, name


def test_stale_temp_files_are_found_below_the_folder(tmp_path):
    (tmp_path / "checkpoints").mkdir()
    stale = [tmp_path / ".rounds.csv.x1.tmp", tmp_path / "checkpoints" / ".last.pt.x2.tmp"]
    for p in stale:
        p.write_text("half")
    (tmp_path / "keep.tmp").write_text("not ours")
    assert sorted(remove_stale_temp_files(tmp_path)) == sorted(stale)
    assert (tmp_path / "keep.tmp").exists() and not any(p.exists() for p in stale)


def test_rng_states_round_trip_through_a_weights_only_checkpoint(tmp_path):
    np.random.seed(1)
    random.seed(2)
    torch.manual_seed(3)
    np.random.normal()  # a cached Gaussian is part of numpy's state
    save_checkpoint(tmp_path / "c.pt", {"weights": {"w": torch.ones(2)}, "rng": global_rng_state()})
    expected = (np.random.normal(), random.random(), torch.rand(1).item())
    np.random.seed(9)
    random.seed(9)
    state = load_checkpoint(tmp_path / "c.pt")
    set_global_rng_state(state["rng"])
    assert (np.random.normal(), random.random(), torch.rand(1).item()) == expected


def test_config_changes_name_every_table_and_skip_the_resumable():
    old = {"name": "a", "data": {"seed": 0}, "model": {"dropout": 0.1}, "fl": {"rounds": 5, "betas": [0.9, 0.99]},
           "cosim": {"egos": 4}}
    new = {"name": "b", "data": {"seed": 1}, "model": {"dropout": 0.2}, "fl": {"rounds": 9, "betas": (0.9, 0.99)},
           "cosim": {"egos": 5, "seed": 2}}
    changed = config_changes(old, new, frozenset({"fl.rounds"}))
    assert [c.split(" ")[0] for c in changed] == ["cosim.egos", "cosim.seed", "data.seed", "model.dropout", "name"]
    assert "model.dropout (0.1 -> 0.2)" in changed


def test_a_manifest_keeps_the_keys_other_writers_added():
    from fltp.fl.experiments.run_dir import RunManifest

    doc = {"format": "fltp-fl-run-v1", "config": {"rounds": 3}, "status": "finished", "runtime": {"name": "flower"},
           "data": {"fingerprint": "ab"}, "init": None}
    manifest = RunManifest.from_dict(doc)
    assert manifest.extra == {"runtime": {"name": "flower"}} and manifest.data == {"fingerprint": "ab"}
    back = manifest.to_dict()
    assert back["runtime"] == {"name": "flower"} and "privacy" not in back and "resumed" not in back
    assert RunManifest.from_dict(back) == manifest
