"""gearwb: a checked, parametric spur gear pair for FreeCAD.

The design math (``design_pair`` and the modules it uses) is plain Python with
numpy; ``make_spur_gear_pair`` builds the FreeCAD object and imports FreeCAD
only when called.
"""
from __future__ import annotations

from typing import Any

from .design import PairDesign, WheelDesign, design_pair
from .errors import GearError, GearGeometryError, GearInputError
from .findings import Finding, Level
from .inputs import BacklashBy, BacklashSource, GearPairInputs

__version__ = "0.1.0"

__all__ = [
    "BacklashBy", "BacklashSource", "Finding", "GearError", "GearGeometryError",
    "GearInputError", "GearPairInputs", "Level", "PairDesign", "WheelDesign",
    "design_pair", "make_spur_gear_pair",
]


def make_spur_gear_pair(doc: Any = None, **inputs: Any) -> Any:
    """Add a Spur Gear Pair to ``doc`` (the active document, or a new one) with the
    given inputs by property name (``Module=3, PinionTeeth=17``), recompute it and
    return it."""
    from .feature import make_spur_gear_pair as make

    return make(doc, **inputs)

