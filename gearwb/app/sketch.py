"""Writes a wheel's outline into a Sketcher sketch: the thin FreeCAD side of
``profile``."""
from __future__ import annotations

from typing import Any, Iterable

import FreeCAD as App
import Part
import Sketcher

from ..core.curves import Arc, Segment
from ..core.model import PairDesign, WheelDesign
from ..core.profile import ToothProfile, wheel_profile

_Z = App.Vector(0, 0, 1)


def part_geometry(segment: Segment) -> Any:
    if isinstance(segment, Arc):
        circle = Part.Circle(App.Vector(*segment.centre, 0), _Z, segment.radius)
        return Part.ArcOfCircle(circle, segment.start_angle, segment.end_angle)
    curve = Part.BSplineCurve()
    curve.buildFromPolesMultsKnots([App.Vector(x, y, 0) for x, y in segment.poles],
                                   list(segment.mults), list(segment.knots), False,
                                   segment.degree)
    return curve


def construction_circles(w: WheelDesign) -> list[Any]:
    """Pitch, base, tip and root circles, in that order."""
    return [Part.Circle(App.Vector(), _Z, r)
            for r in (w.pitch_radius, w.base_radius, w.tip_radius, w.root_radius)]


def write_wheel_sketch(sketch: Any, d: PairDesign, w: WheelDesign,
                       profile: ToothProfile | None = None) -> ToothProfile:
    """Replace the sketch's geometry by wheel ``w``'s outline, a tooth on +X, and
    its construction circles. Every geometry is Block-constrained: it is
    generated, so the solver need not (and the user cannot) move it, and the
    sketch recomputes in milliseconds instead of seconds."""
    profile = profile or wheel_profile(d, w)
    outline = [part_geometry(s) for s in profile.wheel()]
    sketch.deleteAllGeometry()
    sketch.addGeometry(outline, False)
    sketch.addGeometry(construction_circles(w), True)
    sketch.addConstraint(_blocks(range(len(outline) + 4)))
    return profile


def _blocks(indices: Iterable[int]) -> list[Any]:
    return [Sketcher.Constraint("Block", i) for i in indices]
