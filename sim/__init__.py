"""pybullet worlds (single-leg rail, hexapod), terrain builders and the executor.

Names are loaded on first use, so importing the CLI (which registers every command) does
not load pybullet.
"""

from __future__ import annotations

from nets.lazy import lazy_exports

_EXPORTS = {
    "TrialResult": "sim.executor",
    "child_seed": "sim.executor",
    "run_trial": "sim.executor",
    "run_trials": "sim.executor",
    "Morphology": "sim.morphology",
    "list_morphologies": "sim.morphology",
    "load_morphology": "sim.morphology",
    "HexapodWorld": "sim.world",
    "RailWorld": "sim.world",
    "World": "sim.world",
    "WorldOptions": "sim.world",
    "make_world": "sim.world",
    "shared_world": "sim.world",
}

__all__ = sorted(_EXPORTS)
__getattr__ = lazy_exports(__name__, _EXPORTS)
