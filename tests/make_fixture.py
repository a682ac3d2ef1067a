"""Makes tests/fixtures/pair-freecad-0.20.FCStd and its measurements, on
FreeCAD 0.20: the file test_cross_version.py opens on whatever FreeCAD runs
the tests. Run: PYTHONPATH=.:/usr/lib/freecad-python3/lib python3 tests/make_fixture.py"""
import json
import os

import FreeCAD as App

import gearwb

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fixtures")
INPUTS = dict(Module=3.0, PressureAngle=22.5, PinionTeeth=15, GearTeeth=23, PinionProfileShift=0.3,
              GearProfileShift=-0.1, BacklashSource="Custom", CustomBacklash=0.15,
              BacklashBy="CentreDistance", FaceWidth=12.0)

if __name__ == "__main__":
    assert App.Version()[:2] == ["0", "20"], "the fixture is a FreeCAD 0.20 file"
    doc = App.newDocument("Fixture")
    pair = gearwb.make_spur_gear_pair(doc, **INPUTS)
    measured = {
        "freecad": ".".join(App.Version()[:3]),
        "volumes": [pair.PinionSolid.Shape.Volume, pair.GearSolid.Shape.Volume],
        "centres": [list(pair.PinionSolid.Shape.Solids[0].CenterOfMass),
                    list(pair.GearSolid.Shape.Solids[0].CenterOfMass)],
        "sketch_lengths": [pair.PinionSketch.Shape.Length, pair.GearSketch.Shape.Length],
    }
    doc.saveAs(os.path.join(HERE, "pair-freecad-0.20.FCStd"))
    with open(os.path.join(HERE, "pair-freecad-0.20.json"), "w") as f:
        json.dump(measured, f, indent=1)
