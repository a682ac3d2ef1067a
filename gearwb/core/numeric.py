"""The one numeric type of the core's formulas: each takes plain floats or numpy
arrays alike (and returns the same kind), so the single-pair design and the
vectorized sweep share one set of formulas."""
from __future__ import annotations

from typing import Union

import numpy as np

FloatOrArray = Union[float, np.ndarray]
