"""The thesis pipeline in one run directory: legs on the rail, then the hexapod's legs and
coupling co-evolved from them, then the hexapod tested on flat and rough ground.

    DIR/legs/fore, legs/middle, legs/hind   the rail evolutions (ordinary run directories)
    DIR/legs/<leg>/hexapod-leg.yaml         with leg_motor_range: the leg net edited for the hexapod
    DIR/hexapod.yaml                        the co-evolution config, seeded with the legs' nets
    DIR/hexapod/                            the co-evolution (best.yaml: the assembled hexapod)
    DIR/evaluation.csv                      one row per net, scenario and trial seed
    DIR/footfall-<net>-<scenario>.png       footfall diagrams (trial seed of the first row)
    DIR/mechanism.txt                       the mechanism summary of the leg nets
    DIR/summary.md                          medians per net and scenario, and where time went

Every stage is resumable: a finished run is kept, an interrupted one resumed, so
``ens3 pipeline CONFIG --out DIR --resume`` continues wherever a kill left it, to the
result an uninterrupted pipeline gives.
"""

from __future__ import annotations

import csv
import io
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from nets.edit import narrow_output
from nets.errors import InputError
from nets.files import write_atomic
from nets.interface import LEG_MOTORS
from nets.netfile import dumps_net, load_net

LEGS = ("fore", "middle", "hind")
PIPELINE_KEYS = {
    "ens3-pipeline",
    "legs",
    "leg_net",
    "leg_motor_range",
    "hexapod",
    "evaluation",
    "seed",
}
EVALUATION_KEYS = {"scenarios", "steps", "warmup", "seeds"}


@dataclass(frozen=True, kw_only=True)
class Evaluation:
    """How the finished hexapod is tested."""

    scenarios: tuple[str, ...] = ("flat", "rough")
    steps: int = 300
    """Counted net steps per trial, after the warm-up."""
    warmup: int = 20
    seeds: tuple[int, ...] = (0, 1, 2)
    """Trial seeds (noise and terrain draws), one trial per seed and scenario."""


@dataclass(frozen=True, kw_only=True)
class Pipeline:
    """A pipeline config: the leg run configs, the co-evolution config, the evaluation."""

    legs: dict[str, Path]
    hexapod: Path
    leg_net: str = "best-pruned.yaml"
    """Which net of each leg run seeds the co-evolution (best.yaml if it is missing)."""
    leg_motor_range: dict[str, tuple[float, float]] = field(default_factory=dict)
    """Motors of each leg net moved onto (low, high) before the hexapod stage
    (:func:`nets.edit.narrow_output`): the rail legs' bistable full lift, which the servos
    cannot undo within a tripod's swing (docs/thesis_method.md, section 5)."""
    seed: int | None = None
    """Run seed for every stage (None: each config's own)."""
    evaluation: Evaluation = field(default_factory=Evaluation)


def load_pipeline(path: str | Path) -> Pipeline:
    """Read and check a pipeline config; errors name the file and key."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError("pipeline config not found", file=path) from None
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as err:
        raise InputError(f"cannot read the pipeline config: {err}", file=path) from None
    if not isinstance(data, dict) or data.get("ens3-pipeline") != 1:
        raise InputError("expected a mapping with 'ens3-pipeline: 1'", file=path)
    unknown = sorted(set(data) - PIPELINE_KEYS)
    if unknown:
        raise InputError(
            f"unknown key; expected {', '.join(sorted(PIPELINE_KEYS))}", file=path, key=unknown[0]
        )
    legs = data.get("legs")
    if not isinstance(legs, dict) or set(legs) != set(LEGS):
        raise InputError("expected fore, middle and hind run configs", file=path, key="legs")
    configs = {leg: _relative(path, legs[leg], f"legs.{leg}") for leg in LEGS}
    hexapod = _relative(path, data.get("hexapod"), "hexapod")
    seed = data.get("seed")
    if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or seed < 0):
        raise InputError(f"expected an integer >= 0, got {seed!r}", file=path, key="seed")
    leg_net = data.get("leg_net", "best-pruned.yaml")
    if leg_net not in ("best.yaml", "best-pruned.yaml"):
        raise InputError("expected best.yaml or best-pruned.yaml", file=path, key="leg_net")
    return Pipeline(
        legs=configs,
        hexapod=hexapod,
        leg_net=leg_net,
        leg_motor_range=_motor_ranges(data.get("leg_motor_range", {}), path),
        seed=seed,
        evaluation=_evaluation(data.get("evaluation", {}), path),
    )


def _motor_ranges(data: Any, path: Path) -> dict[str, tuple[float, float]]:
    expected = f"a mapping of leg motors ({', '.join(LEG_MOTORS)}) to [low, high]"
    if not isinstance(data, dict) or set(data) - set(LEG_MOTORS):
        raise InputError(f"expected {expected}", file=path, key="leg_motor_range")
    ranges = {}
    for motor, bounds in data.items():
        if not (
            isinstance(bounds, list)
            and len(bounds) == 2
            and all(isinstance(b, int | float) and not isinstance(b, bool) for b in bounds)
            and -1.0 < bounds[0] < bounds[1] < 1.0
        ):
            raise InputError(
                "expected [low, high] with -1 < low < high < 1",
                file=path,
                key=f"leg_motor_range.{motor}",
            )
        ranges[motor] = (float(bounds[0]), float(bounds[1]))
    return ranges


def _relative(config: Path, value: Any, key: str) -> Path:
    if not isinstance(value, str) or not value:
        raise InputError("expected a run config path", file=config, key=key)
    target = (config.parent / value).resolve()
    if not target.is_file():
        raise InputError(
            f"{value} not found (paths are relative to this file)", file=config, key=key
        )
    return target


def _evaluation(data: Any, path: Path) -> Evaluation:
    if not isinstance(data, dict) or set(data) - EVALUATION_KEYS:
        raise InputError(
            f"expected a mapping of {', '.join(sorted(EVALUATION_KEYS))}",
            file=path,
            key="evaluation",
        )
    defaults = Evaluation()
    scenarios = data.get("scenarios", list(defaults.scenarios))
    seeds = data.get("seeds", list(defaults.seeds))
    steps, warmup = data.get("steps", defaults.steps), data.get("warmup", defaults.warmup)
    if not (
        isinstance(scenarios, list) and scenarios and all(isinstance(s, str) for s in scenarios)
    ):
        raise InputError("expected a list of scenario names", file=path, key="evaluation.scenarios")
    if not (isinstance(seeds, list) and seeds and all(_count(s, 0) for s in seeds)):
        raise InputError("expected a list of integers >= 0", file=path, key="evaluation.seeds")
    if not _count(steps, 1) or not _count(warmup, 0):
        raise InputError(
            "expected steps >= 1 and warmup >= 0 (integers)", file=path, key="evaluation"
        )
    return Evaluation(scenarios=tuple(scenarios), steps=steps, warmup=warmup, seeds=tuple(seeds))


def _count(value: Any, low: int) -> bool:
    return isinstance(value, int) and not isinstance(value, bool) and low <= value <= 10**6


def run_pipeline(
    config_path: str | Path,
    out: str | Path,
    *,
    resume: bool = False,
    jobs: int = 1,
    echo=print,
) -> Path:
    """Run (or with ``resume`` continue) the pipeline of ``config_path`` into ``out``."""
    from evo.api import evolve
    from evo.api import resume as resume_run
    from evo.store import RunStore

    pipeline = load_pipeline(config_path)
    out = Path(out)
    if not resume:
        RunStore.check_new(out)
    elif not (out / "pipeline.yaml").is_file():
        raise InputError("not a pipeline directory (no pipeline.yaml)", file=out, key="--resume")
    out.mkdir(parents=True, exist_ok=True)
    if not resume:
        _copy_configs(pipeline, Path(config_path), out)
        pipeline = load_pipeline(out / "pipeline.yaml")
    seconds: dict[str, float] = {}
    overrides = {} if pipeline.seed is None else {"seed": pipeline.seed}

    def stage(name: str, config: Path, run_dir: Path) -> None:
        started = time.perf_counter()
        if (run_dir / "setup.pkl").is_file():
            store, state = RunStore.open(run_dir)
            if state.finished and _has_best(run_dir):
                echo(f"{name}: finished earlier ({run_dir})")
                return
            echo(f"{name}: resuming {run_dir}")
            resume_run(run_dir, jobs=jobs)
        else:
            echo(f"{name}: evolving {config.name} into {run_dir}")
            evolve(config, run_dir, overrides=overrides, jobs=jobs)
        seconds[name] = time.perf_counter() - started

    for leg in LEGS:
        stage(f"{leg} leg", pipeline.legs[leg], out / "legs" / leg)
    leg_nets = {leg: _leg_net(out / "legs" / leg, pipeline.leg_net) for leg in LEGS}
    hexapod_legs = {leg: _hexapod_leg(leg_nets[leg], pipeline.leg_motor_range) for leg in LEGS}
    hexapod_config = out / "hexapod.yaml"
    if not hexapod_config.is_file():
        write_atomic(hexapod_config, _seeded_hexapod_config(pipeline.hexapod, hexapod_legs))
    stage("hexapod", hexapod_config, out / "hexapod")
    started = time.perf_counter()
    rows = evaluate_hexapod(out, pipeline.evaluation)
    mechanism = _mechanism_summary(leg_nets)
    write_atomic(out / "mechanism.txt", mechanism)
    seconds["evaluation"] = time.perf_counter() - started
    write_atomic(out / "summary.md", _summary(rows, mechanism, seconds))
    echo(f"wrote {out / 'evaluation.csv'}, {out / 'summary.md'}, {out / 'mechanism.txt'}")
    return out


def _copy_configs(pipeline: Pipeline, source: Path, out: Path) -> None:
    """The pipeline config and the run configs it names, into ``out`` (the copy's paths
    point at the copies: the directory describes itself and resumes from itself)."""
    (out / "configs").mkdir(parents=True, exist_ok=True)
    data = yaml.safe_load(source.read_text(encoding="utf-8"))
    for leg in LEGS:
        copy = out / "configs" / f"{leg}-{pipeline.legs[leg].name}"
        write_atomic(copy, with_absolute_refs(pipeline.legs[leg]))
        data["legs"][leg] = str(copy.relative_to(out))
    copy = out / "configs" / pipeline.hexapod.name
    write_atomic(copy, with_absolute_refs(pipeline.hexapod))
    data["hexapod"] = str(copy.relative_to(out))
    header = f"# {source}, with the run configs it names copied to configs/\n"
    write_atomic(out / "pipeline.yaml", header + yaml.safe_dump(data, sort_keys=False))


def with_absolute_refs(config: Path) -> str:
    """A run config's text, its net file references (seeds, co-evolution seeds) made
    absolute so that a copy elsewhere names the same files; as written if it has none."""
    text = config.read_text(encoding="utf-8")
    data = yaml.safe_load(text)
    if not isinstance(data, dict):
        return text
    changed = False

    def absolute(refs: Any) -> Any:
        nonlocal changed
        if not isinstance(refs, list):
            return refs
        out = []
        for ref in refs:
            net = ref.get("net") if isinstance(ref, dict) else ref
            if isinstance(net, str) and not net.startswith("seed:") and not Path(net).is_absolute():
                changed = True
                net = str((config.parent / net).resolve())
                ref = {**ref, "net": net} if isinstance(ref, dict) else net
            out.append(ref)
        return out

    if "seeds" in data:
        data["seeds"] = absolute(data["seeds"])
    if isinstance(data.get("coevolution"), dict):
        data["coevolution"] = {k: absolute(v) for k, v in data["coevolution"].items()}
    if not changed:
        return text
    return f"# {config}, net paths made absolute\n" + yaml.safe_dump(data, sort_keys=False)


def _has_best(run_dir: Path) -> bool:
    return (run_dir / "best.yaml").is_file()


def _leg_net(run_dir: Path, name: str) -> Path:
    net = run_dir / name
    return net if net.is_file() else run_dir / "best.yaml"


def _hexapod_leg(leg_net: Path, ranges: dict[str, tuple[float, float]]) -> Path:
    """The leg net the hexapod stage starts from: the rail leg's, its motors moved onto
    ``ranges`` (written beside it as hexapod-leg.yaml) if any are given."""
    if not ranges:
        return leg_net
    net = load_net(leg_net)
    for motor, (low, high) in ranges.items():
        net = narrow_output(net, motor, low, high)
    edited = leg_net.parent / "hexapod-leg.yaml"
    write_atomic(edited, dumps_net(net))
    return edited


def _seeded_hexapod_config(template: Path, leg_nets: dict[str, Path]) -> str:
    """The co-evolution config ``template`` with the leg populations seeded by the legs'
    nets (the coupling seeds and everything else as written)."""
    data = yaml.safe_load(template.read_text(encoding="utf-8"))
    coevolution = dict(data.get("coevolution") or {})
    for leg in LEGS:
        coevolution[leg] = [str(leg_nets[leg].resolve())]
    data["coevolution"] = coevolution
    header = f"# {template.name}, its legs seeded by the pipeline's rail legs\n"
    return header + yaml.safe_dump(data, sort_keys=False)


@dataclass(frozen=True, kw_only=True)
class HexapodTrial:
    """One evaluation trial of a hexapod net."""

    net: str
    scenario: str
    seed: int
    distance: float
    speed: float
    support: float
    fallen: bool
    tripod_index: float
    step_frequency: dict[str, float]
    duty_factor: dict[str, float]

    def row(self) -> dict[str, Any]:
        out = {
            k: getattr(self, k)
            for k in (
                "net",
                "scenario",
                "seed",
                "distance",
                "speed",
                "support",
                "fallen",
                "tripod_index",
            )
        }
        out.update({f"f_{leg}": v for leg, v in self.step_frequency.items()})
        out.update({f"duty_{leg}": v for leg, v in self.duty_factor.items()})
        return out


def evaluate_hexapod(out: Path, evaluation: Evaluation) -> list[HexapodTrial]:
    """The co-evolved hexapod and the same legs without coupling, on every scenario and
    trial seed; writes evaluation.csv and a footfall diagram per net and scenario."""
    from analysis.gait import plot_footfall
    from nets import seed_net
    from nets.connector import assemble
    from sim import make_world, run_trial

    run = out / "hexapod"
    coupled = load_net(run / "best.yaml")
    legs = [load_net(run / f"best-{leg}.yaml") for leg in LEGS]
    uncoupled = assemble(*legs, seed_net("coupling-none"), mode="any")
    world = make_world("hexapod")
    trials: list[HexapodTrial] = []
    for name, net in (("coupled", coupled), ("uncoupled", uncoupled)):
        for scenario in evaluation.scenarios:
            for k, seed in enumerate(evaluation.seeds):
                result = run_trial(
                    net,
                    world,
                    scenario,
                    evaluation.steps + evaluation.warmup,
                    seed=seed,
                    warmup=evaluation.warmup,
                )
                gait = result.gait
                trials.append(
                    HexapodTrial(
                        net=name,
                        scenario=scenario,
                        seed=seed,
                        distance=result.forward_distance,
                        speed=result.mean_speed,
                        support=result.support,
                        fallen=result.fallen or result.failed,
                        tripod_index=float("nan")
                        if gait.tripod_index is None
                        else gait.tripod_index,
                        step_frequency=gait.step_frequency,
                        duty_factor=gait.duty_factor,
                    )
                )
                if k == 0:
                    dt = world.options.time_step
                    plot_footfall(
                        result.stance,
                        gait.legs,
                        dt,
                        out / f"footfall-{name}-{scenario}.png",
                        title=f"{name} hexapod on {scenario}, seed {seed}",
                    )
    world.close()
    rows = [t.row() for t in trials]
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    write_atomic(out / "evaluation.csv", buffer.getvalue())
    return trials


def _mechanism_summary(leg_nets: dict[str, Path]) -> str:
    from analysis.mechanism import analyse_mechanism, format_line, format_summary, summarise
    from nets import load_net

    found = []
    lines = []
    for leg in LEGS:
        mechanism = analyse_mechanism(load_net(leg_nets[leg]), f"rail:{leg}")
        found.append(mechanism)
        lines.append(f"{leg}: {format_line(mechanism)}")
    return "\n".join(lines) + "\n\n" + format_summary(summarise(found)) + "\n"


def _median(values: list[float]) -> str:
    finite = [v for v in values if np.isfinite(v)]
    return f"{np.median(finite):.2f}" if finite else "n/a"


def _summary(trials: list[HexapodTrial], mechanism: str, seconds: dict[str, float]) -> str:
    lines = [
        "# Pipeline summary",
        "",
        "| net | scenario | distance | support | fallen | "
        "tripod index | steps/s (min-max) | duty (max) |",
        "| --- " * 8 + "|",
    ]
    for net in ("coupled", "uncoupled"):
        for scenario in dict.fromkeys(t.scenario for t in trials):
            group = [t for t in trials if t.net == net and t.scenario == scenario]
            if not group:
                continue
            freq = [f for t in group for f in t.step_frequency.values()]
            duty = [d for t in group for d in t.duty_factor.values()]
            lines.append(
                f"| {net} | {scenario} | {np.median([t.distance for t in group]):.3f} | "
                f"{np.median([t.support for t in group]):.2f} | "
                f"{sum(t.fallen for t in group)}/{len(group)} | "
                f"{_median([t.tripod_index for t in group])} | "
                f"{min(freq):.2f}-{max(freq):.2f} | {max(duty):.2f} |"
            )
    lines += [
        "",
        "Medians over the trial seeds.",
        "",
        "## Mechanism of the leg nets",
        "",
        "```",
        mechanism.rstrip(),
        "```",
        "",
        "## Time",
        "",
    ]
    lines += [f"- {name}: {value / 60:.1f} min" for name, value in seconds.items()]
    return "\n".join(lines) + "\n"
