"""ens3 cot and the AMOS gait sweep: the MNN walks forward at every gait, COT table."""

from __future__ import annotations

import csv

import numpy as np
import pytest

from sim.amos_study import GAITS, stance, sweep


def test_stance_fills_short_contact_gaps_only():
    contacts = np.array([[1, 0, 1, 0, 0, 0, 1]], dtype=bool).T
    assert stance(contacts, gap=2)[:, 0].tolist() == [1, 1, 1, 0, 0, 0, 1]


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
