"""VAAM compliance with dual-rate sensorimotor learning (Xiong et al. 2015, eqs. 3-13).

The virtual agonist-antagonist muscle (VAAM) turns a joint into a virtual spring-damper
with an active (neural) term; its angle is integrated here, not sensed. Setup S2 of the
paper: TC joints purely neural, CTr joints neural plus compliance (eq. 6), FTi joints
pure compliance (eq. 8) -- in stance only; swing keeps the plain neural outputs (eq. 4).
Per leg a forward model (eq. 10) predicts the foot force from the TC command and two
dual-rate learners (eqs. 12, 13) adapt the CTr and FTi stiffness from the prediction
error; stiffness is held during swing.

This module is pure math on arrays of six legs (R1 R2 R3 L1 L2 L3, AMOS order):
:func:`rk4_step`, :func:`vaam_derivatives`, :class:`ForwardModel`,
:class:`DualRateLearner`, and :class:`VaamLayer`, the adapter a world applies between
the net's motor outputs (AMOS order, see ``nets.interface.AMOS_MOTORS``) and its servos.

Mapping the virtual angles to this body's motor values (the paper maps them onto AMOS'
full servo ranges, eqs. 7, 9; this world maps motor values over working ranges): a
virtual angle theta moves the joint by ``slope * theta`` degrees from a rest angle, with
the paper's slopes read in degrees (CTr: 0.8 x 75 = 60 deg/rad, the O slope times the
CTr half range; FTi: 0.92 x 55 = 50.6 deg/rad), and the rest angle is the MNN's stance
command (CTr motor -1, FTi motor 0, the knee's middle). A positive CTr angle lifts the
femur, so a foot load (the positive F term of eq. 6) makes the leg yield, and the
stiffness sets how much. At touch-down (TC command starts falling) the virtual angle is
set from the current command, so the switch from swing to stance is smooth (the paper
carries the last swing outputs into the stance the same way).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

N_LEGS = 6
TC, CTR, FTI = slice(0, 6), slice(6, 12), slice(12, 18)
"""Motor index ranges of the three joint types in AMOS order."""


@dataclass(frozen=True, kw_only=True)
class VaamParams:
    """Constants of the muscle model and its learners (reference, amos_mnn.md)."""

    mass: float = 0.1
    radius: float = 0.1
    """r: the joint's radius (m), lever of the muscle forces."""
    knee_length: float = 0.075
    """L: lever of the foot force about the virtual joint (m)."""
    hip_length: float = 0.115
    damping: float = 1.0
    """D, fixed while walking (the paper's trial-and-error choice)."""
    initial_stiffness: float = 20.0
    """K at the start of a trial (FTi and CTr)."""
    dt: float = 0.01
    """RK4 step (s); a 0.02 s control period is two steps."""
    ctr_slope_deg: float = 0.8 * 75.0
    """Degrees of CTr joint per radian of the virtual angle (eq. 7 slope x half range)."""
    fti_slope_deg: float = 0.92 * 55.0
    """Degrees of FTi joint per radian (eq. 9 slope x AMOS FTi half range 110/2)."""
    ctr_rest: float = -1.0
    """CTr motor value at virtual angle 0: the MNN's stance command (femur down)."""
    fti_rest: float = 0.0
    """FTi motor value at virtual angle 0: the middle of the knee's working range."""
    fti_learning: tuple[float, float, float, float] = (0.59, 0.992, 0.378, 0.036)
    """FTi learners A_f, A_s, B_f, B_s (eq. 12, paper Fig. 7a)."""
    ctr_learning: tuple[float, float, float, float] = (0.59, 0.992, 0.882, 0.084)
    """CTr learners A_f, A_s, B_f, B_s (eq. 13, paper Fig. 7b)."""
    prediction_gain: float = 0.2
    """Forward model: Fp <- gain G + (1 - gain) Fp (eq. 10)."""
    force_filter: float = 0.5
    """Foot force sensor low-pass per control step: F <- F + filter (F_new - F), a time
    constant of about 0.03 s at 0.02 s steps (rigid contacts flicker between no load and
    twice the load from one physics step to the next; a real force sensor and its
    amplifier do not)."""
    min_stiffness: float = 1.0
    """Not in the paper: K never falls below this (a negative stiffness is an unstable
    joint)."""

    @property
    def inertia(self) -> float:
        """I = m r^2 / 2."""
        return 0.5 * self.mass * self.radius**2


Derivative = Callable[[np.ndarray, float], np.ndarray]


def rk4_step(derivative: Derivative, state: np.ndarray, dt: float) -> np.ndarray:
    """One classic fourth-order Runge-Kutta step of ``d state / dt = derivative(state, s)``.

    ``s`` in [0, 1] is the position within the step (0, 0.5, 1), so the caller can
    interpolate its inputs linearly at the half step, as the reference does."""
    k1 = derivative(state, 0.0)
    k2 = derivative(state + 0.5 * dt * k1, 0.5)
    k3 = derivative(state + 0.5 * dt * k2, 0.5)
    k4 = derivative(state + dt * k3, 1.0)
    return state + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def vaam_derivatives(
    state: np.ndarray,
    force: np.ndarray,
    neural: np.ndarray,
    k_fti: np.ndarray,
    k_ctr: np.ndarray,
    params: VaamParams,
) -> np.ndarray:
    """d/dt of ``state`` = [theta_FTi, omega_FTi, theta_CTr, omega_CTr] (4 x legs).

    FTi (eq. 8): ``I acc = F sin(theta) (L + r) - 2 r^2 (K theta + D omega)``;
    CTr (eq. 6): ``I acc = F ((L + r) cos(theta) + (hip + r) sin(theta_FTi)) + u r
    - 2 r^2 (K theta + D omega)``, u the CTr motor neuron output, F the foot force in
    [0, 1]."""
    p = params
    theta1, omega1, theta2, omega2 = state
    r2 = 2.0 * p.radius**2
    lever = p.knee_length + p.radius
    acc1 = (force * np.sin(theta1) * lever - r2 * (k_fti * theta1 + p.damping * omega1)) / (
        p.inertia
    )
    load2 = force * (lever * np.cos(theta2) + (p.hip_length + p.radius) * np.sin(theta1))
    acc2 = (load2 + neural * p.radius - r2 * (k_ctr * theta2 + p.damping * omega2)) / p.inertia
    return np.stack([omega1, acc1, omega2, acc2])


@dataclass(kw_only=True)
class ForwardModel:
    """Predicted foot force per leg (eq. 10): rises towards 1 while the TC command falls."""

    gain: float = 0.2
    prediction: np.ndarray = field(default_factory=lambda: np.zeros(N_LEGS))

    def update(self, stance: np.ndarray) -> np.ndarray:
        """Fp(t + dt) = gain G(t) + (1 - gain) Fp(t); returns the new prediction."""
        self.prediction *= 1.0 - self.gain
        self.prediction += self.gain * np.asarray(stance, dtype=float)
        return self.prediction


@dataclass(kw_only=True)
class DualRateLearner:
    """A fast and a slow linear learner in parallel (eqs. 12, 13): K = K0 + K_f + K_s.

    ``K_f <- A_f K_f + B_f e``, ``K_s <- A_s K_s + B_s e``; only legs in ``active``
    learn (stiffness is held during swing). K never falls below ``floor``.

    Deviation from the paper (K = K_f + K_s): the learners adapt the stiffness around its
    initial value K0. As written, K forgets K0 (A_s = 0.992: in about 2.5 s of stance)
    and settles at e (B_f/(1-A_f) + B_s/(1-A_s)) = 12.7 e (CTr), 5.4 e (FTi), so at most
    12.7 for e <= 1; on hexapod:amos the mean stance error is negative (the forward model
    predicts load from the moment the TC command turns, while the foot is still in the
    air), K fell to the floor within 3 s, the compliant CTr joints went limp and stance
    feet left the ground (mi 0.18: 0.094 instead of 0.125 m/s)."""

    a_fast: float
    a_slow: float
    b_fast: float
    b_slow: float
    initial: float = 20.0
    floor: float = 0.0
    n: int = N_LEGS
    fast: np.ndarray = field(init=False)
    slow: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        """Both learners at zero: K = K0."""
        self.fast = np.zeros(self.n)
        self.slow = np.zeros(self.n)

    @property
    def stiffness(self) -> np.ndarray:
        return np.maximum(self.initial + self.fast + self.slow, self.floor)

    def update(self, error: np.ndarray, active: np.ndarray | None = None) -> np.ndarray:
        """One learning step from the force prediction error; returns K."""
        error = np.asarray(error, dtype=float)
        fast = self.a_fast * self.fast + self.b_fast * error
        slow = self.a_slow * self.slow + self.b_slow * error
        if active is None:
            self.fast, self.slow = fast, slow
        else:
            self.fast = np.where(active, fast, self.fast)
            self.slow = np.where(active, slow, self.slow)
        return self.stiffness

    def fixed_point(self, error: float) -> float:
        """K for a constant error after infinitely many steps (floor ignored)."""
        gain = self.b_fast / (1.0 - self.a_fast) + self.b_slow / (1.0 - self.a_slow)
        return self.initial + error * gain


@dataclass(kw_only=True)
class VaamLayer:
    """The adapter between the MNN's motor outputs and the servos of ``hexapod:amos``.

    ``apply(motors, forces)`` once per control step: ``motors`` the net's 19 outputs in
    AMOS order, ``forces`` the six foot normal forces in N (``world.foot_forces``, legs
    R1..R3 L1..L3 = the TC order TR1..3 TL1..3). Returns the motor values to send.
    ``ctr_scale`` and ``fti_scale``: degrees per motor unit of the body's CTr and FTi
    working ranges (half spans), one per leg."""

    ctr_scale: np.ndarray
    fti_scale: np.ndarray
    control_period: float = 0.02
    params: VaamParams = field(default_factory=VaamParams)
    force_full_scale: float = 11.0
    """Newtons read as 1 (the world sets a leg's share of the weight, m g / 6)."""
    fti: DualRateLearner = field(init=False)
    ctr: DualRateLearner = field(init=False)
    forward: ForwardModel = field(init=False)
    state: np.ndarray = field(init=False)
    """[theta_FTi, omega_FTi, theta_CTr, omega_CTr] x legs."""
    stance: np.ndarray = field(init=False)
    force: np.ndarray = field(init=False)
    """The last scaled foot force, [0, 1] per leg."""
    error: np.ndarray = field(init=False)
    _previous_tc: np.ndarray | None = field(init=False, default=None)
    _previous_force: np.ndarray = field(init=False)
    _previous_neural: np.ndarray = field(init=False)
    _out: np.ndarray = field(init=False)
    _filtered: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        p = self.params
        floor = p.min_stiffness
        self.fti = DualRateLearner(
            **dict(zip(("a_fast", "a_slow", "b_fast", "b_slow"), p.fti_learning, strict=True)),
            initial=p.initial_stiffness,
            floor=floor,
        )
        self.ctr = DualRateLearner(
            **dict(zip(("a_fast", "a_slow", "b_fast", "b_slow"), p.ctr_learning, strict=True)),
            initial=p.initial_stiffness,
            floor=floor,
        )
        # motor units per radian of virtual angle
        self._ctr_gain = p.ctr_slope_deg / np.asarray(self.ctr_scale, dtype=float)
        self._fti_gain = p.fti_slope_deg / np.asarray(self.fti_scale, dtype=float)
        self.substeps = max(1, round(self.control_period / p.dt))
        self.reset()

    def reset(self) -> None:
        """Forget everything: initial stiffness, no prediction, all legs in swing."""
        self.fti.reset()
        self.ctr.reset()
        self.forward = ForwardModel(gain=self.params.prediction_gain)
        self.state = np.zeros((4, N_LEGS))
        self.stance = np.zeros(N_LEGS, dtype=bool)
        self.force = np.zeros(N_LEGS)
        self._filtered = np.zeros(N_LEGS)
        self.error = np.zeros(N_LEGS)
        self._previous_tc = None
        self._previous_force = np.zeros(N_LEGS)
        self._previous_neural = np.zeros(N_LEGS)
        self._out = np.zeros(19)

    @property
    def stiffness(self) -> np.ndarray:
        """The 12 stiffnesses in motor order: CTr R1..L3 then FTi R1..L3."""
        return np.concatenate([self.ctr.stiffness, self.fti.stiffness])

    @property
    def prediction(self) -> np.ndarray:
        return self.forward.prediction

    def apply(self, motors: np.ndarray, forces: np.ndarray) -> np.ndarray:
        """Motor values for the servos from the net's outputs and the foot forces (N)."""
        motors = np.asarray(motors, dtype=float)
        tc = motors[TC]
        if self._previous_tc is None:
            falling = np.zeros(N_LEGS, dtype=bool)
        else:
            falling = tc < self._previous_tc
        self._previous_tc = tc.copy()
        raw = np.asarray(forces, dtype=float) / self.force_full_scale
        self._filtered += self.params.force_filter * (raw - self._filtered)
        force = self.force = np.clip(self._filtered, 0.0, 1.0)
        # learning (eqs. 11-13) on the error of the prediction made for this step
        self.error = force - self.forward.prediction
        self.ctr.update(self.error, falling)
        self.fti.update(self.error, falling)
        self.forward.update(falling)
        out = self._out
        out[:] = motors
        neural = motors[CTR]
        touchdown = falling & ~self.stance
        if touchdown.any():  # the virtual joints start where the commands are
            self.state[0, touchdown] = (motors[FTI][touchdown] - self.params.fti_rest) / (
                self._fti_gain[touchdown]
            )
            self.state[2, touchdown] = (neural[touchdown] - self.params.ctr_rest) / (
                self._ctr_gain[touchdown]
            )
            self.state[1, touchdown] = self.state[3, touchdown] = 0.0
            self._previous_force[touchdown] = force[touchdown]
            self._previous_neural[touchdown] = neural[touchdown]
        self.stance = falling
        if falling.any():
            self._integrate(force, neural)
            theta1, theta2 = self.state[0], self.state[2]
            out[FTI] = np.where(falling, self.params.fti_rest + self._fti_gain * theta1, out[FTI])
            out[CTR] = np.where(falling, self.params.ctr_rest + self._ctr_gain * theta2, out[CTR])
        self._previous_force = force.copy()
        self._previous_neural = neural.copy()
        np.clip(out, -1.0, 1.0, out=out)
        return out

    def _integrate(self, force: np.ndarray, neural: np.ndarray) -> None:
        """RK4 over one control period, inputs linear between the last and this step."""
        k_fti, k_ctr = self.fti.stiffness, self.ctr.stiffness
        f0, u0 = self._previous_force, self._previous_neural
        n = self.substeps
        params = self.params
        state = self.state
        for k in range(n):

            def derivative(x: np.ndarray, s: float, k: int = k) -> np.ndarray:
                w = (k + s) / n
                f = (1.0 - w) * f0 + w * force
                u = (1.0 - w) * u0 + w * neural
                return vaam_derivatives(x, f, u, k_fti, k_ctr, params)

            state = rk4_step(derivative, state, params.dt)
        # only stance legs move; swing legs keep their (unused) state
        self.state = np.where(self.stance, state, self.state)
