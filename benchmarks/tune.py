"""Try one method's settings on tuning seeds (not the table's): one JSON line per run.

    python benchmarks/tune.py --task rail:hind --budget 900 --seeds 101 102 103 \\
        --set population_size=15 pressure=1.5 --label small-pop --log tune.jsonl

``--method ens3`` (default) takes ``--set KEY=VALUE`` for any field of
:class:`~benchmarks.peers.ens3_adapter.Ens3Settings`; ``neat`` and ``cma`` run with
the table's settings, as reference points on the same tuning seeds. The last line
printed is the medians over the seeds (best, re-test, hidden, synapses).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import fields
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from benchmarks.peers.common import TASKS, run_method  # noqa: E402


def parse_settings(pairs: list[str]) -> dict[str, object]:
    """``['pressure=1.5', 'seed_net=direct']`` -> typed ENS3 settings."""
    from benchmarks.peers.ens3_adapter import Ens3Settings

    types = {f.name: f.type for f in fields(Ens3Settings)}
    defaults = Ens3Settings()
    out: dict[str, object] = {}
    for pair in pairs:
        key, _, text = pair.partition("=")
        if key not in types:
            raise SystemExit(f"tune: unknown ENS3 setting {key!r}; known: {', '.join(types)}")
        default = getattr(defaults, key)
        try:
            if isinstance(default, bool):
                out[key] = text.lower() in ("1", "true", "yes")
            elif isinstance(default, int):
                out[key] = int(text)
            elif isinstance(default, float):
                out[key] = float(text)
            else:
                out[key] = text
        except ValueError:
            kind = "an integer" if isinstance(default, int) else "a number"
            raise SystemExit(f"tune: setting {key}={text!r}: expected {kind}") from None
    try:
        Ens3Settings(**out)
    except ValueError as error:
        raise SystemExit(f"tune: {error}") from None
    return out


def make(method: str, settings: dict[str, object], population: int | None):  # noqa: ANN201
    if method == "ens3":
        from benchmarks.peers.ens3_adapter import Ens3Method, Ens3Settings

        return Ens3Method(Ens3Settings(**settings))
    if method == "neat":
        from benchmarks.peers.neat_adapter import NeatMethod, NeatSettings

        return NeatMethod(NeatSettings(pop_size=population) if population else NeatSettings())
    from benchmarks.peers.cma_adapter import CmaMethod

    return CmaMethod()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--task", default="rail:hind", choices=sorted(TASKS))
    parser.add_argument("--budget", type=int, default=900)
    parser.add_argument("--seeds", type=int, nargs="+", default=[101, 102, 103, 104, 105])
    parser.add_argument("--method", default="ens3", choices=("ens3", "neat", "cma"))
    parser.add_argument("--set", nargs="*", default=[], dest="pairs", metavar="KEY=VALUE")
    parser.add_argument("--population", type=int, default=None, help="NEAT pop_size")
    parser.add_argument("--label", default="")
    parser.add_argument("--log", type=Path, default=None, help="append JSON lines here")
    parser.add_argument("--jobs", type=int, default=1)
    args = parser.parse_args(argv)
    settings = parse_settings(args.pairs) if args.method == "ens3" else {}
    if args.population and args.method == "ens3":
        settings["population_size"] = args.population
    method = make(args.method, settings, args.population)

    from evo.evaluate import Evaluator

    rows = []
    with Evaluator(args.jobs) as evaluator:
        for seed in args.seeds:
            started = time.perf_counter()
            result = run_method(
                method, TASKS[args.task], budget=args.budget, seed=seed, evaluator=evaluator
            )
            row = {
                "label": args.label,
                "method": args.method,
                "task": args.task,
                "budget": args.budget,
                "seed": seed,
                "settings": settings,
                "best": round(result.best_fitness, 4),
                "retest": round(result.retest_fitness, 4),
                "hidden": result.hidden,
                "synapses": result.synapses,
                "seconds": round(time.perf_counter() - started, 1),
            }
            top = max(result.evaluations, key=lambda e: e.fitness, default=None)
            if top is not None and top.fitness != result.best_fitness:
                # the run reports another net than its top scorer (ens3's pruning)
                row["top"] = [round(top.fitness, 4), top.hidden, top.synapses]
            rows.append(row)
            print(json.dumps(row), flush=True)
            if args.log:
                with args.log.open("a", encoding="utf-8") as file:
                    file.write(json.dumps(row) + "\n")
    summary = {
        key: float(np.median([r[key] for r in rows]))
        for key in ("best", "retest", "hidden", "synapses")
    }
    print(f"MEDIAN {args.label} {json.dumps(summary)}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
