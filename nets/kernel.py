"""The net update compiled with numba: one call does a whole step on the packed buffers.

A step of a small net costs far less than one numpy call's overhead, so the update runs
as plain loops in one compiled function (cached on disk, compiled at import). Sums run
bias first, then synapses in the net's order, with no fused multiply-add or reordering:
results do not depend on the CPU's vector units, and equal those of the readable
definition, :class:`nets.reference.ReferenceNet`, to the bit.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from nets.layout import (
    ACTIVATION,
    BIAS,
    GROUP,
    GROUP_START,
    GROUP_TARGETS,
    HISTORY,
    INPUTS,
    LENGTH,
    N_GROUPS,
    N_INPUTS,
    N_NEURONS,
    N_OUTPUTS,
    N_OVERRIDES,
    NO_TRANSFER,
    NOW,
    OUTPUTS,
    OVERRIDE_AT,
    OVERRIDE_VALUE,
    SOURCES,
    STEPS,
    TRANSFER,
    TRANSFER_CODES,
    WEIGHTS,
)

assert GROUP == 4, "the kernel sums four targets side by side"
TANH, LINEAR, STEP, CLIP, RELU, SIGMOID = (
    TRANSFER_CODES[name] for name in ("tanh", "linear", "step", "clip", "relu", "sigmoid")
)

_VECTOR = numba.float64[::1]
SIGNATURE = numba.int64(numba.float64[:], _VECTOR, numba.int64[::1], _VECTOR)
"""The one compiled form. Sensor values: any float64 vector, strided or not; the runtime
converts anything else first (more signatures would slow down every call's dispatch)."""

_u = np.uint64
"""Indexing with unsigned ints skips numba's negative-index check (offsets are >= 0)."""


@numba.njit(cache=True, inline="always", error_model="numpy")
def _transfer(code: int, a: float) -> float:
    """o = f(a) for one neuron, with the numpy functions' NaN and signed-zero behaviour."""
    if code == TANH:
        return math.tanh(a)
    if code == LINEAR:
        return a
    if code == STEP:
        return 1.0 if a > 0.0 else 0.0
    if code == CLIP:
        return 1.0 if a > 1.0 else (-1.0 if a < -1.0 else a)
    if code == RELU:
        return a if a > 0.0 or a != a else 0.0
    return 1.0 / (1.0 + math.exp(-a))  # SIGMOID


@numba.njit(cache=True, inline="always", error_model="numpy")
def _activations(floats: np.ndarray, ints: np.ndarray, current: int) -> None:
    """a = bias + sum of weight * delayed output, for GROUP (4) targets side by side."""
    starts, targets = ints[GROUP_START], ints[GROUP_TARGETS]
    sources, weights = ints[SOURCES], ints[WEIGHTS]
    bias, activation = ints[BIAS], ints[ACTIVATION]
    for g in range(ints[N_GROUPS]):
        lane = targets + 4 * g
        t0, t1, t2, t3 = ints[_u(lane)], ints[_u(lane + 1)], ints[_u(lane + 2)], ints[_u(lane + 3)]
        a0, a1 = floats[_u(bias + t0)], floats[_u(bias + t1)]
        a2, a3 = floats[_u(bias + t2)], floats[_u(bias + t3)]
        for e in range(ints[_u(starts + g)], ints[_u(starts + g + 1)], 4):
            w, s = weights + e, sources + e
            a0 += floats[_u(w)] * floats[_u(current + ints[_u(s)])]
            a1 += floats[_u(w + 1)] * floats[_u(current + ints[_u(s + 1)])]
            a2 += floats[_u(w + 2)] * floats[_u(current + ints[_u(s + 2)])]
            a3 += floats[_u(w + 3)] * floats[_u(current + ints[_u(s + 3)])]
        floats[_u(activation + t0)] = a0
        floats[_u(activation + t1)] = a1
        floats[_u(activation + t2)] = a2
        floats[_u(activation + t3)] = a3


@numba.njit(cache=True, inline="always")
def _override(floats: np.ndarray, ints: np.ndarray, row: int) -> None:
    """Write the clamp and lesion values into the history row starting at ``row``."""
    at, value = ints[OVERRIDE_AT], ints[OVERRIDE_VALUE]
    for k in range(ints[N_OVERRIDES]):
        floats[_u(row + ints[_u(at + k)])] = floats[_u(value + k)]


@numba.njit([SIGNATURE], cache=True, nogil=True, error_model="numpy")
def step_net(inputs: np.ndarray, floats: np.ndarray, ints: np.ndarray, out: np.ndarray) -> int:
    """One synchronous update (see :mod:`nets.runtime`); motor outputs go to ``out``.

    Returns 0, or -1 (nothing changed) if ``inputs`` has neither one value per input
    neuron nor a single value for all of them."""
    n_inputs = ints[N_INPUTS]
    if inputs.size != n_inputs and inputs.size != 1:
        return -1
    width = ints[N_NEURONS] + 1
    length = ints[LENGTH]
    now = ints[NOW]
    current = ints[HISTORY] + now * width

    at = ints[INPUTS]
    for k in range(n_inputs):
        value = inputs[_u(k if inputs.size == n_inputs else 0)]
        floats[_u(current + ints[_u(at + k)])] = value
    _override(floats, ints, current)
    mirror = current + length * width
    for i in range(width):
        floats[_u(mirror + i)] = floats[_u(current + i)]

    _activations(floats, ints, current)

    following = now + 1 if now + 1 < length else 0
    new = ints[HISTORY] + following * width
    transfer, activation = ints[TRANSFER], ints[ACTIVATION]
    for i in range(width - 1):
        code = ints[_u(transfer + i)]
        if code != NO_TRANSFER:
            floats[_u(new + i)] = _transfer(code, floats[_u(activation + i)])
    _override(floats, ints, new)

    at = ints[OUTPUTS]
    for k in range(ints[N_OUTPUTS]):
        out[_u(k)] = floats[_u(new + ints[_u(at + k)])]
    ints[NOW] = following
    ints[STEPS] += 1
    return 0
