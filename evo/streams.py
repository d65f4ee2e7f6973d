"""The one table of random streams: the first word of every seed key after the run seed.

Every random draw of a run comes from ``SeedSequence([run_seed, STREAM, ...coordinates])``,
so results depend on no worker count or order, and two kinds of draw never share numbers.
A new kind of draw takes a new word here (``unique`` refuses a repeated one); an existing
word never changes, or old runs would no longer resume to the same result.
"""

from __future__ import annotations

from enum import IntEnum, unique


@unique
class Stream(IntEnum):
    TRIAL = 0
    """A trial's terrain draws and noise: (generation, individual, scenario, trial)."""
    SELECTION = 1
    """Poisson selection of a generation (and population)."""
    VARIATION = 2
    """The mutations of one child."""
    REPLAY = 3
    """The end-of-run replay of the best net, per scenario."""
    PARTNERS = 4
    """Co-evolution: random team-mates, per generation and round."""
    DIRECT_SEED = 7
    """Benchmark adapter: the direct-connection seed nets."""
    CMA_PHASE = 8
    """Benchmark adapter: CMA-ES tuning."""
    EVALUATION = 101
    """``ens3 evaluate``: (scenario, repeat), the same for every net."""
