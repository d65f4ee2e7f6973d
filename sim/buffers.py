"""Views into flat float64 buffers: several arrays in one, so a compiled call takes one
argument for them. After the physics each argument of a numba call costs about 1 us: 33
array and 2 float arguments per hexapod update cut to 22 arrays saved about 17 us."""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True, inline="always")
def rows(buffer: np.ndarray, start: int, n_rows: int, n_cols: int) -> np.ndarray:
    """``buffer[start : start + n_rows * n_cols]`` as an (n_rows, n_cols) view. Built from
    strides: numba's ``reshape`` calls a C helper on every call."""
    size = buffer.itemsize
    part = buffer[start : start + n_rows * n_cols]
    return np.lib.stride_tricks.as_strided(part, (n_rows, n_cols), (n_cols * size, size))
