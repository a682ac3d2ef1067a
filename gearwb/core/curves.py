"""Plane curves that a FreeCAD sketch holds exactly: B-splines and circular arcs,
as plain numpy data, with the rigid motions a gear outline needs.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable, Union

import numpy as np

Array = np.ndarray


def rotation(angle_rad: float) -> Array:
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return np.array([[c, -s], [s, c]])


MIRROR_X = np.array([[1.0, 0.0], [0.0, -1.0]])  # reflection in the X axis


@dataclass(frozen=True)
class BSpline:
    """A non-rational B-spline: poles (n x 2, mm), distinct knots and their
    multiplicities, as ``Part.BSplineCurve.buildFromPolesMultsKnots`` takes them."""
    degree: int
    poles: Array
    knots: Array
    mults: tuple[int, ...]

    def transformed(self, matrix: Array) -> "BSpline":
        return BSpline(self.degree, self.poles @ matrix.T, self.knots, self.mults)

    def reversed(self) -> "BSpline":
        k = self.knots
        return BSpline(self.degree, self.poles[::-1].copy(), (k[0] + k[-1] - k)[::-1].copy(),
                       tuple(reversed(self.mults)))

    @property
    def start(self) -> Array:
        return self.poles[0]

    @property
    def end(self) -> Array:
        return self.poles[-1]

    def evaluate(self, t: Array) -> Array:
        """Points at parameters t (a piecewise-Bezier spline: every interior knot
        has multiplicity = degree, so each span is one Bezier segment)."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        span = np.clip(np.searchsorted(self.knots, t, side="right") - 1, 0, len(self.knots) - 2)
        t0, t1 = self.knots[span], self.knots[span + 1]
        s = (t - t0) / (t1 - t0)
        p = self.degree
        seg = self.poles[span[:, None] * p + np.arange(p + 1)]  # (len(t), p+1, 2)
        binom = np.array([math.comb(p, i) for i in range(p + 1)])
        basis = binom * s[:, None] ** np.arange(p + 1) * (1 - s[:, None]) ** (p - np.arange(p + 1))
        return np.einsum("ki,kid->kd", basis, seg)


@dataclass(frozen=True)
class Arc:
    """Counter-clockwise arc from start_angle to end_angle (radians) about centre."""
    centre: Array
    radius: float
    start_angle: float
    end_angle: float

    def transformed(self, matrix: Array) -> "Arc":
        """Rotations only (mirrored arcs are built directly where needed)."""
        turn = math.atan2(matrix[1, 0], matrix[0, 0])
        return Arc(matrix @ self.centre, self.radius, self.start_angle + turn, self.end_angle + turn)

    def point(self, angle_rad: float) -> Array:
        return self.centre + self.radius * np.array([math.cos(angle_rad), math.sin(angle_rad)])

    @property
    def start(self) -> Array:
        return self.point(self.start_angle)

    @property
    def end(self) -> Array:
        return self.point(self.end_angle)


Segment = Union[BSpline, Arc]

# value, first and second derivative of a plane curve, each (n x 2) for n parameters
CurveJet = Callable[[Array], tuple[Array, Array, Array]]


@dataclass(frozen=True)
class Fit:
    spline: BSpline
    max_deviation_mm: float   # the sampled bound on the distance to the curve (see distance_bound)
    segments: int


def fit_quintic_hermite(jet: CurveJet, t0: float, t1: float, tolerance_mm: float,
                        samples_per_segment: int = 24, max_segments: int = 4096) -> Fit:
    """Approximate an analytic curve by quintic Hermite segments, as one B-spline.

    Each segment matches the curve's point, first and second derivative at both
    ends (so the spline is C2 and the error falls as h^6 with segment length h).
    A segment whose distance bound (``distance_bound``, sampled at
    ``samples_per_segment`` parameters) exceeds ``tolerance_mm`` is halved, so
    segments are short only where the curve needs them.
    """
    done: list[tuple[float, float, float]] = []
    todo = [(t0, t1)]
    while todo:
        a, b = todo.pop()
        bound = distance_bound(jet, a, b, samples_per_segment)
        if bound <= tolerance_mm or len(done) + len(todo) + 1 >= max_segments:
            done.append((a, b, bound))
        else:
            todo += [((a + b) / 2, b), (a, (a + b) / 2)]
    done.sort()
    knots = np.array([a for a, _, _ in done] + [t1])
    return Fit(_hermite_spline(jet, knots), max(bound for _, _, bound in done), len(done))


def distance_bound(jet: CurveJet, a: float, b: float, samples: int) -> float:
    """Largest distance from the Hermite segment over [a, b] to the curve, sampled.

    At each sample the segment point S(t) misses the curve point C(t) by
    e = S - C; split along the curve's unit tangent T and normal N, the distance
    from S to the curve is |e.N| + kappa (e.T)^2 / 2 + O(kappa^2 |e|^3), kappa
    the curvature: the bound used. |e|, always a bound itself, caps it where the
    curvature is large (the involute at its base circle), and the remainder is
    below 1e-15 mm for the micrometre deviations where the cap does not apply.
    """
    s = (np.arange(samples) + 0.5) / samples
    t = a + (b - a) * s
    f, d1, d2 = jet(t)
    e = _hermite_spline(jet, np.array([a, b])).evaluate(t) - f
    speed = np.linalg.norm(d1, axis=1)
    tangent = d1 / speed[:, None]
    along = np.abs(np.sum(e * tangent, axis=1))
    across = np.abs(e[:, 0] * tangent[:, 1] - e[:, 1] * tangent[:, 0])
    curvature = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / speed**3
    return float(np.max(np.minimum(np.linalg.norm(e, axis=1), across + curvature * along**2 / 2)))


def _hermite_spline(jet: CurveJet, knots: Array) -> BSpline:
    f, d1, d2 = jet(knots)
    h = np.diff(knots)[:, None]
    p0, p5 = f[:-1], f[1:]
    p1 = p0 + h * d1[:-1] / 5
    p2 = p0 + 2 * h * d1[:-1] / 5 + h * h * d2[:-1] / 20
    p4 = p5 - h * d1[1:] / 5
    p3 = p5 - 2 * h * d1[1:] / 5 + h * h * d2[1:] / 20
    inner = np.stack([p0, p1, p2, p3, p4], axis=1).reshape(-1, 2)
    poles = np.vstack([inner, f[-1:]])
    mults = (6,) + (5,) * (len(knots) - 2) + (6,)
    return BSpline(5, poles, knots.astype(float), mults)
