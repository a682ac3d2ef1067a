"""The kinematic mesh check from the profile's own curves, in numpy.

The pinion is held at a step of the cycle, the gear placed at the exact ratio;
then the gear is turned against the held pinion both ways until a flank touches.
A turn about the gear's centre moves every gear point along a circle, so a
pinion point at radius rho from the gear's centre can only meet the gear's
flank at that same radius, where the flank's polar angle is known: the
involute in closed form, the generated fillet tabulated from its curve. The
free turn each way is the least angular gap over the pinion's outline,
sampled on every curve that can enter the gear, refined by a parabola through
the three samples about the least one, with the outline's exact crossings of
the gear's tip circle (where the gear's tip corner touches) added. A pinion
point inside a gear tooth is an overlap; its angular depth times its radius is
the overlap's depth. A one-pitch cycle is worked out on its first half and
mirrored (``_mirrored``). Lengths in mm, angles in radians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .curves import Arc, BSpline, Segment
from .involute import inv
from .mesh_result import MeshCheck, MeshStep
from .model import PairDesign, WheelDesign
from .placement import gear_turn_rad
from .profile import INVOLUTE_TOLERANCE_MM, ToothProfile

# 128 samples a curve keep the play within 12 nm of the exact value on every design
# tried (64: 230 nm, 512: 0.3 nm); the parabolic refinement does the rest
SAMPLES_PER_CURVE = 128
LIVE_STEPS = 24              # on every recompute: about 4 ms
FINE_STEPS = 240             # the Check mesh command: about 45 ms
FILLET_TABLE = 2001          # samples of the gear's fillet, polar angle against radius
CONTACT_TOL_MM = 1e-4        # a tooth pair this close (on the working pitch circle) touches
# deeper than this is an overlap: where the exact flanks just touch (no backlash), the
# fitted ones, each within the involute's tolerance, may overlap by twice it
OVERLAP_TOL_MM = 3 * INVOLUTE_TOLERANCE_MM


@dataclass(frozen=True)
class ToothShape:
    """A wheel's tooth as polar angle against radius: the upper flank's angle
    theta(rho) from the tooth's centre line, for root <= rho <= tip."""
    wheel: WheelDesign
    form_radius: float
    fillet_rho: np.ndarray       # increasing
    fillet_theta: np.ndarray

    def half_angle(self, rho: np.ndarray) -> np.ndarray:
        """Half the tooth's angular thickness at rho (the involute above the form
        circle, the fillet below); the root circle's angle below the root."""
        w = self.wheel
        on_involute = w.base_point_angle - inv(np.arccos(np.clip(w.base_radius / np.maximum(rho, 1e-12), -1, 1)))
        on_fillet = np.interp(rho, self.fillet_rho, self.fillet_theta)
        return np.where(rho >= self.form_radius, on_involute, on_fillet)


def tooth_shape(w: WheelDesign, profile: ToothProfile) -> ToothShape:
    upper_fillet = profile.segments[4]
    assert isinstance(upper_fillet, BSpline)
    t = np.linspace(upper_fillet.knots[0], upper_fillet.knots[-1], FILLET_TABLE)
    p = upper_fillet.evaluate(t)
    rho, theta = np.hypot(p[:, 0], p[:, 1]), np.arctan2(p[:, 1], p[:, 0])
    order = np.argsort(rho)
    return ToothShape(w, profile.form_radius, rho[order], theta[order])


def _sample(segment: Segment, n: int) -> np.ndarray:
    """n points along a curve, evenly in its parameter, ends included."""
    if isinstance(segment, Arc):
        a = np.linspace(segment.start_angle, segment.end_angle, n)
        return segment.centre + segment.radius * np.stack([np.cos(a), np.sin(a)], axis=1)
    return segment.evaluate(np.linspace(segment.knots[0], segment.knots[-1], n))


def pinion_curves(profile: ToothProfile) -> np.ndarray:
    """(curves, samples, 2): the fillets, involutes and tip arc of the pinion's
    tooth on +X, each sampled along its parameter."""
    return np.stack([_sample(profile.segments[k], SAMPLES_PER_CURVE) for k in range(5)])


@dataclass(frozen=True)
class _Touch:
    """Per step, one way: the free turn of the gear until a flank touches, and
    the tooth pairs that touch there."""
    turn: np.ndarray          # rad (>= 0)
    pairs: np.ndarray         # tooth pairs touching
    pinion_rho: np.ndarray    # (steps, teeth): where each touching pair touches, from the pinion's centre
    gear_rho: np.ndarray      # ... from the gear's centre (NaN: apart)

    def rows(self, index: np.ndarray) -> "_Touch":
        return _Touch(self.turn[index], self.pairs[index], self.pinion_rho[index], self.gear_rho[index])


@dataclass(frozen=True)
class _Gaps:
    plus: _Touch              # the gear turned counter-clockwise
    minus: _Touch             # clockwise
    overlap_depth: np.ndarray  # mm, 0 where none


OUTSIDE = math.pi   # the gap of a pinion point outside the gear's tip circle: never the least


def _refined_min(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(least value, its index) along the last axis (one curve's samples), the
    value refined by the parabola through the samples either side where the
    least one is interior and its neighbours are inside the gear too."""
    i = np.argmin(values, axis=-1)
    n = values.shape[-1]
    ic = np.clip(i, 1, n - 2)
    f0, f1, f2 = (np.take_along_axis(values, (ic + k)[..., None], -1)[..., 0] for k in (-1, 0, 1))
    curvature = f0 - 2 * f1 + f2
    smooth = (i == ic) & (curvature > 0) & (np.maximum(f0, f2) < OUTSIDE / 2)
    refined = f1 - (f2 - f0) ** 2 / (8 * np.where(smooth, curvature, 1.0))
    least = np.take_along_axis(values, i[..., None], -1)[..., 0]
    return np.where(smooth, np.minimum(refined, least), least), i


def _gaps(d: PairDesign, gear: ToothShape, curves: np.ndarray, pinion_angles: np.ndarray) -> _Gaps:
    z1, z2 = d.pinion.teeth, d.gear.teeth
    pitch1, pitch2 = 2 * math.pi / z1, 2 * math.pi / z2
    tip = d.gear.tip_radius
    reach = math.ceil(d.contact_ratio / 2 + 1)   # pitches from the pitch point that can touch
    teeth = np.arange(-reach, reach + 1)                                # pinion teeth by the mesh
    turn = pinion_angles[:, None] + teeth[None, :] * pitch1              # (steps, teeth)
    c, s = np.cos(turn)[..., None, None], np.sin(turn)[..., None, None]
    x, y = curves[None, None, ..., 0], curves[None, None, ..., 1]
    px, py = c * x - s * y - d.centre_distance, s * x + c * y            # from the gear's centre
    rho = np.hypot(px, py)                                              # (steps, teeth, curves, samples)
    # only a curve with a sample inside the gear's tip circle can touch or overlap (about
    # half of them): the rest is worked out on those alone, (curves entering, samples)
    entering = np.nonzero((rho <= tip).any(axis=-1))
    ex, ey, er = px[entering], py[entering], rho[entering]
    gear_angle = gear_turn_rad(z2) - pinion_angles * z1 / z2
    psi = np.mod(np.arctan2(ey, ex) - gear_angle[entering[0], None], pitch2)   # in the gear's space
    half = gear.half_angle(er)
    inside = er <= tip
    lower, upper = psi - half, pitch2 - half - psi                      # room each way
    flank_depth = np.maximum(-np.minimum(lower, upper), 0) * er
    root_depth = np.maximum(d.gear.root_radius - er, 0)
    deepest = np.where(inside, np.maximum(flank_depth, root_depth), 0.0).max(axis=-1, initial=0.0)
    depth = np.zeros(len(pinion_angles))
    np.maximum.at(depth, entering[0], deepest)                          # each step's deepest overlap
    lower, upper = np.where(inside, lower, OUTSIDE), np.where(inside, upper, OUTSIDE)
    lower, upper = _with_tip_crossings(lower, upper, er, psi, tip, gear, pitch2)
    tol = CONTACT_TOL_MM / d.gear.working_pitch_radius
    ways = []
    for room in (lower, upper):
        least, at = np.full(rho.shape[:3], OUTSIDE), np.zeros(rho.shape[:3], dtype=int)
        least[entering], at[entering] = _refined_min(room)
        ways.append(_touch(least, at, rho, curves, tol, tip))
    return _Gaps(ways[0], ways[1], depth)


def _touch(per_curve: np.ndarray, sample: np.ndarray, rho: np.ndarray, curves: np.ndarray, tol_rad: float,
           tip_radius: float) -> _Touch:
    """The touch one way from each curve's least room that way and the sample
    where it is (steps, teeth, curves); rho (steps, teeth, curves, samples), each
    pinion sample's radius from the gear's centre."""
    per_tooth = per_curve.min(axis=2)
    least = per_tooth.min(axis=1)
    touching = per_tooth <= least[:, None] + tol_rad                    # (steps, teeth)
    curve = np.argmin(per_curve, axis=2)                                # where each pair is closest
    at = np.take_along_axis(sample, curve[..., None], 2)[..., 0]
    steps, tooth = np.indices(curve.shape)
    pinion_rho = np.hypot(curves[curve, at, 0], curves[curve, at, 1])
    return _Touch(np.maximum(least, 0), touching.sum(axis=1), np.where(touching, pinion_rho, np.nan),
                  np.where(touching, np.minimum(rho[steps, tooth, curve, at], tip_radius), np.nan))


def _mirrored(half: _Gaps, steps: int) -> _Gaps:
    """A one-pitch cycle of ``steps`` steps from its first steps // 2 + 1 steps.
    Both wheels' teeth are symmetric about their centre lines and the backlash is
    split evenly, so the mesh at pinion angle -theta is the mirror image, in the
    line of centres, of the mesh at theta: the gear's free turn one way there is
    its free turn the other way here, and -theta is step steps - k of the cycle."""
    k = np.arange(steps)
    flip = k > steps // 2
    source = np.where(flip, steps - k, k)

    def way(same: _Touch, other: _Touch) -> _Touch:
        a, b = same.rows(source), other.rows(source)
        return _Touch(*(np.where(flip.reshape(-1, *[1] * (x.ndim - 1)), y, x)
                        for x, y in ((a.turn, b.turn), (a.pairs, b.pairs), (a.pinion_rho, b.pinion_rho),
                                     (a.gear_rho, b.gear_rho))))

    return _Gaps(way(half.plus, half.minus), way(half.minus, half.plus), half.overlap_depth[source])


def _with_tip_crossings(lower: np.ndarray, upper: np.ndarray, rho: np.ndarray, psi: np.ndarray,
                        tip_radius: float, gear: ToothShape, pitch2: float) -> tuple[np.ndarray, np.ndarray]:
    """Where a pinion curve crosses the gear's tip circle between two samples, the
    gap there (the gear's tip corner) replaces the sample outside the circle (in
    place: the crossings are few, the arrays large)."""
    r0, r1 = rho[..., :-1], rho[..., 1:]
    crossing = np.nonzero((r0 - tip_radius) * (r1 - tip_radius) < 0)   # (..., interval) indices
    if not crossing[0].size:
        return lower, upper
    before, after = r0[crossing], r1[crossing]
    a0, a1 = psi[..., :-1][crossing], psi[..., 1:][crossing]
    at = a0 + (tip_radius - before) / (after - before) * (np.mod(a1 - a0 + pitch2 / 2, pitch2) - pitch2 / 2)
    half = float(gear.half_angle(np.array([tip_radius]))[0])
    outside_first = before > tip_radius
    # a sample outside between two inside takes the crossing after it, as sample by sample
    for pick, shift in ((outside_first, 0), (~outside_first, 1)):
        where = (*(i[pick] for i in crossing[:-1]), crossing[-1][pick] + shift)
        lower[where] = at[pick] - half
        upper[where] = pitch2 - half - at[pick]
    return lower, upper


def mesh_check_curves(d: PairDesign, pinion: ToothProfile, gear: ToothProfile, steps: int = FINE_STEPS,
                      cycle_pitches: float = 1.0) -> MeshCheck:
    """Turn the pair through ``cycle_pitches`` angular pitches of the pinion in
    ``steps`` steps and measure play, transmission error, contact and overlap."""
    if steps < 2:
        raise ValueError(f"steps = {steps} is invalid; valid: at least 2")
    angles = 2 * math.pi / d.pinion.teeth * cycle_pitches * np.arange(steps) / steps
    shape, curves = tooth_shape(d.gear, gear), pinion_curves(pinion)
    if cycle_pitches == 1.0:   # half the cycle, the other half its mirror image
        g = _mirrored(_gaps(d, shape, curves, angles[:steps // 2 + 1]), steps)
    else:
        g = _gaps(d, shape, curves, angles)
    r_w2 = d.gear.working_pitch_radius
    overlapping = g.overlap_depth > OVERLAP_TOL_MM
    plus, minus = g.plus.turn, g.minus.turn
    play = np.where(overlapping, 0.0, (plus + minus) * r_w2)
    rows = tuple(MeshStep(math.degrees(a), float(min(p, m) * r_w2), float(j), float(-m), int(n),
                          float(o))
                 for a, p, m, j, n, o in zip(angles, plus, minus, play, g.minus.pairs, g.overlap_depth))
    return MeshCheck(rows, d.backlash, r_w2, tuple(int(i) for i in np.nonzero(overlapping)[0]),
                     0.0, float(g.overlap_depth.max()),
                     min(d.centre_distance - d.pinion.tip_radius - d.gear.root_radius,
                         d.centre_distance - d.gear.tip_radius - d.pinion.root_radius),
                     _span(g.minus.pinion_rho), _span(g.minus.gear_rho))


def _span(radii: np.ndarray) -> tuple[float, float]:
    seen = radii[~np.isnan(radii)]
    return (float(seen.min()), float(seen.max())) if seen.size else (math.nan, math.nan)
