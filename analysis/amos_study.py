"""The study behind ``ens3 cot``: the AMOS MNN's nine gaits on hexapod:amos, per ground:
speed, stepping, gait indices and cost of transport (Xiong et al. 2015 eq. 14, Fig. 14).

Per trial: P_avg = mean over the counted net steps of sum_j |torque_j x velocity_j| (the
executor's ``energy`` over the counted time; joint states sampled once per net step),
v_avg = the executor's ``mean_speed`` (forward, x), COT = P_avg / (m g v_avg) with m the
simulated mass. COT is reported only for a robot that went forward (v_avg > 1 mm/s).
Stepping is the trial's own gait (:attr:`~sim.executor.TrialResult.gait`): the one stance
detector (:mod:`sim.stance`) on the foot readings of every physics step, as in
``ens3 replay``."""

from __future__ import annotations

import csv
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

GAITS = (0.02, 0.04, 0.06, 0.08, 0.10, 0.12, 0.14, 0.16, 0.18)
"""The nine gaits (MNN modulatory input mi) of the paper."""


@dataclass(frozen=True, kw_only=True)
class GaitRun:
    """One trial of the MNN at one gait on one ground."""

    ground: str
    mi: float
    repeat: int
    speed: float
    """m/s forward."""
    lateral: float
    """Sideways drift at the end (m)."""
    power: float
    """Mean mechanical power, W."""
    cot: float
    """NaN when the robot did not go forward."""
    step_frequency: float
    """Mean over legs, steps per second."""
    duty_factor: float
    tripod_index: float
    wave_index: float
    fallen: bool
    vaam: bool = False
    """With the VAAM compliance layer (``hexapod:amos+vaam``)."""
    stiffness_ctr: float = float("nan")
    """VAAM only: mean learnt CTr stiffness over the counted stance steps of all legs."""
    stiffness_fti: float = float("nan")
    """VAAM only: the same for the FTi joints."""


def run_gait(world, mi: float, repeat: int, *, steps: int, warmup: int, ground: str) -> GaitRun:
    """One MNN trial at gait ``mi`` in ``world`` (seed = repeat)."""
    from nets import seed_net
    from sim.executor import run_trial

    net = seed_net("amos-mnn", mi=mi, world="hexapod:amos")
    result = run_trial(net, world, "flat", steps, seed=repeat, warmup=warmup, record=True)
    trace = result.trace
    counted = max(1, result.steps_run - warmup)
    power = result.energy / (counted * result.net_dt)
    weight = world.morph.total_mass * world.options.gravity
    speed = result.mean_speed
    cot = power / (weight * speed) if speed > 1e-3 else float("nan")
    gait = result.gait

    def index(value):
        return float("nan") if value is None else float(value)

    stiffness = [float("nan"), float("nan")]
    if trace.stiffness is not None:
        stance_steps = trace.vaam_stance[warmup:]
        k = trace.stiffness[warmup:]
        if stance_steps.any():
            stiffness = [float(k[:, :6][stance_steps].mean()), float(k[:, 6:][stance_steps].mean())]

    return GaitRun(
        ground=ground,
        mi=mi,
        repeat=repeat,
        speed=speed,
        lateral=float(trace.body_position[-1, 1] - trace.body_position[warmup, 1]),
        power=power,
        cot=cot,
        step_frequency=float(np.mean(list(gait.step_frequency.values()))),
        duty_factor=float(np.mean(list(gait.duty_factor.values()))),
        tripod_index=index(gait.tripod_index),
        wave_index=index(gait.wave_index),
        fallen=result.fallen or result.failed,
        vaam=world.vaam is not None,
        stiffness_ctr=stiffness[0],
        stiffness_fti=stiffness[1],
    )


def sweep(
    grounds: tuple[str, ...],
    gaits: tuple[float, ...] = GAITS,
    repeats: int = 1,
    *,
    steps: int = 700,
    warmup: int = 200,
    vaam: bool = False,
) -> list[GaitRun]:
    """Every gait on every ground, ``repeats`` trials each (seeds 0 .. repeats - 1)."""
    from sim.world import make_world

    runs = []
    for ground in grounds:
        world = make_world("hexapod:amos", ground=ground, vaam=vaam)
        for mi in gaits:
            for repeat in range(repeats):
                runs.append(run_gait(world, mi, repeat, steps=steps, warmup=warmup, ground=ground))
        world.close()
    return runs


def write_table(runs: list[GaitRun], path: Path) -> None:
    with open(path, "w", newline="", encoding="utf-8") as handle:
        fields = list(asdict(runs[0]))
        writer = csv.DictWriter(handle, fieldnames=fields)
        writer.writeheader()
        for run in runs:
            writer.writerow(
                {k: (f"{v:.5g}" if isinstance(v, float) else v) for k, v in asdict(run).items()}
            )


def summary(runs: list[GaitRun]) -> list[dict]:
    """Mean over repeats per (ground, vaam, mi)."""
    keys = sorted({(r.ground, r.vaam, r.mi) for r in runs})
    rows = []
    for ground, vaam, mi in keys:
        group = [r for r in runs if r.ground == ground and r.vaam == vaam and r.mi == mi]
        row = {"ground": ground, "vaam": vaam, "mi": mi, "n": len(group)}
        for name in (
            "speed",
            "power",
            "cot",
            "step_frequency",
            "duty_factor",
            "tripod_index",
            "wave_index",
            "lateral",
            "stiffness_ctr",
            "stiffness_fti",
        ):
            values = np.array([getattr(r, name) for r in group], dtype=float)
            row[name] = float(np.nanmean(values)) if np.isfinite(values).any() else float("nan")
        rows.append(row)
    return rows


def plot(rows: list[dict], path: Path) -> None:
    """COT and speed against the gait, one line per ground (like the paper's Fig. 14)."""
    from analysis._figure import new_figure, save_figure

    fig = new_figure(12, 3.6)
    axes = fig.subplots(1, 3)
    for ground, vaam in sorted({(r["ground"], r["vaam"]) for r in rows}):
        group = [r for r in rows if r["ground"] == ground and r["vaam"] == vaam]
        mi = [r["mi"] for r in group]
        label = ground + (" + VAAM" if vaam else "")
        axes[0].plot(mi, [r["cot"] for r in group], "o-", label=label)
        axes[1].plot(mi, [r["speed"] for r in group], "o-", label=label)
        axes[2].plot(mi, [r["step_frequency"] for r in group], "o-", label=label)
    for ax, label in zip(
        axes, ("cost of transport", "speed [m/s]", "step frequency [1/s]"), strict=True
    ):
        ax.set_xlabel("MNN gait mi")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend()
    fig.suptitle("AMOS MNN on hexapod:amos")
    save_figure(fig, path)
