"""ENS3 evolution: operators, Poisson selection, the generation loop, run store, CLI.

Public API (imported lazily, so ``ens3`` starts fast)::

    evolve(config_path, out, jobs=2)      start a run      (evo.api)
    resume(run_dir)                        continue a run   (evo.api)
    run_status(run_dir)                    summary text     (evo.api)
    select(fitness, N, gamma, rng, ...)    offspring counts (evo.selection)
    vary(net, variation, restrictions, mode, rng)           (evo.variation)
    RunConfig, load_config                 the config       (evo.config, evo.configfile)
"""

from __future__ import annotations

from nets.lazy import lazy_exports

_EXPORTS = {
    "evolve": "evo.api",
    "resume": "evo.api",
    "run_status": "evo.api",
    "select": "evo.selection",
    "selection_rates": "evo.selection",
    "vary": "evo.variation",
    "RunConfig": "evo.config",
    "load_config": "evo.configfile",
    "Evolution": "evo.run",
    "Evaluator": "evo.evaluate",
    "reference_table": "evo.options",
}
__all__ = sorted(_EXPORTS)
__getattr__ = lazy_exports(__name__, _EXPORTS)
