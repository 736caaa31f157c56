"""Shipped SUMO scenarios (networks, demand, configs) and the scenario generator."""

from .generate import KINDS, generate
from .registry import (
    Scenario,
    ScenarioError,
    ScheduleEvent,
    list_scenarios,
    load_scenario,
    shipped_names,
)

__all__ = [
    "KINDS", "Scenario", "ScenarioError", "ScheduleEvent", "generate", "list_scenarios", "load_scenario",
    "shipped_names",
]
