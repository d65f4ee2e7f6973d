"""Gait analysis on synthetic contact patterns whose answers are known."""

from __future__ import annotations

import numpy as np
import pytest

from analysis.gait import analyse_gait, phase_difference, plot_footfall

LEGS = ("R1", "R2", "R3", "L1", "L2", "L3")


def pattern(
    offsets: dict[str, float], period: int = 40, duty: float = 0.5, steps: int = 400
) -> np.ndarray:
    """Contacts of legs stepping with one period, each shifted by a phase offset."""
    t = np.arange(steps)
    columns = [((t / period - offsets[leg]) % 1.0) < duty for leg in LEGS]
    return np.column_stack(columns)


TRIPOD = {"L1": 0.0, "R2": 0.0, "L3": 0.0, "R1": 0.5, "L2": 0.5, "R3": 0.5}
# wave: back to front on each side, each anterior leg 1/6 cycle after the one behind it
WAVE = {"R3": 0.0, "R2": 1 / 6, "R1": 2 / 6, "L3": 0.5, "L2": 0.5 + 1 / 6, "L1": 0.5 + 2 / 6}


def test_phase_difference_recovers_the_offset():
    contacts = pattern({**TRIPOD, "R1": 0.25})
    assert phase_difference(contacts[:, 0], contacts[:, 3]) == pytest.approx(0.25, abs=0.03)


def test_tripod_pattern_scores_high_tripod_and_low_wave_index():
    report = analyse_gait(pattern(TRIPOD), LEGS, dt=0.1)
    assert report.tripod_index > 0.9 and report.wave_index < 0.5


def test_wave_pattern_scores_high_wave_and_low_tripod_index():
    report = analyse_gait(pattern(WAVE, duty=5 / 6), LEGS, dt=0.1)
    assert report.wave_index > 0.9 and report.tripod_index < 0.5


def test_step_frequency_and_duty_factor():
    report = analyse_gait(pattern(TRIPOD, period=40, duty=0.7), LEGS, dt=0.1)
    for leg in LEGS:
        assert report.step_frequency[leg] == pytest.approx(1 / 4.0, rel=0.02)  # 40 steps x 0.1 s
        assert report.duty_factor[leg] == pytest.approx(0.7, abs=0.02)


def test_a_leg_that_never_lifts_has_no_steps():
    contacts = pattern(TRIPOD)
    contacts[:, 0] = True
    report = analyse_gait(contacts, LEGS, dt=0.1)
    assert report.step_frequency["R1"] == 0.0 and report.duty_factor["R1"] == 1.0
    assert "R1-R2" not in report.phase


def test_footfall_diagram_is_written(tmp_path):
    path = plot_footfall(pattern(TRIPOD), LEGS, 0.1, tmp_path / "gait.png")
    from matplotlib.image import imread

    image = imread(path)
    assert image.shape[1] == 800 and image.shape[0] > 200
    assert image[..., :3].min() < 0.1  # there are black stance bars


def test_flicker_of_a_standing_foot_is_not_stepping():
    standing = np.ones((2000, 6), dtype=bool)  # contacts at the physics rate, 100 Hz
    standing[5::20] = False  # one-sample dropouts ...
    standing[12:15] = False  # ... and a three-sample one (0.03 s, under the 0.04 s phase)
    report = analyse_gait(standing, LEGS, dt=0.01)
    assert all(f == 0.0 for f in report.step_frequency.values())
    assert all(d == 1.0 for d in report.duty_factor.values())


def test_alternation_is_one_for_the_tripod_and_zero_for_legs_in_step():
    """Period 40 samples at 0.025 s: one step per second."""
    tripod = analyse_gait(pattern(TRIPOD), LEGS, dt=0.025).alternation
    in_step = analyse_gait(
        pattern(dict.fromkeys(LEGS, 0.0)), LEGS, dt=0.025
    ).alternation  # 1 step/s
    standing = analyse_gait(np.ones((400, 6), dtype=bool), LEGS, dt=0.1).alternation
    assert tripod == pytest.approx(1.0, abs=0.02)
    assert in_step == pytest.approx(0.0, abs=0.02) and standing == 0.0


def test_alternation_pays_nothing_for_resting_on_one_tripod_with_the_other_lifted():
    """Opposite contact without stepping is not alternation (evolution found this)."""
    still = np.column_stack([np.full(400, leg in ("L1", "R2", "L3")) for leg in LEGS])
    slow = analyse_gait(pattern(TRIPOD, period=400, steps=1600), LEGS, dt=0.01)  # 0.25 /s
    assert analyse_gait(still, LEGS, dt=0.1).alternation == 0.0
    assert slow.alternation == pytest.approx((0.25 / 0.4) ** 2, abs=0.05)
    # one tripod stands 95 % of the time, the other touches down for 5 % of each second
    mostly = pattern({leg: 0.0 for leg in LEGS}, period=40, duty=0.95)
    for k, leg in enumerate(LEGS):
        if leg not in ("L1", "R2", "L3"):
            mostly[:, k] = ~mostly[:, k]
    assert analyse_gait(mostly, LEGS, dt=0.025).alternation < 0.05


def test_alternation_grades_what_the_tripod_index_cannot():
    """Neighbours a quarter cycle apart alternate half the time; long stance lowers it."""
    quarter = {leg: (0.25 * k) % 1.0 for k, leg in enumerate(("R1", "R2", "R3"))}
    quarter |= {"L1": 0.5, "L2": 0.75, "L3": 0.0}
    half = analyse_gait(pattern(quarter), LEGS, dt=0.025).alternation
    long_stance = analyse_gait(pattern(TRIPOD, duty=0.8), LEGS, dt=0.025).alternation
    assert 0.4 < half < 0.8
    # exactly one down 2 x 0.2 of a cycle, each leg weighted about 4 x 0.8 x 0.2
    assert 0.1 < long_stance < 0.4 * 0.64**2 + 0.02


def test_alternation_beyond_chance_tells_coordination_from_legs_stepping_on_their_own():
    """Tripod 1, neighbours in step -1, and legs at unrelated rates about 0, where plain
    alternation gives them about 0.5 (the hexapod of docs/thesis_method.md section 5)."""
    tripod = analyse_gait(pattern(TRIPOD), LEGS, dt=0.025)
    in_step = analyse_gait(pattern(dict.fromkeys(LEGS, 0.0)), LEGS, dt=0.025)
    # six legs with periods of 31-47 samples (0.85-1.3 steps/s), duty 0.5, 60 s
    t = np.arange(2400)
    periods = dict(zip(LEGS, (31, 37, 41, 43, 47, 34), strict=True))
    own = np.column_stack([(t / periods[leg]) % 1.0 < 0.5 for leg in LEGS])
    unrelated = analyse_gait(own, LEGS, dt=0.025)
    assert tripod.alternation_beyond_chance == pytest.approx(1.0, abs=0.03)
    assert in_step.alternation_beyond_chance == pytest.approx(-1.0, abs=0.03)
    assert unrelated.alternation == pytest.approx(0.5, abs=0.06)
    assert abs(unrelated.alternation_beyond_chance) < 0.1
    assert analyse_gait(np.ones((400, 6), dtype=bool), LEGS, dt=0.1).alternation_beyond_chance == 0


def test_frequency_spread_is_zero_at_one_rate_and_grows_with_the_legs_own_rates():
    """A tripod (one rate) scores 0, legs at rates of their own score their coefficient of
    variation, a standing body 1, and a single leg has none."""
    t = np.arange(2400)
    periods = dict(zip(LEGS, (31, 37, 41, 43, 47, 34), strict=True))
    own = np.column_stack([(t / periods[leg]) % 1.0 < 0.5 for leg in LEGS])
    rates = 1.0 / (0.025 * np.array(list(periods.values())))
    assert analyse_gait(pattern(TRIPOD), LEGS, dt=0.025).frequency_spread == pytest.approx(
        0, abs=0.01
    )
    assert analyse_gait(own, LEGS, dt=0.025).frequency_spread == pytest.approx(
        rates.std() / rates.mean(), abs=0.02
    )
    assert analyse_gait(np.ones((400, 6), dtype=bool), LEGS, dt=0.1).frequency_spread == 1.0
    assert analyse_gait(own[:, :1], LEGS[:1], dt=0.025).frequency_spread is None
