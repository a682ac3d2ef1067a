"""gearwb: a checked, parametric spur gear pair for FreeCAD.

Three layers, imports going down only: ``gearwb.core`` (the design math, numpy
only), ``gearwb.app`` (the FreeCAD document, headless) and ``gearwb.gui`` (Qt and
FreeCADGui). This package itself imports only the core, so ``import gearwb``
works without FreeCAD; ``make_spur_gear_pair`` and ``check_mesh`` import FreeCAD
when called.
"""
from __future__ import annotations

from typing import Any

from .core.centre_distance import Candidate, design_for
from .core.design import design_pair
from .core.errors import GearError, GearExportError, GearGeometryError, GearInputError
from .core.findings import Finding, Level
from .core.input_schema import BacklashBy, BacklashSource
from .core.inputs import GearPairInputs
from .core.mesh_kinematics import FINE_STEPS
from .core.mesh_result import MeshCheck
from .core.model import PairDesign, WheelDesign

__version__ = "0.2.0"

__all__ = [
    "BacklashBy", "Candidate", "design_for", "BacklashSource", "Finding", "GearError", "GearExportError",
    "GearGeometryError", "GearInputError", "GearPairInputs", "Level", "MeshCheck", "PairDesign",
    "WheelDesign", "check_mesh", "design_pair", "make_spur_gear_pair", "revive_pairs",
]


def make_spur_gear_pair(doc: Any = None, **inputs: Any) -> Any:
    """Add a Spur Gear Pair to ``doc`` (the active document, or a new one) with the
    given inputs by property name (``Module=3, PinionTeeth=17``), recompute it and
    return it. In the GUI the pair gets its view provider too."""
    import FreeCAD as App

    from .app.feature import make_spur_gear_pair as make

    view_provider = None
    if App.GuiUp:
        from .gui.viewprovider import ViewProviderSpurGearPair as view_provider
    return make(doc, view_provider=view_provider, **inputs)


def check_mesh(pair: Any, steps: int = FINE_STEPS, cycle_pitches: float = 1.0) -> MeshCheck:
    """The kinematic mesh check of a pair in a document (``gearwb.core.mesh_kinematics``):
    play, transmission error, contact and overlap over the cycle."""
    from .app.mesh_check import check_mesh as check

    return check(pair, steps, cycle_pitches)


def revive_pairs(pairs: list[Any]) -> None:
    """Give pairs whose proxy was saved as null (the file was saved where gearwb
    was not installed) their proxy again, and in the GUI their view provider."""
    import FreeCAD as App

    from .app.feature import revive

    for pair in pairs:
        revive(pair)
        if App.GuiUp and pair.ViewObject is not None and pair.ViewObject.Proxy is None:
            from .gui.viewprovider import ViewProviderSpurGearPair

            ViewProviderSpurGearPair(pair.ViewObject)
        App.Console.PrintMessage(f"{pair.Label}: gearwb took the pair up again "
                                 "(the file was saved without gearwb); recompute to rebuild it\n")
