"""The CLI's one error path: expected failures become one line and exit code 2."""

from __future__ import annotations

import errno

from fltp.fl.cli.main import describe_error, main


def test_a_sumo_error_says_the_recording_stays_and_how_to_go_on():
    import libsumo

    try:
        libsumo.vehicle.getSpeed("nobody")  # no simulation: libsumo's own error
    except Exception as exc:  # noqa: BLE001 - whichever of libsumo's types it is
        error = exc
    line = describe_error(error, "runs/online", resumable=True)
    assert line.startswith("SUMO failed: ") and "runs/online stay readable" in line
    assert "--resume runs/online" in line
    assert "--resume" not in describe_error(error, "runs/rec", resumable=False)


def test_os_errors_name_the_file_and_the_fix():
    full = OSError(errno.ENOSPC, "No space left on device", "runs/a/checkpoints/last.pt")
    assert describe_error(full) == "runs/a/checkpoints/last.pt: No space left on device; the disk is full: " \
                                   "free space or choose a folder on another disk"
    assert "read-only" in describe_error(PermissionError(errno.EROFS, "Read-only file system", "x"))


def test_debug_shows_the_traceback_and_still_exits_2(tmp_path, capsys):
    assert main(["--log-level", "DEBUG", "train", "--set", "fl.roundz=1", "--out", str(tmp_path / "r")]) == 2
    err = capsys.readouterr().err
    assert "Traceback" in err and err.rstrip().splitlines()[-1].startswith("fltp: error: unknown key 'roundz'")
    assert not (tmp_path / "r").exists()
