"""The README's "Using it" commands run as written and in order (each made small by options
appended after the README's own, which argparse and ``--set`` let win), so a README line
cannot break unseen."""

from __future__ import annotations

import shlex
from pathlib import Path

from fltp.fl.cli.main import main

ROOT = Path(__file__).resolve().parents[1]
SMALL_MODEL = ["--set", "model.embed_dim=16", "--set", "model.num_heads=2", "--set", "model.num_temporal_layers=1"]
FEW_ROUNDS = ["--set", "fl.rounds=1", "--set", "fl.epochs=1", "--set", "fl.eval_every=1", "--set", "fl.progress=false"]
#: what each command gets appended: a short recording, one round of a small model
SMALLER = {
    "simulate": ["--egos", "4", "--duration", "40"],
    "train": [*SMALL_MODEL, *FEW_ROUNDS, "--set", "fl.f1=0.5", "--set", "fl.f2=1.0", "--set", "data.min_scenes=1"],
    "resume": ["--set", "fl.rounds=2"],
    "run": [*SMALL_MODEL, *FEW_ROUNDS, "--set", "cosim.egos=4", "--set", "cosim.warmup=40.0", "--set", "cosim.min_scenes=1"],
}


def readme_commands() -> list[list[str]]:
    """The ``fltp`` command lines of the README's "Using it" block, comments dropped."""
    text = (ROOT / "README.md").read_text()
    block = text.split("\n## Using it\n", 1)[1].split("```bash\n", 1)[1].split("```", 1)[0]
    lines = [line.split("#", 1)[0].strip() for line in block.splitlines()]
    return [shlex.split(line) for line in lines if line]


def test_the_using_it_block_runs_in_order(tmp_path, monkeypatch, capsys):
    commands = readme_commands()
    assert [c[1] for c in commands] == ["scenarios", "scenarios", "simulate", "train", "train", "run", "evaluate", "report"]
    monkeypatch.chdir(tmp_path)
    (tmp_path / "examples").symlink_to(ROOT / "examples")  # the README runs from the project root
    for words in commands:
        assert words[0] == "fltp"
        kind = "resume" if "--resume" in words else words[1]
        args = [*words[1:], *SMALLER.get(kind, [])]
        code = main(["--quiet", *args])
        assert code == 0, (" ".join(words), capsys.readouterr().err[-2000:])
    plots = list((tmp_path / "runs" / "alfltp-au" / "plots").glob("scene_*.png"))
    assert len(plots) == 4 and all(p.stat().st_size > 0 for p in plots)
    assert (tmp_path / "runs" / "report" / "report.md").is_file()


def test_importing_fltp_leaves_the_matplotlib_backend_alone():
    """A notebook that imports fltp keeps its plotting backend: fltp draws without pyplot."""
    import subprocess
    import sys

    code = (
        "import matplotlib; before = dict.__getitem__(matplotlib.rcParams, 'backend')\n"
        "import fltp.fl.experiments.experiment, fltp.fl.experiments.run_report, fltp.fl.experiments.study.report, fltp.fl.experiments.demo, fltp.model.plots, fltp.cosim.plots\n"
        "import sys; assert 'matplotlib.pyplot' not in sys.modules, 'pyplot imported'\n"
        "assert dict.__getitem__(matplotlib.rcParams, 'backend') == before, 'backend changed'\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-2000:]
