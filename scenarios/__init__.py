"""Terrain scenarios after thesis Fig. 14, with random parameters drawn per trial."""

from scenarios.loader import list_scenarios, load_scenario, load_scenarios, parse_scenario
from scenarios.model import (
    FEATURE_PARAMS,
    FLAT,
    Feature,
    ResolvedFeature,
    ResolvedScenario,
    Scenario,
)

__all__ = [
    "FEATURE_PARAMS",
    "FLAT",
    "Feature",
    "ResolvedFeature",
    "ResolvedScenario",
    "Scenario",
    "list_scenarios",
    "load_scenario",
    "load_scenarios",
    "parse_scenario",
]
