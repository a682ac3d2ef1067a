"""The involute function and its inverse, for scalars and numpy arrays (radians)."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

ATOL_RAD = 1e-15


def inv(angle_rad: ArrayLike) -> np.ndarray:
    """inv(a) = tan(a) - a."""
    a = np.asarray(angle_rad, dtype=float)
    return np.tan(a) - a


def arc_inv(value: ArrayLike) -> np.ndarray:
    """The angle whose involute is ``value`` (value >= 0), by Newton's method.

    Starts from the series inverse a ~ (3y)^(1/3) - 2y/5, which converges in a few
    steps for every involute angle below 80 degrees.
    """
    y = np.asarray(value, dtype=float)
    a = np.cbrt(3.0 * y) - 0.4 * y
    a = np.clip(a, 0.0, 1.4)
    for _ in range(40):
        t = np.tan(a)
        step = np.divide(t - a - y, t * t, out=np.zeros_like(a), where=t != 0)
        a = np.clip(a - step, 0.0, 1.55)
        if np.all(np.abs(step) < ATOL_RAD):
            break
    return a


def pressure_angle_at(radius: ArrayLike, base_radius: ArrayLike) -> np.ndarray:
    """Profile angle of an involute at ``radius`` (>= base radius)."""
    ratio = np.asarray(base_radius, dtype=float) / np.asarray(radius, dtype=float)
    return np.arccos(np.clip(ratio, -1.0, 1.0))
