"""Transfer functions o = f(a), vectorised over numpy arrays.

``step`` is the Heaviside threshold (1 for a > 0, else 0); ``clip`` is piecewise linear
saturating at -1 and 1; ``relu`` is the linear threshold max(0, a).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

TransferFunction = Callable[[np.ndarray, np.ndarray], np.ndarray]


def _tanh(a: np.ndarray, out: np.ndarray) -> np.ndarray:
    return np.tanh(a, out=out)


def _linear(a: np.ndarray, out: np.ndarray) -> np.ndarray:
    out[...] = a
    return out


def _step(a: np.ndarray, out: np.ndarray) -> np.ndarray:
    return np.greater(a, 0.0, out=out, casting="unsafe")


def _clip(a: np.ndarray, out: np.ndarray) -> np.ndarray:
    return np.clip(a, -1.0, 1.0, out=out)


def _relu(a: np.ndarray, out: np.ndarray) -> np.ndarray:
    return np.maximum(a, 0.0, out=out)


def _sigmoid(a: np.ndarray, out: np.ndarray) -> np.ndarray:
    np.negative(a, out=out)
    np.exp(out, out=out)
    out += 1.0
    return np.reciprocal(out, out=out)


TRANSFER_FUNCTIONS: dict[str, TransferFunction] = {
    "tanh": _tanh,
    "linear": _linear,
    "step": _step,
    "clip": _clip,
    "relu": _relu,
    "sigmoid": _sigmoid,
}
"""Every transfer function a neuron may name, by its YAML name."""


def apply_transfer(name: str, a: np.ndarray) -> np.ndarray:
    """Apply transfer function ``name`` to ``a`` and return a new array."""
    out = np.empty_like(a, dtype=float)
    return TRANSFER_FUNCTIONS[name](np.asarray(a, dtype=float), out)
