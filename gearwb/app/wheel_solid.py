"""A wheel's solid: its sketch's outline made a face and extruded by the face width.

Part::Extrusion did this before and cost most of a recompute (0.6 s for a
400-tooth wheel on FreeCAD 0.20, 2.3 s on 1.1): its face maker looks for the
plane of 2,400 edges and sorts wires for holes. The outline is known to be one
closed wire in the sketch's XY plane, so the face is made once, on that plane,
from the wire the sketch already built; the solid is exactly the sketch's outline.
"""
from __future__ import annotations

from typing import Any

import FreeCAD as App
import Part

from .proxy_state import TypedProxy

TYPE_ID = "WheelSolid"


class WheelSolid(TypedProxy):
    """Proxy of a Part::FeaturePython; its Base is the wheel's sketch and its
    Length the pair's FaceWidth (an expression, so a width edit only re-extrudes)."""
    TYPE_ID = TYPE_ID

    def __init__(self, obj: Any) -> None:
        super().__init__(obj)
        obj.addProperty("App::PropertyLink", "Base", "Wheel solid", "The wheel's sketch")
        obj.addProperty("App::PropertyLength", "Length", "Wheel solid",
                        "The face width (follows the pair's FaceWidth)")
        obj.setEditorMode("Base", 1)

    def execute(self, obj: Any) -> None:
        obj.Shape = extruded_outline(obj.Base.Shape, obj.Length.Value)


def extruded_outline(sketch_shape: Any, length_mm: float) -> Any:
    """The solid of a placed planar outline (closed wires in its local XY plane),
    ``length_mm`` along its normal. Like Part::Extrusion's, it lies where the
    outline is, with no placement of its own: PartDesign's base feature and other
    tools that take a shape without its placement see it in place."""
    if not sketch_shape.Wires:  # a pair refused before its first outline: nothing to extrude
        return Part.Shape()
    placement = sketch_shape.Placement
    normal = placement.Rotation.multVec(App.Vector(0, 0, 1))
    # new edges on the sketch's curves: the prism adds each edge's curves on its faces to
    # the edge, which would otherwise go into the sketch's shape and its saved file too
    wires = [w.copy(False) for w in sketch_shape.Wires]
    face = Part.Face(Part.Plane(placement.Base, normal), wires)
    return face.extrude(normal * length_mm)


def add_wheel_solid(doc: Any, name: str, sketch: Any, length_expression: str) -> Any:
    solid = doc.addObject("Part::FeaturePython", name)
    WheelSolid(solid)
    solid.Base = sketch
    solid.setExpression("Length", length_expression)
    return solid


def revive_solid(obj: Any) -> None:
    """The solid's proxy again, where the file holds a null one (saved without gearwb)."""
    obj.Proxy = WheelSolid.__new__(WheelSolid)
    obj.touch()


def is_wheel_solid(obj: Any) -> bool:
    return getattr(obj, "GearWbType", None) == TYPE_ID
