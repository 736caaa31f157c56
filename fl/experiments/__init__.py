"""Experiments on the engine: configs, data sources, run directories, baselines, online and
replayed fleets, the recipe, the paper's reproduction, the demo, studies and reports."""
