"""pybullet worlds (single-leg rail, hexapod), terrain builders and the executor."""

from sim.executor import TrialResult, child_seed, run_trial, run_trials
from sim.morphology import Morphology, list_morphologies, load_morphology
from sim.world import HexapodWorld, RailWorld, World, WorldOptions, make_world, shared_world

__all__ = [
    "HexapodWorld",
    "Morphology",
    "RailWorld",
    "TrialResult",
    "World",
    "WorldOptions",
    "child_seed",
    "list_morphologies",
    "load_morphology",
    "make_world",
    "run_trial",
    "run_trials",
    "shared_world",
]
