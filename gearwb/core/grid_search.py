"""Searches on a vectorized function of one parameter by refining a grid: one
numpy call a round, so a search costs a few calls where bisection costs dozens."""
from __future__ import annotations

import math
from typing import Callable

import numpy as np

_GRID = 129         # points a refining round: the bracket shrinks 64-fold
_ROUNDS = 6         # a crossing to 64^-6 = 1.5e-11 of the interval searched
_MIN_ROUNDS = 4     # a minimum: its value is flat there, 64^-8 of it is below 1e-14


def first_crossing(f: Callable[[np.ndarray], np.ndarray], lo: float, hi: float, rounds: int = _ROUNDS) -> float:
    """Where the increasing ``f`` crosses zero on [lo, hi], to 64^-rounds of the interval
    (a nearer end where it does not), by refining a grid: one vectorized call a round."""
    for _ in range(rounds):
        grid = np.linspace(lo, hi, _GRID)
        above = np.nonzero(f(grid) >= 0)[0]
        if len(above) == 0:
            return hi
        j = int(above[0])
        if j == 0:
            return lo
        lo, hi = grid[j - 1], grid[j]
    return (lo + hi) / 2


def least_value(f: Callable[[np.ndarray], np.ndarray], lo: float, hi: float) -> float:
    """The least value of ``f`` on [lo, hi] (one minimum near the grid's best), by refining a grid."""
    best = math.inf
    for _ in range(_MIN_ROUNDS):
        grid = np.linspace(lo, hi, _GRID)
        values = f(grid)
        j = int(np.argmin(values))
        best = min(best, float(values[j]))
        lo, hi = grid[max(j - 1, 0)], grid[min(j + 1, _GRID - 1)]
    return best
