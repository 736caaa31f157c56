"""Studies: strategies compared over seeds and a grid of fleet factors, paired on shared
recordings, with intervals, paired tests and the paper's claims checked (``fltp study``)."""

from .runner import Study
from .spec import Cell, RunSpec, StrategyEntry, StudySpec, StudySpecError, parse_spec

__all__ = ["Cell", "RunSpec", "StrategyEntry", "Study", "StudySpec", "StudySpecError", "parse_spec"]
