"""Hand-written open-loop motor patterns, for physical sanity checks and benchmarks.

Motor values follow the thesis conventions: TC -1 = forward, CTr -1 = down (stance
pushes the body up), FTi 0 = mid range. ``phase`` runs from 0 to 1 over one step cycle.
"""

from __future__ import annotations

import numpy as np

STANCE_CTR = -0.6
"""CTr motor value during stance: the foot pressed down, the body lifted."""
SWING_CTR = 0.8
"""CTr motor value during swing: the foot clear of the ground (a high lift, for the rail)."""
HEXAPOD_SWING_CTR = 0.0
"""A lift (to the mid posture) the thesis servos (1.2 rad/s) complete within the swing of
a 2 s tripod cycle; at ``SWING_CTR`` the fore and hind feet of the walking hexapod are not
clear before they are lowered again (docs/thesis_method.md, section 5)."""


def leg_step(
    phase: float,
    *,
    reverse: bool = False,
    stance_ctr: float = STANCE_CTR,
    swing_ctr: float = SWING_CTR,
) -> np.ndarray:
    """(TC, CTr, FTi) of a four-phase step: stance, lift, swing, lower.

    Stance (first half) sweeps TC from front (-1) to back (+1) with the foot down, which
    pushes the body forward; ``reverse`` sweeps the other way and walks backward. CTr is
    ``stance_ctr`` in stance and ``swing_ctr`` in the air.
    """
    phase = phase % 1.0
    if phase < 0.5:  # stance: foot down, sweeping backward
        tc, ctr = -1.0 + 4.0 * phase, stance_ctr
    elif phase < 0.6:  # lift at the back
        tc, ctr = 1.0, swing_ctr
    elif phase < 0.9:  # swing forward in the air
        tc, ctr = 1.0 - 2.0 * (phase - 0.6) / 0.3, swing_ctr
    else:  # lower at the front
        tc, ctr = -1.0, stance_ctr
    if reverse:
        tc = -tc
    return np.array([tc, ctr, 0.0])


def hold(n_legs: int = 1, ctr: float = 0.0) -> np.ndarray:
    """Every joint in its mid range except CTr at ``ctr``: a leg standing still."""
    motors = np.zeros(3 * n_legs)
    motors[1::3] = ctr
    return motors


TRIPOD_A = ("R1", "R3", "L2")
"""The tripod that steps together with phase 0; the other three are half a cycle later."""


def tripod(
    phase: float,
    legs: tuple[str, ...],
    *,
    reverse: bool = False,
    swing_ctr: float = SWING_CTR,
) -> np.ndarray:
    """Motor vector (legs in order, 3 motors each) of an alternating tripod gait."""
    return np.concatenate(
        [
            leg_step(
                phase + (0.0 if leg in TRIPOD_A else 0.5), reverse=reverse, swing_ctr=swing_ctr
            )
            for leg in legs
        ]
    )
