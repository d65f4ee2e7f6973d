"""Evolution speed: evaluations per second with 1 and 2 workers, and the loop's overhead.

    python benchmarks/evolution.py [--config configs/quickstart.yaml] [--generations 3]

1. One generation's trials (the config's population, scenarios and trials) evaluated
   with 1 worker and with 2 loky workers, after a warm-up generation so every worker
   has built its world: trials per second (best of three) side by side, and the speedup.
2. A short real run with 2 workers: the share of each generation's wall time spent
   outside evaluation (selection, variation, logs, best nets, checkpoint, plot).

Prints figures; asserts nothing about time (the machine may be shared).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from evo.evaluate import Evaluator  # noqa: E402
from evo.population import initial_population  # noqa: E402
from evo.run import Evolution, generation_jobs, start_run  # noqa: E402
from evo.setup import prepare  # noqa: E402


def trials_per_second(jobs: int, config, population) -> tuple[float, int]:
    with Evaluator(jobs=jobs) as evaluator:
        list(evaluator.run(generation_jobs(population, config, 0)))  # worlds built here
        best = float("inf")
        for generation in (1, 2, 3):  # best of three: the machine may be shared
            work = generation_jobs(population, config, generation)
            started = time.perf_counter()
            reports = list(evaluator.run(work))
            best = min(best, time.perf_counter() - started)
    return len(reports) / best, len(reports)


def overhead_share(config_path: Path, generations: int) -> tuple[float, float, float]:
    prepared = prepare(config_path, {"generations": generations})
    with tempfile.TemporaryDirectory() as tmp, Evaluator(jobs=2) as evaluator:
        store, state = start_run(prepared, Path(tmp) / "run")
        evolution = Evolution(store, state, evaluator, progress=False, echo=lambda line: None)
        evolution.step(0)  # warm-up: worker start and world construction
        evolution.seconds_total = evolution.seconds_evaluating = 0.0
        for generation in range(1, generations):
            evolution.step(generation)
        evolution.plot()
    total, evaluating = evolution.seconds_total, evolution.seconds_evaluating
    return total, evaluating, (total - evaluating) / total


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=str(ROOT / "configs" / "quickstart.yaml"))
    parser.add_argument("--generations", type=int, default=4)
    args = parser.parse_args()
    config = prepare(args.config).config.at(0)
    population = initial_population(prepare(args.config).seeds, config)
    print(
        f"config {args.config}: world {config.world}, {len(population)} individuals x "
        f"{len(config.scenarios)} scenarios x {config.trials} trials, "
        f"{config.warmup}+{config.steps} net steps"
    )
    one, n = trials_per_second(1, config, population)
    two, _ = trials_per_second(2, config, population)
    print(f"{'workers':>8} {'trials/s':>10}")
    print(f"{1:>8} {one:>10.1f}")
    print(f"{2:>8} {two:>10.1f}")
    print(f"speedup with 2 workers: {two / one:.2f} (goal >= 1.7 on 2 free cores; {n} trials)")
    total, evaluating, share = overhead_share(Path(args.config), args.generations)
    print(
        f"run of {args.generations - 1} generations (2 workers): {total:.1f} s, "
        f"evaluation {evaluating:.1f} s, outside evaluation {100 * share:.2f} % (goal < 2 %)"
    )


if __name__ == "__main__":
    main()
