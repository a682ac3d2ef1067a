"""The designer's inputs of a spur gear pair, their defaults and valid ranges.

Property names (``Module``, ``PinionTeeth``...) are the contract of the design
note; the dataclass fields carry their units in their names.
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass, fields, replace
from typing import Any, Mapping

from .errors import GearInputError


class BacklashSource(str, enum.Enum):
    MODEL = "Model"              # the paper's eq. 9: j = m / (2 alpha[deg])
    RECOMMENDED = "Recommended"  # middle of the handbook range
    CUSTOM = "Custom"
    NONE = "None"


class BacklashBy(str, enum.Enum):
    TOOTH_THINNING = "ToothThinning"
    CENTRE_DISTANCE = "CentreDistance"


# Upper bounds that keep the numbers physical; beyond them a "gear" is a typo.
MAX_MODULE_MM = 100.0
MAX_TEETH = 2000
MAX_FACTOR = 5.0
MAX_SHIFT = 5.0
MAX_FACE_WIDTH_MM = 10000.0


@dataclass(frozen=True)
class GearPairInputs:
    module_mm: float = 2.0
    pressure_angle_deg: float = 20.0
    pinion_teeth: int = 20
    gear_teeth: int = 40
    addendum_factor: float = 1.0
    dedendum_factor: float = 1.25
    root_fillet_factor: float = 0.38
    pinion_shift: float = 0.0
    gear_shift: float = 0.0
    face_width_mm: float = 10.0
    backlash_source: BacklashSource = BacklashSource.MODEL
    custom_backlash_mm: float = 0.1
    backlash_by: BacklashBy = BacklashBy.TOOTH_THINNING

    def __post_init__(self) -> None:
        validate(self)

    @property
    def pressure_angle_rad(self) -> float:
        return math.radians(self.pressure_angle_deg)

    def with_properties(self, **properties: Any) -> "GearPairInputs":
        """A copy with some inputs changed, given by their property names."""
        return replace(self, **_fields_from_properties(properties))

    @classmethod
    def from_properties(cls, **properties: Any) -> "GearPairInputs":
        """Inputs from property names (``Module=3, PinionTeeth=17``); the rest default."""
        return cls(**_fields_from_properties(properties))

    def as_properties(self) -> dict[str, Any]:
        """Property name -> plain value (enums as their strings)."""
        out = {}
        for prop, field_name in PROPERTY_FIELDS.items():
            value = getattr(self, field_name)
            out[prop] = value.value if isinstance(value, enum.Enum) else value
        return out


# Design-note property name -> dataclass field.
PROPERTY_FIELDS: dict[str, str] = {
    "Module": "module_mm",
    "PressureAngle": "pressure_angle_deg",
    "PinionTeeth": "pinion_teeth",
    "GearTeeth": "gear_teeth",
    "AddendumFactor": "addendum_factor",
    "DedendumFactor": "dedendum_factor",
    "RootFilletFactor": "root_fillet_factor",
    "PinionProfileShift": "pinion_shift",
    "GearProfileShift": "gear_shift",
    "FaceWidth": "face_width_mm",
    "BacklashSource": "backlash_source",
    "CustomBacklash": "custom_backlash_mm",
    "BacklashBy": "backlash_by",
}
FIELD_PROPERTIES = {v: k for k, v in PROPERTY_FIELDS.items()}


def _fields_from_properties(properties: Mapping[str, Any]) -> dict[str, Any]:
    unknown = sorted(set(properties) - set(PROPERTY_FIELDS))
    if unknown:
        raise GearInputError(unknown[0], properties[unknown[0]],
                             "one of " + ", ".join(PROPERTY_FIELDS), "unknown input")
    return {PROPERTY_FIELDS[k]: v for k, v in properties.items()}


def _real(name: str, value: Any, valid: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        try:
            value = float(value)  # numpy scalars, FreeCAD quantities' values
        except (TypeError, ValueError):
            raise GearInputError(name, value, valid, "not a number") from None
    value = float(value)
    if not math.isfinite(value):
        raise GearInputError(name, value, valid, "not a finite number")
    return value


def _in_range(name: str, value: Any, low: float, high: float, *,
              low_open: bool = False, high_open: bool = False, unit: str = "") -> float:
    lb, hb = ("(" if low_open else "["), (")" if high_open else "]")
    valid = f"{lb}{low:g}, {high:g}{hb}{(' ' + unit) if unit else ''}"
    v = _real(name, value, valid)
    too_low = v <= low if low_open else v < low
    too_high = v >= high if high_open else v > high
    if too_low or too_high:
        raise GearInputError(name, value, valid)
    return v


def _teeth(name: str, value: Any) -> int:
    valid = f"a whole number from 3 to {MAX_TEETH}"
    v = _real(name, value, valid)
    if v != int(v):
        raise GearInputError(name, value, valid, "teeth must be a whole number")
    if not 3 <= v <= MAX_TEETH:
        raise GearInputError(name, value, valid)
    return int(v)


def _enum(name: str, value: Any, kind: type[enum.Enum]) -> enum.Enum:
    try:
        return kind(value)
    except ValueError:
        raise GearInputError(name, value, "one of " + ", ".join(e.value for e in kind)) from None


def validate(inputs: GearPairInputs) -> None:
    """Raise GearInputError for the first input outside its valid range.

    Values are normalised in place (teeth to int, enums from their strings),
    so a validated object always holds clean types.
    """
    P = FIELD_PROPERTIES
    clean: dict[str, Any] = {
        "module_mm": _in_range(P["module_mm"], inputs.module_mm, 0, MAX_MODULE_MM,
                               low_open=True, unit="mm"),
        "pressure_angle_deg": _in_range(P["pressure_angle_deg"], inputs.pressure_angle_deg,
                                        0, 45, low_open=True, high_open=True, unit="deg"),
        "pinion_teeth": _teeth(P["pinion_teeth"], inputs.pinion_teeth),
        "gear_teeth": _teeth(P["gear_teeth"], inputs.gear_teeth),
        "addendum_factor": _in_range(P["addendum_factor"], inputs.addendum_factor,
                                     0, MAX_FACTOR, low_open=True),
        "root_fillet_factor": _in_range(P["root_fillet_factor"], inputs.root_fillet_factor,
                                        0, MAX_FACTOR),
        "pinion_shift": _in_range(P["pinion_shift"], inputs.pinion_shift, -MAX_SHIFT, MAX_SHIFT),
        "gear_shift": _in_range(P["gear_shift"], inputs.gear_shift, -MAX_SHIFT, MAX_SHIFT),
        "face_width_mm": _in_range(P["face_width_mm"], inputs.face_width_mm, 0,
                                   MAX_FACE_WIDTH_MM, low_open=True, unit="mm"),
        "backlash_source": _enum(P["backlash_source"], inputs.backlash_source, BacklashSource),
        "backlash_by": _enum(P["backlash_by"], inputs.backlash_by, BacklashBy),
    }
    k = clean["addendum_factor"]
    clean["dedendum_factor"] = _in_range(P["dedendum_factor"], inputs.dedendum_factor,
                                         k, MAX_FACTOR, low_open=True)
    pitch = math.pi * clean["module_mm"]
    clean["custom_backlash_mm"] = _in_range(P["custom_backlash_mm"], inputs.custom_backlash_mm,
                                            0, pitch / 2, high_open=True, unit="mm (half the pitch)")
    _check_rack_tooth_fits(clean)
    for f in fields(inputs):
        object.__setattr__(inputs, f.name, clean[f.name])


def max_root_fillet_factor(pressure_angle_rad: float, dedendum_factor: float) -> float:
    """Largest rack tip radius (in modules) whose two fillets still fit on the
    rack tooth tip: the full-round rack. A larger RootFilletFactor is built as
    this one (and reported)."""
    t, c = math.tan(pressure_angle_rad), math.cos(pressure_angle_rad)
    # u_c = pi/4 - (hf - rho) tan(alpha) - rho / cos(alpha) >= 0, in modules
    return (math.pi / 4 - dedendum_factor * t) / (1 / c - t)


def _check_rack_tooth_fits(clean: dict[str, Any]) -> None:
    alpha = math.radians(clean["pressure_angle_deg"])
    hf = clean["dedendum_factor"]
    if max_root_fillet_factor(alpha, hf) <= 0:
        raise GearInputError(FIELD_PROPERTIES["dedendum_factor"], hf,
                             f"below {math.pi / 4 / math.tan(alpha):.4g} at this pressure angle",
                             "the basic rack tooth comes to a point before its tip")
