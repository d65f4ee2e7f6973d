"""ens3 cot and the AMOS gait sweep: the MNN walks forward at every gait, COT table."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from analysis.amos_study import GAITS, sweep


def test_the_mnn_walks_on_hard_and_on_soft_ground():
    hard, soft = sweep(("hard", "soft"), (0.18,), steps=450, warmup=200)
    assert hard.speed > 0.05 and soft.speed > 0.05
    assert np.isfinite(hard.cot) and hard.cot > 0


def test_cot_command_writes_table_and_plot(tmp_path, capsys):
    from evo.cli import main

    code = main(
        [
            "cot",
            "--gaits",
            "0.1",
            "--grounds",
            "hard",
            "--steps",
            "300",
            "--warmup",
            "150",
            "--out",
            str(tmp_path),
        ]
    )
    assert code == 0
    rows = list(csv.DictReader(open(tmp_path / "cot.csv", encoding="utf-8")))
    assert rows[0]["ground"] == "hard" and float(rows[0]["speed"]) > 0
    assert (tmp_path / "cot.png").stat().st_size > 1000


@pytest.mark.slow
def test_mnn_walks_forward_at_all_nine_gaits_and_faster_at_higher_mi():
    runs = sweep(("hard",), GAITS, steps=700, warmup=200)
    speeds = [run.speed for run in runs]
    assert min(speeds) > 0.003, speeds  # mi 0.02 creeps at 0.007 m/s
    assert np.mean(speeds[-3:]) > 2 * np.mean(speeds[:3])


def test_cot_command_runs_with_the_vaam_layer(tmp_path):
    from evo.cli import main

    args = ["cot", "--vaam", "--gaits", "0.14", "--grounds", "hard", "--steps", "300"]
    assert main([*args, "--warmup", "150", "--out", str(tmp_path)]) == 0
    rows = list(csv.DictReader(open(tmp_path / "cot.csv", encoding="utf-8")))
    assert rows[0]["vaam"] == "True" and float(rows[0]["speed"]) > 0.02
    assert 5.0 < float(rows[0]["stiffness_ctr"]) < 30.0


def test_loose_ground_trial_on_reused_world_equals_fresh_world():
    """The gravel is rebuilt on every reset: bit-identical trials, and the MNN walks on it."""
    from nets import seed_net
    from sim.executor import run_trial
    from sim.world import make_world

    net = seed_net("amos-mnn", mi=0.18, world="hexapod:amos")
    fresh = make_world("hexapod:amos", ground="loose")
    reference = run_trial(net, fresh, "flat", 250, seed=3, warmup=100, record=True)
    run_trial(net, fresh, "flat", 40, seed=1)
    again = run_trial(net, fresh, "flat", 250, seed=3, warmup=100, record=True)
    fresh.close()
    other = make_world("hexapod:amos", ground="loose")
    new = run_trial(net, other, "flat", 250, seed=3, warmup=100, record=True)
    other.close()
    for result in (again, new):
        assert np.array_equal(result.trace.body_position, reference.trace.body_position)
        assert result.fitness_terms == reference.fitness_terms
    assert not reference.fallen and reference.mean_speed > 0.02
    # the feet stand on grains that move: the bed is loose
    assert reference.trace.body_position[100:, 2].min() > 0.03


def test_loose_ground_only_over_the_flat_scenario():
    from nets import seed_net
    from nets.errors import InputError
    from sim.executor import run_trial
    from sim.world import make_world

    world = make_world("hexapod:amos", ground="loose")
    with pytest.raises(InputError, match="flat scenario only"):
        run_trial(seed_net("amos-mnn", mi=0.1, world="hexapod:amos"), world, "gap", 30, seed=0)
    world.close()
