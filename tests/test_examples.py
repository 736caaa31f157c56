"""Every shipped example config parses as what it is: a study spec or an experiment."""

from pathlib import Path

import pytest
from fltp.fl.experiments.experiment import load_config
from fltp.fl.experiments.study.spec import load_spec_text

EXAMPLES = sorted((Path(__file__).resolve().parents[1] / "examples").glob("*.toml"))


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_parses(path):
    if "[study]" in path.read_text():
        spec = load_spec_text(path.read_text(), str(path))
        assert spec.runs() and spec.threads == 1
    else:
        config = load_config(path)
        assert config.fl.rounds >= 1


def test_the_selection_study_adapts_a_pretrained_start_for_20_rounds_on_16_egos():
    spec = load_spec_text((EXAMPLES[0].parent / "study_selection.toml").read_text(), "study_selection.toml")
    assert spec.pretrain is not None and "Pretrained" in spec.labels
    assert spec.base["fl"]["rounds"] >= 20 and spec.base["cosim"]["egos"] >= 16
