"""The defaults a user keeps (module, pressure angle, backlash source, solids),
in the workbench's own parameter group."""
from __future__ import annotations

from typing import Any

from .inputs import BacklashSource, GearPairInputs

PARAM_PATH = "User parameter:BaseApp/Preferences/Mod/gearwb"


def _group() -> Any:
    import FreeCAD as App

    return App.ParamGet(PARAM_PATH)


def saved_defaults() -> dict[str, Any]:
    """Inputs for a new pair: the design note's defaults, overridden by the user's."""
    base = GearPairInputs()
    g = _group()
    source = g.GetString("BacklashSource", base.backlash_source.value)
    if source not in [e.value for e in BacklashSource]:
        source = base.backlash_source.value
    return {
        "Module": g.GetFloat("Module", base.module_mm),
        "PressureAngle": g.GetFloat("PressureAngle", base.pressure_angle_deg),
        "BacklashSource": source,
        "MakeSolids": g.GetBool("MakeSolids", True),
    }


def save_defaults(module_mm: float, pressure_angle_deg: float, backlash_source: str,
                  make_solids: bool) -> None:
    g = _group()
    g.SetFloat("Module", float(module_mm))
    g.SetFloat("PressureAngle", float(pressure_angle_deg))
    g.SetString("BacklashSource", str(backlash_source))
    g.SetBool("MakeSolids", bool(make_solids))
