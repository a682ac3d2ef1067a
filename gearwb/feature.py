"""The Spur Gear Pair: a FeaturePython object over the design core.

Its execute reads the inputs, designs the pair, writes the results and the
findings, and writes the two sketches; the sketches and solids are children
that link back to the pair (so they recompute after it, in the same
``doc.recompute()``), and the pair links down to them through hidden links,
which stay out of the dependency graph.
"""
from __future__ import annotations

from typing import Any

import FreeCAD as App

from .cutters import cutter_label
from .design import PairDesign, design_pair
from .errors import GearError, GearInputError
from .findings import Finding, Level, status_of, summary_of
from .inputs import MAX_TEETH, PROPERTY_FIELDS, BacklashBy, BacklashSource, GearPairInputs
from .profile import ToothProfile, wheel_profile
from .sketch import write_wheel_sketch

TYPE_ID = "SpurGearPair"
WHEELS = ("Pinion", "Gear")

# Integer constraints wider than the valid range: a value FreeCAD would clamp
# silently reaches the validation instead, and is reported there.
_TEETH_CONSTRAINT = (0, 100 * MAX_TEETH, 1)

# name: (type, group, tooltip)
INPUTS: dict[str, tuple[str, str, str]] = {
    "Module": ("App::PropertyDistance", "Gear pair",
               "Module m: pitch diameter over the number of teeth. Valid: (0, 100] mm"),
    "PressureAngle": ("App::PropertyAngle", "Gear pair",
                      "Pressure angle of the basic rack. Valid: 0-45 deg, usual 14.5-30 deg"),
    "PinionTeeth": ("App::PropertyIntegerConstraint", "Gear pair",
                    f"Teeth of the pinion (the driving wheel, at the origin). Valid: 3-{MAX_TEETH}"),
    "GearTeeth": ("App::PropertyIntegerConstraint", "Gear pair",
                  f"Teeth of the gear (at the centre distance on +X). Valid: 3-{MAX_TEETH}"),
    "AddendumFactor": ("App::PropertyFloat", "Basic rack",
                       "Addendum in modules (tip height above the pitch circle). Valid: > 0"),
    "DedendumFactor": ("App::PropertyFloat", "Basic rack",
                       "Dedendum in modules (root depth below the pitch circle). Valid: > addendum"),
    "RootFilletFactor": ("App::PropertyFloat", "Basic rack",
                         "Tip radius of the generating rack in modules; it cuts the root "
                         "fillet. Larger than full round is built as full round"),
    "PinionProfileShift": ("App::PropertyFloat", "Profile shift",
                           "Profile shift coefficient x1 of the pinion"),
    "GearProfileShift": ("App::PropertyFloat", "Profile shift",
                         "Profile shift coefficient x2 of the gear"),
    "BacklashSource": ("App::PropertyEnumeration", "Backlash",
                       "Model: the paper's eq. 9, m / (2 alpha[deg]); Recommended: middle of "
                       "the handbook range; Custom: CustomBacklash; None: no play"),
    "CustomBacklash": ("App::PropertyDistance", "Backlash",
                       "Circumferential backlash on the working pitch circle when the "
                       "source is Custom. Valid: 0 to half the pitch"),
    "BacklashBy": ("App::PropertyEnumeration", "Backlash",
                   "ToothThinning: standard centre distance, each tooth thinned by half the "
                   "backlash; CentreDistance: full teeth, centres moved apart"),
    "FaceWidth": ("App::PropertyDistance", "Solids", "Face width of the solids. Valid: > 0 mm"),
}
ENUMS = {"BacklashSource": [e.value for e in BacklashSource],
         "BacklashBy": [e.value for e in BacklashBy]}

# name: (type, tooltip); per wheel, "{w}" stands for Pinion and Gear
_WHEEL_RESULTS = {
    "{w}PitchDiameter": ("App::PropertyLength", "d = m z"),
    "{w}BaseDiameter": ("App::PropertyLength", "d_b = d cos alpha"),
    "{w}TipDiameter": ("App::PropertyLength", "d_a = d + 2 (k + x) m; twice the paper's R_actual"),
    "{w}RootDiameter": ("App::PropertyLength", "d_f = d - 2 (hf - x) m"),
    "{w}TipLimit": ("App::PropertyLength", "Eq. 7: the largest tip radius free of interference"),
    "{w}Cutter": ("App::PropertyString", "Involute formed-cutter number, #1-#8 or none"),
    "{w}SpanTeeth": ("App::PropertyInteger", "Teeth k spanned for the base tangent length"),
    "{w}Span": ("App::PropertyLength", "Base tangent length W_k over k teeth, thinning included"),
}
RESULTS: dict[str, tuple[str, str]] = {
    **{name.format(w=w): spec for name, spec in _WHEEL_RESULTS.items() for w in WHEELS},
    "GearRatio": ("App::PropertyFloat", "u = zg / zp"),
    "StandardCentreDistance": ("App::PropertyLength", "a = m (zp + zg) / 2"),
    "CentreDistance": ("App::PropertyLength", "a_w: the distance the wheels are placed at"),
    "WorkingPressureAngle": ("App::PropertyAngle", "alpha_w, from inv alpha_w = inv alpha + ..."),
    "ContactRatio": ("App::PropertyFloat", "Transverse contact ratio epsilon_alpha"),
    "Backlash": ("App::PropertyLength", "Circumferential backlash applied, on the working pitch circle"),
    "RecommendedBacklashMin": ("App::PropertyLength", "Handbook range, low end (0: no table row)"),
    "RecommendedBacklashMax": ("App::PropertyLength", "Handbook range, high end (0: no table row)"),
    "MinPinionTeeth": ("App::PropertyFloat", "Eq. 1 / 2: fewest teeth free of interference"),
    "Status": ("App::PropertyString", "OK, Warning or Error"),
    "Findings": ("App::PropertyStringList", "Every finding: level: code: message"),
}
CHILDREN = {f"{w}{kind}": f"The {w.lower()}'s {kind.lower()}"
            for w in WHEELS for kind in ("Sketch", "Solid")}


def result_values(d: PairDesign) -> dict[str, Any]:
    """The Results group, from a design (mm and degrees, as FreeCAD shows them)."""
    out: dict[str, Any] = {}
    for w in d.wheels:
        out.update({
            f"{w.name}PitchDiameter": 2 * w.pitch_radius,
            f"{w.name}BaseDiameter": 2 * w.base_radius,
            f"{w.name}TipDiameter": 2 * w.tip_radius,
            f"{w.name}RootDiameter": 2 * w.root_radius,
            f"{w.name}TipLimit": w.tip_limit_radius,
            f"{w.name}Cutter": cutter_label(w.cutter),
            f"{w.name}SpanTeeth": w.span_teeth,
            f"{w.name}Span": w.span,
        })
    low, high = d.recommended_backlash or (0.0, 0.0)
    out.update({
        "GearRatio": d.ratio,
        "StandardCentreDistance": d.standard_centre_distance,
        "CentreDistance": d.centre_distance,
        "WorkingPressureAngle": d.working_pressure_angle_deg,
        "ContactRatio": d.contact_ratio,
        "Backlash": d.backlash,
        "RecommendedBacklashMin": low,
        "RecommendedBacklashMax": high,
        "MinPinionTeeth": d.min_pinion_teeth,
    })
    return out


def add_properties(obj: Any) -> None:
    """Add every property the object lacks, with its default: new objects get them
    all, files saved by an older layout get the newer ones."""
    defaults = GearPairInputs().as_properties()
    for name, (kind, group, tip) in INPUTS.items():
        if name in obj.PropertiesList:
            continue
        obj.addProperty(kind, name, group, tip)
        if name in ENUMS:
            setattr(obj, name, ENUMS[name])
        if kind == "App::PropertyIntegerConstraint":
            setattr(obj, name, (defaults[name], *_TEETH_CONSTRAINT))
        else:
            setattr(obj, name, defaults[name])
    if "MakeSolids" not in obj.PropertiesList:
        obj.addProperty("App::PropertyBool", "MakeSolids", "Solids",
                        "Also build a solid per wheel, FaceWidth thick")
        obj.MakeSolids = True
    for name, (kind, tip) in RESULTS.items():
        if name not in obj.PropertiesList:
            obj.addProperty(kind, name, "Results", tip)
            obj.setEditorMode(name, 1)  # read-only in the property view
    for name, tip in CHILDREN.items():
        if name not in obj.PropertiesList:
            # hidden links: the children depend on the pair, not the other way
            obj.addProperty("App::PropertyLinkHidden", name, "Children", tip)
            obj.setEditorMode(name, 1)


def read_inputs(obj: Any) -> GearPairInputs:
    """The inputs as the property view holds them (Quantities as mm and degrees)."""
    values = {}
    for name in PROPERTY_FIELDS:
        value = getattr(obj, name)
        values[name] = value.Value if hasattr(value, "Value") else value
    return GearPairInputs.from_properties(**values)


class SpurGearPair:
    """The proxy of a Spur Gear Pair (``Part::FeaturePython``)."""

    def __init__(self, obj: Any) -> None:
        obj.Proxy = self
        obj.addProperty("App::PropertyString", "GearWbType", "Base", "gearwb object type")
        obj.GearWbType = TYPE_ID
        obj.setEditorMode("GearWbType", 2)
        add_properties(obj)

    def execute(self, obj: Any) -> None:
        try:
            d = design_pair(read_inputs(obj))
        except GearInputError as e:
            self._flag(obj, (Finding(Level.ERROR, "input", str(e)),))
            raise  # FreeCAD marks the pair invalid and keeps the last geometry
        for name, value in result_values(d).items():
            setattr(obj, name, value)
        placements = wheel_placements(obj.Placement, d)
        # FaceWidth alone changes only the solids: the outlines stay as they are
        key = (d.inputs.with_properties(FaceWidth=1.0), tuple(str(p) for p in placements))
        if key != getattr(self, "_built", None):
            try:
                profiles = [wheel_profile(d, w) for w in d.wheels]
            except GearError as e:
                self._flag(obj, d.findings + (Finding(Level.ERROR, "geometry", str(e)),))
                raise
            self._write_sketches(obj, d, profiles, placements)
            self._built = key
        self._flag(obj, d.findings + mesh_check_findings(obj, d.inputs))
        keep = obj.Placement
        obj.Shape = _working_pitch_circles(d)
        obj.Placement = keep

    def _write_sketches(self, obj: Any, d: PairDesign, profiles: list[ToothProfile],
                        placements: tuple[Any, Any]) -> None:
        for w, wheel, profile, place in zip(WHEELS, d.wheels, profiles, placements):
            sketch = getattr(obj, f"{w}Sketch")
            if sketch is not None:  # children are made outside a recompute (attach_children)
                write_wheel_sketch(sketch, d, wheel, profile)
                sketch.Placement = place

    def _flag(self, obj: Any, findings: tuple[Finding, ...]) -> None:
        lines = [str(f) for f in findings]
        obj.Status = status_of(findings)
        obj.Findings = lines
        obj.Label2 = summary_of(findings)
        if lines != getattr(self, "_reported", None):
            _report(obj.Label, findings)
            self._reported = lines

    def onChanged(self, obj: Any, prop: str) -> None:
        if prop == "MakeSolids" and _is_child(getattr(obj, "PinionSketch", None), obj) \
                and not obj.Document.Restoring:
            sync_solids(obj)

    def onDocumentRestored(self, obj: Any) -> None:
        add_properties(obj)
        if not all(_is_child(getattr(obj, f"{w}Sketch"), obj) for w in WHEELS):
            # a pasted copy still points at the original's children
            for name in CHILDREN:
                setattr(obj, name, None)
            attach_children(obj)
            obj.touch()

    # The proxy keeps nothing between sessions but its type; both pairs of
    # methods, since 0.20 on Python 3.11 uses one and 1.0 the other.
    def dumps(self) -> dict:
        return {"type": TYPE_ID}

    def loads(self, state: Any) -> None:
        return None

    __getstate__ = dumps
    __setstate__ = loads


def mesh_check_key(inputs: GearPairInputs) -> str:
    """What a mesh check was run for: the inputs, as text."""
    return repr(sorted(inputs.as_properties().items()))


def mesh_check_findings(obj: Any, inputs: GearPairInputs) -> tuple[Finding, ...]:
    """An error finding while the last mesh check, run for these very inputs,
    found the wheels overlapping; nothing once the inputs have changed."""
    lines = list(getattr(obj, "MeshCheck", []) or [])
    if len(lines) < 3 or lines[0] != f"inputs: {mesh_check_key(inputs)}":
        return ()
    if lines[1] != "overlap: yes":
        return ()
    return (Finding(Level.ERROR, "overlap", "the kinematic mesh check found the wheels "
                    "overlapping: " + "; ".join(lines[2:])),)


def wheel_placements(pair: Any, d: PairDesign) -> tuple[Any, Any]:
    """Pinion at the pair's origin with a tooth on +X; gear at (a_w, 0, 0) with a
    tooth space centred on -X, so the teeth interleave with the play split evenly."""
    z = App.Vector(0, 0, 1)
    gear = App.Placement(App.Vector(d.centre_distance, 0, 0),
                         App.Rotation(z, 180.0 - 180.0 / d.gear.teeth))
    return pair.multiply(App.Placement()), pair.multiply(gear)


def _working_pitch_circles(d: PairDesign) -> Any:
    import Part

    z = App.Vector(0, 0, 1)
    return Part.Compound([
        Part.Circle(App.Vector(), z, d.pinion.working_pitch_radius).toShape(),
        Part.Circle(App.Vector(d.centre_distance, 0, 0), z, d.gear.working_pitch_radius).toShape(),
    ])


def _report(label: str, findings: tuple[Finding, ...]) -> None:
    for f in findings:
        if f.level is Level.ERROR:
            App.Console.PrintError(f"{label}: {f}\n")
        elif f.level is Level.WARNING:
            App.Console.PrintWarning(f"{label}: {f}\n")


def _is_child(child: Any, pair: Any) -> bool:
    if child is None:
        return False
    if child.TypeId == "Part::Extrusion":
        return _is_child(child.Base, pair)
    return getattr(child, "GearPair", None) == pair


def attach_children(obj: Any) -> None:
    """Give the pair its sketches (and solids, with MakeSolids). Outside a
    recompute: objects made during one stay touched."""
    doc = obj.Document
    for w in WHEELS:
        if _is_child(getattr(obj, f"{w}Sketch"), obj):
            continue
        sk = doc.addObject("Sketcher::SketchObject", f"{w}Sketch")
        sk.addProperty("App::PropertyLink", "GearPair", "Gear pair",
                       "The gear pair that writes this sketch")
        sk.GearPair = obj
        sk.setEditorMode("GearPair", 1)
        sk.Label = f"{obj.Label}_{w}Sketch"
        setattr(obj, f"{w}Sketch", sk)
    sync_solids(obj)


def sync_solids(obj: Any) -> None:
    """Make or remove the solids so that they follow MakeSolids."""
    doc = obj.Document
    for w in WHEELS:
        solid = getattr(obj, f"{w}Solid")
        ours = _is_child(solid, obj)
        if obj.MakeSolids and not ours:
            solid = doc.addObject("Part::Extrusion", f"{w}Solid")
            solid.Base = getattr(obj, f"{w}Sketch")
            solid.DirMode = "Normal"
            solid.Solid = True
            solid.setExpression("LengthFwd", f"{obj.Name}.FaceWidth")
            solid.Label = f"{obj.Label}_{w}"
            setattr(obj, f"{w}Solid", solid)
            if App.GuiUp:
                from .viewprovider import style_solid

                style_solid(solid, w)
        elif not obj.MakeSolids and ours:
            setattr(obj, f"{w}Solid", None)
            doc.removeObject(solid.Name)
        elif not ours:
            setattr(obj, f"{w}Solid", None)


def make_spur_gear_pair(doc: Any = None, **inputs: Any) -> Any:
    """Add a Spur Gear Pair to ``doc`` (the active document, or a new one), with
    inputs by property name (plain numbers are mm and degrees), recompute it and
    return it. Invalid inputs raise GearInputError before anything is added."""
    make_solids = bool(inputs.pop("MakeSolids", True))
    GearPairInputs.from_properties(**inputs)  # refuse bad input before touching the document
    doc = doc or App.ActiveDocument or App.newDocument()
    obj = doc.addObject("Part::FeaturePython", "SpurGearPair")
    SpurGearPair(obj)
    if App.GuiUp:
        from .viewprovider import ViewProviderSpurGearPair

        ViewProviderSpurGearPair(obj.ViewObject)
    for name, value in inputs.items():
        setattr(obj, name, value)
    obj.MakeSolids = make_solids
    attach_children(obj)
    doc.recompute()
    return obj


def is_gear_pair(obj: Any) -> bool:
    return getattr(obj, "GearWbType", None) == TYPE_ID
