"""SUMO co-simulation: ego fleets that record nearby tracks into per-vehicle datasets."""
